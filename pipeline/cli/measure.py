"""The step that derives, from the validated HRC inputs, the measures everything downstream
reads (the motion logs' fit input is in ``pipeline.cli.motion_fit_input``)."""

from __future__ import annotations

import argparse

import pandas as pd

from pipeline.io import write_csv
from pipeline.measures.hrc import car_trials, participant_measures


def _hrc(args: argparse.Namespace) -> None:
    characters = pd.read_parquet(args.characters)
    questionnaire = pd.read_parquet(args.questionnaire)
    write_csv(args.out, participant_measures(characters, questionnaire))
    write_csv(args.car_out, car_trials(characters, questionnaire))


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("measures", help="per-participant measures of the validated HRC tables")
    p.add_argument("--characters", required=True, help="validated characters (Parquet)")
    p.add_argument("--questionnaire", required=True, help="validated questionnaire (Parquet)")
    p.add_argument("--out", required=True, help="output participant_measures.csv")
    p.add_argument("--car-out", required=True, help="output car_trials.csv (Chapter 6 trials)")
    p.set_defaults(func=_hrc)
