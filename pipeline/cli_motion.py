"""Command-line steps for the motion logs of Chapter 4 (the Snakemake rules call these).

hrc-pipeline synthesise-motion --help
"""

from __future__ import annotations

import argparse
import dataclasses
from pathlib import Path

import yaml

from pipeline.motion_derive import downsample, next_block_labels
from pipeline.motion_schema import TABLES, read_motion_logs, write_parquet
from pipeline.render import caption_with_source, write_all
from pipeline.synthetic_motion import MotionSettings, simulate_motion
from pipeline.task_geometry import CONDITIONS, EXPERIMENTS


def motion_settings(section: dict) -> MotionSettings:
    """MotionSettings from the config's synthetic.motion; per-condition maps are merged
    into the defaults, so a config may name only the conditions it changes."""
    defaults = MotionSettings()
    merged = {
        key: (getattr(defaults, key) | value if isinstance(value, dict) else value)
        for key, value in section.items()
    }
    return dataclasses.replace(defaults, **merged)


def _log_paths(directory: str) -> dict[str, Path]:
    return {name: Path(directory) / f"{name}.parquet" for name in TABLES}


def _synthesise_motion(args: argparse.Namespace) -> None:
    config = yaml.safe_load(Path(args.config).read_text())
    settings = motion_settings(config["synthetic"]["motion"])
    tables = simulate_motion(args.experiment, args.seed, settings)
    for name, path in _log_paths(args.out_dir).items():
        write_parquet(path, tables[name])


def _fit_input(args: argparse.Namespace) -> None:
    logs = read_motion_logs(_log_paths(args.logs))
    thinned = downsample(logs["samples"], logs["picks"], args.factor)
    thinned["next_block"] = next_block_labels(thinned, logs["picks"])
    write_parquet(args.out, thinned)


def _both_experiments(args: argparse.Namespace) -> dict[str, dict]:
    return {e: read_motion_logs(_log_paths(getattr(args, e))) for e in EXPERIMENTS}


def _summary(args: argparse.Namespace) -> None:
    from pipeline.motion_summary import cohort_summary, demographics_summary

    logs = _both_experiments(args)
    write_all(
        "table_motion_cohort",
        caption_with_source(
            "Motion cohort of the human-human experiments (Sections 4.1-4.4), measured from the "
            "logs: per experiment and condition.",
            args.data_label,
        ),
        cohort_summary(logs),
        Path(args.cohort_prefix),
        label="Motion cohort",
    )
    write_all(
        "table_motion_demographics",
        caption_with_source(
            "Participants of the human-human experiments beside Section 4.4's summary.",
            args.data_label,
        ),
        demographics_summary({e: t["participants"] for e, t in logs.items()}),
        Path(args.demographics_prefix),
        label="Motion participants",
    )


def _figure(args: argparse.Namespace) -> None:
    from pipeline.figures import save
    from pipeline.motion_figures import trial_top_view

    fig = trial_top_view(_both_experiments(args), args.condition)
    caption = (
        f"Top view of one trial per experiment, {args.condition.replace('_', ' ')} condition: "
        "blocks at their start positions, wrist paths, picks numbered in grasp order. "
        f"Data: {args.data_label}."
    )
    save(fig, caption, Path(args.prefix))


def add_commands(sub: argparse._SubParsersAction) -> None:
    """The motion steps, as subcommands of hrc-pipeline."""
    p = sub.add_parser("synthesise-motion", help="write the seeded synthetic motion logs (Ch. 4)")
    p.add_argument("--experiment", required=True, choices=EXPERIMENTS)
    p.add_argument("--config", required=True, help="config YAML with synthetic.motion")
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--out-dir", required=True, help="directory for the four Parquet tables")
    p.set_defaults(func=_synthesise_motion)

    p = sub.add_parser(
        "motion-fit-input", help="validate logs; downsample and label each sample's next block"
    )
    p.add_argument("--logs", required=True, help="directory with the four Parquet tables")
    p.add_argument("--factor", type=int, default=15, help="keep every n-th sample (15)")
    p.add_argument("--out", required=True, help="output Parquet (samples + next_block)")
    p.set_defaults(func=_fit_input)

    for name, func, helptext in (
        ("motion-summary", _summary, "the cohort and demographics tables of the motion logs"),
        ("motion-figure", _figure, "a top-view sanity figure of one condition (PNG + PDF)"),
    ):
        p = sub.add_parser(name, help=helptext)
        for experiment in EXPERIMENTS:
            p.add_argument(f"--{experiment}", required=True, help=f"{experiment} log directory")
        p.add_argument("--data-label", required=True, help="data source named in the caption")
        if name == "motion-summary":
            p.add_argument("--cohort-prefix", required=True, help="output stem of the cohort table")
            p.add_argument("--demographics-prefix", required=True, help="output stem")
        else:
            p.add_argument("--condition", required=True, choices=CONDITIONS)
            p.add_argument("--prefix", required=True, help="output stem, e.g. reports/figures/x")
        p.set_defaults(func=func)
