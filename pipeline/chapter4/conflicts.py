"""Conflicts on the dyadic replays (Section 4.5.4: the layer exists "to prevent any conflicts
like picking up the same object").

- A predicted conflict: a sample at which both agents' models predict the same block, the
  agent's own field and its simulation of the partner (which, with the same model for both,
  is the partner's own). An episode is a run of consecutive such samples of one trial; each
  trial is counted once, on its first agent's row.
- The logs' conflicts: both wrists heading for the same block on the table
  (`pipeline.measures.dyads.dyad_trial_interaction`), counted in episodes per trial.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from dnf_core.policies import NO_BLOCK


def conflict_samples(own: np.ndarray, partner: np.ndarray, valid: np.ndarray) -> np.ndarray:
    """(..., T, S) True where both predict the same block (a block, not "no block" or
    undecided) at a valid sample."""
    return (own == partner) & (own > NO_BLOCK) & valid


def episodes(flags: np.ndarray) -> np.ndarray:
    """Runs of True along the last axis, counted per row: (..., S) -> (...)."""
    flags = flags.astype(np.int8)
    starts = np.diff(flags, axis=-1, prepend=0) == 1
    return starts.sum(axis=-1)


def per_trial(
    own: np.ndarray, partner: np.ndarray, valid: np.ndarray, index: pd.DataFrame
) -> pd.DataFrame:
    """Predicted conflict episodes and samples per trial (group, trial), counted on the
    trial's first agent's row. own, partner, valid (T, S); index rows group, trial, agent."""
    flags = conflict_samples(own, partner, valid)
    frame = index.assign(
        episodes=episodes(flags), samples=flags.sum(axis=1), valid=valid.sum(axis=1)
    )
    first = frame.sort_values(["group", "trial", "agent"]).drop_duplicates(["group", "trial"])
    return first[["group", "trial", "episodes", "samples", "valid"]].reset_index(drop=True)


def summary(trials: pd.DataFrame, logged: pd.DataFrame, split: dict[str, str]) -> dict:
    """Per set (train, test, all): predicted conflict episodes per trial, the share of
    samples in a predicted conflict, and the logs' conflict episodes per trial on the same
    trials."""
    merged = trials.merge(logged[["group", "trial", "conflicts"]], on=["group", "trial"])
    out = {}
    for part in ("train", "test", "all"):
        rows = merged if part == "all" else merged[merged["group"].map(split) == part]
        out[part] = {
            "per_trial": float(rows["episodes"].mean()),
            "sample_share": float(rows["samples"].sum() / max(rows["valid"].sum(), 1)),
            "logged_per_trial": float(rows["conflicts"].mean()),
            "trials": int(len(rows)),
        }
    return out
