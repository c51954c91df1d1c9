"""Command-line steps of Chapter 4: fit the policy models, then render Tables 4.1-4.3.

hrc-pipeline fit-policy --help
hrc-pipeline fit-negotiation --help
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

from dnf_core.genetic import GASettings, GAState, stall_count
from dnf_core.policies import PARAMETERS, Scenes, replay
from pipeline import compare as comparison
from pipeline import registry
from pipeline.chapter4_fit import (
    FitSettings,
    accuracy_summary,
    as_params,
    fit_policy,
    most_frequent_block,
    nearest_block,
    negotiation_training,
    per_group_accuracy,
    replay_frame,
    split_groups,
    trial_rows,
)
from pipeline.chapter4_scenes import Grid, TrialIndex, load_scenes
from pipeline.chapter4_tables import (
    NEGOTIATION_CONDITIONS,
    demographics_correlations,
    table_4_1,
    table_4_2,
    table_4_3,
)
from pipeline.io import atomic_path, write_csv, write_text
from pipeline.motion_schema import TABLES, read_motion_logs, write_parquet
from pipeline.render import caption_with_source, write_all

# Individual models: the condition each is fitted to (Table 4.1).
MODELS = {"distance": "distance", "colour_distance": "colour_distance"}


def _checkpoint_writer(path: Path, key: dict, bar: tqdm, settings: GASettings):
    """Checkpoint each generation and advance the bar. The bar's total is the earliest
    generation the stall rule can stop at, so its ETA is a lower bound that moves out
    whenever the best error improves; `stall` counts generations without improvement."""

    def on_generation(state: GAState) -> None:
        with atomic_path(path) as tmp:
            tmp.write_bytes(pickle.dumps({"key": key, "state": state}))
        stall = stall_count(state.best_history, settings)
        earliest = state.generation + settings.stall_generations - stall
        bar.total = min(settings.max_generations, earliest)
        bar.n = state.generation
        bar.set_postfix(
            best=f"{state.best_score:.4f}",
            mean=f"{np.mean(state.scores):.4f}",
            stall=f"{stall}/{settings.stall_generations}",
        )
        bar.refresh()

    return on_generation


def _resume(path: Path, key: dict) -> GAState | None:
    """The checkpoint of an interrupted fit with the same settings, if there is one."""
    if not path.exists():
        return None
    saved = pickle.loads(path.read_bytes())
    return saved["state"] if saved.get("key") == key else None


@dataclasses.dataclass
class _Job:
    config: dict
    scenes: Scenes
    index: TrialIndex
    split: dict[str, str]
    settings: FitSettings


def _prepare(args, condition: str, shortlist: bool, negotiation: bool) -> _Job:
    config = yaml.safe_load(Path(args.config).read_text())
    section = config["chapter4"]
    scenes, index = load_scenes(
        args.fit_input, args.logs, condition, Grid(section["grid_cell_m"]), shortlist, negotiation
    )
    groups = index.frame["group"].unique().tolist()
    split = split_groups(groups, config["seed"], section["train_share"])
    ga = GASettings(seed=config["seed"], **section["profiles"][section["profile"]])
    settings = FitSettings(
        ga=ga, substeps=section["substeps"], workers=args.workers, negotiation=negotiation
    )
    return _Job(config, scenes, index, split, settings)


def _fit(job: _Job, args, name: str, train: np.ndarray | None = None) -> tuple[GAState, np.ndarray]:
    """Run (or resume) the GA on the training rows (default: every trial of the training
    groups); the best set's predictions on all."""
    if train is None:
        train = np.flatnonzero(job.index.frame["group"].map(job.split) == "train")
    key = {
        "name": name,
        "ga": dataclasses.asdict(job.settings.ga),
        "section": job.config["chapter4"],
        "input": Path(args.fit_input).stat().st_size,
    }
    checkpoint = Path(args.checkpoint)
    resume = _resume(checkpoint, key)
    start = time.perf_counter()
    ga = job.settings.ga
    with tqdm(
        total=min(ga.max_generations, ga.stall_generations),
        desc=f"GA {name}",
        unit="gen",
        initial=resume.generation if resume else 0,
    ) as bar:
        writer = _checkpoint_writer(checkpoint, key, bar, ga)
        state = fit_policy(job.scenes.subset(train), job.settings, resume, writer)
    print(
        f"{name}: {state.generation} generations in {time.perf_counter() - start:.1f} s",
        file=sys.stderr,
    )
    checkpoint.unlink(missing_ok=True)
    predictions = replay(
        as_params(state.best[None, :]),
        job.scenes,
        job.settings.substeps,
        job.settings.stimuli,
        negotiation=job.settings.negotiation,
    )[0]
    return state, predictions


