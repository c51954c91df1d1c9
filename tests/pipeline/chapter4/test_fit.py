"""From logs to replay arrays, the split, and the baselines of Table 4.1."""

import numpy as np
import pandas as pd
import pytest

from dnf_core.policies import NO_BLOCK
from pipeline import registry
from pipeline.chapter4.fit import (
    most_frequent_block,
    nearest_block,
    per_group_accuracy,
    split_groups,
    style_balanced_trials,
    trial_rows,
)
from pipeline.chapter4.result import FitResult
from pipeline.chapter4.scenes import TrialIndex, build_scenes, colour_shortlist
from pipeline.exhibits.chapter4.tables import table_4_1
from pipeline.measures.motion import downsample, next_block_labels
from pipeline.reproduction.compare import compare, read_reported
from pipeline.synthetic.motion import MotionSettings, simulate_motion
from pipeline.task_geometry import COLOUR_OF_BLOCK, COLOUR_ORDER, TABLE_SIZE_M, Grid


@pytest.fixture(scope="module")
def individual():
    logs = simulate_motion("individual", 8, MotionSettings(individuals_per_condition=3))
    samples = downsample(logs["samples"], logs["picks"], 15)
    samples["next_block"] = next_block_labels(samples, logs["picks"])
    return logs, samples


def test_grid_maps_the_table_corners_to_the_outer_cells():
    grid = Grid(0.03)
    assert grid.shape == (27, 40)
    half_x, half_y = TABLE_SIZE_M[0] / 2, TABLE_SIZE_M[1] / 2
    cell_y, cell_x = 2 * half_y / 27, 2 * half_x / 40
    corners = grid.cells(
        np.array([-half_x + cell_x / 2, half_x - cell_x / 2]),
        np.array([-half_y + cell_y / 2, half_y - cell_y / 2]),
    )
    assert np.allclose(corners, [[0, 0], [26, 39]])


def rule_shortlist(on_table: np.ndarray) -> np.ndarray:
    """The colour rule written out: the blocks of the first colour in the order left."""
    rank = np.array([COLOUR_ORDER.index(COLOUR_OF_BLOCK[b]) for b in range(1, 8)])
    ranked = np.where(on_table, rank, 99)
    return on_table & (rank == ranked.min(axis=-1, keepdims=True))


def test_colour_field_keeps_the_first_colour_left():
    # blocks 1-2 blue, 3 black, 4-5 red, 6-7 green
    on_table = np.array(
        [
            [
                [True, False, True, True, True, True, True],
                [False, False, False, True, False, True, True],
            ]
        ]
    )
    assert colour_shortlist(on_table)[0].tolist() == [
        [True, False, False, False, False, False, False],
        [False, False, False, True, False, False, False],
    ]


def test_colour_field_agrees_with_the_colour_rule_on_real_trials(individual):
    """Over every sample of the colour_distance trials, the field's shortlist is the rule's
    except right after the last block of a colour goes (the field needs a sample to move)."""
    logs, samples = individual
    colour = samples[samples["condition"] == "colour_distance"]
    plain, _ = build_scenes(colour, logs["blocks"], logs["picks"], Grid(0.03))
    listed, _ = build_scenes(colour, logs["blocks"], logs["picks"], Grid(0.03), shortlist=True)
    rule = rule_shortlist(plain.present)
    valid = plain.valid
    agree = (listed.present == rule).all(axis=-1)[valid]
    assert agree.mean() > 0.9
    # where they differ, the field has simply not chosen yet: it never picks a wrong colour
    wrong = (listed.present & ~rule).any(axis=-1)[valid]
    assert not wrong.any()


