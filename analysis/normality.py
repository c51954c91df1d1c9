"""Jarque-Bera normality test with a MATLAB-``jbtest``-compatible p value (Tables 5.1-5.8).

MATLAB's ``jbtest`` does not use the chi-square(2) limit for its p value: it interpolates
in a table of Monte-Carlo critical values (17 alphas by 33 sample sizes) and clamps p to
[0.001, 0.5] with a warning, which is why the thesis prints 0.5 and 1.0000e-03. No library
reproduces that rule, so it is written here, step for step; the critical values are our own
seeded Monte Carlo on MATLAB's grid (``scripts/make_jb_table.py``, shipped with their
standard errors in ``analysis/data/``).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from typing import Literal

import numpy as np
from scipy import optimize, stats
from scipy.interpolate import PchipInterpolator

P_MIN, P_MAX = 0.001, 0.5
# MATLAB jbtest's grid: logspace(-3, -1, 10) plus the common levels, and its sample sizes
# (the table's last row, n = Inf, is chi2inv(1 - alpha, 2) and is not simulated).
MATLAB_ALPHAS: tuple[float, ...] = tuple(
    sorted({*np.logspace(-3, -1, 10).tolist(), 0.01, 0.025, 0.05, 0.15, 0.2, 0.25, 0.5})
)
MATLAB_SIZES: tuple[int, ...] = (
    *(3, 4, 5),
    *range(10, 51, 5),
    *range(60, 101, 10),
    *(125, 150, 175, 200, 250, 300, 400, 500, 800),
    *range(1000, 2001, 200),
)


@dataclass(frozen=True)
class CriticalValueTable:
    """Upper critical values cv[i, j] = JB quantile 1 - alphas[j] at sample size sizes[i],
    simulated with replicates[i] samples; se[i, j] is each value's Monte-Carlo error."""

    sizes: np.ndarray
    alphas: np.ndarray
    values: np.ndarray
    replicates: np.ndarray
    se: np.ndarray


def _read_grid(name: str) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """(alphas, sizes, replicates, body) of one of the shipped CSV grids."""
    text = resources.files("analysis").joinpath(f"data/{name}").read_text()
    lines = [ln for ln in text.splitlines() if ln and not ln.startswith("#")]
    alphas = np.array([float(a) for a in lines[0].split(",")[2:]])
    body = np.array([[float(c) for c in ln.split(",")] for ln in lines[1:]])
    return alphas, body[:, 0].astype(int), body[:, 1].astype(int), body[:, 2:]


@lru_cache(maxsize=1)
def shipped_table() -> CriticalValueTable:
    """The critical-value table shipped with the package (package data, not user input)."""
    alphas, sizes, replicates, values = _read_grid("jb_critical_values.csv")
    _, _, _, se = _read_grid("jb_critical_values_se.csv")
    return CriticalValueTable(sizes, alphas, values, replicates, se)


def jb_statistic(x: np.ndarray) -> np.ndarray:
    """JB = n/6 (S^2 + (K-3)^2/4) with biased moment estimates, along the last axis."""
    x = np.asarray(x, dtype=float)
    n = x.shape[-1]
    centred = x - x.mean(axis=-1, keepdims=True)
    squared = centred * centred  # products, not powers: pow() is several times slower
    # einsum sums the products without a temporary array: a third faster than (a * b).mean()
    m2 = squared.mean(axis=-1)
    m3 = np.einsum("...i,...i->...", squared, centred) / n
    m4 = np.einsum("...i,...i->...", squared, squared) / n
    return n / 6 * (m3 * m3 / (m2 * m2 * m2) + (m4 / (m2 * m2) - 3) ** 2 / 4)


def critical_values(n: int, table: CriticalValueTable | None = None) -> np.ndarray:
    """The row of critical values at size n, one per tabulated alpha (MATLAB's ``CVtbl``):
    pchip in 1/n through the simulated rows and the chi-square(2) row at 1/n = 0."""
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
    """MATLAB ``jbtest``'s p: the alpha at which the pchip of the row over alpha equals the
    statistic (a root in the bracketing interval), clamped to [0.001, 0.5]. The second item
    says which bound was hit, if any."""
    table = table or shipped_table()
    cv = critical_values(n, table)
    if statistic < cv[-1]:  # the smallest critical value sits at the largest alpha
        return P_MAX, "upper"
    if statistic > cv[0]:
        return P_MIN, "lower"
    if statistic == cv[0]:
        return P_MIN, None
    spline = PchipInterpolator(table.alphas, cv)
    i = int(np.argmax(statistic > cv))  # first alpha whose critical value the statistic passes
    root = optimize.brentq(
        lambda a: spline(a) - statistic, table.alphas[i - 1], table.alphas[i], xtol=1e-15
    )
    return float(root), None


def p_standard_error(p: float, n: int, table: CriticalValueTable | None = None) -> float:
    """Monte-Carlo standard error of a tabulated p, sqrt(p (1 - p) / N), with N the fewest
    replicates among the rows that bracket n (the rows pchip leans on most)."""
    table = table or shipped_table()
    upper = np.searchsorted(table.sizes, n)
    rows = table.replicates[max(upper - 1, 0) : upper + 1]
    return float(np.sqrt(p * (1 - p) / rows.min()))


@dataclass(frozen=True)
class JarqueBeraResult:
    """JB statistic, chi-square p, MATLAB-compatible p and its bound flag, and H at alpha.

    ``p_bound`` is "upper" when the true p exceeds 0.5 (printed as 0.5), "lower" when it
    is below 0.001 (printed as 1.0000e-03), and None when p was interpolated.
    ``p_mc_se`` is the Monte-Carlo standard error the critical-value table gives that p.
    """

    statistic: float
    n: int
    p_chi2: float
    p_matlab: float
    p_bound: Literal["lower", "upper"] | None
    p_mc_se: float
    alpha: float
    critical_value: float
    h: int


def jarque_bera(
    x: np.ndarray, alpha: float = 0.05, table: CriticalValueTable | None = None
) -> JarqueBeraResult:
    """Jarque-Bera test of x as MATLAB's ``jbtest(x, alpha)``: NaNs are ignored, H = 1 rejects
    normality at alpha (JB above the critical value). Two values give MATLAB's constant
    answer (JB = 1/3, p = 1, H = 0); a constant sample has no skewness or kurtosis (MATLAB's
    JB is 0/0 = NaN there) and raises."""
    table = table or shipped_table()
    x = np.asarray(x, dtype=float)
    if x.ndim != 1:
        raise ValueError("x must be a 1-D array")
    x = x[~np.isnan(x)]
    if not np.all(np.isfinite(x)):
        raise ValueError("x holds an infinite value")
    if x.size < 2:
        raise ValueError(f"x has {x.size} non-missing values; the JB test needs at least 2")
    if not table.alphas.min() <= alpha <= table.alphas.max():
        raise ValueError(f"alpha={alpha} outside the tabulated range [{P_MIN}, {P_MAX}]")
    if x.size == 2:  # JB is 1/3 for any two distinct values; jbtest answers without its table
        return JarqueBeraResult(
            1 / 3, 2, float(stats.chi2.sf(1 / 3, df=2)), 1.0, None, 0.0, alpha, np.nan, 0
        )
    if np.ptp(x) == 0:
        raise ValueError("x is constant: skewness and kurtosis are 0/0 (MATLAB's JB is NaN)")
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
        p_mc_se=p_standard_error(p, x.size, table),
        alpha=alpha,
        critical_value=crit,
        h=int(stat > crit),
    )
