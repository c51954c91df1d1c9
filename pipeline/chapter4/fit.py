"""What a Chapter 4 fit is made of (Sections 4.6-4.8): split, search box, training trials,
scores.

- split: a seeded random 2/3 of the participants (dyads) train, the rest test;
- search boxes: from the config (chapter4.bounds), as (D, 2) arrays;
- the negotiation layer's training trials: Section 4.6's few, by dyad style;
- scores: accuracy per participant (Eq 4.6-4.7), then mean and SD as Table 4.1's caption
  says; beside it two baselines on the same samples: the on-table block nearest the wrist,
  and the block most often grasped next in the training samples.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pandas as pd

from dnf_core.policies import NO_BLOCK, PARAMETERS, Scenes, regime_shares
from pipeline import seeds
from pipeline.chapter4.scenes import TrialIndex
from pipeline.measures.dyads import dyad_styles
from pipeline.measures.motion import fit_input_paths


def box(bounds: dict, names: Sequence[str]) -> np.ndarray:
    """(D, 2) search box of the named parameters, in order."""
    return np.array([bounds[p] for p in names])


def split_groups(groups: list[str], seed: int, train_share: float) -> dict[str, str]:
    """'train' or 'test' per group: a seeded random train_share of them train (Section 4.6)."""
    order = seeds.stream(seed, "train_test_split").permutation(sorted(groups))
    n_train = int(round(train_share * len(order)))
    return {g: ("train" if k < n_train else "test") for k, g in enumerate(order)}


def style_balanced_trials(
    frame: pd.DataFrame,
    split: dict[str, str],
    styles: pd.Series,
    per_style: dict[str, int],
    seed: int,
) -> pd.DataFrame:
    """Section 4.6's negotiation training set: per_style[style] trials of training dyads
    acting mainly in that style ("3 trials with participants having mainly serial actions
    and 3 ... parallel"), drawn at random, seeded. A style with too few trials lends its
    shortfall to the other. Returns the chosen trials: group, trial, style."""
    trials = frame.loc[frame["group"].map(split) == "train", ["group", "trial"]]
    trials = trials.drop_duplicates().sort_values(["group", "trial"], ignore_index=True)
    trials["style"] = trials["group"].map(styles)
    if trials["style"].isna().any():
        missing = sorted(trials.loc[trials["style"].isna(), "group"].unique())
        raise ValueError(f"no serial/parallel style for training dyads {missing}")
    rng = seeds.stream(seed, "negotiation_trials")
    shuffled = {
        style: trials[trials["style"] == style].iloc[rng.permutation(n)]
        for style, n in trials["style"].value_counts().sort_index().items()
    }
    wanted = {style: min(n, len(shuffled.get(style, ()))) for style, n in per_style.items()}
    spare = sum(per_style.values()) - sum(wanted.values())
    for style in sorted(wanted):  # shortfalls filled from the other style's remaining trials
        extra = min(spare, len(shuffled.get(style, ())) - wanted[style])
        wanted[style] += extra
        spare -= extra
    chosen = [shuffled[s].iloc[:n] for s, n in sorted(wanted.items()) if n]
    return pd.concat(chosen, ignore_index=True) if chosen else trials.iloc[:0]


def dyad_interaction(index: TrialIndex, fit_input: Path) -> pd.DataFrame:
    """Per dyad and trial of these scenes' dyads, as the dyadic fitting input holds it (the
    wrists' conflict episodes and both-moving share, `pipeline.measures.dyads`)."""
    interaction = pd.read_parquet(fit_input_paths(fit_input, interaction=True)["interaction"])
    mine = interaction["group"].isin(set(index.frame["group"]))
    return interaction[mine].reset_index(drop=True)


def negotiation_training(
    index: TrialIndex, split: dict[str, str], interaction: pd.DataFrame, settings
) -> pd.DataFrame | None:
    """The trials the negotiation layer trains on: with settings.negotiation_training
    = {serial: n, parallel: m}, Section 4.6's style-balanced few (styles from the dyads'
    interaction, `dyad_interaction`), drawn with settings.seed; None for every trial of the
    training dyads."""
    per_style = settings.negotiation_training
    if per_style is None:
        return None
    styles = dyad_styles(interaction)
    return style_balanced_trials(index.frame, split, styles, per_style, settings.seed)


def trial_rows(index: TrialIndex, trials: pd.DataFrame) -> np.ndarray:
    """Rows of a Scenes batch (every agent) whose (group, trial) is among trials."""
    keys = pd.MultiIndex.from_frame(index.frame[["group", "trial"]])
    return np.flatnonzero(keys.isin(pd.MultiIndex.from_frame(trials[["group", "trial"]])))


def as_params(vectors: np.ndarray, names: Sequence[str] = PARAMETERS) -> dict[str, np.ndarray]:
    """(P, D) parameter vectors -> the parameter dict of dnf_core (policies by default;
    NEGOTIATION_PARAMETERS for the layer)."""
    return {name: vectors[:, k] for k, name in enumerate(names)}


def nearest_block(scenes: Scenes) -> np.ndarray:
    """Baseline: the on-table block nearest the wrist at each sample, (T, S)."""
    distance = np.linalg.norm(scenes.wrist[:, :, None, :] - scenes.blocks[:, None, :, :], axis=-1)
    distance = np.where(scenes.present, distance, np.inf)
    best = distance.argmin(axis=-1) + 1
    return np.where(scenes.present.any(axis=-1), best, NO_BLOCK)


def most_frequent_block(train: Scenes) -> int:
    """Baseline: the label most often seen in the training samples (blocks only)."""
    labels = train.labels[train.valid & (train.labels != NO_BLOCK)]
    return int(np.bincount(labels).argmax())


def per_group_accuracy(
    predictions: np.ndarray,
    scenes: Scenes,
    index: TrialIndex,
    by: tuple[str, ...] = ("group",),
    samples: np.ndarray | None = None,
) -> pd.Series:
    """Eq 4.6-4.7 per participant or dyad (or, by group and agent, per dyad member), in %
    (samples pooled over its trials); `samples` (T, S) restricts it to some valid samples
    (a group with none of them is left out)."""
    kept = scenes.valid if samples is None else scenes.valid & samples
    right = ((predictions == scenes.labels) & kept).sum(axis=1)
    frame = index.frame.assign(right=right, n=kept.sum(axis=1))
    totals = frame.groupby(list(by))[["right", "n"]].sum()
    totals = totals[totals["n"] > 0]
    return 100 * totals["right"] / totals["n"]


# Accuracy is also reported on the samples whose label is a block and on those whose label
# is "no block" (after an agent's last grasp): a model that learns to say "no block" gains
# only on the second kind.
LABEL_KINDS = {
    "block": lambda labels: labels != NO_BLOCK,
    "no_block": lambda labels: labels == NO_BLOCK,
}


def _summary(groups: pd.Series, people: pd.Series) -> dict:
    return {
        "mean": float(groups.mean()) if groups.size else None,
        "sd": float(people.std(ddof=1)) if people.size > 1 else None,
        "n": int(groups.size),
    }


def accuracy_summary(
    predictions: np.ndarray, scenes: Scenes, index: TrialIndex, split: dict[str, str]
) -> dict[str, dict]:
    """Per set (train, test, all): mean accuracy over groups and, as the captions of
    Tables 4.1 and 4.3 say, the SD over participants (dyad members for dyads); the same on
    the samples whose label is a block and on those whose label is "no block" ("block",
    "no_block"); and the field's regime, the share of samples with no block, one and
    several above threshold ("regime")."""
    out = {}
    group_set = index.frame["group"].map(split).to_numpy()
    for part in ("train", "test", "all"):
        rows = np.ones(len(group_set), bool) if part == "all" else group_set == part
        entry = {}
        for kind, chooser in {"all": None, **LABEL_KINDS}.items():
            samples = None if chooser is None else chooser(scenes.labels)
            groups = per_group_accuracy(predictions, scenes, index, samples=samples)
            people = per_group_accuracy(predictions, scenes, index, ("group", "agent"), samples)
            keep_g = groups.index.map(split) == part if part != "all" else slice(None)
            keep_p = (
                people.index.get_level_values("group").map(split) == part
                if part != "all"
                else slice(None)
            )
            summary = _summary(groups[keep_g], people[keep_p])
            if chooser is None:
                entry |= summary
            else:
                entry[kind] = summary
        entry["regime"] = regime_shares(predictions[rows], scenes.valid[rows])
        out[part] = entry
    return out
