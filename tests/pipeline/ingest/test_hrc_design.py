"""The HRC design across tables: each case is a bad input the schemas alone let through
(issue: values that passed ingest and then crashed table jobs, or were silently dropped)."""

from pathlib import Path

import pytest

from pipeline.errors import InputError
from pipeline.ingest.hrc import SCHEMAS, read_validated
from pipeline.ingest.hrc_design import check_hrc_design
from pipeline.synthetic.interviews import simulate_interviews

PATHS = {n: Path(f"{n}.csv") for n in ("characters", "questionnaire", "interviews")}


@pytest.fixture(scope="module")
def tables(cohort, targets, tmp_path_factory):
    """The synthetic tables as the validation step sees them: written, read, schema-checked."""
    characters, questionnaire = cohort
    interviews = simulate_interviews(targets["interviews"], 40, 0.8, seed=3)
    frames = {"characters": characters, "questionnaire": questionnaire, "interviews": interviews}
    folder = tmp_path_factory.mktemp("hrc")
    typed = {}
    for name, frame in frames.items():
        frame.to_csv(folder / f"{name}.csv", index=False)
        typed[name] = read_validated(folder / f"{name}.csv", SCHEMAS[name])
    return typed


def _problem(tables, name, frame) -> str:
    with pytest.raises(InputError) as err:
        check_hrc_design({**tables, name: frame}, PATHS)
    return str(err.value)


def test_the_synthetic_cohort_has_the_design(tables):
    check_hrc_design(tables, PATHS)


def test_an_impossible_time(tables):
    characters = tables["characters"].copy()
    characters.loc[5, "time_s"] = 1e12
    message = _problem(tables, "characters", characters)
    assert "characters.csv: column 'time_s': rows 6 (file lines 7)" in message
    assert "at most 600" in message


@pytest.mark.parametrize(
    ("column", "value", "expected"),
    [("session_order", 3, "1-2 in exp1"), ("character_order", 9, "1-8 in exp1")],
)
def test_orders_outside_the_design(tables, column, value, expected):
    characters = tables["characters"].copy()
    row = characters.index[characters["experiment"] == "exp1"][0]
    characters.loc[row, column] = value
    message = _problem(tables, "characters", characters)
    assert f"column {column!r}: rows {row + 1} (file lines {row + 2})" in message
    assert expected in message


def test_a_missing_character(tables):
    characters = tables["characters"].drop(index=tables["characters"].index[:1])
    assert "do not have all 8 characters" in _problem(tables, "characters", characters)


def test_a_questionnaire_participant_without_task_rows(tables):
    questionnaire = tables["questionnaire"].copy()
    rows = questionnaire.index[questionnaire["participant"] == questionnaire["participant"].iat[0]]
    questionnaire.loc[rows, "participant"] = "p_unknown"
    message = _problem(tables, "questionnaire", questionnaire)
    assert "column 'participant'" in message and "p_unknown" in message
    assert "have no questionnaire rows" in message  # and the renamed one now has none


def test_incomplete_godspeed_answers(tables):
    short = tables["questionnaire"].drop(index=tables["questionnaire"].index[:1])
    assert "Godspeed answers incomplete" in _problem(tables, "questionnaire", short)


def test_a_q1_answer_without_its_condition(tables):
    interviews = tables["interviews"].copy()
    row = interviews.index[interviews["question"] == "Q1"][0]
    interviews.loc[row, "condition"] = None
    message = _problem(tables, "interviews", interviews)
    assert f"column 'condition': rows {row + 1} (file lines {row + 2})" in message
    assert "a Q1 answer is about one condition" in message


def test_every_problem_listed_at_once(tables):
    characters = tables["characters"].copy()
    characters.loc[0, "time_s"] = 1e12
    characters.loc[1, "character_order"] = 9
    assert len(_problem(tables, "characters", characters).splitlines()) == 2


def test_interviews_of_other_participants(tables):
    interviews = tables["interviews"].assign(participant="someone_else")
    message = _problem(tables, "interviews", interviews)
    assert "interviews.csv: column 'participant'" in message and "someone_else" in message
    # A synthetic stand-in beside real task tables is not about the same people: not linked.
    check_hrc_design({**tables, "interviews": interviews}, PATHS, interviews_linked=False)
