"""Builders of the Chapter 5 / Appendix A tables from per-participant measures.

Each builder returns a ``BuiltTable``: ``display`` in the thesis's layout (strings,
formatted as the thesis prints them) and ``values``, the same numbers long and unrounded,
keyed like ``data/reported/chapter5.csv`` (row, column) so they can be compared.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from decimal import ROUND_HALF_UP, Decimal

import numpy as np
import pandas as pd

from analysis import anova1, cohens_d, cohens_dz, jarque_bera, tukey_kramer
from pipeline.constants import CONDITION_LABELS, HRC_CONDITIONS, MEASURE_DECIMALS, MEASURE_LABELS
from pipeline.hrc_measures import paired_values


@dataclass(frozen=True)
class BuiltTable:
    display: pd.DataFrame
    values: pd.DataFrame
    notes: tuple[str, ...] = ()


def _long(records: list[tuple[str, str, float]]) -> pd.DataFrame:
    return pd.DataFrame(records, columns=["row", "column", "value"])


def format_fixed(value: float, decimals: int) -> str:
    """Round half up from the shortest decimal form, as a person writes 0.725 -> 0.73
    (binary floats and Python's half-even rounding would print 0.72)."""
    quantum = Decimal(1).scaleb(-decimals)
    return str(Decimal(repr(float(value))).quantize(quantum, rounding=ROUND_HALF_UP))


def format_p(p: float, bound: str | None = None) -> str:
    """MATLAB-style p: 4 decimals, the clamps as the thesis prints them (0.5, 1.0000e-03)."""
    if bound == "upper":
        return "0.5"
    if bound == "lower":
        return "1.0000e-03"
    return f"{p:.4f}" if p >= 1e-4 else f"{p:.4e}"


def normality_effect(
    measures: pd.DataFrame, experiment: str, items: list[str], alpha: float
) -> BuiltTable:
    """Tables 5.1, 5.3, 5.6, 5.8: JB H and p per condition, Cohen's d per measure."""
    labels = CONDITION_LABELS[experiment]
    rows, records = [], []
    for measure in items:
        wide = paired_values(measures, experiment, measure)
        first, second = (wide[c].to_numpy() for c in wide.columns)
        d, dz = cohens_d(first, second), cohens_dz(first, second)
        records.append((measure, "cohen_d", abs(d.value)))
        for k, condition in enumerate(wide.columns):
            jb = jarque_bera(wide[condition].to_numpy(), alpha=alpha)
            records += [
                (f"{measure}/{condition}", "jb_h", jb.h),
                (f"{measure}/{condition}", "jb_p", jb.p_matlab),
            ]
            rows.append(
                {
                    "Measure": MEASURE_LABELS[measure] if k == 0 else "",
                    "Condition": labels[condition],
                    "JB test H": str(jb.h),
                    "JB test p": format_p(jb.p_matlab, jb.p_bound),
                    "Cohen d effect size": f"{abs(d.value):.4f}" if k == 0 else "",
                    "JB statistic": f"{jb.statistic:.4f}",
                    "p (chi-square)": f"{jb.p_chi2:.4f}",
                    "d (signed)": f"{d.value:.4f}" if k == 0 else "",
                    "d_z (paired)": f"{dz.value:.4f}" if k == 0 else "",
                }
            )
    names = list(labels.values())
    notes = (
        f"JB p is MATLAB-jbtest-compatible (interpolated Monte-Carlo critical values, clamped to "
        f"[0.001, 0.5]); H = 1 rejects normality at alpha = {alpha}. 'p (chi-square)' is the "
        "asymptotic p.",
        f"Cohen d effect size: |d| with the pooled SD (n-1 weights); 'd (signed)' is "
        f"{names[0]} minus {names[1]}; d_z divides the mean paired difference by its SD.",
    )
    return BuiltTable(pd.DataFrame(rows), _long(records), notes)


def descriptives(
    measures: pd.DataFrame, experiment: str, items: list[str], alpha: float
) -> BuiltTable:
    """Tables 5.2, 5.4, 5.7, 5.9: mean (STD=sd) per measure and condition."""
    labels = CONDITION_LABELS[experiment]
    rows, records = [], []
    for measure in items:
        wide = paired_values(measures, experiment, measure)
        dm, ds = MEASURE_DECIMALS[measure]
        row = {"Measure": MEASURE_LABELS[measure]}
        for condition in wide.columns:
            mean, sd = wide[condition].mean(), wide[condition].std(ddof=1)
            records += [(measure, f"{condition}/mean", mean), (measure, f"{condition}/sd", sd)]
            row[labels[condition]] = f"{format_fixed(mean, dm)} (STD={format_fixed(sd, ds)})"
        rows.append(row)
    notes = (f"Per-participant values, n = {len(wide)} per condition; STD with n-1.",)
    return BuiltTable(pd.DataFrame(rows), _long(records), notes)


def anova(measures: pd.DataFrame, experiment: str, items: list[str], alpha: float) -> BuiltTable:
    """Tables A.1-A.16: MATLAB ``anova1`` table of one measure, conditions as groups."""
    (measure,) = items
    wide = paired_values(measures, experiment, measure)
    groups = {c: wide[c].to_numpy() for c in wide.columns}
    table = anova1(groups).to_frame()
    tukey = tukey_kramer(groups, alpha=alpha).table.iloc[0]
    keys = {"Prob>F": "p"}
    records = [
        (r["Source"], keys.get(col, col), float(r[col]))
        for _, r in table.iterrows()
        for col in ("SS", "df", "MS", "F", "Prob>F")
        if not np.isnan(r[col])
    ]
    display = table.copy()
    for col in ("SS", "MS", "F", "Prob>F"):
        display[col] = [("" if np.isnan(v) else f"{v:.6g}") for v in table[col]]
    display["df"] = table["df"].astype(int).astype(str)
    labels = CONDITION_LABELS[experiment]
    notes = (
        "One-way ANOVA treating the two conditions as independent groups, as the thesis did "
        "(each participant saw both conditions).",
        f"Tukey-Kramer post-hoc, {labels[tukey.group_i]} minus {labels[tukey.group_j]}: "
        f"difference {tukey.difference:.6g}, {100 * (1 - alpha):g}% interval "
        f"[{tukey.lower:.6g}, {tukey.upper:.6g}], p = {tukey.p:.6g}.",
    )
    return BuiltTable(display, _long(records), notes)


BUILDERS: Mapping[str, Callable[..., BuiltTable]] = {
    "normality_effect": normality_effect,
    "descriptives": descriptives,
    "anova": anova,
}


def build(entry: Mapping, measures: pd.DataFrame, alpha: float) -> BuiltTable:
    """Build one registry entry."""
    experiment = entry["experiment"]
    if experiment not in HRC_CONDITIONS:
        raise ValueError(f"unknown experiment {experiment!r} in registry entry {entry['id']}")
    return BUILDERS[entry["builder"]](measures, experiment, list(entry["measures"]), alpha)
