"""Wall time per generation of the thesis-profile GA (population 200) for each Chapter 4 fit.

A full thesis-profile fit runs until 50 generations pass without improvement, so it takes
at least 51 generations and, on this cohort, usually more; running all five to the end
takes hours on 2 cores. This measures the real cost of the first generations of each fit
(the initial population plus `--generations` more, on 2 threads as the pipeline runs it)
and projects the wall time of 51 and of 150 generations. Needs `make reproduce` to have
written the default config's fitting input.

    .venv/bin/python -m benchmarks.bench_thesis_profile [--generations 2]
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path

import numpy as np
import yaml

from benchmarks.bench_policy_fit import training_scenes
from dnf_core.genetic import GASettings
from pipeline.chapter4.fit import FitSettings, fit_policy

ROOT = Path(__file__).resolve().parents[1]
FITS = (  # name, experiment, condition, shortlist, negotiation
    ("distance", "individual", "distance", False, False),
    ("colour_distance", "individual", "colour_distance", True, False),
    ("negotiation_distance", "dyadic", "distance", False, True),
    ("negotiation_colour", "dyadic", "colour", True, True),
    ("negotiation_colour_distance", "dyadic", "colour_distance", True, True),
)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--generations", type=int, default=2)
    args = parser.parse_args()
    config = yaml.safe_load((ROOT / "config/config.yaml").read_text())
    section = config["chapter4"]
    thesis = section["profiles"]["thesis"]
    totals = np.zeros(2)
    for name, experiment, condition, shortlist, negotiation in FITS:
        train = training_scenes(experiment, config, negotiation, condition, shortlist)
        ga = GASettings(
            population=thesis["population"],
            max_generations=args.generations,
            stall_generations=thesis["stall_generations"],
            seed=config["seed"],
        )
        stamps = []
        start = time.perf_counter()
        fit_policy(
            train,
            FitSettings(ga=ga, negotiation=negotiation),
            on_generation=lambda state, stamps=stamps: stamps.append(time.perf_counter()),
        )
        initial = stamps[0] - start
        per_generation = float(np.mean(np.diff(stamps)))
        projected = initial + per_generation * np.array([51, 150])
        totals += projected
        print(
            f"{name}: {train.n_trials} training trials; initial population {initial:.1f} s, "
            f"{per_generation:.1f} s per generation; 51 generations "
            f"{projected[0] / 60:.1f} min, 150 generations {projected[1] / 60:.1f} min"
        )
    print(
        f"all five fits: {totals[0] / 60:.0f} min at 51 generations each, "
        f"{totals[1] / 60:.0f} min at 150"
    )


if __name__ == "__main__":
    main()
