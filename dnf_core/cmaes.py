"""IPOP-CMA-ES (the `cma` package) with the same interface as the thesis's GA
(`dnf_core.genetic`).

A better-suited optimiser for the nine continuous field parameters: CMA-ES in the unit box
(each parameter scaled to its bounds, `cma`'s own bound handling keeping it inside), from a
given start or the box's centre, restarted with a doubled population whenever a run ends
(Auger and Hansen 2005, "A restart CMA evolution strategy with increasing population size"),
until an evaluation budget is spent. A run ends when `cma` says it has converged (its own
termination criteria, `tolfun` among them) or when its best error has not improved by more
than `tolerance` for `stall_generations` of its generations; each restart begins at a
seeded random point of the box. The best set over all runs is the result.

Each generation's candidates are scored in one batched call, split into chunks for a
map-style executor; the state after each generation is a checkpoint that
`fit(resume=state)` continues exactly. The restart loop is written here because `cma.fmin`
cannot checkpoint between generations; each run is `cma`'s own strategy.
"""

from __future__ import annotations

import pickle
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from dnf_core.genetic import Objective, score_population, stall_count


@dataclass(frozen=True)
class CMASettings:
    """The search: evaluations budget, the first run's candidates per generation (doubled at
    each restart; `restarts` 0 turns restarts off), initial step size (in units of each
    parameter's range), the stall rule of a run, a start (parameter values; None: the box
    centre)."""

    evaluations: int = 600
    population: int = 12
    sigma0: float = 0.25
    stall_generations: int = 20
    tolerance: float = 1e-6
    restarts: int = 9
    seed: int = 0
    start: tuple[float, ...] | None = None
    chunks: int = 1

    @property
    def max_generations(self) -> int:
        """An upper bound on generations (every run at the first population)."""
        return -(-self.evaluations // self.population)


@dataclass
class CMAState:
    """A checkpoint: the running strategy (pickled), the best set so far and the history.

    generation counts generations over all runs; run is the restart (0 first), run_history
    the best error of the current run per generation (its stall rule)."""

    generation: int
    strategy: bytes
    best: np.ndarray
    best_score: float
    scores: np.ndarray
    best_history: list[float] = field(default_factory=list)
    evaluations: int = 0
    run: int = 0
    run_history: list[float] = field(default_factory=list)
    runs: list[dict] = field(default_factory=list)
    evaluation_history: list[int] = field(default_factory=list)


def _to_unit(values: np.ndarray, bounds: np.ndarray) -> np.ndarray:
    return (np.asarray(values, dtype=float) - bounds[:, 0]) / (bounds[:, 1] - bounds[:, 0])


def _strategy(start: np.ndarray, run: int, settings: CMASettings):
    """`cma`'s strategy for one run. Imported here: `import cma` loads matplotlib and
    scipy.stats (1.6 s), which every step that merely imports this module would pay."""
    import cma

    return cma.CMAEvolutionStrategy(
        np.clip(start, 0.0, 1.0).tolist(),
        settings.sigma0,
        {
            "bounds": [0.0, 1.0],
            "popsize": settings.population * 2**run,
            "seed": (settings.seed + 7919 * run) % (2**32 - 1) + 1,  # cma reads 0 as "time"
            "verbose": -9,
        },
    )


def _restart_point(settings: CMASettings, run: int, dims: int) -> np.ndarray:
    """Where restart `run` (1, 2, ...) begins: a seeded uniform point of the unit box."""
    return np.random.default_rng([settings.seed, run]).random(dims)


def _run_over(strategy, history: list[float], settings) -> bool:
    return bool(strategy.stop()) or (
        len(history) > 1 and stall_count(history, settings) >= settings.stall_generations
    )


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
        strategy = _strategy(start, 0, settings)
        state = CMAState(0, pickle.dumps(strategy), low + start * span, np.inf, np.array([]))
    else:
        state = resume
        strategy = pickle.loads(resume.strategy)
    while state.evaluations < settings.evaluations:
        if _run_over(strategy, state.run_history, settings):
            if state.run >= settings.restarts:
                break
            ended = {
                "run": state.run,
                "population": strategy.popsize,
                "best": min(state.run_history),
                "generations": len(state.run_history),
            }
            run = state.run + 1
            strategy = _strategy(_restart_point(settings, run, len(bounds)), run, settings)
            state.run, state.run_history, state.runs = run, [], [*state.runs, ended]
        unit = np.asarray(strategy.ask())
        genes = low + unit * span
        scores = score_population(objective, genes, settings.chunks, executor)
        strategy.tell(list(unit), scores.tolist())
        k = int(np.argmin(scores))
        improved = scores[k] < state.best_score
        best, best_score = (
            (genes[k], float(scores[k])) if improved else (state.best, state.best_score)
        )
        run_best = min([*state.run_history, float(scores[k])])
        state = CMAState(
            state.generation + 1,
            pickle.dumps(strategy),
            best,
            best_score,
            scores,
            [*state.best_history, best_score],
            state.evaluations + len(genes),
            state.run,
            [*state.run_history, run_best],
            state.runs,
            [*state.evaluation_history, state.evaluations + len(genes)],
        )
        if on_generation:
            on_generation(state)
    return state
