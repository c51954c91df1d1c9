"""Step: the closed-loop sessions (Experiments 1-2 and the car task) as the HRC input's
characters (input.hrc: closed_loop); the questionnaires stay the calibrated cohort's."""

from __future__ import annotations

import argparse

import pandas as pd

from pipeline.io import write_csv


def _input(args: argparse.Namespace) -> None:
    write_csv(args.out, pd.read_csv(args.sessions, dtype={"character": str}))


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("closed-loop-input", help="the sessions as an hrc_characters input")
    p.add_argument("--sessions", required=True, help="the sessions' hrc_characters rows")
    p.add_argument("--out", required=True)
    p.set_defaults(func=_input)
