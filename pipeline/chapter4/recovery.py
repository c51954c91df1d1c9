"""Parameter recovery: fit data made by a Distance DNF of known parameters (Chapter 4).

Evidence that fitting works, independent of how closely the simulator resembles the thesis's
participants: for each of several generating sets (the reference set of the config scaled by
seeded log-normal factors, clipped to the search box, and drawn again until the field is
selective and decisive on its own cohort: SELECTIVE_LIMIT and DECISIVE_LIMIT), synthetic
people decide with that field (`pipeline.synthetic.field_decider`: sensory noise on the
wrist they sense, the simulator's motor noise), the same pipeline derives the fitting input
and the same optimiser fits it from the search box. Recorded per set: the true and the
recovered parameters and their training errors (a fit that ends above the generating set's
own error has not converged: `pipeline.exhibits.chapter4.recovery`), the fitted model's accuracy
beside the generating model's own on the same trials (the ceiling: a person decides at reach
onset, the label is the next grasp), and, per parameter, how much the training error rises
when that parameter alone moves away from its true value (a flat profile: the data cannot
pin it).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from dnf_core.policies import PARAMETERS, regime_shares, replay, replay_error
from pipeline import seeds
from pipeline.chapter4.fit import (
    accuracy_summary,
    as_params,
    box,
    nearest_block,
    split_groups,
)
from pipeline.chapter4.optimise import fit_seed, minimise
from pipeline.chapter4.scenes import build_scenes
from pipeline.measures.motion import fit_input
from pipeline.synthetic.field_decider import FieldDeciderSettings
from pipeline.synthetic.motion import MotionSettings, simulate_motion
from pipeline.task_geometry import Grid

SELECTIVE_LIMIT = 0.05  # a generating field holds several blocks above threshold at most here
DECISIVE_LIMIT = 0.5  # and one block at least here: else its people decide by the fallback
MAX_DRAWS = 40  # draws of a generating set before the regime is given up
PROFILE_POINTS = 7  # values per parameter in its one-parameter error profile
PROFILE_WIDTH = 0.25  # the profile spans the true value +- this share of the box
BUCKETS = 4


@dataclass(frozen=True)
class RecoverySettings:
    """The config's chapter4.recovery section (and the run's seed, grid and split)."""

    seed: int
    sets: int
    participants: int
    sensory_noise_m: float
    spread: float
    reference: Mapping[str, float]
    optimiser: Mapping
    grid_cell_m: float
    train_share: float
    downsample: int
    substeps: int
    bounds: Mapping[str, Sequence[float]]


def generating_set(settings: RecoverySettings, k: int, draw: int = 0) -> dict[str, float]:
    """Generating set k (1-based), its draw-th draw: the reference times log-normal factors,
    inside the box."""
    rng = seeds.stream(settings.seed, "recovery_set", k, draw)
    out = {}
    for name in PARAMETERS:
        low, high = settings.bounds[name]
        value = settings.reference[name] * float(np.exp(rng.normal(0.0, settings.spread)))
        out[name] = float(np.clip(value, low + 0.05 * (high - low), high - 0.05 * (high - low)))
    return out


def error_profiles(
    truth: np.ndarray, scenes, settings: RecoverySettings, points: int = PROFILE_POINTS
) -> dict[str, dict[str, list[float]]]:
    """Training error with one parameter at a time moved over its true value +-
    PROFILE_WIDTH of its box (the others at their true values; the first point is the
    truth): {parameter: {"values": [...], "error": [...]}}."""
    out = {}
    for k, name in enumerate(PARAMETERS):
        low, high = settings.bounds[name]
        half = PROFILE_WIDTH * (high - low)
        around = np.linspace(truth[k] - half, truth[k] + half, points - 1)
        values = np.clip(np.concatenate([[truth[k]], around]), low, high)
        sets = np.repeat(truth[None], points, axis=0)
        sets[:, k] = values
        errors = replay_error(as_params(sets), scenes, BUCKETS, substeps=settings.substeps)
        out[name] = {"values": values.tolist(), "error": errors.tolist()}
    return out


def _cohort(settings: RecoverySettings, k: int, truth: Mapping[str, float]):
    """Set k's people deciding with the field `truth`: their scenes and index."""
    decider = FieldDeciderSettings(
        truth,
        grid_cell_m=settings.grid_cell_m,
        sensory_noise_m=settings.sensory_noise_m,
        substeps=settings.substeps,
    )
    motion = MotionSettings(individuals_per_condition=settings.participants)
    logs = simulate_motion(
        "individual", fit_seed(settings.seed, "recovery_cohort", k), motion, ("distance",), decider
    )
    samples = fit_input(logs["samples"], logs["picks"], settings.downsample)
    return build_scenes(samples, logs["blocks"], logs["picks"], Grid(settings.grid_cell_m))


