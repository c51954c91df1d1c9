"""The step that renders the parameter recovery's exhibits from the sets' records: its
convergence and identifiability tables and its figure."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from pipeline.cli.rule_exhibits import write_rule_exhibits
from pipeline.exhibits.chapter4.recovery import parameter_table, recovery_figure, recovery_table


def _exhibits(args: argparse.Namespace) -> None:
    records = [json.loads(Path(p).read_text()) for p in args.records]
    records.sort(key=lambda r: r["set"])
    label = f"{args.data_label} (people deciding with known DNF parameters)"
    built = {
        "convergence": recovery_table(records),
        "identifiability": parameter_table(records),
        "recovered_parameters": recovery_figure(records),
    }
    write_rule_exhibits("recovery_exhibits", built, args, label=label)


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("recovery-exhibits", help="the recovery table and figure from the sets")
    p.add_argument("--records", nargs="+", required=True, help="the sets' records (JSON)")
    p.add_argument("--data-label", required=True, help="data source named in the captions")
    p.add_argument("--tables-dir", required=True)
    p.add_argument("--figures-dir", required=True)
    p.set_defaults(func=_exhibits)
