"""Step: the fits' input from one experiment's validated motion logs: downsampled samples,
each labelled with the block grasped next (Section 4.1)."""

from __future__ import annotations

import argparse

from pipeline.ingest.motion import read_validated_logs, write_parquet
from pipeline.measures.motion import fit_input


def _fit_input(args: argparse.Namespace) -> None:
    logs = read_validated_logs(args.logs)
    write_parquet(args.out, fit_input(logs["samples"], logs["picks"], args.factor))


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser(
        "motion-fit-input", help="downsample the validated logs; label each sample's next block"
    )
    p.add_argument("--logs", required=True, help="directory of the four validated tables")
    p.add_argument("--factor", type=int, required=True, help="keep every n-th sample")
    p.add_argument("--out", required=True, help="output Parquet (samples + next_block)")
    p.set_defaults(func=_fit_input)
