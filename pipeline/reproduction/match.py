"""The one rule that decides whether a recomputed number matches the printed one.

Used by the per-table comparisons (a recomputed value) and by the ledger's derived checks
(a range over the rounding intervals of the inputs), so both judge alike:

- tolerance: half a unit of the printed last digit; 0 for degrees of freedom and counts,
  which are whole numbers, not rounded ones;
- a number printed as a bound ("p<0.0091", or "p>0.05" for a "no significant difference"
  claim) matches when the recomputed value can lie on the bound's side of it;
- a Jarque-Bera p printed as MATLAB's clamp (0.5, 1.0000e-03) matches only a value clamped
  the same way (p >= 0.5, or p <= 0.001);
- any other Jarque-Bera p also allows two Monte-Carlo standard errors of the critical-value
  table, sqrt(p (1 - p) / N) at the thesis's sample size (every JB sample it prints has 40
  values; N = 2.5e7 there, so at most 2e-4), since our table is a simulation as MATLAB's is;
- otherwise the printed value must lie within [low - tolerance, high + tolerance];
- in a table the thesis is shown to print by cutting digits (TRUNCATED_TABLES), a value
  that truncates to the printed one matches too, and `by_truncation` says so.
"""

from __future__ import annotations

from analysis.normality import p_standard_error
from pipeline.precision import half_unit

JB_CLAMPS = ("0.5", "1.0000e-03")  # MATLAB jbtest's bounds, printed when p is outside them
SLACK = 1 + 1e-9  # floating-point slack on the tolerance
THESIS_JB_SAMPLE_SIZE = 40  # Tables 5.1-5.8: one value per participant, 40 per experiment
# Tables printed by truncation, with the number that shows it (rounded it would read otherwise).
TRUNCATED_TABLES = {
    "6.4": "its robot task share 0.44047 is 148/336 = 0.440476..., cut (rounded: 0.44048)",
}


def tolerance(printed: str, status: str, value: float, column: str) -> float:
    """Half a unit of the printed precision (of the value when the print is not clean), plus
    the table's Monte-Carlo error for a Jarque-Bera p."""
    if column == "df" or column.endswith("/count"):
        return 0.0
    rounding = half_unit(printed if status == "ok" else str(value))
    if column == "jb_p" and 0 <= value <= 1:
        return rounding + 2 * p_standard_error(value, THESIS_JB_SAMPLE_SIZE)
    return rounding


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
    if bound == ">":  # "no significant difference": p > 0.05
        return high >= reported
    if column == "jb_p" and printed in JB_CLAMPS:
        return low >= 0.5 if printed == "0.5" else high <= 0.001
    return low - tol * SLACK <= reported <= high + tol * SLACK


def by_truncation(
    table: str, reported: float, tol: float, low: float, high: float | None = None
) -> bool:
    """Whether a value of a truncating table (TRUNCATED_TABLES) cuts to the printed one:
    [low, high] meets [printed, printed + one unit) (away from zero for a negative print)."""
    if table not in TRUNCATED_TABLES or tol <= 0:
        return False
    high = low if high is None else high
    unit = 2 * tol
    start, end = (reported, reported + unit) if reported >= 0 else (reported - unit, reported)
    return low < end and high >= start
