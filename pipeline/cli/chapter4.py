"""Steps that render Chapter 4's exhibits from the fits: Tables 4.1-4.3, Section 4.9's
correlations, Tables 4.4-4.5 (the networks beside the DNF), Figs 3.4 and 4.3-4.5 and a trial
animation."""

from __future__ import annotations

import argparse
import dataclasses
import json
from pathlib import Path

import pandas as pd

from pipeline import registry
from pipeline.chapter4.reference import provenance_note, read_shipped
from pipeline.chapter4.result import FitResult, read_fits
from pipeline.chapter4.run import Chapter4Settings, prepare
from pipeline.cli.arguments import json_value
from pipeline.exhibits.chapter4.figures import conflicts_figure, kernel_shapes, model_figures
from pipeline.exhibits.chapter4.networks import ann_tables
from pipeline.exhibits.chapter4.tables import (
    LAYER_LABELS,
    chapter4_tables,
    table_4_1,
    table_4_2,
    table_4_3,
)
from pipeline.exhibits.figure_files import save_figure
from pipeline.exhibits.render import write_table
from pipeline.ingest.motion import read_validated_logs
from pipeline.io import write_csv
from pipeline.reproduction.compare import compare, read_reported


def _write(tables: dict, reported: pd.DataFrame, args: argparse.Namespace) -> None:
    """Tables and their comparisons with the printed numbers (kind data: the motion cohort
    is not calibrated to them)."""
    for table_id, built in tables.items():
        write_table(table_id, built, args.data_label, Path(args.tables_dir) / table_id)
        keys = registry.entry(table_id)["reported"]
        compared = pd.concat([compare(reported, key, built.values) for key in keys])
        write_csv(Path(args.comparisons_dir) / f"{table_id}.csv", compared)


def _layers(args: argparse.Namespace) -> dict:
    return {k.removeprefix("negotiation_"): v for k, v in read_fits(args.layers).items()}


def _tables(args: argparse.Namespace) -> None:
    participants = read_validated_logs(args.dyadic_logs)["participants"]
    reported = read_reported(args.reported)
    precision = registry.precision_by_id("chapter4_tables")
    layers = _layers(args)
    _write(
        chapter4_tables(read_fits(args.fits), layers, participants, reported, precision),
        reported,
        args,
    )
    figure = conflicts_figure(layers, LAYER_LABELS)
    save_figure(figure, "fig_conflicts", args.data_label, Path(args.figures_dir) / "fig_conflicts")


def _fit_inputs(args: argparse.Namespace) -> dict[str, Path]:
    """This run's fitting inputs, to compare with the ones the shipped fits were fitted to."""
    return {"individual": Path(args.individual_fit_input), "dyadic": Path(args.dyadic_fit_input)}


def _reference_tables(args: argparse.Namespace) -> None:
    """Tables 4.1-4.3 and the conflicts figure from the shipped reference fits, each noting
    where they come from and whether this run's cohort is the one they were fitted to."""
    provenance, shipped = read_shipped(Path(args.shipped))
    fits = {k: v for k, v in shipped.items() if not k.startswith("negotiation_")}
    layers = {k.removeprefix("negotiation_"): v for k, v in shipped.items() if k not in fits}
    reported = read_reported(args.reported)
    precision = registry.precision_by_id("reference_tables")
    note = provenance_note(provenance, _fit_inputs(args))
    built = {
        "table_4_1_reference": table_4_1(fits, reported, precision["table_4_1_reference"]),
        "table_4_2_reference": table_4_2(fits, layers, precision["table_4_2_reference"]),
        "table_4_3_reference": table_4_3(layers, reported, precision["table_4_3_reference"]),
    }
    for table_id, table in built.items():
        table = dataclasses.replace(table, notes=(note, *table.notes))
        write_table(table_id, table, args.data_label, Path(args.tables_dir) / table_id)
    figure = conflicts_figure(layers, LAYER_LABELS)
    save_figure(
        figure, "fig_conflicts_reference", args.data_label,
        Path(args.figures_dir) / "fig_conflicts_reference", note,
    )  # fmt: skip


