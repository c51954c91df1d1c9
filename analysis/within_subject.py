"""What the within-subject design calls for (Chapter 5): each participant saw both
conditions, so the paired tests below are the robustness columns beside the thesis's
between-groups one-way ANOVA. Thin wrappers over scipy and statsmodels with tidy results.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy import stats
from statsmodels.stats.anova import AnovaRM
from statsmodels.stats.multitest import multipletests
from statsmodels.stats.weightstats import ttost_paired

from analysis.anova import anova1


@dataclass(frozen=True)
class PairedComparison:
    """One measure, two conditions, matched participants."""

    n: int
    mean_difference: float
    anova_f: float  # the thesis's test: independent groups, df (1, 2n-2)
    anova_p: float
    t: float  # paired t, df n-1
    t_p: float
    wilcoxon_w: float
    wilcoxon_p: float
    rm_f: float  # repeated-measures ANOVA, df (1, n-1)
    rm_p: float
    tost_bound: float
    tost_p: float  # equivalence within [-bound, +bound] (raw units)


def paired_comparison(x: np.ndarray, y: np.ndarray, bound: float) -> PairedComparison:
    """Thesis ANOVA, paired t, Wilcoxon signed-rank, RM-ANOVA and paired TOST of x - y."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    if x.shape != y.shape or x.ndim != 1 or x.size < 3:
        raise ValueError("x and y must be matched 1-D samples of at least 3 participants")
    if bound <= 0:
        raise ValueError(f"equivalence bound must be positive, got {bound}")
    between = anova1([x, y])
    paired = stats.ttest_rel(x, y)
    wilcoxon = stats.wilcoxon(x, y)
    long = pd.DataFrame(
        {
            "subject": np.tile(np.arange(x.size), 2),
            "condition": np.repeat(["x", "y"], x.size),
            "value": np.concatenate([x, y]),
        }
    )
    rm = AnovaRM(long, depvar="value", subject="subject", within=["condition"]).fit().anova_table
    tost_p = ttost_paired(x, y, -bound, bound)[0]
    return PairedComparison(
        n=x.size,
        mean_difference=float((x - y).mean()),
        anova_f=between.f,
        anova_p=between.p,
        t=float(paired.statistic),
        t_p=float(paired.pvalue),
        wilcoxon_w=float(wilcoxon.statistic),
        wilcoxon_p=float(wilcoxon.pvalue),
        rm_f=float(rm["F Value"].iloc[0]),
        rm_p=float(rm["Pr > F"].iloc[0]),
        tost_bound=float(bound),
        tost_p=float(tost_p),
    )


def holm(p_values: list[float]) -> np.ndarray:
    """Holm-adjusted p values across a family of tests."""
    return multipletests(np.asarray(p_values, dtype=float), method="holm")[1]
