"""The step that renders the parameter recovery's exhibits from the sets' records (Tables
table_recovery, table_recovery_parameters and fig_recovery)."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from pipeline.exhibits.chapter4.recovery import parameter_table, recovery_figure, recovery_table
from pipeline.exhibits.figure_files import save_figure
from pipeline.exhibits.render import write_table


def _exhibits(args: argparse.Namespace) -> None:
    records = [json.loads(Path(p).read_text()) for p in args.records]
    records.sort(key=lambda r: r["set"])
    label = f"{args.data_label} (people deciding with known DNF parameters)"
    tables = Path(args.tables_dir)
    write_table("table_recovery", recovery_table(records), label, tables / "table_recovery")
    write_table(
        "table_recovery_parameters",
        parameter_table(records),
        label,
        tables / "table_recovery_parameters",
    )
    save_figure(
        recovery_figure(records), "fig_recovery", label, Path(args.figures_dir) / "fig_recovery"
    )


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("recovery-exhibits", help="the recovery table and figure from the sets")
    p.add_argument("--records", nargs="+", required=True, help="the sets' records (JSON)")
    p.add_argument("--data-label", required=True, help="data source named in the captions")
    p.add_argument("--tables-dir", required=True)
    p.add_argument("--figures-dir", required=True)
    p.set_defaults(func=_exhibits)
