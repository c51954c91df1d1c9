"""The step that assembles the reproduction ledger from the per-table comparisons."""

from __future__ import annotations

import argparse

import pandas as pd

from pipeline.io import write_csv, write_text
from pipeline.reproduction import ledger
from pipeline.reproduction.compare import read_reported


def _ledger(args: argparse.Namespace) -> None:
    reported = read_reported(args.reported)
    frames = [pd.read_csv(p, dtype={"table": str, "printed": str}) for p in args.comparisons]
    rows = ledger.build(reported, pd.concat(frames, ignore_index=True))
    write_csv(args.csv, rows)
    write_text(args.markdown, ledger.markdown(rows, args.data_label))


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("ledger", help="the reproduction ledger: derived, data, by-construction")
    p.add_argument("--reported", required=True, help="data/reported/thesis_numbers.csv")
    p.add_argument("--comparisons", nargs="+", required=True, help="per-table comparison CSVs")
    p.add_argument("--data-label", required=True, help="data source named in the ledger")
    p.add_argument("--csv", required=True, help="output reports/ledger.csv")
    p.add_argument("--markdown", required=True, help="output reports/ledger.md")
    p.set_defaults(func=_ledger)
