"""Steps of Section 4.10 that train: the MLP's hyper-parameter search and the MLP and LSTM
runs (Tables 4.4-4.5 are rendered by `ann-tables`, in pipeline.cli.ann_tables)."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from pipeline import progress
from pipeline.chapter4.run import Chapter4Settings
from pipeline.cli.arguments import json_value
from pipeline.io import write_text


def _settings(args: argparse.Namespace) -> Chapter4Settings:
    """What `prepare` reads to give the DNF's scenes and split; the GA's fields are unused."""
    return Chapter4Settings(
        seed=args.seed, profile="ann", optimiser={}, substeps=1, bounds={}, **args.settings
    )


def _search(args: argparse.Namespace) -> None:
    from pipeline.chapter4.ann_run import run_search  # Keras: only the steps that train

    found = run_search(_settings(args), args.ann, Path(args.fit_input))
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
            progress=bar.update,
        )
    write_text(args.out, json.dumps(result, indent=1, sort_keys=True) + "\n")


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--fit-input",
        required=True,
        help="results/motion/<experiment>/: the fitting-input step's directory",
    )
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
