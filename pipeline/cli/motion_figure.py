"""Step: a top-view sanity figure of one condition's motion logs (PNG + PDF)."""

from __future__ import annotations

import argparse
from pathlib import Path

from pipeline import registry
from pipeline.cli.motion_logs import add_experiment_logs, both_experiments
from pipeline.exhibits.chapter4.motion_figures import trial_top_view
from pipeline.exhibits.figure_files import save_figure


def _figure(args: argparse.Namespace) -> None:
    """The figure of the condition its registry entry names (options.condition)."""
    condition = registry.entry(args.figure_id)["options"]["condition"]
    fig = trial_top_view(both_experiments(args), condition)
    save_figure(fig, args.figure_id, args.data_label, Path(args.figures_dir) / args.figure_id)


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("motion-figure", help="a top-view sanity figure of one condition")
    add_experiment_logs(p)
    p.add_argument("--figure-id", required=True, help="its registry id (fig_motion_<condition>)")
    p.add_argument("--figures-dir", required=True, help="output directory")
    p.set_defaults(func=_figure)