def test_scenes_carry_the_labels_and_the_blocks_on_the_table(individual):
    logs, samples = individual
    scenes, index = build_scenes(samples, logs["blocks"], logs["picks"], Grid(0.03))
    assert scenes.n_trials == samples.groupby(["group", "trial", "agent"]).ngroups
    assert scenes.valid.sum() == len(samples)
    row = 0
    group, trial, _ = index.frame.iloc[row]
    picks = logs["picks"].query("group == @group and trial == @trial").sort_values("t_grasp")
    labels = scenes.labels[row][scenes.valid[row]]
    seen = [v for k, v in enumerate(labels) if k == 0 or v != labels[k - 1]]
    assert seen == [*picks["block_id"], NO_BLOCK]
    # a picked block leaves the table from its grasp on
    first = picks["block_id"].iloc[0] - 1
    assert (
        scenes.present[row, 0, first]
        and not scenes.present[row, scenes.valid[row].sum() - 1, first]
    )
    assert np.isfinite(scenes.wrist[scenes.valid]).all()


def test_split_is_two_thirds_seeded_and_by_group():
    groups = [f"I{k:02d}" for k in range(15)]
    split = split_groups(groups, 1, 0.667)
    assert sum(v == "train" for v in split.values()) == 10
    assert split == split_groups(list(reversed(groups)), 1, 0.667)
    assert split != split_groups(groups, 2, 0.667)


def test_baselines_on_a_known_scene(individual):
    logs, samples = individual
    scenes, index = build_scenes(samples, logs["blocks"], logs["picks"], Grid(0.03))
    nearest = nearest_block(scenes)
    t, s = 0, 0
    on = np.flatnonzero(scenes.present[t, s])
    d = np.linalg.norm(scenes.blocks[t, on] - scenes.wrist[t, s], axis=1)
    assert nearest[t, s] == on[d.argmin()] + 1
    frequent = most_frequent_block(scenes)
    counts = np.bincount(scenes.labels[scenes.valid & (scenes.labels > 0)])
    assert counts[frequent] == counts.max()
    accuracy = per_group_accuracy(scenes.labels.copy(), scenes, index)
    assert np.allclose(accuracy, 100.0)
    assert isinstance(accuracy, pd.Series) and len(accuracy) == index.frame["group"].nunique()


def _dyad_rows(groups: dict[str, str], trials: int = 8) -> tuple[pd.DataFrame, pd.Series]:
    rows = [(g, t, a) for g in groups for t in range(1, trials + 1) for a in ("p1", "p2")]
    return pd.DataFrame(rows, columns=["group", "trial", "agent"]), pd.Series(groups)


def test_negotiation_trains_on_three_serial_and_three_parallel_training_trials():
    styles = {"d1": "serial", "d2": "serial", "d3": "parallel", "d4": "parallel", "d5": "serial"}
    frame, style = _dyad_rows(styles)
    split = {"d1": "train", "d2": "train", "d3": "train", "d4": "test", "d5": "test"}
    chosen = style_balanced_trials(frame, split, style, {"serial": 3, "parallel": 3}, seed=5)
    assert chosen["style"].value_counts().to_dict() == {"serial": 3, "parallel": 3}
    assert set(chosen["group"]) <= {"d1", "d2", "d3"}  # training dyads only
    assert not chosen.duplicated(["group", "trial"]).any()
    assert (chosen["style"] == chosen["group"].map(styles)).all()
    again = style_balanced_trials(frame, split, style, {"serial": 3, "parallel": 3}, seed=5)
    pd.testing.assert_frame_equal(chosen, again)
    other = style_balanced_trials(frame, split, style, {"serial": 3, "parallel": 3}, seed=6)
    assert not chosen.equals(other)


def test_a_style_without_enough_trials_lends_its_share_to_the_other():
    frame, style = _dyad_rows({"d1": "serial", "d2": "serial", "d3": "parallel"}, trials=2)
    split = dict.fromkeys(["d1", "d2", "d3"], "train")
    chosen = style_balanced_trials(frame, split, style, {"serial": 3, "parallel": 3}, seed=0)
    assert chosen["style"].value_counts().to_dict() == {"serial": 4, "parallel": 2}
    everything = style_balanced_trials(frame, split, style, {"serial": 9, "parallel": 9}, seed=0)
    assert len(everything) == 6


