"""Step: the dyads' interaction per trial (conflict episodes, both-moving share) from the
dyadic experiment's validated logs, computed once for the layer fits and Section 4.6's
serial/parallel styles (`pipeline.measures.dyads`)."""

from __future__ import annotations

import argparse

from pipeline.ingest.motion import read_validated_logs, write_parquet
from pipeline.measures.dyads import dyad_trial_interaction


def _interaction(args: argparse.Namespace) -> None:
    logs = read_validated_logs(args.logs)
    write_parquet(args.out, dyad_trial_interaction(logs["samples"], logs["blocks"], logs["picks"]))


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("dyad-interaction", help="per dyad and trial: conflicts, both moving")
    p.add_argument("--logs", required=True, help="the dyadic experiment's validated tables")
    p.add_argument("--out", required=True, help="output Parquet (group, trial, conflicts, ...)")
    p.set_defaults(func=_interaction)
