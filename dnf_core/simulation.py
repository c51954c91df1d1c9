"""Run an architecture for P parameter sets x T trials at once (COSIVINA's Simulator)."""

from __future__ import annotations

from collections.abc import Iterable

import numpy as np

from dnf_core.architecture import Architecture


class Simulation:
    """State of every element, advanced one Euler step at a time.

    ``time`` counts steps from 0 (after ``init``); step k runs every element once, in the
    architecture's order, with ``time = k`` (1-based like COSIVINA).
    """

    def __init__(
        self,
        architecture: Architecture,
        *,
        n_sets: int = 1,
        n_trials: int = 1,
        dt: float = 1.0,
        dtype: type = np.float64,
    ) -> None:
        self.architecture = architecture
        self.n_sets, self.n_trials, self.dt, self.dtype = n_sets, n_trials, dt, dtype
        self._inputs = {
            e.name: [(c.source, c.component) for c in architecture.inputs_of(e.name)]
            for e in architecture.elements
        }
        self.init()

    def init(self) -> None:
        """(Re)initialise every element: fields at h, kernels and traces at 0."""
        self.time = 0
        self.states = {
            e.name: e.init(self.n_sets, self.n_trials, self.dtype)
            for e in self.architecture.elements
        }

    def reset_trials(self, rows: np.ndarray) -> None:
        """Put the given trials back to their initial state (a new scene starts there)
        while the others go on: every state with a trial axis takes its initial values."""
        fresh = {
            e.name: e.init(self.n_sets, self.n_trials, self.dtype)
            for e in self.architecture.elements
        }
        for name, state in self.states.items():
            for key, value in state.items():
                if (
                    isinstance(value, np.ndarray)
                    and value.ndim >= 2
                    and value.shape[1] == self.n_trials
                ):
                    if not value.flags.writeable:  # a broadcast stimulus: re-rendered next step
                        continue
                    value[:, rows] = fresh[name][key][:, rows]

    def step(self) -> None:
        self.time += 1
        for element in self.architecture.elements:
            inputs = [self.states[src][comp] for src, comp in self._inputs[element.name]]
            element.step(self.states[element.name], inputs, self.time, self.dt)

    def run(self, steps: int, record: Iterable[str] = (), every: int = 1) -> dict[str, np.ndarray]:
        """Advance ``steps`` steps; return the recorded components ("field.activation") at
        every ``every``-th step, stacked on a new leading axis."""
        keys = [tuple(r.split(".", 1)) if "." in r else (r, "output") for r in record]
        frames: dict[str, list[np.ndarray]] = {f"{n}.{c}": [] for n, c in keys}
        for _ in range(steps):
            self.step()
            if self.time % every == 0:
                for n, c in keys:
                    frames[f"{n}.{c}"].append(self.states[n][c].copy())
        return {k: np.stack(v) for k, v in frames.items() if v}

    def get(self, name: str, component: str = "output") -> np.ndarray:
        return self.states[name][component]
