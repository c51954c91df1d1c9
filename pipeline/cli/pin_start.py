"""Command: pin fit results as the quick profile's starting parameters (config
chapter4.start), with their provenance."""

from __future__ import annotations

import argparse

import yaml

from pipeline.chapter4.result import FitResult
from pipeline.chapter4.start import pinned
from pipeline.io import write_text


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


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("pin-start", help="pin fit results as the quick profile's start file")
    p.add_argument("--fits", nargs="+", required=True, help="fit JSONs (one replicate each)")
    p.add_argument("--command", required=True, help="the command that made them")
    p.add_argument("--commit", required=True, help="the commit they were made with")
    p.add_argument("--config", required=True, help="the config files they were made with")
    p.add_argument("--out", required=True, help="output YAML (config/chapter4_start.yaml)")
    p.set_defaults(func=_pin)
