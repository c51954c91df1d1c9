"""Steps that fit the Chapter 4 models (Sections 4.5-4.8): a policy model, or a
negotiation layer on top of one."""

from __future__ import annotations

import argparse
from pathlib import Path

import yaml

from pipeline.chapter4.colour import score_colour_policy
from pipeline.chapter4.result import FitResult
from pipeline.chapter4.run import Chapter4Settings, fit_individual, fit_negotiation_layer
from pipeline.chapter4.start import pinned
from pipeline.cli.arguments import json_value
from pipeline.ingest.motion import write_parquet
from pipeline.io import write_text
from pipeline.motion_study import INDIVIDUAL_MODELS, NEGOTIATION_LAYERS


def _settings(args: argparse.Namespace) -> Chapter4Settings:
    """The fit's settings: the config's chapter4 section and this fit's pinned start."""
    return Chapter4Settings(seed=args.seed, start=args.start, **args.settings)


def _write(args: argparse.Namespace, result: FitResult, replay) -> None:
    write_parquet(args.replay, replay)
    write_text(args.out, result.to_json())


def _policy(args: argparse.Namespace) -> None:
    result, replay = fit_individual(
        _settings(args),
        args.model,
        args.replicate,
        Path(args.fit_input),
        Path(args.logs),
        Path(args.checkpoint),
        args.workers,
    )
    _write(args, result, replay)


def _negotiation(args: argparse.Namespace) -> None:
    result, replay = fit_negotiation_layer(
        _settings(args),
        args.layer,
        args.replicate,
        FitResult.read(args.individual_fit),
        Path(args.fit_input),
        Path(args.logs),
        Path(args.checkpoint),
        args.workers,
    )
    _write(args, result, replay)


def _colour(args: argparse.Namespace) -> None:
    result, replay = score_colour_policy(_settings(args), Path(args.fit_input), Path(args.logs))
    _write(args, result, replay)


def _pin(args: argparse.Namespace) -> None:
    fits = [FitResult.read(p) for p in args.fits]
    provenance = {"command": args.command, "commit": args.commit, "config": args.config}
    header = (
        "# Starting parameters of the quick profile's fits (config chapter4.start), pinned\n"
        "# from a thesis-profile run with the provenance below; a fit started from them\n"
        "# replays their recorded training error (tests/pipeline/chapter4/test_start.py).\n"
    )
    body = yaml.safe_dump(pinned(fits, provenance), sort_keys=False, width=100)
    write_text(args.out, header + body)


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--fit-input", required=True, help="results/motion/<experiment>/fit_input.parquet"
    )
    p.add_argument("--logs", required=True, help="the experiment's log directory (blocks, picks)")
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


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("pin-start", help="pin fit results as the quick profile's start file")
    p.add_argument("--fits", nargs="+", required=True, help="fit JSONs (one replicate each)")
    p.add_argument("--command", required=True, help="the command that made them")
    p.add_argument("--commit", required=True, help="the commit they were made with")
    p.add_argument("--config", required=True, help="the config files they were made with")
    p.add_argument("--out", required=True, help="output YAML (config/chapter4_start.yaml)")
    p.set_defaults(func=_pin)

    p = sub.add_parser("score-colour", help="score the Colour policy alone (Tables 4.1, 4.5)")
    p.add_argument("--fit-input", required=True, help="results/motion/individual/fit_input.parquet")
    p.add_argument("--logs", required=True, help="the individual log directory (blocks, picks)")
    p.add_argument("--seed", type=int, required=True, help="the run's seed (the split)")
    p.add_argument("--settings", type=json_value, required=True, help="JSON, as for fit-policy")
    p.add_argument("--start", type=json_value, help=argparse.SUPPRESS)
    p.add_argument("--out", required=True, help="output JSON (a fit result, profile 'fixed')")
    p.add_argument("--replay", required=True, help="output per-sample predictions (Parquet)")
    p.set_defaults(func=_colour)

    p = sub.add_parser("fit-policy", help="fit one policy model (Table 4.1)")
    p.add_argument("--model", required=True, choices=list(INDIVIDUAL_MODELS))
    _common(p)
    p.set_defaults(func=_policy)

    p = sub.add_parser("fit-negotiation", help="fit one negotiation layer (Tables 4.2-4.3)")
    p.add_argument("--layer", required=True, choices=list(NEGOTIATION_LAYERS))
    p.add_argument("--individual-fit", required=True, help="fit JSON of its policy model")
    _common(p)
    p.set_defaults(func=_negotiation)
