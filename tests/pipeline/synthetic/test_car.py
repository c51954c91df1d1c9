"""The car-assembly cohort (Chapter 6): design, calibration, contracts."""

import pandas as pd
import pytest

from pipeline.constants import PERDITA_ITEMS
from pipeline.ingest.hrc import HRC_CHARACTERS_SCHEMA, QUESTIONNAIRE_SCHEMA, read_validated
from pipeline.measures.hrc import car_trials, paired_values, participant_measures
from pipeline.precision import half_unit
from pipeline.synthetic.car import simulate_car
from tests.conftest import ROOT


@pytest.fixture(scope="module")
def car(targets):
    orders = pd.read_csv(ROOT / targets["car"]["orders"])
    characters, items = simulate_car(targets["car"], orders, 0.5, 11)
    return orders, characters, items


def within(value, printed):
    return abs(value - float(printed)) <= half_unit(printed) * (1 + 1e-9)


def test_trials_follow_table_6_1(car):
    orders, characters, _ = car
    got = characters.assign(participant=characters["participant"].str[1:].astype(int))
    merged = got.merge(
        orders, left_on=["participant", "session_order"], right_on=["participant", "trial"]
    )
    assert len(merged) == len(orders) == 96
    assert (merged["condition_x"] == merged["condition_y"]).all()


def test_objective_means_round_to_table_6_4(car, targets):
    _, characters, items = car
    measures = participant_measures(characters, items)
    for measure in ("completion_time", "robot_task_share", "conflicts"):
        wide = paired_values(measures, "car", measure)
        for condition in ("model", "wizard"):
            mean, sd = targets["car"][measure][condition]
            assert within(wide[condition].mean(), mean), (measure, condition)
            assert within(wide[condition].std(ddof=1), sd), (measure, condition)


def test_trial_values_are_whole_and_feasible(car):
    _, characters, items = car
    assert (characters["time_s"] % 1 == 0).all() and characters["blocks_robot"].between(0, 7).all()
    dims = items.groupby(["participant", "trial", "dimension"])["score"].sum().unstack()
    for dimension, n in PERDITA_ITEMS.items():
        assert dims[dimension].between(0, 100 * n).all()


def test_perdita_means_round_to_table_6_3(car, targets):
    _, characters, items = car
    trials = car_trials(characters, items)
    for position, group in trials.groupby("trial"):
        for dimension in PERDITA_ITEMS:
            mean, _sd = targets["car"]["perdita"][f"t{position}"][dimension]
            assert within(group[dimension].mean(), mean), (position, dimension)


def test_rows_pass_the_hrc_schemas(car, tmp_path):
    _, characters, items = car
    characters.to_csv(tmp_path / "c.csv", index=False)
    items.to_csv(tmp_path / "q.csv", index=False)
    assert len(read_validated(tmp_path / "c.csv", HRC_CHARACTERS_SCHEMA)) == 96
    assert len(read_validated(tmp_path / "q.csv", QUESTIONNAIRE_SCHEMA)) == len(items)
    bad = items.copy()
    bad.loc[0, "score"] = 140
    bad.to_csv(tmp_path / "bad.csv", index=False)
    with pytest.raises(Exception, match="whole PeRDITA item score from 0 to 100"):
        read_validated(tmp_path / "bad.csv", QUESTIONNAIRE_SCHEMA)
