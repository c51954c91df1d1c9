"""Checks of reported statistics against each other (the idea of statcheck, widened).

Each function recomputes a statistic from other reported summaries: p from F and df; a
two-group ANOVA table from means, SDs and n (sample or population SD); Cohen's d from
means and SDs, and the within-subject correlation a d_z would imply; the counts behind a
difference-of-proportion z. They take plain numbers and return plain numbers, so the
ledger can evaluate them at the ends of each input's rounding interval.
"""

from __future__ import annotations

from itertools import product

import numpy as np
from scipy import special

from analysis.proportions import difference_of_proportions


def p_from_f(f: float, df1: int, df2: int) -> float:
    """Upper-tail p of an F statistic: the function `scipy.stats.f.sf` evaluates, called
    directly (the ledger evaluates it some 35,000 times, at 0.2 ms each through the
    distribution object's argument checks)."""
    return 1.0 if f < 0 else float(special.fdtrc(df1, df2, f))


def anova_from_summary(
    means: tuple[float, ...], sds: tuple[float, ...], ns: tuple[int, ...], sd_ddof: int = 1
) -> dict[str, float]:
    """One-way ANOVA table from group means, SDs and sizes.

    ``sd_ddof=1`` reads the SDs as sample SDs (n-1), ``0`` as population SDs (n).
    """
    means, sds, ns = (np.asarray(v, dtype=float) for v in (means, sds, ns))
    grand = (ns * means).sum() / ns.sum()
    ss_columns = float((ns * (means - grand) ** 2).sum())
    ss_error = float(((ns - sd_ddof) * sds**2).sum())
    df_columns, df_error = len(means) - 1, int(ns.sum()) - len(means)
    f = (ss_columns / df_columns) / (ss_error / df_error)
    return {
        "SS_Columns": ss_columns,
        "SS_Error": ss_error,
        "SS_Total": ss_columns + ss_error,
        "df_Columns": df_columns,
        "df_Error": df_error,
        "df_Total": df_columns + df_error,
        "MS_Columns": ss_columns / df_columns,
        "MS_Error": ss_error / df_error,
        "F": f,
        "p": p_from_f(f, df_columns, df_error),
    }


def pooled_d(m1: float, s1: float, n1: int, m2: float, s2: float, n2: int) -> float:
    """Cohen's d with the pooled SD (n-1 weights), unsigned."""
    pooled = np.sqrt(((n1 - 1) * s1**2 + (n2 - 1) * s2**2) / (n1 + n2 - 2))
    return float(abs(m1 - m2) / pooled)


def d_from_f(f: float, n1: int, n2: int) -> float:
    """Pooled-SD d of two groups from their ANOVA F: F = d^2 n1 n2 / (n1 + n2)."""
    return float(np.sqrt(f * (n1 + n2) / (n1 * n2)))


def implied_correlation(d_z: float, mean_difference: float, s1: float, s2: float) -> float:
    """Within-subject correlation r for which a paired d_z equals the reported value:
    SD(diff)^2 = s1^2 + s2^2 - 2 r s1 s2 with SD(diff) = |mean difference| / d_z.
    |r| > 1 means no paired data could give that d_z."""
    sd_diff = abs(mean_difference) / d_z
    return float((s1**2 + s2**2 - sd_diff**2) / (2 * s1 * s2))


def counts_from_z(z: float, n1: int, n2: int, tolerance: float) -> list[tuple[int, int]]:
    """All count pairs (c1 of n1, c2 of n2) whose Eq 5.1 z lies within tolerance of z."""
    found = []
    for c1, c2 in product(range(n1 + 1), range(n2 + 1)):
        if 0 < c1 + c2 < n1 + n2:
            if abs(difference_of_proportions(c1, n1, c2, n2).z - z) <= tolerance:
                found.append((c1, c2))
    return found


def counts_from_z_categories(
    zs: list[float], n1: int, n2: int, tolerance: float
) -> list[tuple[tuple[int, int], ...]]:
    """Count pairs for mutually exclusive categories that exhaust both samples (each
    condition's counts sum to its n), every category's z within tolerance (Table 5.12-5.13)."""
    options = [counts_from_z(z, n1, n2, tolerance) for z in zs]
    return [
        combo
        for combo in product(*options)
        if sum(c[0] for c in combo) == n1 and sum(c[1] for c in combo) == n2
    ]
