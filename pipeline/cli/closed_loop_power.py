"""Step: power of the Chapter 5 tests for target effects, on the sessions' spread and the
HRC input's."""

from __future__ import annotations

import argparse

import pandas as pd

from pipeline.cli.arguments import json_value
from pipeline.cli.rule_exhibits import write_rule_exhibits
from pipeline.exhibits.closed_loop.power import target_power_table
from pipeline.measures.hrc import every_objective_measure
from pipeline.reproduction.compare import read_reported
from pipeline.seeds import stream


def _power(args: argparse.Namespace) -> None:
    spreads = {
        "sessions": every_objective_measure(pd.read_csv(args.sessions, dtype={"character": str})),
        "HRC input": pd.read_csv(args.measures),
    }
    power = args.power
    table = target_power_table(
        spreads,
        read_reported(args.reported),
        power["n_grid"],
        power["resamples"],
        args.alpha,
        power["smallest_d"],
        power.get("differences") or {},
        stream(args.seed, "closed_loop_power"),
    )
    write_rule_exhibits("closed_loop_power", {"target_power": table}, args)


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("closed-loop-power", help="power of the Chapter 5 tests for target effects")
    p.add_argument("--sessions", required=True, help="the sessions' hrc_characters rows")
    p.add_argument("--measures", required=True, help="the HRC input's participant measures")
    p.add_argument("--reported", required=True, help="data/reported/thesis_numbers.csv")
    p.add_argument("--power", type=json_value, required=True, help="JSON: closed_loop.power")
    p.add_argument("--alpha", type=float, required=True)
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--data-label", required=True)
    p.add_argument("--tables-dir", required=True)
    p.set_defaults(func=_power)
