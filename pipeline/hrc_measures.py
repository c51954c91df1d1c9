"""Per-participant measures of the HRC experiments (Section 5.6).

Completion time = sum of character times; robot task share = mean over characters of
blocks_robot / blocks_total; conflicts = sum over characters; each Godspeed dimension =
mean of its items. The design is checked first: every participant saw both conditions
of the experiment and answered every item.
"""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from pipeline.constants import GODSPEED_ITEMS, HRC_CHARACTERS, HRC_CONDITIONS
from pipeline.errors import InputError

KEYS = ["experiment", "participant", "condition", "session_order"]


def _check_design(characters: pd.DataFrame, path: Path) -> None:
    for experiment, conditions in HRC_CONDITIONS.items():
        rows = characters[characters["experiment"] == experiment]
        if rows.empty:
            continue
        wrong = sorted(set(rows["condition"]) - set(conditions))
        if wrong:
            raise InputError(
                f"{path}: column 'condition': {experiment} has conditions {wrong}; "
                f"expected only {list(conditions)}"
            )
        cells = rows.groupby(["participant", "condition"]).size().unstack(fill_value=0)
        cells = cells.reindex(columns=list(conditions), fill_value=0)
        incomplete = cells[(cells != len(HRC_CHARACTERS)).any(axis=1)]
        if not incomplete.empty:
            raise InputError(
                f"{path}: {experiment} participants {incomplete.index.tolist()[:10]} do not "
                f"have all {len(HRC_CHARACTERS)} characters in both conditions {list(conditions)}"
            )


def participant_measures(
    characters: pd.DataFrame,
    questionnaire: pd.DataFrame,
    characters_path: Path = Path("hrc_characters.csv"),
    questionnaire_path: Path = Path("questionnaire_items.csv"),
) -> pd.DataFrame:
    """Tidy table: experiment, participant, condition, session_order, measure, value."""
    characters = characters[characters["experiment"].isin(HRC_CONDITIONS)]
    _check_design(characters, characters_path)
    share = characters["blocks_robot"] / characters["blocks_total"]
    objective = (
        characters.assign(robot_task_share=share)
        .groupby(KEYS, as_index=False)
        .agg(
            completion_time=("time_s", "sum"),
            robot_task_share=("robot_task_share", "mean"),
            conflicts=("conflicts", "sum"),
        )
        .melt(id_vars=KEYS, var_name="measure", value_name="value")
    )
    godspeed = questionnaire[
        (questionnaire["instrument"] == "godspeed")
        & questionnaire["experiment"].isin(HRC_CONDITIONS)
    ]
    counts = godspeed.groupby(["experiment", "participant", "condition", "dimension"]).size()
    expected = counts.index.get_level_values("dimension").map(GODSPEED_ITEMS)
    short = counts[counts.to_numpy() != expected.to_numpy()]
    if not short.empty:
        raise InputError(
            f"{questionnaire_path}: Godspeed answers incomplete for "
            f"{[tuple(k) for k in short.index[:5]]}: expected {dict(GODSPEED_ITEMS)} items"
        )
    subjective = (
        godspeed.rename(columns={"trial": "session_order", "dimension": "measure"})
        .groupby([*KEYS, "measure"], as_index=False)["score"]
        .mean()
        .rename(columns={"score": "value"})
    )
    measures = pd.concat([objective, subjective], ignore_index=True)
    return measures.sort_values(["experiment", "measure", "condition", "participant"]).reset_index(
        drop=True
    )


def paired_values(measures: pd.DataFrame, experiment: str, measure: str) -> pd.DataFrame:
    """Participants x conditions (in the experiment's order) for one measure."""
    rows = measures[(measures["experiment"] == experiment) & (measures["measure"] == measure)]
    if rows.empty:
        raise InputError(f"no {measure!r} values for experiment {experiment!r}")
    wide = rows.pivot(index="participant", columns="condition", values="value")
    return wide[list(HRC_CONDITIONS[experiment])]
