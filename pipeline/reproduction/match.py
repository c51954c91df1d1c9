"""The one rule that decides whether a recomputed number matches the printed one.

Used by the per-table comparisons (a recomputed value) and by the ledger's derived checks
(a range over the rounding intervals of the inputs), so both judge alike:

- tolerance: half a unit of the printed last digit; 0 for degrees of freedom and counts,
  which are whole numbers, not rounded ones;
- a number printed as a bound ("p<0.0091") matches when the recomputed value can lie below it;
- a Jarque-Bera p printed as MATLAB's clamp (0.5, 1.0000e-03) matches only a value clamped
  the same way (p >= 0.5, or p <= 0.001);
- otherwise the printed value must lie within [low - tolerance, high + tolerance].
"""

from __future__ import annotations

from pipeline.precision import half_unit

JB_CLAMPS = ("0.5", "1.0000e-03")  # MATLAB jbtest's bounds, printed when p is outside them
SLACK = 1 + 1e-9  # floating-point slack on the tolerance


def tolerance(printed: str, status: str, value: float, column: str) -> float:
    """Half a unit of the printed precision (of the value when the print is not clean)."""
    if column == "df" or column.endswith("/count"):
        return 0.0
    return half_unit(printed if status == "ok" else str(value))


def agrees(
    reported: float,
    printed: str,
    column: str,
    bound: str,
    tol: float,
    low: float,
    high: float | None = None,
) -> bool:
    """Whether a recomputed value (low = high) or range [low, high] matches the print."""
    high = low if high is None else high
    if bound == "<":
        return low <= reported
    if column == "jb_p" and printed in JB_CLAMPS:
        return low >= 0.5 if printed == "0.5" else high <= 0.001
    return low - tol * SLACK <= reported <= high + tol * SLACK
