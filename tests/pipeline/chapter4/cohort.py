"""A config's synthetic motion cohort and fitting inputs, written as the pipeline writes them
(the logs per experiment and `<experiment>_fit_input.parquet`), for tests that run steps."""

from pathlib import Path

from pipeline.ingest.motion import TABLES, write_parquet
from pipeline.measures.motion import fit_input
from pipeline.synthetic.motion import motion_settings, simulate_motion


def write_cohort(root: Path, config: dict) -> Path:
    settings = motion_settings(config["synthetic"]["motion"])
    for experiment in ("individual", "dyadic"):
        logs = simulate_motion(experiment, config["seed"], settings)
        for name in TABLES:
            write_parquet(root / experiment / f"{name}.parquet", logs[name])
        samples = fit_input(logs["samples"], logs["picks"], config["motion"]["downsample"])
        write_parquet(root / f"{experiment}_fit_input.parquet", samples)
    return root
