"""Step: write one experiment's seeded synthetic motion logs (Chapter 4's human-human task),
in the schema real logs follow."""

from __future__ import annotations

import argparse
from pathlib import Path

from pipeline.cli.arguments import json_value
from pipeline.ingest.motion import TABLES, write_parquet
from pipeline.synthetic.motion import motion_settings, simulate_motion
from pipeline.task_geometry import EXPERIMENTS


def _synthesise(args: argparse.Namespace) -> None:
    tables = simulate_motion(args.experiment, args.seed, motion_settings(args.settings))
    for name in TABLES:
        write_parquet(Path(args.out_dir) / f"{name}.parquet", tables[name])


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("synthesise-motion", help="write the seeded synthetic motion logs (Ch. 4)")
    p.add_argument("--experiment", required=True, choices=EXPERIMENTS)
    p.add_argument(
        "--settings",
        type=json_value,
        required=True,
        help="the config's synthetic.motion section as JSON (keys of MotionSettings)",
    )
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--out-dir", required=True, help="directory for the four Parquet tables")
    p.set_defaults(func=_synthesise)
