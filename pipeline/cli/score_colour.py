"""Step: score the Colour policy alone, which has nothing to fit (Tables 4.1, 4.5)."""

from __future__ import annotations

import argparse
from pathlib import Path

from pipeline.chapter4.colour import score_colour_policy
from pipeline.cli.arguments import json_value
from pipeline.cli.fit_options import fit_settings, write_fit


def _colour(args: argparse.Namespace) -> None:
    result, replay = score_colour_policy(fit_settings(args), Path(args.fit_input))
    write_fit(args, result, replay)


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("score-colour", help="score the Colour policy alone (Tables 4.1, 4.5)")
    p.add_argument(
        "--fit-input", required=True, help="results/motion/individual/: the fitting input"
    )
    p.add_argument("--seed", type=int, required=True, help="the run's seed (the split)")
    p.add_argument("--settings", type=json_value, required=True, help="JSON, as for fit-policy")
    p.add_argument("--start", type=json_value, help=argparse.SUPPRESS)
    p.add_argument("--out", required=True, help="output JSON (a fit result, profile 'fixed')")
    p.add_argument("--replay", required=True, help="output per-sample predictions (Parquet)")
    p.set_defaults(func=_colour)
