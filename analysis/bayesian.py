"""Bayesian comparison of two conditions with a region of practical equivalence (ROPE).

The thesis compares the model with the human wizard by the Bayesian correlated t-test of
Benavoli et al. (baycomp): the posterior of the mean difference is a Student t with n-1
degrees of freedom, and the probabilities that it lies below -rope, inside [-rope, rope]
or above +rope are read off its distribution function. Every convention the thesis leaves
implicit is a parameter here.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
from baycomp import CorrelatedTTest
from scipy import stats

Normalisation = Literal["max", "fixed", "none"]


@dataclass(frozen=True)
class RopeComparison:
    """Posterior of mean(y - x) and the probabilities either side of and inside the ROPE."""

    mean: float
    scale: float
    df: int
    rope: float
    p_below: float  # P(y - x < -rope)
    p_rope: float
    p_above: float  # P(y - x > +rope)

    def higher_lower(self, of_y: bool) -> tuple[float, float]:
        """(P(higher than the other by more than the ROPE), P(lower by more)) of y's side
        (of_y) or of x's: the posterior is of y - x, so x's are y's the other way round."""
        return (self.p_above, self.p_below) if of_y else (self.p_below, self.p_above)


def normalise(x: np.ndarray, y: np.ndarray, how: Normalisation, divisor: float | None = None):
    """Both samples divided by the maximum over both ('max', as the thesis's text says), by
    a fixed divisor ('fixed'), or left alone ('none')."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    if how == "max":
        scale = max(x.max(), y.max())
    elif how == "fixed":
        if not divisor:
            raise ValueError("normalisation 'fixed' needs a non-zero divisor")
        scale = divisor
    elif how == "none":
        scale = 1.0
    else:
        raise ValueError(f"normalisation must be 'max', 'fixed' or 'none', got {how!r}")
    return x / scale, y / scale


def correlated_ttest(x: np.ndarray, y: np.ndarray, rope: float, runs: int = 1) -> RopeComparison:
    """baycomp's correlated t-test of y - x (Nadeau-Bengio variance correction with
    n / runs folds), with its posterior parameters."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    mean, var, df = CorrelatedTTest.compute_statistics(x, y, runs)
    probabilities = CorrelatedTTest.probs(x, y, rope=rope, runs=runs)
    if rope == 0:  # baycomp returns only the two tails when there is no ROPE
        (p_below, p_above), p_rope = probabilities, 0.0
    else:
        p_below, p_rope, p_above = probabilities
    return RopeComparison(
        mean=float(mean),
        scale=float(np.sqrt(var)),
        df=int(df),
        rope=float(rope),
        p_below=float(p_below),
        p_rope=float(p_rope),
        p_above=float(p_above),
    )


@dataclass(frozen=True)
class InvertedPosterior:
    """The Student t posterior (location, scale, df) that gives two printed tails."""

    mean: float
    scale: float
    df: int


def posterior_from_tails(p_below: float, p_above: float, rope: float, df: int) -> InvertedPosterior:
    """The posterior of mean(y - x) whose tails beyond -rope and +rope are p_below and
    p_above: a Student t with df degrees of freedom has two free parameters, and its two
    tails fix them (t quantiles a = T^-1(p_below), b = T^-1(1 - p_above): the scale is
    2 rope / (b - a) and the mean rope - b scale). How a printed Bayesian row is read back
    into the mean difference its data must have had, and from there their rescaling."""
    if not (0 < p_below < 1 and 0 < p_above < 1) or p_below + p_above >= 1 or rope <= 0:
        raise ValueError(
            f"tails {p_below:g} and {p_above:g} beyond a ROPE of {rope:g}: expected two "
            "probabilities in (0, 1) summing below 1 and a positive ROPE"
        )
    low = stats.t.ppf(p_below, df)
    high = stats.t.isf(p_above, df)
    scale = 2 * rope / (high - low)
    return InvertedPosterior(mean=float(rope - high * scale), scale=float(scale), df=int(df))
