"""Step: the motion logs' cohort and demographics tables (the top-view figures are
``pipeline.cli.motion_figure``)."""

from __future__ import annotations

import argparse
from pathlib import Path

from pipeline.cli.motion_logs import add_experiment_logs, both_experiments
from pipeline.exhibits.chapter4.motion import cohort_summary, demographics_summary
from pipeline.exhibits.render import write_table


def _summary(args: argparse.Namespace) -> None:
    logs = both_experiments(args)
    participants = {e: t["participants"] for e, t in logs.items()}
    for table_id, built in (
        ("table_motion_cohort", cohort_summary(logs)),
        ("table_motion_demographics", demographics_summary(participants)),
    ):
        write_table(table_id, built, args.data_label, Path(args.tables_dir) / table_id)


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("motion-summary", help="the motion logs' cohort and demographics tables")
    add_experiment_logs(p)
    p.add_argument("--tables-dir", required=True, help="output directory")
    p.set_defaults(func=_summary)
