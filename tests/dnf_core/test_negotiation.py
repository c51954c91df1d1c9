"""The negotiation layer on hand-made dyads whose answer is known (Section 4.5.4)."""

import dataclasses

import numpy as np
import pytest

from dnf_core import Architecture, ModulatedField, ScheduledInput, Simulation
from dnf_core.negotiation import LayerInputs, layer_error, replay_layer
from dnf_core.policies import NO_BLOCK, Scenes, policy_activation, replay

SHAPE = (20, 30)
BLOCKS = np.array([[10.0, 5], [10, 15], [10, 25]])
# The selective Distance field of tests/dnf_core/test_policies.py.
POLICY = dict(
    tau=[5.0], h=[-4.0], c_e=[10.0], s_e=[2.0], c_i=[5.0], s_i=[6.0], beta=[4.0],
    c_gi=[-0.01], s_w=[3.0],
)  # fmt: skip
OFF = dict(tau=[3.0], beta=[4.0], c_e=[0.0], s_e=[2.0], c_i=[0.0], s_i=[2.0], c_gi=[0.0])


def reach(start, goal, samples, arrive):
    """Wrist cells moving from start to goal in `arrive` samples, then resting there."""
    s = np.clip(np.arange(samples) / arrive, 0, 1)[:, None]
    return np.asarray(start, float) + s * (np.asarray(goal, float) - np.asarray(start, float))


def dyad(own_paths, partner_paths) -> Scenes:
    own, partner = np.stack(own_paths), np.stack(partner_paths)
    n, samples = own.shape[:2]
    return Scenes(
        SHAPE,
        np.tile(BLOCKS, (n, 1, 1)),
        np.ones((n, samples, 3), bool),
        own,
        np.ones((n, samples), bool),
        np.full((n, samples), 3),
        partner,
    )


def inputs(scenes: Scenes, policy=POLICY) -> LayerInputs:
    """The layer's inputs: the trained policy fed each agent's wrist and the partner's."""
    partner = dataclasses.replace(scenes, wrist=scenes.partner_wrist)
    return LayerInputs(
        own=policy_activation(policy, scenes),
        partner=policy_activation(policy, partner),
        blocks=scenes.blocks,
        present=scenes.present,
        valid=scenes.valid,
        labels=scenes.labels,
        partner_labels=scenes.labels,
    )


def test_with_the_coupling_off_the_layer_makes_the_policys_decisions_exactly():
    rng = np.random.default_rng(3)
    own = [
        rng.uniform([2, 2], [18, 28]) + np.cumsum(rng.normal(0, 0.8, (30, 2)), 0) for _ in "abcd"
    ]
    partner = [reach(rng.uniform([0, 0], [19, 29]), BLOCKS[k % 3], 30, 12 + k) for k in range(4)]
    scenes = dyad(own, partner)
    layer_in = inputs(scenes)
    free = {**OFF, "tau": [1.5, 7.0], "beta": [1.0, 9.0], "s_e": [1.0, 5.0], "s_i": [2.0, 9.0]}
    free = {k: v * 2 if len(v) == 1 else v for k, v in free.items()}
    with_layer, partner_field = replay_layer(free, layer_in)
    alone = replay(POLICY, scenes)[0]
    assert (alone != NO_BLOCK).any() and (alone == NO_BLOCK).any()  # decisions and none
    for k in range(2):
        np.testing.assert_array_equal(with_layer[k], alone)
        np.testing.assert_array_equal(
            partner_field[k],
            replay(POLICY, dataclasses.replace(scenes, wrist=scenes.partner_wrist))[0],
        )


def test_the_policies_decisions_read_off_the_recorded_activations_are_the_replays():
    from dnf_core.negotiation import policy_decisions

    rng = np.random.default_rng(2)
    own = [reach(rng.uniform([0, 0], [19, 29]), BLOCKS[k % 3], 30, 8 + 3 * k) for k in range(4)]
    scenes = dyad(own, own[::-1])
    alone, partner = policy_decisions(inputs(scenes))
    assert (alone != NO_BLOCK).any()
    np.testing.assert_array_equal(alone, replay(POLICY, scenes)[0])
    seen = dataclasses.replace(scenes, wrist=scenes.partner_wrist)
    np.testing.assert_array_equal(partner, replay(POLICY, seen)[0])


