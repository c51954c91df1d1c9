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
class PrintedSummary:
    """A printed mean and SD of n values >= 0 on a grid of 1/granularity (counts: 1; means
    of 3 trials' counts: 3), each with the half-unit tolerance of its printed precision;
    ddof 1 for a sample SD, 0 for a population SD."""

    mean: float
    mean_tol: float
    sd: float
    sd_tol: float
    n: int
    granularity: int = 1
    ddof: int = 1

    def rounds_to(self, mean: float, sd: float) -> bool:
        """Whether a sample's mean and SD print as these."""
        return abs(mean - self.mean) <= self.mean_tol + 1e-12 and abs(sd - self.sd) <= (
            self.sd_tol + 1e-12
        )

    def largest_value(self) -> int:
        """The largest value (in units of 1/k) such a sample can hold: one value's squared
        deviation is at most the sum of them all, (n - ddof) SD^2."""
        top = self.mean + self.mean_tol + math.sqrt(self.n - self.ddof) * (self.sd + self.sd_tol)
        return math.floor(self.granularity * top + 1e-9)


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


def check_mean_sd(printed: PrintedSummary) -> GranularityCheck:
    """Can n values >= 0, each a multiple of 1/granularity, have a mean within mean +- mean_tol
    and an SD (ddof 1: sample, 0: population) within sd +- sd_tol?"""
    n, k, ddof = printed.n, printed.granularity, printed.ddof
    scale = n * k
    low_sum = math.ceil(scale * (printed.mean - printed.mean_tol) - 1e-9)
    high_sum = math.floor(scale * (printed.mean + printed.mean_tol) + 1e-9)
    max_units = printed.largest_value()
    window = range(max(0, min(low_sum, high_sum) - 2), max(low_sum, high_sum) + 3)
    sums = attainable_sums(n, max_units, window.stop - 1)
    best, best_pair = math.inf, (math.nan, math.nan)
    possible = False
    for total in window:
        m = total / scale
        for squares in _bits(sums.get(total, 0)):
            variance = (squares - total * total / n) / (k * k * (n - ddof))
            s = math.sqrt(max(variance, 0.0))
            possible |= printed.rounds_to(m, s)
            distance = max(
                abs(m - printed.mean) / printed.mean_tol, abs(s - printed.sd) / printed.sd_tol
            )
            if distance < best:
                best, best_pair = distance, (m, s)
    return GranularityCheck(low_sum <= high_sum, possible, *best_pair)


def samples_with_summary(printed: PrintedSummary) -> list[tuple[int, ...]]:
    """Every sample of n values >= 0 on a grid of 1/k whose mean and SD round to the printed
    ones, as counts per value (counts[u] values equal u/k): the samples ``check_mean_sd``
    says exist, listed. Small grids only (it walks the compositions of n)."""
    n, k = printed.n, printed.granularity
    found = []
    for counts in _compositions(n, printed.largest_value() + 1):
        values = [u / k for u, c in enumerate(counts) for _ in range(c)]
        m = sum(values) / n
        s = math.sqrt(max(sum((v - m) ** 2 for v in values) / (n - printed.ddof), 0.0))
        if printed.rounds_to(m, s):
            found.append(counts)
    return found


def _compositions(total: int, parts: int):
    """Tuples of `parts` whole numbers >= 0 that sum to total."""
    if parts == 1:
        yield (total,)
        return
    for first in range(total + 1):
        for rest in _compositions(total - first, parts - 1):
            yield (first, *rest)


def pairings(row_counts: tuple[int, ...], column_counts: tuple[int, ...]) -> list[list[list[int]]]:
    """Every contingency table with these margins: the ways two samples of counts per value
    can be paired participant by participant (a within-subject design pairs them, and a
    mean and SD per condition do not say how)."""
    if sum(row_counts) != sum(column_counts):
        raise ValueError(f"margins differ: {sum(row_counts)} vs {sum(column_counts)}")
    if len(row_counts) == 1:
        return [[list(column_counts)]]
    tables = []
    for first in _bounded_compositions(row_counts[0], column_counts):
        remaining = tuple(c - f for c, f in zip(column_counts, first, strict=True))
        tables += [[list(first), *rest] for rest in pairings(row_counts[1:], remaining)]
    return tables


def _bounded_compositions(total: int, bounds: tuple[int, ...]):
    """Compositions of total with part i at most bounds[i]."""
    if len(bounds) == 1:
        if total <= bounds[0]:
            yield (total,)
        return
    for first in range(min(total, bounds[0]) + 1):
        for rest in _bounded_compositions(total - first, bounds[1:]):
            yield (first, *rest)
