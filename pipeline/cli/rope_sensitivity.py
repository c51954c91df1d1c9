"""Step: model vs wizard's P(ROPE) as the ROPE widens, on the sessions' spread and the HRC
input's."""

from __future__ import annotations

import argparse

import numpy as np
import pandas as pd

from pipeline.cli.arguments import json_value
from pipeline.cli.rule_exhibits import write_rule_exhibits
from pipeline.exhibits.closed_loop.rope_sensitivity import rope_curves, rope_figure, rope_table
from pipeline.measures.hrc import every_objective_measure

WIDTHS = np.round(np.linspace(0.005, 0.5, 100), 4)


def _rope_sensitivity(args: argparse.Namespace) -> None:
    spreads = {
        "sessions": every_objective_measure(pd.read_csv(args.sessions, dtype={"character": str})),
        "HRC input": pd.read_csv(args.measures),
    }
    curves = {name: rope_curves(m, WIDTHS, args.bayes) for name, m in spreads.items()}
    built = {
        "rope_table": rope_table(curves, WIDTHS, args.bayes),
        "rope_curves": rope_figure(curves, WIDTHS, args.bayes),
    }
    write_rule_exhibits("rope_sensitivity", built, args)


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("rope-sensitivity", help="model vs wizard: P(ROPE) as the ROPE widens")
    p.add_argument("--sessions", required=True, help="the sessions' hrc_characters rows")
    p.add_argument("--measures", required=True, help="the HRC input's participant measures")
    p.add_argument("--bayes", type=json_value, required=True, help="JSON: config bayes")
    p.add_argument("--data-label", required=True)
    p.add_argument("--tables-dir", required=True)
    p.add_argument("--figures-dir", required=True)
    p.set_defaults(func=_rope_sensitivity)