# Local inhibition between the two negotiation fields, nothing global.
INHIBIT = dict(tau=[2.0], beta=[4.0], c_e=[0.0], s_e=[1.0], c_i=[30.0], s_i=[1.5], c_gi=[0.0])


def test_local_inhibition_holds_back_the_slower_agent_going_for_the_partners_block():
    goal = BLOCKS[2]
    slow, fast = reach((19, 20), goal, 40, 38), reach((0, 28), goal, 40, 12)
    scenes = dyad([slow, fast], [fast, slow])  # row 0: the slow agent, row 1: the fast one
    alone = replay(POLICY, scenes)[0]
    own, _ = replay_layer(INHIBIT, inputs(scenes))
    approach = slice(26, 36)  # the slow agent is near, the fast one already there
    assert (alone[0, approach] == 3).all()  # without the layer both go for block 3
    assert (own[0, 0, approach] != 3).all()  # with it the slower agent lets it go
    assert (own[0, 1, 15:] == 3).all()  # and the faster one keeps it


def test_global_excitation_moves_a_waiting_agent_on_to_another_block():
    """Excite own decision when the partner is performing another action (Section 4.5.4):
    a hand resting between blocks 2 and 3 forms no decision alone; with the partner going
    for block 3, local inhibition there and a positive global term make it choose block 2."""
    resting = np.tile([12.0, 20.0], (40, 1))
    partner = reach((0, 28), BLOCKS[2], 40, 10)
    scenes = dyad([resting], [partner])
    weak = {**POLICY, "h": [-5.0]}  # a field that needs more than a nearby hand to decide
    alone = replay(weak, scenes)[0, 0]
    excite = {**INHIBIT, "c_gi": [0.3]}
    own, partner_field = replay_layer(excite, inputs(scenes, weak))
    assert (alone == NO_BLOCK).all()
    assert (partner_field[0, 0, 20:] == 3).all()
    assert (own[0, 0, 28:] == 2).all()
    off = {**excite, "c_gi": [0.0]}
    assert (replay_layer(off, inputs(scenes, weak))[0][0, 0] == NO_BLOCK).all()  # it takes c_gi


def test_a_modulated_field_follows_its_drive_with_its_time_scale():
    """d_k = D (1 - (1 - dt/tau)^k) under a constant drive D; activation = base + d."""
    base, drive, tau, steps = -1.5, 2.0, 4.0, 12
    elements = [
        ScheduledInput(name="base", shape=(5,), values=lambda _k: np.full(5, base)),
        ScheduledInput(name="drive", shape=(5,), values=lambda _k: np.full(5, drive)),
        ModulatedField(name="n", shape=(5,), tau=tau, beta=2.0),
    ]
    sim = Simulation(Architecture.from_links(elements, [("base", "n"), ("drive", "n")]))
    trace = sim.run(steps, ["n.deviation", "n.activation", "n.output"])
    k = np.arange(1, steps + 1)
    expected = drive * (1 - (1 - 1 / tau) ** k)
    np.testing.assert_allclose(trace["n.deviation"][:, 0, 0, 0], expected, rtol=1e-12)
    np.testing.assert_allclose(trace["n.activation"][:, 0, 0, 0], base + expected, rtol=1e-12)
    np.testing.assert_allclose(
        trace["n.output"][:, 0, 0, 0], 1 / (1 + np.exp(-2.0 * (base + expected))), rtol=1e-12
    )


