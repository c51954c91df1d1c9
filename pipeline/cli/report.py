"""Steps that present the run: the HTML report, and the console summary after a run."""

from __future__ import annotations

import argparse
from pathlib import Path

from pipeline.cli.arguments import json_value
from pipeline.io import write_text
from pipeline.report.page import build
from pipeline.report.summary import run_summary


def _report(args: argparse.Namespace) -> None:
    page = build(
        tables_dir=Path(args.tables_dir),
        figures_dir=Path(args.figures_dir),
        comparisons_dir=Path(args.comparisons_dir),
        ledger_csv=Path(args.ledger),
        config=args.config,
        inputs=[Path(p) for p in args.inputs],
        data_label=args.data_label,
        synthetic=args.synthetic,
    )
    write_text(args.out, page)


def _summary(args: argparse.Namespace) -> None:
    print(run_summary(Path(args.reports)))


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("report", help="the HTML report: exhibits by chapter, ledger, provenance")
    p.add_argument("--tables-dir", required=True)
    p.add_argument("--figures-dir", required=True)
    p.add_argument("--comparisons-dir", required=True)
    p.add_argument("--ledger", required=True, help="reports/ledger.csv")
    p.add_argument(
        "--config", type=json_value, required=True, help="the run's config as JSON (provenance)"
    )
    p.add_argument("--inputs", nargs="+", required=True, help="input files to hash")
    p.add_argument("--data-label", required=True, help="data source named on the page")
    p.add_argument("--synthetic", action="store_true", help="data is the synthetic cohort")
    p.add_argument("--out", required=True, help="output reports/report.html")
    p.set_defaults(func=_report)

    p = sub.add_parser("summary", help="what a finished run built and what its ledger found")
    p.add_argument("--reports", default="reports", help="the reports directory (reports)")
    p.set_defaults(func=_summary)
