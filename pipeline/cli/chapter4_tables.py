"""Step: Tables 4.1-4.3 and Section 4.9's correlations from this run's fits, and the
conflicts figure."""

from __future__ import annotations

import argparse

import pandas as pd

from pipeline import registry
from pipeline.chapter4.result import read_fits
from pipeline.cli.chapter4_outputs import layers
from pipeline.cli.rule_exhibits import write_rule_exhibits
from pipeline.exhibits.chapter4.figures import conflicts_figure
from pipeline.exhibits.chapter4.tables import LAYER_LABELS, chapter4_tables
from pipeline.reproduction.compare import read_reported


def _tables(args: argparse.Namespace) -> None:
    participants = pd.read_parquet(args.participants)
    reported = read_reported(args.reported)
    precision = registry.precision_of("chapter4_tables")
    fitted_layers = layers(args)
    built = chapter4_tables(read_fits(args.fits), fitted_layers, participants, reported, precision)
    built["conflicts"] = conflicts_figure(fitted_layers, LAYER_LABELS)
    write_rule_exhibits("chapter4_tables", built, args, reported=reported)


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("chapter4-tables", help="Tables 4.1-4.3 and Section 4.9 from the fits")
    p.add_argument("--fits", nargs="+", required=True, help="policy-model fit JSONs (replicates)")
    p.add_argument("--layers", nargs="+", required=True, help="negotiation-layer fit JSONs")
    p.add_argument(
        "--participants", required=True, help="the dyadic experiment's validated participants"
    )
    p.add_argument("--reported", required=True, help="data/reported/thesis_numbers.csv")
    p.add_argument("--data-label", required=True, help="data source named in the captions")
    p.add_argument("--tables-dir", required=True)
    p.add_argument("--comparisons-dir", required=True, help="per-table comparison CSVs")
    p.add_argument("--figures-dir", required=True, help="output directory of the conflicts figure")
    p.set_defaults(func=_tables)
