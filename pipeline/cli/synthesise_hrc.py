"""Step: write the seeded synthetic HRC cohort (the embedded default input of Chapters 5-6;
the interviews' step is ``pipeline.cli.synthesise_interviews``, the motion logs'
``pipeline.cli.synthesise_motion``)."""

from __future__ import annotations

import argparse
from pathlib import Path

import pandas as pd
import yaml

from pipeline.io import write_csv
from pipeline.synthetic.cohort import simulate_cohort


def _hrc(args: argparse.Namespace) -> None:
    targets = yaml.safe_load(Path(args.targets).read_text())
    orders = pd.read_csv(args.orders) if args.orders else None
    characters, questionnaire = simulate_cohort(
        targets, orders, args.n_participants, args.correlation, args.seed
    )
    write_csv(args.characters, characters)
    write_csv(args.questionnaire, questionnaire)


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("synthesise-hrc", help="write the seeded synthetic HRC cohort (Ch. 5-6)")
    p.add_argument("--targets", required=True, help="calibration targets YAML")
    p.add_argument("--orders", help="Table 6.1's trial orders CSV (for the car task)")
    p.add_argument("--n-participants", type=int, required=True, help="per experiment")
    p.add_argument(
        "--correlation",
        type=float,
        required=True,
        help="within-subject correlation of the two conditions",
    )
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--characters", required=True, help="output hrc_characters.csv")
    p.add_argument("--questionnaire", required=True, help="output questionnaire_items.csv")
    p.set_defaults(func=_hrc)
