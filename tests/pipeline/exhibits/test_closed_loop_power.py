"""Power for target effects and where the closed-loop robot's time goes."""

import numpy as np
import pandas as pd
import pytest

from analysis.effect_size import pooled_sd
from pipeline.constants import HRC_CONDITIONS
from pipeline.exhibits.closed_loop.power import target_power_table, targets
from pipeline.exhibits.closed_loop.tables import decisions_table
from pipeline.measures.hrc import paired_values
from pipeline.reproduction.compare import read_reported
from tests.conftest import ROOT

REPORTED = ROOT / "data" / "reported" / "thesis_numbers.csv"


def measures(experiments=("exp1", "exp2"), n=12) -> pd.DataFrame:
    rng = np.random.default_rng(7)
    rows = [
        (experiment, f"{experiment}_p{k}", condition, order, measure, rng.normal(10.0, 2.0))
        for experiment in experiments
        for k in range(n)
        for order, condition in enumerate(HRC_CONDITIONS[experiment], start=1)
        for measure in ("completion_time", "robot_task_share", "conflicts")
    ]
    columns = ["experiment", "participant", "condition", "session_order", "measure", "value"]
    return pd.DataFrame(rows, columns=columns)


def test_the_targets_are_the_thesis_difference_a_smallest_d_and_the_users():
    reported = read_reported(REPORTED)
    wide = paired_values(measures(), "exp1", "completion_time")
    found = dict(targets(reported, "exp1", "completion_time", wide, 0.5, {"exp1/conflicts": 1.0}))
    # Table 5.2 prints 440.2 s with the layer and 495.8 s without
    assert found["thesis (5.2 means)"] == pytest.approx(440.2 - 495.8)
    smallest = found["d = 0.5 (smallest of interest)"]
    sd = pooled_sd(wide["negotiation"], wide["no_negotiation"])
    assert smallest == pytest.approx(-0.5 * sd)  # signed as the thesis's difference
    assert "given in the config" not in found
    user = dict(targets(reported, "exp1", "conflicts", wide, 0.5, {"exp1/conflicts": 1.0}))
    assert user["given in the config"] == 1.0


def test_a_missing_experiment_is_named_and_the_others_are_built():
    built = target_power_table(
        {"HRC input": measures(("exp1",))},
        read_reported(REPORTED),
        [10, 40],
        50,
        0.05,
        0.5,
        {},
        np.random.default_rng(0),
    )
    assert set(built.display["Experiment"]) == {"exp1"}
    assert any("HRC input: exp2 conflicts" in note for note in built.notes)
    # two targets x two tests per measure
    assert len(built.display) == 3 * 2 * 2


def test_the_decisions_table_counts_the_ready_pose_and_the_models_picks():
    states = ["ready"] * 8 + ["approach"] * 2
    samples = pd.DataFrame(
        {
            "experiment": "exp1",
            "condition": ["negotiation"] * 10 + ["no_negotiation"] * 10,
            "robot_state": states * 2,
            # with the layer: a block at 2 of the 8 ready steps; without it (read for its
            # own condition): a block at 4 of them and several peaks at one step
            "model_with_layer": [3, 0, 0, 2, 0, 0, 0, 0, 1, 1] + [0] * 10,
            "model_without_layer": [9] * 10 + [1, 1, 1, 1, -1, 0, 0, 0, 2, 2],
            "peak_with_layer": [0.5, -0.5, -0.5, 0.2, -0.4, -0.3, -0.3, -0.3, 0.9, 0.9]
            + [9.0] * 10,
            "peak_without_layer": [9.0] * 10 + [0.1] * 5 + [-1.0] * 3 + [2.0, 2.0],
        }
    )
    characters = pd.DataFrame(
        {
            "experiment": "exp1",
            "condition": ["negotiation", "no_negotiation"],
            "blocks_robot": [1, 3],
            "blocks_total": [5, 5],
            "conflicts": [0, 2],
        }
    )
    table = decisions_table(samples, characters).display.set_index("Condition")
    assert table.loc["With negotiation", "At the ready pose (share of steps)"] == "0.800"
    assert table.loc["With negotiation", "Model names a block there"] == "0.250"
    assert table.loc["Without negotiation", "Model names a block there"] == "0.500"
    assert table.loc["Without negotiation", "Model undecided (several peaks)"] == "0.100"
    assert table.loc["Without negotiation", "Blocks by the robot per character"] == "3.00"
    # the deciding field's median peak over the ready steps: its own column per condition
    assert table.loc["With negotiation", "Field's peak at a block there (median)"] == "-0.300"
    assert table.loc["Without negotiation", "Field's peak at a block there (median)"] == "+0.100"
