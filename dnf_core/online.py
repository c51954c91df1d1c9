"""A trained policy field run online: fed the present scene step by step, it decides.

The replays of `dnf_core.policies` feed recorded trials in; here the scene is not known
in advance (a simulated person deciding with a DNF, or the robot of the closed-loop
sessions), so each step is fed the current wrist (or hand) and the blocks still on the
table, and the current decision is read off the field as in the replays (Section 4.8:
the block under the one supra-threshold peak, no block, or undecided). T independent
scenes advance together, as every batch axis in dnf_core. The whole architecture with its
negotiation layer, run the same way, is `dnf_core.online_architecture`.
"""

from __future__ import annotations

import numpy as np

from dnf_core.policies import (
    PARAMETERS,
    Scenes,
    StimulusSettings,
    read_decisions,
    table_field,
)
from dnf_core.simulation import Simulation


class LiveClock:
    """The clock `table_field` reads (always sample 0 of one-sample scenes we overwrite)."""

    sample = 0


class OnlinePolicy:
    """One trained policy field (one parameter set) over T scenes, stepped online.

    blocks (T, K, 2) block cells; each `step(wrist, present)` takes wrist (T, 2) cells and
    present (T, K) and returns the decisions (T,): a block 1..K or NO_BLOCK.
    """

    def __init__(
        self,
        params: dict[str, np.ndarray],
        shape: tuple[int, int],
        blocks: np.ndarray,
        stimuli: StimulusSettings | None = None,
        substeps: int = 1,
        dtype: type = np.float32,
    ) -> None:
        params = {k: np.atleast_1d(np.asarray(params[k], dtype=float))[:1] for k in PARAMETERS}
        stimuli = stimuli or StimulusSettings()
        self.blocks = np.asarray(blocks, dtype=float)
        n = self.blocks.shape[0]
        k = self.blocks.shape[1]
        # one-sample scenes whose wrist and present arrays each step overwrites in place
        self.scenes = Scenes(
            shape,
            self.blocks,
            np.ones((n, 1, k), dtype=bool),
            np.zeros((n, 1, 2)),
            np.ones((n, 1), dtype=bool),
            np.zeros((n, 1), dtype=np.int64),
        )
        self.substeps = substeps
        self.sim = Simulation(
            table_field(params, self.scenes, LiveClock(), stimuli), n_trials=n, dtype=dtype
        )

    def step(self, wrist: np.ndarray, present: np.ndarray) -> np.ndarray:
        """Advance one sample (its substeps) with this wrist and these blocks; decide."""
        self.scenes.wrist[:, 0] = wrist
        self.scenes.present[:, 0] = present
        for _ in range(self.substeps):
            self.sim.step()
        return self.decision()

    def decision(self) -> np.ndarray:
        return read_decisions(
            self.sim.get("u", "activation")[0], self.blocks, self.scenes.present[:, 0]
        )

    @property
    def activation(self) -> np.ndarray:
        """(T, *shape) current activation."""
        return self.sim.get("u", "activation")[0]
