"""Step: Tables 4.1-4.3 and the conflicts figure from the reference fits the project ships,
each noting where they come from and whether this run's cohort is the one they were fitted to."""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path

from pipeline import registry
from pipeline.chapter4.reference import provenance_note, read_shipped
from pipeline.cli.chapter4_outputs import fit_inputs
from pipeline.cli.rule_exhibits import write_rule_exhibits
from pipeline.exhibits.chapter4.figures import conflicts_figure
from pipeline.exhibits.chapter4.tables import LAYER_LABELS, table_4_1, table_4_2, table_4_3
from pipeline.reproduction.compare import read_reported


def _reference_tables(args: argparse.Namespace) -> None:
    provenance, shipped = read_shipped(Path(args.shipped))
    fits = {k: v for k, v in shipped.items() if not k.startswith("negotiation_")}
    layers = {k.removeprefix("negotiation_"): v for k, v in shipped.items() if k not in fits}
    reported = read_reported(args.reported)
    precision = registry.precision_of("reference_tables")
    note = provenance_note(provenance, fit_inputs(args))
    tables = {
        "policy_accuracy": table_4_1(fits, reported, precision["policy_accuracy"]),
        "parameters": table_4_2(fits, layers, precision["parameters"]),
        "layer_accuracy": table_4_3(layers, reported, precision["layer_accuracy"]),
    }
    built = {k: dataclasses.replace(t, notes=(note, *t.notes)) for k, t in tables.items()}
    built["conflicts"] = (conflicts_figure(layers, LAYER_LABELS), note)
    write_rule_exhibits("reference_tables", built, args)


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "reference-tables", help="Tables 4.1-4.3 from the reference fits the project ships"
    )
    p.add_argument("--shipped", required=True, help="data/chapter4/reference_fits")
    p.add_argument("--individual-fit-input", required=True, help="this run's fitting input dir")
    p.add_argument("--dyadic-fit-input", required=True, help="this run's fitting input dir")
    p.add_argument("--reported", required=True, help="data/reported/thesis_numbers.csv")
    p.add_argument("--data-label", required=True, help="data source named in the captions")
    p.add_argument("--tables-dir", required=True)
    p.add_argument("--figures-dir", required=True)
    p.set_defaults(func=_reference_tables)
