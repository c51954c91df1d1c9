"""A config's synthetic motion cohort and fitting inputs, written as the pipeline writes them
(the validated logs per experiment in `<experiment>/`, the fitting input's files in
`<experiment>_fit_input/`), for tests that run steps."""

from pathlib import Path

from pipeline.ingest.motion import TABLES, write_parquet
from pipeline.measures.dyads import dyad_trial_interaction
from pipeline.measures.motion import fit_input, fit_input_paths
from pipeline.synthetic.motion import motion_settings, simulate_motion


def fit_input_dir(root: Path, experiment: str) -> Path:
    return root / f"{experiment}_fit_input"


def write_cohort(root: Path, config: dict) -> Path:
    settings = motion_settings(config["synthetic"]["motion"])
    for experiment in ("individual", "dyadic"):
        logs = simulate_motion(experiment, config["seed"], settings)
        for name in TABLES:
            write_parquet(root / experiment / f"{name}.parquet", logs[name])
        dyads = experiment == "dyadic"
        out = fit_input_paths(fit_input_dir(root, experiment), interaction=dyads)
        samples = fit_input(logs["samples"], logs["picks"], config["motion"]["downsample"])
        write_parquet(out["samples"], samples)
        write_parquet(out["blocks"], logs["blocks"])
        write_parquet(out["picks"], logs["picks"])
        if dyads:
            interaction = dyad_trial_interaction(logs["samples"], logs["blocks"], logs["picks"])
            write_parquet(out["interaction"], interaction)
    return root
