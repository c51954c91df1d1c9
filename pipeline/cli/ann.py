"""Steps of Section 4.10: the MLP's hyper-parameter search, the MLP and LSTM runs, and
Tables 4.4-4.5 beside the DNF."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pandas as pd

from pipeline import progress, registry
from pipeline.chapter4.result import read_fits
from pipeline.chapter4.run import Chapter4Settings
from pipeline.cli.arguments import json_value
from pipeline.exhibits.ann import ann_tables
from pipeline.exhibits.render import write_table
from pipeline.io import write_csv, write_text
from pipeline.reproduction.compare import compare, read_reported


def _settings(args: argparse.Namespace) -> Chapter4Settings:
    """What `prepare` reads to give the DNF's scenes and split; the GA's fields are unused."""
    return Chapter4Settings(
        seed=args.seed, profile="ann", optimiser={}, substeps=1, **args.settings
    )


def _search(args: argparse.Namespace) -> None:
    from pipeline.chapter4.ann_run import run_search  # Keras: only the steps that train

    found = run_search(_settings(args), args.ann, Path(args.fit_input), Path(args.logs))
    write_text(args.out, json.dumps(found, indent=1, sort_keys=True) + "\n")


def _fit(args: argparse.Namespace) -> None:
    from pipeline.chapter4.ann_run import ANN_CONDITIONS, run_network

    if args.network == "mlp":
        hyper = json.loads(Path(args.search).read_text())["best"]
    else:
        hyper = args.ann["lstm"]
    total = len(ANN_CONDITIONS) * args.ann["budget"]["runs"]
    with progress.bar(total=total, desc=f"{args.network} {args.experiment}", unit="run") as bar:
        result = run_network(
            _settings(args),
            args.ann,
            args.network,
            args.experiment,
            hyper,
            Path(args.fit_input),
            Path(args.logs),
            progress=bar.update,
        )
    write_text(args.out, json.dumps(result, indent=1, sort_keys=True) + "\n")


def _tables(args: argparse.Namespace) -> None:
    runs = [json.loads(Path(p).read_text()) for p in args.runs]
    search = json.loads(Path(args.search).read_text())
    fits = read_fits(args.fits)
    layers = {k.removeprefix("negotiation_"): v for k, v in read_fits(args.layers).items()}
    reported = read_reported(args.reported)
    for table_id, built in ann_tables(runs, search, fits, layers, reported).items():
        write_table(table_id, built, args.data_label, Path(args.tables_dir) / table_id)
        keys = registry.entry(table_id)["reported"]
        compared = pd.concat([compare(reported, key, built.values) for key in keys])
        write_csv(Path(args.comparisons_dir) / f"{table_id}.csv", compared)


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--fit-input", required=True, help="results/motion/<experiment>/fit_input.parquet"
    )
    p.add_argument("--logs", required=True, help="the experiment's validated log directory")
    p.add_argument("--seed", type=int, required=True, help="the run's seed (split, run seeds)")
    p.add_argument(
        "--settings",
        type=json_value,
        required=True,
        help="JSON: grid_cell_m and train_share of the chapter4 section (the DNF's split)",
    )
    p.add_argument(
        "--ann",
        type=json_value,
        required=True,
        help="JSON: the config's ann section, its profile resolved to `budget`",
    )
    p.add_argument("--out", required=True, help="output JSON")


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("ann-search", help="the MLP's randomised hyper-parameter search (4.10)")
    _common(p)
    p.set_defaults(func=_search)

    p = sub.add_parser("fit-ann", help="seeded MLP or LSTM runs per condition (Table 4.4)")
    p.add_argument("--network", required=True, choices=["mlp", "lstm"])
    p.add_argument("--experiment", required=True, choices=["individual", "dyadic"])
    p.add_argument("--search", required=True, help="the MLP search's JSON (its best is used)")
    _common(p)
    p.set_defaults(func=_fit)

    p = sub.add_parser("ann-tables", help="Tables 4.4 and 4.5 from the runs and the DNF fits")
    p.add_argument("--runs", nargs="+", required=True, help="fit-ann JSONs")
    p.add_argument("--search", required=True, help="the MLP search's JSON")
    p.add_argument("--fits", nargs="+", required=True, help="policy-model fit JSONs")
    p.add_argument("--layers", nargs="+", required=True, help="negotiation-layer fit JSONs")
    p.add_argument("--reported", required=True, help="data/reported/thesis_numbers.csv")
    p.add_argument("--data-label", required=True, help="data source named in the captions")
    p.add_argument("--tables-dir", required=True)
    p.add_argument("--comparisons-dir", required=True, help="per-table comparison CSVs")
    p.set_defaults(func=_tables)
