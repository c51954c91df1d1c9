"""Synthetic people who decide with a Distance DNF of known parameters (parameter recovery).

In the default cohort a person follows the instructed rule with an adherence below 100 %.
For the recovery experiment (Chapter 4: does fitting find the parameters that made the
data?) a person instead goes for the block a Distance policy field of known parameters
selects: the field runs at the fitting input's rate (one step per `step_s` of trial time,
1/15 of 100 Hz), fed the wrist as the person senses it (Gaussian sensory noise) and the
blocks still on the table; at each decision moment the person goes for the field's
decision, waiting in steps while it has none (up to `max_wait_s`, then the nearest block).
Motor noise is the simulator's own (reach durations, bows, marker noise, dropouts).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

from dnf_core.online import OnlinePolicy
from dnf_core.policies import NO_BLOCK
from pipeline.task_geometry import BLOCK_IDS, Grid


@dataclass(frozen=True)
class FieldDeciderSettings:
    """The generating field and how a person uses it."""

    parameters: Mapping[str, float]
    grid_cell_m: float = 0.03
    step_s: float = 0.15
    sensory_noise_m: float = 0.01
    max_wait_s: float = 2.0
    substeps: int = 1  # field steps per step_s, as the fits' (config chapter4.substeps)


class FieldDecider:
    """One person's field over one trial at a time (`start_trial`), asked at decision
    moments (`choose`); grasps are reported to it (`grasped`) so the field sees the blocks
    leave the table when they did."""

    def __init__(self, settings: FieldDeciderSettings, rng: np.random.Generator) -> None:
        self.settings, self.rng = settings, rng
        self.grid = Grid(settings.grid_cell_m)
        self.params = {k: np.array([v]) for k, v in settings.parameters.items()}

    def start_trial(self, blocks_xy: np.ndarray) -> None:
        """A new trial with blocks at blocks_xy (7, 2) metres; the field starts at rest."""
        cells = self.grid.cells(blocks_xy[:, 0], blocks_xy[:, 1])[None]
        self.field = OnlinePolicy(
            self.params, self.grid.shape, cells, substeps=self.settings.substeps
        )
        self.blocks_xy = blocks_xy
        self.t = 0.0
        self.gone: dict[int, float] = {}

    def grasped(self, block: int, t: float) -> None:
        self.gone[block] = t

    def _advance_to(self, t: float, hand_xy: Callable[[float], np.ndarray]) -> np.ndarray:
        decision = self.field.decision()
        while self.t + self.settings.step_s <= t + 1e-9:
            self.t += self.settings.step_s
            sensed = hand_xy(self.t) + self.rng.normal(0.0, self.settings.sensory_noise_m, 2)
            present = np.array([self.gone.get(b, np.inf) > self.t for b in BLOCK_IDS])
            wrist = self.grid.cells(np.array([sensed[0]]), np.array([sensed[1]]))
            decision = self.field.step(wrist, present[None])
        return decision

    def choose(
        self, t: float, available: list[int], hand_xy: Callable[[float], np.ndarray]
    ) -> tuple[int, float]:
        """The block the person goes for at decision time t (or later, after waiting for
        the field to decide), and the time they go."""
        deadline = t + self.settings.max_wait_s
        decision = self._advance_to(t, hand_xy)
        while int(decision[0]) not in available and t < deadline:
            t += self.settings.step_s
            decision = self._advance_to(t, hand_xy)
        if int(decision[0]) in available and int(decision[0]) != NO_BLOCK:
            return int(decision[0]), t
        hand = hand_xy(t)
        distances = [np.hypot(*(self.blocks_xy[b - 1] - hand)) for b in available]
        return available[int(np.argmin(distances))], t
