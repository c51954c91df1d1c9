"""Appendix A's ANOVA tables (A.1-A.16), one measure each. Builder signature as in
``pipeline.exhibits.build``.
"""

from __future__ import annotations

from collections.abc import Mapping

import pandas as pd

from analysis import anova1, tukey_kramer
from pipeline.constants import CONDITION_LABELS
from pipeline.exhibits.table import BuiltTable, anova_display, anova_records, long_values
from pipeline.measures.hrc import paired_values


def anova(
    measures: pd.DataFrame,
    experiment: str,
    items: list[str],
    alpha: float,
    precision: Mapping[str, str],
) -> BuiltTable:
    """Tables A.1-A.16: MATLAB ``anova1`` table of one measure, conditions as groups,
    each column printed at the registry's precision."""
    (measure,) = items
    wide = paired_values(measures, experiment, measure)
    groups = {c: wide[c].to_numpy() for c in wide.columns}
    table = anova1(groups).to_frame()
    tukey = tukey_kramer(groups, alpha=alpha).table.iloc[0]
    records = anova_records(table)
    display = anova_display(table, precision)
    labels = CONDITION_LABELS[experiment]
    notes = (
        "One-way ANOVA treating the two conditions as independent groups, as the thesis did "
        "(each participant saw both conditions).",
        f"Tukey-Kramer post-hoc, {labels[tukey.group_i]} minus {labels[tukey.group_j]}: "
        f"difference {tukey.difference:.6g}, {100 * (1 - alpha):g}% interval "
        f"[{tukey.lower:.6g}, {tukey.upper:.6g}], p = {tukey.p:.6g}.",
    )
    return BuiltTable(display, long_values(records), notes)
