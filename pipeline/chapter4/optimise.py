"""Minimise a fit's error with its profile's optimiser: the thesis's GA or IPOP-CMA-ES.

A profile (config `chapter4.profiles.<name>`) names the optimiser (`ga`, the thesis's, or
`cmaes`, restarting with a doubled population) and its settings
(`dnf_core.genetic.GASettings`, `dnf_core.cmaes.CMASettings`).
Each fit gets a seed of its own, spawned from the run's seed, the fit's id and its replicate
(numpy SeedSequence), so fits never share an initial population. The state after every
generation is checkpointed and resumed; the step loops run with one BLAS thread each, the
population split over `workers` threads (multi-threaded BLAS on these small products
oversubscribes the cores: benchmarks/bench_policy_fit.py).
"""

from __future__ import annotations

import dataclasses
import pickle
import sys
import time
from collections.abc import Callable, Mapping
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from threadpoolctl import threadpool_limits

from dnf_core import cmaes, genetic
from dnf_core.genetic import stall_count
from pipeline import progress, seeds
from pipeline.io import atomic_path

OPTIMISERS = {
    "ga": (genetic.GASettings, genetic.fit),
    "cmaes": (cmaes.CMASettings, cmaes.fit),
}


@dataclass(frozen=True)
class Optimum:
    """The best parameter vector found, its error, and what it took: generations,
    evaluations, and the best error after each generation against the evaluations spent
    (trace, [[evaluations, best error], ...]); CMA-ES's restarts (runs)."""

    best: np.ndarray
    score: float
    generations: int
    evaluations: int
    trace: list = dataclasses.field(default_factory=list)
    runs: list = dataclasses.field(default_factory=list)


def fit_seed(base: int, fit_id: str, replicate: int) -> int:
    """The seed of one fit: spawned from the run's seed, the fit's id and its replicate."""
    return seeds.integer(base, fit_id, replicate)


def optimiser_settings(profile: Mapping, seed: int, start, workers: int):
    """The optimiser's settings from a profile (its `optimizer` key names it)."""
    name = profile.get("optimizer", "ga")
    if name not in OPTIMISERS:
        raise ValueError(f"unknown optimizer {name!r}; known: {', '.join(OPTIMISERS)}")
    settings_type = OPTIMISERS[name][0]
    options = {k: v for k, v in profile.items() if k != "optimizer"}
    start = None if start is None else tuple(map(float, start))
    return settings_type(seed=seed, chunks=workers, start=start, **options)


def _evaluations(state, settings) -> int:
    if hasattr(state, "evaluations"):
        return state.evaluations
    elite = genetic.elite_count(settings.population, settings)
    return settings.population + state.generation * (settings.population - elite)


def _trace(state, settings) -> list[list[float]]:
    """[evaluations, best error] after each generation (the GA's generation 0 included)."""
    if hasattr(state, "evaluation_history"):
        spent = state.evaluation_history
    else:
        elite = genetic.elite_count(settings.population, settings)
        spent = [settings.population + g * (settings.population - elite)
                 for g in range(len(state.best_history))]  # fmt: skip
    return [[int(e), float(b)] for e, b in zip(spent, state.best_history, strict=True)]


def _on_generation(path: Path, key: dict, console, settings) -> Callable:
    """Checkpoint each generation, advance the console's bar and log a line. The GA's bar
    counts generations up to the earliest the stall rule (or the budget) can stop at, so its
    ETA is a lower bound that moves out whenever the best error improves; CMA-ES's counts
    evaluations against its budget (its restarts end when `cma` says a run converged)."""

    def on_generation(state) -> None:
        with atomic_path(path) as tmp:
            tmp.write_bytes(pickle.dumps({"key": key, "state": state}))
        status = {"best": f"{state.best_score:.4f}", "mean": f"{np.mean(state.scores):.4f}"}
        if isinstance(settings, cmaes.CMASettings):
            status["run"] = f"{state.run + 1} (population {len(state.scores)})"
            console.total, console.n = settings.evaluations, state.evaluations
        else:
            stall = stall_count(state.best_history, settings)
            status["stall"] = f"{stall}/{settings.stall_generations}"
            earliest = state.generation + settings.stall_generations - stall
            console.total = min(settings.max_generations, earliest)
            console.n = state.generation
        console.set_postfix(status)
        console.refresh()
        fields = " ".join(f"{k} {v}" for k, v in status.items())
        print(f"generation {state.generation}: {fields}", file=sys.stderr, flush=True)

    return on_generation


def _resume(path: Path, key: dict):
    """The checkpoint of an interrupted fit with the same settings, if there is one."""
    if not path.exists():
        return None
    saved = pickle.loads(path.read_bytes())
    return saved["state"] if saved.get("key") == key else None


def minimise(
    objective: Callable[[np.ndarray], np.ndarray],
    bounds: np.ndarray,
    profile: Mapping,
    *,
    seed: int,
    name: str,
    checkpoint: Path,
    identity: Mapping,
    start=None,
    workers: int = 1,
) -> Optimum:
    """Run (or resume from `checkpoint`) the profile's optimiser on objective over the box
    `bounds`. `identity` names what is fitted (input, model): a checkpoint of another fit is
    not resumed."""
    kind = profile.get("optimizer", "ga")
    settings = optimiser_settings(profile, seed, start, workers)
    key = {"name": name, "optimizer": kind, "settings": dataclasses.asdict(settings), **identity}
    resume = _resume(checkpoint, key)
    started = time.perf_counter()
    with (
        threadpool_limits(1),
        ThreadPoolExecutor(max_workers=workers) as executor,
        progress.bar(
            total=(
                settings.evaluations
                if kind == "cmaes"
                else min(settings.max_generations, settings.stall_generations)
            ),
            desc=name,
            unit="eval" if kind == "cmaes" else "gen",
            initial=(resume.evaluations if kind == "cmaes" else resume.generation) if resume else 0,
            leave=False,
        ) as console,
    ):
        state = OPTIMISERS[kind][1](
            objective,
            bounds,
            settings,
            executor=executor,
            resume=resume,
            on_generation=_on_generation(checkpoint, key, console, settings),
        )
    evaluations = _evaluations(state, settings)
    print(
        f"{name}: {state.generation} generations, {evaluations} evaluations "
        f"in {time.perf_counter() - started:.1f} s",
        file=sys.stderr,
    )
    checkpoint.unlink(missing_ok=True)
    return Optimum(
        np.asarray(state.best, dtype=float),
        float(state.best_score),
        state.generation,
        evaluations,
        _trace(state, settings),
        list(getattr(state, "runs", [])),
    )
