"""The thesis's genetic algorithm (Section 4.6), on DEAP's operators.

MATLAB's `ga` as the thesis configured it: population 200, rank fitness scaling,
stochastic-uniform selection, scattered crossover (crossover fraction 0.8), elite
children, and a stop when the best error has not improved by more than a tolerance in
50 stall generations. DEAP provides the operators: `selStochasticUniversalSampling`
(stochastic uniform), `cxUniform` (scattered) and `mutPolynomialBounded`, the nearest
documented equivalent of MATLAB's adaptive-feasible mutation for bound constraints
(it keeps every gene within its bounds). The generation loop is written here because it
is MATLAB's, not DEAP's `eaSimple`.

The whole population is scored in one call of `objective` ((n, D) -> (n,)); given a
map-style executor (concurrent.futures, a Dask client), the population is split into
chunks scored in parallel. No file I/O: `on_generation` receives the state after each
generation, and `fit(resume=state)` continues exactly where that state left off.
"""

from __future__ import annotations

import random
from collections.abc import Callable
from dataclasses import dataclass, field, replace

import numpy as np
from deap import base, tools

Objective = Callable[[np.ndarray], np.ndarray]


@dataclass(frozen=True)
class GASettings:
    """MATLAB ga options the thesis names (population, stall limit) and MATLAB's defaults."""

    population: int = 200
    max_generations: int = 1000
    stall_generations: int = 50
    tolerance: float = 1e-6
    elite_fraction: float = 0.05
    crossover_fraction: float = 0.8
    mutation_eta: float = 20.0
    seed: int = 0
    chunks: int = 1  # pieces the population is split into for an executor
    start: tuple[float, ...] | None = None  # an individual of the first generation (a warm start)


@dataclass
class GAState:
    """Everything needed to continue a run: a checkpoint."""

    generation: int
    population: np.ndarray  # (n, D)
    scores: np.ndarray  # (n,)
    best_history: list[float] = field(default_factory=list)
    rng_state: dict = field(default_factory=dict)

    @property
    def best(self) -> np.ndarray:
        return self.population[int(np.argmin(self.scores))]

    @property
    def best_score(self) -> float:
        return float(np.min(self.scores))


class _Scaled(base.Fitness):
    weights = (1.0,)  # selection maximises the rank-scaled expectation


class _Individual(list):
    def __init__(self, genes, expectation: float):
        super().__init__(genes)
        self.fitness = _Scaled((expectation,))


def score_population(
    objective: Objective, population: np.ndarray, chunks: int = 1, executor=None
) -> np.ndarray:
    """objective over the whole population, in `chunks` pieces on a map-style executor."""
    if executor is None or chunks <= 1:
        return np.asarray(objective(population), dtype=float)
    pieces = np.array_split(population, chunks)
    return np.concatenate([np.asarray(s, dtype=float) for s in executor.map(objective, pieces)])


def _rank_expectation(scores: np.ndarray) -> np.ndarray:
    """MATLAB's rank scaling: expectation proportional to 1/sqrt(rank), rank 1 = best."""
    ranks = np.empty(len(scores))
    ranks[np.argsort(scores, kind="stable")] = np.arange(1, len(scores) + 1)
    expectation = 1 / np.sqrt(ranks)
    return expectation / expectation.sum()


def _next_generation(
    state: GAState, bounds: np.ndarray, settings: GASettings, rng: np.random.Generator
) -> np.ndarray:
    n, dims = state.population.shape
    n_elite = elite_count(n, settings)
    n_cross = int(round(settings.crossover_fraction * (n - n_elite)))
    n_mutate = n - n_elite - n_cross
    order = np.argsort(state.scores, kind="stable")
    expectation = _rank_expectation(state.scores)
    individuals = [
        _Individual(g, e) for g, e in zip(state.population.tolist(), expectation, strict=True)
    ]
    saved = random.getstate()  # DEAP draws from the random module: seed it, then restore it
    random.seed(int(rng.integers(2**63)))
    try:
        parents = tools.selStochasticUniversalSampling(individuals, 2 * n_cross + n_mutate)
        random.shuffle(parents)
        children = []
        for a, b in zip(parents[0 : 2 * n_cross : 2], parents[1 : 2 * n_cross : 2], strict=True):
            child, _ = tools.cxUniform(list(a), list(b), indpb=0.5)
            children.append(child)
        low, high = bounds[:, 0].tolist(), bounds[:, 1].tolist()
        for parent in parents[2 * n_cross :]:
            (mutant,) = tools.mutPolynomialBounded(
                list(parent), eta=settings.mutation_eta, low=low, up=high, indpb=1.0 / dims
            )
            children.append(mutant)
    finally:
        random.setstate(saved)
    return np.vstack([state.population[order[:n_elite]], np.asarray(children, dtype=float)])


def elite_count(n: int, settings: GASettings) -> int:
    """Elite children: MATLAB's default, 5% of the population, at least one."""
    return max(1, int(np.ceil(settings.elite_fraction * n)))


def stall_count(history: list[float], settings: GASettings) -> int:
    """Generations since the best error last improved by more than the tolerance (the
    best error never rises: the elite keeps it)."""
    best = np.asarray(history)
    improved_after = np.flatnonzero(best - best[-1] > settings.tolerance)  # then improved
    return len(best) - 1 if improved_after.size == 0 else len(best) - 2 - int(improved_after[-1])


def stalled(history: list[float], settings: GASettings) -> bool:
    """No improvement of the best error by more than the tolerance in the stall window."""
    return stall_count(history, settings) >= settings.stall_generations


def fit(
    objective: Objective,
    bounds: np.ndarray,
    settings: GASettings = GASettings(),
    *,
    executor=None,
    resume: GAState | None = None,
    on_generation: Callable[[GAState], None] | None = None,
) -> GAState:
    """Minimise objective over the box bounds (D, 2); return the final state."""
    bounds = np.asarray(bounds, dtype=float)
    rng = np.random.default_rng(settings.seed)
    if resume is None:
        population = rng.uniform(bounds[:, 0], bounds[:, 1], (settings.population, len(bounds)))
        if settings.start is not None:
            population[0] = np.clip(settings.start, bounds[:, 0], bounds[:, 1])
        scores = score_population(objective, population, settings.chunks, executor)
        state = GAState(0, population, scores, [float(scores.min())])
        state.rng_state = rng.bit_generator.state
        if on_generation:
            on_generation(state)
    else:
        state = replace(resume, best_history=list(resume.best_history))
        rng.bit_generator.state = resume.rng_state
    while state.generation < settings.max_generations and not stalled(state.best_history, settings):
        population = _next_generation(state, bounds, settings, rng)
        n_elite = elite_count(len(population), settings)
        scores = np.concatenate(
            [
                np.sort(state.scores)[:n_elite],
                score_population(objective, population[n_elite:], settings.chunks, executor),
            ]
        )
        state = GAState(
            state.generation + 1, population, scores, [*state.best_history, float(scores.min())]
        )
        state.rng_state = rng.bit_generator.state
        if on_generation:
            on_generation(state)
    return state