def test_trial_rows_take_both_agents_of_a_chosen_trial():
    frame, _ = _dyad_rows({"d1": "serial", "d2": "parallel"}, trials=3)
    chosen = pd.DataFrame({"group": ["d2"], "trial": [3]})
    rows = trial_rows(TrialIndex(frame), chosen)
    assert frame.iloc[rows][["group", "trial"]].drop_duplicates().values.tolist() == [["d2", 3]]
    assert sorted(frame.iloc[rows]["agent"]) == ["p1", "p2"]


def _cell(mean: float, sd: float | None) -> dict:
    """An accuracy_summary entry: the same accuracy on every kind of sample."""
    one = {"mean": mean, "sd": sd, "n": 5}
    regime = {"none": 0.2, "one": 0.75, "several": 0.05}
    return one | {"block": one, "no_block": one, "regime": regime}


def _fit(model_acc: dict[str, tuple[float, float]], other: float = 50.0) -> dict:
    """A fit result whose DNF model scored model_acc[part] = (mean, sd)."""
    acc = {
        "model": {p: _cell(m, s) for p, (m, s) in model_acc.items()},
        "nearest_block": {p: _cell(other, 1.0) for p in model_acc},
        "most_frequent_block": {p: _cell(other, None) for p in model_acc},
    }
    return FitResult(
        model="m",
        replicate=1,
        seed=1,
        profile="quick",
        optimiser={"optimizer": "ga", "population": 4},
        generations=1,
        evaluations=4,
        train_error=0.5,
        parameters={},
        split={},
        accuracy=acc,
    )


def test_table_4_1_sits_beside_the_printed_numbers_in_the_ledger(root):
    reported = read_reported(root / "data/reported/thesis_numbers.csv")
    fits = {
        "distance": [_fit({"train": (89.52, 3.72), "test": (80.0, 4.28)})],
        "colour_distance": [_fit({"train": (86.7, 2.94), "test": (86.26, 3.08)})],
    }
    fits["distance"][0].uninstructed = {"mean": 87.78, "sd": 2.0, "n": 9}
    built = table_4_1(fits, reported, registry.precision_of("chapter4_tables")["policy_accuracy"])
    assert built.display.iloc[0]["Distance"] == "89.52%"  # the printed row, from the CSV
    verdicts = compare(reported, "4.1", built.values).set_index(["row", "column"])["verdict"]
    assert verdicts[("model/test", "distance")] == "differs"  # 80 is not 84.69
    assert (verdicts.drop(("model/test", "distance")) == "match").all()
    assert len(verdicts) == 8
    text = compare(reported, "text_4.11", built.values)
    assert text[["row", "verdict"]].values.tolist() == [["uninstructed/all", "match"]]


def test_table_4_1_prints_at_the_precision_the_registry_states(root):
    reported = read_reported(root / "data/reported/thesis_numbers.csv")
    fits = {"distance": [_fit({"train": (89.52, 3.72), "test": (80.0, 4.28)})]}
    precision = {"accuracy": ".3f", "sd": ".1f", "seed_sd": ".1f", "gain": "+.1f"}
    recomputed = table_4_1(fits, reported, precision).display.iloc[1]
    assert recomputed["Distance"] == "89.520%" and recomputed["Distance STD"] == "3.7"
    assert recomputed["Distance gain over nearest"].startswith("+")
    with pytest.raises(KeyError, match="gain"):
        table_4_1(fits, reported, {k: v for k, v in precision.items() if k != "gain"})


