"""Section 4.10's comparison runs: the MLP's hyper-parameter search, then seeded runs of the
MLP or the LSTM per condition, each scored exactly as the DNF is (Eq 4.6-4.7, the DNF's split).

The thesis tuned the MLP once and used the result everywhere; here the search runs once too,
on the training participants of the individual experiment's three instructed conditions
pooled. Run k of a network in a condition has the seed `fit_seed(seed, id, k)`, id naming
the network, experiment and condition.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from pathlib import Path

import numpy as np

from pipeline.chapter4.ann import Budget, network_input, search_mlp, train_and_predict
from pipeline.chapter4.fit import nearest_block
from pipeline.chapter4.optimise import fit_seed
from pipeline.chapter4.run import Chapter4Settings, FitJob, prepare

ANN_CONDITIONS = ("distance", "colour", "colour_distance")  # Table 4.4's columns
NETWORKS = ("mlp", "lstm")


def _job(settings: Chapter4Settings, fit_input: Path, experiment: str, condition: str) -> FitJob:
    # the raw scene (no colour shortlist: that is the DNF integrator's), the partner in dyads
    return prepare(settings, fit_input, condition, False, experiment == "dyadic")


def run_search(settings: Chapter4Settings, ann: Mapping, fit_input: Path) -> dict:
    """The MLP's randomised search on the pooled training samples of the individual
    experiment's conditions; participants are the cross-validation groups."""
    budget = ann["budget"]
    inputs, labels, groups = [], [], []
    for condition in ANN_CONDITIONS:
        job = _job(settings, fit_input, "individual", condition)
        t, s, X = network_input("mlp", job.scenes, 0)
        train = np.isin(t, job.rows("train"))
        inputs.append(X[train])
        labels.append(job.scenes.labels[t, s][train])
        groups.append(job.index.frame["group"].to_numpy()[t][train])
    search = budget["search"]
    found = search_mlp(
        np.concatenate(inputs),
        np.concatenate(labels),
        np.concatenate(groups),
        ann["mlp_space"],
        iterations=search["iterations"],
        folds=search["folds"],
        max_epochs=search["max_epochs"],
        patience=ann["patience"],
        seed=fit_seed(settings.seed, "mlp_search", 0),
    )
    return {"profile": ann["profile"], "search": dict(search), **found}


def run_network(
    settings: Chapter4Settings,
    ann: Mapping,
    network: str,
    experiment: str,
    hyper: Mapping,
    fit_input: Path,
    progress: Callable[[], None] = lambda: None,
) -> dict:
    """`runs` seeded runs of one network per condition of one experiment: per run the
    accuracy summary (train / test / all: mean over groups, SD over people) and the epochs;
    per condition the nearest-block baseline on the same samples."""
    budget = ann["budget"]
    runs = Budget(budget["runs"], budget["max_epochs"], ann["patience"], ann["validation_share"])
    conditions = {}
    for condition in ANN_CONDITIONS:
        job = _job(settings, fit_input, experiment, condition)
        train = job.rows("train")
        scored = []
        for k in range(1, runs.runs + 1):
            seed = fit_seed(settings.seed, f"{network}_{experiment}_{condition}", k)
            predictions, epochs = train_and_predict(network, job.scenes, train, hyper, runs, seed)
            scored.append(
                {"run": k, "seed": seed, "epochs": epochs, "accuracy": job.score(predictions)}
            )
            progress()
        conditions[condition] = {
            "runs": scored,
            "nearest_block": job.score(nearest_block(job.scenes)),
            "split": job.split,
        }
    return {
        "network": network,
        "experiment": experiment,
        "profile": ann["profile"],
        "budget": dict(budget),
        "hyper_parameters": dict(hyper),
        "conditions": conditions,
    }
