"""Steps that validate the inputs and derive the measures everything downstream reads."""

from __future__ import annotations

import argparse
from pathlib import Path

from pipeline.ingest.hrc import HRC_CHARACTERS_SCHEMA, QUESTIONNAIRE_SCHEMA, read_validated
from pipeline.ingest.motion import log_paths, read_motion_logs, write_parquet
from pipeline.io import write_csv
from pipeline.measures.hrc import car_trials, participant_measures
from pipeline.measures.motion import fit_input


def _hrc(args: argparse.Namespace) -> None:
    characters = read_validated(Path(args.characters), HRC_CHARACTERS_SCHEMA)
    questionnaire = read_validated(Path(args.questionnaire), QUESTIONNAIRE_SCHEMA)
    measures = participant_measures(
        characters, questionnaire, Path(args.characters), Path(args.questionnaire)
    )
    write_csv(args.out, measures)
    write_csv(args.car_out, car_trials(characters, questionnaire))


def _motion(args: argparse.Namespace) -> None:
    logs = read_motion_logs(log_paths(args.logs))
    write_parquet(args.out, fit_input(logs["samples"], logs["picks"], args.factor))


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("measures", help="validate HRC CSVs and compute per-participant measures")
    p.add_argument("--characters", required=True, help="hrc_characters.csv")
    p.add_argument("--questionnaire", required=True, help="questionnaire_items.csv")
    p.add_argument("--out", required=True, help="output participant_measures.csv")
    p.add_argument("--car-out", required=True, help="output car_trials.csv (Chapter 6 trials)")
    p.set_defaults(func=_hrc)

    p = sub.add_parser(
        "motion-fit-input", help="validate logs; downsample and label each sample's next block"
    )
    p.add_argument("--logs", required=True, help="directory with the four Parquet tables")
    p.add_argument("--factor", type=int, required=True, help="keep every n-th sample")
    p.add_argument("--out", required=True, help="output Parquet (samples + next_block)")
    p.set_defaults(func=_motion)
