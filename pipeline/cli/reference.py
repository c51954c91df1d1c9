"""A by-hand tool, not a pipeline step: ship fit results as the reference fits the default
run builds Tables 4.1-4.3 and Figs 4.3-4.5 from (`pipeline.chapter4.reference`). A module of
its own so that the fit steps' code fingerprint does not include it."""

from __future__ import annotations

import argparse
from pathlib import Path

from pipeline.chapter4.reference import ship


def _ship(args: argparse.Namespace) -> None:
    about = {
        "profile": args.profile,
        "optimiser": args.optimiser,
        "replicates": args.replicates,
        "commit": args.commit,
        "config": args.config,
        "command": args.command,
        "minutes": args.minutes,
        "machine": args.machine,
    }
    inputs = {"individual": Path(args.individual_fit_input), "dyadic": Path(args.dyadic_fit_input)}
    ship(args.fits, inputs, Path(args.out), about)


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("ship-fits", help="ship fit results as the reference fits, with provenance")
    p.add_argument("--fits", nargs="+", required=True, help="fit JSONs (every replicate)")
    p.add_argument("--individual-fit-input", required=True, help="the fitting input they used")
    p.add_argument("--dyadic-fit-input", required=True, help="the fitting input they used")
    for name, what in (
        ("profile", "the profile they were fitted with"),
        ("optimiser", "its settings, as words"),
        ("commit", "the commit they were made with"),
        ("config", "the config files they were made with"),
        ("command", "the command that made them"),
        ("machine", "the CPU and how loaded it was"),
    ):
        p.add_argument(f"--{name}", required=True, help=what)
    p.add_argument("--replicates", type=int, required=True, help="seeded replicates per fit")
    p.add_argument("--minutes", type=float, required=True, help="wall time of the fits")
    p.add_argument("--out", required=True, help="data/chapter4/reference_fits")
    p.set_defaults(func=_ship)
