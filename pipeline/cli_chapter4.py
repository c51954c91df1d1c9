"""Command-line steps of Chapter 4: fit a policy model, then render Tables 4.1 and 4.2.

hrc-pipeline fit-policy --help
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import pickle
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import yaml
from tqdm import tqdm

from dnf_core.genetic import GASettings, GAState
from dnf_core.policies import PARAMETERS, replay
from pipeline.chapter4_fit import (
    FitSettings,
    as_params,
    fit_policy,
    most_frequent_block,
    nearest_block,
    per_group_accuracy,
    replay_frame,
    split_groups,
)
from pipeline.chapter4_scenes import Grid, build_scenes
from pipeline.chapter4_tables import table_4_1, table_4_2
from pipeline.io import atomic_path, write_text
from pipeline.motion_schema import TABLES, read_motion_logs, write_parquet
from pipeline.render import caption_with_source, write_all

MODELS = {"distance": "distance", "colour_distance": "colour_distance"}  # model -> condition


def _checkpoint_writer(path: Path, key: dict, bar: tqdm):
    def on_generation(state: GAState) -> None:
        with atomic_path(path) as tmp:
            tmp.write_bytes(pickle.dumps({"key": key, "state": state}))
        bar.n = state.generation
        bar.set_postfix(best=f"{state.best_score:.4f}", mean=f"{np.mean(state.scores):.4f}")
        bar.refresh()

    return on_generation


def _resume(path: Path, key: dict) -> GAState | None:
    """The checkpoint of an interrupted fit with the same settings, if there is one."""
    if not path.exists():
        return None
    saved = pickle.loads(path.read_bytes())
    return saved["state"] if saved.get("key") == key else None


def _fit_policy(args: argparse.Namespace) -> None:
    config = yaml.safe_load(Path(args.config).read_text())
    section = config["chapter4"]
    profile = section["profiles"][section["profile"]]
    logs = read_motion_logs({n: Path(args.logs) / f"{n}.parquet" for n in TABLES})
    samples = pd.read_parquet(args.fit_input)
    samples = samples[samples["condition"] == MODELS[args.model]]
    scenes, index = build_scenes(
        samples,
        logs["blocks"],
        logs["picks"],
        Grid(section["grid_cell_m"]),
        shortlist=args.model == "colour_distance",
    )
    split = split_groups(
        index.frame["group"].unique().tolist(), config["seed"], section["train_share"]
    )
    train = np.flatnonzero(index.frame["group"].map(split) == "train")
    ga = GASettings(seed=config["seed"], **profile)
    settings = FitSettings(ga=ga, substeps=section["substeps"], workers=args.workers)
    key = {
        "model": args.model,
        "ga": dataclasses.asdict(ga),
        "section": section,
        "input": Path(args.fit_input).stat().st_size,
    }
    checkpoint = Path(args.checkpoint)
    resume = _resume(checkpoint, key)
    start = time.perf_counter()
    with tqdm(
        total=ga.max_generations,
        desc=f"GA {args.model}",
        unit="gen",
        initial=resume.generation if resume else 0,
    ) as bar:
        state = fit_policy(
            scenes.subset(train), settings, resume, _checkpoint_writer(checkpoint, key, bar)
        )
    wall = time.perf_counter() - start
    best = state.best[None, :]
    predictions = replay(as_params(best), scenes, settings.substeps, settings.stimuli)[0]
    nearest = nearest_block(scenes)
    frequent = np.full_like(predictions, most_frequent_block(scenes.subset(train)))
    summary = {}
    for name, pred in (
        ("model", predictions),
        ("nearest_block", nearest),
        ("most_frequent_block", frequent),
    ):
        accuracy = per_group_accuracy(pred, scenes, index)
        summary[name] = {
            part: {
                "mean": float(acc.mean()),
                "sd": float(acc.std(ddof=1)) if acc.size > 1 else None,
                "n": int(acc.size),
            }
            for part, acc in accuracy.groupby(accuracy.index.map(split))
        }
    result = {
        "model": args.model,
        "profile": section["profile"],
        "ga": dataclasses.asdict(ga),
        "generations": state.generation,
        "train_error": state.best_score,
        "parameters": dict(zip(PARAMETERS, map(float, state.best), strict=True)),
        "accuracy": summary,
        "split": split,
    }
    print(f"{args.model}: {state.generation} generations in {wall:.1f} s", file=sys.stderr)
    write_parquet(args.replay, replay_frame(predictions, scenes, index, split))
    write_text(args.out, json.dumps(result, indent=2) + "\n")
    checkpoint.unlink(missing_ok=True)


def _tables(args: argparse.Namespace) -> None:
    fits = {
        json.loads(Path(p).read_text())["model"]: json.loads(Path(p).read_text()) for p in args.fits
    }
    for table_id, built, caption in (
        (
            "table_4_1",
            table_4_1(fits),
            "Performance of the policy models for the individual experiment: accuracy per "
            "participant, mean and SD (0-100%), beside two baselines on the same participants.",
        ),
        (
            "table_4_2",
            table_4_2(fits),
            "DNF parameters of the fitted models (individual experiment).",
        ),
    ):
        write_all(
            table_id,
            caption_with_source(caption, args.data_label),
            built,
            Path(args.tables_dir) / table_id,
        )


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("fit-policy", help="fit one Chapter 4 policy model with the GA")
    p.add_argument("--model", required=True, choices=list(MODELS))
    p.add_argument(
        "--fit-input", required=True, help="results/motion/<experiment>/fit_input.parquet"
    )
    p.add_argument("--logs", required=True, help="the experiment's log directory (blocks, picks)")
    p.add_argument("--config", required=True, help="resolved config with the chapter4 section")
    p.add_argument("--workers", type=int, default=2, help="threads scoring the population (2)")
    p.add_argument("--checkpoint", required=True, help="GA state after each generation; resumed")
    p.add_argument("--out", required=True, help="output fit JSON")
    p.add_argument("--replay", required=True, help="output per-sample predictions (Parquet)")
    p.set_defaults(func=_fit_policy)

    p = sub.add_parser("chapter4-tables", help="Tables 4.1 and 4.2 from the fits")
    p.add_argument("--fits", nargs="+", required=True, help="fit JSON files")
    p.add_argument("--data-label", required=True)
    p.add_argument("--tables-dir", required=True)
    p.set_defaults(func=_tables)
