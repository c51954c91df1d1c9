"""Policy models on hand-made scenes whose answer is known (Section 4.5)."""

import numpy as np
import pytest

from dnf_core import Architecture, GaussStimulus, MixtureKernel, NeuralField, Simulation
from dnf_core.policies import (
    NO_BLOCK,
    Scenes,
    accuracy_per_trial,
    error_rate,
    record_activation,
    replay,
    replay_error,
)

SHAPE = (20, 30)
# A field that forms one peak where block and wrist stimuli add up, and none at a lone block.
SELECTIVE = dict(
    tau=[5.0],
    h=[-4.0],
    c_e=[10.0],
    s_e=[2.0],
    c_i=[5.0],
    s_i=[6.0],
    beta=[4.0],
    c_gi=[-0.01],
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
    wide = {**SELECTIVE, "s_w": [5.0]}
    assert replay(wide, scene((11, 21)))[0, 0, -1] == 3
    present = np.tile([True, True, False], (40, 1))
    assert replay(wide, scene((11, 21), present=present, label=2))[0, 0, -1] == 2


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


def reach(start, goal, samples, arrive):
    """Wrist cells moving from start to goal in `arrive` samples, then resting there."""
    s = np.clip(np.arange(samples) / arrive, 0, 1)[:, None]
    return np.asarray(start, float) + s * (np.asarray(goal, float) - np.asarray(start, float))


def dyad(own, partner, samples=40):
    blocks = np.array([[[10, 5], [10, 15], [10, 25]]], float)
    return Scenes(
        SHAPE,
        blocks,
        np.ones((1, samples, 3), bool),
        own[None],
        np.ones((1, samples), bool),
        np.full((1, samples), 3),
        partner[None],
    )


# The same field with a stronger inhibition, so a partner's peak can hold the own field down.
NEGOTIATING = {**SELECTIVE, "c_i": [20.0], "c_gi": [-0.1]}


def test_negotiation_inhibits_the_slower_agent_reaching_for_the_same_block():
    goal = (10, 25)
    slow = reach((19, 20), goal, 40, 38)
    fast = reach((0, 28), goal, 40, 12)
    own_slow = replay(NEGOTIATING, dyad(slow, fast), negotiation=True)[0, 0]
    own_fast = replay(NEGOTIATING, dyad(fast, slow), negotiation=True)[0, 0]
    alone = replay(NEGOTIATING, dyad(slow, fast))[0, 0]
    approach = slice(26, 36)  # the slow agent is near, the fast one already there
    assert (alone[approach] == 3).all()  # without the layer the slow agent goes for it too
    assert (own_slow[approach] == NO_BLOCK).all()  # with it, it is held back
    assert (own_fast[15:] == 3).all()  # while the faster agent keeps its decision


def test_negotiation_leaves_an_agent_alone_when_the_partner_is_elsewhere():
    own = reach((19, 20), (10, 25), 40, 20)
    partner = reach((0, 2), (10, 5), 40, 20)  # going for block 1
    assert replay(NEGOTIATING, dyad(own, partner), negotiation=True)[0, 0, -1] == 3


def test_negotiation_needs_the_partner():
    with pytest.raises(ValueError, match="partner_wrist"):
        replay(SELECTIVE, scene((14, 23)), negotiation=True)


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


def test_negotiation_coupling_is_a_separate_inhibitory_kernel_computed_once():
    """The layer written out with two coupling kernels of their own (c_e = 0) gives the
    same fields as the shared-inhibition architecture of dnf_core.policies."""
    own, partner = np.array([12.0, 22.0]), np.array([6.0, 24.0])
    steps, p = 25, {k: v[0] for k, v in NEGOTIATING.items()}
    blocks = np.array([[10, 5], [10, 15], [10, 25]], float)

    def stimulus(name, positions, sigma):
        return GaussStimulus(
            name=name, shape=SHAPE, positions=positions, sigma=sigma, amplitude=3.0, circular=False
        )

    def kernel(name, c_e):
        return MixtureKernel(
            name=name,
            shape=SHAPE,
            c_e=c_e,
            s_e=p["s_e"],
            c_i=p["c_i"],
            s_i=p["s_i"],
            c_gi=p["c_gi"],
            circular=False,
        )

    fields = [
        NeuralField(name=n, shape=SHAPE, tau=p["tau"], h=p["h"], beta=p["beta"]) for n in "uv"
    ]
    written_out = Architecture.from_links(
        [
            stimulus("blocks", blocks, 1.0),
            stimulus("wrist", own[None], p["s_w"]),
            stimulus("partner_wrist", partner[None], p["s_w"]),
            *fields,
            kernel("lateral", p["c_e"]),
            kernel("partner_lateral", p["c_e"]),
            kernel("from_partner", 0.0),
            kernel("to_partner", 0.0),
        ],
        [
            ("blocks", "u"),
            ("wrist", "u"),
            ("blocks", "v"),
            ("partner_wrist", "v"),
            ("u", "lateral"),
            ("lateral", "u"),
            ("v", "partner_lateral"),
            ("partner_lateral", "v"),
            ("v", "from_partner"),
            ("from_partner", "u"),
            ("u", "to_partner"),
            ("to_partner", "v"),
        ],
    )
    expected = Simulation(written_out).run(steps, ["u.activation", "v.activation"])
    scenes = dyad(np.tile(own, (steps, 1)), np.tile(partner, (steps, 1)), samples=steps)
    got = record_activation(NEGOTIATING, scenes, list(range(steps)), negotiation=True)
    np.testing.assert_allclose(got["u"][:, 0], expected["u.activation"][:, 0, 0], atol=1e-9)
    np.testing.assert_allclose(got["v"][:, 0], expected["v.activation"][:, 0, 0], atol=1e-9)