def _result(name: str, job: _Job, state: GAState) -> dict:
    return {
        "model": name,
        "profile": job.config["chapter4"]["profile"],
        "ga": dataclasses.asdict(job.settings.ga),
        "generations": state.generation,
        "train_error": state.best_score,
        "parameters": dict(zip(PARAMETERS, map(float, state.best), strict=True)),
        "split": job.split,
    }


def _fit_policy(args: argparse.Namespace) -> None:
    job = _prepare(args, MODELS[args.model], args.model == "colour_distance", False)
    state, predictions = _fit(job, args, args.model)
    result = _result(args.model, job, state)
    frequent = np.full_like(
        predictions,
        most_frequent_block(
            job.scenes.subset(np.flatnonzero(job.index.frame["group"].map(job.split) == "train"))
        ),
    )
    result["accuracy"] = {
        name: accuracy_summary(pred, job.scenes, job.index, job.split)
        for name, pred in (
            ("model", predictions),
            ("nearest_block", nearest_block(job.scenes)),
            ("most_frequent_block", frequent),
        )
    }
    if args.model == "distance":  # Section 4.8: the uninstructed condition, Distance model
        other = _prepare(args, "uninstructed", False, False)
        scored = replay(
            as_params(state.best[None, :]),
            other.scenes,
            job.settings.substeps,
            job.settings.stimuli,
        )[0]
        result["uninstructed"] = accuracy_summary(scored, other.scenes, other.index, other.split)[
            "all"
        ]
    write_parquet(args.replay, replay_frame(predictions, job.scenes, job.index, job.split))
    write_text(args.out, json.dumps(result, indent=2) + "\n")


def _fit_negotiation(args: argparse.Namespace) -> None:
    shortlist = args.condition != "distance"
    job = _prepare(args, args.condition, shortlist, True)
    individual = json.loads(Path(args.individual_fit).read_text())
    alone = {k: np.array([v]) for k, v in individual["parameters"].items()}
    without = replay(alone, job.scenes, job.settings.substeps, job.settings.stimuli)[0]
    chosen = negotiation_training(
        job.index, job.split, Path(args.logs), job.config["chapter4"], job.config["seed"]
    )
    rows = None if chosen is None else trial_rows(job.index, chosen)
    state, predictions = _fit(job, args, f"negotiation {args.condition}", rows)
    result = _result(f"negotiation_{args.condition}", job, state)
    result["individual_model"] = individual["model"]
    if chosen is not None:
        result["training_trials"] = chosen.to_dict(orient="records")
    result["accuracy"] = {
        "with": accuracy_summary(predictions, job.scenes, job.index, job.split),
        "without": accuracy_summary(without, job.scenes, job.index, job.split),
        "nearest_block": accuracy_summary(
            nearest_block(job.scenes), job.scenes, job.index, job.split
        ),
    }
    result["per_dyad"] = per_group_accuracy(predictions, job.scenes, job.index).round(6).to_dict()
    write_parquet(args.replay, replay_frame(predictions, job.scenes, job.index, job.split))
    write_text(args.out, json.dumps(result, indent=2) + "\n")


