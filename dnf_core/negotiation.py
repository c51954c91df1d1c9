"""The negotiation layer (Section 4.5.4, Fig 3.1): the agent's own model and its internal
simulation of the partner, coupled so that they negotiate.

"The interaction kernel (W(x, y) in Eq 4.1) of two DNFs of the own agent model and the
partner model is adjusted ... The input to the interaction kernel for the own decision would
be the outcome of the predicted decision of the partner and vice versa", so that "if one of
the agents is approaching the block faster this would lead to inhibition of the other
agent's decision and excitation of the faster-approaching agent's decision". Here:

- two table fields (Eq 4.1), the own (fed the agent's wrist) and the partner (fed the
  partner's wrist: the internal simulation), each with the blocks on the table (on the colour
  shortlist) as stimuli and the trained policy's lateral kernel, which keeps each field
  selective as its individual fit made it;
- each field's output drives the other through a coupling kernel of Eq 4.2's form: local
  excitation c_e G(s_e), local inhibition c_i G(s_i) and a global term c_gi of either sign
  (the kernel "can either inhibit or excite");
- the layer's nine parameters are Section 4.6's nine per field: the fields' tau, h, beta and
  wrist width s_w, and the coupling's c_e, s_e, c_i, s_i, c_gi. Both fields share them: the
  partner is simulated with the agent's own kind of model.

With the coupling off (c_e = c_i = c_gi = 0) and the fields' tau, h, beta, s_w at the
policy's, each field is the trained policy field exactly, so the layer makes the individual
models' decisions (`as_policy`). By symmetry, the partner field of agent A's layer is agent
B's own field. Decisions are read off both fields as off a policy field
(`dnf_core.policies.read_decisions`). Every parameter is a (P,) array, as in
`dnf_core.policies`; the policy is one parameter set.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from dnf_core.architecture import Architecture
from dnf_core.policies import (
    NO_BLOCK,
    PARAMETERS,
    SampleClock,
    Scenes,
    StimulusSettings,
    block_stimulus,
    mixture_kernel,
    neural_field,
    read_decisions,
    wrist_stimulus,
)
from dnf_core.simulation import Simulation

NEGOTIATION_PARAMETERS: tuple[str, ...] = PARAMETERS  # Section 4.6's nine, per field
FIELD_PARAMETERS: tuple[str, ...] = ("tau", "h", "beta", "s_w")  # the fields' own
COUPLING_PARAMETERS: tuple[str, ...] = ("c_e", "s_e", "c_i", "s_i", "c_gi")  # the kernel W
LATERAL = ("c_e", "s_e", "c_i", "s_i", "c_gi")  # the policy's, inside each field


def _sets(params: Mapping, names=PARAMETERS) -> dict[str, np.ndarray]:
    return {k: np.atleast_1d(np.asarray(params[k], dtype=float)) for k in names}


def as_policy(policy: Mapping) -> dict[str, np.ndarray]:
    """The layer that is the policy itself: its fields' parameters, no coupling."""
    policy = _sets(policy)
    return {**{k: policy[k][:1] for k in FIELD_PARAMETERS}, **uncoupled_values()}


def uncoupled_values() -> dict[str, np.ndarray]:
    """The coupling switched off (widths are then irrelevant)."""
    return {"c_e": np.zeros(1), "s_e": np.ones(1), "c_i": np.zeros(1), "s_i": np.ones(1),
            "c_gi": np.zeros(1)}  # fmt: skip


def without_coupling(layer: Mapping) -> dict[str, np.ndarray]:
    """A layer's fields as fitted, with the coupling switched off: what the coupling adds is
    the difference between the layer and this."""
    layer = _sets(layer)
    n = len(layer["tau"])
    off = {k: np.repeat(v, n) for k, v in uncoupled_values().items()}
    return {**{k: layer[k] for k in FIELD_PARAMETERS}, **off}


