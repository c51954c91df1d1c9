"""Policy models of Section 4.5 as architectures, and their replay over logged trials.

A replay feeds recorded scenes (block positions, which blocks are still on the table, the
wrist) into a 2D field over the table top, one field step per recorded sample, and reads
the predicted block off the field after each sample (Section 4.7): the on-table block
whose cell carries the highest supra-threshold activation, or no decision.

- Distance policy (4.5.1): stimuli at every block on the table and at the wrist (width s_w).
- Policy integrator (4.5.3): the same field, but only the blocks on the colour policy's
  shortlist are stimulated, so the distance rule chooses among them.

Every parameter is a (P,) array, one entry per parameter set (a GA population), and all
trials run together: one call replays P x T trials.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dnf_core.architecture import Architecture, Connection
from dnf_core.elements import GaussStimulus, MixtureKernel, NeuralField
from dnf_core.readout import NO_DECISION, activation_at, best_candidate
from dnf_core.simulation import Simulation

# Section 4.6: the nine parameters the GA tunes per field.
PARAMETERS: tuple[str, ...] = ("tau", "h", "c_e", "s_e", "c_i", "s_i", "beta", "c_gi", "s_w")
NO_BLOCK = 0  # the label and prediction "no block" (none left, or no decision)


@dataclass(frozen=True)
class Scenes:
    """T recorded trials of up to S samples each, in field cells (row, column).

    blocks (T, K, 2) block centres; present (T, S, K) whether block k is on the table (and,
    for the integrator, on the shortlist); wrist (T, S, 2); valid (T, S) False on padding;
    labels (T, S) the block grasped next, 1..K, or NO_BLOCK.
    """

    shape: tuple[int, int]
    blocks: np.ndarray
    present: np.ndarray
    wrist: np.ndarray
    valid: np.ndarray
    labels: np.ndarray

    @property
    def n_trials(self) -> int:
        return self.blocks.shape[0]

    @property
    def n_samples(self) -> int:
        return self.present.shape[1]

    def subset(self, trials: np.ndarray) -> Scenes:
        """The scenes of some trials only."""
        return Scenes(
            self.shape,
            self.blocks[trials],
            self.present[trials],
            self.wrist[trials],
            self.valid[trials],
            self.labels[trials],
        )


@dataclass(frozen=True)
class StimulusSettings:
    """Fixed stimulus properties (Section 4.8: block width constant, 0.5 in the thesis's units)."""

    block_sigma: float = 1.0
    block_amplitude: float = 3.0
    wrist_amplitude: float = 3.0


@dataclass
class SampleClock:
    """Which recorded sample the stimuli show; the replay advances it."""

    sample: int = 0


def table_field(
    params: dict[str, np.ndarray],
    scenes: Scenes,
    clock: SampleClock,
    stimuli: StimulusSettings = StimulusSettings(),
) -> Architecture:
    """The 2D table-top field of Eq 4.1-4.2 with block and wrist stimuli (Distance policy)."""
    n_sets = len(params["tau"])

    def block_amplitude(_step: int) -> np.ndarray:
        return stimuli.block_amplitude * scenes.present[:, clock.sample]

    def wrist_position(_step: int) -> np.ndarray:
        at = scenes.wrist[:, clock.sample, None, :]  # (T, 1, 2)
        return np.broadcast_to(at, (n_sets, *at.shape))

    wrist_sigma = np.asarray(params["s_w"], dtype=float).reshape(n_sets, 1, 1, 1)
    elements = [
        GaussStimulus(
            name="blocks",
            shape=scenes.shape,
            positions=scenes.blocks,
            sigma=stimuli.block_sigma,
            amplitude=block_amplitude,
            circular=False,
        ),
        GaussStimulus(
            name="wrist",
            shape=scenes.shape,
            positions=wrist_position,
            sigma=wrist_sigma,
            amplitude=stimuli.wrist_amplitude,
            circular=False,
        ),
        NeuralField(
            name="u", shape=scenes.shape, tau=params["tau"], h=params["h"], beta=params["beta"]
        ),
        MixtureKernel(
            name="lateral",
            shape=scenes.shape,
            c_e=params["c_e"],
            s_e=params["s_e"],
            c_i=params["c_i"],
            s_i=params["s_i"],
            c_gi=params["c_gi"],
            circular=False,
        ),
    ]
    connections = [
        Connection(source="blocks", target="u"),
        Connection(source="wrist", target="u"),
        Connection(source="u", target="lateral"),
        Connection(source="lateral", target="u"),
    ]
    return Architecture(elements=elements, connections=connections)


def replay(
    params: dict[str, np.ndarray],
    scenes: Scenes,
    substeps: int = 1,
    stimuli: StimulusSettings = StimulusSettings(),
    dtype: type = np.float32,
) -> np.ndarray:
    """Predicted block (1..K, or NO_BLOCK) per parameter set, trial and sample: (P, T, S)."""
    params = {k: np.atleast_1d(np.asarray(params[k], dtype=float)) for k in PARAMETERS}
    clock = SampleClock()
    architecture = table_field(params, scenes, clock, stimuli)
    n_sets = len(params["tau"])
    sim = Simulation(architecture, n_sets=n_sets, n_trials=scenes.n_trials, dtype=dtype)
    predictions = np.full((n_sets, scenes.n_trials, scenes.n_samples), NO_BLOCK, dtype=np.int8)
    for sample in range(scenes.n_samples):
        clock.sample = sample
        for _ in range(substeps):
            sim.step()
        values = activation_at(sim.get("u", "activation"), scenes.blocks)  # (P, T, K)
        best = best_candidate(values, 0.0, valid=scenes.present[:, sample])
        predictions[..., sample] = np.where(best == NO_DECISION, NO_BLOCK, best + 1)
    return predictions


def error_rate(predictions: np.ndarray, scenes: Scenes) -> np.ndarray:
    """Eq 4.4-4.5: the share of valid samples whose predicted block is not the next one."""
    wrong = (predictions != scenes.labels[None]) & scenes.valid[None]
    return wrong.sum(axis=(1, 2)) / scenes.valid.sum()


def accuracy_per_trial(predictions: np.ndarray, scenes: Scenes) -> np.ndarray:
    """Eq 4.6-4.7 per trial: correct samples and valid samples, (P, T) each."""
    right = ((predictions == scenes.labels[None]) & scenes.valid[None]).sum(axis=2)
    return right, np.broadcast_to(scenes.valid.sum(axis=1), right.shape)
