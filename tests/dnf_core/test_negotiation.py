"""The negotiation layer on hand-made dyads whose answer is known (Section 4.5.4)."""

import dataclasses

import numpy as np
import pytest

from dnf_core.negotiation import (
    COUPLING_PARAMETERS,
    as_policy,
    layer_error,
    replay_layer,
    without_coupling,
)
from dnf_core.policies import NO_BLOCK, Scenes, replay

SHAPE = (20, 30)
BLOCKS = np.array([[10.0, 5], [10, 15], [10, 25]])
# The selective Distance field of tests/dnf_core/test_policies.py.
POLICY = dict(
    tau=[5.0], h=[-4.0], c_e=[10.0], s_e=[2.0], c_i=[5.0], s_i=[6.0], beta=[4.0],
    c_gi=[-0.2], s_w=[3.0],
)  # fmt: skip
# The policy's fields, coupled by local inhibition only: each field's peak inhibits the
# other field at the same place.
INHIBIT = {**as_policy(POLICY), "c_i": [30.0], "s_i": [1.5]}


def reach(start, goal, samples, arrive):
    """Wrist cells moving from start to goal in `arrive` samples, then resting there."""
    s = np.clip(np.arange(samples) / arrive, 0, 1)[:, None]
    return np.asarray(start, float) + s * (np.asarray(goal, float) - np.asarray(start, float))


def dyad(own_paths, partner_paths, label=3) -> Scenes:
    own, partner = np.stack(own_paths), np.stack(partner_paths)
    n, samples = own.shape[:2]
    return Scenes(
        SHAPE,
        np.tile(BLOCKS, (n, 1, 1)),
        np.ones((n, samples, 3), bool),
        own,
        np.ones((n, samples), bool),
        np.full((n, samples), label),
        partner,
        np.full((n, samples), label),
    )


def test_the_policy_as_a_layer_makes_the_individual_models_decisions_exactly():
    rng = np.random.default_rng(3)
    own = [
        rng.uniform([2, 2], [18, 28]) + np.cumsum(rng.normal(0, 0.8, (30, 2)), 0) for _ in "abcd"
    ]
    partner = [reach(rng.uniform([0, 0], [19, 29]), BLOCKS[k % 3], 30, 12 + k) for k in range(4)]
    scenes = dyad(own, partner)
    off = as_policy(POLICY)
    assert all(off[k][0] == 0 for k in ("c_e", "c_i", "c_gi"))
    # two identical layer sets at once: each is the policy
    both = {k: np.repeat(v, 2) for k, v in off.items()}
    with_layer, partner_field = replay_layer(POLICY, both, scenes)
    alone = replay(POLICY, scenes)[0]
    assert (alone > NO_BLOCK).any() and (alone == NO_BLOCK).any()  # decisions and none
    for k in range(2):
        np.testing.assert_array_equal(with_layer[k], alone)
        np.testing.assert_array_equal(
            partner_field[k], replay(POLICY, scenes.as_seen_by_partner())[0]
        )


def test_without_coupling_keeps_the_fields_and_switches_the_kernel_off():
    layer = {**INHIBIT, "tau": [2.0], "c_e": [3.0], "c_gi": [0.4]}
    off = without_coupling(layer)
    assert off["tau"][0] == 2.0 and off["h"][0] == POLICY["h"][0]
    assert off["c_e"][0] == off["c_i"][0] == off["c_gi"][0] == 0
    assert set(COUPLING_PARAMETERS) <= set(off)


def test_local_inhibition_holds_back_the_slower_agent_going_for_the_partners_block():
    goal = BLOCKS[2]
    slow, fast = reach((19, 20), goal, 40, 38), reach((0, 28), goal, 40, 12)
    scenes = dyad([slow, fast], [fast, slow])  # row 0: the slow agent, row 1: the fast one
    alone = replay(POLICY, scenes)[0]
    own, partner = replay_layer(POLICY, INHIBIT, scenes)
    approach = slice(28, 40)  # the slow agent is near, the fast one already there
    assert (alone[0, approach] == 3).all() and (alone[1, approach] == 3).all()  # a conflict
    assert (own[0, 0, approach] != 3).all()  # with the layer the slower agent lets it go
    assert (own[0, 1, 15:] == 3).all()  # and the faster one keeps it
    # by symmetry each agent's simulation of the partner is the partner's own field
    np.testing.assert_array_equal(partner[0, 0], own[0, 1])


