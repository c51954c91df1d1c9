"""Per dyad and trial: conflicts and the serial/parallel style, measured from the wrists.

- a conflict: both wrists heading for the same block on the table (velocity within
  HEADING_DEG of the direction to it, speed over MOVING_M_S, not carrying) for at least
  CONFLICT_MIN_S; one episode counts once;
- both-moving share: of the samples in which either wrist moves, the share in which both do;
  a dyad whose mean share exceeds PARALLEL_SHARE acts in parallel.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from pipeline.measures.motion import wrist_speed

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