def _ann_tables(args: argparse.Namespace) -> None:
    runs = [json.loads(Path(p).read_text()) for p in args.runs]
    search = json.loads(Path(args.search).read_text())
    reported = read_reported(args.reported)
    precision = registry.precision_by_id("ann_tables")
    tables = ann_tables(runs, search, read_fits(args.fits), _layers(args), reported, precision)
    _write(tables, reported, args)


def _figures(args: argparse.Namespace) -> None:
    """Figs 3.4, 4.3-4.5 and the animation from this run's fits; from the shipped reference
    fits (--shipped), Figs 4.3-4.5 alone, named *_reference, their captions saying where the
    fits come from."""
    settings = Chapter4Settings(seed=args.seed, **args.settings)
    out = Path(args.figures_dir)
    suffix, note = "", ""
    if args.shipped:
        suffix = "_reference"
        note = " " + provenance_note(read_shipped(Path(args.shipped))[0], _fit_inputs(args))
    else:
        save_figure(kernel_shapes(), "fig_3_4", None, out / "fig_3_4")
    individual = prepare(
        settings,
        Path(args.individual_fit_input),
        Path(args.individual_logs),
        "distance",
        False,
        False,
    )
    dyadic = prepare(
        settings, Path(args.dyadic_fit_input), Path(args.dyadic_logs), "distance", False, True
    )
    figures = model_figures(
        individual,
        FitResult.read(args.distance_fit),
        dyadic,
        FitResult.read(args.negotiation_fit),
        None if args.shipped else out / "anim_trial_distance.gif",
    )
    for figure_id, (fig, detail) in figures.items():
        figure_id += suffix
        save_figure(fig, figure_id, args.data_label, out / figure_id, detail + note)


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("chapter4-tables", help="Tables 4.1-4.3 and Section 4.9 from the fits")
    p.add_argument("--fits", nargs="+", required=True, help="policy-model fit JSONs (replicates)")
    p.add_argument("--layers", nargs="+", required=True, help="negotiation-layer fit JSONs")
    p.add_argument("--dyadic-logs", required=True, help="dyadic log directory (participants)")
    p.add_argument("--reported", required=True, help="data/reported/thesis_numbers.csv")
    p.add_argument("--data-label", required=True, help="data source named in the captions")
    p.add_argument("--tables-dir", required=True)
    p.add_argument("--comparisons-dir", required=True, help="per-table comparison CSVs")
    p.add_argument("--figures-dir", required=True, help="output directory of fig_conflicts")
    p.set_defaults(func=_tables)

    p = sub.add_parser(
        "reference-tables", help="Tables 4.1-4.3 from the reference fits the project ships"
    )
    p.add_argument("--shipped", required=True, help="data/chapter4/reference_fits")
    p.add_argument("--individual-fit-input", required=True, help="this run's, to compare")
    p.add_argument("--dyadic-fit-input", required=True, help="this run's, to compare")
    p.add_argument("--reported", required=True, help="data/reported/thesis_numbers.csv")
    p.add_argument("--data-label", required=True, help="data source named in the captions")
    p.add_argument("--tables-dir", required=True)
    p.add_argument("--figures-dir", required=True)
    p.set_defaults(func=_reference_tables)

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

    p = sub.add_parser("chapter4-figures", help="Figs 3.4, 4.3-4.5 and a trial animation")
    for name, what in (
        ("individual-fit-input", "individual fit_input.parquet"),
        ("individual-logs", "individual log directory"),
        ("dyadic-fit-input", "dyadic fit_input.parquet"),
        ("dyadic-logs", "dyadic log directory"),
        ("distance-fit", "fit JSON of the Distance model"),
        ("negotiation-fit", "fit JSON of the negotiation layer, Distance condition"),
        ("data-label", "data source named in the captions"),
        ("figures-dir", "output directory"),
    ):
        p.add_argument(f"--{name}", required=True, help=what)
    p.add_argument("--seed", type=int, required=True, help="the run's seed (the split)")
    p.add_argument("--settings", type=json_value, required=True, help="JSON, as for fit-policy")
    p.add_argument(
        "--shipped",
        help="data/chapter4/reference_fits, when the two fits are shipped reference fits: "
        "writes Figs 4.3-4.5 alone, as fig_4_3_reference etc.",
    )
    p.set_defaults(func=_figures)
