"""Split a batch of parameter sets into shards and step them on several threads.

numpy releases the GIL inside its array kernels and matrix products, so independent
shards of a GA population advance in parallel on threads (measured in benchmarks/).
Shards never exchange data, so each thread runs all steps of its shard at once.
"""

from __future__ import annotations

import dataclasses
import os
from collections.abc import Iterable
from concurrent.futures import Executor, ThreadPoolExecutor

import numpy as np

from dnf_core.architecture import Architecture
from dnf_core.simulation import Simulation


def _slice_sets(element, n_sets: int, part: slice):
    """A copy of an element whose per-parameter-set arrays (leading axis n_sets) are cut."""
    changes = {}
    for f in dataclasses.fields(element):
        value = getattr(element, f.name)
        if callable(value):
            continue
        if isinstance(value, np.ndarray) and value.ndim >= 1 and value.shape[0] == n_sets:
            changes[f.name] = value[part]
    return dataclasses.replace(element, **changes)


def split_sets(
    architecture: Architecture, n_sets: int, n_shards: int
) -> list[tuple[Architecture, int]]:
    """The architecture cut into n_shards contiguous groups of parameter sets."""
    bounds = np.linspace(0, n_sets, n_shards + 1).round().astype(int)
    shards = []
    for lo, hi in zip(bounds[:-1], bounds[1:], strict=False):
        if hi > lo:
            part = slice(lo, hi)
            elements = [_slice_sets(e, n_sets, part) for e in architecture.elements]
            shards.append(
                (Architecture(elements=elements, connections=architecture.connections), hi - lo)
            )
    return shards


class ShardedSimulation:
    """A ``Simulation`` of n_sets parameter sets run as shards on an executor's threads.

    Stimulus schedules (functions of the step) must return arrays shared by all parameter
    sets (leading axis 1), since a function cannot be cut into shards.
    """

    def __init__(
        self,
        architecture: Architecture,
        *,
        n_sets: int,
        n_trials: int = 1,
        dt: float = 1.0,
        dtype: type = np.float64,
        shards: int | None = None,
        executor: Executor | None = None,
    ) -> None:
        self.n_shards = shards or min(os.cpu_count() or 1, n_sets)
        self.executor = executor or ThreadPoolExecutor(self.n_shards)
        self.simulations = [
            Simulation(arch, n_sets=size, n_trials=n_trials, dt=dt, dtype=dtype)
            for arch, size in split_sets(architecture, n_sets, self.n_shards)
        ]

    def run(self, steps: int, record: Iterable[str] = (), every: int = 1) -> dict[str, np.ndarray]:
        record = list(record)
        parts = list(self.executor.map(lambda s: s.run(steps, record, every), self.simulations))
        return {k: np.concatenate([p[k] for p in parts], axis=1) for k in parts[0]}

    def get(self, name: str, component: str = "output") -> np.ndarray:
        return np.concatenate([s.get(name, component) for s in self.simulations], axis=0)
