"""The step that imports another lab's motion capture as the samples table of the logs."""

from __future__ import annotations

import argparse
from pathlib import Path

from pipeline.ingest.mocap import FORMATS, MANIFEST_COLUMNS, TableFrame, samples_from_manifest
from pipeline.ingest.motion import SAMPLES_SCHEMA, check_sampling_rate, write_parquet
from pipeline.ingest.validation import validate


def _import(args: argparse.Namespace) -> None:
    samples = samples_from_manifest(
        args.manifest, TableFrame(tuple(args.origin), args.yaw), args.rate
    )
    samples = validate(Path(args.out), samples, SAMPLES_SCHEMA)  # what validate-motion asks
    check_sampling_rate(samples, Path(args.out), args.rate)
    write_parquet(args.out, samples)
    tracks = samples.groupby(["group", "trial", "agent"]).ngroups
    print(f"{args.out}: {len(samples)} samples, {tracks} tracks at {args.rate:g} Hz")


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "import-mocap",
        help="C3D files or Vicon marker CSVs -> the motion logs' samples.parquet",
        description="Read each trial a manifest lists, convert its wrist marker to metres in "
        "the table frame at the pipeline's sampling rate, check it against the samples "
        "schema and write samples.parquet (docs/real_data.md: 'Motion capture from other labs').",
    )
    p.add_argument(
        "--manifest",
        required=True,
        help=f"CSV, one row per file: {', '.join(MANIFEST_COLUMNS)} (format: "
        f"{' or '.join(FORMATS)}; file relative to the manifest)",
    )
    p.add_argument(
        "--origin",
        type=float,
        nargs=3,
        default=(0.0, 0.0, 0.0),
        metavar=("X", "Y", "Z"),
        help="the table centre in the lab frame, metres (default 0 0 0)",
    )
    p.add_argument(
        "--yaw",
        type=float,
        default=0.0,
        help="angle of the table's x axis from the lab's x axis, degrees counter-clockwise",
    )
    p.add_argument("--rate", type=float, default=100.0, help="output rate, Hz (motion.rate_hz)")
    p.add_argument("--out", required=True, help="samples.parquet to write")
    p.set_defaults(func=_import)
