"""Cost of scoring a population on the Chapter 4 replays.

On the synthetic individual Distance-condition training trials (10 participants x 8 characters,
downsampled x15) of the main config: one population of random parameter sets scored
(a) padded to the longest trial, one call (the baseline), (b) in length buckets, (c) in
buckets on two threads as the fitter does. Then the negotiation layer (the own and the
partner field, coupled both ways) on the dyadic Distance trials it trains on (Section 4.6's
style-balanced few). Needs
`make reproduce` (or the fit_input targets) to have written results/motion/*/ (fit_input.parquet,
blocks, picks, dyad_interaction).

    .venv/bin/python -m benchmarks.bench_policy_fit [--population 200]
"""

from __future__ import annotations

import argparse
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
from threadpoolctl import threadpool_limits

from dnf_core.negotiation import NEGOTIATION_PARAMETERS, layer_error, replay_layer
from dnf_core.policies import PARAMETERS, error_rate, replay, replay_error
from pipeline import config as pipeline_config
from pipeline.chapter4.fit import (
    as_params,
    box,
    dyad_interaction,
    negotiation_training,
    split_groups,
    trial_rows,
)
from pipeline.chapter4.run import Chapter4Settings
from pipeline.chapter4.scenes import load_scenes
from pipeline.task_geometry import Grid

ROOT = Path(__file__).resolve().parents[1]


def training_scenes(
    experiment: str,
    config: dict,
    negotiation: bool,
    condition: str = "distance",
    shortlist: bool = False,
):
    """The training trials of one condition, as the fit sees them (the default config;
    for the negotiation layer, Section 4.6's style-balanced few trials)."""
    section = config["chapter4"]
    fit_input = ROOT / f"results/motion/{experiment}"
    scenes, index = load_scenes(
        fit_input,
        condition,
        Grid(section["grid_cell_m"]),
        shortlist,
        negotiation,
    )
    split = split_groups(
        index.frame["group"].unique().tolist(), config["seed"], section["train_share"]
    )
    settings = Chapter4Settings(
        seed=config["seed"],
        profile=section["profile"],
        optimiser={},
        grid_cell_m=section["grid_cell_m"],
        train_share=section["train_share"],
        substeps=section["substeps"],
        bounds=section["bounds"],
        negotiation_training=section["negotiation_training"],
    )
    chosen = (
        negotiation_training(index, split, dyad_interaction(index, fit_input), settings)
        if negotiation
        else None
    )
    if chosen is not None:
        return scenes.subset(trial_rows(index, chosen))
    return scenes.subset(np.flatnonzero(index.frame["group"].map(split) == "train"))


def timed(label: str, fn, field_steps: int, fields: int = 1) -> float:
    start = time.perf_counter()
    fn()
    wall = time.perf_counter() - start
    print(f"  {label}: {wall:.2f} s, {1e6 * wall / (field_steps * fields):.1f} us per field-step")
    return wall


def _compare(label: str, padded, bucketed, genes: np.ndarray, useful: int, fields: int) -> None:
    def threaded(blas_threads):
        with threadpool_limits(blas_threads), ThreadPoolExecutor(2) as pool:
            return np.concatenate(list(pool.map(bucketed, np.array_split(genes, 2))))

    print(f"{label}: population {len(genes)}, {useful} useful field-steps per field")
    base = timed("padded, one call (baseline)", lambda: padded(genes), useful, fields)
    buckets = timed("4 length buckets, one call", lambda: bucketed(genes), useful, fields)
    two = timed("4 buckets, 2 threads x 2 BLAS threads", lambda: threaded(2), useful, fields)
    one = timed("4 buckets, 2 threads x 1 BLAS thread", lambda: threaded(1), useful, fields)
    print(
        f"  speed-up over the baseline: buckets x{base / buckets:.2f}, "
        f"+ threads x{base / two:.2f} (BLAS 2) / x{base / one:.2f} (BLAS 1)"
    )


def bench_policy(config: dict, population: int) -> None:
    scenes = training_scenes("individual", config, False)
    bounds = box(config["chapter4"]["bounds"]["policy"], PARAMETERS)
    genes = np.random.default_rng(0).uniform(bounds[:, 0], bounds[:, 1], (population, 9))
    substeps = config["chapter4"]["substeps"]
    _compare(
        f"individual, Distance policy: {scenes.n_trials} trials, {substeps} steps a sample",
        lambda g: error_rate(replay(as_params(g), scenes, substeps), scenes),
        lambda g: replay_error(as_params(g), scenes, 4, substeps=substeps),
        genes,
        int(scenes.valid.sum()) * population * substeps,
        1,
    )


def bench_layer(config: dict, population: int) -> None:
    scenes = training_scenes("dyadic", config, True)
    bounds = box(config["chapter4"]["bounds"]["policy"], PARAMETERS)
    policy = as_params(np.random.default_rng(1).uniform(bounds[:, 0], bounds[:, 1], (1, 9)))
    layer = box(config["chapter4"]["bounds"]["layer"], NEGOTIATION_PARAMETERS)
    genes = np.random.default_rng(0).uniform(layer[:, 0], layer[:, 1], (population, 9))
    substeps = config["chapter4"]["substeps"]

    def padded(g):
        own, _ = replay_layer(policy, as_params(g, NEGOTIATION_PARAMETERS), scenes, substeps)
        return ((own != scenes.labels[None]) & scenes.valid[None]).sum(axis=(1, 2))

    _compare(
        f"dyadic, negotiation layer: {scenes.n_trials} agent-trials, two fields",
        padded,
        lambda g: layer_error(
            policy, as_params(g, NEGOTIATION_PARAMETERS), scenes, 4, substeps=substeps
        ),
        genes,
        int(scenes.valid.sum()) * population * substeps,
        2,
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--population", type=int, default=40)
    args = parser.parse_args()
    config = pipeline_config.load(ROOT / "config/config.yaml")
    bench_policy(config, args.population)
    bench_layer(config, args.population)


if __name__ == "__main__":
    main()
