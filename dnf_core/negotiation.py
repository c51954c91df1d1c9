"""The negotiation layer (Section 4.5.4, Fig 3.1), on top of the trained policy models.

"A simulation of the predicted partners' actions runs simultaneously with the 'own' model
... and their outcome is fed into the negotiation layer", whose interaction kernel W (Eq
4.1-4.2) "can either inhibit or excite the outcome of either model". Here:

- the own policy field (the agent's trained model, fed its own wrist) and the partner
  field (the same trained model fed the partner's wrist: the internal simulation) keep their
  fitted parameters; their activations are computed once and recorded
  (`dnf_core.policies.policy_activation`);
- two negotiation fields ride on those activations (`ModulatedField`: activation = policy
  activation + a deviation d with tau dd/dt = -d + coupling), and each field's output drives
  the other's deviation through a full Eq 4.2 kernel: local excitation c_e G(s_e), local
  inhibition c_i G(s_i), a global term c_gi of either sign;
- the agent's decision is read off its negotiation field as off a policy field (Section
  4.7): the on-table block with the highest supra-threshold activation.

The layer's parameters (NEGOTIATION_PARAMETERS) are its fields' time scale and slope and the
coupling kernel, one set for both directions. With the coupling off (c_e = c_i = c_gi = 0)
the deviations stay 0 and the layer makes exactly the decisions of the policy fields under
it. Every parameter is a (P,) array, as in `dnf_core.policies`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dnf_core.architecture import Architecture
from dnf_core.elements import ModulatedField, ScheduledInput
from dnf_core.policies import (
    NO_BLOCK,
    Scenes,
    StimulusSettings,
    mixture_kernel,
    policy_activation,
    read_decisions,
)
from dnf_core.simulation import Simulation

NEGOTIATION_PARAMETERS: tuple[str, ...] = ("tau", "beta", "c_e", "s_e", "c_i", "s_i", "c_gi")


@dataclass(frozen=True)
class LayerInputs:
    """What the layer runs on, for T rows (an agent in a trial each).

    own, partner (T, S * substeps, *shape): the policy fields' activations after every
    step, fed the agent's and the partner's wrist; blocks (T, K, 2); present (T, S, K);
    valid (T, S); labels (T, S) the agent's next block; partner_labels (T, S) the
    partner's next block at the same samples (for the partner field's score).
    """

    own: np.ndarray
    partner: np.ndarray
    blocks: np.ndarray
    present: np.ndarray
    valid: np.ndarray
    labels: np.ndarray
    partner_labels: np.ndarray
    substeps: int = 1

    @property
    def n_trials(self) -> int:
        return self.blocks.shape[0]

    def subset(self, rows: np.ndarray) -> LayerInputs:
        """Some rows only, without the padding after the longest of them."""
        n = int(self.valid[rows].sum(axis=1).max()) if len(rows) else 0
        steps = n * self.substeps
        return LayerInputs(
            self.own[rows, :steps],
            self.partner[rows, :steps],
            self.blocks[rows],
            self.present[rows, :n],
            self.valid[rows, :n],
            self.labels[rows, :n],
            self.partner_labels[rows, :n],
            self.substeps,
        )

    def length_buckets(self, buckets: int) -> list[np.ndarray]:
        """Row indices in about equal groups of similar length (shortest first)."""
        order = np.argsort(self.valid.sum(axis=1), kind="stable")
        return [p for p in np.array_split(order, min(buckets, self.n_trials)) if p.size]


def layer_inputs(
    policy: dict[str, np.ndarray],
    scenes: Scenes,
    substeps: int = 1,
    stimuli: StimulusSettings | None = None,
) -> LayerInputs:
    """The layer's inputs from dyadic scenes: the trained policy (one parameter set) fed
    each agent's wrist, and fed the partner's (the internal simulation of the partner)."""
    partner = scenes.as_seen_by_partner()
    stimuli = stimuli or StimulusSettings()
    return LayerInputs(
        own=policy_activation(policy, scenes, substeps, stimuli),
        partner=policy_activation(policy, partner, substeps, stimuli),
        blocks=scenes.blocks,
        present=scenes.present,
        valid=scenes.valid,
        labels=scenes.labels,
        partner_labels=partner.labels,
        substeps=substeps,
    )


def layer(params: dict[str, np.ndarray], inputs: LayerInputs, clock: list[int]) -> Architecture:
    """The two negotiation fields on the recorded policy activations, coupled both ways.
    clock[0] is the step the recorded activations are read at (the replay advances it)."""

    def recorded(array):
        return lambda _step: array[:, clock[0]]

    return layer_architecture(
        params, inputs.own.shape[2:], recorded(inputs.own), recorded(inputs.partner)
    )


def layer_architecture(params: dict[str, np.ndarray], shape, own, partner) -> Architecture:
    """The two negotiation fields riding on the activations own(step) and partner(step)
    of the policy fields under them ((T, *shape) arrays), coupled both ways."""
    elements = [
        ScheduledInput(name="own_policy", shape=shape, values=own),
        ScheduledInput(name="partner_policy", shape=shape, values=partner),
        ModulatedField(name="own", shape=shape, tau=params["tau"], beta=params["beta"]),
        ModulatedField(name="partner", shape=shape, tau=params["tau"], beta=params["beta"]),
        mixture_kernel("partner_to_own", shape, params),
        mixture_kernel("own_to_partner", shape, params),
    ]
    links = [
        ("own_policy", "own"),  # a modulated field's first input is its base
        ("partner_to_own", "own"),
        ("partner_policy", "partner"),
        ("own_to_partner", "partner"),
        ("partner", "partner_to_own"),
        ("own", "own_to_partner"),
    ]
    return Architecture.from_links(elements, links)


def replay_layer(
    params: dict[str, np.ndarray], inputs: LayerInputs, dtype: type = np.float32
) -> tuple[np.ndarray, np.ndarray]:
    """Decisions of the own and the partner negotiation field per parameter set, row and
    sample: two (P, T, S) arrays of blocks 1..K or NO_BLOCK."""
    params = {k: np.atleast_1d(np.asarray(params[k], dtype=float)) for k in NEGOTIATION_PARAMETERS}
    n_sets, (n_trials, n_samples) = len(params["tau"]), inputs.valid.shape
    clock = [0]
    sim = Simulation(layer(params, inputs, clock), n_sets=n_sets, n_trials=n_trials, dtype=dtype)
    own = np.full((n_sets, n_trials, n_samples), NO_BLOCK, dtype=np.int8)
    partner = np.full_like(own, NO_BLOCK)
    for sample in range(n_samples):
        for k in range(inputs.substeps):
            clock[0] = sample * inputs.substeps + k
            sim.step()
        present = inputs.present[:, sample]
        own[..., sample] = read_decisions(sim.get("own", "activation"), inputs.blocks, present)
        partner[..., sample] = read_decisions(
            sim.get("partner", "activation"), inputs.blocks, present
        )
    return own, partner


def record_layer(
    params: dict[str, np.ndarray], inputs: LayerInputs, samples: list[int], field: str = "own"
) -> np.ndarray:
    """Activation of one negotiation field ("own" or "partner") after each of the given
    samples, in increasing order, for the first parameter set: (len(samples), T, *shape).
    For figures."""
    samples = sorted(set(samples))
    params = {
        k: np.atleast_1d(np.asarray(params[k], dtype=float))[:1] for k in NEGOTIATION_PARAMETERS
    }
    clock = [0]
    sim = Simulation(layer(params, inputs, clock), n_trials=inputs.n_trials)
    frames = []
    for sample in range(max(samples) + 1):
        for k in range(inputs.substeps):
            clock[0] = sample * inputs.substeps + k
            sim.step()
        if sample in samples:
            frames.append(sim.get(field, "activation")[0].copy())
    return np.stack(frames)


def policy_decisions(inputs: LayerInputs) -> tuple[np.ndarray, np.ndarray]:
    """The decisions of the policy fields under the layer, read off their recorded
    activations (the individual models alone: the layer with no coupling), (T, S) each:
    the agent's own, and its simulation of the partner."""
    ends = slice(inputs.substeps - 1, None, inputs.substeps)  # after each sample's last step
    present = inputs.present
    return tuple(
        np.moveaxis(
            read_decisions(
                np.moveaxis(field[:, ends], 1, 0), inputs.blocks, np.moveaxis(present, 1, 0)
            ),
            0,
            1,
        )
        for field in (inputs.own, inputs.partner)
    )


def layer_error(params: dict[str, np.ndarray], inputs: LayerInputs, buckets: int = 4) -> np.ndarray:
    """Eq 4.5's error of the own decisions per parameter set, replaying rows of similar
    length together."""
    wrong = 0
    for rows in inputs.length_buckets(buckets):
        part = inputs.subset(rows)
        own, _ = replay_layer(params, part)
        wrong = wrong + ((own != part.labels[None]) & part.valid[None]).sum(axis=(1, 2))
    return wrong / inputs.valid.sum()
