"""Step: fit one Chapter 4 policy model (Sections 4.5-4.8, Table 4.1)."""

from __future__ import annotations

import argparse
from pathlib import Path

from pipeline.chapter4.run import fit_individual
from pipeline.cli.fit_options import add_fit_options, fit_settings, write_fit
from pipeline.motion_study import INDIVIDUAL_MODELS


def _policy(args: argparse.Namespace) -> None:
    result, replay = fit_individual(
        fit_settings(args),
        args.model,
        args.replicate,
        Path(args.fit_input),
        Path(args.checkpoint),
        args.workers,
    )
    write_fit(args, result, replay)


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("fit-policy", help="fit one policy model (Table 4.1)")
    p.add_argument("--model", required=True, choices=list(INDIVIDUAL_MODELS))
    add_fit_options(p)
    p.set_defaults(func=_policy)
