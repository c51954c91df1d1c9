"""A cohort summary of the motion logs: what a reader checks before trusting the model fits.

Per experiment and condition: trials, picks, reach time, policy adherence, and for dyads
the conflicts and the serial/parallel share. Everything is measured from the logs (wrist
samples, blocks, picks), not taken from the simulator, so real logs get the same summary.

- adherence: the share of picks with a real choice (two or more blocks allowed) that took
  the allowed block nearest the hand at reach onset; under the colour rule alone, the share
  of all picks that kept the colour order;
- a conflict: both wrists heading for the same block on the table (velocity within
  HEADING_DEG of the direction to it, speed over MOVING_M_S, not carrying) for at least
  CONFLICT_MIN_S; one episode counts once;
- both-moving share: of the samples in which either wrist moves, the share in which both do;
  a dyad whose mean share exceeds PARALLEL_SHARE acts in parallel.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from pipeline.motion_derive import pick_decisions, wrist_speed
from pipeline.synthetic_motion import DEMOGRAPHICS
from pipeline.tables import BuiltTable

MOVING_M_S = 0.1
HEADING_DEG = 25.0
CONFLICT_MIN_S = 0.05
PARALLEL_SHARE = 0.25


def _heading_targets(t, xy, speed, blocks_xy, block_ids, grasped_at, carrying) -> np.ndarray:
    """Per sample, the on-table block the wrist is heading for (0 when none)."""
    velocity = np.gradient(xy, t, axis=0)
    to_block = blocks_xy[None, :, :] - xy[:, None, :]
    cosine = (to_block * velocity[:, None, :]).sum(-1) / (
        np.linalg.norm(to_block, axis=-1) * np.linalg.norm(velocity, axis=-1)[:, None] + 1e-12
    )
    cosine = np.where(t[:, None] < grasped_at[None, :], cosine, -1.0)
    best = np.nanargmax(np.nan_to_num(cosine, nan=-1.0), axis=1)
    ok = (
        (cosine[np.arange(len(t)), best] > np.cos(np.radians(HEADING_DEG)))
        & (speed > MOVING_M_S)
        & ~carrying
    )
    return np.where(ok, block_ids[best], 0)


def dyad_trial_interaction(
    samples: pd.DataFrame, blocks: pd.DataFrame, picks: pd.DataFrame
) -> pd.DataFrame:
    """Per dyad and trial: conflict episodes and the both-moving share."""
    layout = {k: g.sort_values("block_id") for k, g in blocks.groupby(["group", "trial"])}
    rows = []
    for (group, trial), track in samples.groupby(["group", "trial"], sort=False):
        lay = layout[(group, trial)]
        trial_picks = picks[(picks["group"] == group) & (picks["trial"] == trial)]
        grasped_at = (
            lay["block_id"].map(trial_picks.set_index("block_id")["t_grasp"]).fillna(np.inf)
        ).to_numpy()
        targets, moving = [], []
        for agent, own in track.groupby("agent", sort=False):
            t = own["t"].to_numpy()
            xy = own[["wrist_x", "wrist_y"]].to_numpy()
            speed = wrist_speed(t, xy)
            mine = trial_picks[trial_picks["agent"] == agent]
            carrying = np.zeros(len(t), dtype=bool)
            for pick in mine.itertuples():
                carrying |= (t >= pick.t_grasp) & (t <= pick.t_place)
            targets.append(
                _heading_targets(
                    t,
                    xy,
                    speed,
                    lay[["x", "y"]].to_numpy(),
                    lay["block_id"].to_numpy(),
                    grasped_at,
                    carrying,
                )
            )
            moving.append(np.nan_to_num(speed) > MOVING_M_S / 3)
        if len(targets) != 2:
            continue
        rate = 1.0 / np.median(np.diff(t))
        same = (targets[0] == targets[1]) & (targets[0] > 0)
        runs = np.diff(np.concatenate([[0], same.astype(int), [0]]))
        lengths = np.flatnonzero(runs == -1) - np.flatnonzero(runs == 1)
        either = moving[0] | moving[1]
        rows.append(
            {
                "group": group,
                "trial": trial,
                "conflicts": int((lengths >= CONFLICT_MIN_S * rate).sum()),
                "both_moving": float((moving[0] & moving[1]).sum() / max(either.sum(), 1)),
            }
        )
    return pd.DataFrame(rows)


def dyad_styles(interaction: pd.DataFrame) -> pd.Series:
    """'parallel' or 'serial' per dyad (index group): parallel when the mean both-moving
    share of its trials (from dyad_trial_interaction) exceeds PARALLEL_SHARE."""
    share = interaction.groupby("group")["both_moving"].mean()
    return pd.Series(np.where(share > PARALLEL_SHARE, "parallel", "serial"), index=share.index)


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
    return BuiltTable(
        pd.DataFrame(rows), pd.DataFrame(values, columns=["row", "column", "value"]), notes
    )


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
    return BuiltTable(pd.DataFrame(rows), pd.DataFrame(columns=["row", "column", "value"]))
