"""Step: the closed-loop HRC sessions (Experiments 1-2 and the car task), simulated with the
fitted architecture as the robot."""

from __future__ import annotations

import argparse
import pickle

import pandas as pd

from pipeline.chapter4.result import FitResult
from pipeline.cli.arguments import json_value
from pipeline.constants import HRC_CONDITIONS
from pipeline.errors import InputError
from pipeline.ingest.motion import write_parquet
from pipeline.io import atomic_path, write_csv
from pipeline.synthetic.pace import read_pace
from pipeline.synthetic.sessions import session_settings, simulate_in_shards


def read_car_orders(path: str) -> pd.DataFrame:
    """Table 6.1's trial orders: participant, trial 1..6 and condition (model or wizard),
    three trials of each per participant."""
    orders = pd.read_csv(path)
    missing = {"participant", "trial", "condition"} - set(orders.columns)
    if missing:
        raise InputError(
            f"{path}: no column {sorted(missing)}; expected participant, trial, condition"
        )
    bad = orders.index[~orders["condition"].isin(HRC_CONDITIONS["car"])]
    if len(bad):
        raise InputError(
            f"{path}: condition at rows {(bad + 2).tolist()[:10]}: expected one of "
            f"{list(HRC_CONDITIONS['car'])}"
        )
    counts = orders.groupby("participant")["condition"].value_counts().unstack(fill_value=0)
    odd = counts.index[(counts != 3).any(axis=1)] if counts.shape[1] == 2 else counts.index
    if len(odd):
        raise InputError(
            f"{path}: participants {odd.tolist()[:10]}: expected three trials of each "
            "condition (Section 6.1)"
        )
    return orders


def _simulate(args: argparse.Namespace) -> None:
    settings = session_settings(
        args.settings, args.grid_cell_m, args.substeps, read_pace(args.pace)
    )
    policy, layer = FitResult.read(args.policy_fit), FitResult.read(args.layer_fit)
    if layer.policy != policy.parameters:
        raise ValueError(f"{args.layer_fit} rides on another policy than {args.policy_fit}")
    characters, samples, frames = simulate_in_shards(
        settings,
        policy.parameters,
        layer.parameters,
        args.seed,
        car_orders=read_car_orders(args.car_orders),
        workers=args.workers,
    )
    write_csv(args.characters, characters)
    write_parquet(args.samples, samples)
    with atomic_path(args.frames) as tmp:
        tmp.write_bytes(pickle.dumps(frames))


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("simulate-sessions", help="closed-loop HRC sessions, the model as the robot")
    p.add_argument("--settings", type=json_value, required=True, help="JSON: config closed_loop")
    p.add_argument("--grid-cell-m", type=float, required=True, help="the fits' field cell (m)")
    p.add_argument(
        "--substeps", type=int, default=1, help="field steps per step, as the fits' (chapter4)"
    )
    p.add_argument("--seed", type=int, required=True)
    p.add_argument(
        "--workers", type=int, default=1, help="processes, each a share of the participants"
    )
    p.add_argument("--policy-fit", required=True, help="the integrator's fit JSON")
    p.add_argument("--layer-fit", required=True, help="the negotiation layer's fit JSON")
    p.add_argument("--pace", required=True, help="the calibrated think time (JSON, calibrate-pace)")
    p.add_argument(
        "--car-orders", required=True, help="Table 6.1's trial orders (CSV) for the car task"
    )
    p.add_argument("--characters", required=True, help="output: rows of hrc_characters (CSV)")
    p.add_argument("--samples", required=True, help="output: positions and decisions (Parquet)")
    p.add_argument("--frames", required=True, help="output: one character's fields (pickle)")
    p.set_defaults(func=_simulate)
