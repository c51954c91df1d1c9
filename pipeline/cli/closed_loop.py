"""Steps of the closed-loop HRC sessions: simulate them with the fitted architecture as the
robot, make them an HRC input, and render their exhibits."""

from __future__ import annotations

import argparse
import json
import pickle
from pathlib import Path

import numpy as np
import pandas as pd

from pipeline.chapter4.result import FitResult
from pipeline.cli.arguments import json_value
from pipeline.exhibits import closed_loop as exhibits
from pipeline.exhibits.figure_files import save_figure
from pipeline.exhibits.render import write_table
from pipeline.exhibits.session_figures import animate_session, busiest_moment, session_snapshot
from pipeline.ingest.motion import write_parquet
from pipeline.io import atomic_path, write_csv
from pipeline.measures.hrc import objective_measures
from pipeline.reproduction.compare import read_reported
from pipeline.synthetic.pace import read_pace
from pipeline.synthetic.sessions import session_settings, simulate_sessions


def _simulate(args: argparse.Namespace) -> None:
    settings = session_settings(
        args.settings, args.grid_cell_m, args.substeps, read_pace(args.pace)
    )
    policy, layer = FitResult.read(args.policy_fit), FitResult.read(args.layer_fit)
    if layer.policy != policy.parameters:
        raise ValueError(f"{args.layer_fit} rides on another policy than {args.policy_fit}")
    characters, samples, frames = simulate_sessions(
        settings, policy.parameters, layer.parameters, args.seed
    )
    write_csv(args.characters, characters)
    write_parquet(args.samples, samples)
    with atomic_path(args.frames) as tmp:
        tmp.write_bytes(pickle.dumps(frames))


def _input(args: argparse.Namespace) -> None:
    sessions = pd.read_csv(args.sessions)
    calibrated = pd.read_csv(args.calibrated, dtype={"character": str})
    car = calibrated[~calibrated["experiment"].isin(sessions["experiment"].unique())]
    write_csv(args.out, pd.concat([sessions, car], ignore_index=True))


def _exhibits(args: argparse.Namespace) -> None:
    measures = objective_measures(pd.read_csv(args.sessions, dtype={"character": str}))
    reported = read_reported(args.reported)
    tables, figures = Path(args.tables_dir), Path(args.figures_dir)
    label = args.data_label
    pace = json.loads(Path(args.pace).read_text())
    effects = exhibits.effects_table(measures, reported, pace)
    write_table("table_closed_loop_effects", effects, label, tables / "table_closed_loop_effects")
    power = exhibits.power_table(
        measures, args.power["n_grid"], args.power["resamples"], args.alpha, args.seed
    )
    write_table("table_closed_loop_power", power, label, tables / "table_closed_loop_power")
    frames = pickle.loads(Path(args.frames).read_bytes())
    k = busiest_moment(frames)
    detail = (
        f"Participant {frames['participant']}, character {frames['character']} "
        f"({frames['condition']}), t = {frames['t'][k]:.1f} s."
    )
    save_figure(session_snapshot(frames, k), "fig_session", label, figures / "fig_session", detail)
    animate_session(frames, figures / "anim_session.gif")


def _rope_sensitivity(args: argparse.Namespace) -> None:
    measures = objective_measures(pd.read_csv(args.sessions, dtype={"character": str}))
    widths = np.round(np.linspace(0.005, 0.5, 100), 4)
    curves = exhibits.rope_curves(measures, widths, args.bayes)
    label = args.data_label
    write_table("table_rope_sensitivity", exhibits.rope_table(curves, widths, args.bayes), label,
                Path(args.tables_dir) / "table_rope_sensitivity")  # fmt: skip
    save_figure(exhibits.rope_figure(curves, widths, args.bayes), "fig_rope_sensitivity", label,
                Path(args.figures_dir) / "fig_rope_sensitivity")  # fmt: skip


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("simulate-sessions", help="closed-loop HRC sessions, the model as the robot")
    p.add_argument("--settings", type=json_value, required=True, help="JSON: config closed_loop")
    p.add_argument("--grid-cell-m", type=float, required=True, help="the fits' field cell (m)")
    p.add_argument(
        "--substeps", type=int, default=1, help="field steps per step, as the fits' (chapter4)"
    )
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--policy-fit", required=True, help="the integrator's fit JSON")
    p.add_argument("--layer-fit", required=True, help="the negotiation layer's fit JSON")
    p.add_argument("--pace", required=True, help="the calibrated think time (JSON, calibrate-pace)")
    p.add_argument("--characters", required=True, help="output: rows of hrc_characters (CSV)")
    p.add_argument("--samples", required=True, help="output: positions and decisions (Parquet)")
    p.add_argument("--frames", required=True, help="output: one character's fields (pickle)")
    p.set_defaults(func=_simulate)

    p = sub.add_parser("closed-loop-input", help="the sessions as an hrc_characters input")
    p.add_argument("--sessions", required=True, help="the sessions' hrc_characters rows")
    p.add_argument("--calibrated", required=True, help="calibrated hrc_characters (car rows)")
    p.add_argument("--out", required=True)
    p.set_defaults(func=_input)

    p = sub.add_parser("closed-loop-exhibits", help="effects, power and one session")
    p.add_argument("--sessions", required=True, help="the sessions' hrc_characters rows")
    p.add_argument("--frames", required=True, help="the recorded character (pickle)")
    p.add_argument("--reported", required=True, help="data/reported/thesis_numbers.csv")
    p.add_argument("--pace", required=True, help="the pace calibration record (JSON)")
    p.add_argument("--power", type=json_value, required=True, help="JSON: closed_loop.power")
    p.add_argument("--alpha", type=float, required=True)
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--data-label", required=True)
    p.add_argument("--tables-dir", required=True)
    p.add_argument("--figures-dir", required=True)
    p.set_defaults(func=_exhibits)

    p = sub.add_parser("rope-sensitivity", help="model vs wizard: P(ROPE) as the ROPE widens")
    p.add_argument("--sessions", required=True, help="the sessions' hrc_characters rows")
    p.add_argument("--bayes", type=json_value, required=True, help="JSON: config bayes")
    p.add_argument("--data-label", required=True)
    p.add_argument("--tables-dir", required=True)
    p.add_argument("--figures-dir", required=True)
    p.set_defaults(func=_rope_sensitivity)
