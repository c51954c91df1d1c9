"""Policy models on hand-made scenes whose answer is known (Section 4.5)."""

import numpy as np
import pytest

from dnf_core.policies import (
    NO_BLOCK,
    UNDECIDED,
    Scenes,
    accuracy_per_trial,
    error_rate,
    regime_shares,
    replay,
    replay_error,
)

SHAPE = (20, 30)
# A field that forms one peak where block and wrist stimuli add up, and none at a lone block;
# its global inhibition lets only one of two nearby blocks win.
SELECTIVE = dict(
    tau=[5.0],
    h=[-4.0],
    c_e=[10.0],
    s_e=[2.0],
    c_i=[5.0],
    s_i=[6.0],
    beta=[4.0],
    c_gi=[-0.2],
    s_w=[3.0],
)


def scene(wrist, blocks=((10, 5), (10, 15), (10, 25)), samples=40, present=None, label=3):
    blocks = np.asarray([blocks], dtype=float)
    k = blocks.shape[1]
    present = np.ones((1, samples, k), bool) if present is None else np.asarray(present)[None]
    return Scenes(
        SHAPE,
        blocks,
        present,
        np.tile(np.asarray(wrist, float), (1, samples, 1)),
        np.ones((1, samples), bool),
        np.full((1, samples), label),
    )


def test_the_block_nearest_the_hand_wins():
    for wrist, nearest in (((14, 23), 3), ((6, 6), 1), ((13, 16), 2)):
        predictions = replay(SELECTIVE, scene(wrist, label=nearest))
        assert predictions[0, 0, -1] == nearest
        assert set(np.unique(predictions[0, 0])) <= {NO_BLOCK, nearest}


def test_no_hand_near_any_block_means_no_decision():
    predictions = replay(SELECTIVE, scene((0, 0)))
    assert (predictions == NO_BLOCK).all()


def test_a_removed_block_cannot_be_predicted():
    present = np.ones((40, 3), bool)
    present[:, 2] = False  # block 3 already picked: only its neighbours remain
    predictions = replay(SELECTIVE, scene((14, 23), present=present))
    assert not (predictions == 3).any()


def test_integrator_chooses_by_distance_within_the_shortlist():
    # the wrist is nearest block 3, but only blocks 1 and 2 are on the colour shortlist
    wide = {**SELECTIVE, "s_w": [4.0]}
    assert replay(wide, scene((11, 21)))[0, 0, -1] == 3
    present = np.tile([True, True, False], (40, 1))
    assert replay(wide, scene((11, 21), present=present, label=2))[0, 0, -1] == 2


def test_a_field_that_does_not_select_has_not_decided():
    # the wrist between blocks 2 and 3: with global inhibition the nearer wins; with almost
    # none both are above threshold, and the readout says so instead of taking the higher
    wide = {**SELECTIVE, "s_w": [4.0]}
    assert replay(wide, scene((11, 21)))[0, 0, -1] == 3
    weak = replay({**wide, "c_gi": [-0.01]}, scene((11, 21)))[0, 0]
    assert weak[-1] == UNDECIDED


def test_the_regime_is_the_share_of_samples_with_no_one_and_several_blocks_above_threshold():
    predictions = np.array([[[0, 0, 3, 3, 3, UNDECIDED, 0, 2]]])
    valid = np.array([[True] * 7 + [False]])
    shares = regime_shares(predictions[0], valid)
    assert shares == pytest.approx({"none": 3 / 7, "one": 3 / 7, "several": 1 / 7})


def test_error_and_accuracy_follow_eq_4_4_to_4_7():
    sc = scene((14, 23))
    predictions = replay(SELECTIVE, sc)
    wrong = (predictions[0, 0] != 3).mean()
    assert error_rate(predictions, sc)[0] == pytest.approx(wrong)
    right, n = accuracy_per_trial(predictions, sc)
    assert right[0, 0] / n[0, 0] == pytest.approx(1 - wrong)


def test_parameter_sets_are_independent():
    both = {k: v * 2 for k, v in SELECTIVE.items()}  # two identical sets
    flat = {**both, "h": [-4.0, -40.0]}  # the second set's resting level is far too low
    predictions = replay(flat, scene((14, 23)))
    assert (predictions[0] == replay(SELECTIVE, scene((14, 23)))[0]).all()
    assert (predictions[1] == NO_BLOCK).all()


def test_bucketed_error_equals_the_padded_replay():
    rng = np.random.default_rng(0)
    n, samples = 5, 30
    lengths = np.array([30, 12, 25, 7, 18])
    valid = np.arange(samples)[None, :] < lengths[:, None]
    wrists = rng.uniform([2, 2], [18, 28], (n, samples, 2))
    blocks = np.tile(np.array([[10.0, 5], [10, 15], [10, 25]]), (n, 1, 1))
    labels = rng.integers(0, 4, (n, samples))
    scenes = Scenes(SHAPE, blocks, np.ones((n, samples, 3), bool), wrists, valid, labels)
    params = {k: v * 3 for k, v in SELECTIVE.items()}
    params["h"] = [-4.0, -3.0, -2.0]
    padded = error_rate(replay(params, scenes), scenes)
    for buckets in (1, 2, 5):
        assert np.allclose(replay_error(params, scenes, buckets), padded)


def test_an_online_policy_decides_what_the_replay_of_the_same_scene_decides():
    from dnf_core.online import OnlinePolicy

    rng = np.random.default_rng(4)
    n, samples = 3, 35
    wrists = rng.uniform([2, 2], [18, 28], (n, 1, 2)) + np.cumsum(
        rng.normal(0, 0.7, (n, samples, 2)), 1
    )
    present = np.ones((n, samples, 3), bool)
    present[0, 20:, 2] = False  # a block picked in the middle of a trial
    blocks = np.tile(np.array([[10.0, 5], [10, 15], [10, 25]]), (n, 1, 1))
    scenes = Scenes(
        SHAPE, blocks, present, wrists, np.ones((n, samples), bool), np.zeros((n, samples), int)
    )
    replayed = replay(SELECTIVE, scenes)[0]
    online = OnlinePolicy(SELECTIVE, SHAPE, blocks)
    decided = np.stack([online.step(wrists[:, s], present[:, s]) for s in range(samples)], axis=1)
    assert (replayed != NO_BLOCK).any()
    np.testing.assert_array_equal(decided, replayed)
