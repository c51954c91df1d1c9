"""The step that calibrates the closed-loop person's pace to the thesis's session times
(pipeline.synthetic.pace): the one closed-loop setting fitted, not predicted."""

from __future__ import annotations

import argparse
import json

from pipeline.chapter4.result import FitResult
from pipeline.cli.arguments import json_value
from pipeline.constants import DESCRIPTIVE_TABLES
from pipeline.errors import InputError
from pipeline.io import write_text
from pipeline.reproduction.compare import read_reported
from pipeline.synthetic.pace import PaceCalibration, calibrate, mean_session_time
from pipeline.synthetic.sessions import session_settings


def _calibrate(args: argparse.Namespace) -> None:
    section = args.settings
    spec = section["calibration"]
    calibration = PaceCalibration(
        spec["experiment"], spec["condition"], spec["participants"], tuple(spec["think_s"])
    )
    reported = read_reported(args.reported)
    table = DESCRIPTIVE_TABLES[calibration.experiment]
    cell = (reported.table == table) & (reported.row == "completion_time")
    cell &= reported.column == f"{calibration.condition}/mean"
    if cell.sum() != 1 or reported.loc[cell, "value"].isna().any():
        raise InputError(
            f"{args.reported}: no readable Table {table} completion_time "
            f"{calibration.condition}/mean; expected the printed mean session time to "
            "calibrate the closed-loop person's pace to"
        )
    target = float(reported.loc[cell, "value"].iloc[0])
    settings = session_settings(section, args.grid_cell_m, args.substeps, think_s=0.0)
    policy, layer = FitResult.read(args.policy_fit), FitResult.read(args.layer_fit)
    at = mean_session_time(settings, policy.parameters, layer.parameters, args.seed, calibration)
    try:
        record = calibrate(at, calibration, target, workers=args.workers)
    except ValueError as err:
        raise InputError(f"closed_loop.calibration: {err}") from err
    record |= {"source": f"Table {table}, completion_time, {calibration.condition}/mean"}
    write_text(args.out, json.dumps(record, indent=2) + "\n")


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "calibrate-pace",
        help="the closed-loop person's think time, fitted to the thesis's mean session time",
    )
    p.add_argument("--settings", type=json_value, required=True, help="JSON: config closed_loop")
    p.add_argument("--grid-cell-m", type=float, required=True, help="the fits' field cell (m)")
    p.add_argument("--substeps", type=int, default=1, help="field steps per step (chapter4)")
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--workers", type=int, default=1, help="processes for the grid's points")
    p.add_argument("--policy-fit", required=True, help="the integrator's fit JSON")
    p.add_argument("--layer-fit", required=True, help="the negotiation layer's fit JSON")
    p.add_argument("--reported", required=True, help="data/reported/thesis_numbers.csv")
    p.add_argument("--out", required=True, help="output: the calibration record (JSON)")
    p.set_defaults(func=_calibrate)
