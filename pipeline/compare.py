"""Put each number the thesis reports beside the number recomputed from the input data.

Tolerance is half a unit of the printed last digit; a p value printed as a MATLAB
clamp (0.5, 1.0000e-03) matches when ours is clamped the same way. ``kind`` says what
an agreement is worth: ``by-construction`` when the synthetic cohort was calibrated to
that number (no evidence), ``data`` otherwise (evidence only when the data is real).
"""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np
import pandas as pd

from pipeline.precision import half_unit

ALL_ROWS = "*"  # in by_construction_rows: every row of the table
JB_CLAMPS = ("0.5", "1.0000e-03")  # MATLAB jbtest's bounds, printed when p is outside them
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
        readable = not pd.isna(r.value_x)
        recomputed = float(r.value_y) if not pd.isna(r.value_y) else np.nan
        reported_value = float(r.value_x) if readable else np.nan
        if readable:
            tolerance = half_unit(r.printed if r.status == "ok" else r.value_x)
        else:
            tolerance = np.nan
        difference = recomputed - reported_value
        if not readable:
            verdict = "not-reported"
        elif np.isnan(recomputed):
            verdict = "not-recomputed"
        elif getattr(r, "bound", "") == "<":  # printed as "p<0.0091"
            verdict = "match" if recomputed <= reported_value else "differs"
        elif r.column == "jb_p" and r.printed in JB_CLAMPS:
            verdict = "match" if recomputed == reported_value else "differs"
        elif abs(difference) <= tolerance * (1 + 1e-9):
            verdict = "match"
        else:
            verdict = "differs"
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
                "tolerance": tolerance,
                "verdict": verdict,
                "kind": "by-construction"
                if ALL_ROWS in constructed or r.row.split("/")[0] in constructed
                else "data",
            }
        )
    frame = pd.DataFrame(out, columns=COLUMNS)
    # numbers of this table that its values do not cover (e.g. running-text F values beside
    # interview counts) are left to the ledger, which lists them once
    return frame[frame["verdict"] != "not-recomputed"].reset_index(drop=True)


def read_reported(path) -> pd.DataFrame:
    """data/reported/*.csv as strings, with value parsed where readable."""
    frame = pd.read_csv(path, dtype=str, keep_default_na=False)
    frame["value"] = pd.to_numeric(frame["value"].replace("", np.nan))
    return frame
