"""Step: the fits' input from one experiment's validated motion logs: downsampled samples,
each labelled with the block grasped next (Section 4.1), beside the trials' blocks and picks,
so that Chapter 4 never reads the 100 Hz logs."""

from __future__ import annotations

import argparse

from pipeline.ingest.motion import read_validated_logs, write_parquet
from pipeline.measures.motion import fit_input, fit_input_paths


def _fit_input(args: argparse.Namespace) -> None:
    logs = read_validated_logs(args.logs)
    out = fit_input_paths(args.out_dir)
    write_parquet(out["samples"], fit_input(logs["samples"], logs["picks"], args.factor))
    write_parquet(out["blocks"], logs["blocks"])
    write_parquet(out["picks"], logs["picks"])


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "motion-fit-input", help="downsample the validated logs; label each sample's next block"
    )
    p.add_argument("--logs", required=True, help="directory of the four validated tables")
    p.add_argument("--factor", type=int, required=True, help="keep every n-th sample")
    p.add_argument(
        "--out-dir",
        required=True,
        help="output directory: fit_input.parquet (samples + next_block), blocks.parquet, "
        "picks.parquet",
    )
    p.set_defaults(func=_fit_input)
