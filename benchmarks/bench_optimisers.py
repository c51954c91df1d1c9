"""The thesis's GA beside CMA-ES at equal numbers of evaluations (the Distance fit).

On the default config's Distance training trials, each optimiser minimises Eq 4.5's error
from the search box with the same budget of objective evaluations (`--evaluations`), on
2 threads as the pipeline runs it, with `--seeds` seeds each; printed per run: the best
training error, the test accuracy of the best set, evaluations, wall time, and the time
per evaluation. Needs the fitting input (`make reproduce`, or its fit_input targets).

    .venv/bin/python -m benchmarks.bench_optimisers [--evaluations 2000] [--seeds 2]
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

import yaml

from dnf_core.policies import PARAMETERS, replay, replay_error
from pipeline.chapter4.fit import BOUNDS, accuracy_summary, as_params, box
from pipeline.chapter4.optimise import fit_seed, minimise
from pipeline.chapter4.run import Chapter4Settings, prepare

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--evaluations", type=int, default=2000)
    parser.add_argument("--seeds", type=int, default=2)
    args = parser.parse_args()
    config = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    section = config["chapter4"]
    settings = Chapter4Settings(
        seed=config["seed"],
        profile="bench",
        optimiser={},
        grid_cell_m=section["grid_cell_m"],
        train_share=section["train_share"],
        substeps=section["substeps"],
    )
    job = prepare(
        settings,
        ROOT / "results/motion/individual/fit_input.parquet",
        ROOT / "data/raw/synthetic/motion/individual",
        "distance",
        False,
        False,
    )
    train = job.scenes.subset(job.rows("train"))
    thesis = section["profiles"]["thesis"]
    population = thesis["population"]
    profiles = {
        "ga (thesis settings)": {
            **thesis,
            "max_generations": max(0, (args.evaluations - population) // (population - 10)),
        },
        "cmaes": {
            "optimizer": "cmaes",
            "evaluations": args.evaluations,
            "population": 16,
            "sigma0": 0.25,
            "stall_generations": 10**6,
        },
    }
    print(f"Distance training set: {train.n_trials} trials, {int(train.valid.sum())} samples")
    with tempfile.TemporaryDirectory() as scratch:
        for name, profile in profiles.items():
            for replicate in range(1, args.seeds + 1):
                start = time.perf_counter()
                optimum = minimise(
                    lambda g: replay_error(as_params(g), train, 4),
                    box(BOUNDS, PARAMETERS),
                    profile,
                    seed=fit_seed(config["seed"], f"bench {name}", replicate),
                    name=name,
                    checkpoint=Path(scratch) / "checkpoint.pkl",
                    identity={},
                    workers=2,
                )
                wall = time.perf_counter() - start
                scored = replay(as_params(optimum.best[None]), job.scenes)[0]
                test = accuracy_summary(scored, job.scenes, job.index, job.split)["test"]["mean"]
                print(
                    f"{name}, seed {replicate}: train error {optimum.score:.4f}, test accuracy "
                    f"{test:.2f}%, {optimum.evaluations} evaluations in {wall:.0f} s "
                    f"({1000 * wall / optimum.evaluations:.0f} ms each)"
                )


if __name__ == "__main__":
    main()
