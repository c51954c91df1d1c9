"""Step: the closed-loop sessions as the HRC input's characters (input.hrc: closed_loop),
with the calibrated cohort's car-task rows beside them."""

from __future__ import annotations

import argparse

import pandas as pd

from pipeline.io import write_csv


def _input(args: argparse.Namespace) -> None:
    sessions = pd.read_csv(args.sessions)
    calibrated = pd.read_csv(args.calibrated, dtype={"character": str})
    car = calibrated[~calibrated["experiment"].isin(sessions["experiment"].unique())]
    write_csv(args.out, pd.concat([sessions, car], ignore_index=True))


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("closed-loop-input", help="the sessions as an hrc_characters input")
    p.add_argument("--sessions", required=True, help="the sessions' hrc_characters rows")
    p.add_argument("--calibrated", required=True, help="calibrated hrc_characters (car rows)")
    p.add_argument("--out", required=True)
    p.set_defaults(func=_input)