def layer_architecture(
    policy: Mapping,
    layer: Mapping,
    scenes: Scenes,
    clock: SampleClock,
    stimuli: StimulusSettings | None = None,
) -> Architecture:
    """The own and the partner field over dyadic scenes (their wrist and partner_wrist), each
    with the policy's lateral kernel and the layer's tau, h, beta, s_w, coupled both ways
    through the layer's kernel."""
    if scenes.partner_wrist is None:
        raise ValueError("the negotiation layer needs dyadic scenes (a partner wrist)")
    stimuli = stimuli or StimulusSettings()
    policy, layer = _sets(policy), _sets(layer)
    lateral = {k: policy[k][0] for k in LATERAL}  # one set, shared by every layer set
    fields = {k: layer[k] for k in FIELD_PARAMETERS}
    coupling = {k: layer[k] for k in COUPLING_PARAMETERS}
    shape = scenes.shape
    elements = [
        block_stimulus("blocks", scenes, clock, stimuli),
        wrist_stimulus("own_wrist", scenes.wrist, fields["s_w"], shape, clock, stimuli),
        wrist_stimulus("partner_wrist", scenes.partner_wrist, fields["s_w"], shape, clock, stimuli),
        neural_field("own", shape, fields),
        neural_field("partner", shape, fields),
        mixture_kernel("own_lateral", shape, lateral),
        mixture_kernel("partner_lateral", shape, lateral),
        mixture_kernel("partner_to_own", shape, coupling),
        mixture_kernel("own_to_partner", shape, coupling),
    ]
    links = [
        ("blocks", "own"),
        ("own_wrist", "own"),
        ("own_lateral", "own"),
        ("partner_to_own", "own"),
        ("blocks", "partner"),
        ("partner_wrist", "partner"),
        ("partner_lateral", "partner"),
        ("own_to_partner", "partner"),
        ("own", "own_lateral"),
        ("partner", "partner_lateral"),
        ("partner", "partner_to_own"),
        ("own", "own_to_partner"),
    ]
    return Architecture.from_links(elements, links)


def _stepped(policy, layer, scenes: Scenes, substeps: int, stimuli, dtype):
    """The layer run over the scenes' samples: (sample, substep, simulation) after each step."""
    clock = SampleClock()
    n_sets = len(np.atleast_1d(layer["tau"]))
    sim = Simulation(
        layer_architecture(policy, layer, scenes, clock, stimuli),
        n_sets=n_sets,
        n_trials=scenes.n_trials,
        dtype=dtype,
    )
    for sample in range(scenes.n_samples):
        clock.sample = sample
        for k in range(substeps):
            sim.step()
            yield sample, k, sim


def replay_layer(
    policy: Mapping,
    layer: Mapping,
    scenes: Scenes,
    substeps: int = 1,
    stimuli: StimulusSettings | None = None,
    dtype: type = np.float32,
) -> tuple[np.ndarray, np.ndarray]:
    """Decisions of the own and the partner field per layer parameter set, trial and sample:
    two (P, T, S) arrays of blocks 1..K, NO_BLOCK or UNDECIDED."""
    n_sets = len(np.atleast_1d(layer["tau"]))
    own = np.full((n_sets, scenes.n_trials, scenes.n_samples), NO_BLOCK, dtype=np.int8)
    partner = np.full_like(own, NO_BLOCK)
    for sample, k, sim in _stepped(policy, layer, scenes, substeps, stimuli, dtype):
        if k == substeps - 1:
            present = scenes.present[:, sample]
            own[..., sample] = read_decisions(sim.get("own", "activation"), scenes.blocks, present)
            partner[..., sample] = read_decisions(
                sim.get("partner", "activation"), scenes.blocks, present
            )
    return own, partner


def record_layer(
    policy: Mapping,
    layer: Mapping,
    scenes: Scenes,
    samples: list[int],
    substeps: int = 1,
    stimuli: StimulusSettings | None = None,
) -> dict[str, np.ndarray]:
    """Activation of the own and the partner field after each of the given samples, in
    increasing order, for the first layer set: {"own", "partner"} -> (len(samples), T, *shape).
    For figures."""
    samples = sorted(set(samples))
    first = {k: np.atleast_1d(np.asarray(layer[k], dtype=float))[:1] for k in PARAMETERS}
    frames: dict[str, list] = {"own": [], "partner": []}
    for sample, k, sim in _stepped(policy, first, scenes, substeps, stimuli, np.float32):
        if k == substeps - 1 and sample in samples:
            for name in frames:
                frames[name].append(sim.get(name, "activation")[0].copy())
        if k == substeps - 1 and sample >= samples[-1]:
            break
    return {name: np.stack(v) for name, v in frames.items()}


def layer_error(
    policy: Mapping, layer: Mapping, scenes: Scenes, buckets: int = 4, **replay_options
) -> np.ndarray:
    """Eq 4.5's error of the own decisions per layer parameter set, replaying trials of
    similar length together."""
    wrong = 0
    for trials in scenes.length_buckets(buckets):
        part = scenes.subset(trials).trimmed()
        own, _ = replay_layer(policy, layer, part, **replay_options)
        wrong = wrong + ((own != part.labels[None]) & part.valid[None]).sum(axis=(1, 2))
    return wrong / scenes.valid.sum()
