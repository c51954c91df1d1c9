"""Step: the closed-loop sessions' effects beside the thesis's, where the robot's time
goes, and one session drawn."""

from __future__ import annotations

import argparse
import json
import pickle
from pathlib import Path

import pandas as pd

from pipeline.cli.rule_exhibits import write_rule_exhibits
from pipeline.exhibits.closed_loop.figures import animate_session, busiest_moment, session_snapshot
from pipeline.exhibits.closed_loop.tables import decisions_table, effects_table
from pipeline.measures.hrc import every_objective_measure
from pipeline.reproduction.compare import read_reported


def _exhibits(args: argparse.Namespace) -> None:
    characters = pd.read_csv(args.sessions, dtype={"character": str})
    measures = every_objective_measure(characters)
    reported = read_reported(args.reported)
    pace = json.loads(Path(args.pace).read_text())
    frames = pickle.loads(Path(args.frames).read_bytes())
    k = busiest_moment(frames)
    detail = (
        f"Participant {frames['participant']}, character {frames['character']} "
        f"({frames['condition']}), t = {frames['t'][k]:.1f} s."
    )
    built = {
        "effects": effects_table(measures, reported, args.alpha, pace),
        "decisions": decisions_table(pd.read_parquet(args.samples), characters),
        "session_snapshot": (session_snapshot(frames, k), detail),
        "session_animation": lambda path: animate_session(frames, path),
    }
    write_rule_exhibits("closed_loop_exhibits", built, args)


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("closed-loop-exhibits", help="the sessions' effects and one session")
    p.add_argument("--sessions", required=True, help="the sessions' hrc_characters rows")
    p.add_argument("--frames", required=True, help="the recorded character (pickle)")
    p.add_argument("--samples", required=True, help="the sessions' steps (Parquet)")
    p.add_argument("--reported", required=True, help="data/reported/thesis_numbers.csv")
    p.add_argument("--pace", required=True, help="the pace calibration record (JSON)")
    p.add_argument("--alpha", type=float, required=True, help="significance level (config)")
    p.add_argument("--data-label", required=True)
    p.add_argument("--tables-dir", required=True)
    p.add_argument("--figures-dir", required=True)
    p.set_defaults(func=_exhibits)
