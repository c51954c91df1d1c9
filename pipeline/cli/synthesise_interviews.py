"""Step: write the seeded synthetic interview codes (Sections 5.8.1-5.8.2, the embedded
default input)."""

from __future__ import annotations

import argparse
from pathlib import Path

import yaml

from pipeline.io import write_csv
from pipeline.synthetic.interviews import simulate_interviews


def _interviews(args: argparse.Namespace) -> None:
    targets = yaml.safe_load(Path(args.targets).read_text())["interviews"]
    write_csv(
        args.out, simulate_interviews(targets, args.n_participants, args.agreement, args.seed)
    )


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("synthesise-interviews", help="write the seeded synthetic interview codes")
    p.add_argument("--targets", required=True, help="calibration targets YAML (interviews key)")
    p.add_argument("--n-participants", type=int, required=True, help="per experiment")
    p.add_argument(
        "--agreement",
        type=float,
        required=True,
        help="chance a Q3 answer follows the Q2 answer where counts allow",
    )
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--out", required=True, help="output interviews.csv")
    p.set_defaults(func=_interviews)
