"""Cohen's d for two conditions, with the denominator named (Tables 5.1, 5.3, 5.6, 5.8).

The thesis prints "Cohen d effect size" without saying which denominator it used, and
its participants saw both conditions, so both the between-groups d (pooled SD) and the
paired d_z (SD of the differences) are offered, each labelled.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class EffectSize:
    """An effect size and the name of the standardiser it divides by."""

    value: float
    kind: str
    denominator: str
    n: tuple[int, ...]


def _vector(x: Sequence[float] | np.ndarray, name: str) -> np.ndarray:
    arr = np.asarray(x, dtype=float)
    if arr.ndim != 1 or arr.size < 2 or not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be a 1-D array of at least 2 finite values")
    return arr


def pooled_sd(x: Sequence[float] | np.ndarray, y: Sequence[float] | np.ndarray) -> float:
    """sqrt(((n1-1)s1^2 + (n2-1)s2^2)/(n1+n2-2)): the SD Cohen's d divides by."""
    a, b = _vector(x, "x"), _vector(y, "y")
    pooled_var = ((a.size - 1) * a.var(ddof=1) + (b.size - 1) * b.var(ddof=1)) / (
        a.size + b.size - 2
    )
    return float(np.sqrt(pooled_var))


def cohens_d(x: Sequence[float] | np.ndarray, y: Sequence[float] | np.ndarray) -> EffectSize:
    """(mean x - mean y) / pooled SD (see pooled_sd)."""
    a, b = _vector(x, "x"), _vector(y, "y")
    return EffectSize(
        value=float((a.mean() - b.mean()) / pooled_sd(a, b)),
        kind="d",
        denominator="pooled SD (n-1 weights)",
        n=(a.size, b.size),
    )


def cohens_dz(x: Sequence[float] | np.ndarray, y: Sequence[float] | np.ndarray) -> EffectSize:
    """Paired d_z = mean(x - y) / SD(x - y) (ddof=1); x and y are matched by position."""
    a, b = _vector(x, "x"), _vector(y, "y")
    if a.size != b.size:
        raise ValueError(f"paired samples need equal sizes, got {a.size} and {b.size}")
    diff = a - b
    return EffectSize(
        value=float(diff.mean() / diff.std(ddof=1)),
        kind="d_z",
        denominator="SD of paired differences",
        n=(a.size,),
    )
