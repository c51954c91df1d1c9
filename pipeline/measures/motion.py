"""What the models are fitted to, derived from validated motion logs (Sections 4.1, 4.6).

- `downsample`: every n-th sample (15 in the thesis), plus the sample nearest each grasp
  and place, so no pick event is lost to the thinning;
- `next_block_labels`: for each agent and sample, the block that agent grasps next
  (NO_BLOCK after its last grasp of the character), the target of Eq 4.4-4.7;
- `pick_decisions`: per pick, when the reach began (from the wrist speed), where the hand
  was, which blocks were still on the table, and whether the choice followed the policy.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pyarrow.parquet as pq

from pipeline.task_geometry import COLOUR_RULE_CONDITIONS, current_colour_blocks

NO_BLOCK = 0
KEYS = ["group", "trial", "agent"]
ONSET_SPEED_M_S = 0.05  # a wrist slower than this is at rest (marker noise ~1 mm)
SPEED_LAG_S = 0.05  # half-width of the central difference behind the speed


def _sample_index(samples: pd.DataFrame) -> np.ndarray:
    return samples.groupby(KEYS, sort=False).cumcount().to_numpy()


def _nearest_samples(samples: pd.DataFrame, picks: pd.DataFrame) -> np.ndarray:
    """Row positions of the samples nearest each pick's grasp and place, for its agent."""
    t = samples["t"].to_numpy()
    tracks = samples.groupby(KEYS, sort=False).indices
    keep = []
    for key, events in picks.groupby(KEYS, sort=False):
        rows = tracks[key]
        when = np.concatenate([events["t_grasp"].to_numpy(), events["t_place"].to_numpy()])
        keep.append(rows[np.abs(t[rows][None, :] - when[:, None]).argmin(axis=1)])
    return np.concatenate(keep) if keep else np.zeros(0, dtype=int)


def downsample(samples: pd.DataFrame, picks: pd.DataFrame, factor: int) -> pd.DataFrame:
    """Every factor-th sample of each track and the samples at pick events, in order."""
    if factor < 1:
        raise ValueError(f"downsampling factor must be a positive integer, got {factor}")
    samples = samples.reset_index(drop=True)
    keep = np.zeros(len(samples), dtype=bool)
    keep[_sample_index(samples) % factor == 0] = True
    keep[_nearest_samples(samples, picks)] = True
    return samples[keep].reset_index(drop=True)


def next_block_labels(samples: pd.DataFrame, picks: pd.DataFrame) -> np.ndarray:
    """The block each sample's agent grasps next: the first pick with t_grasp >= t."""
    labels = np.full(len(samples), NO_BLOCK, dtype=np.int64)
    t = samples["t"].to_numpy()
    events = {k: g.sort_values("t_grasp") for k, g in picks.groupby(KEYS, sort=False)}
    for key, rows in samples.groupby(KEYS, sort=False).indices.items():
        if key in events:
            grasp = events[key]["t_grasp"].to_numpy()
            blocks = np.append(events[key]["block_id"].to_numpy(), NO_BLOCK)
            labels[rows] = blocks[np.searchsorted(grasp, t[rows], "left")]
    return labels


# What the fitting-input step writes per experiment (results/motion/<experiment>/), so that
# Chapter 4 reads these and never the 100 Hz logs: the labelled samples, the trials' blocks
# and picks, and for the dyads their trials' interaction (`dyads.dyad_trial_interaction`).
FIT_INPUT_FILES = {
    "samples": "fit_input.parquet",
    "blocks": "blocks.parquet",
    "picks": "picks.parquet",
}
INTERACTION_FILE = "dyad_interaction.parquet"


def fit_input_paths(directory: Path | str, interaction: bool = False) -> dict[str, Path]:
    """The fitting input's files in `directory`, the dyads' interaction with them if asked."""
    files = FIT_INPUT_FILES | ({"interaction": INTERACTION_FILE} if interaction else {})
    return {name: Path(directory) / file for name, file in files.items()}


