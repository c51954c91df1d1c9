"""Step of the generic `table` rule: one registry table, with its comparison."""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd
import yaml

from pipeline import registry
from pipeline.cli.arguments import json_value
from pipeline.errors import InputError, NoData
from pipeline.exhibits.build import build
from pipeline.exhibits.render import write_table
from pipeline.exhibits.table import not_available
from pipeline.io import write_csv
from pipeline.reproduction.compare import calibrated_rows, compare, read_reported

DATASETS = ("measures", "interviews", "characters", "car")


def _data(path: Path) -> pd.DataFrame:
    """A dataset: a validated input's typed copy (Parquet) or a derived table (CSV)."""
    return pd.read_parquet(path) if path.suffix == ".parquet" else pd.read_csv(path)


def _table(args: argparse.Namespace) -> None:
    entry = registry.entry(args.id)
    if "rule" in entry:
        raise InputError(f"table {args.id} is built by the {entry['rule']} step, not `table`")
    dataset = entry.get("dataset", "measures")
    try:
        built = build(entry, {dataset: _data(Path(args.data))}, args.alpha, args.options)
    except NoData as reason:  # degrade, never block: the table says why, the run goes on
        built = not_available(str(reason))
    write_table(args.id, built, args.data_label, Path(args.prefix))
    targets = yaml.safe_load(Path(args.targets).read_text()) if args.targets else {}
    reported = read_reported(args.reported)
    keys = entry["reported"] if isinstance(entry["reported"], list) else [entry["reported"]]
    simulated = tuple(args.simulated)
    compared = [
        compare(reported, key, built.values, calibrated_rows(targets, key, simulated, entry))
        for key in keys
    ]
    write_csv(args.comparison, pd.concat(compared, ignore_index=True))


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("table", help="build one registry table and compare it with the thesis")
    p.add_argument("--id", required=True, help=f"one of: {', '.join(registry.generic_tables())}")
    p.add_argument(
        "--data",
        required=True,
        help="the entry's dataset: participant_measures.csv (default), car_trials.csv, or "
        "the validated interviews or characters (Parquet)",
    )
    p.add_argument("--reported", required=True, help="data/reported/thesis_numbers.csv")
    p.add_argument("--alpha", type=float, required=True, help="JB significance level")
    p.add_argument(
        "--options",
        type=json_value,
        default={},
        help="JSON: the config sections the entry names (and the seed if it is seeded)",
    )
    p.add_argument("--data-label", required=True, help="data source named in the caption")
    p.add_argument("--targets", help="synthetic targets YAML: marks by-construction numbers")
    p.add_argument(
        "--simulated",
        nargs="*",
        default=[],
        help="experiments whose objective measures are closed-loop sessions (data)",
    )
    p.add_argument("--prefix", required=True, help="output stem, e.g. reports/tables/table_5_1")
    p.add_argument("--comparison", required=True, help="output comparison CSV")
    p.set_defaults(func=_table)
