"""The closed-loop effects table says which of its numbers were calibrated to the thesis."""

import numpy as np
import pandas as pd

from pipeline.constants import HRC_CONDITIONS
from pipeline.exhibits.closed_loop.tables import effects_table
from pipeline.reproduction.compare import read_reported
from tests.conftest import ROOT

PACE = {
    "think_s": 10.2,
    "target_s": 495.8,
    "experiment": "exp1",
    "condition": "no_negotiation",
    "participants": 10,
    "source": "Table 5.2, completion_time, no_negotiation/mean",
}


def measures() -> pd.DataFrame:
    rng = np.random.default_rng(1)
    rows = [
        (experiment, f"{experiment}_p{k}", condition, order, measure, rng.normal(1.0, 0.1))
        for experiment in ("exp1", "exp2")
        for k in range(8)
        for order, condition in enumerate(HRC_CONDITIONS[experiment], start=1)
        for measure in ("completion_time", "robot_task_share", "conflicts")
    ]
    return pd.DataFrame(
        rows,
        columns=["experiment", "participant", "condition", "session_order", "measure", "value"],
    )


def test_the_calibrated_mean_is_named_and_the_rest_are_predictions():
    reported = read_reported(ROOT / "data" / "reported" / "thesis_numbers.csv")
    built = effects_table(measures(), reported, 0.05, PACE)
    table = built.display
    kinds = {
        (e, m): k for e, m, k in table[["Experiment", "Measure", "Kind"]].itertuples(index=False)
    }
    assert kinds[("exp1", "Task Completion Time")].endswith(
        "Without negotiation mean is calibration"
    )
    assert {k for key, k in kinds.items() if key != ("exp1", "Task Completion Time")} == {
        "prediction"
    }
    assert any("think time before each block, 10.2 s" in note for note in built.notes)


def test_without_a_calibration_every_number_is_a_prediction():
    reported = read_reported(ROOT / "data" / "reported" / "thesis_numbers.csv")
    built = effects_table(measures(), reported, 0.05)
    assert set(built.display.Kind) == {"prediction"}


def test_findings_are_compared_by_significance_not_by_sign_alone():
    reported = read_reported(ROOT / "data" / "reported" / "thesis_numbers.csv")
    data = measures()
    planted = (
        (data.experiment == "exp1")
        & (data.condition == "negotiation")
        & (data.measure == "conflicts")
    )
    data.loc[planted, "value"] -= 1.0  # far below the noise's 0.1: the layer has fewer
    table = effects_table(data, reported, 0.05).display.set_index(["Experiment", "Measure"])
    row = table.loc[("exp1", "Conflicts")]
    # Appendix A.3 prints p = 1.4e-23 for Table 5.2's 0.73 vs 5.85 conflicts
    assert (row["Thesis finding"], row["Sessions finding"], row["Agrees"]) == (
        "lower",
        "lower",
        "yes",
    )
    low, high = (float(x) for x in row["95% CI (paired t)"].strip("[]").split(","))
    assert low < -1.0 < high
    # Table 5.2's time difference is significant (A.1): sessions without one miss it
    time = table.loc[("exp1", "Task Completion Time")]
    assert (time["Thesis finding"], time["Sessions finding"], time["Agrees"]) == (
        "lower",
        "no difference",
        "no",
    )
    # A.9's p = 0.18: the thesis finds no difference in Experiment 2's time, and neither do
    # sessions without one; A.11's p is illegible, so no finding is claimed for it here
    assert table.loc[("exp2", "Task Completion Time"), "Agrees"] == "yes"
    assert table.loc[("exp2", "Conflicts"), "Thesis finding"] == "-"