def selective_set(settings: RecoverySettings, k: int):
    """Generating set k drawn until its field is selective and decisive on its own cohort
    (several blocks above threshold at no more than SELECTIVE_LIMIT of the samples, one at
    least at DECISIVE_LIMIT: a field that mostly holds none leaves its people to the
    nearest-block fallback, and their data then say little about the field): the set, its
    scenes and index, the draws it took and its regime."""
    for draw in range(MAX_DRAWS):
        truth = generating_set(settings, k, draw)
        scenes, index = _cohort(settings, k, truth)
        params = {name: np.array([v]) for name, v in truth.items()}
        regime = regime_shares(replay(params, scenes, settings.substeps)[0], scenes.valid)
        if regime["several"] <= SELECTIVE_LIMIT and regime["one"] >= DECISIVE_LIMIT:
            return truth, scenes, index, draw + 1, regime
    raise ValueError(f"recovery set {k}: no selective, decisive field in {MAX_DRAWS} draws")


def recover(settings: RecoverySettings, k: int, checkpoint: Path, workers: int) -> dict:
    """Simulate, fit and score generating set k; the record the recovery exhibits read."""
    truth, scenes, index, draws, regime = selective_set(settings, k)
    split = split_groups(
        index.frame["group"].unique().tolist(), settings.seed, settings.train_share
    )
    train = scenes.subset(np.flatnonzero(index.frame["group"].map(split) == "train"))

    def objective(genes: np.ndarray) -> np.ndarray:
        return replay_error(as_params(genes), train, BUCKETS, substeps=settings.substeps)

    seed = fit_seed(settings.seed, "recovery_fit", k)
    optimum = minimise(
        objective,
        box(settings.bounds, PARAMETERS),
        settings.optimiser,
        seed=seed,
        name=f"recovery set {k}",
        checkpoint=checkpoint,
        identity={"recovery_set": k, "truth": truth},
        workers=workers,
    )
    true_vector = np.array([truth[p] for p in PARAMETERS])

    def scored(vector: np.ndarray) -> dict:
        predictions = replay(as_params(vector[None]), scenes, settings.substeps)[0]
        return accuracy_summary(predictions, scenes, index, split)

    return {
        "set": k,
        "seed": seed,
        "true": truth,
        "recovered": dict(zip(PARAMETERS, map(float, optimum.best), strict=True)),
        "train_error": {"true": float(objective(true_vector[None])[0]), "recovered": optimum.score},
        "accuracy": {
            "generating": scored(true_vector),
            "fitted": scored(optimum.best),
            "nearest_block": accuracy_summary(nearest_block(scenes), scenes, index, split),
        },
        "profiles": error_profiles(true_vector, train, settings),
        "bounds": {name: list(settings.bounds[name]) for name in PARAMETERS},
        "draws": draws,
        "regime": regime,
        "evaluations": optimum.evaluations,
        "participants": {
            "train": int((np.array(list(split.values())) == "train").sum()),
            "test": int((np.array(list(split.values())) == "test").sum()),
        },
    }
