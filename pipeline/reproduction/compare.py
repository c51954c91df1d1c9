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

from pipeline.reproduction.match import agrees, by_truncation, tolerance

ALL_ROWS = "*"  # in by_construction_rows: every row of the table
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
    by_construction_rows: Iterable[str] = (),
) -> pd.DataFrame:
    """One row per reported cell of ``table`` the built values cover; verdict match /
    differs / not-reported."""
    rows = reported[reported["table"] == table]
    merged = rows.merge(values, on=["row", "column"], how="left")
    constructed = set(by_construction_rows)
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
                if ALL_ROWS in constructed or r.row.split("/")[0] in constructed
                else "data",
            }
        )
    frame = pd.DataFrame(out, columns=COLUMNS)
    # numbers of this table that its values do not cover (e.g. running-text F values beside
    # interview counts) are left to the ledger, which lists them once
    return frame[frame["verdict"] != "not-recomputed"].reset_index(drop=True)


OBJECTIVE = ("completion_time", "robot_task_share", "conflicts")


def calibrated_rows(
    targets: Mapping,
    table: str,
    simulated: tuple[str, ...] = (),
    anova_of: tuple[str, str] | None = None,
) -> set[str]:
    """Rows (measures, interview questions) whose numbers in `table` the synthetic cohort
    reproduces by construction: the keys of target entries that name that table, or the
    rows such an entry lists, or every row where it lists the table among whole_tables;
    and every row of a one-way ANOVA table of one measure (`anova_of`: experiment,
    measure) whose per-condition distribution the cohort was calibrated to, since its SS,
    MS, F and p follow from the per-condition means and SDs alone.
    `targets` is the synthetic calibration targets file; the objective measures of the
    `simulated` experiments come from closed-loop sessions instead, which are data, not
    calibration."""
    if anova_of is not None:
        experiment, measure = anova_of
        calibrated = measure in (targets.get(experiment) or {})
        if calibrated and not (experiment in simulated and measure in OBJECTIVE):
            return {ALL_ROWS}

    def walk(node: Mapping, section: str | None = None):
        for key, value in node.items():
            if not isinstance(value, Mapping):
                continue
            if section in simulated and key in OBJECTIVE:
                continue
            if value.get("table") == table:
                yield from value.get("rows", [key])
            if table in value.get("whole_tables", ()):
                yield ALL_ROWS
            yield from walk(value, section or key)

    return set(walk(targets))


def read_reported(path) -> pd.DataFrame:
    """data/reported/*.csv as strings, with value parsed where readable."""
    frame = pd.read_csv(path, dtype=str, keep_default_na=False)
    frame["value"] = pd.to_numeric(frame["value"].replace("", np.nan))
    return frame
