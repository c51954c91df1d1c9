"""What the Chapter 4 fit steps share on the command line: their options, their settings and
how they write a fit (the steps themselves are one module each, so that a step's code
fingerprint is the code it runs)."""

from __future__ import annotations

import argparse

from pipeline.chapter4.result import FitResult
from pipeline.chapter4.run import Chapter4Settings
from pipeline.cli.arguments import json_value
from pipeline.ingest.motion import write_parquet
from pipeline.io import write_text


def fit_settings(args: argparse.Namespace) -> Chapter4Settings:
    """The fit's settings: the config's chapter4 section and this fit's pinned start."""
    return Chapter4Settings(seed=args.seed, start=args.start, **args.settings)


def write_fit(args: argparse.Namespace, result: FitResult, replay) -> None:
    write_parquet(args.replay, replay)
    write_text(args.out, result.to_json())


def add_fit_options(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--fit-input",
        required=True,
        help="results/motion/<experiment>/: the fitting-input step's directory (fit_input.parquet, "
        "blocks.parquet, picks.parquet; the dyads' dyad_interaction.parquet)",
    )
    p.add_argument("--replicate", type=int, required=True, help="seeded replicate: 1, 2, ...")
    p.add_argument("--seed", type=int, required=True, help="the run's seed (split, fit seeds)")
    p.add_argument(
        "--settings",
        type=json_value,
        required=True,
        help="JSON: profile, optimiser (the profile's settings), grid_cell_m, train_share, "
        "substeps, bounds, negotiation_training (the config's chapter4 section, profile "
        "resolved)",
    )
    p.add_argument(
        "--start",
        type=json_value,
        help="JSON: pinned starting parameters of this fit, with their provenance",
    )
    p.add_argument("--workers", type=int, default=2, help="threads scoring the population (2)")
    p.add_argument("--checkpoint", required=True, help="optimiser state after each generation")
    p.add_argument("--out", required=True, help="output fit JSON")
    p.add_argument("--replay", required=True, help="output per-sample predictions (Parquet)")
