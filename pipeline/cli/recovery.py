"""The parameter-recovery step: simulate and fit one generating set (its exhibits are
`pipeline.cli.recovery_exhibits`, a step of their own)."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from pipeline.chapter4.recovery import RecoverySettings, recover
from pipeline.cli.arguments import json_value
from pipeline.io import write_text


def _recover(args: argparse.Namespace) -> None:
    settings = RecoverySettings(seed=args.seed, **args.settings)
    record = recover(settings, args.set, Path(args.checkpoint), args.workers)
    write_text(args.out, json.dumps(record, indent=2) + "\n")


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("recover", help="parameter recovery: simulate and fit one generating set")
    p.add_argument("--set", type=int, required=True, help="generating set 1, 2, ...")
    p.add_argument("--seed", type=int, required=True, help="the run's seed")
    p.add_argument(
        "--settings",
        type=json_value,
        required=True,
        help="JSON: sets, participants, sensory_noise_m, spread, reference, optimiser, "
        "grid_cell_m, train_share, downsample, substeps, bounds (config chapter4.recovery "
        "and the fits')",
    )
    p.add_argument("--workers", type=int, default=2, help="threads scoring the population (2)")
    p.add_argument("--checkpoint", required=True, help="optimiser state after each generation")
    p.add_argument("--out", required=True, help="output record (JSON)")
    p.set_defaults(func=_recover)
