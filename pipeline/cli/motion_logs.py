"""What the motion logs' exhibit steps share on the command line: both experiments'
validated log directories and the captions' data label."""

from __future__ import annotations

import argparse

from pipeline.ingest.motion import read_validated_logs
from pipeline.task_geometry import EXPERIMENTS


def add_experiment_logs(p: argparse.ArgumentParser) -> None:
    for experiment in EXPERIMENTS:
        p.add_argument(f"--{experiment}", required=True, help=f"{experiment} log directory")
    p.add_argument("--data-label", required=True, help="data source named in the caption")


def both_experiments(args: argparse.Namespace) -> dict[str, dict]:
    return {e: read_validated_logs(getattr(args, e)) for e in EXPERIMENTS}
