"""The table type every builder returns, and the thesis's number formats.

A ``BuiltTable`` has ``display``, the table in the thesis's layout (strings formatted as
the thesis prints them), and ``values``, the same numbers long and unrounded, keyed like
``data/reported/thesis_numbers.csv`` (row, column) so they can be compared.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass
from decimal import ROUND_HALF_UP, Decimal

import numpy as np
import pandas as pd

VALUE_COLUMNS = ["row", "column", "value"]


@dataclass(frozen=True)
class BuiltTable:
    display: pd.DataFrame
    values: pd.DataFrame
    notes: tuple[str, ...] = ()


def not_available(reason: str) -> BuiltTable:
    """The table of an exhibit the data cannot give: one n/a cell, the reason in its notes
    (every printed number of it is then not-recomputed in the ledger)."""
    return BuiltTable(pd.DataFrame({"Result": ["n/a"]}), long_values(), (f"n/a: {reason}.",))


def long_values(records: list[tuple[str, str, float]] = ()) -> pd.DataFrame:
    """(row, column, value) records as a BuiltTable's values frame."""
    return pd.DataFrame(list(records), columns=VALUE_COLUMNS)


def format_fixed(value: float, decimals: int) -> str:
    """Round half up from the shortest decimal form, as a person writes 0.725 -> 0.73
    (binary floats and Python's half-even rounding would print 0.72)."""
    quantum = Decimal(1).scaleb(-decimals)
    return str(Decimal(repr(float(value))).quantize(quantum, rounding=ROUND_HALF_UP))


def format_number(value: float, spec: str) -> str:
    """One number at a registry format spec (an entry's ``options.precision``): ".Nf" rounds
    half up as the thesis prints (``format_fixed``; "+.Nf" signs it), "d" is a whole number,
    and any other spec is Python's format mini-language (".6g", ".3g")."""
    fixed = re.fullmatch(r"(\+?)\.(\d+)f", spec)
    if fixed and np.isfinite(value):  # Decimal cannot round an infinity: "inf" as Python prints
        text = format_fixed(value, int(fixed.group(2)))
        return "+" + text if fixed.group(1) and not text.startswith("-") else text
    return format(int(value) if spec == "d" else float(value), spec)


class MissingPrecision(KeyError):
    """The registry states no printed precision for a quantity a table prints."""


def spec_for(precision: Mapping, *keys: str) -> str:
    """The format spec the registry states for one printed quantity, keyed as
    data/reported keys it: the column (``jb_p``), or the measure then the statistic."""
    spec = precision
    for key in keys:
        if not isinstance(spec, Mapping) or key not in spec:
            raise MissingPrecision(f"options.precision states no format for {'/'.join(keys)}")
        spec = spec[key]
    return spec


def formatted(value: float, precision: Mapping, *keys: str) -> str:
    """One printed quantity at the spec the registry states for it (``spec_for``)."""
    return format_number(value, spec_for(precision, *keys))


def format_p(p: float, bound: str | None, spec: str) -> str:
    """MATLAB jbtest's p at `spec`, its clamps as the thesis prints them (0.5, 1.0000e-03)."""
    if bound == "upper":
        return "0.5"
    if bound == "lower":
        return "1.0000e-03"
    return format_number(p, spec)


def mean_and_sd(mean: float, sd: float, precision: Mapping, measure: str) -> str:
    """A "mean (STD=sd)" cell, each number at the precision the registry states for the
    measure (the thesis prints each measure's mean and SD at their own precision)."""
    return (
        f"{formatted(mean, precision, measure, 'mean')} "
        f"(STD={formatted(sd, precision, measure, 'sd')})"
    )


ANOVA_KEYS = {"Prob>F": "p"}  # anova1's column -> the key data/reported (and precision) use


def anova_display(table: pd.DataFrame, precision: Mapping[str, str]) -> pd.DataFrame:
    """An anova1 table as printed: each column at the registry's format spec, blanks where
    MATLAB leaves a cell empty; the CSV keeps the full-precision values."""
    display = table.copy()
    for col in ("SS", "df", "MS", "F", "Prob>F"):
        spec = spec_for(precision, ANOVA_KEYS.get(col, col))
        display[col] = ["" if pd.isna(v) else format_number(v, spec) for v in table[col]]
    return display


def anova_records(table: pd.DataFrame) -> list[tuple[str, str, float]]:
    """(source, column, value) of a MATLAB anova1 table, Prob>F keyed as p."""
    return [
        (r["Source"], ANOVA_KEYS.get(col, col), float(r[col]))
        for _, r in table.iterrows()
        for col in ("SS", "df", "MS", "F", "Prob>F")
        if not np.isnan(r[col])
    ]
