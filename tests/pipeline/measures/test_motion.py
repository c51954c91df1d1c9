"""Derivations from motion logs on hand-made scenes whose answers are known."""

import numpy as np
import pandas as pd

from pipeline.measures.dyads import dyad_trial_interaction
from pipeline.measures.motion import NO_BLOCK, downsample, next_block_labels, pick_decisions
from pipeline.task_geometry import COLOUR_OF_BLOCK


def track(agent, t, xy, group="D01", condition="distance"):
    return pd.DataFrame(
        {
            "experiment": "dyadic",
            "condition": condition,
            "group": group,
            "trial": "H",
            "agent": agent,
            "t": t,
            "wrist_x": xy[:, 0],
            "wrist_y": xy[:, 1],
            "wrist_z": 0.03,
        }
    )


def blocks_at(xy):
    return pd.DataFrame(
        {
            "group": "D01",
            "trial": "H",
            "block_id": range(1, 8),
            "colour": [COLOUR_OF_BLOCK[b] for b in range(1, 8)],
            "x": xy[:, 0],
            "y": xy[:, 1],
        }
    )


def picks_of(rows):
    return pd.DataFrame(
        rows, columns=["group", "trial", "agent", "block_id", "t_grasp", "t_place", "segment"]
    )


def test_labels_name_the_next_grasp_then_none():
    t = np.round(np.arange(11) * 0.1, 10)
    samples = track("p1", t, np.zeros((11, 2)))
    picks = picks_of([("D01", "H", "p1", 5, 0.3, 0.5, "b"), ("D01", "H", "p1", 2, 0.7, 0.9, "c")])
    labels = next_block_labels(samples, picks)
    assert labels.tolist() == [5, 5, 5, 5, 2, 2, 2, 2, NO_BLOCK, NO_BLOCK, NO_BLOCK]


def test_labels_are_per_agent():
    t = np.arange(5) * 0.1
    samples = pd.concat([track("p1", t, np.zeros((5, 2))), track("p2", t, np.zeros((5, 2)))])
    picks = picks_of([("D01", "H", "p2", 4, 0.25, 0.35, "b")])
    labels = next_block_labels(samples.reset_index(drop=True), picks)
    assert labels.tolist() == [0] * 5 + [4, 4, 4, 0, 0]


def test_downsampling_keeps_every_nth_sample_and_each_pick_event():
    t = np.arange(100) * 0.01
    samples = track("p1", t, np.zeros((100, 2)))
    picks = picks_of([("D01", "H", "p1", 1, 0.233, 0.418, "b")])
    thinned = downsample(samples, picks, 15)
    expected = sorted(set(range(0, 100, 15)) | {23, 42})
    assert np.allclose(thinned["t"], t[expected])
    assert len(downsample(samples, picks, 1)) == 100


def test_a_reach_to_the_nearest_block_is_recognised_from_the_wrist():
    blocks = np.array(
        [[-0.2, 0.0], [-0.1, 0.0], [0.0, 0.0], [0.1, 0.0], [0.2, 0.0], [0.3, 0.0], [-0.3, 0.0]]
    )
    t = np.arange(0, 2.0, 0.01)
    start, goal = np.array([0.12, -0.3]), blocks[3]  # block 4 is nearest the resting hand
    s = np.clip((t - 0.5) / 0.6, 0, 1)
    s = s**3 * (10 - 15 * s + 6 * s**2)
    xy = start + s[:, None] * (goal - start)
    picks = picks_of([("D01", "H", "p1", 4, 1.1, 1.8, "b")])
    decision = pick_decisions(track("p1", t, xy), blocks_at(blocks), picks).iloc[0]
    assert decision["nearest"] and decision["choices"] == 7
    assert 0.45 < decision["onset"] < 0.6 and abs(decision["reach_s"] - 0.55) < 0.06


def test_both_wrists_heading_for_one_block_is_a_conflict():
    blocks = np.array(
        [[0.0, 0.0], [0.3, 0.0], [-0.3, 0.0], [0.2, 0.1], [0.4, 0.1], [-0.4, 0.1], [0.5, 0.2]]
    )
    t = np.arange(0, 1.5, 0.01)
    s = np.clip((t - 0.2) / 0.8, 0, 1)
    s = s**3 * (10 - 15 * s + 6 * s**2)

    def reach(start, goal):
        return np.asarray(start) + s[:, None] * (np.asarray(goal) - np.asarray(start))

    picks = picks_of([("D01", "H", "p1", 1, 1.0, 1.4, "b")])
    same = pd.concat(
        [
            track("p1", t, reach([0.0, -0.3], blocks[0])),
            track("p2", t, reach([0.0, 0.3], blocks[0])),
        ]
    ).reset_index(drop=True)
    apart = pd.concat(
        [
            track("p1", t, reach([0.0, -0.3], blocks[0])),
            track("p2", t, reach([0.3, 0.3], blocks[1])),
        ]
    ).reset_index(drop=True)
    conflict = dyad_trial_interaction(same, blocks_at(blocks), picks).iloc[0]
    assert conflict["conflicts"] == 1 and conflict["both_moving"] > 0.9
    assert dyad_trial_interaction(apart, blocks_at(blocks), picks).iloc[0]["conflicts"] == 0
