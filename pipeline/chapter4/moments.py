"""The moments of a recorded trial the Chapter 4 figures show (Figs 4.3-4.5).

Fig 4.3 is a participant approaching the first block, Fig 4.4 the second after placing
the first, both from the first test participant of the split. Fig 4.5 is the thesis's
moment: two partners approaching the same block, the faster one taking it
(`conflict_moment`), from the first test dyad (by name) that has one. Every figure shows
held-out data.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from dnf_core.policies import Scenes
from pipeline.measures.dyads import HEADING_DEG


def approach_samples(labels: np.ndarray, valid: np.ndarray, lead: int = 2) -> list[int]:
    """Samples `lead` before each change of the next-block label (a grasp), in order."""
    n = int(valid.sum())
    changes = np.flatnonzero(labels[1:n] != labels[: n - 1]) + 1
    return [max(int(c) - lead, 0) for c in changes]


def first_test_rows(index_frame: pd.DataFrame, split: dict[str, str]) -> pd.DataFrame:
    """The rows (with their row number) of the first test group, by name."""
    frame = index_frame.assign(row=np.arange(len(index_frame)))
    test = sorted(g for g, part in split.items() if part == "test")
    return frame[frame["group"] == test[0]]


def individual_moments(scenes: Scenes, rows: pd.DataFrame) -> tuple[int, int, int]:
    """(row, first approach sample, second approach sample) of a participant's first trial."""
    row = int(rows["row"].iloc[0])
    first, second = approach_samples(scenes.labels[row], scenes.valid[row])[:2]
    return row, first, second


MOVING_CELLS = 0.5  # how far a wrist must move over two samples to be approaching


def conflict_moment(scenes: Scenes, index_frame: pd.DataFrame, split: dict[str, str]):
    """Fig 4.5's moment, by a stated rule: in the test dyads' trials (first agent's rows), a
    sample at which both wrists head for the same block on the table (over the last two
    samples each moved at least MOVING_CELLS, within HEADING_DEG of the direction to it: the
    logs' conflict rule, `pipeline.measures.dyads`) and that block is the one exactly one of
    them grasps next (the faster, who takes it); of those, the one where the two wrists are
    nearest the block together (smallest summed distance). The first test dyad by name with
    such a sample is taken. Returns (row, sample, block, taker) with taker "own" (the row's
    agent) or "partner"; None when no test dyad has such a moment."""
    frame = index_frame.assign(row=np.arange(len(index_frame)))
    first = frame.sort_values(["group", "trial", "agent"]).drop_duplicates(["group", "trial"])
    tests = first[first["group"].map(split) == "test"]
    for _, rows in tests.groupby("group", sort=True):
        best = None
        for row in rows["row"]:
            found = _approaches(scenes, int(row))
            if found is not None and (best is None or found[0] < best[0]):
                best = (found[0], int(row), *found[1:])
        if best is not None:
            return best[1:]
    return None


def _heading(wrist: np.ndarray, blocks: np.ndarray) -> np.ndarray:
    """(S, K) whether the wrist (S, 2) heads for each block (K, 2) over the last two samples."""
    moved = wrist - np.concatenate([wrist[:1], wrist[:1], wrist[:-2]])
    to_block = blocks[None] - wrist[:, None]
    cosine = (moved[:, None] * to_block).sum(-1) / (
        np.linalg.norm(moved, axis=-1)[:, None] * np.linalg.norm(to_block, axis=-1) + 1e-12
    )
    fast = np.linalg.norm(moved, axis=-1)[:, None] >= MOVING_CELLS
    return fast & (cosine > np.cos(np.radians(HEADING_DEG)))


def _approaches(scenes: Scenes, row: int):
    """(summed distance, sample, block, taker) of the row's best joint approach, or None."""
    n = int(scenes.valid[row].sum())
    own = np.linalg.norm(scenes.wrist[row, :n, None] - scenes.blocks[row, None], axis=-1)
    partner = np.linalg.norm(
        scenes.partner_wrist[row, :n, None] - scenes.blocks[row, None], axis=-1
    )
    block = np.arange(scenes.blocks.shape[1])[None, :] + 1
    own_takes = scenes.labels[row, :n, None] == block
    partner_takes = scenes.partner_labels[row, :n, None] == block
    blocks = scenes.blocks[row]
    heading = _heading(scenes.wrist[row, :n], blocks) & _heading(
        scenes.partner_wrist[row, :n], blocks
    )
    candidate = heading & scenes.present[row, :n] & (own_takes ^ partner_takes)
    if not candidate.any():
        return None
    summed = np.where(candidate, own + partner, np.inf)
    sample, k = np.unravel_index(np.argmin(summed), summed.shape)
    taker = "own" if own_takes[sample, k] else "partner"
    return float(summed[sample, k]), int(sample), int(k) + 1, taker
