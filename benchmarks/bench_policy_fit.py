"""Cost of scoring a GA population on the Chapter 4 replays, and of a thesis-profile generation.

On the synthetic individual Distance-condition training trials (10 participants x 8 characters,
downsampled x15) of the main config: one population of random parameter sets scored
(a) padded to the longest trial, one call (the baseline), (b) in length buckets, (c) in
buckets on two threads as the fitter does. Then the negotiation layer (two coupled fields)
on the dyadic Distance trials it trains on (Section 4.6's style-balanced few). Needs
`make reproduce` (or the fit_input targets) to have written results/motion/*/fit_input.parquet.

    .venv/bin/python -m benchmarks.bench_policy_fit [--population 200]
"""

from __future__ import annotations

import argparse
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import yaml
from threadpoolctl import threadpool_limits

from dnf_core.policies import PARAMETERS, error_rate, replay, replay_error
from pipeline.chapter4.fit import (
    BOUNDS,
    as_params,
    negotiation_training,
    split_groups,
    trial_rows,
)
from pipeline.chapter4.scenes import Grid, load_scenes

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
    logs = ROOT / f"data/raw/synthetic/motion/{experiment}"
    scenes, index = load_scenes(
        ROOT / f"results/motion/{experiment}/fit_input.parquet",
        logs,
        condition,
        Grid(section["grid_cell_m"]),
        shortlist,
        negotiation,
    )
    split = split_groups(
        index.frame["group"].unique().tolist(), config["seed"], section["train_share"]
    )
    chosen = (
        negotiation_training(index, split, logs, section, config["seed"]) if negotiation else None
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


def bench(experiment: str, negotiation: bool, genes: np.ndarray, config: dict) -> None:
    scenes = training_scenes(experiment, config, negotiation)
    useful = int(scenes.valid.sum()) * len(genes)
    fields = 2 if negotiation else 1
    print(
        f"{experiment}{' + negotiation' if negotiation else ''}: {scenes.n_trials} trials, "
        f"population {len(genes)}, {useful} useful field-steps per field"
    )

    def padded():
        return error_rate(replay(as_params(genes), scenes, negotiation=negotiation), scenes)

    def bucketed(part=genes):
        return replay_error(as_params(part), scenes, 4, negotiation=negotiation)

    def threaded(blas_threads):
        with threadpool_limits(blas_threads), ThreadPoolExecutor(2) as pool:
            return np.concatenate(list(pool.map(bucketed, np.array_split(genes, 2))))

    base = timed("padded, one call (baseline)", padded, useful, fields)
    buckets = timed("4 length buckets, one call", bucketed, useful, fields)
    two = timed("4 buckets, 2 threads x 2 BLAS threads", lambda: threaded(2), useful, fields)
    one = timed("4 buckets, 2 threads x 1 BLAS thread", lambda: threaded(1), useful, fields)
    print(
        f"  speed-up over the baseline: buckets x{base / buckets:.2f}, "
        f"+ threads x{base / two:.2f} (BLAS 2) / x{base / one:.2f} (BLAS 1)"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--population", type=int, default=40)
    args = parser.parse_args()
    config = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    bounds = np.array([BOUNDS[p] for p in PARAMETERS])
    genes = np.random.default_rng(0).uniform(bounds[:, 0], bounds[:, 1], (args.population, 9))
    for experiment, negotiation in (("individual", False), ("dyadic", True)):
        bench(experiment, negotiation, genes, config)


if __name__ == "__main__":
    main()
