"""Step: the motion logs' cohort and demographics tables (the top-view figures are
``pipeline.cli.motion_figure``)."""

from __future__ import annotations

import argparse

from pipeline.cli.motion_logs import add_experiment_logs, both_experiments
from pipeline.cli.rule_exhibits import write_rule_exhibits
from pipeline.exhibits.chapter4.motion import cohort_summary, demographics_summary


def _summary(args: argparse.Namespace) -> None:
    logs = both_experiments(args)
    participants = {e: t["participants"] for e, t in logs.items()}
    built = {"cohort": cohort_summary(logs), "demographics": demographics_summary(participants)}
    write_rule_exhibits("motion_summary", built, args)


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("motion-summary", help="the motion logs' cohort and demographics tables")
    add_experiment_logs(p)
    p.add_argument("--tables-dir", required=True, help="output directory")
    p.set_defaults(func=_summary)
