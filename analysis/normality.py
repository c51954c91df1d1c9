"""Jarque-Bera normality test with a MATLAB-``jbtest``-compatible p value (Tables 5.1-5.8).

MATLAB's ``jbtest`` does not use the chi-square(2) limit for its p value: it interpolates
in a table of Monte-Carlo critical values and clamps p to [0.001, 0.5] with a warning,
which is why the thesis prints 0.5 and 1.0000e-03. No library reproduces that branch,
so it is written here; the critical values are our own seeded Monte Carlo
(``scripts/make_jb_table.py``, shipped as ``analysis/data/jb_critical_values.csv``).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from typing import Literal

import numpy as np
from scipy import stats
from scipy.interpolate import PchipInterpolator

P_MIN, P_MAX = 0.001, 0.5


@dataclass(frozen=True)
class CriticalValueTable:
    """Upper critical values cv[i, j] = JB quantile 1 - alphas[j] at sample size sizes[i]."""

    sizes: np.ndarray
    alphas: np.ndarray
    values: np.ndarray
    replicates: int


@lru_cache(maxsize=1)
def shipped_table() -> CriticalValueTable:
    """The critical-value table shipped with the package (package data, not user input)."""
    text = resources.files("analysis").joinpath("data/jb_critical_values.csv").read_text()
    header = [ln for ln in text.splitlines() if ln.startswith("#")]
    meta = dict(
        item.split("=", 1) for ln in header for item in ln.lstrip("# ").split() if "=" in item
    )
    lines = [ln for ln in text.splitlines() if ln and not ln.startswith("#")]
    alphas = np.array([float(a) for a in lines[0].split(",")[1:]])
    body = np.array([[float(c) for c in ln.split(",")] for ln in lines[1:]])
    return CriticalValueTable(
        sizes=body[:, 0].astype(int),
        alphas=alphas,
        values=body[:, 1:],
        replicates=int(meta["replicates"]),
    )


def jb_statistic(x: np.ndarray) -> np.ndarray:
    """JB = n/6 (S^2 + (K-3)^2/4) with biased moment estimates, along the last axis."""
    x = np.asarray(x, dtype=float)
    n = x.shape[-1]
    centred = x - x.mean(axis=-1, keepdims=True)
    m2 = (centred**2).mean(axis=-1)
    skew = (centred**3).mean(axis=-1) / m2**1.5
    kurt = (centred**4).mean(axis=-1) / m2**2
    return n / 6 * (skew**2 + (kurt - 3) ** 2 / 4)


def critical_values(n: int, table: CriticalValueTable | None = None) -> np.ndarray:
    """Critical values at every tabulated alpha for size n: pchip in 1/n per alpha column.

    The chi-square(2) quantiles are the row at 1/n = 0, so sizes past the table tend to
    the asymptotic test.
    """
    table = table or shipped_table()
    if n < table.sizes.min():
        raise ValueError(f"n={n} is below the smallest tabulated sample size {table.sizes.min()}")
    inv_n = np.concatenate([[0.0], 1.0 / table.sizes[::-1]])
    limit = stats.chi2.isf(table.alphas, df=2)
    cv = np.vstack([limit, table.values[::-1]])
    return PchipInterpolator(inv_n, cv, axis=0)(1.0 / n)


def p_value(
    statistic: float, n: int, table: CriticalValueTable | None = None
) -> tuple[float, Literal["lower", "upper"] | None]:
    """MATLAB-style p of a JB statistic: pchip of alpha against the critical values at n,
    clamped to [0.001, 0.5]; the second item says which bound was hit, if any."""
    table = table or shipped_table()
    cv = critical_values(n, table)
    # cv falls as alpha rises; invert alpha(cv) by pchip on increasing cv.
    order = np.argsort(cv)
    cv_sorted, alpha_sorted = cv[order], table.alphas[order]
    if statistic <= cv_sorted[0]:
        return P_MAX, "upper"
    if statistic >= cv_sorted[-1]:
        return P_MIN, "lower"
    return float(PchipInterpolator(cv_sorted, alpha_sorted)(statistic)), None


@dataclass(frozen=True)
class JarqueBeraResult:
    """JB statistic, chi-square p, MATLAB-compatible p and its bound flag, and H at alpha.

    ``p_bound`` is "upper" when the true p exceeds 0.5 (printed as 0.5), "lower" when it
    is below 0.001 (printed as 1.0000e-03), and None when p was interpolated.
    """

    statistic: float
    n: int
    p_chi2: float
    p_matlab: float
    p_bound: Literal["lower", "upper"] | None
    alpha: float
    critical_value: float
    h: int


def jarque_bera(
    x: np.ndarray, alpha: float = 0.05, table: CriticalValueTable | None = None
) -> JarqueBeraResult:
    """Jarque-Bera test of x; H = 1 rejects normality at alpha (MATLAB: JB > critical value)."""
    table = table or shipped_table()
    x = np.asarray(x, dtype=float)
    if x.ndim != 1 or not np.all(np.isfinite(x)):
        raise ValueError("x must be a 1-D array of finite values")
    if not table.alphas.min() <= alpha <= table.alphas.max():
        raise ValueError(f"alpha={alpha} outside the tabulated range [{P_MIN}, {P_MAX}]")
    if np.ptp(x) == 0:
        raise ValueError("x is constant: skewness and kurtosis are undefined")
    stat = float(jb_statistic(x))
    cv = critical_values(x.size, table)
    p, bound = p_value(stat, x.size, table)
    crit = float(PchipInterpolator(table.alphas, cv)(alpha))
    return JarqueBeraResult(
        statistic=stat,
        n=x.size,
        p_chi2=float(stats.chi2.sf(stat, df=2)),
        p_matlab=p,
        p_bound=bound,
        alpha=alpha,
        critical_value=crit,
        h=int(stat > crit),
    )
