"""Step: fit one negotiation layer on top of its fitted policy model (Tables 4.2-4.3)."""

from __future__ import annotations

import argparse
from pathlib import Path

from pipeline.chapter4.layer_fit import fit_negotiation_layer
from pipeline.chapter4.result import FitResult
from pipeline.cli.fit_options import add_fit_options, fit_settings, write_fit
from pipeline.motion_study import NEGOTIATION_LAYERS


def _negotiation(args: argparse.Namespace) -> None:
    result, replay = fit_negotiation_layer(
        fit_settings(args),
        args.layer,
        args.replicate,
        FitResult.read(args.individual_fit),
        Path(args.fit_input),
        Path(args.checkpoint),
        args.workers,
    )
    write_fit(args, result, replay)


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("fit-negotiation", help="fit one negotiation layer (Tables 4.2-4.3)")
    p.add_argument("--layer", required=True, choices=list(NEGOTIATION_LAYERS))
    p.add_argument("--individual-fit", required=True, help="fit JSON of its policy model")
    add_fit_options(p)
    p.set_defaults(func=_negotiation)
