"""A negotiation layer's fit (Sections 4.5.4, 4.6; Tables 4.2-4.3): on top of its fitted
individual model, on Section 4.6's few training trials by dyad style, scored with the layer,
without it and uncoupled, with the conflicts each predicts. Apart from the policy fits'
module (`pipeline.chapter4.run`) so that an edit to the layer does not rerun them."""

from __future__ import annotations

import dataclasses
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
from dnf_core.policies import replay
from pipeline.chapter4 import conflicts
from pipeline.chapter4.fit import (
    as_params,
    dyad_interaction,
    nearest_block,
    negotiation_training,
    per_group_accuracy,
    trial_rows,
)
from pipeline.chapter4.result import FitResult
from pipeline.chapter4.run import (
    Chapter4Settings,
    FitJob,
    fit_result,
    optimise,
    prepare,
    replay_frame,
    start_record,
)
from pipeline.motion_study import NEGOTIATION_LAYERS

LAYER_BUCKETS = 1  # a layer's few training trials in one batch (105 against 127 ms with 4)


def training_rows(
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
    job = prepare(settings, fit_input, spec.condition, spec.condition != "distance", True)
    policy = individual.parameter_arrays()
    interaction = dyad_interaction(job.index, fit_input)
    rows, trained_on = training_rows(job, interaction, spec.styles)
    train = job.scenes.subset(rows)
    bounds = settings.bounds["layer"]

    def objective(genes: np.ndarray) -> np.ndarray:
        layer = as_params(genes, NEGOTIATION_PARAMETERS)
        return layer_error(policy, layer, train, LAYER_BUCKETS, substeps=settings.substeps)

    fit_id = f"negotiation_{layer_id}"
    # the search begins at the individual models themselves: the policy's fields, no coupling
    natural = {k: float(v[0]) for k, v in as_policy(policy).items()}
    optimum, seed = optimise(
        job, fit_id, replicate, objective, bounds, NEGOTIATION_PARAMETERS, checkpoint, workers,
        natural,
    )  # fmt: skip
    result = fit_result(fit_id, replicate, seed, job, optimum, NEGOTIATION_PARAMETERS, bounds)
    result.start = start_record(job, objective, NEGOTIATION_PARAMETERS)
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
