"""Step: check one experiment's motion logs once (schemas, the tables against each other,
the slot, the participants, the sampling rate, lost tracks) and write their typed copies,
which every later step reads instead of the raw files."""

from __future__ import annotations

import argparse
from pathlib import Path

from pipeline.cli.arguments import json_value
from pipeline.ingest.motion import check_sampling_rate, log_paths, read_motion_logs
from pipeline.ingest.motion_checks import (
    LostLimits,
    check_experiment,
    check_lost_tracks,
    check_participants,
)
from pipeline.ingest.sources import DATA_KINDS, source_record, write_typed_copies


def _validate(args: argparse.Namespace) -> None:
    paths = log_paths(args.logs)
    tables = read_motion_logs(paths)
    check_experiment(tables["samples"], paths["samples"], args.experiment)
    check_participants(tables, paths)
    check_sampling_rate(tables["samples"], paths["samples"], args.rate_hz)
    limits = LostLimits(**(args.lost_share or {}))
    lost = check_lost_tracks(tables["samples"], paths["samples"], limits)
    role = f"motion logs ({args.experiment})"
    records = [
        source_record(f"{role}: {n}", paths[n], args.kind, len(t), lost if n == "samples" else ())
        for n, t in tables.items()
    ]
    write_typed_copies(Path(args.out_dir), tables, records)


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "validate-motion", help="check one experiment's motion logs; write typed copies"
    )
    p.add_argument("--experiment", required=True, help="individual or dyadic")
    p.add_argument("--logs", required=True, help="directory with the four Parquet tables")
    p.add_argument("--rate-hz", type=float, required=True, help="the logs' sampling rate")
    p.add_argument("--kind", choices=DATA_KINDS, required=True, help="source of the logs")
    p.add_argument(
        "--lost-share",
        type=json_value,
        help='JSON: config motion.lost_share, e.g. {"warn": 0.1, "reject": 0.5} (the default)',
    )
    p.add_argument("--out-dir", required=True, help="typed copies and sources.json go here")
    p.set_defaults(func=_validate)
