"""Step: Tables 4.4 and 4.5, the networks' runs beside the DNF fits (Section 4.10)."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from pipeline import registry
from pipeline.chapter4.result import read_fits
from pipeline.cli.chapter4_outputs import layers
from pipeline.cli.rule_exhibits import write_rule_exhibits
from pipeline.exhibits.chapter4.networks import ann_tables
from pipeline.reproduction.compare import read_reported


def _ann_tables(args: argparse.Namespace) -> None:
    runs = [json.loads(Path(p).read_text()) for p in args.runs]
    search = json.loads(Path(args.search).read_text())
    reported = read_reported(args.reported)
    precision = registry.precision_of("ann_tables")
    tables = ann_tables(runs, search, read_fits(args.fits), layers(args), reported, precision)
    write_rule_exhibits("ann_tables", tables, args, reported=reported)


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("ann-tables", help="Tables 4.4 and 4.5 from the network runs and the fits")
    p.add_argument("--runs", nargs="+", required=True, help="fit-ann JSONs")
    p.add_argument("--search", required=True, help="the MLP search's JSON")
    p.add_argument("--fits", nargs="+", required=True, help="policy-model fit JSONs")
    p.add_argument("--layers", nargs="+", required=True, help="negotiation-layer fit JSONs")
    p.add_argument("--reported", required=True, help="data/reported/thesis_numbers.csv")
    p.add_argument("--data-label", required=True, help="data source named in the captions")
    p.add_argument("--tables-dir", required=True)
    p.add_argument("--comparisons-dir", required=True, help="per-table comparison CSVs")
    p.set_defaults(func=_ann_tables)
