"""Steps that bring Chapter 4's motion logs in: write the seeded synthetic logs, validate
one experiment's logs once, and downsample them into the fits' input.

Apart from the HRC steps on purpose: a rule's code fingerprint follows its command-line
module's imports (``pipeline.codebase``), so a change to Chapters 5-6's code does not rerun
the logs, and with them the hours of model fitting downstream.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from pipeline.cli.arguments import json_value
from pipeline.ingest.motion import (
    TABLES,
    check_sampling_rate,
    log_paths,
    read_motion_logs,
    read_validated_logs,
    write_parquet,
)
from pipeline.ingest.motion_checks import (
    LostLimits,
    check_experiment,
    check_lost_tracks,
    check_participants,
)
from pipeline.ingest.sources import DATA_KINDS, source_record, write_typed_copies
from pipeline.measures.motion import fit_input
from pipeline.synthetic.motion import motion_settings, simulate_motion
from pipeline.task_geometry import EXPERIMENTS


def _synthesise(args: argparse.Namespace) -> None:
    tables = simulate_motion(args.experiment, args.seed, motion_settings(args.settings))
    for name in TABLES:
        write_parquet(Path(args.out_dir) / f"{name}.parquet", tables[name])


def _validate(args: argparse.Namespace) -> None:
    paths = log_paths(args.logs)
    tables = read_motion_logs(paths)
    check_experiment(tables["samples"], paths["samples"], args.experiment)
    check_participants(tables, paths)
    check_sampling_rate(tables["samples"], paths["samples"], args.rate_hz)
    lost = check_lost_tracks(
        tables["samples"], paths["samples"], LostLimits(**(args.lost_share or {}))
    )
    role = f"motion logs ({args.experiment})"
    records = [
        source_record(f"{role}: {n}", paths[n], args.kind, len(t), lost if n == "samples" else ())
        for n, t in tables.items()
    ]
    write_typed_copies(Path(args.out_dir), tables, records)


def _fit_input(args: argparse.Namespace) -> None:
    logs = read_validated_logs(args.logs)
    write_parquet(args.out, fit_input(logs["samples"], logs["picks"], args.factor))


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("synthesise-motion", help="write the seeded synthetic motion logs (Ch. 4)")
    p.add_argument("--experiment", required=True, choices=EXPERIMENTS)
    p.add_argument(
        "--settings",
        type=json_value,
        required=True,
        help="the config's synthetic.motion section as JSON (keys of MotionSettings)",
    )
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--out-dir", required=True, help="directory for the four Parquet tables")
    p.set_defaults(func=_synthesise)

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

    p = sub.add_parser(
        "motion-fit-input", help="downsample the validated logs; label each sample's next block"
    )
    p.add_argument("--logs", required=True, help="directory of the four validated tables")
    p.add_argument("--factor", type=int, required=True, help="keep every n-th sample")
    p.add_argument("--out", required=True, help="output Parquet (samples + next_block)")
    p.set_defaults(func=_fit_input)
