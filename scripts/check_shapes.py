"""Every HRC dataset shape through the real entry point, to the report.

For each shape (participants per experiment, with or without the car task, an experiment
left out) this writes the cohort as a user's own CSV files under data/raw/shapes/, points
`input.hrc` and `input.interviews` at them with a config overlay, runs
`scripts/run-pipeline` to the report and the manifest, and checks the report
(`pipeline check-report`). Only the HRC side reruns between shapes (the fits, the networks
and the closed loop are the first run's). tests/pipeline/test_dataset_shapes.py runs the
same shapes through the steps' functions in-process, in CI; this is the slow, whole-run
check (`make check-shapes`), run by hand.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import yaml

from pipeline.config import load
from pipeline.io import write_csv
from pipeline.synthetic.shapes import SHAPES, shape_cohort

ROOT = Path(__file__).resolve().parent.parent


def write_shape(name: str, config: dict, seed: int) -> Path:
    """The shape's characters, questionnaire and interviews CSVs and the overlay that
    names them; returns the overlay's path."""
    synthetic = config["synthetic"]
    targets = yaml.safe_load((ROOT / synthetic["hrc"]["targets"]).read_text())
    orders = pd.read_csv(ROOT / targets["car"]["orders"])
    correlation = synthetic["hrc"]["within_subject_correlation"]
    agreement = synthetic["interviews"]["agreement"]
    tables = shape_cohort(name, targets, orders, correlation, agreement, seed)
    directory = Path("data/raw/shapes") / name
    for stem, frame in tables.items():
        write_csv(ROOT / directory / f"{stem}.csv", frame)
    overlay = ROOT / directory / "config.yaml"
    hrc = {"characters": f"{directory}/characters.csv"}
    hrc["questionnaire"] = f"{directory}/questionnaire.csv"
    overlay.write_text(
        yaml.safe_dump({"input": {"hrc": hrc, "interviews": f"{directory}/interviews.csv"}})
    )
    return overlay


def run_shape(name: str, configfile: str, cores: int, snakemake: str) -> tuple[float, str]:
    """Run the pipeline to the report on the shape; the seconds it took and the summary."""
    config = load(ROOT / "config" / "config.yaml", ROOT / configfile)
    overlay = write_shape(name, config, seed=7)
    command = [
        "scripts/run-pipeline",
        "reports/report.html",  # before the options that take several values
        "reports/manifest.sha256",
        "--cores",
        str(cores),
        "--logger",
        "hrc-console",
        "--configfile",
        configfile,
        str(overlay.relative_to(ROOT)),
    ]
    start = time.monotonic()
    subprocess.run(command, cwd=ROOT, check=True, env={**os.environ, "SNAKEMAKE_BIN": snakemake})
    seconds = time.monotonic() - start
    python = [sys.executable, "-m", "pipeline"]
    subprocess.run([*python, "check-report", "reports/report.html"], cwd=ROOT, check=True)
    summary = subprocess.run(
        [*python, "summary"], cwd=ROOT, check=True, capture_output=True, text=True
    ).stdout
    return seconds, summary


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("shapes", nargs="*", default=list(SHAPES), help="default: all")
    parser.add_argument("--configfile", default="config/test.yaml", help="the run's overlay")
    parser.add_argument("--cores", type=int, default=2)
    parser.add_argument("--snakemake", default=str(ROOT / ".venv/bin/snakemake"))
    args = parser.parse_args(argv)
    unknown = sorted(set(args.shapes) - set(SHAPES))
    if unknown:
        parser.error(f"unknown shapes {unknown}; expected some of {list(SHAPES)}")
    timings = []
    for name in args.shapes:
        print(f"check-shapes: {name} {SHAPES[name]}", flush=True)
        seconds, summary = run_shape(name, args.configfile, args.cores, args.snakemake)
        print(summary, flush=True)
        timings.append(f"{name}: {seconds:.0f} s")
    print("check-shapes: every shape built its report: " + ", ".join(timings))


if __name__ == "__main__":
    main()
