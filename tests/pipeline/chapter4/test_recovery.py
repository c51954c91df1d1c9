"""Parameter recovery: generating sets, people who decide with a known field."""

import numpy as np

from dnf_core.policies import PARAMETERS
from pipeline import config as pipeline_config
from pipeline.chapter4.recovery import RecoverySettings, generating_set
from pipeline.synthetic.field_decider import FieldDecider, FieldDeciderSettings
from pipeline.synthetic.motion import MotionSettings, simulate_motion
from tests.conftest import ROOT

BOUNDS = pipeline_config.load(ROOT / "config" / "config.yaml")["chapter4"]["bounds"]["policy"]
REFERENCE = pipeline_config.load(ROOT / "config" / "config.yaml")["chapter4"]["recovery"][
    "reference"
]
SELECTIVE = {  # holds one block above threshold with three steps a sample
    "tau": 3,
    "h": -2.7,
    "c_e": 7.4,
    "s_e": 1.25,
    "c_i": 12,
    "s_i": 13,
    "beta": 8,
    "c_gi": -2,
    "s_w": 3,
}


def settings(**changes):
    base = dict(
        seed=1, sets=3, participants=4, sensory_noise_m=0.01, spread=0.3, reference=REFERENCE,
        optimiser={}, grid_cell_m=0.03, train_share=0.667, downsample=15, substeps=3,
        bounds=BOUNDS,
    )  # fmt: skip
    return RecoverySettings(**(base | changes))


def test_generating_sets_are_seeded_distinct_and_inside_the_search_box():
    sets = [generating_set(settings(), k) for k in (1, 2, 3)]
    assert sets[0] == generating_set(settings(), 1)
    assert sets[0] != sets[1] != sets[2]
    assert sets[0] != generating_set(settings(seed=2), 1)
    for s in sets:
        assert all(BOUNDS[p][0] < s[p] < BOUNDS[p][1] for p in PARAMETERS)
    assert generating_set(settings(spread=0.0), 1) == {p: float(REFERENCE[p]) for p in PARAMETERS}


BLOCKS_XY = np.array([[-0.25, -0.18], [-0.25, -0.12], [-0.25, -0.06], [-0.25, 0.0],
                      [-0.25, 0.06], [-0.25, 0.12], [-0.25, 0.18]])  # fmt: skip


def test_a_person_goes_for_the_block_their_field_selects():
    person = FieldDecider(FieldDeciderSettings(SELECTIVE, substeps=3), np.random.default_rng(0))
    person.start_trial(BLOCKS_XY)
    over_block_6 = lambda t: BLOCKS_XY[5] + np.array([0.02, 0.0])  # noqa: E731
    block, t = person.choose(1.5, list(range(1, 8)), over_block_6)
    assert block == 6 and t == 1.5
    person.grasped(6, 1.6)  # block 6 leaves the table; the hand stays: the neighbours compete
    block, _ = person.choose(3.0, [1, 2, 3, 4, 5, 7], over_block_6)
    assert block in (5, 7)


def test_a_field_that_never_decides_makes_the_person_wait_then_take_the_nearest():
    numb = {**SELECTIVE, "h": -20.0}
    person = FieldDecider(FieldDeciderSettings(numb, max_wait_s=0.9), np.random.default_rng(0))
    person.start_trial(BLOCKS_XY)
    block, t = person.choose(1.0, list(range(1, 8)), lambda t: BLOCKS_XY[2] + 0.01)
    assert block == 3 and t >= 1.9


def test_a_field_decided_cohort_differs_from_the_rule_cohort_but_keeps_its_design():
    motion = MotionSettings(individuals_per_condition=2)
    rule = simulate_motion("individual", 3, motion, ("distance",))
    field = simulate_motion("individual", 3, motion, ("distance",), FieldDeciderSettings(SELECTIVE))
    per_trial = field["picks"].groupby(["group", "trial"])["block_id"]
    assert len(field["picks"]) == len(rule["picks"])  # every character completed
    assert (per_trial.nunique() == per_trial.size()).all()  # each block picked once
    assert not rule["picks"]["block_id"].equals(field["picks"]["block_id"])


def _record(k, true_error, fitted_error, recovered_shift=0.0, depth=0.05):
    """A recovery record with every parameter's profile `depth` deep, recovered at the truth
    plus recovered_shift of the box."""
    box = {p: [0.0, 10.0] for p in PARAMETERS}
    truth = {p: 5.0 for p in PARAMETERS}
    acc = {"test": {"mean": 60.0}}
    return {
        "set": k,
        "true": truth,
        "recovered": {p: 5.0 + 10.0 * recovered_shift for p in PARAMETERS},
        "train_error": {"true": true_error, "recovered": fitted_error},
        "accuracy": {"generating": acc, "fitted": acc, "nearest_block": acc},
        "profiles": {
            p: {"values": [5.0, 4.0, 6.0], "error": [0.3, 0.3 + depth, 0.3]} for p in PARAMETERS
        },  # fmt: skip
        "bounds": box,
        "draws": 1,
        "regime": {"none": 0.2, "one": 0.78, "several": 0.02},
        "evaluations": 500,
        "participants": {"train": 4, "test": 2},
    }


def test_a_fit_above_the_generating_sets_own_error_is_called_unconverged():
    from pipeline.exhibits.chapter4.recovery import converged, parameter_table, recovery_table

    good, planted = _record(1, 0.30, 0.295), _record(2, 0.30, 0.35, recovered_shift=0.4)
    assert converged(good) and not converged(planted)
    shown = recovery_table([good, planted]).display.set_index("Set")
    assert shown.loc[1, "Converged"] == "yes" and shown.loc[2, "Converged"] == "no"
    # the unconverged set's far-off values do not count against identifiability
    verdicts = parameter_table([good, planted]).display.set_index("Parameter")["Verdict"]
    assert (verdicts == "pinned down").all()
    # read only from converged sets: a ridge (deep profile, values off) and a flat profile
    ridge = _record(3, 0.30, 0.30, recovered_shift=0.5)
    assert (parameter_table([good, ridge]).display["Verdict"] == "trades off").all()
    flat, flat_too = _record(4, 0.30, 0.30, depth=0.001), _record(5, 0.30, 0.30, depth=0.001)
    assert (parameter_table([good, flat, flat_too]).display["Verdict"] == "not pinned").all()
    # the depth is the median over the converged sets: one flat set does not decide for all
    deep_too = _record(6, 0.30, 0.30)
    assert (parameter_table([good, deep_too, flat]).display["Verdict"] == "pinned down").all()
    assert (parameter_table([planted]).display["Verdict"] == "cannot tell").all()
