"""Policy models of Section 4.5 as architectures, and their replay over logged trials.

A replay feeds recorded scenes (block positions, which blocks are still on the table, the
wrist) into a 2D field over the table top, one field step per recorded sample, and reads
the predicted block off the field after each sample (Section 4.7): the on-table block
whose cell carries the highest supra-threshold activation, or no decision.

- Distance policy (4.5.1): stimuli at every block on the table and at the wrist (width s_w).
- Policy integrator (4.5.3): the same field, but only the blocks on the colour policy's
  shortlist (the colour `dnf_core.colour_policy` selects) are stimulated, so the distance
  rule chooses among them.
- Negotiation layer (4.5.4): the own field and a field simulating the partner (fed the
  partner's wrist), each with the lateral kernel of Eq 4.2, coupled both ways through the
  kernel's inhibitory part (c_i, s_i, c_gi): where the partner's simulated decision forms
  a peak, the own field is inhibited. Our reading of "the interaction kernel ... of two
  DNFs ... is adjusted": the nine parameters keep their names and meaning, and the
  coupling reuses the inhibition, which is what the thesis says differs between serial
  (more global) and parallel (more local inhibition) dyads. Each coupling is then the
  source field's own lateral inhibition: one convolution serves both.

Every parameter is a (P,) array, one entry per parameter set (a GA population), and all
trials run together: one call replays P x T trials.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dnf_core.architecture import Architecture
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
    labels (T, S) the block grasped next, 1..K, or NO_BLOCK; partner_wrist (T, S, 2) the
    other agent's wrist, for the negotiation layer.
    """

    shape: tuple[int, int]
    blocks: np.ndarray
    present: np.ndarray
    wrist: np.ndarray
    valid: np.ndarray
    labels: np.ndarray
    partner_wrist: np.ndarray | None = None

    @property
    def n_trials(self) -> int:
        return self.blocks.shape[0]

    @property
    def n_samples(self) -> int:
        return self.present.shape[1]

    def trimmed(self) -> Scenes:
        """The same scenes without the padding after the longest trial."""
        n = int(self.valid.sum(axis=1).max()) if self.n_trials else 0
        partner = None if self.partner_wrist is None else self.partner_wrist[:, :n]
        return Scenes(
            self.shape,
            self.blocks,
            self.present[:, :n],
            self.wrist[:, :n],
            self.valid[:, :n],
            self.labels[:, :n],
            partner,
        )

    def length_buckets(self, buckets: int) -> list[np.ndarray]:
        """Trial indices in about equal groups of similar length (shortest first)."""
        order = np.argsort(self.valid.sum(axis=1), kind="stable")
        return [part for part in np.array_split(order, min(buckets, self.n_trials)) if part.size]

    def subset(self, trials: np.ndarray) -> Scenes:
        """The scenes of some trials only."""
        partner = None if self.partner_wrist is None else self.partner_wrist[trials]
        return Scenes(
            self.shape,
            self.blocks[trials],
            self.present[trials],
            self.wrist[trials],
            self.valid[trials],
            self.labels[trials],
            partner,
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


def _wrist_stimulus(name, wrists, params, scenes, clock, stimuli) -> GaussStimulus:
    n_sets = len(params["tau"])

    def position(_step: int) -> np.ndarray:
        at = wrists[:, clock.sample, None, :]  # (T, 1, 2)
        return np.broadcast_to(at, (n_sets, *at.shape))

    return GaussStimulus(
        name=name,
        shape=scenes.shape,
        positions=position,
        sigma=np.asarray(params["s_w"], dtype=float).reshape(n_sets, 1, 1, 1),
        amplitude=stimuli.wrist_amplitude,
        circular=False,
    )


def _kernel(name: str, shape, params, split_inhibition: bool = False) -> MixtureKernel:
    return MixtureKernel(
        name=name,
        shape=shape,
        c_e=params["c_e"],
        s_e=params["s_e"],
        c_i=params["c_i"],
        s_i=params["s_i"],
        c_gi=params["c_gi"],
        circular=False,
        split_inhibition=split_inhibition,
    )


def table_field(
    params: dict[str, np.ndarray],
    scenes: Scenes,
    clock: SampleClock,
    stimuli: StimulusSettings = StimulusSettings(),
    negotiation: bool = False,
) -> Architecture:
    """The 2D table-top field of Eq 4.1-4.2 with block and wrist stimuli (Distance policy);
    with negotiation, a second field simulating the partner, coupled to it (Section 4.5.4)."""

    def block_amplitude(_step: int) -> np.ndarray:
        return stimuli.block_amplitude * scenes.present[:, clock.sample]

    def field(name: str) -> NeuralField:
        return NeuralField(
            name=name, shape=scenes.shape, tau=params["tau"], h=params["h"], beta=params["beta"]
        )

    blocks = GaussStimulus(
        name="blocks",
        shape=scenes.shape,
        positions=scenes.blocks,
        sigma=stimuli.block_sigma,
        amplitude=block_amplitude,
        circular=False,
    )
    own = _wrist_stimulus("wrist", scenes.wrist, params, scenes, clock, stimuli)
    if not negotiation:
        elements = [blocks, own, field("u"), _kernel("lateral", scenes.shape, params)]
        links = [("blocks", "u"), ("wrist", "u"), ("u", "lateral"), ("lateral", "u")]
    else:
        if scenes.partner_wrist is None:
            raise ValueError("the negotiation layer needs scenes with partner_wrist")
        partner = _wrist_stimulus(
            "partner_wrist", scenes.partner_wrist, params, scenes, clock, stimuli
        )
        elements = [
            blocks,
            own,
            partner,
            field("u"),
            field("v"),
            _kernel("lateral", scenes.shape, params, split_inhibition=True),
            _kernel("partner_lateral", scenes.shape, params, split_inhibition=True),
        ]
        links = [
            ("blocks", "u"),
            ("wrist", "u"),
            ("blocks", "v"),
            ("partner_wrist", "v"),
            ("u", "lateral"),
            ("lateral", "u"),
            ("v", "partner_lateral"),
            ("partner_lateral", "v"),
            ("partner_lateral.inhibition", "u"),
            ("lateral.inhibition", "v"),
        ]
    return Architecture.from_links(elements, links)


def replay(
    params: dict[str, np.ndarray],
    scenes: Scenes,
    substeps: int = 1,
    stimuli: StimulusSettings = StimulusSettings(),
    dtype: type = np.float32,
    negotiation: bool = False,
) -> np.ndarray:
    """Predicted block (1..K, or NO_BLOCK) per parameter set, trial and sample: (P, T, S),
    read off the own field u."""
    params = {k: np.atleast_1d(np.asarray(params[k], dtype=float)) for k in PARAMETERS}
    clock = SampleClock()
    architecture = table_field(params, scenes, clock, stimuli, negotiation)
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


def replay_error(
    params: dict[str, np.ndarray],
    scenes: Scenes,
    buckets: int = 4,
    **replay_options,
) -> np.ndarray:
    """Eq 4.5's error per parameter set, replaying trials of similar length together so
    that short trials do not run through the longest one's padding (same value as
    error_rate(replay(params, scenes), scenes))."""
    wrong = 0
    for trials in scenes.length_buckets(buckets):
        part = scenes.subset(trials).trimmed()
        predictions = replay(params, part, **replay_options)
        wrong = wrong + ((predictions != part.labels[None]) & part.valid[None]).sum(axis=(1, 2))
    return wrong / scenes.valid.sum()


def error_rate(predictions: np.ndarray, scenes: Scenes) -> np.ndarray:
    """Eq 4.4-4.5: the share of valid samples whose predicted block is not the next one."""
    wrong = (predictions != scenes.labels[None]) & scenes.valid[None]
    return wrong.sum(axis=(1, 2)) / scenes.valid.sum()


def accuracy_per_trial(predictions: np.ndarray, scenes: Scenes) -> np.ndarray:
    """Eq 4.6-4.7 per trial: correct samples and valid samples, (P, T) each."""
    right = ((predictions == scenes.labels[None]) & scenes.valid[None]).sum(axis=2)
    return right, np.broadcast_to(scenes.valid.sum(axis=1), right.shape)


def record_activation(
    params: dict[str, np.ndarray],
    scenes: Scenes,
    samples: list[int],
    substeps: int = 1,
    stimuli: StimulusSettings = StimulusSettings(),
    negotiation: bool = False,
) -> dict[str, np.ndarray]:
    """Activation of the own field u (and the simulated partner v) after each of the given
    samples, in increasing order, for the first parameter set:
    {"u": (len(samples), T, *shape), ...}. For figures."""
    samples = sorted(set(samples))
    params = {k: np.atleast_1d(np.asarray(params[k], dtype=float))[:1] for k in PARAMETERS}
    clock = SampleClock()
    sim = Simulation(
        table_field(params, scenes, clock, stimuli, negotiation), n_trials=scenes.n_trials
    )
    names = ["u", "v"] if negotiation else ["u"]
    frames: dict[str, list[np.ndarray]] = {n: [] for n in names}
    for sample in range(max(samples) + 1):
        clock.sample = sample
        for _ in range(substeps):
            sim.step()
        if sample in samples:
            for n in names:
                frames[n].append(sim.get(n, "activation")[0].copy())
    return {n: np.stack(v) for n, v in frames.items()}
