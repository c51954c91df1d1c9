"""Policy models of Section 4.5 as architectures, and their replay over logged trials.

A replay feeds recorded scenes (block positions, which blocks are still on the table, the
wrist) into a 2D field over the table top, one field step per recorded sample, and reads
the predicted block off the field after each sample (Sections 4.7-4.8): the on-table block
under the field's one supra-threshold peak, no block where none is above threshold, and
"undecided" where several are (a field that has not selected is never right).

- Distance policy (4.5.1): stimuli at every block on the table and at the wrist (width s_w).
- Policy integrator (4.5.3): the same field, but only the blocks on the colour policy's
  shortlist (the colour `dnf_core.colour_policy` selects) are stimulated, so the distance
  rule chooses among them.
- The negotiation layer (4.5.4) sits on top of these fields: `dnf_core.negotiation`.

Every parameter is a (P,) array, one entry per parameter set (a GA population), and all
trials run together: one call replays P x T trials.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Iterator
from dataclasses import dataclass

import numpy as np

from dnf_core.architecture import Architecture
from dnf_core.elements import GaussStimulus, MixtureKernel, NeuralField
from dnf_core.readout import SEVERAL, activation_at, selected_candidate
from dnf_core.simulation import Simulation

# Section 4.6: the nine parameters the GA tunes per field.
PARAMETERS: tuple[str, ...] = ("tau", "h", "c_e", "s_e", "c_i", "s_i", "beta", "c_gi", "s_w")
NO_BLOCK = 0  # the label and prediction "no block" (none left, or no block above threshold)
UNDECIDED = -1  # the prediction where several blocks are above threshold; never a label


@dataclass(frozen=True)
class Scenes:
    """T recorded trials of up to S samples each, in field cells (row, column).

    blocks (T, K, 2) block centres; present (T, S, K) whether block k is on the table (and,
    for the integrator, on the shortlist); wrist (T, S, 2); valid (T, S) False on padding;
    labels (T, S) the block grasped next, 1..K, or NO_BLOCK; for dyads partner_wrist
    (T, S, 2) and partner_labels (T, S), the other agent's at the same samples (for the
    negotiation layer and its partner field).
    """

    shape: tuple[int, int]
    blocks: np.ndarray
    present: np.ndarray
    wrist: np.ndarray
    valid: np.ndarray
    labels: np.ndarray
    partner_wrist: np.ndarray | None = None
    partner_labels: np.ndarray | None = None

    @property
    def n_trials(self) -> int:
        return self.blocks.shape[0]

    @property
    def n_samples(self) -> int:
        return self.present.shape[1]

    def _cut(self, trials, samples: slice) -> Scenes:
        per_sample = ("present", "wrist", "valid", "labels", "partner_wrist", "partner_labels")
        changes = {
            name: None if getattr(self, name) is None else getattr(self, name)[trials, samples]
            for name in per_sample
        }
        return dataclasses.replace(self, blocks=self.blocks[trials], **changes)

    def trimmed(self) -> Scenes:
        """The same scenes without the padding after the longest trial."""
        n = int(self.valid.sum(axis=1).max()) if self.n_trials else 0
        return self._cut(slice(None), slice(0, n))

    def length_buckets(self, buckets: int) -> list[np.ndarray]:
        """Trial indices in about equal groups of similar length (shortest first)."""
        order = np.argsort(self.valid.sum(axis=1), kind="stable")
        return [part for part in np.array_split(order, min(buckets, self.n_trials)) if part.size]

    def subset(self, trials: np.ndarray) -> Scenes:
        """The scenes of some trials only."""
        return self._cut(trials, slice(None))

    def as_seen_by_partner(self) -> Scenes:
        """The same trials with the partner's wrist and labels in place of the agent's:
        what an internal simulation of the partner is fed and scored on."""
        if self.partner_wrist is None or self.partner_labels is None:
            raise ValueError("these scenes have no partner (dyadic scenes have one)")
        return dataclasses.replace(
            self,
            wrist=self.partner_wrist,
            labels=self.partner_labels,
            partner_wrist=self.wrist,
            partner_labels=self.labels,
        )


@dataclass(frozen=True)
class StimulusSettings:
    """Fixed stimulus properties (Section 4.8: block width constant, 0.5 in the thesis's units)."""

    block_sigma: float = 0.5
    block_amplitude: float = 3.0
    wrist_amplitude: float = 3.0


@dataclass
class SampleClock:
    """Which recorded sample the stimuli show; the replay advances it."""

    sample: int = 0


def wrist_stimulus(
    name: str,
    wrists: np.ndarray,
    s_w: np.ndarray,
    shape: tuple[int, int],
    clock: SampleClock,
    stimuli: StimulusSettings,
) -> GaussStimulus:
    """A bump of width s_w (P,) at the wrist (T, S, 2) of the clock's sample."""
    s_w = np.asarray(s_w, dtype=float)
    n_sets = len(s_w)

    def position(_step: int) -> np.ndarray:
        return wrists[None, :, clock.sample, None, :]  # (1, T, 1, 2): shared by every set

    return GaussStimulus(
        name=name,
        shape=shape,
        positions=position,
        sigma=s_w.reshape(n_sets, 1, 1, 1),
        amplitude=stimuli.wrist_amplitude,
        circular=False,
    )


def block_stimulus(
    name: str, scenes: Scenes, clock: SampleClock, stimuli: StimulusSettings
) -> GaussStimulus:
    """Bumps at the blocks on the table (on the shortlist) at the clock's sample."""

    def amplitude(_step: int) -> np.ndarray:
        return stimuli.block_amplitude * scenes.present[:, clock.sample]

    return GaussStimulus(
        name=name,
        shape=scenes.shape,
        positions=scenes.blocks,
        sigma=stimuli.block_sigma,
        amplitude=amplitude,
        circular=False,
    )


def mixture_kernel(name: str, shape, params) -> MixtureKernel:
    """Eq 4.2's kernel with the parameter sets' c_e, s_e, c_i, s_i, c_gi, zero-padded borders."""
    return MixtureKernel(
        name=name,
        shape=shape,
        c_e=params["c_e"],
        s_e=params["s_e"],
        c_i=params["c_i"],
        s_i=params["s_i"],
        c_gi=params["c_gi"],
        circular=False,
    )


def neural_field(name: str, shape, params) -> NeuralField:
    """Eq 4.1's field with the parameter sets' tau, h and beta."""
    return NeuralField(
        name=name, shape=shape, tau=params["tau"], h=params["h"], beta=params["beta"]
    )


def table_field(
    params: dict[str, np.ndarray],
    scenes: Scenes,
    clock: SampleClock,
    stimuli: StimulusSettings = StimulusSettings(),
) -> Architecture:
    """The 2D table-top field of Eq 4.1-4.2 with block and wrist stimuli (Distance policy;
    the integrator when `scenes.present` is the colour shortlist)."""
    elements = [
        block_stimulus("blocks", scenes, clock, stimuli),
        wrist_stimulus("wrist", scenes.wrist, params["s_w"], scenes.shape, clock, stimuli),
        neural_field("u", scenes.shape, params),
        mixture_kernel("lateral", scenes.shape, params),
    ]
    links = [("blocks", "u"), ("wrist", "u"), ("u", "lateral"), ("lateral", "u")]
    return Architecture.from_links(elements, links)


def _as_sets(params: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    return {k: np.atleast_1d(np.asarray(params[k], dtype=float)) for k in PARAMETERS}


def read_decisions(activation: np.ndarray, blocks: np.ndarray, present: np.ndarray) -> np.ndarray:
    """Section 4.8's readout: the block (1..K) under the field's supra-threshold peak, the
    only block on the table whose cell is above threshold; NO_BLOCK where none is, UNDECIDED
    where several are (the field has not selected). activation (..., T, *shape), blocks
    (T, K, 2), present (T, K) -> (..., T)."""
    chosen = selected_candidate(activation_at(activation, blocks), 0.0, valid=present)
    return np.select([chosen >= 0, chosen == SEVERAL], [chosen + 1, UNDECIDED], NO_BLOCK)


def regime_shares(predictions: np.ndarray, valid: np.ndarray) -> dict[str, float]:
    """Share of valid samples whose field holds no block above threshold, one, and several
    (the selective regime of Section 4.8 is one or none at almost every sample)."""
    decided = predictions[..., valid] if predictions.ndim == valid.ndim else predictions[valid]
    n = max(decided.size, 1)
    return {
        "none": float((decided == NO_BLOCK).sum() / n),
        "one": float((decided > 0).sum() / n),
        "several": float((decided == UNDECIDED).sum() / n),
    }


def _stepped(
    params: dict[str, np.ndarray],
    scenes: Scenes,
    substeps: int,
    stimuli: StimulusSettings,
    dtype: type,
) -> Iterator[tuple[int, int, Simulation]]:
    """The policy field run over the scenes' samples, one parameter set per entry of params:
    (sample, substep, simulation) after every step, for replay and record_activation."""
    clock = SampleClock()
    sim = Simulation(
        table_field(params, scenes, clock, stimuli),
        n_sets=len(params["tau"]),
        n_trials=scenes.n_trials,
        dtype=dtype,
    )
    for sample in range(scenes.n_samples):
        clock.sample = sample
        for k in range(substeps):
            sim.step()
            yield sample, k, sim


def replay(
    params: dict[str, np.ndarray],
    scenes: Scenes,
    substeps: int = 1,
    stimuli: StimulusSettings = StimulusSettings(),
    dtype: type = np.float32,
) -> np.ndarray:
    """Predicted block (1..K, or NO_BLOCK) per parameter set, trial and sample: (P, T, S)."""
    params = _as_sets(params)
    n_sets = len(params["tau"])
    predictions = np.full((n_sets, scenes.n_trials, scenes.n_samples), NO_BLOCK, dtype=np.int8)
    for sample, k, sim in _stepped(params, scenes, substeps, stimuli, dtype):
        if k == substeps - 1:
            predictions[..., sample] = read_decisions(
                sim.get("u", "activation"), scenes.blocks, scenes.present[:, sample]
            )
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
    stimuli: StimulusSettings | None = None,
) -> np.ndarray:
    """Activation of the field after each of the given samples, in increasing order, for
    the first parameter set: (len(samples), T, *shape). For figures."""
    samples = sorted(set(samples))
    params = {k: v[:1] for k, v in _as_sets(params).items()}
    frames = []
    for sample, k, sim in _stepped(
        params, scenes, substeps, stimuli or StimulusSettings(), np.float32
    ):
        if k == substeps - 1 and sample in samples:
            frames.append(sim.get("u", "activation")[0].copy())
        if k == substeps - 1 and sample >= samples[-1]:
            break
    return np.stack(frames)
