"""Power of the Chapter 5 tests for a target effect, on a population's own spread.

Section 5.6 compares two conditions every participant saw, with a one-way ANOVA (the
conditions as independent groups); the design calls for a paired t. The power to detect
an effect that nobody has measured needs a spread to put that effect on. Here the spread
is a population's paired measures, shifted so that their mean difference is the target,
then resampled with replacement at each n (Monte Carlo). Where a closed form exists,
statsmodels' analytic power stands beside it as a cross-check: the paired t on the SD of
the differences, and the two-group F (an independent t) on the pooled SD. The two part
where the spread is far from normal, or, for the ANOVA, where the conditions correlate.
"""

from __future__ import annotations

import warnings
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy import stats
from statsmodels.stats.power import TTestIndPower, TTestPower

from analysis.effect_size import pooled_sd

TESTS = ("anova", "paired t")


@dataclass(frozen=True)
class PowerCurve:
    """Power of each test at each n for one target difference (first minus second)."""

    difference: float
    d: float  # the difference over the pooled SD
    d_z: float  # the difference over the SD of the paired differences
    n: tuple[int, ...]
    monte_carlo: dict[str, tuple[float, ...]]
    analytic: dict[str, tuple[float, ...]]
    resamples: int
    alpha: float

    def n_for(self, power: float, test: str) -> int | None:
        """The smallest n of the grid whose Monte Carlo power reaches `power`."""
        reached = zip(self.n, self.monte_carlo[test], strict=True)
        return next((n for n, p in reached if p >= power), None)

    def to_frame(self) -> pd.DataFrame:
        return pd.DataFrame(
            [
                {"test": test, "n": n, "power": mc, "power_analytic": exact}
                for test in TESTS
                for n, mc, exact in zip(
                    self.n, self.monte_carlo[test], self.analytic[test], strict=True
                )
            ]
        )


def _pairs(a: Sequence[float], b: Sequence[float]) -> np.ndarray:
    pairs = np.column_stack([np.asarray(a, dtype=float), np.asarray(b, dtype=float)])
    if pairs.shape[0] < 2 or not np.all(np.isfinite(pairs)):
        raise ValueError("power needs at least 2 participants with finite paired measures")
    return pairs


def shifted_pairs(a: Sequence[float], b: Sequence[float], difference: float) -> np.ndarray:
    """(n, 2) the pairs with the first condition shifted so that mean(a - b) = difference;
    both SDs and the correlation stay the population's."""
    pairs = _pairs(a, b)
    shift = difference - (pairs[:, 0] - pairs[:, 1]).mean()
    return pairs + np.array([shift, 0.0])


def _analytic(test: str, d: float, d_z: float, n: int, alpha: float) -> float:
    if test == "paired t":
        effect, power = d_z, TTestPower()
        kwargs = {"nobs": n}
    else:  # two independent groups of n: the one-way ANOVA's F is this t squared
        effect, power = d, TTestIndPower()
        kwargs = {"nobs1": n, "ratio": 1.0}
    if not np.isfinite(effect) or n < 2:
        return float("nan")
    return float(power.power(effect_size=effect, alpha=alpha, alternative="two-sided", **kwargs))


def _rejections(sample: np.ndarray, alpha: float) -> dict[str, float]:
    """The share of resamples (R, n, 2) each test rejects at alpha; a degenerate resample
    (no spread, so no p) counts as not rejected."""
    first, second = sample[..., 0], sample[..., 1]
    with warnings.catch_warnings(), np.errstate(all="ignore"):
        warnings.simplefilter("ignore", category=RuntimeWarning)
        warnings.simplefilter("ignore", category=stats.DegenerateDataWarning)
        p = {
            "anova": stats.f_oneway(first, second, axis=1).pvalue,
            "paired t": stats.ttest_rel(first, second, axis=1).pvalue,
        }
    return {test: float(np.mean(np.nan_to_num(p[test], nan=1.0) < alpha)) for test in TESTS}


def power_for_difference(
    a: Sequence[float],
    b: Sequence[float],
    difference: float,
    n_grid: Sequence[int],
    resamples: int,
    alpha: float,
    rng: np.random.Generator,
) -> PowerCurve:
    """Power of the ANOVA and the paired t to detect `difference` (in the measure's units,
    first minus second) with n participants, on the spread of the pairs (a, b)."""
    pairs = shifted_pairs(a, b, difference)
    sd_diff = float((pairs[:, 0] - pairs[:, 1]).std(ddof=1))
    sd = pooled_sd(pairs[:, 0], pairs[:, 1])
    d = difference / sd if sd > 0 else float("nan")
    d_z = difference / sd_diff if sd_diff > 0 else float("nan")
    monte_carlo: dict[str, list[float]] = {test: [] for test in TESTS}
    analytic: dict[str, list[float]] = {test: [] for test in TESTS}
    for n in n_grid:
        sample = pairs[rng.integers(len(pairs), size=(resamples, int(n)))]
        for test, share in _rejections(sample, alpha).items():
            monte_carlo[test].append(share)
            analytic[test].append(_analytic(test, d, d_z, int(n), alpha))
    return PowerCurve(
        difference=float(difference),
        d=d,
        d_z=d_z,
        n=tuple(int(n) for n in n_grid),
        monte_carlo={t: tuple(v) for t, v in monte_carlo.items()},
        analytic={t: tuple(v) for t, v in analytic.items()},
        resamples=resamples,
        alpha=alpha,
    )
