"""Steps that present the run: the HTML report, and the console summary after a run."""

from __future__ import annotations

import argparse
from pathlib import Path

from pipeline.cli.arguments import json_value
from pipeline.errors import InputError
from pipeline.ingest.sources import read_sources, source_record
from pipeline.io import write_text
from pipeline.report.check import problems
from pipeline.report.page import build
from pipeline.report.summary import run_summary


def _report(args: argparse.Namespace) -> None:
    page = build(
        tables_dir=Path(args.tables_dir),
        figures_dir=Path(args.figures_dir),
        comparisons_dir=Path(args.comparisons_dir),
        ledger_csv=Path(args.ledger),
        claims_csv=Path(args.claims),
        config=args.config,
        sources=read_sources(args.sources)
        + [
            source_record(f"reference: {Path(p).name}", p, "reference", None)
            for p in args.reference
        ],
        data_label=args.data_label,
    )
    write_text(args.out, page)


def _check(args: argparse.Namespace) -> None:
    found = problems(Path(args.page))
    if found:
        raise InputError(f"{args.page}: " + "; ".join(found))
    print(f"{args.page}: every link resolves, every image decodes, claims and ledger first")


def _summary(args: argparse.Namespace) -> None:
    print(run_summary(Path(args.reports)))


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "report", help="the HTML report: claims, ledger, exhibits by chapter, provenance"
    )
    p.add_argument("--tables-dir", required=True)
    p.add_argument("--figures-dir", required=True)
    p.add_argument("--comparisons-dir", required=True)
    p.add_argument("--ledger", required=True, help="reports/ledger.csv")
    p.add_argument("--claims", required=True, help="reports/claims.csv: a verdict per claim")
    p.add_argument(
        "--config", type=json_value, required=True, help="the run's config as JSON (provenance)"
    )
    p.add_argument(
        "--sources", nargs="+", required=True, help="the validation steps' sources.json records"
    )
    p.add_argument("--reference", nargs="*", default=[], help="reference files to hash")
    p.add_argument("--data-label", required=True, help="data source named on the page")
    p.add_argument("--out", required=True, help="output reports/report.html")
    p.set_defaults(func=_report)

    p = sub.add_parser(
        "check-report", help="the report's links resolve, its images decode, claims come first"
    )
    p.add_argument("page", help="reports/report.html")
    p.set_defaults(func=_check)

    p = sub.add_parser("summary", help="what a finished run built and what its ledger found")
    p.add_argument("--reports", default="reports", help="the reports directory (reports)")
    p.set_defaults(func=_summary)
