"""The conflicts on the dyadic replays and Fig 4.5's moment, on hand-made rows."""

import numpy as np
import pandas as pd
import pytest

from dnf_core.policies import UNDECIDED, Scenes
from pipeline.chapter4 import conflicts
from pipeline.chapter4.moments import conflict_moment


def test_a_conflict_is_both_models_on_the_same_block_and_an_episode_a_run_of_them():
    own = np.array([[1, 1, 2, 2, 0, 3, 3, UNDECIDED, 3]])
    partner = np.array([[1, 1, 1, 2, 0, 3, 4, UNDECIDED, 3]])
    valid = np.ones_like(own, dtype=bool)
    flags = conflicts.conflict_samples(own, partner, valid)
    # "no block" and undecided are never a conflict
    assert flags[0].tolist() == [True, True, False, True, False, True, False, False, True]
    assert conflicts.episodes(flags).tolist() == [4]
    assert conflicts.episodes(flags & (np.arange(9) < 4)).tolist() == [2]


def test_a_trial_is_counted_once_on_its_first_agents_row():
    own = np.array([[1, 1, 0], [2, 2, 2], [3, 0, 0]])
    partner = np.array([[1, 1, 0], [2, 0, 2], [0, 0, 0]])
    valid = np.ones_like(own, dtype=bool)
    index = pd.DataFrame(
        {"group": ["d1", "d1", "d2"], "trial": ["H", "H", "H"], "agent": ["p2", "p1", "p1"]}
    )
    trials = conflicts.per_trial(own, partner, valid, index).set_index("group")
    assert trials.loc["d1", "episodes"] == 2  # p1's row (the second): samples 0-1 and 2
    assert trials.loc["d2", "episodes"] == 0
    logged = pd.DataFrame({"group": ["d1", "d2"], "trial": ["H", "H"], "conflicts": [1, 3]})
    summary = conflicts.summary(trials.reset_index(), logged, {"d1": "train", "d2": "test"})
    assert summary["all"]["per_trial"] == pytest.approx(1.0)
    assert summary["all"]["logged_per_trial"] == pytest.approx(2.0)
    assert summary["test"]["per_trial"] == 0.0 and summary["train"]["logged_per_trial"] == 1
    assert summary["all"]["sample_share"] == pytest.approx(2 / 6)


def _dyad(own_path, partner_path, own_label, partner_label) -> Scenes:
    blocks = np.array([[[10.0, 5], [10, 15], [10, 25]]])
    samples = len(own_path)
    return Scenes(
        (20, 30),
        blocks,
        np.ones((1, samples, 3), bool),
        np.asarray(own_path, float)[None],
        np.ones((1, samples), bool),
        np.full((1, samples), own_label),
        np.asarray(partner_path, float)[None],
        np.full((1, samples), partner_label),
    )


def _line(start, goal, samples):
    return np.linspace(start, goal, samples)


def test_fig_4_5_is_the_moment_both_approach_one_block_and_one_of_them_takes_it():
    # both move towards block 3; the partner grasps it next, the agent then goes for block 2
    scenes = _dyad(_line((18, 28), (12, 25), 10), _line((0, 29), (9, 25.5), 10), 2, 3)
    index = pd.DataFrame({"group": ["d1"], "trial": ["H"], "agent": ["p1"]})
    row, sample, block, taker = conflict_moment(scenes, index, {"d1": "test"})
    assert (row, block, taker) == (0, 3, "partner")
    assert sample == 8  # the last sample both still head for it: nearest it together
    # a training dyad is never shown, and without a joint approach there is no moment
    assert conflict_moment(scenes, index, {"d1": "train"}) is None
    apart = _dyad(_line((18, 2), (12, 5), 10), _line((0, 29), (9, 25.5), 10), 1, 3)
    assert conflict_moment(apart, index, {"d1": "test"}) is None


def test_fig_4_5_without_a_moment_is_drawn_as_not_available():
    """A cohort whose test dyads never approach one block together (a small or a real one)
    gets a figure that says so, not a failed run."""
    from types import SimpleNamespace

    import matplotlib.pyplot as plt

    from pipeline.exhibits.chapter4.figures import _figure_4_5

    scenes = _dyad(_line((18, 28), (12, 25), 10), _line((0, 29), (9, 25.5), 10), 2, 3)
    index = pd.DataFrame({"group": ["d1"], "trial": ["H"], "agent": ["p1"]})
    job = SimpleNamespace(
        scenes=scenes, index=SimpleNamespace(frame=index), split={"d1": "train"},
        settings=SimpleNamespace(substeps=1),
    )  # fmt: skip
    fig, detail = _figure_4_5(job, negotiation=None)
    assert detail.startswith("n/a: no test dyad approaches one block together")
    assert [t.get_text() for ax in fig.axes for t in ax.texts] == [detail[:-1]]
    plt.close(fig)
