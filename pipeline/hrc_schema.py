"""Schemas of the HRC tables (../DESIGN.md section 3) and their validation at ingest.

pandera does the checking; this module turns its failure cases into one message per
problem that names the file, the column, the rows (1-based data rows and file lines) and
what was expected, so a researcher can fix the file without reading a traceback.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pandera.pandas as pa

from pipeline.constants import GODSPEED_ITEMS, GODSPEED_SCALE, HRC_CHARACTERS, blocks_of
from pipeline.errors import InputError

EXPERIMENTS = ["exp1", "exp2", "car"]
CONDITIONS = ["negotiation", "no_negotiation", "wizard", "model"]
INSTRUMENTS = ["godspeed", "perdita"]
_BLOCKS = {c: blocks_of(c) for c in HRC_CHARACTERS}


def _column(dtype, *checks: pa.Check) -> pa.Column:
    return pa.Column(dtype, checks=list(checks), nullable=False, coerce=True)


def _isin(values: list) -> pa.Check:
    return pa.Check.isin(values, error=f"one of {values}")


def _at_least(low: float) -> pa.Check:
    return pa.Check.ge(low, error=f"a number >= {low}")


HRC_CHARACTERS_SCHEMA = pa.DataFrameSchema(
    {
        "experiment": _column(str, _isin(EXPERIMENTS)),
        "participant": _column(str, pa.Check.str_length(min_value=1, error="a non-empty id")),
        "condition": _column(str, _isin(CONDITIONS)),
        "session_order": _column(int, _at_least(1)),
        "character_order": _column(int, _at_least(1)),
        "character": _column(str, _isin(list(HRC_CHARACTERS))),
        "blocks_total": _column(int, _at_least(1)),
        "blocks_robot": _column(int, _at_least(0)),
        "time_s": _column(float, pa.Check.gt(0, error="a time in seconds > 0")),
        "conflicts": _column(int, _at_least(0)),
    },
    checks=[
        pa.Check(
            lambda df: df["blocks_robot"] <= df["blocks_total"],
            error="blocks_robot <= blocks_total",
        ),
        pa.Check(
            lambda df: df["blocks_total"] == df["character"].map(_BLOCKS),
            error="blocks_total = the segments of the character (H 5, 6 6, 8 7, ...)",
        ),
    ],
    unique=["experiment", "participant", "condition", "character"],
    strict=True,
    ordered=False,
)

QUESTIONNAIRE_SCHEMA = pa.DataFrameSchema(
    {
        "experiment": _column(str, _isin(EXPERIMENTS)),
        "participant": _column(str, pa.Check.str_length(min_value=1, error="a non-empty id")),
        "condition": _column(str, _isin(CONDITIONS)),
        "trial": _column(int, _at_least(1)),
        "instrument": _column(str, _isin(INSTRUMENTS)),
        "dimension": _column(str),
        "item": _column(int, _at_least(1)),
        "score": _column(float),
    },
    checks=[
        pa.Check(
            lambda df: (
                (df["instrument"] != "godspeed")
                | df["score"].between(*GODSPEED_SCALE) & (df["score"] % 1 == 0)
            ),
            error=f"a whole Godspeed score from {GODSPEED_SCALE[0]} to {GODSPEED_SCALE[1]}",
        ),
        pa.Check(
            lambda df: (df["instrument"] != "godspeed") | df["dimension"].isin(GODSPEED_ITEMS),
            error=f"a Godspeed dimension, one of {list(GODSPEED_ITEMS)}",
        ),
        pa.Check(
            lambda df: (
                (df["instrument"] != "godspeed")
                | (df["item"] <= df["dimension"].map(GODSPEED_ITEMS).fillna(0))
            ),
            error="a Godspeed item number within its dimension "
            + ", ".join(f"{k} 1-{v}" for k, v in GODSPEED_ITEMS.items()),
        ),
    ],
    unique=["experiment", "participant", "condition", "instrument", "dimension", "item"],
    strict=True,
    ordered=False,
)

INTERVIEW_CODES = {
    "Q1": ["Positive", "Mixed", "Neutral", "Negative"],
    "Q2": [*CONDITIONS, "no_preference"],
    "Q3": [*CONDITIONS, "no_difference", "unreported"],
}
INTERVIEWS_SCHEMA = pa.DataFrameSchema(
    {
        "experiment": _column(str, _isin(EXPERIMENTS)),
        "participant": _column(str, pa.Check.str_length(min_value=1, error="a non-empty id")),
        "question": _column(str, _isin(list(INTERVIEW_CODES))),
        "condition": pa.Column(str, nullable=True, coerce=True),
        "code": _column(str),
    },
    checks=[
        pa.Check(
            lambda df: pd.Series(
                [
                    c in INTERVIEW_CODES.get(q, [])
                    for q, c in zip(df["question"], df["code"], strict=True)
                ],
                index=df.index,
            ),
            error="a code of its question: "
            + "; ".join(f"{q}: {', '.join(v)}" for q, v in INTERVIEW_CODES.items()),
        ),
    ],
    unique=["experiment", "participant", "question", "condition"],
    strict=True,
    ordered=False,
)

# Which column a frame-wide check is about, for the message.
_WIDE_CHECK_COLUMN = {
    "blocks_robot <= blocks_total": "blocks_robot",
    "blocks_total = the segments": "blocks_total",
    "a whole Godspeed score": "score",
    "a Godspeed dimension": "dimension",
    "a Godspeed item number": "item",
    "a code of its question": "code",
}


def _rows(index: pd.Series) -> str:
    rows = sorted({int(i) for i in index.dropna()})
    shown = ", ".join(str(r + 1) for r in rows[:10]) + (" ..." if len(rows) > 10 else "")
    lines = ", ".join(str(r + 2) for r in rows[:10]) + (" ..." if len(rows) > 10 else "")
    return f"rows {shown} (file lines {lines})"


def _describe(path: Path, failures: pd.DataFrame, frame: pd.DataFrame) -> list[str]:
    """One line per failed check, naming file, column, rows, expectation and bad values."""
    messages = []
    failures = failures.assign(check=failures["check"].astype(str))
    wide = failures["check"].map(_wide_column)
    failures = failures.assign(column=failures["column"].where(wide.isna(), wide))
    for (column, check), group in failures.groupby(["column", "check"], dropna=False, sort=False):
        if group["index"].isna().all():
            continue  # a frame-wide check that could not run because a column failed to parse
        rows = _rows(group["index"])
        if "uniqueness" in check or check == "duplicates":
            key = _schema_for(frame).unique
            messages.append(f"{path}: columns {key}: duplicate keys at {rows}; expected each once")
            continue
        found = ", ".join(sorted({str(frame.at[i, column]) for i in group["index"].dropna()})[:5])
        if check.startswith("coerce_dtype") or check.startswith("dtype"):
            expected = check.split("(", 1)[-1].rstrip(")").strip("'")
            messages.append(
                f"{path}: column {column!r}: {rows}: expected {expected}, found {found}"
            )
        elif check == "not_nullable":
            messages.append(f"{path}: column {column!r}: {rows}: empty values; expected a value")
        else:
            messages.append(f"{path}: column {column!r}: {rows}: expected {check}, found {found}")
    return list(dict.fromkeys(messages))


def _wide_column(check: str) -> str | None:
    return next((c for k, c in _WIDE_CHECK_COLUMN.items() if check.startswith(k)), None)


def _schema_for(frame: pd.DataFrame) -> pa.DataFrameSchema:
    if "question" in frame.columns:
        return INTERVIEWS_SCHEMA
    return QUESTIONNAIRE_SCHEMA if "instrument" in frame.columns else HRC_CHARACTERS_SCHEMA


def read_validated(path: Path, schema: pa.DataFrameSchema) -> pd.DataFrame:
    """Read a CSV and validate it; raise InputError listing every problem found."""
    path = Path(path)
    try:
        frame = pd.read_csv(path, dtype=str, keep_default_na=False, na_values=[""])
    except FileNotFoundError as err:
        raise InputError(f"{path}: file not found") from err
    except pd.errors.EmptyDataError as err:
        raise InputError(f"{path}: file is empty; expected a header and rows") from err
    expected = list(schema.columns)
    missing = [c for c in expected if c not in frame.columns]
    extra = [c for c in frame.columns if c not in expected]
    if missing or extra:
        raise InputError(
            f"{path}: columns {frame.columns.tolist()}: missing {missing}, unexpected {extra}; "
            f"expected exactly {expected}"
        )
    if frame.empty:
        raise InputError(f"{path}: no data rows; expected at least one row of {expected}")
    try:
        return schema.validate(frame, lazy=True)
    except pa.errors.SchemaErrors as err:
        raise InputError("\n".join(_describe(path, err.failure_cases, frame))) from None
