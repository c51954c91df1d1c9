"""Properties of the motion simulator, checked from its logs (not from its internals)."""

import numpy as np
import pytest

from pipeline.characters import SEGMENTS_OF_CHARACTER
from pipeline.ingest.motion import TABLES, read_motion_logs, write_parquet
from pipeline.measures.dyads import dyad_styles, dyad_trial_interaction
from pipeline.measures.motion import downsample, pick_decisions
from pipeline.synthetic.motion import MotionSettings, simulate_motion
from pipeline.task_geometry import COLOUR_OF_BLOCK, COLOUR_ORDER, placement_order

SETTINGS = MotionSettings(individuals_per_condition=4, dyads_per_condition=4)


@pytest.fixture(scope="module", params=["individual", "dyadic"])
def logs(request):
    return simulate_motion(request.param, 11, SETTINGS)


def test_every_character_is_completed_with_its_segments(logs):
    for (_, trial), picks in logs["picks"].groupby(["group", "trial"]):
        assert sorted(picks["segment"]) == sorted(SEGMENTS_OF_CHARACTER[trial])
        first = picks.sort_values("t_grasp")["segment"].iloc[0]
        assert first == placement_order(trial)[0]
        assert first == "d" or "d" not in SEGMENTS_OF_CHARACTER[trial]


def test_no_block_is_picked_twice_and_a_hand_holds_one_block(logs):
    picks = logs["picks"]
    assert not picks.duplicated(["group", "trial", "block_id"]).any()
    for _, own in picks.sort_values("t_grasp").groupby(["group", "trial", "agent"]):
        assert (own["t_grasp"].to_numpy()[1:] >= own["t_place"].to_numpy()[:-1]).all()


def test_the_wrist_is_at_the_block_when_it_grasps(logs):
    samples, blocks = logs["samples"], logs["blocks"].set_index(["group", "trial", "block_id"])
    tracks = samples.groupby(["group", "trial", "agent"]).indices
    gaps = []
    for pick in logs["picks"].itertuples():
        rows = tracks[(pick.group, pick.trial, pick.agent)]
        at = rows[np.argmin(np.abs(samples["t"].to_numpy()[rows] - pick.t_grasp))]
        wrist = samples.loc[at, ["wrist_x", "wrist_y"]].to_numpy(dtype=float)
        block = blocks.loc[(pick.group, pick.trial, pick.block_id), ["x", "y"]].to_numpy(float)
        gaps.append(np.hypot(*(wrist - block)))
    gaps = np.asarray(gaps)
    assert np.nanmax(gaps) < 0.01 and np.isfinite(gaps).mean() > 0.9


def test_colour_order_holds_in_the_colour_conditions(logs):
    rank = {c: k for k, c in enumerate(COLOUR_ORDER)}
    condition = logs["samples"].groupby("group")["condition"].first()
    picks = logs["picks"][logs["picks"]["group"].map(condition).isin(["colour", "colour_distance"])]
    assert len(picks)
    for _, trial in picks.sort_values("t_grasp").groupby(["group", "trial"]):
        ranks = trial["block_id"].map(COLOUR_OF_BLOCK).map(rank).to_numpy()
        assert (np.diff(ranks) >= 0).all()


def test_no_block_is_held_by_both_agents():
    picks = simulate_motion("dyadic", 12, SETTINGS)["picks"]
    holders = picks.groupby(["group", "trial", "block_id"])["agent"].nunique()
    assert (holders == 1).all()


@pytest.mark.parametrize("adherence", [0.95, 0.6])
def test_distance_adherence_is_recovered_from_the_logs(adherence):
    settings = MotionSettings(
        individuals_per_condition=20, dyads_per_condition=1, adherence={"distance": adherence}
    )
    logs = simulate_motion("individual", 5, settings)
    decisions = pick_decisions(logs["samples"], logs["blocks"], logs["picks"])
    choice = decisions[(decisions["condition"] == "distance") & (decisions["choices"] >= 2)]
    per_participant = choice.groupby("group")["nearest"].mean()
    se = per_participant.std(ddof=1) / np.sqrt(len(per_participant))
    assert abs(choice["nearest"].mean() - adherence) < 3 * se + 0.01


def test_serial_and_parallel_dyads_are_told_apart_from_the_wrists():
    logs = simulate_motion("dyadic", 2, MotionSettings(dyads_per_condition=4))
    measured = dyad_trial_interaction(logs["samples"], logs["blocks"], logs["picks"])
    styles = dyad_styles(measured)
    truth = logs["truth"].groupby("group")["style"].first()
    assert set(truth) == {"serial", "parallel"}
    assert (styles == truth.loc[styles.index]).all()


def test_same_seed_same_bytes_other_seed_other_bytes(tmp_path):
    small = MotionSettings(individuals_per_condition=1, dyads_per_condition=1)

    def files(seed, where):
        tables = simulate_motion("dyadic", seed, small)
        for name in TABLES:
            write_parquet(where / f"{name}.parquet", tables[name])
        return {n: (where / f"{n}.parquet").read_bytes() for n in TABLES}

    first, again, other = (files(s, tmp_path / d) for s, d in ((1, "a"), (1, "b"), (2, "c")))
    assert first == again
    assert first["samples"] != other["samples"]
    read_motion_logs({n: tmp_path / "a" / f"{n}.parquet" for n in TABLES})


def test_demographics_follow_section_4_4():
    people = simulate_motion("dyadic", 4, MotionSettings(dyads_per_condition=12))["participants"]
    assert len(people) == 96 and (people["gender"] == "male").sum() == 48
    assert (people["handedness"] == "left").sum() == 11
    assert (people["handedness"] == "dual").sum() == 2
    mix = people.groupby("group")["gender"].agg(lambda g: "".join(sorted(g)))
    assert mix.value_counts().tolist() == [16, 16, 16]
    pairs = people.groupby("group")["handedness"].agg(lambda h: "left" in set(h))
    assert pairs.sum() == 11  # 11 mixed pairs, 37 both right-handed
    assert people["age"].min() == 18 and people["age"].max() == 67
    assert people["height_cm"].between(148, 193).all()
    assert abs(people["age"].mean() - 30.92) < 1.0 and abs(people["height_cm"].mean() - 171.27) < 1


def test_downsampled_input_of_a_whole_cohort_is_smaller_by_the_factor():
    logs = simulate_motion("individual", 6, MotionSettings(individuals_per_condition=1))
    thinned = downsample(logs["samples"], logs["picks"], 15)
    ratio = len(logs["samples"]) / len(thinned)
    assert 12 < ratio < 15.5
