"""One Chapter 4 fit from start to result: scenes, split, GA with checkpoints, scoring.

The fit steps of the command line call `fit_individual` and `fit_negotiation_layer`; each
returns a `FitResult` and the per-sample predictions. A checkpoint is written after every
generation, so an interrupted fit resumes where it stopped and ends with the same result.
"""

from __future__ import annotations

import dataclasses
import pickle
import sys
import time
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from tqdm import tqdm

from dnf_core.genetic import GASettings, GAState, stall_count
from dnf_core.policies import PARAMETERS, Scenes, replay
from pipeline import progress
from pipeline.chapter4.fit import (
    FitSettings,
    accuracy_summary,
    as_params,
    fit_policy,
    most_frequent_block,
    nearest_block,
    negotiation_training,
    per_group_accuracy,
    split_groups,
    trial_rows,
)
from pipeline.chapter4.result import FitResult
from pipeline.chapter4.scenes import Grid, TrialIndex, load_scenes
from pipeline.constants import INDIVIDUAL_MODELS
from pipeline.io import atomic_path


@dataclass(frozen=True)
class Chapter4Settings:
    """The config values a fit uses (config `chapter4`, its chosen profile resolved)."""

    seed: int
    profile: str
    ga: Mapping
    grid_cell_m: float
    train_share: float
    substeps: int
    negotiation_training: Mapping | None = None


@dataclass
class FitJob:
    """Everything a fit of one condition works on."""

    settings: Chapter4Settings
    scenes: Scenes
    index: TrialIndex
    split: dict[str, str]
    fit: FitSettings

    def rows(self, part: str) -> np.ndarray:
        return np.flatnonzero(self.index.frame["group"].map(self.split) == part)


def prepare(
    settings: Chapter4Settings,
    fit_input: Path,
    logs: Path,
    condition: str,
    shortlist: bool,
    negotiation: bool,
    workers: int = 1,
) -> FitJob:
    """Scenes of one condition, the seeded 2/3 split of its groups, and the GA settings."""
    scenes, index = load_scenes(
        fit_input, logs, condition, Grid(settings.grid_cell_m), shortlist, negotiation
    )
    groups = index.frame["group"].unique().tolist()
    split = split_groups(groups, settings.seed, settings.train_share)
    ga = GASettings(seed=settings.seed, **settings.ga)
    fit = FitSettings(ga=ga, substeps=settings.substeps, workers=workers, negotiation=negotiation)
    return FitJob(settings, scenes, index, split, fit)


def _checkpoint_writer(path: Path, key: dict, console: tqdm, settings: GASettings):
    """Checkpoint each generation, advance the console's bar and log a line. The bar's
    total is the earliest generation the stall rule can stop at, so its ETA is a lower
    bound that moves out whenever the best error improves; `stall` counts generations
    without improvement."""

    def on_generation(state: GAState) -> None:
        with atomic_path(path) as tmp:
            tmp.write_bytes(pickle.dumps({"key": key, "state": state}))
        stall = stall_count(state.best_history, settings)
        earliest = state.generation + settings.stall_generations - stall
        status = {
            "best": f"{state.best_score:.4f}",
            "mean": f"{np.mean(state.scores):.4f}",
            "stall": f"{stall}/{settings.stall_generations}",
        }
        console.total = min(settings.max_generations, earliest)
        console.n = state.generation
        console.set_postfix(status)
        console.refresh()
        fields = " ".join(f"{k} {v}" for k, v in status.items())
        print(f"generation {state.generation}: {fields}", file=sys.stderr, flush=True)

    return on_generation


def _resume(path: Path, key: dict) -> GAState | None:
    """The checkpoint of an interrupted fit with the same settings, if there is one."""
    if not path.exists():
        return None
    saved = pickle.loads(path.read_bytes())
    return saved["state"] if saved.get("key") == key else None


