"""What the steps rendering Chapter 4's exhibits share: the layers by condition, the
fitting inputs the shipped fits are checked against (the steps are one module each, so
that a step's code fingerprint is its code)."""

from __future__ import annotations

import argparse
from pathlib import Path

from pipeline.chapter4.result import read_fits
from pipeline.measures.motion import fit_input_paths


def layers(args: argparse.Namespace) -> dict:
    """The layer fits (--layers) by condition."""
    return {k.removeprefix("negotiation_"): v for k, v in read_fits(args.layers).items()}


def fit_inputs(args: argparse.Namespace) -> dict[str, Path]:
    """This run's fitting samples, to compare with the ones the shipped fits were fitted to."""
    return {
        e: fit_input_paths(getattr(args, f"{e}_fit_input"))["samples"]
        for e in ("individual", "dyadic")
    }