def read_fit_input(directory: Path | str, interaction: bool = False) -> dict[str, pd.DataFrame]:
    """The fitting input's tables (see FIT_INPUT_FILES), as the fitting-input step wrote them."""
    return {
        name: pq.read_table(path).to_pandas()
        for name, path in fit_input_paths(directory, interaction).items()
    }


def fit_input(samples: pd.DataFrame, picks: pd.DataFrame, factor: int) -> pd.DataFrame:
    """The fitting input: the downsampled samples (Section 4.1, 1 in `factor`) labelled
    with each sample's next block (column next_block)."""
    thinned = downsample(samples, picks, factor)
    thinned["next_block"] = next_block_labels(thinned, picks)
    return thinned


def wrist_speed(t: np.ndarray, xy: np.ndarray) -> np.ndarray:
    """Planar wrist speed (m/s) by a central difference over +-SPEED_LAG_S; NaN in dropouts."""
    rate = 1.0 / np.median(np.diff(t))
    lag = max(int(round(SPEED_LAG_S * rate)), 1)
    speed = np.full(len(t), np.nan)
    step = np.hypot(*(xy[2 * lag :] - xy[: -2 * lag]).T)
    speed[lag:-lag] = step / (t[2 * lag :] - t[: -2 * lag])
    return speed


def _policy_blocks(condition: str, on_table: list[int]) -> list[int]:
    if condition in COLOUR_RULE_CONDITIONS:
        return current_colour_blocks(on_table, on_table)
    return on_table


def pick_decisions(
    samples: pd.DataFrame, blocks: pd.DataFrame, picks: pd.DataFrame
) -> pd.DataFrame:
    """One row per pick: reach onset and duration, the hand at onset, the policy's verdict.

    The onset is the last sample before the reach's peak speed at which the wrist was at
    rest. `choices` counts the blocks the instructed policy allowed then (the current colour
    under a colour rule), `nearest` says the pick took the allowed block nearest the hand,
    `colour_kept` that it took the current colour.
    """
    condition_of = samples.groupby("group", sort=False)["condition"].first()
    layout = {k: g.set_index("block_id")[["x", "y"]] for k, g in blocks.groupby(["group", "trial"])}
    tracks = {k: g for k, g in samples.groupby(KEYS, sort=False)}
    rows = []
    for (group, trial), trial_picks in picks.groupby(["group", "trial"], sort=False):
        trial_picks = trial_picks.sort_values("t_grasp")
        xy_blocks = layout[(group, trial)]
        for agent, own in trial_picks.groupby("agent", sort=False):
            track = tracks[(group, trial, agent)]
            t = track["t"].to_numpy()
            xy = track[["wrist_x", "wrist_y"]].to_numpy()
            speed = wrist_speed(t, xy)
            start = 0.0
            for pick in own.itertuples():
                window = (t > start) & (t <= pick.t_grasp) & np.isfinite(speed)
                onset = start
                if window.any():
                    peak = int(np.argmax(np.where(window, speed, -1.0)))
                    rest = np.flatnonzero(window[:peak] & (speed[:peak] < ONSET_SPEED_M_S))
                    onset = t[rest[-1]] if rest.size else start
                tracked = np.flatnonzero((t <= onset) & np.isfinite(xy).all(axis=1))
                hand = xy[tracked[-1]] if tracked.size else xy[np.isfinite(xy).all(axis=1)][0]
                on_table = sorted(
                    set(xy_blocks.index)
                    - set(trial_picks.loc[trial_picks["t_grasp"] < onset, "block_id"])
                )
                allowed = _policy_blocks(condition_of[group], on_table)
                distance = np.hypot(*(xy_blocks.loc[allowed].to_numpy() - hand).T)
                rows.append(
                    {
                        "group": group,
                        "trial": trial,
                        "agent": agent,
                        "condition": condition_of[group],
                        "block_id": pick.block_id,
                        "onset": onset,
                        "reach_s": pick.t_grasp - onset,
                        "hand_x": hand[0],
                        "hand_y": hand[1],
                        "choices": len(allowed),
                        "nearest": allowed[int(np.argmin(distance))] == pick.block_id,
                        "colour_kept": pick.block_id in allowed,
                    }
                )
                start = pick.t_place
    return pd.DataFrame(rows)
