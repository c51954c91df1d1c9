"""Printed precision of a number transcribed from the thesis."""

from __future__ import annotations

import re
from decimal import Decimal, InvalidOperation


def half_unit(printed: str) -> float:
    """Half a unit of the last printed digit: "0.03" -> 0.005, "9.15531e-05" -> 5e-11,
    "p<0.0091" -> 5e-05 (the number inside a printed bound).

    That is the widest difference from the printed number that still rounds to it.
    """
    match = re.search(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?", str(printed))
    text = match.group(0) if match else str(printed)
    try:
        exponent = Decimal(text).as_tuple().exponent
    except InvalidOperation as err:
        raise ValueError(f"not a number as printed: {printed!r}") from err
    if not isinstance(exponent, int):
        raise ValueError(f"not a finite number: {printed!r}")
    return 0.5 * 10.0**exponent
