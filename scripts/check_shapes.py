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

from pipeline.io import write_csv
from pipeline.synthetic.cohort import simulate_cohort
from pipeline.synthetic.interviews import simulate_interviews

ROOT = Path(__file__).resolve().parent.parent
# name: (participants per experiment, the car task's 16 participants in, experiments left out)
SHAPES = {
    "n6": (6, False, ()),
    "n12": (12, False, ()),
    "n20-car": (20, True, ()),
    "n40": (40, False, ()),
    "n12-car-no-exp1": (12, True, ("exp1",)),
    "n12-car-no-exp2": (12, True, ("exp2",)),
}


def write_shape(name: str, config: dict, seed: int) -> Path:
    """The shape's hrc_characters, questionnaire_items and interviews CSVs and the overlay
    that names them; returns the overlay's path."""
    n, car, missing = SHAPES[name]
    synthetic = config["synthetic"]
    targets = yaml.safe_load((ROOT / synthetic["hrc"]["targets"]).read_text())
    orders = pd.read_csv(ROOT / targets["car"]["orders"]) if car else None
    cohort_targets = targets if car else {k: v for k, v in targets.items() if k != "car"}
    correlation = synthetic["hrc"]["within_subject_correlation"]
    characters, questionnaire = simulate_cohort(cohort_targets, orders, n, correlation, seed)
    agreement = synthetic["interviews"]["agreement"]
    interviews = simulate_interviews(targets["interviews"], n, agreement, seed)
    directory = Path("data/raw/shapes") / name
    files = {"characters": characters, "questionnaire": questionnaire, "interviews": interviews}
    for stem, frame in files.items():
        write_csv(ROOT / directory / f"{stem}.csv", frame[~frame["experiment"].isin(missing)])
    overlay = ROOT / directory / "config.yaml"
    hrc = {"characters": f"{directory}/characters.csv"}
    hrc["questionnaire"] = f"{directory}/questionnaire.csv"
    overlay.write_text(
        yaml.safe_dump({"input": {"hrc": hrc, "interviews": f"{directory}/interviews.csv"}})
    )
    return overlay


def run_shape(name: str, configfile: str, cores: int, snakemake: str) -> tuple[float, str]:
    """Run the pipeline to the report on the shape; the seconds it took and the summary."""
    overlay = write_shape(name, _config(configfile), seed=7)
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


def _config(configfile: str) -> dict:
    """config/config.yaml with the overlay's top-level sections laid over it (the
    synthetic section the shapes read has no deeper overrides in config/test.yaml)."""
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    overlay = yaml.safe_load((ROOT / configfile).read_text()) or {}
    for section, value in overlay.get("synthetic", {}).items():
        config["synthetic"][section] = {**config["synthetic"][section], **value}
    return config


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
