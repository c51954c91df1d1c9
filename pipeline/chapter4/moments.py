"""The moments of a recorded trial the Chapter 4 figures show (Figs 4.3-4.5).

Fig 4.3 is a participant approaching the first block, Fig 4.4 the second after placing
the first, Fig 4.5 two partners approaching blocks at the same time; each is taken from
the first test participant (dyad) of the split, so the figures show held-out data.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from dnf_core.policies import Scenes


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


def joint_moment(scenes: Scenes, rows: pd.DataFrame) -> tuple[pd.DataFrame, int]:
    """The two agents' rows of the dyad's first trial, and the sample (before either
    agent's second grasp) at which both wrists move fastest together."""
    rows = rows[rows["trial"] == rows["trial"].iloc[0]].sort_values("agent")
    n = min(approach_samples(scenes.labels[r], scenes.valid[r], lead=0)[1] for r in rows["row"])
    speeds = np.linalg.norm(np.diff(scenes.wrist[rows["row"], :n], axis=1), axis=-1)
    return rows, int(speeds.min(axis=0).argmax()) + 1
