"""From the fitting input (the downsampled motion logs) to the arrays the DNF core replays
(Sections 4.5-4.7).

The table frame (metres) is mapped onto a grid of cells over the table top; each trial
becomes one row of a `dnf_core.policies.Scenes` batch, padded to the longest trial:
block cells, which blocks are on the table (for the integrator: on the colour shortlist)
at each sample, the wrist cell, and the label (the block the agent grasps next).
Tracking dropouts are bridged by holding the last tracked wrist position.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from dnf_core.colour_policy import demonstrate, select_colours
from dnf_core.policies import Scenes
from pipeline.measures.motion import read_fit_input
from pipeline.task_geometry import BLOCK_IDS, COLOUR_OF_BLOCK, COLOUR_ORDER, Grid

COLOUR_INDEX = np.array([COLOUR_ORDER.index(COLOUR_OF_BLOCK[b]) for b in BLOCK_IDS])


def colour_shortlist(on_table: np.ndarray) -> np.ndarray:
    """The policy integrator's shortlist (Section 4.5.3): the blocks on the table of the
    colour the Colour policy's field selects (dnf_core.colour_policy), its memory trace
    demonstrated the task's colour order. on_table (T, S, K) -> (T, S, K)."""
    colours = np.stack(
        [on_table[..., COLOUR_INDEX == c].any(axis=-1) for c in range(len(COLOUR_ORDER))], axis=-1
    )
    trace = demonstrate(list(range(len(COLOUR_ORDER))), len(COLOUR_ORDER))
    selected = select_colours(trace, colours)
    return on_table & (COLOUR_INDEX[None, None, :] == selected[..., None])


@dataclass(frozen=True)
class TrialIndex:
    """Which group, trial and agent each row of a Scenes batch is."""

    frame: pd.DataFrame  # columns group, trial, agent


def build_scenes(
    samples: pd.DataFrame,
    blocks: pd.DataFrame,
    picks: pd.DataFrame,
    grid: Grid,
    shortlist: bool = False,
    with_partner: bool = False,
) -> tuple[Scenes, TrialIndex]:
    """One Scenes row per (group, trial, agent) of labelled samples (column next_block);
    with_partner adds the other agent's wrist and next block at the same times (dyads,
    negotiation layer)."""
    keys = samples.groupby(["group", "trial", "agent"], sort=False).indices
    n_samples = max(len(v) for v in keys.values())
    n_trials, n_blocks = len(keys), len(BLOCK_IDS)
    block_cells = np.zeros((n_trials, n_blocks, 2))
    present = np.zeros((n_trials, n_samples, n_blocks), dtype=bool)
    wrist = np.zeros((n_trials, n_samples, 2))
    partner = np.zeros((n_trials, n_samples, 2)) if with_partner else None
    partner_labels = np.zeros((n_trials, n_samples), dtype=np.int64) if with_partner else None
    valid = np.zeros((n_trials, n_samples), dtype=bool)
    labels = np.zeros((n_trials, n_samples), dtype=np.int64)
    layout = {k: g.set_index("block_id") for k, g in blocks.groupby(["group", "trial"])}
    grasped = picks.set_index(["group", "trial", "block_id"])["t_grasp"]
    t_all = samples["t"].to_numpy()
    xy_all = samples[["wrist_x", "wrist_y"]].to_numpy()
    label_all = samples["next_block"].to_numpy()
    index = []
    for row, ((group, trial, agent), rows) in enumerate(keys.items()):
        lay = layout[(group, trial)].loc[list(BLOCK_IDS)]
        block_cells[row] = grid.cells(lay["x"].to_numpy(), lay["y"].to_numpy())
        t_grasp = np.array([grasped.get((group, trial, b), np.inf) for b in BLOCK_IDS])
        xy = pd.DataFrame(xy_all[rows]).ffill().bfill().fillna(0.0).to_numpy()
        m = len(rows)
        on_table = t_all[rows][:, None] < t_grasp[None, :]
        present[row, :m] = on_table
        wrist[row, :m] = grid.cells(xy[:, 0], xy[:, 1])
        if with_partner:
            other = keys[(group, trial, "p2" if agent == "p1" else "p1")]
            theirs = pd.DataFrame(xy_all[other]).ffill().bfill().fillna(0.0).to_numpy()
            at = [np.interp(t_all[rows], t_all[other], theirs[:, k]) for k in (0, 1)]
            partner[row, :m] = grid.cells(at[0], at[1])
            # the partner's next block at each of the agent's samples: its label at the
            # partner's last sample at or before that time
            last = np.clip(np.searchsorted(t_all[other], t_all[rows], "right") - 1, 0, None)
            partner_labels[row, :m] = label_all[other][last]
        valid[row, :m] = True
        labels[row, :m] = label_all[rows]
        index.append((group, trial, agent))
    if shortlist:
        present = colour_shortlist(present)
    scenes = Scenes(grid.shape, block_cells, present, wrist, valid, labels, partner, partner_labels)
    return scenes, TrialIndex(pd.DataFrame(index, columns=["group", "trial", "agent"]))


def load_scenes(
    fit_input: Path,
    condition: str,
    grid: Grid,
    shortlist: bool = False,
    with_partner: bool = False,
) -> tuple[Scenes, TrialIndex]:
    """The scenes of one condition from an experiment's fitting input (its directory,
    `pipeline.measures.motion.FIT_INPUT_FILES`)."""
    tables = read_fit_input(fit_input)
    samples = tables["samples"]
    samples = samples[samples["condition"] == condition]
    return build_scenes(
        samples,
        tables["blocks"],
        tables["picks"],
        grid,
        shortlist=shortlist,
        with_partner=with_partner,
    )
