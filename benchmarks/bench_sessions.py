"""Closed-loop sessions run together on dnf_core's trial axis against one at a time.

All participants' sessions advance in one loop, their architectures' fields batched along
the trial axis; the baseline runs the same participants one after another. On `--subset`
participants both ways (the same sessions: each participant keeps its plan and random
stream, so the outputs are identical), then the full default run (2 experiments x
`closed_loop.participants` x 2 sessions x 8 characters) batched. One BLAS thread, as the
pipeline runs (multi-threaded BLAS on these small products hides the batching's gain).
Needs the replicate-1 fits of the integrator and its negotiation layer (`make reproduce`).

    .venv/bin/python -m benchmarks.bench_sessions [--subset 8]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import pandas as pd
import yaml
from threadpoolctl import threadpool_limits

from pipeline.chapter4.result import FitResult
from pipeline.synthetic.sessions import plans, session_settings, simulate_sessions

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--subset", type=int, default=8, help="participants timed both ways")
    args = parser.parse_args()
    with threadpool_limits(1):
        run_all(args.subset)


def run_all(subset_size: int) -> None:
    config = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    settings = session_settings(
        config["closed_loop"], config["chapter4"]["grid_cell_m"], config["chapter4"]["substeps"]
    )
    policy = FitResult.read(ROOT / "results/chapter4/colour_distance/r1/fit.json").parameters
    layer = FitResult.read(ROOT / "results/chapter4/negotiation_colour_distance/r1/fit.json")
    seed = config["seed"]
    everyone = [p.participant for p in plans(settings, seed)]
    half = subset_size // 2
    subset = everyone[:half] + everyone[len(everyone) // 2 :][:half]

    def run(only):
        start = time.perf_counter()
        out = simulate_sessions(settings, policy, layer.parameters, seed, only=only)[0]
        return out, time.perf_counter() - start

    together, batched = run(subset)
    parts, one_by_one = zip(*(run([p]) for p in subset), strict=True)
    alone = pd.concat(parts).sort_values(["participant", "session_order", "character_order"])
    same = together.sort_values(["participant", "session_order", "character_order"])
    identical = alone.reset_index(drop=True).equals(same.reset_index(drop=True))
    serial = sum(one_by_one)
    print(
        f"{len(subset)} participants ({2 * 8 * len(subset)} characters): batched "
        f"{batched:.1f} s, one at a time {serial:.1f} s (x{serial / batched:.1f}); "
        f"identical outputs: {identical}"
    )
    _, full = run(None)
    characters = 2 * 8 * len(everyone)
    print(f"all {len(everyone)} participants ({characters} characters) batched: {full:.1f} s")


if __name__ == "__main__":
    main()
