"""Cost of the PyMC estimation table: model compile and sampling per comparison.

Runs the eight Experiment 2 comparisons of ``table_bayes_estimation_exp2`` on a fresh
synthetic cohort with the main config's sampler settings.

    .venv/bin/python -m benchmarks.bench_pymc
"""

from __future__ import annotations

import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    start = time.perf_counter()
    from analysis.bayes_estimation import PairedDifferenceModel, SamplerSettings
    from analysis.bayesian import normalise
    from pipeline.measures.hrc import paired_values, participant_measures
    from pipeline.synthetic.hrc import simulate_hrc

    imported = time.perf_counter()
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    targets = yaml.safe_load((ROOT / "config" / "synthetic_targets.yaml").read_text())
    measures = participant_measures(*simulate_hrc(targets, 40, 0.5, config["seed"]))
    est = config["bayes_estimation"]
    settings = SamplerSettings(
        **{k: est[k] for k in ("draws", "tune", "chains", "target_accept", "hdi_prob")}
    )
    models = {}
    print(f"imports (pymc, pytensor, arviz): {imported - start:.1f} s")
    for k, measure in enumerate(config["bayes"]["rope"]):
        wide = paired_values(measures, "exp2", measure)
        x, y = normalise(wide["negotiation"].to_numpy(), wide["wizard"].to_numpy(), "max")
        likelihood = "normal" if measure in est["normal_likelihood"] else "student_t"
        t0 = time.perf_counter()
        first = likelihood not in models
        model = models.setdefault(likelihood, PairedDifferenceModel(40, likelihood))
        model.fit(x - y, config["bayes"]["rope"][measure], config["seed"] + k, settings)
        label = " (first use of this model: includes compiling)" if first else ""
        print(f"{measure:24} {likelihood:10} {time.perf_counter() - t0:5.1f} s{label}")
    print(f"total: {time.perf_counter() - start:.1f} s")


if __name__ == "__main__":
    main()
