"""Steps that derive, from the validated inputs, the measures everything downstream reads."""

from __future__ import annotations

import argparse

import pandas as pd

from pipeline.ingest.motion import read_validated_logs, write_parquet
from pipeline.io import write_csv
from pipeline.measures.hrc import car_trials, participant_measures
from pipeline.measures.motion import fit_input


def _hrc(args: argparse.Namespace) -> None:
    characters = pd.read_parquet(args.characters)
    questionnaire = pd.read_parquet(args.questionnaire)
    write_csv(args.out, participant_measures(characters, questionnaire))
    write_csv(args.car_out, car_trials(characters, questionnaire))


def _motion(args: argparse.Namespace) -> None:
    logs = read_validated_logs(args.logs)
    write_parquet(args.out, fit_input(logs["samples"], logs["picks"], args.factor))


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("measures", help="per-participant measures of the validated HRC tables")
    p.add_argument("--characters", required=True, help="validated characters (Parquet)")
    p.add_argument("--questionnaire", required=True, help="validated questionnaire (Parquet)")
    p.add_argument("--out", required=True, help="output participant_measures.csv")
    p.add_argument("--car-out", required=True, help="output car_trials.csv (Chapter 6 trials)")
    p.set_defaults(func=_hrc)

    p = sub.add_parser(
        "motion-fit-input", help="downsample the validated logs; label each sample's next block"
    )
    p.add_argument("--logs", required=True, help="directory of the four validated tables")
    p.add_argument("--factor", type=int, required=True, help="keep every n-th sample")
    p.add_argument("--out", required=True, help="output Parquet (samples + next_block)")
    p.set_defaults(func=_motion)
