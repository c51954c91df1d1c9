"""The thesis's GA beside IPOP-CMA-ES at equal numbers of evaluations (the Distance fit).

On the default config's Distance training trials, each optimiser minimises Eq 4.5's error
from the search box (config chapter4.bounds) with the same budget of objective evaluations
(`--evaluations`), on 2 threads as the pipeline runs it, for `--seeds` seeds each. Written
to reports/benchmarks/: a figure of the best training error against evaluations per run
(optimisers.png) and a JSON of every run; printed: per optimiser the median and the worst
seed's final training error and test accuracy, and the time per evaluation. Needs the
fitting input (`make reproduce`, or its fit_input targets).

    .venv/bin/python -m benchmarks.bench_optimisers [--evaluations 1500] [--seeds 5]
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from dnf_core.policies import PARAMETERS, replay, replay_error  # noqa: E402
from pipeline import config as pipeline_config  # noqa: E402
from pipeline.chapter4.fit import accuracy_summary, as_params, box, nearest_block  # noqa: E402
from pipeline.chapter4.optimise import fit_seed, minimise  # noqa: E402
from pipeline.chapter4.run import Chapter4Settings, prepare  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "reports" / "benchmarks"


def _profiles(section: dict, evaluations: int, populations: list[int]) -> dict[str, dict]:
    """The GA at the thesis's settings, and IPOP-CMA-ES at the default profile's settings
    with each of the given first-run populations (the default's own when none is given)."""
    thesis = section["profiles"]["thesis"]
    population = thesis["population"]
    elite = max(1, int(np.ceil(0.05 * population)))
    quick = section["profiles"]["quick"]
    ipop = {
        f"IPOP-CMA-ES, population {p}" + (" (the default)" if p == quick["population"] else ""): {
            **quick,
            "evaluations": evaluations,
            "population": p,
        }
        for p in populations or [quick["population"]]
    }
    return {
        "GA (the thesis's settings)": {
            **thesis,
            "max_generations": max(0, (evaluations - population) // (population - elite)),
            "stall_generations": 10**6,  # the budget alone ends it, as CMA-ES's
        },
        **ipop,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--evaluations", type=int, default=1500)
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument(
        "--ipop-populations", type=int, nargs="*", default=[],
        help="first-run populations of IPOP-CMA-ES to compare (default: the quick profile's)",
    )  # fmt: skip
    args = parser.parse_args()
    config = pipeline_config.load(ROOT / "config/config.yaml")
    section = config["chapter4"]
    settings = Chapter4Settings(
        seed=config["seed"],
        profile="bench",
        optimiser={},
        grid_cell_m=section["grid_cell_m"],
        train_share=section["train_share"],
        substeps=section["substeps"],
        bounds=section["bounds"],
    )
    job = prepare(
        settings,
        ROOT / "results/motion/individual",
        "distance",
        False,
        False,
    )
    train = job.scenes.subset(job.rows("train"))
    nearest = accuracy_summary(nearest_block(job.scenes), job.scenes, job.index, job.split)
    print(
        f"Distance training set: {train.n_trials} trials, {int(train.valid.sum())} samples; "
        f"nearest-block baseline: test {nearest['test']['mean']:.2f}%"
    )
    runs = []
    with tempfile.TemporaryDirectory() as scratch:
        for name, profile in _profiles(section, args.evaluations, args.ipop_populations).items():
            for replicate in range(1, args.seeds + 1):
                start = time.perf_counter()
                optimum = minimise(
                    lambda g: replay_error(as_params(g), train, 4, substeps=settings.substeps),
                    box(section["bounds"]["policy"], PARAMETERS),
                    profile,
                    seed=fit_seed(config["seed"], f"bench {name}", replicate),
                    name=name,
                    checkpoint=Path(scratch) / "checkpoint.pkl",
                    identity={},
                    workers=2,
                )
                wall = time.perf_counter() - start
                scored = replay(as_params(optimum.best[None]), job.scenes, settings.substeps)[0]
                test = accuracy_summary(scored, job.scenes, job.index, job.split)["test"]["mean"]
                runs.append({"optimiser": name, "seed": replicate, "train_error": optimum.score,
                             "test_accuracy": test, "evaluations": optimum.evaluations,
                             "seconds": wall, "trace": optimum.trace})  # fmt: skip
                print(
                    f"{name}, seed {replicate}: train error {optimum.score:.4f}, test "
                    f"{test:.2f}%, {optimum.evaluations} evaluations in {wall:.0f} s "
                    f"({1000 * wall / optimum.evaluations:.0f} ms each)",
                    flush=True,
                )
    OUT.mkdir(parents=True, exist_ok=True)
    (OUT / "optimisers.json").write_text(json.dumps(runs, indent=1) + "\n")
    fig, ax = plt.subplots(figsize=(7, 4))
    for colour, name in zip(
        plt.get_cmap("tab10").colors[1:], dict.fromkeys(r["optimiser"] for r in runs), strict=False
    ):
        for k, run in enumerate(r for r in runs if r["optimiser"] == name):
            trace = np.array(run["trace"])
            ax.step(trace[:, 0], trace[:, 1], where="post", color=colour, alpha=0.8,
                    label=name if k == 0 else None)  # fmt: skip
    ax.set_xlabel("objective evaluations")
    ax.set_ylabel("best training error (Eq 4.5)")
    ax.set_title(f"Distance fit, {args.seeds} seeds each, equal budgets", fontsize=9)
    ax.legend(frameon=False)
    fig.tight_layout()
    fig.savefig(OUT / "optimisers.png", dpi=150)
    for name in dict.fromkeys(r["optimiser"] for r in runs):
        mine = [r for r in runs if r["optimiser"] == name]
        errors = np.array([r["train_error"] for r in mine])
        tests = np.array([r["test_accuracy"] for r in mine])
        per_evaluation = sum(r["seconds"] for r in mine) / sum(r["evaluations"] for r in mine)
        print(
            f"{name}: training error median {np.median(errors):.4f}, worst {errors.max():.4f}; "
            f"test accuracy median {np.median(tests):.2f}%, worst {tests.min():.2f}%; "
            f"{1000 * per_evaluation:.0f} ms an evaluation"
        )


if __name__ == "__main__":
    main()
