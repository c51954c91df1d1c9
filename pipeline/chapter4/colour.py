"""The Colour policy scored alone (Section 4.5.2; Tables 4.1 and 4.5's Colour column).

The Colour field selects a colour, not a block: the colour demonstrated earliest among those
still on the table (`dnf_core.colour_policy`). Alone it predicts "a block of that colour",
so a sample is scored right when the block grasped next has the selected colour, and, after
the last grasp, when no colour is selected. Its parameters are fixed (the thesis took them
from its reference [100]), so it has one result, not seeded replicates.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np

from dnf_core.colour_policy import ColourFieldSettings, demonstrate, select_colours
from dnf_core.policies import NO_BLOCK, Scenes
from dnf_core.readout import NO_DECISION
from pipeline.chapter4.fit import most_frequent_block, nearest_block
from pipeline.chapter4.result import FitResult
from pipeline.chapter4.run import Chapter4Settings, prepare, replay_frame
from pipeline.chapter4.scenes import COLOUR_INDEX
from pipeline.task_geometry import COLOUR_ORDER


def colour_predictions(scenes: Scenes, settings: ColourFieldSettings) -> np.ndarray:
    """Per trial and sample, the block the Colour policy alone is scored with: the label
    when the selected colour is the next block's, else the first block on the table of the
    selected colour; NO_BLOCK where no colour is selected. (T, S)."""
    n_colours = len(COLOUR_ORDER)
    on_table = np.stack(
        [scenes.present[..., COLOUR_INDEX == c].any(axis=-1) for c in range(n_colours)], -1
    )
    selected = select_colours(demonstrate(list(range(n_colours)), n_colours, settings), on_table)
    of_label = np.where(
        scenes.labels > NO_BLOCK, COLOUR_INDEX[np.maximum(scenes.labels - 1, 0)], -9
    )
    first_of_selected = (
        np.argmax(scenes.present & (COLOUR_INDEX[None, None, :] == selected[..., None]), axis=-1)
        + 1
    )
    chosen = np.where(of_label == selected, scenes.labels, first_of_selected)
    return np.where(selected == NO_DECISION, NO_BLOCK, chosen).astype(np.int8)


def score_colour_policy(settings: Chapter4Settings, fit_input: Path):
    """The Colour policy on the individual Colour condition, scored on the run's split."""
    job = prepare(settings, fit_input, "colour", False, False)
    field = ColourFieldSettings()
    predictions = colour_predictions(job.scenes, field)
    train = job.scenes.subset(job.rows("train"))
    right = ((predictions == job.scenes.labels) & job.scenes.valid)[job.rows("train")]
    result = FitResult(
        model="colour",
        replicate=1,
        seed=settings.seed,
        profile="fixed",
        optimiser={},
        generations=0,
        evaluations=0,
        train_error=float(1 - right.sum() / train.valid.sum()),
        parameters={k: float(v) for k, v in dataclasses.asdict(field).items()},
        split=job.split,
    )
    frequent = np.full_like(predictions, most_frequent_block(train))
    result.accuracy = {
        "model": job.score(predictions),
        "nearest_block": job.score(nearest_block(job.scenes)),
        "most_frequent_block": job.score(frequent),
    }
    return result, replay_frame(predictions, job)
