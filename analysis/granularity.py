"""Can any data give a printed mean and SD? GRIM and GRIMMER, exact.

When every value is a whole multiple of 1/k (counts: k = 1; the mean of 3 trial counts:
k = 3) and not negative, n values have a sum A/k and a sum of squares Q/k^2 with whole A and
Q, so only some means and SDs exist. Brown & Heathers' GRIM test checks the mean and
Anaya's GRIMMER the SD with a parity rule; here the attainable (A, Q) pairs are enumerated
exactly (a dynamic programme over the n values, Q as a bitmask per A), so the answer has no
approximation and gives the nearest attainable pair when the printed one has none.
Hand-written: no maintained Python library implements these tests.
"""

from __future__ import annotations

import math
from collections import defaultdict
from dataclasses import dataclass


@dataclass(frozen=True)
class GranularityCheck:
    """Whether a printed mean and SD can come from n values on a grid of 1/k, and the
    attainable pair nearest to them (in units of each printed number's tolerance)."""

    possible_mean: bool
    possible: bool
    nearest_mean: float
    nearest_sd: float


def attainable_sums(n: int, max_units: int, max_sum: int) -> dict[int, int]:
    """For n whole numbers in [0, max_units]: per attainable sum A (at most max_sum), the
    attainable sums of squares Q as a bitmask (bit Q set)."""
    reachable = {0: 1}
    for _ in range(n):
        following: defaultdict[int, int] = defaultdict(int)
        for total, squares in reachable.items():
            for a in range(min(max_units, max_sum - total) + 1):
                following[total + a] |= squares << (a * a)
        reachable = following
    return dict(reachable)


def _bits(mask: int):
    while mask:
        low = mask & -mask
        yield low.bit_length() - 1
        mask ^= low


def check_mean_sd(
    mean: float,
    mean_tol: float,
    sd: float,
    sd_tol: float,
    n: int,
    granularity: int = 1,
    ddof: int = 1,
) -> GranularityCheck:
    """Can n values >= 0, each a multiple of 1/granularity, have a mean within mean +- mean_tol
    and an SD (ddof 1: sample, 0: population) within sd +- sd_tol?"""
    k = granularity
    scale = n * k
    low_sum = math.ceil(scale * (mean - mean_tol) - 1e-9)
    high_sum = math.floor(scale * (mean + mean_tol) + 1e-9)
    # one value's squared deviation is at most the sum of them all: (n - ddof) SD^2
    top = mean + mean_tol + math.sqrt(n - ddof) * (sd + sd_tol)
    max_units = math.floor(k * top + 1e-9)
    window = range(max(0, min(low_sum, high_sum) - 2), max(low_sum, high_sum) + 3)
    sums = attainable_sums(n, max_units, window.stop - 1)
    best, best_pair = math.inf, (math.nan, math.nan)
    possible = False
    for total in window:
        m = total / scale
        for squares in _bits(sums.get(total, 0)):
            variance = (squares - total * total / n) / (k * k * (n - ddof))
            s = math.sqrt(max(variance, 0.0))
            inside = abs(m - mean) <= mean_tol + 1e-12 and abs(s - sd) <= sd_tol + 1e-12
            possible |= inside
            distance = max(abs(m - mean) / mean_tol, abs(s - sd) / sd_tol)
            if distance < best:
                best, best_pair = distance, (m, s)
    return GranularityCheck(low_sum <= high_sum, possible, *best_pair)
