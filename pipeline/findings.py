"""What a two-condition comparison finds at alpha, in the words the claims use."""

from __future__ import annotations

import math

FINDINGS = ("lower", "higher", "no difference")


def finding(difference: float, p: float, alpha: float) -> str:
    """'lower' or 'higher' (the first condition against the other) where p < alpha, else
    'no difference'; '-' where the difference or the p is not known."""
    if not (math.isfinite(p) and math.isfinite(difference)):
        return "-"
    return "no difference" if p >= alpha else ("lower" if difference < 0 else "higher")
