"""Turn pandera failure cases into one line per problem for a researcher to act on.

Each line names the file, the column, the rows (1-based data rows, and file lines for CSV)
and what was expected, with a few of the values found, so a bad file can be fixed without
reading a traceback. Shared by the HRC (CSV) and motion-log (Parquet) schemas.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from pathlib import Path

import pandas as pd
import pandera.pandas as pa

from pipeline.errors import InputError


def rows_text(index: Iterable, file_lines: bool = False) -> str:
    """'rows 3, 7 (file lines 4, 8)': 0-based frame positions as 1-based rows."""
    rows = sorted({int(i) for i in pd.Series(list(index), dtype="float").dropna()})
    more = " ..." if len(rows) > 10 else ""
    shown = ", ".join(str(r + 1) for r in rows[:10]) + more
    if not file_lines:
        return f"rows {shown}"
    lines = ", ".join(str(r + 2) for r in rows[:10]) + more
    return f"rows {shown} (file lines {lines})"


def describe_failures(
    path: Path,
    failures: pd.DataFrame,
    frame: pd.DataFrame,
    schema: pa.DataFrameSchema,
    wide_checks: Mapping[str, str] = {},
    file_lines: bool = False,
) -> list[str]:
    """One line per failed check.

    wide_checks maps the start of a frame-wide check's error text to the column it is about.
    """
    messages = []
    failures = failures.assign(check=failures["check"].astype(str))
    wide = failures["check"].map(
        lambda c: next((col for k, col in wide_checks.items() if c.startswith(k)), None)
    )
    failures = failures.assign(column=failures["column"].where(wide.isna(), wide))
    for (column, check), group in failures.groupby(["column", "check"], dropna=False, sort=False):
        if group["index"].isna().all():
            continue  # a frame-wide check that could not run because a column failed to parse
        rows = rows_text(group["index"], file_lines)
        if "uniqueness" in check or check == "duplicates":
            messages.append(
                f"{path}: columns {schema.unique}: duplicate keys at {rows}; expected each once"
            )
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


def check_columns(path: Path, frame: pd.DataFrame, schema: pa.DataFrameSchema) -> None:
    """Exactly the schema's columns, and at least one row."""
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


def validate(
    path: Path,
    frame: pd.DataFrame,
    schema: pa.DataFrameSchema,
    wide_checks: Mapping[str, str] = {},
    file_lines: bool = False,
) -> pd.DataFrame:
    """Columns, then every check of the schema; raise InputError listing each problem."""
    check_columns(path, frame, schema)
    try:
        return schema.validate(frame, lazy=True)
    except pa.errors.SchemaErrors as err:
        lines = describe_failures(path, err.failure_cases, frame, schema, wide_checks, file_lines)
        raise InputError("\n".join(lines)) from None
