"""The HRC experiments' design, checked across the three tables (Sections 5.4-5.5, 6.4).

The schemas (`pipeline.ingest.hrc`) check each row; this module checks what rows say
together: every participant did every character in both conditions of their experiment,
in two sessions (the car task: three trials per condition), the questionnaires and the
interviews are about the same participants, each Q1 answer names its condition, and times
are physically possible. Every problem is listed, with the file, column and rows.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import pandas as pd

from pipeline.constants import GODSPEED_ITEMS, HRC_CHARACTERS, HRC_CONDITIONS
from pipeline.errors import InputError
from pipeline.ingest.validation import rows_text

MAX_CHARACTER_S = 600.0  # one character or car takes minutes (Tables 5.1, 6.4); ms look larger
CAR_TRIALS = 3  # trials per condition in the car task (Section 6.4)


def _of_its_experiment(frame: pd.DataFrame) -> pd.Series:
    """Whether each row's condition is one of its experiment's (Section 5.5, 6.4)."""
    allowed = frame["experiment"].map(HRC_CONDITIONS)
    inside = [c in a for c, a in zip(frame["condition"], allowed, strict=True)]
    return pd.Series(inside, index=frame.index)


def _sessions(rows: pd.DataFrame, conditions: tuple[str, ...]) -> int:
    """Sessions (session_order values) an experiment's participant has."""
    return len(conditions) * (CAR_TRIALS if rows["experiment"].iat[0] == "car" else 1)


def _character_problems(characters: pd.DataFrame, path: Path) -> list[str]:
    problems = []

    def report(rows: pd.Index, column: str, expected: str) -> None:
        if len(rows):
            problems.append(f"{path}: column {column!r}: {rows_text(rows, True)}: {expected}")

    report(
        characters.index[characters["time_s"] > MAX_CHARACTER_S],
        "time_s",
        f"seconds per character, at most {MAX_CHARACTER_S:g} (milliseconds?)",
    )
    for experiment, conditions in HRC_CONDITIONS.items():
        rows = characters[characters["experiment"] == experiment]
        if rows.empty:
            continue
        report(
            rows.index[~rows["condition"].isin(conditions)],
            "condition",
            f"a condition of {experiment}: {list(conditions)}",
        )
        sessions = _sessions(rows, conditions)
        report(
            rows.index[~rows["session_order"].between(1, sessions)],
            "session_order",
            f"1-{sessions} in {experiment} ({len(conditions)} conditions"
            + (f", {CAR_TRIALS} trials each)" if experiment == "car" else ")"),
        )
        per_character = 1 if experiment == "car" else len(HRC_CHARACTERS)
        report(
            rows.index[~rows["character_order"].between(1, per_character)],
            "character_order",
            f"1-{per_character} in {experiment}",
        )
        mixed = rows.groupby(["participant", "session_order"])["condition"].transform("nunique")
        report(rows.index[mixed > 1], "condition", "one condition per participant and session")
        expected = len(HRC_CHARACTERS) if experiment != "car" else CAR_TRIALS
        cells = rows.groupby(["participant", "condition"]).size().unstack(fill_value=0)
        cells = cells.reindex(columns=list(conditions), fill_value=0)
        incomplete = cells.index[(cells != expected).any(axis=1)].tolist()
        if incomplete:
            what = f"all {expected} characters" if experiment != "car" else f"{expected} trials"
            problems.append(
                f"{path}: {experiment} participants {incomplete[:10]} do not have {what} in "
                f"both conditions {list(conditions)}"
            )
    return problems


def _same_participants(
    table: pd.DataFrame, path: Path, characters: pd.DataFrame, characters_path: Path
) -> list[str]:
    """Participants of table that the characters table does not have, per experiment."""
    known = pd.MultiIndex.from_frame(characters[["experiment", "participant"]])
    unknown = table.index[
        ~pd.MultiIndex.from_frame(table[["experiment", "participant"]]).isin(known)
    ]
    if not len(unknown):
        return []
    found = sorted(set(table.loc[unknown, "participant"]))[:5]
    return [
        f"{path}: column 'participant': {rows_text(unknown, True)}: a participant with task rows "
        f"in {characters_path} (found {found})"
    ]


def _questionnaire_problems(
    questionnaire: pd.DataFrame, path: Path, characters: pd.DataFrame, characters_path: Path
) -> list[str]:
    problems = _same_participants(questionnaire, path, characters, characters_path)
    answered = pd.MultiIndex.from_frame(questionnaire[["experiment", "participant"]])
    silent = characters[
        ~pd.MultiIndex.from_frame(characters[["experiment", "participant"]]).isin(answered)
    ]["participant"].unique()
    if len(silent):
        problems.append(
            f"{path}: participants {sorted(silent)[:10]} of {characters_path} have no "
            "questionnaire rows; expected the questionnaires of every participant"
        )
    wrong = questionnaire.index[~_of_its_experiment(questionnaire)]
    if len(wrong):
        problems.append(
            f"{path}: column 'condition': {rows_text(wrong, True)}: "
            "a condition of the row's experiment"
        )
    godspeed = questionnaire[questionnaire["instrument"] == "godspeed"]
    counts = godspeed.groupby(["experiment", "participant", "condition", "dimension"]).size()
    expected = counts.index.get_level_values("dimension").map(GODSPEED_ITEMS)
    short = counts[counts.to_numpy() != expected.to_numpy()]
    if not short.empty:
        problems.append(
            f"{path}: Godspeed answers incomplete for {[tuple(k) for k in short.index[:5]]}: "
            f"expected {dict(GODSPEED_ITEMS)} items"
        )
    return problems


def _interview_problems(interviews: pd.DataFrame, path: Path) -> list[str]:
    problems = []
    q1 = interviews["question"] == "Q1"
    unnamed = interviews.index[q1 & ~_of_its_experiment(interviews)]
    if len(unnamed):
        problems.append(
            f"{path}: column 'condition': {rows_text(unnamed, True)}: a Q1 answer is about one "
            "condition of its experiment; expected that condition"
        )
    stray = interviews.index[~q1 & interviews["condition"].notna()]
    if len(stray):
        problems.append(
            f"{path}: column 'condition': {rows_text(stray, True)}: Q2 and Q3 answers compare "
            "the conditions; expected an empty condition"
        )
    return problems


def check_hrc_design(
    tables: Mapping[str, pd.DataFrame],
    paths: Mapping[str, Path],
    interviews_linked: bool = True,
) -> None:
    """The design across characters, questionnaire and interviews (each schema-valid);
    raise InputError listing every problem. interviews_linked: the interviews are of the
    task tables' participants (same source); a synthetic stand-in beside real task tables
    is checked on its own."""
    characters, path = tables["characters"], paths["characters"]
    problems = _character_problems(characters, path)
    problems += _questionnaire_problems(
        tables["questionnaire"], paths["questionnaire"], characters, path
    )
    interviews = tables["interviews"]
    if interviews_linked:
        problems += _same_participants(interviews, paths["interviews"], characters, path)
    problems += _interview_problems(interviews, paths["interviews"])
    if problems:
        raise InputError("\n".join(problems))
