"""The synthetic HRC cohort meets its calibration targets and the task's constraints."""

import numpy as np
import pandas as pd
import pytest

from pipeline.characters import blocks_of
from pipeline.constants import GODSPEED_ITEMS, HRC_CHARACTERS
from pipeline.measures.hrc import paired_values, participant_measures
from pipeline.precision import half_unit
from pipeline.synthetic.hrc import balanced_shares, robot_blocks_for_share, simulate_hrc
from pipeline.synthetic.interviews import simulate_interviews


@pytest.fixture(scope="module")
def measures(cohort):
    return participant_measures(*cohort)


def test_summaries_round_to_every_target(measures, targets):
    for experiment, spec in targets.items():
        if experiment in ("interviews", "car"):  # the car cohort: test_synthetic_car.py
            continue
        for measure, by_condition in spec.items():
            wide = paired_values(measures, experiment, measure)
            for condition in wide.columns:
                target = by_condition[condition]
                values = wide[condition]
                if isinstance(target, dict):  # pinned histogram
                    counts = values.value_counts().to_dict()
                    assert counts == {float(k): v for k, v in target.items()}
                    continue
                mean, sd = target
                assert abs(values.mean() - float(mean)) <= half_unit(mean) * (1 + 1e-9)
                assert abs(values.std(ddof=1) - float(sd)) <= half_unit(sd) * (1 + 1e-9)


def test_task_constraints(cohort):
    characters, questionnaire = cohort
    share = characters.blocks_robot / characters.blocks_total
    session_share = share.groupby([characters.participant, characters.condition]).transform("mean")
    assert (abs(share - session_share) <= 0.3 + 1e-12).all()
    assert (characters["blocks_total"] == characters["character"].map(blocks_of)).all()
    assert characters["blocks_robot"].between(0, characters["blocks_total"]).all()
    assert (characters["conflicts"] >= 0).all() and (characters["time_s"] > 0).all()
    per_session = characters.groupby(["participant", "condition"])
    assert (per_session["character"].nunique() == len(HRC_CHARACTERS)).all()
    assert per_session["character_order"].apply(lambda s: sorted(s) == list(range(1, 9))).all()
    assert questionnaire["score"].between(1, 5).all()
    items = questionnaire.groupby(["participant", "condition", "dimension"]).size()
    assert (items == items.index.get_level_values("dimension").map(GODSPEED_ITEMS)).all()


def test_condition_order_is_counterbalanced(cohort):
    characters, _ = cohort
    first = characters[characters["session_order"] == 1].groupby("experiment")["condition"]
    for _, conditions in first:
        counts = conditions.groupby(conditions).size() / len(HRC_CHARACTERS)
        assert counts.nunique() == 1  # 20 / 20


def test_within_subject_correlation_follows_config(targets):
    def corr(rho):
        m = participant_measures(*simulate_hrc(targets, 40, rho, seed=5))
        wide = paired_values(m, "exp2", "completion_time")
        return np.corrcoef(wide.to_numpy().T)[0, 1]

    assert corr(0.9) > 0.7 and abs(corr(0.0)) < 0.4


def test_same_seed_same_bytes_other_seed_other_bytes(targets, cohort):
    again = simulate_hrc(targets, 40, 0.5, seed=123)
    other = simulate_hrc(targets, 40, 0.5, seed=124)
    assert cohort[0].to_csv(index=False) == again[0].to_csv(index=False)
    assert cohort[1].to_csv(index=False) == again[1].to_csv(index=False)
    assert cohort[0].to_csv(index=False) != other[0].to_csv(index=False)


def test_robot_blocks_realise_each_allowed_share_exactly():
    rng = np.random.default_rng(1)
    sizes = np.array([blocks_of(c) for c in HRC_CHARACTERS])
    shares = balanced_shares()
    for share in rng.choice(shares[(shares > 0.3) & (shares < 0.6)], 25):
        blocks = robot_blocks_for_share(share, rng)
        assert np.mean(blocks / sizes) == pytest.approx(share, abs=1e-12)
        assert np.all(np.abs(blocks / sizes - share) <= 0.3)  # no all-or-nothing character