def _read_fits(paths: list[str]) -> dict[str, dict]:
    fits = [json.loads(Path(p).read_text()) for p in paths]
    return {f["model"]: f for f in fits}


def _tables(args: argparse.Namespace) -> None:
    """Tables 4.1-4.3 and 4.9 (captions from the registry) and their comparisons with the
    numbers the thesis prints (kind data: the motion cohort is not calibrated to them)."""
    fits = _read_fits(args.fits)
    negotiation = _read_fits(args.negotiation_fits)
    participants = read_motion_logs({n: Path(args.dyadic_logs) / f"{n}.parquet" for n in TABLES})[
        "participants"
    ]
    reported = comparison.read_reported(args.reported)
    built_tables = {
        "table_4_1": table_4_1(fits, reported),
        "table_4_2": table_4_2({**fits, **negotiation}),
        "table_4_3": table_4_3(negotiation, reported),
        "table_4_9_correlations": demographics_correlations(negotiation, participants, reported),
    }
    for table_id, built in built_tables.items():
        entry = registry.entry(table_id)
        caption = caption_with_source(entry["caption"], args.data_label)
        write_all(table_id, caption, built, Path(args.tables_dir) / table_id, entry.get("label"))
        compared = [comparison.compare(reported, key, built.values) for key in entry["reported"]]
        write_csv(Path(args.comparisons_dir) / f"{table_id}.csv", pd.concat(compared))


def _approach_samples(labels: np.ndarray, valid: np.ndarray, lead: int = 2) -> list[int]:
    """Samples `lead` before each change of the next-block label (a grasp), in order."""
    n = int(valid.sum())
    changes = np.flatnonzero(labels[1:n] != labels[: n - 1]) + 1
    return [max(int(c) - lead, 0) for c in changes]


def _first_test_rows(job: _Job) -> pd.DataFrame:
    frame = job.index.frame.assign(row=np.arange(len(job.index.frame)))
    test = sorted(g for g, part in job.split.items() if part == "test")
    return frame[frame["group"] == test[0]]


