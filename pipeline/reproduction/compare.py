"""Put each number the thesis reports beside the number recomputed from the input data.

Whether a number matches is `pipeline.reproduction.match`'s rule. ``kind`` says what
an agreement is worth: ``by-construction`` when the synthetic cohort was calibrated to
that number (no evidence), ``data`` otherwise (evidence only when the data is real), and
``setting`` for a value the config sets and a table merely prints (the ROPE half-widths of
Tables 5.10 and 6.8): shown beside the printed value with verdict ``setting``, never a match.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

import numpy as np
import pandas as pd

from pipeline.constants import HRC_CONDITIONS
from pipeline.reproduction.match import agrees, by_truncation, tolerance

ALL_ROWS = "*"  # in by_construction: every row of the table
SETTING_COLUMNS = {"rope": "bayes.rope"}  # table columns that print a config value: its key
COLUMNS = [
    "table",
    "row",
    "column",
    "printed",
    "status",
    "reported",
    "recomputed",
    "difference",
    "tolerance",
    "verdict",
    "truncated",
    "kind",
]


def compare(
    reported: pd.DataFrame,
    table: str,
    values: pd.DataFrame,
    by_construction: Iterable[str | tuple[str, str]] = (),
) -> pd.DataFrame:
    """One row per reported cell of ``table`` the built values cover; verdict match /
    differs / not-reported. `by_construction` names the cells the input fixes: a row's
    measure (every column of its rows), a (measure, column) pair, or ALL_ROWS."""
    rows = reported[reported["table"] == table]
    merged = rows.merge(values, on=["row", "column"], how="left")
    constructed = set(by_construction)
    out = []
    for r in merged.itertuples(index=False):
        cut = False
        readable = not pd.isna(r.value_x)
        recomputed = float(r.value_y) if not pd.isna(r.value_y) else np.nan
        reported_value = float(r.value_x) if readable else np.nan
        tol = tolerance(r.printed, r.status, r.value_x, r.column) if readable else np.nan
        difference = recomputed - reported_value
        setting = r.column in SETTING_COLUMNS
        if setting:
            verdict = "setting" if not np.isnan(recomputed) else "not-recomputed"
        elif not readable:
            verdict = "not-reported"
        elif np.isnan(recomputed):
            verdict = "not-recomputed"
        else:
            bound = getattr(r, "bound", "")
            ok = agrees(reported_value, r.printed, r.column, bound, tol, recomputed)
            cut = not ok and by_truncation(table, reported_value, tol, recomputed)
            verdict = "match" if ok or cut else "differs"
        out.append(
            {
                "table": table,
                "row": r.row,
                "column": r.column,
                "printed": r.printed if not pd.isna(r.printed) else "",
                "status": r.status,
                "reported": reported_value,
                "recomputed": recomputed,
                "difference": difference,
                "tolerance": tol,
                "verdict": verdict,
                "truncated": cut,
                "kind": "setting"
                if setting
                else "by-construction"
                if _fixed(constructed, r.row, r.column)
                else "data",
            }
        )
    frame = pd.DataFrame(out, columns=COLUMNS)
    # numbers of this table that its values do not cover (e.g. running-text F values beside
    # interview counts) are left to the ledger, which lists them once
    return frame[frame["verdict"] != "not-recomputed"].reset_index(drop=True)


def _fixed(constructed: set, row: str, column: str) -> bool:
    measure = row.split("/")[0]
    return bool({ALL_ROWS, measure, (measure, column)} & constructed)


OBJECTIVE = ("completion_time", "robot_task_share", "conflicts")


def calibrated_rows(
    targets: Mapping,
    table: str,
    simulated: tuple[str, ...] = (),
    entry: Mapping | None = None,
) -> set[str | tuple[str, str]]:
    """Cells of `table` the synthetic cohort reproduces by construction (see `compare`).

    `targets` is the synthetic calibration targets file. Fixed by it are: the rows
    (measures, interview questions) of target entries that name that table, or the rows
    such an entry lists, or every row where it lists the table among whole_tables; the
    (row, column) cells an entry lists for the table under `also`; and,
    for the registry `entry` that builds the table, what follows from a calibrated
    measure's per-condition means and SDs alone (`_fixed_by_moments`). The objective
    measures of the `simulated` experiments come from closed-loop sessions instead, which
    are data, not calibration."""

    def walk(node: Mapping, section: str | None = None):
        for key, value in node.items():
            if not isinstance(value, Mapping):
                continue
            if section in simulated and key in OBJECTIVE:
                continue
            if value.get("table") == table:
                yield from value.get("rows", [key])
            yield from (tuple(cell) for cell in value.get("also", {}).get(table, ()))
            if table in value.get("whole_tables", ()):
                yield ALL_ROWS
            yield from walk(value, section or key)

    return set(walk(targets)) | _fixed_by_moments(targets, simulated, entry or {})


def _fixed_by_moments(targets: Mapping, simulated: tuple[str, ...], entry: Mapping) -> set:
    """What an exhibit computes from calibrated measures that their calibration fixes.

    - a one-way ANOVA table of one measure (Appendix A): its SS, MS, F and p follow from
      the per-condition means and SDs;
    - Cohen's d with the pooled SD (Tables 5.1, 5.3, 5.6, 5.8) follows from them too;
    - a Jarque-Bera row follows only from a measure pinned as a histogram (every value
      given, as Table 5.13 pins Experiment 2's conflicts); a measure calibrated to a mean
      and an SD keeps the sample's skewness and kurtosis free, so its JB rows can fail.
    """
    experiment = entry.get("experiment")
    spec = (targets.get(experiment) or {}) if experiment else {}
    calibrated = [
        m
        for m in entry.get("measures", [])
        if m in spec and not (experiment in simulated and m in OBJECTIVE)
    ]
    builder = entry.get("builder")
    if builder == "anova" and len(entry.get("measures", [])) == 1 and calibrated:
        return {ALL_ROWS}
    if builder != "normality_effect":
        return set()
    fixed: set = set()
    for measure in calibrated:
        pinned = all(isinstance(spec[measure].get(c), Mapping) for c in HRC_CONDITIONS[experiment])
        fixed.add(measure if pinned else (measure, "cohen_d"))
    return fixed


def read_reported(path) -> pd.DataFrame:
    """data/reported/*.csv as strings, with value parsed where readable."""
    frame = pd.read_csv(path, dtype=str, keep_default_na=False)
    frame["value"] = pd.to_numeric(frame["value"].replace("", np.nan))
    return frame