def run_ga(
    job: FitJob, name: str, checkpoint: Path, fingerprint: int, train: np.ndarray | None = None
) -> tuple[GAState, np.ndarray]:
    """Run (or resume) the GA on the training rows (default: every trial of the training
    groups); the best set's predictions on all rows. `fingerprint` identifies the input
    (a resumed checkpoint must come from the same input and settings)."""
    train = job.rows("train") if train is None else train
    key = {
        "name": name,
        "ga": dataclasses.asdict(job.fit.ga),
        "settings": dataclasses.asdict(job.settings),
        "input": fingerprint,
    }
    resume = _resume(checkpoint, key)
    start = time.perf_counter()
    ga = job.fit.ga
    with progress.bar(
        total=min(ga.max_generations, ga.stall_generations),
        desc=f"GA {name}",
        unit="gen",
        initial=resume.generation if resume else 0,
        leave=False,
    ) as console:
        writer = _checkpoint_writer(checkpoint, key, console, ga)
        state = fit_policy(job.scenes.subset(train), job.fit, resume, writer)
    print(
        f"{name}: {state.generation} generations in {time.perf_counter() - start:.1f} s",
        file=sys.stderr,
    )
    checkpoint.unlink(missing_ok=True)
    predictions = replay(
        as_params(state.best[None, :]),
        job.scenes,
        job.fit.substeps,
        job.fit.stimuli,
        negotiation=job.fit.negotiation,
    )[0]
    return state, predictions


def _result(name: str, job: FitJob, state: GAState) -> FitResult:
    return FitResult(
        model=name,
        profile=job.settings.profile,
        ga=dataclasses.asdict(job.fit.ga),
        generations=state.generation,
        train_error=state.best_score,
        parameters=dict(zip(PARAMETERS, map(float, state.best), strict=True)),
        split=job.split,
    )


def fit_individual(
    settings: Chapter4Settings,
    model: str,
    fit_input: Path,
    logs: Path,
    checkpoint: Path,
    workers: int,
) -> tuple[FitResult, pd.DataFrame]:
    """An individual policy model (Table 4.1) fitted to its condition; for the Distance
    model also its score on the uninstructed condition (Section 4.8)."""
    job = prepare(
        settings,
        fit_input,
        logs,
        INDIVIDUAL_MODELS[model],
        model == "colour_distance",
        False,
        workers,
    )
    state, predictions = run_ga(job, model, checkpoint, Path(fit_input).stat().st_size)
    result = _result(model, job, state)
    frequent = np.full_like(predictions, most_frequent_block(job.scenes.subset(job.rows("train"))))
    result.accuracy = {
        name: accuracy_summary(pred, job.scenes, job.index, job.split)
        for name, pred in (
            ("model", predictions),
            ("nearest_block", nearest_block(job.scenes)),
            ("most_frequent_block", frequent),
        )
    }
    if model == "distance":
        other = prepare(settings, fit_input, logs, "uninstructed", False, False)
        scored = replay(
            as_params(state.best[None, :]), other.scenes, job.fit.substeps, job.fit.stimuli
        )[0]
        result.uninstructed = accuracy_summary(scored, other.scenes, other.index, other.split)[
            "all"
        ]
    return result, replay_frame(predictions, job)


def fit_negotiation_layer(
    settings: Chapter4Settings,
    condition: str,
    individual: FitResult,
    fit_input: Path,
    logs: Path,
    checkpoint: Path,
    workers: int,
) -> tuple[FitResult, pd.DataFrame]:
    """The negotiation layer of one dyadic condition on top of its individual model, with
    the individual model alone ("without") and the nearest-block baseline beside it."""
    job = prepare(settings, fit_input, logs, condition, condition != "distance", True, workers)
    without = replay(individual.parameter_arrays(), job.scenes, job.fit.substeps, job.fit.stimuli)[
        0
    ]
    chosen = negotiation_training(job.index, job.split, Path(logs), settings)
    rows = None if chosen is None else trial_rows(job.index, chosen)
    name = f"negotiation {condition}"
    state, predictions = run_ga(job, name, checkpoint, Path(fit_input).stat().st_size, rows)
    result = _result(f"negotiation_{condition}", job, state)
    result.individual_model = individual.model
    if chosen is not None:
        result.training_trials = chosen.to_dict(orient="records")
    result.accuracy = {
        "with": accuracy_summary(predictions, job.scenes, job.index, job.split),
        "without": accuracy_summary(without, job.scenes, job.index, job.split),
        "nearest_block": accuracy_summary(
            nearest_block(job.scenes), job.scenes, job.index, job.split
        ),
    }
    result.per_dyad = per_group_accuracy(predictions, job.scenes, job.index).round(6).to_dict()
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
