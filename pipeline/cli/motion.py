"""Steps that render the motion logs' exhibits: the cohort tables and top-view figures."""

from __future__ import annotations

import argparse
from pathlib import Path

from pipeline.exhibits.chapter4.motion import cohort_summary, demographics_summary
from pipeline.exhibits.chapter4.motion_figures import trial_top_view
from pipeline.exhibits.figure_files import save_figure
from pipeline.exhibits.render import write_table
from pipeline.ingest.motion import read_validated_logs
from pipeline.task_geometry import CONDITIONS, EXPERIMENTS


def _both_experiments(args: argparse.Namespace) -> dict[str, dict]:
    return {e: read_validated_logs(getattr(args, e)) for e in EXPERIMENTS}


def _summary(args: argparse.Namespace) -> None:
    logs = _both_experiments(args)
    participants = {e: t["participants"] for e, t in logs.items()}
    for table_id, built in (
        ("table_motion_cohort", cohort_summary(logs)),
        ("table_motion_demographics", demographics_summary(participants)),
    ):
        write_table(table_id, built, args.data_label, Path(args.tables_dir) / table_id)


def _figure(args: argparse.Namespace) -> None:
    figure_id = f"fig_motion_{args.condition}"
    fig = trial_top_view(_both_experiments(args), args.condition)
    save_figure(fig, figure_id, args.data_label, Path(args.figures_dir) / figure_id)


def add_commands(sub: argparse._SubParsersAction) -> None:
    for name, func, helptext in (
        ("motion-summary", _summary, "the cohort and demographics tables of the motion logs"),
        ("motion-figure", _figure, "a top-view sanity figure of one condition (PNG + PDF)"),
    ):
        p = sub.add_parser(name, help=helptext)
        for experiment in EXPERIMENTS:
            p.add_argument(f"--{experiment}", required=True, help=f"{experiment} log directory")
        p.add_argument("--data-label", required=True, help="data source named in the caption")
        if name == "motion-summary":
            p.add_argument("--tables-dir", required=True, help="output directory")
        else:
            p.add_argument("--condition", required=True, choices=CONDITIONS)
            p.add_argument("--figures-dir", required=True, help="output directory")
        p.set_defaults(func=func)
