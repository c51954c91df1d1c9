"""One-way ANOVA in MATLAB ``anova1``'s table and Tukey-Kramer in ``multcompare``'s layout.

Appendix A prints MATLAB's ``anova1`` tables (Source / SS / df / MS / F / Prob>F with
rows Columns / Error / Total); Section 5.7 follows them with a Tukey post-hoc test.
scipy and statsmodels give the F test and Tukey HSD but not these layouts, so the
layout is built here from sums of squares; the tests check the numbers against them.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from itertools import combinations

import numpy as np
import pandas as pd
from scipy import stats

ArrayLike = Sequence[float] | np.ndarray


def _as_groups(groups: Mapping[str, ArrayLike] | Sequence[ArrayLike]) -> dict[str, np.ndarray]:
    items = groups.items() if isinstance(groups, Mapping) else enumerate(groups, start=1)
    out = {str(k): np.asarray(v, dtype=float) for k, v in items}
    if len(out) < 2:
        raise ValueError(f"need at least two groups, got {len(out)}")
    for name, values in out.items():
        if values.ndim != 1 or values.size < 1:
            raise ValueError(f"group {name!r} must be a non-empty 1-D array")
        if not np.all(np.isfinite(values)):
            raise ValueError(f"group {name!r} contains NaN or infinite values")
    if sum(v.size for v in out.values()) <= len(out):
        raise ValueError("no error degrees of freedom: need more observations than groups")
    return out


@dataclass(frozen=True)
class AnovaTable:
    """MATLAB ``anova1`` table: between-groups ("Columns"), Error and Total rows."""

    ss_columns: float
    ss_error: float
    df_columns: int
    df_error: int
    group_names: tuple[str, ...]
    group_means: tuple[float, ...]
    group_sizes: tuple[int, ...]

    @property
    def ss_total(self) -> float:
        return self.ss_columns + self.ss_error

    @property
    def df_total(self) -> int:
        return self.df_columns + self.df_error

    @property
    def ms_columns(self) -> float:
        return self.ss_columns / self.df_columns

    @property
    def ms_error(self) -> float:
        return self.ss_error / self.df_error

    @property
    def f(self) -> float:
        return self.ms_columns / self.ms_error

    @property
    def p(self) -> float:
        return float(stats.f.sf(self.f, self.df_columns, self.df_error))

    def to_frame(self) -> pd.DataFrame:
        """The table as MATLAB prints it (MS, F and p blank where MATLAB leaves them)."""
        return pd.DataFrame(
            {
                "Source": ["Columns", "Error", "Total"],
                "SS": [self.ss_columns, self.ss_error, self.ss_total],
                "df": [self.df_columns, self.df_error, self.df_total],
                "MS": [self.ms_columns, self.ms_error, np.nan],
                "F": [self.f, np.nan, np.nan],
                "Prob>F": [self.p, np.nan, np.nan],
            }
        )


def anova1(groups: Mapping[str, ArrayLike] | Sequence[ArrayLike]) -> AnovaTable:
    """One-way ANOVA of independent groups (MATLAB ``anova1``), unequal sizes allowed."""
    data = _as_groups(groups)
    values = np.concatenate(list(data.values()))
    grand_mean = values.mean()
    means = {k: v.mean() for k, v in data.items()}
    ss_columns = float(sum(v.size * (means[k] - grand_mean) ** 2 for k, v in data.items()))
    ss_error = float(sum(((v - means[k]) ** 2).sum() for k, v in data.items()))
    return AnovaTable(
        ss_columns=ss_columns,
        ss_error=ss_error,
        df_columns=len(data) - 1,
        df_error=values.size - len(data),
        group_names=tuple(data),
        group_means=tuple(float(m) for m in means.values()),
        group_sizes=tuple(v.size for v in data.values()),
    )


@dataclass(frozen=True)
class TukeyKramer:
    """Pairwise Tukey-Kramer comparisons in ``multcompare``'s column order."""

    table: pd.DataFrame
    alpha: float
    ms_error: float
    df_error: int

    def to_frame(self) -> pd.DataFrame:
        return self.table.copy()


def tukey_kramer(
    groups: Mapping[str, ArrayLike] | Sequence[ArrayLike], alpha: float = 0.05
) -> TukeyKramer:
    """Tukey-Kramer simultaneous intervals and p values for every pair of groups.

    For groups i < j: difference = mean_i - mean_j, standard error
    sqrt(MSE/2 (1/n_i + 1/n_j)), limits difference -/+ q(1-alpha; k, df_E) * se, and
    p = P(Q > |difference| / se) for the studentized range Q (MATLAB ``multcompare``
    with ``CType='tukey-kramer'``).
    """
    if not 0 < alpha < 1:
        raise ValueError(f"alpha must be in (0, 1), got {alpha}")
    data = _as_groups(groups)
    table = anova1(data)
    k, df = len(data), table.df_error
    q_crit = float(stats.studentized_range.ppf(1 - alpha, k, df))
    names = list(data)
    rows = []
    for (a, name_a), (b, name_b) in combinations(enumerate(names, start=1), 2):
        xa, xb = data[name_a], data[name_b]
        diff = xa.mean() - xb.mean()
        se = np.sqrt(table.ms_error / 2 * (1 / xa.size + 1 / xb.size))
        rows.append(
            {
                "i": a,
                "j": b,
                "group_i": name_a,
                "group_j": name_b,
                "lower": diff - q_crit * se,
                "difference": diff,
                "upper": diff + q_crit * se,
                "p": float(stats.studentized_range.sf(abs(diff) / se, k, df)),
            }
        )
    return TukeyKramer(table=pd.DataFrame(rows), alpha=alpha, ms_error=table.ms_error, df_error=df)