def test_the_coupling_can_excite_a_waiting_agent_into_another_block():
    """Excite own decision when the partner is performing another action (Section 4.5.4):
    a hand resting between blocks 2 and 3 forms no decision alone; with the partner going
    for block 3, local inhibition there and a positive global term make it choose block 2."""
    resting = np.tile([12.0, 20.0], (40, 1))
    partner = reach((0, 28), BLOCKS[2], 40, 10)
    scenes = dyad([resting], [partner])
    excite = {**INHIBIT, "c_gi": [0.3]}
    own, partner_field = replay_layer(POLICY, excite, scenes)
    assert (replay(POLICY, scenes)[0, 0] == NO_BLOCK).all()
    assert (partner_field[0, 0, 10:] == 3).all()
    assert (own[0, 0, 26:] == 2).all()
    uncoupled, _ = replay_layer(POLICY, without_coupling(excite), scenes)
    assert (uncoupled[0, 0] == NO_BLOCK).all()  # it takes the coupling


def test_the_bucketed_layer_error_equals_the_padded_replay():
    rng = np.random.default_rng(1)
    own = [reach(rng.uniform([0, 0], [19, 29]), BLOCKS[k % 3], 30, 8 + 3 * k) for k in range(5)]
    scenes = dyad(own, own[::-1])
    lengths = np.array([30, 12, 25, 7, 18])
    scenes = dataclasses.replace(scenes, valid=np.arange(30)[None, :] < lengths[:, None])
    layer = {k: np.repeat(v, 2) for k, v in INHIBIT.items()} | {"c_gi": np.array([0.0, 0.3])}
    own_pred, _ = replay_layer(POLICY, layer, scenes)
    wrong = ((own_pred != scenes.labels[None]) & scenes.valid[None]).sum(axis=(1, 2))
    for buckets in (1, 3, 5):
        np.testing.assert_allclose(
            layer_error(POLICY, layer, scenes, buckets), wrong / scenes.valid.sum()
        )


def test_the_layer_needs_a_partner():
    scenes = dataclasses.replace(
        dyad([reach((0, 0), BLOCKS[0], 5, 3)], [reach((0, 0), BLOCKS[0], 5, 3)]), partner_wrist=None
    )
    with pytest.raises(ValueError, match="partner"):
        replay_layer(POLICY, INHIBIT, scenes)


def test_the_online_architecture_decides_as_the_replays_of_the_same_scene():
    """Colour shortlist, own integrator and the layer, fed step by step, make the decisions
    the offline replays make of the recorded scene."""
    from dnf_core.colour_policy import demonstrate, select_colours
    from dnf_core.online_architecture import OnlineArchitecture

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
    layer = {**INHIBIT, "c_gi": [0.2]}
    offline_with, _ = replay_layer(POLICY, layer, scenes)
    offline_without = replay(POLICY, scenes)[0]
    online = OnlineArchitecture(POLICY, layer, SHAPE, blocks, colour_of_block, trace)
    decided = [online.step(own[:, s], partner[:, s], on_table[:, s]) for s in range(samples)]
    with_layer = np.stack([d[0] for d in decided], axis=1)
    without = np.stack([d[1] for d in decided], axis=1)
    assert (offline_without > NO_BLOCK).any()
    np.testing.assert_array_equal(without, offline_without)
    np.testing.assert_array_equal(with_layer, offline_with[0])


def test_a_new_scene_starts_its_fields_at_rest_while_the_others_go_on():
    from dnf_core.colour_policy import demonstrate
    from dnf_core.online_architecture import OnlineArchitecture

    blocks = np.tile(BLOCKS, (2, 1, 1))
    online = OnlineArchitecture(
        POLICY, INHIBIT, SHAPE, blocks, np.array([0, 0, 0]), demonstrate([0], 1)
    )
    for _ in range(20):
        online.step(np.array([[10.0, 24], [10.0, 6]]), np.zeros((2, 2)), np.ones((2, 3), bool))
    before = {k: v.copy() for k, v in online.fields().items()}
    online.new_scene(np.array([0]), BLOCKS[None, ::-1])
    after = online.fields()
    for field in ("own_policy", "own_layer", "partner_layer"):
        assert np.allclose(after[field][0], POLICY["h"][0])  # back at the resting level
        np.testing.assert_array_equal(after[field][1], before[field][1])
    np.testing.assert_array_equal(online.blocks[0], BLOCKS[::-1])
