"""Closed-loop sessions run together on dnf_core's trial axis against one at a time, and the
whole closed-loop cohort's cost as it grows.

All participants' sessions advance in one loop, their architectures' fields batched along
the trial axis; the baseline runs the same participants one after another. On `--subset`
participants both ways (each participant keeps its plan and random stream, so the
characters' rows are identical; the fields' float32 sums may differ in their last bits with
the rows batched together); then the whole cohort the pipeline simulates
(Experiments 1-2 at `closed_loop.participants` each and the car task's 16 participants of
Table 6.1) at the calibrated think time as the pipeline runs it, one batch per experiment
on `closed_loop.threads` processes, with Experiments 1-2 at a quarter and a half of their
participants beside it (the cost per participant says whether the cost grows linearly), and
the whole cohort on one process as the baseline. One BLAS thread, as the pipeline runs
(multi-threaded BLAS on these small products hides the batching's gain). Needs the
replicate-1 fits of the integrator and its negotiation layer and the pace calibration
(`make reproduce`).

    .venv/bin/python -m benchmarks.bench_sessions [--subset 8]
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import time
from pathlib import Path

import pandas as pd
import yaml
from threadpoolctl import threadpool_limits

from pipeline.chapter4.result import FitResult
from pipeline.cli.closed_loop_sessions import read_car_orders
from pipeline.synthetic.pace import read_pace
from pipeline.synthetic.sessions import (
    plans,
    session_settings,
    simulate_in_shards,
    simulate_sessions,
)

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--subset", type=int, default=8, help="participants timed both ways")
    args = parser.parse_args()
    with threadpool_limits(1):
        run_all(args.subset)


def run_all(subset_size: int) -> None:
    config = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    section = config["closed_loop"]
    settings = session_settings(
        section, config["chapter4"]["grid_cell_m"], config["chapter4"]["substeps"]
    )
    policy = FitResult.read(ROOT / "results/chapter4/colour_distance/r1/fit.json").parameters
    layer = FitResult.read(ROOT / "results/chapter4/negotiation_colour_distance/r1/fit.json")
    orders = read_car_orders(str(ROOT / section["car_orders"]))
    seed = config["seed"]
    print(f"CPU: {os.cpu_count()} cores, load average {os.getloadavg()[0]:.2f} at the start")
    everyone = [p.participant for p in plans(settings, seed)]
    half = subset_size // 2
    subset = everyone[:half] + everyone[len(everyone) // 2 :][:half]

    def run(settings, only=None, car=None):
        start = time.perf_counter()
        out = simulate_sessions(settings, policy, layer.parameters, seed, only=only, car_orders=car)
        return out[0], time.perf_counter() - start

    together, batched = run(settings, subset)
    parts, one_by_one = zip(*(run(settings, [p]) for p in subset), strict=True)
    alone = pd.concat(parts).sort_values(["participant", "session_order", "character_order"])
    same = together.sort_values(["participant", "session_order", "character_order"])
    identical = alone.reset_index(drop=True).equals(same.reset_index(drop=True))
    serial = sum(one_by_one)
    print(
        f"think time 0: {len(subset)} participants ({2 * 8 * len(subset)} characters): batched "
        f"{batched:.1f} s, one at a time {serial:.1f} s (x{serial / batched:.1f}); "
        f"identical outputs: {identical}"
    )
    think = read_pace(ROOT / "results/closed_loop/pace.json")
    paced = dataclasses.replace(settings, human=dataclasses.replace(settings.human, think_s=think))
    n, workers = settings.participants, section["threads"]

    def sharded(settings, workers):
        start = time.perf_counter()
        out = simulate_in_shards(settings, policy, layer.parameters, seed, orders, workers)
        return out[0], time.perf_counter() - start

    walls = {}
    for share in (4, 2, 1):
        rows, walls[share] = sharded(dataclasses.replace(paced, participants=n // share), workers)
        people = rows["participant"].nunique()
        print(
            f"think time {think:g} s: Experiments 1-2 at {n // share} participants each and the "
            f"car task's {orders['participant'].nunique()} ({people} in all, {len(rows)} "
            f"characters and trials), a batch per experiment on {workers} processes: "
            f"{walls[share]:.1f} s, {walls[share] / people:.2f} s a participant"
        )
    _, alone = sharded(paced, 1)
    print(f"the whole cohort on 1 process: {alone:.1f} s (x{alone / walls[1]:.2f} the {workers})")


if __name__ == "__main__":
    main()
