"""Place values on an allowed lattice so their mean and SD hit printed targets.

The synthetic cohort must reproduce the thesis's reported means and SDs within their
printed rounding while every value stays feasible (integer conflict counts, Likert
means in steps of 1/items, robot shares reachable with whole blocks). No library
solves that small integer problem, so it is a greedy local search written here.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Target:
    """A printed mean and SD and the half-width of their printed precision."""

    mean: float
    sd: float
    mean_tol: float
    sd_tol: float

    def misfit(self, values: np.ndarray, slack: float = 1 + 1e-9) -> float:
        """0 inside the rounding window (scaled by slack); grows with the distance outside.

        The default slack counts a value exactly on the rounding boundary as inside.
        """
        dm = max(abs(values.mean() - self.mean) - slack * self.mean_tol, 0.0) / self.mean_tol
        ds = max(abs(values.std(ddof=1) - self.sd) - slack * self.sd_tol, 0.0) / self.sd_tol
        return dm**2 + ds**2


def standardise(z: np.ndarray, mean: float, sd: float) -> np.ndarray:
    """Affine map of z to exactly the given sample mean and SD (ddof=1)."""
    return mean + sd * (z - z.mean()) / z.std(ddof=1)


def snap(x: np.ndarray, allowed: np.ndarray) -> np.ndarray:
    """Index of the nearest allowed value for each x (allowed sorted ascending)."""
    idx = np.clip(np.searchsorted(allowed, x), 1, allowed.size - 1)
    left_closer = (x - allowed[idx - 1]) < (allowed[idx] - x)
    return np.where(left_closer, idx - 1, idx)


def calibrate(
    x0: np.ndarray,
    allowed: np.ndarray,
    target: Target,
    max_moves: int = 5000,
    closest: bool = False,
) -> np.ndarray:
    """Snap x0 to the lattice, then move one value a lattice step at a time until the
    sample mean and SD round to the target (ddof=1). Raises if the window is unreachable,
    unless `closest`: then the values nearest it that the search reached (a sample of n
    whole counts cannot have every mean: 12 participants' conflicts give 0.667 or 0.75,
    never Table 5.2's 0.73)."""
    allowed = np.unique(np.asarray(allowed, dtype=float))
    start = snap(np.asarray(x0, dtype=float), allowed)
    # Prefer values strictly inside the window, so they also print as the target; accept
    # the boundary only where the lattice leaves nothing else (e.g. 29 conflicts / 40).
    for slack in (0.98, 1 + 1e-9):
        idx = start.copy()
        found = _search(idx, allowed, target, slack, max_moves)
        if found is not None:
            return found
    if closest:
        return allowed[idx]  # where the last search stopped: no single step comes closer
    values = allowed[start]
    raise ValueError(
        f"could not reach mean {target.mean} +- {target.mean_tol} and SD {target.sd} +- "
        f"{target.sd_tol} on the allowed values (started at mean {values.mean():.6g}, "
        f"SD {values.std(ddof=1):.6g})"
    )


def _search(
    idx: np.ndarray, allowed: np.ndarray, target: Target, slack: float, max_moves: int
) -> np.ndarray | None:
    for _ in range(max_moves):
        values = allowed[idx]
        if target.misfit(values, slack) == 0.0:
            return values
        move = _best_move(idx, allowed, target, slack, paired=False) or _best_move(
            idx, allowed, target, slack, paired=True
        )
        if move is None:
            return None
        for i, j in move:
            idx[i] = j
    return None


def _best_move(
    idx: np.ndarray, allowed: np.ndarray, target: Target, slack: float, paired: bool
) -> tuple[tuple[int, int], ...] | None:
    """The single step (or, if paired, one value up and another down: the mean barely
    moves while the SD does) that lowers the misfit most; None if none does."""
    values = allowed[idx]
    best, best_move = target.misfit(values, slack), None
    if paired:
        candidates = (
            ((i, idx[i] + 1), (k, idx[k] - 1))
            for i in range(idx.size)
            for k in range(idx.size)
            if i != k
        )
    else:
        candidates = (((i, idx[i] + step),) for i in range(idx.size) for step in (-1, 1))
    for move in candidates:
        if not all(0 <= j < allowed.size for _, j in move):
            continue
        trial = values.copy()
        for i, j in move:
            trial[i] = allowed[j]
        score = target.misfit(trial, slack)
        if score < best:
            best, best_move = score, move
    return best_move


def largest_remainder(exact: np.ndarray, n: int) -> np.ndarray:
    """Whole numbers adding up to n nearest the shares `exact` (which add up to n): each
    floored, the rest given one at a time to the largest remainders, ties in order."""
    exact = np.asarray(exact, dtype=float)
    whole = np.floor(exact).astype(int)
    whole[np.argsort(-(exact - whole), kind="stable")[: n - whole.sum()]] += 1
    return whole