def test_dyadic_scenes_see_the_partners_next_block_at_the_agents_samples():
    logs = simulate_motion("dyadic", 5, MotionSettings(dyads_per_condition=1), ("distance",))
    samples = downsample(logs["samples"], logs["picks"], 15)
    samples["next_block"] = next_block_labels(samples, logs["picks"])
    scenes, index = build_scenes(
        samples, logs["blocks"], logs["picks"], Grid(0.03), with_partner=True
    )
    agree = []
    for row, (group, trial, agent) in index.frame.reset_index(drop=True).iterrows():
        mine = samples[
            (samples.group == group) & (samples.trial == trial) & (samples.agent == agent)
        ]
        partner = "p2" if agent == "p1" else "p1"
        # the partner's next grasp at my sample times, straight from the picks
        theirs = mine.assign(agent=partner)
        expected = next_block_labels(theirs, logs["picks"])
        got = scenes.partner_labels[row, : len(mine)]
        agree.append((got == expected).mean())
    assert min(agree) > 0.97  # equal but within a sample of each of the partner's grasps
    seen = scenes.as_seen_by_partner()
    np.testing.assert_array_equal(seen.labels, scenes.partner_labels)
    np.testing.assert_array_equal(seen.partner_wrist, scenes.wrist)


def test_table_4_1_shows_each_kind_of_sample_and_the_fields_regime(root):
    reported = read_reported(root / "data/reported/thesis_numbers.csv")
    fit = _fit({"train": (70.0, 3.0), "test": (60.0, 4.0)})
    fit.accuracy["model"]["test"]["block"] = {"mean": 55.0, "sd": 5.0, "n": 5}
    fit.accuracy["model"]["test"]["regime"] = {"none": 0.1, "one": 0.85, "several": 0.05}
    shown = table_4_1(
        {"distance": [fit]}, reported, registry.precision_of("chapter4_tables")["policy_accuracy"]
    ).display
    test = shown[(shown["Set"] == "Test set") & (shown["Scored by"] == "DNF model")]
    assert test.set_index("Samples")["Distance"].to_dict() == {
        "all": "60.00%", "block next": "55.00%", "no block next": "60.00%"
    }  # fmt: skip
    regime = shown[(shown["Set"] == "Test set") & (shown["Scored by"] == "DNF field")]
    assert regime["Distance"].tolist() == ["10.00 / 85.00 / 5.00"]


def test_table_4_2_marks_a_value_on_a_bound_of_its_search_box():
    from pipeline.exhibits.chapter4.tables import table_4_2

    box = {p: [0.0, 10.0] for p in ("tau", "h", "c_e", "s_e", "c_i", "s_i", "beta", "c_gi", "s_w")}
    fit = _fit({"train": (70.0, 3.0)})
    fit.parameters = {p: 5.0 for p in box} | {"s_e": 10.0, "c_gi": 0.0}
    fit.bounds = box
    row = table_4_2({"distance": [fit]}, {}, {"parameter": ".3f"}).display.iloc[0]
    assert row["s_e"] == "10.000 (b)" and row["c_gi"] == "0.000 (b)" and row["tau"] == "5.000"


def test_table_4_3_puts_the_predicted_conflicts_beside_the_logs(root):
    from pipeline.exhibits.chapter4.tables import table_4_3

    reported = read_reported(root / "data/reported/thesis_numbers.csv")
    acc = {"train": _cell(40.0, 3.0), "test": _cell(45.0, 3.0), "all": _cell(44.0, 3.0)}
    layer = _fit({"train": (40.0, 3.0)})
    layer.accuracy = {k: acc for k in ("with", "without", "uncoupled", "nearest_block")}
    per = {"per_trial": 2.0, "sample_share": 0.2, "logged_per_trial": 0.25, "trials": 8}
    layer.conflicts = {
        "with": {"test": per},
        "uncoupled": {"test": per | {"per_trial": 3.0}},
        "without": {"test": per | {"per_trial": 5.0}},
    }
    precision = registry.precision_of("chapter4_tables")["layer_accuracy"]
    shown = table_4_3({"colour": [layer]}, reported, precision).display.set_index("System")
    assert shown.loc["Predicted conflicts per trial, with the layer", "Colour"] == "2.00"
    assert shown.loc["Predicted conflicts per trial, without the layer", "Colour"] == "5.00"
    assert shown.loc["Conflicts per trial in the logs", "Colour"] == "0.25"
