"""A cohort summary of the motion logs: what a reader checks before trusting the model fits.

Per experiment and condition: trials, picks, reach time, policy adherence, and for dyads
the conflicts and the serial/parallel share (`pipeline.measures.dyads`). Everything is
measured from the logs (wrist samples, blocks, picks), not taken from the simulator, so
real logs get the same summary. Adherence: the share of picks with a real choice (two or
more blocks allowed) that took the allowed block nearest the hand at reach onset; under
the colour rule alone, the share of all picks that kept the colour order.
"""

from __future__ import annotations

import pandas as pd

from pipeline.exhibits.table import BuiltTable, long_values
from pipeline.measures.dyads import (
    CONFLICT_MIN_S,
    PARALLEL_SHARE,
    dyad_styles,
    dyad_trial_interaction,
)
from pipeline.measures.motion import pick_decisions
from pipeline.motion_study import DEMOGRAPHICS


def _mean_sd(values: pd.Series, decimals: int) -> str:
    return f"{values.mean():.{decimals}f} ({values.std(ddof=1):.{decimals}f})"


def cohort_summary(logs: dict[str, dict[str, pd.DataFrame]]) -> BuiltTable:
    """One row per experiment and condition; logs maps experiment to its four tables."""
    rows, values = [], []
    for experiment, tables in logs.items():
        samples, blocks, picks = tables["samples"], tables["blocks"], tables["picks"]
        decisions = pick_decisions(samples, blocks, picks)
        condition_of = samples.groupby("group", sort=False)["condition"].first()
        interaction = (
            dyad_trial_interaction(samples, blocks, picks)
            if samples["agent"].nunique() > 1
            else pd.DataFrame(columns=["group", "trial", "conflicts", "both_moving"])
        )
        interaction["condition"] = interaction["group"].map(condition_of)
        for condition, own in decisions.groupby("condition", sort=False):
            choice = own[own["choices"] >= 2]
            followed = own["colour_kept"] if condition == "colour" else choice["nearest"]
            dyads = interaction[interaction["condition"] == condition]
            per_dyad = dyads.groupby("group")[["conflicts", "both_moving"]].agg(
                {"conflicts": "sum", "both_moving": "mean"}
            )
            row = {
                "Experiment": experiment,
                "Condition": condition,
                "Groups": str(own["group"].nunique()),
                "Trials": str(own.groupby(["group", "trial"]).ngroups),
                "Picks": str(len(own)),
                "Reach time (s), mean (SD)": _mean_sd(own["reach_s"], 2),
                "Adherence (%)": f"{100 * followed.mean():.1f}",
                "Conflicts per dyad, mean (SD)": (
                    _mean_sd(per_dyad["conflicts"], 2) if len(per_dyad) else "-"
                ),
                "Parallel dyads (%)": (
                    f"{100 * (dyad_styles(dyads) == 'parallel').mean():.0f}"
                    if len(per_dyad)
                    else "-"
                ),
            }
            rows.append(row)
            values += [
                (f"{experiment}/{condition}", "reach_s", own["reach_s"].mean()),
                (f"{experiment}/{condition}", "adherence", followed.mean()),
            ]
    notes = (
        "Adherence: picks with two or more allowed blocks that took the one nearest the hand at "
        "reach onset (Colour: picks that kept the colour order).",
        "Conflict: both wrists heading for one block for at least "
        f"{CONFLICT_MIN_S:g} s; parallel dyad: both wrists moving in over "
        f"{100 * PARALLEL_SHARE:.0f}% of the moving time. Conflicts seen in the kinematics are a "
        "lower bound: a partner who yields within a reaction time barely moves toward the block.",
    )
    return BuiltTable(pd.DataFrame(rows), long_values(values), notes)


def _spread(values: pd.Series, decimals: int) -> str:
    return (
        f"{values.mean():.{decimals}f} ({values.std(ddof=1):.{decimals}f}), "
        f"{values.min():g}-{values.max():g}"
    )


def demographics_summary(participants: dict[str, pd.DataFrame]) -> BuiltTable:
    """Participants per experiment beside Section 4.4's figures."""
    rows = []
    for experiment, people in participants.items():
        reported = DEMOGRAPHICS.get(experiment)
        rows.append(
            {
                "Experiment": experiment,
                "Source": "logs",
                "N": str(len(people)),
                "Male": str(int((people["gender"] == "male").sum())),
                "Left-handed": str(int((people["handedness"] == "left").sum())),
                "Age, mean (SD), range": _spread(people["age"], 2),
                "Height (cm), mean (SD), range": _spread(people["height_cm"], 2),
            }
        )
        if reported:
            rows.append(
                {
                    "Experiment": experiment,
                    "Source": "thesis (Section 4.4)",
                    "N": str(reported.n),
                    "Male": str(reported.male),
                    "Left-handed": str(reported.left_handed),
                    "Age, mean (SD), range": "{:.2f} ({:.2f}), {:g}-{:g}".format(*reported.age),
                    "Height (cm), mean (SD), range": "{:.2f} ({:.2f}), {:g}-{:g}".format(
                        *reported.height
                    ),
                }
            )
    return BuiltTable(pd.DataFrame(rows), long_values())
