"""Per-participant measures of the HRC experiments (Section 5.6).

Completion time = sum of character times; robot task share = mean over characters of
blocks_robot / blocks_total; conflicts = sum over characters; each Godspeed dimension =
mean of its items. The inputs are the validated copies (`pipeline.ingest.hrc_design`
checked the design: every participant saw both conditions and answered every item).
"""

from __future__ import annotations

import pandas as pd

from pipeline.constants import (
    CHARACTER_EXPERIMENTS,
    HRC_CONDITIONS,
    PERDITA_ITEMS,
)
from pipeline.errors import NoData

KEYS = ["experiment", "participant", "condition", "session_order"]


def participant_measures(characters: pd.DataFrame, questionnaire: pd.DataFrame) -> pd.DataFrame:
    """Tidy table: experiment, participant, condition, session_order, measure, value.

    The car experiment's rows (if any) are its per-participant means over the three trials
    of each condition (`car_trials`), with session_order the condition's first trial."""
    car = car_trials(characters, questionnaire)
    characters = characters[characters["experiment"].isin(CHARACTER_EXPERIMENTS)]
    objective = objective_measures(characters)
    godspeed = questionnaire[
        (questionnaire["instrument"] == "godspeed")
        & questionnaire["experiment"].isin(CHARACTER_EXPERIMENTS)
    ]
    subjective = (
        godspeed.rename(columns={"trial": "session_order", "dimension": "measure"})
        .groupby([*KEYS, "measure"], as_index=False)["score"]
        .mean()
        .rename(columns={"score": "value"})
    )
    frames = [objective, subjective] + ([_car_means(car)] if not car.empty else [])
    measures = pd.concat(frames, ignore_index=True)
    return measures.sort_values(["experiment", "measure", "condition", "participant"]).reset_index(
        drop=True
    )


def objective_measures(characters: pd.DataFrame) -> pd.DataFrame:
    """Completion time, robot task share and conflicts per participant and condition
    (Section 5.6), tidy: experiment, participant, condition, session_order, measure, value."""
    share = characters["blocks_robot"] / characters["blocks_total"]
    return (
        characters.assign(robot_task_share=share)
        .groupby(KEYS, as_index=False)
        .agg(
            completion_time=("time_s", "sum"),
            robot_task_share=("robot_task_share", "mean"),
            conflicts=("conflicts", "sum"),
        )
        .melt(id_vars=KEYS, var_name="measure", value_name="value")
    )


def require_experiment(data: pd.DataFrame, experiment: str) -> None:
    """Raise NoData if a dataset has no rows of the experiment (a run on data without the
    car task, say): its exhibits become n/a instead of stopping the run."""
    rows = data if "experiment" not in data.columns else data[data["experiment"] == experiment]
    if rows.empty:
        raise NoData(f"the data have no rows of experiment {experiment!r}")


def paired_values(measures: pd.DataFrame, experiment: str, measure: str) -> pd.DataFrame:
    """Participants x conditions (in the experiment's order) for one measure."""
    rows = measures[(measures["experiment"] == experiment) & (measures["measure"] == measure)]
    if rows.empty:
        raise NoData(f"the data have no {measure!r} values for experiment {experiment!r}")
    wide = rows.pivot(index="participant", columns="condition", values="value")
    return wide[list(HRC_CONDITIONS[experiment])]


CAR_MEASURES = ("completion_time", "robot_task_share", "conflicts", *PERDITA_ITEMS)


def car_trials(characters: pd.DataFrame, questionnaire: pd.DataFrame) -> pd.DataFrame:
    """One row per car-assembly participant and trial (Section 6.5): trial position,
    condition, completion time, robot task share (parts of 7), conflicts, and each PeRDITA
    dimension (the sum of its items)."""
    trials = _car_objective_trials(characters)
    if trials.empty:
        return pd.DataFrame(columns=["participant", "trial", "condition", *CAR_MEASURES])
    items = questionnaire[
        (questionnaire["experiment"] == "car") & (questionnaire["instrument"] == "perdita")
    ]
    perdita = items.pivot_table(
        index=["participant", "trial"], columns="dimension", values="score", aggfunc="sum"
    ).reset_index()
    merged = trials.merge(perdita, on=["participant", "trial"], how="left")
    return merged.sort_values(["participant", "trial"]).reset_index(drop=True)


def _car_objective_trials(characters: pd.DataFrame) -> pd.DataFrame:
    """The car rows as trials: participant, trial, condition and the objective measures."""
    car = characters[characters["experiment"] == "car"]
    return car.assign(
        trial=car["session_order"],
        completion_time=car["time_s"],
        robot_task_share=car["blocks_robot"] / car["blocks_total"],
    )[["participant", "trial", "condition", "completion_time", "robot_task_share", "conflicts"]]


def every_objective_measure(characters: pd.DataFrame) -> pd.DataFrame:
    """The objective measures of every experiment in the rows, tidy as `objective_measures`:
    Chapter 5's per session, the car task's per participant and condition as the mean over
    its trials (Table 6.4)."""
    sessions = objective_measures(characters[characters["experiment"].isin(CHARACTER_EXPERIMENTS)])
    car = _car_objective_trials(characters)
    return pd.concat([sessions] + ([_car_means(car)] if not car.empty else []), ignore_index=True)


def _car_means(trials: pd.DataFrame) -> pd.DataFrame:
    """Per participant and condition, the mean over its trials (Table 6.4, 6.2)."""
    present = [m for m in CAR_MEASURES if m in trials.columns]
    means = trials.groupby(["participant", "condition"], as_index=False).agg(
        session_order=("trial", "min"), **{m: (m, "mean") for m in present}
    )
    return means.assign(experiment="car").melt(
        id_vars=KEYS, value_vars=present, var_name="measure", value_name="value"
    )
