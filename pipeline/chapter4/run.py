"""One Chapter 4 fit from start to result: scenes, split, optimiser, scores.

The policy fit step calls `fit_individual` (a policy model, Table 4.1); the layer's step
calls `pipeline.chapter4.layer_fit` (the layer on top of an individual model, Table 4.3),
which builds on this module. Each returns a `FitResult` and the per-sample predictions.
Replicate k of a fit is the same fit with the k-th seed spawned for it
(`optimise.fit_seed`); the split is the run's, so replicates differ by the optimiser's
draws only.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from dnf_core.policies import PARAMETERS, Scenes, replay, replay_error
from pipeline.chapter4.fit import (
    accuracy_summary,
    as_params,
    box,
    most_frequent_block,
    nearest_block,
    split_groups,
)
from pipeline.chapter4.optimise import Optimum, fit_seed, minimise
from pipeline.chapter4.result import FitResult
from pipeline.chapter4.scenes import TrialIndex, load_scenes
from pipeline.motion_study import INDIVIDUAL_MODELS
from pipeline.task_geometry import Grid

BUCKETS = 4  # trials replayed in groups of similar length


@dataclass(frozen=True)
class Chapter4Settings:
    """The config values a fit uses (config `chapter4`, its chosen profile resolved).

    bounds: the search box per kind of fit ({"policy": {name: [low, high]}, "layer": ...});
    start: this fit's pinned starting parameters, with their provenance (None: the search
    box's centre or the optimiser's own start)."""

    seed: int
    profile: str
    optimiser: Mapping
    grid_cell_m: float
    train_share: float
    substeps: int
    bounds: Mapping
    negotiation_training: Mapping | None = None
    start: Mapping | None = None


@dataclass
class FitJob:
    """The scenes of one condition, their rows and the run's split of its groups."""

    settings: Chapter4Settings
    scenes: Scenes
    index: TrialIndex
    split: dict[str, str]

    def rows(self, part: str) -> np.ndarray:
        return np.flatnonzero(self.index.frame["group"].map(self.split) == part)

    def score(self, predictions: np.ndarray, scenes: Scenes | None = None) -> dict:
        return accuracy_summary(predictions, scenes or self.scenes, self.index, self.split)


def prepare(
    settings: Chapter4Settings,
    fit_input: Path,
    condition: str,
    shortlist: bool,
    partner: bool,
) -> FitJob:
    """Scenes of one condition (the colour shortlist for the integrator, the partner for
    dyads) and the seeded 2/3 split of its groups."""
    scenes, index = load_scenes(
        fit_input, condition, Grid(settings.grid_cell_m), shortlist, partner
    )
    groups = index.frame["group"].unique().tolist()
    return FitJob(
        settings, scenes, index, split_groups(groups, settings.seed, settings.train_share)
    )


def optimise(
    job: FitJob,
    fit_id: str,
    replicate: int,
    objective,
    bounds: Mapping,
    names: tuple[str, ...],
    checkpoint: Path,
    workers: int,
    natural_start: Mapping | None = None,
) -> tuple[Optimum, int]:
    """Minimise from the pinned start if there is one, else from natural_start (a layer's:
    its individual models) or the optimiser's own (the box's centre, a random population)."""
    settings = job.settings
    seed = fit_seed(settings.seed, fit_id, replicate)
    start = settings.start or (None if natural_start is None else {"parameters": natural_start})
    optimum = minimise(
        objective,
        box(bounds, names),
        settings.optimiser,
        seed=seed,
        name=f"{fit_id} r{replicate}",
        checkpoint=checkpoint,
        identity={"fit": fit_id, "samples": int(job.scenes.valid.sum()), "seed": seed},
        start=None if start is None else [start["parameters"][p] for p in names],
        workers=workers,
    )
    return optimum, seed


def start_record(job: FitJob, objective, names) -> dict | None:
    """A pinned start with its error replayed on this fit's training data beside the error
    it was recorded with: equal on the cohort it was fitted to, a check that it is that fit."""
    start = job.settings.start
    if start is None:
        return None
    vector = np.array([[start["parameters"][p] for p in names]])
    return {**start, "replayed_train_error": float(objective(vector)[0])}


def fit_result(
    fit_id: str, replicate: int, seed: int, job: FitJob, optimum: Optimum, names, bounds
) -> FitResult:
    return FitResult(
        model=fit_id,
        replicate=replicate,
        seed=seed,
        profile=job.settings.profile,
        optimiser=dict(job.settings.optimiser),
        generations=optimum.generations,
        evaluations=optimum.evaluations,
        train_error=optimum.score,
        parameters=dict(zip(names, map(float, optimum.best), strict=True)),
        split=job.split,
        bounds={k: [float(v) for v in bounds[k]] for k in names},
        trace=optimum.trace,
        restarts=optimum.runs or None,
    )


def fit_individual(
    settings: Chapter4Settings,
    model: str,
    replicate: int,
    fit_input: Path,
    checkpoint: Path,
    workers: int,
) -> tuple[FitResult, pd.DataFrame]:
    """An individual policy model (Table 4.1) fitted to its condition; for the Distance
    model also its score on the uninstructed condition (Section 4.8)."""
    condition = INDIVIDUAL_MODELS[model]
    job = prepare(settings, fit_input, condition, model == "colour_distance", False)
    train = job.scenes.subset(job.rows("train"))
    bounds = settings.bounds["policy"]

    def objective(genes: np.ndarray) -> np.ndarray:
        return replay_error(as_params(genes), train, BUCKETS, substeps=settings.substeps)

    optimum, seed = optimise(
        job, model, replicate, objective, bounds, PARAMETERS, checkpoint, workers
    )
    result = fit_result(model, replicate, seed, job, optimum, PARAMETERS, bounds)
    result.start = start_record(job, objective, PARAMETERS)
    predictions = replay(result.parameter_arrays(), job.scenes, settings.substeps)[0]
    frequent = np.full_like(predictions, most_frequent_block(train))
    result.accuracy = {
        "model": job.score(predictions),
        "nearest_block": job.score(nearest_block(job.scenes)),
        "most_frequent_block": job.score(frequent),
    }
    if model == "distance":
        other = prepare(settings, fit_input, "uninstructed", False, False)
        scored = replay(result.parameter_arrays(), other.scenes, settings.substeps)[0]
        result.uninstructed = other.score(scored)["all"]
    return result, replay_frame(predictions, job)


def replay_frame(predictions: np.ndarray, job: FitJob) -> pd.DataFrame:
    """Per valid sample: group, trial, agent, sample, split, prediction, label."""
    scenes, index = job.scenes, job.index
    t, s = np.nonzero(scenes.valid)
    rows = index.frame.iloc[t].reset_index(drop=True)
    return rows.assign(
        sample=s,
        split=rows["group"].map(job.split),
        prediction=predictions[t, s].astype(np.int64),
        label=scenes.labels[t, s],
    )
