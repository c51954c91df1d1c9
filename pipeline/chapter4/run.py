"""One Chapter 4 fit from start to result: scenes, split, optimiser, scores.

The fit steps of the command line call `fit_individual` (a policy model, Table 4.1) and
`fit_negotiation_layer` (the layer on top of an individual model, Table 4.3); each returns
a `FitResult` and the per-sample predictions. Replicate k of a fit is the same fit with
the k-th seed spawned for it (`optimise.fit_seed`); the split is the run's, so replicates
differ by the optimiser's draws only.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from dnf_core.negotiation import (
    NEGOTIATION_PARAMETERS,
    as_policy,
    layer_error,
    replay_layer,
    without_coupling,
)
from dnf_core.policies import PARAMETERS, Scenes, replay, replay_error
from pipeline.chapter4 import conflicts
from pipeline.chapter4.fit import (
    accuracy_summary,
    as_params,
    box,
    dyad_interaction,
    most_frequent_block,
    nearest_block,
    negotiation_training,
    per_group_accuracy,
    split_groups,
    trial_rows,
)
from pipeline.chapter4.optimise import Optimum, fit_seed, minimise
from pipeline.chapter4.result import FitResult
from pipeline.chapter4.scenes import TrialIndex, load_scenes
from pipeline.motion_study import INDIVIDUAL_MODELS, NEGOTIATION_LAYERS
from pipeline.task_geometry import Grid

BUCKETS = 4  # trials replayed in groups of similar length
LAYER_BUCKETS = 1  # a layer's few training trials in one batch (105 against 127 ms with 4)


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
    logs: Path,
    condition: str,
    shortlist: bool,
    partner: bool,
) -> FitJob:
    """Scenes of one condition (the colour shortlist for the integrator, the partner for
    dyads) and the seeded 2/3 split of its groups."""
    scenes, index = load_scenes(
        fit_input, logs, condition, Grid(settings.grid_cell_m), shortlist, partner
    )
    groups = index.frame["group"].unique().tolist()
    return FitJob(
        settings, scenes, index, split_groups(groups, settings.seed, settings.train_share)
    )


def _optimise(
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


def _start_record(job: FitJob, objective, names) -> dict | None:
    """A pinned start with its error replayed on this fit's training data beside the error
    it was recorded with: equal on the cohort it was fitted to, a check that it is that fit."""
    start = job.settings.start
    if start is None:
        return None
    vector = np.array([[start["parameters"][p] for p in names]])
    return {**start, "replayed_train_error": float(objective(vector)[0])}


def _result(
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
    logs: Path,
    checkpoint: Path,
    workers: int,
) -> tuple[FitResult, pd.DataFrame]:
    """An individual policy model (Table 4.1) fitted to its condition; for the Distance
    model also its score on the uninstructed condition (Section 4.8)."""
    condition = INDIVIDUAL_MODELS[model]
    job = prepare(settings, fit_input, logs, condition, model == "colour_distance", False)
    train = job.scenes.subset(job.rows("train"))
    bounds = settings.bounds["policy"]

    def objective(genes: np.ndarray) -> np.ndarray:
        return replay_error(as_params(genes), train, BUCKETS, substeps=settings.substeps)

    optimum, seed = _optimise(
        job, model, replicate, objective, bounds, PARAMETERS, checkpoint, workers
    )
    result = _result(model, replicate, seed, job, optimum, PARAMETERS, bounds)
    result.start = _start_record(job, objective, PARAMETERS)
    predictions = replay(result.parameter_arrays(), job.scenes, settings.substeps)[0]
    frequent = np.full_like(predictions, most_frequent_block(train))
    result.accuracy = {
        "model": job.score(predictions),
        "nearest_block": job.score(nearest_block(job.scenes)),
        "most_frequent_block": job.score(frequent),
    }
    if model == "distance":
        other = prepare(settings, fit_input, logs, "uninstructed", False, False)
        scored = replay(result.parameter_arrays(), other.scenes, settings.substeps)[0]
        result.uninstructed = other.score(scored)["all"]
    return result, replay_frame(predictions, job)


def _training_rows(
    job: FitJob, interaction: pd.DataFrame, styles: str
) -> tuple[np.ndarray, list[dict] | None]:
    """Rows the layer trains on: Section 4.6's trials by dyad style (the mix, or only
    serial trials with the same total), or every trial of the training dyads."""
    per_style = job.settings.negotiation_training
    if per_style is not None and styles == "serial":
        per_style = {"serial": sum(per_style.values()), "parallel": 0}
    chosen = negotiation_training(
        job.index,
        job.split,
        interaction,
        dataclasses.replace(job.settings, negotiation_training=per_style),
    )
    if chosen is None:
        return job.rows("train"), None
    return trial_rows(job.index, chosen), chosen.to_dict(orient="records")


def fit_negotiation_layer(
    settings: Chapter4Settings,
    layer_id: str,
    replicate: int,
    individual: FitResult,
    fit_input: Path,
    logs: Path,
    checkpoint: Path,
    workers: int,
) -> tuple[FitResult, pd.DataFrame]:
    """A negotiation layer on top of its individual model, whose lateral kernel stays as
    fitted: the layer's nine parameters are fitted on the dyadic training trials. Beside
    it the individual models alone ("without"), the layer's fields with the coupling off
    ("uncoupled": what the coupling adds is the difference), the nearest-block baseline,
    and the conflicts each predicts beside the logs' own."""
    spec = NEGOTIATION_LAYERS[layer_id]
    if individual.model != spec.model:
        raise ValueError(f"layer {layer_id} rides on {spec.model}, not {individual.model}")
    job = prepare(settings, fit_input, logs, spec.condition, spec.condition != "distance", True)
    policy = individual.parameter_arrays()
    interaction = dyad_interaction(job.index, Path(logs))
    rows, trained_on = _training_rows(job, interaction, spec.styles)
    train = job.scenes.subset(rows)
    bounds = settings.bounds["layer"]

    def objective(genes: np.ndarray) -> np.ndarray:
        layer = as_params(genes, NEGOTIATION_PARAMETERS)
        return layer_error(policy, layer, train, LAYER_BUCKETS, substeps=settings.substeps)

    fit_id = f"negotiation_{layer_id}"
    # the search begins at the individual models themselves: the policy's fields, no coupling
    natural = {k: float(v[0]) for k, v in as_policy(policy).items()}
    optimum, seed = _optimise(
        job, fit_id, replicate, objective, bounds, NEGOTIATION_PARAMETERS, checkpoint, workers,
        natural,
    )  # fmt: skip
    result = _result(fit_id, replicate, seed, job, optimum, NEGOTIATION_PARAMETERS, bounds)
    result.start = _start_record(job, objective, NEGOTIATION_PARAMETERS)
    result.individual_model = individual.model
    result.policy = dict(individual.parameters)
    result.training_trials = trained_on
    layer = result.parameter_arrays()
    scenes, substeps = job.scenes, settings.substeps
    decisions = {
        "with": replay_layer(policy, layer, scenes, substeps),
        "uncoupled": replay_layer(policy, without_coupling(layer), scenes, substeps),
        "without": (
            replay(policy, scenes, substeps),
            replay(policy, scenes.as_seen_by_partner(), substeps),
        ),
    }
    result.accuracy = {name: job.score(own[0]) for name, (own, _) in decisions.items()}
    result.accuracy["nearest_block"] = job.score(nearest_block(scenes))
    result.conflicts = {
        name: conflicts.summary(
            conflicts.per_trial(own[0], partner[0], scenes.valid, job.index.frame),
            interaction,
            job.split,
        )
        for name, (own, partner) in decisions.items()
    }
    own = decisions["with"][0][0]
    result.per_dyad = per_group_accuracy(own, scenes, job.index).round(6).to_dict()
    return result, replay_frame(own, job)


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