def test_the_bucketed_layer_error_equals_the_padded_replay():
    rng = np.random.default_rng(1)
    own = [reach(rng.uniform([0, 0], [19, 29]), BLOCKS[k % 3], 30, 8 + 3 * k) for k in range(5)]
    scenes = dyad(own, own[::-1])
    lengths = np.array([30, 12, 25, 7, 18])
    scenes = dataclasses.replace(scenes, valid=np.arange(30)[None, :] < lengths[:, None])
    layer_in = inputs(scenes)
    params = {k: v * 2 for k, v in INHIBIT.items()} | {"c_gi": [0.0, 0.3]}
    own_pred, _ = replay_layer(params, layer_in)
    wrong = ((own_pred != scenes.labels[None]) & scenes.valid[None]).sum(axis=(1, 2))
    for buckets in (1, 3, 5):
        np.testing.assert_allclose(
            layer_error(params, layer_in, buckets), wrong / scenes.valid.sum()
        )


def test_layer_inputs_must_come_with_both_agents():
    with pytest.raises(TypeError):
        LayerInputs(own=np.zeros((1, 2, *SHAPE)))


def test_the_online_architecture_decides_as_the_replays_of_the_same_scene():
    """Colour shortlist, own and partner integrator and the layer, fed step by step, make
    the decisions the offline replays make of the recorded scene."""
    from dnf_core.colour_policy import demonstrate, select_colours
    from dnf_core.online import OnlineArchitecture

    rng = np.random.default_rng(8)
    n, samples = 3, 40
    blocks = np.tile(np.array([[10.0, 5], [10, 11], [10, 17], [10, 23], [4, 26]]), (n, 1, 1))
    colour_of_block = np.array([0, 0, 1, 2, 3])  # the task's four colours
    on_table = np.ones((n, samples, 5), bool)
    on_table[:, 12:, 0] = False  # the first colour's blocks go one by one
    on_table[:, 22:, 1] = False
    on_table[1, 30:, 3] = False
    own = np.stack([reach((18, 2 + 4 * k), blocks[0, 1], samples, 10) for k in range(n)])
    own += rng.normal(0, 0.3, own.shape)
    partner = np.stack([reach((0, 28 - 3 * k), blocks[0, k % 2], samples, 8 + k) for k in range(n)])
    trace = demonstrate([0, 1, 2, 3], 4)
    colours = np.stack([on_table[..., colour_of_block == c].any(-1) for c in range(4)], -1)
    shortlist = on_table & (
        colour_of_block[None, None] == select_colours(trace, colours)[..., None]
    )
    scenes = Scenes(
        SHAPE,
        blocks,
        shortlist,
        own,
        np.ones((n, samples), bool),
        np.zeros((n, samples), int),
        partner,
        np.zeros((n, samples), int),
    )
    layer_params = {**INHIBIT, "c_gi": [0.2]}
    offline_with, _ = replay_layer(layer_params, inputs(scenes))
    offline_without = replay(POLICY, scenes)[0]
    online = OnlineArchitecture(POLICY, layer_params, SHAPE, blocks, colour_of_block, trace)
    decided = [online.step(own[:, s], partner[:, s], on_table[:, s]) for s in range(samples)]
    with_layer = np.stack([d[0] for d in decided], axis=1)
    without = np.stack([d[1] for d in decided], axis=1)
    assert (offline_without != NO_BLOCK).any()
    np.testing.assert_array_equal(without, offline_without)
    np.testing.assert_array_equal(with_layer, offline_with[0])


def test_a_new_scene_starts_its_fields_at_rest_while_the_others_go_on():
    from dnf_core.colour_policy import demonstrate
    from dnf_core.online import OnlineArchitecture

    blocks = np.tile(BLOCKS, (2, 1, 1))
    online = OnlineArchitecture(
        POLICY, INHIBIT, SHAPE, blocks, np.array([0, 0, 0]), demonstrate([0], 1)
    )
    for _ in range(20):
        online.step(np.array([[10.0, 24], [10.0, 6]]), np.zeros((2, 2)), np.ones((2, 3), bool))
    before = {k: v.copy() for k, v in online.fields().items()}
    online.new_scene(np.array([0]), BLOCKS[None, ::-1])
    after = online.fields()
    assert np.allclose(after["own_policy"][0], POLICY["h"][0])  # back at the resting level
    np.testing.assert_array_equal(after["own_policy"][1], before["own_policy"][1])
    np.testing.assert_array_equal(online.blocks[0], BLOCKS[::-1])
