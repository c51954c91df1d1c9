"""The step that assembles the reproduction ledger from the per-table comparisons, and
judges the thesis's headline claims from it."""

from __future__ import annotations

import argparse

import pandas as pd

from pipeline.io import write_csv, write_text
from pipeline.reproduction import claims, ledger
from pipeline.reproduction.compare import read_reported


def _ledger(args: argparse.Namespace) -> None:
    reported = read_reported(args.reported)
    real = set(args.real_comparisons)
    frames = [
        pd.read_csv(p, dtype={"table": str, "printed": str}).assign(
            input="real" if p in real else "simulated"
        )
        for p in args.comparisons
    ]
    rows = ledger.build(reported, pd.concat(frames, ignore_index=True))
    effects = pd.read_csv(args.effects, dtype=str) if args.effects else None
    judged = claims.verdicts(claims.read_claims(args.claims), reported, rows, effects, args.alpha)
    write_csv(args.csv, rows)
    write_csv(args.claims_csv, judged)
    write_text(args.markdown, ledger.markdown(rows, args.data_label, judged))


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "ledger",
        help="the reproduction ledger (derived, data, by-construction, design rows) "
        "and a verdict per headline claim",
    )
    p.add_argument("--reported", required=True, help="data/reported/thesis_numbers.csv")
    p.add_argument("--comparisons", nargs="+", required=True, help="per-table comparison CSVs")
    p.add_argument("--claims", required=True, help="data/reported/claims.yaml")
    p.add_argument(
        "--effects", help="the closed-loop effects table (CSV): the simulation's predictions"
    )
    p.add_argument("--alpha", type=float, required=True, help="significance level (config)")
    p.add_argument(
        "--real-comparisons",
        nargs="*",
        default=[],
        help="the comparison CSVs computed from real inputs (the rest are simulated): "
        "their data rows can be evidence for the claims",
    )
    p.add_argument("--data-label", required=True, help="data source named in the ledger")
    p.add_argument("--csv", required=True, help="output reports/ledger.csv")
    p.add_argument("--claims-csv", required=True, help="output reports/claims.csv")
    p.add_argument("--markdown", required=True, help="output reports/ledger.md")
    p.set_defaults(func=_ledger)
