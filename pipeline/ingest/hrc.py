"""Schemas of the HRC tables (docs/real_data.md) and their validation at ingest.

pandera does the checking; this module turns its failure cases into one message per
problem that names the file, the column, the rows (1-based data rows and file lines) and
what was expected, so a researcher can fix the file without reading a traceback.
"""

from __future__ import annotations

import io
from pathlib import Path

import pandas as pd
import pandera.pandas as pa

from pipeline.characters import blocks_of
from pipeline.constants import (
    CAR_PARTS,
    GODSPEED_ITEMS,
    GODSPEED_SCALE,
    HRC_CHARACTERS,
    PERDITA_ITEM_MAX,
    PERDITA_ITEMS,
)
from pipeline.errors import InputError
from pipeline.ingest.encoding import read_text
from pipeline.ingest.validation import validate

EXPERIMENTS = ["exp1", "exp2", "car"]
CONDITIONS = ["negotiation", "no_negotiation", "wizard", "model"]
INSTRUMENTS = ["godspeed", "perdita"]
CAR = "car"  # the character column of the car experiment (Chapter 6): one car, 7 parts
_BLOCKS = {c: blocks_of(c) for c in HRC_CHARACTERS} | {CAR: CAR_PARTS}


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
        "character": _column(str, _isin([*HRC_CHARACTERS, CAR])),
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
            error="blocks_total = the segments of the character (H 5, 6 6, 8 7, ...; car 7)",
        ),
    ],
    unique=["experiment", "participant", "condition", "session_order", "character"],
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
                (df["instrument"] != "perdita")
                | df["score"].between(0, PERDITA_ITEM_MAX) & (df["score"] % 1 == 0)
            ),
            error=f"a whole PeRDITA item score from 0 to {PERDITA_ITEM_MAX}",
        ),
        pa.Check(
            lambda df: (
                (df["instrument"] != "perdita")
                | (df["item"] <= df["dimension"].map(PERDITA_ITEMS).fillna(0))
            ),
            error="a PeRDITA dimension and item number within it "
            + ", ".join(f"{k} 1-{v}" for k, v in PERDITA_ITEMS.items()),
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
    unique=["experiment", "participant", "condition", "trial", "instrument", "dimension", "item"],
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
    "a whole PeRDITA item score": "score",
    "a PeRDITA dimension and item": "item",
    "a code of its question": "code",
}


def read_validated(path: Path, schema: pa.DataFrameSchema) -> pd.DataFrame:
    """Read a CSV and validate it; raise InputError listing every problem found."""
    path = Path(path)
    try:
        frame = pd.read_csv(
            io.StringIO(read_text(path)), dtype=str, keep_default_na=False, na_values=[""]
        )
    except pd.errors.EmptyDataError as err:
        raise InputError(f"{path}: file is empty; expected a header and rows") from err
    return validate(path, frame, schema, _WIDE_CHECK_COLUMN, file_lines=True)


# The three HRC tables by name, as the validation step reads them.
SCHEMAS = {
    "characters": HRC_CHARACTERS_SCHEMA,
    "questionnaire": QUESTIONNAIRE_SCHEMA,
    "interviews": INTERVIEWS_SCHEMA,
}