def _figures(args: argparse.Namespace) -> None:
    from pipeline.chapter4_figures import animate_trial, kernel_shapes, snapshots
    from pipeline.figures import save

    out = Path(args.figures_dir)
    label = f"Data: {args.data_label}."
    save(
        kernel_shapes(),
        "Figure 3.4: Examples of interaction kernels (Eq 4.2): working memory "
        "(green), detection (blue), selection (red); response to one active cell.",
        out / "fig_3_4",
    )

    args.fit_input, args.logs = args.individual_fit_input, args.individual_logs
    job = _prepare(args, "distance", False, False)
    fit = json.loads(Path(args.distance_fit).read_text())
    params = {k: np.array([v]) for k, v in fit["parameters"].items()}
    predictions = replay(params, job.scenes)[0]
    row = int(_first_test_rows(job)["row"].iloc[0])
    first, second = _approach_samples(job.scenes.labels[row], job.scenes.valid[row])[:2]
    group, trial = job.index.frame.iloc[row][["group", "trial"]]
    where = f"participant {group}, character {trial} (a test participant)"
    for figure_id, sample, text in (
        ("fig_4_3", first, "approaching the first block"),
        ("fig_4_4", second, "approaching the second block after placing the first"),
    ):
        save(
            snapshots(params, job.scenes, [(row, sample, -1.0)], predictions),
            f"Figure {figure_id[4]}.{figure_id[6]}: Distance model's activation over the table "
            f"top, {where}, {text}; outlined: the predicted block. {label}",
            out / figure_id,
        )
    animate_trial(params, job.scenes, row, predictions, out / "anim_trial_distance.gif")

    args.fit_input, args.logs = args.dyadic_fit_input, args.dyadic_logs
    job = _prepare(args, "distance", False, True)
    fit = json.loads(Path(args.negotiation_fit).read_text())
    params = {k: np.array([v]) for k, v in fit["parameters"].items()}
    predictions = replay(params, job.scenes, negotiation=True)[0]
    rows = _first_test_rows(job)
    rows = rows[rows["trial"] == rows["trial"].iloc[0]].sort_values("agent")
    # before either agent's second grasp, the moment both wrists move fastest together
    n = min(
        _approach_samples(job.scenes.labels[r], job.scenes.valid[r], lead=0)[1] for r in rows["row"]
    )
    speeds = np.linalg.norm(np.diff(job.scenes.wrist[rows["row"], :n], axis=1), axis=-1)
    sample = int(speeds.min(axis=0).argmax()) + 1
    panels = [
        (int(r), sample, -1.0 if a == "p1" else 1.0)
        for r, a in zip(rows["row"], rows["agent"], strict=True)
    ]
    group, trial = rows.iloc[0][["group", "trial"]]
    save(
        snapshots(params, job.scenes, panels, predictions, negotiation=True),
        f"Figure 4.5: Own-field activation of participant 1 (left) and participant 2 (right) "
        f"with the negotiation layer, dyad {group}, character {trial}, at the moment both "
        f"wrists move fastest together. {label}",
        out / "fig_4_5",
    )


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--fit-input", required=True, help="results/motion/<experiment>/fit_input.parquet"
    )
    p.add_argument("--logs", required=True, help="the experiment's log directory (blocks, picks)")
    p.add_argument("--config", required=True, help="resolved config with the chapter4 section")
    p.add_argument("--workers", type=int, default=2, help="threads scoring the population (2)")
    p.add_argument("--checkpoint", required=True, help="GA state after each generation; resumed")
    p.add_argument("--out", required=True, help="output fit JSON")
    p.add_argument("--replay", required=True, help="output per-sample predictions (Parquet)")


def add_commands(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser("fit-policy", help="fit one individual policy model (Table 4.1) with the GA")
    p.add_argument("--model", required=True, choices=list(MODELS))
    _common(p)
    p.set_defaults(func=_fit_policy)

    p = sub.add_parser("fit-negotiation", help="fit the negotiation layer for one dyadic condition")
    p.add_argument("--condition", required=True, choices=list(NEGOTIATION_CONDITIONS))
    p.add_argument("--individual-fit", required=True, help="fit JSON of the individual model")
    _common(p)
    p.set_defaults(func=_fit_negotiation)

    p = sub.add_parser("chapter4-figures", help="Figs 3.4, 4.3-4.5 and a trial animation")
    for name, what in (
        ("individual-fit-input", "individual fit_input.parquet"),
        ("individual-logs", "individual log directory"),
        ("dyadic-fit-input", "dyadic fit_input.parquet"),
        ("dyadic-logs", "dyadic log directory"),
        ("distance-fit", "fit JSON of the Distance model"),
        ("negotiation-fit", "fit JSON of the negotiation layer, Distance condition"),
        ("config", "resolved config"),
        ("data-label", "data source named in the captions"),
        ("figures-dir", "output directory"),
    ):
        p.add_argument(f"--{name}", required=True, help=what)
    p.set_defaults(func=_figures, workers=1)

    p = sub.add_parser("chapter4-tables", help="Tables 4.1-4.3 and Section 4.9 from the fits")
    p.add_argument("--fits", nargs="+", required=True, help="individual fit JSON files")
    p.add_argument("--negotiation-fits", nargs="+", required=True, help="negotiation fit JSONs")
    p.add_argument("--dyadic-logs", required=True, help="dyadic log directory (participants)")
    p.add_argument("--reported", required=True, help="data/reported/thesis_numbers.csv")
    p.add_argument("--data-label", required=True)
    p.add_argument("--tables-dir", required=True)
    p.add_argument("--comparisons-dir", required=True, help="per-table comparison CSVs")
    p.set_defaults(func=_tables)
