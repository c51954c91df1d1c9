"""CMA-ES (the `cma` package) with the same interface as the thesis's GA (`dnf_core.genetic`).

A better-suited optimiser for the nine continuous field parameters, offered beside the
GA as a config choice: the search runs in the unit box (each parameter scaled to its
bounds, `cma`'s own bound handling keeping it inside), from a given start or the box's
centre, and stops after a budget of evaluations or when the best error has not improved
by more than a tolerance for `stall_generations` generations. Each generation's candidates
are scored in one batched call, split into chunks for a map-style executor; the state after
each generation is a checkpoint that `fit(resume=state)` continues exactly.
"""

from __future__ import annotations

import pickle
from collections.abc import Callable
from dataclasses import dataclass, field

import cma
import numpy as np

from dnf_core.genetic import Objective, score_population, stall_count


@dataclass(frozen=True)
class CMASettings:
    """The search: evaluations budget, candidates per generation, initial step size (in
    units of each parameter's range), a start (parameter values; None: the box centre)."""

    evaluations: int = 600
    population: int = 12
    sigma0: float = 0.25
    stall_generations: int = 20
    tolerance: float = 1e-6
    seed: int = 0
    start: tuple[float, ...] | None = None
    chunks: int = 1

    @property
    def max_generations(self) -> int:
        return -(-self.evaluations // self.population)


@dataclass
class CMAState:
    """A checkpoint: the strategy (pickled), the best set so far and the history."""

    generation: int
    strategy: bytes
    best: np.ndarray
    best_score: float
    scores: np.ndarray
    best_history: list[float] = field(default_factory=list)
    evaluations: int = 0


def _to_unit(values: np.ndarray, bounds: np.ndarray) -> np.ndarray:
    return (np.asarray(values, dtype=float) - bounds[:, 0]) / (bounds[:, 1] - bounds[:, 0])


def fit(
    objective: Objective,
    bounds: np.ndarray,
    settings: CMASettings = CMASettings(),
    *,
    executor=None,
    resume: CMAState | None = None,
    on_generation: Callable[[CMAState], None] | None = None,
) -> CMAState:
    """Minimise objective over the box bounds (D, 2); return the final state."""
    bounds = np.asarray(bounds, dtype=float)
    low, span = bounds[:, 0], bounds[:, 1] - bounds[:, 0]
    if resume is None:
        start = (
            np.full(len(bounds), 0.5)
            if settings.start is None
            else _to_unit(settings.start, bounds)
        )
        strategy = cma.CMAEvolutionStrategy(
            np.clip(start, 0.0, 1.0).tolist(),
            settings.sigma0,
            {
                "bounds": [0.0, 1.0],
                "popsize": settings.population,
                "seed": settings.seed % (2**32 - 1) + 1,  # cma reads seed 0 as "from time"
                "verbose": -9,
            },
        )
        state = CMAState(0, pickle.dumps(strategy), low + start * span, np.inf, np.array([]))
    else:
        state = resume
        strategy = pickle.loads(resume.strategy)
    while state.evaluations < settings.evaluations and (
        not state.best_history
        or stall_count(state.best_history, settings) < settings.stall_generations
    ):
        unit = np.asarray(strategy.ask())
        genes = low + unit * span
        scores = score_population(objective, genes, settings.chunks, executor)
        strategy.tell(list(unit), scores.tolist())
        k = int(np.argmin(scores))
        improved = scores[k] < state.best_score
        best, best_score = (
            (genes[k], float(scores[k])) if improved else (state.best, state.best_score)
        )
        state = CMAState(
            state.generation + 1,
            pickle.dumps(strategy),
            best,
            best_score,
            scores,
            [*state.best_history, best_score],
            state.evaluations + len(genes),
        )
        if on_generation:
            on_generation(state)
    return state
