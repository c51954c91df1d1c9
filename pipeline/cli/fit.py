"""Steps that fit the Chapter 4 models with the thesis's GA (Sections 4.5-4.8)."""

from __future__ import annotations

import argparse
from pathlib import Path

from pipeline.chapter4.result import FitResult
from pipeline.chapter4.run import (
    Chapter4Settings,
    fit_individual,
    fit_negotiation_layer,
)
from pipeline.cli.arguments import json_value
from pipeline.constants import INDIVIDUAL_MODELS, NEGOTIATION_MODELS
from pipeline.ingest.motion import write_parquet
from pipeline.io import write_text


def _settings(args: argparse.Namespace) -> Chapter4Settings:
    return Chapter4Settings(seed=args.seed, **args.settings)


def _write(args: argparse.Namespace, result: FitResult, replay) -> None:
    write_parquet(args.replay, replay)
    write_text(args.out, result.to_json())


def _policy(args: argparse.Namespace) -> None:
    result, replay = fit_individual(
        _settings(args),
        args.model,
        Path(args.fit_input),
        Path(args.logs),
        Path(args.checkpoint),
        args.workers,
    )
    _write(args, result, replay)


def _negotiation(args: argparse.Namespace) -> None:
    result, replay = fit_negotiation_layer(
        _settings(args),
        args.condition,
        FitResult.read(args.individual_fit),
        Path(args.fit_input),
        Path(args.logs),
        Path(args.checkpoint),
        args.workers,
    )
    _write(args, result, replay)


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--fit-input", required=True, help="results/motion/<experiment>/fit_input.parquet"
    )
    p.add_argument("--logs", required=True, help="the experiment's log directory (blocks, picks)")
    p.add_argument("--seed", type=int, required=True, help="the run's seed (split, GA)")
    p.add_argument(
        "--settings",
        type=json_value,
        required=True,
        help="JSON: profile, ga (the profile's GA settings), grid_cell_m, train_share, "
        "substeps, negotiation_training (the config's chapter4 section, profile resolved)",
    )
    p.add_argument("--workers", type=int, default=2, help="threads scoring the population (2)")
    p.add_argument("--checkpoint", required=True, help="GA state after each generation; resumed")
    p.add_argument("--out", required=True, help="output fit JSON")
    p.add_argument("--replay", required=True, help="output per-sample predictions (Parquet)")


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("fit-policy", help="fit one individual policy model (Table 4.1) with the GA")
    p.add_argument("--model", required=True, choices=list(INDIVIDUAL_MODELS))
    _common(p)
    p.set_defaults(func=_policy)

    p = sub.add_parser("fit-negotiation", help="fit the negotiation layer for one dyadic condition")
    p.add_argument("--condition", required=True, choices=list(NEGOTIATION_MODELS))
    p.add_argument("--individual-fit", required=True, help="fit JSON of the individual model")
    _common(p)
    p.set_defaults(func=_negotiation)
