"""Difference-of-proportion z test of Eq 5.1-5.2 (Tables 5.12-5.13)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy import stats


@dataclass(frozen=True)
class ProportionTest:
    """z of Eq 5.1 with its one- and two-sided p values.

    ``p_upper`` = P(Z > z), the tail Table 5.13 prints; ``p_lower`` = P(Z < z);
    ``p_two_sided`` = 2 P(Z > |z|).
    """

    count1: int
    n1: int
    count2: int
    n2: int
    p1: float
    p2: float
    pooled: float
    z: float
    p_upper: float
    p_lower: float
    p_two_sided: float


def difference_of_proportions(count1: int, n1: int, count2: int, n2: int) -> ProportionTest:
    """z = (P1 - P2) / sqrt(P(1-P)(1/n1 + 1/n2)), P = (n1 P1 + n2 P2)/(n1 + n2) (Eq 5.1-5.2)."""
    for name, count, n in (("count1", count1, n1), ("count2", count2, n2)):
        if n <= 0 or not 0 <= count <= n:
            raise ValueError(f"{name}={count} must lie in [0, n] with n > 0 (n={n})")
    p1, p2 = count1 / n1, count2 / n2
    pooled = (n1 * p1 + n2 * p2) / (n1 + n2)
    se = np.sqrt(pooled * (1 - pooled) * (1 / n1 + 1 / n2))
    if se == 0:
        raise ValueError("pooled proportion is 0 or 1: the z statistic is undefined")
    z = float((p1 - p2) / se)
    return ProportionTest(
        count1=count1,
        n1=n1,
        count2=count2,
        n2=n2,
        p1=p1,
        p2=p2,
        pooled=pooled,
        z=z,
        p_upper=float(stats.norm.sf(z)),
        p_lower=float(stats.norm.cdf(z)),
        p_two_sided=float(2 * stats.norm.sf(abs(z))),
    )