def test_measures_definition(cohort):
    characters, questionnaire = cohort
    one = characters[
        (characters.participant == "exp1_p01") & (characters.condition == "negotiation")
    ]
    measures = participant_measures(characters, questionnaire).set_index(
        ["participant", "condition", "measure"]
    )["value"]
    key = ("exp1_p01", "negotiation")
    assert measures[(*key, "completion_time")] == pytest.approx(one.time_s.sum())
    assert measures[(*key, "robot_task_share")] == pytest.approx(
        (one.blocks_robot / one.blocks_total).mean()
    )
    assert measures[(*key, "conflicts")] == one.conflicts.sum()
    items = questionnaire[
        (questionnaire.participant == "exp1_p01")
        & (questionnaire.condition == "negotiation")
        & (questionnaire.dimension == "animacy")
    ]
    assert measures[(*key, "animacy")] == pytest.approx(items.score.mean())
    assert isinstance(measures, pd.Series)


def test_interview_codes_take_the_reported_counts(targets):
    interviews = simulate_interviews(targets["interviews"], 40, 0.7, seed=8)
    q3 = interviews[(interviews.experiment == "exp1") & (interviews.question == "Q3")]
    assert q3.code.value_counts().to_dict() == {
        "negotiation": 33,
        "no_negotiation": 5,
        "no_difference": 1,
        "unreported": 1,
    }
    q2 = interviews[(interviews.experiment == "exp2") & (interviews.question == "Q2")]
    assert q2.code.value_counts().to_dict() == {"wizard": 20, "negotiation": 13, "no_preference": 7}
    q1 = interviews[interviews.question == "Q1"]
    assert len(q1) == 2 * 2 * 40 and set(q1.code) <= {"Positive", "Mixed", "Neutral", "Negative"}


def test_the_interviews_take_section_5_9s_cross_tabulation_and_the_ledger_checks_it(targets, root):
    from pipeline import registry
    from pipeline.exhibits.build import build
    from pipeline.reproduction.compare import calibrated_rows, compare, read_reported

    interviews = simulate_interviews(targets["interviews"], 40, 0.7, seed=8)
    built = build(registry.entry("table_interviews_exp2"), {"interviews": interviews}, 0.05, {})
    reported = read_reported(root / "data/reported/thesis_numbers.csv")
    calibrated = calibrated_rows(targets, "text_5.9")
    # Experiment 2's cross-tabulation is calibration, and of Experiment 1's only the two
    # preference counts Section 5.8.1 prints too; Section 5.9's other numbers are not
    assert calibrated == {
        "exp2_prefer_wizard",
        "exp2_prefer_negotiation",
        "exp2_no_preference",
        "exp2_preferred_the_more_human_like",
        ("exp1_prefer_negotiation", "all/count"),
        ("exp1_prefer_no_negotiation", "all/count"),
    }
    rows = compare(reported, "text_5.9", built.values, calibrated)
    rows = rows[rows["row"].str.startswith("exp2")].set_index(["row", "column"])
    # the text's 16 of 20, 11 of 13, 2 and 1 of 7: reproduced, and labelled as calibration
    for key in [
        ("exp2_prefer_wizard", "human_like_wizard/count"),
        ("exp2_prefer_negotiation", "human_like_negotiation/count"),
        ("exp2_no_preference", "human_like_negotiation/count"),
        ("exp2_no_preference", "human_like_wizard/count"),
    ]:
        assert rows.loc[key, "verdict"] == "match" and rows.loc[key, "kind"] == "by-construction"
    # "a total of 25" cannot be had from the cells the text pins: they make 27
    total = rows.loc[("exp2_preferred_the_more_human_like", "all/count")]
    assert total["recomputed"] == 27 and total["verdict"] == "differs"


def test_a_cross_tabulation_must_have_the_reported_margins(targets):
    broken = {**targets["interviews"]}
    broken["exp2"] = {**broken["exp2"], "Q2_by_Q3": {**broken["exp2"]["Q2_by_Q3"]}}
    broken["exp2"]["Q2_by_Q3"]["wizard"] = {"wizard": 17, "negotiation": 3, "no_difference": 0}
    with pytest.raises(ValueError, match="not the Q3 counts"):
        simulate_interviews(broken, 40, 0.7, seed=8)


@pytest.mark.parametrize("n", [4, 12, 20])
def test_the_cohort_builds_at_other_even_sizes(targets, n):
    characters, questionnaire = simulate_hrc(targets, n, 0.5, 1)
    per_experiment = characters.groupby("experiment")["participant"].nunique()
    assert per_experiment["exp1"] == per_experiment["exp2"] == n


def test_interview_counts_scale_to_another_cohort_size(targets):
    codes = simulate_interviews(targets["interviews"], 12, 0.8, 1)
    q2 = codes[(codes.question == "Q2") & (codes.experiment == "exp1")].code.value_counts()
    assert q2.to_dict() == {"negotiation": 9, "no_negotiation": 3}  # 30 and 10 of 40, as of 12
