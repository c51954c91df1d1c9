"""What the steps rendering Chapter 4's exhibits share: writing tables with their
comparisons, the layers by condition, the fitting inputs the shipped fits are checked
against (the steps are one module each, so that a step's code fingerprint is its code)."""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from pipeline import registry
from pipeline.chapter4.result import read_fits
from pipeline.exhibits.render import write_table
from pipeline.io import write_csv
from pipeline.measures.motion import fit_input_paths
from pipeline.reproduction.compare import compare


def write_compared(tables: dict, reported: pd.DataFrame, args: argparse.Namespace) -> None:
    """Tables and their comparisons with the printed numbers (kind data: the motion cohort
    is not calibrated to them)."""
    for table_id, built in tables.items():
        write_table(table_id, built, args.data_label, Path(args.tables_dir) / table_id)
        keys = registry.entry(table_id)["reported"]
        compared = pd.concat([compare(reported, key, built.values) for key in keys])
        write_csv(Path(args.comparisons_dir) / f"{table_id}.csv", compared)


def layers(args: argparse.Namespace) -> dict:
    """The layer fits (--layers) by condition."""
    return {k.removeprefix("negotiation_"): v for k, v in read_fits(args.layers).items()}


def fit_inputs(args: argparse.Namespace) -> dict[str, Path]:
    """This run's fitting samples, to compare with the ones the shipped fits were fitted to."""
    return {
        e: fit_input_paths(getattr(args, f"{e}_fit_input"))["samples"]
        for e in ("individual", "dyadic")
    }
