"""Step of the generic `figure` rule: one registry figure, as PNG and PDF."""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd

from pipeline import registry
from pipeline.errors import NoData
from pipeline.exhibits.figure_files import not_drawn, save_figure
from pipeline.exhibits.figures import draw
from pipeline.reproduction.compare import read_reported


def _figure(args: argparse.Namespace) -> None:
    entry = registry.entry(args.id)
    try:
        # the thesis's printed numbers are read as strings first: "5.10" is not 5.1
        data = (
            read_reported(args.data)
            if entry.get("dataset") == "reported"
            else pd.read_csv(args.data)
        )
        fig, detail = draw(entry, data), ""
    except NoData as reason:
        fig, detail = not_drawn(str(reason)), f"n/a: {reason}."
    save_figure(fig, args.id, args.data_label, Path(args.prefix), detail)


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("figure", help="draw one registry figure as PNG and PDF")
    p.add_argument("--id", required=True, help=f"one of: {', '.join(registry.generic_figures())}")
    p.add_argument(
        "--data", required=True, help="participant_measures.csv, or car_trials.csv (car task)"
    )
    p.add_argument("--data-label", required=True, help="data source named in the caption")
    p.add_argument("--prefix", required=True, help="output stem, e.g. reports/figures/fig_5_2")
    p.set_defaults(func=_figure)
