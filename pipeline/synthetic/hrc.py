"""Seeded synthetic cohort for the two HRC experiments of Chapter 5.

A model of the experiments, not a copy of their data: 40 participants per experiment,
each seeing both conditions (order counterbalanced, characters H 2 5 3 E 6 9 8 in a
random order per session). Per-participant summaries are drawn as correlated normals
(the within-subject correlation is a config value), then placed on the values the task
allows (whole blocks, whole conflicts, Likert means in steps of 1/items, tenths of a
second) so their means and SDs round to the calibration targets, and finally spread over
characters and questionnaire items. Writes the ``hrc_characters`` and
``questionnaire_items`` schemas of docs/real_data.md.
"""

from __future__ import annotations

from collections.abc import Mapping
from functools import lru_cache
from math import lcm

import numpy as np
import pandas as pd

from pipeline import seeds
from pipeline.characters import blocks_of
from pipeline.constants import (
    CHARACTER_EXPERIMENTS,
    GODSPEED_ITEMS,
    GODSPEED_SCALE,
    HRC_CHARACTERS,
    HRC_CONDITIONS,
)
from pipeline.precision import half_unit
from pipeline.synthetic.calibrate import Target, calibrate, largest_remainder, standardise

TIME_STEP = 0.1  # seconds: the resolution completion times are written with
THESIS_N = 40  # participants per experiment (Sections 5.5.1-5.5.2): every printed value reachable


def _target(printed: tuple[str, str] | list[str]) -> Target:
    mean, sd = printed
    return Target(float(mean), float(sd), half_unit(mean), half_unit(sd))


def _share_weights() -> tuple[np.ndarray, np.ndarray, int]:
    """Integer weight of one robot block per character, and the share's denominator.

    share = mean_c(k_c / n_c) = sum_c k_c * (L / n_c) / (L * C) with L = lcm(n_c).
    """
    sizes = np.array([blocks_of(c) for c in HRC_CHARACTERS])
    common = lcm(*sizes.tolist())
    return sizes, common // sizes, common * sizes.size


def reachable_shares() -> np.ndarray:
    """Every robot task share a participant can have with whole blocks per character."""
    sizes, weights, denominator = _share_weights()
    reachable = np.zeros(weights @ sizes + 1, dtype=bool)
    reachable[0] = True
    for n_c, w_c in zip(sizes, weights, strict=False):
        stage = np.zeros_like(reachable)
        for k in range(n_c + 1):
            stage[k * w_c :] |= reachable[: reachable.size - k * w_c]
        reachable = stage
    return np.flatnonzero(reachable) / denominator


def robot_blocks_for_share(share: float, rng: np.random.Generator) -> np.ndarray:
    """Robot blocks per character with exactly this share, each character's own share
    as close to it as possible (dynamic programme over characters; ties broken at random)."""
    sizes, weights, denominator = _share_weights()
    total = int(round(share * denominator))
    size = weights @ sizes + 1
    cost = np.full(size, np.inf)
    cost[0] = 0.0
    choices = []
    for n_c, w_c in zip(sizes, weights, strict=False):
        stage, choice = np.full(size, np.inf), np.zeros(size, dtype=int)
        for k in range(n_c + 1):
            step = (k / n_c - share) ** 2 + 1e-9 * rng.random()
            shifted = np.full(size, np.inf)
            shifted[k * w_c :] = cost[: size - k * w_c] + step
            better = shifted < stage
            stage[better], choice[better] = shifted[better], k
        cost = stage
        choices.append(choice)
    if not np.isfinite(cost[total]):
        raise ValueError(f"robot task share {share} is not reachable with whole blocks")
    blocks, state = np.zeros(sizes.size, dtype=int), total
    for c in range(sizes.size - 1, -1, -1):
        blocks[c] = choices[c][state]
        state -= blocks[c] * weights[c]
    return blocks


@lru_cache(maxsize=1)
def balanced_shares(max_deviation: float = 0.3) -> np.ndarray:
    """Reachable shares whose block split keeps every character's own share within
    max_deviation of it. Whole blocks make some shares reachable only through an
    all-or-nothing character (e.g. 1 robot block of 7 in "8"), which no session shows."""
    sizes = np.array([blocks_of(c) for c in HRC_CHARACTERS])
    rng = np.random.default_rng(0)
    keep = [
        share
        for share in reachable_shares()
        if np.abs(robot_blocks_for_share(share, rng) / sizes - share).max() <= max_deviation
    ]
    return np.array(keep)


def _correlated_normals(n: int, rho: float, rng: np.random.Generator) -> np.ndarray:
    a, b = rng.standard_normal((2, n))
    return np.column_stack([a, rho * a + np.sqrt(1 - rho**2) * b])


def _pinned_counts(counts: Mapping[int, int], n: int, z: np.ndarray) -> np.ndarray:
    """Values with the given histogram (rescaled to n by largest remainder), assigned to
    participants in the rank order of z so the within-subject correlation survives."""
    levels = np.array(sorted(counts), dtype=float)
    freq = np.array([counts[k] for k in sorted(counts)], dtype=float)
    values = np.repeat(levels, largest_remainder(freq / freq.sum() * n, n))
    out = np.empty(n)
    out[np.argsort(z)] = values
    return out


def _allowed_values(measure: str) -> np.ndarray:
    if measure == "completion_time":
        return np.round(np.arange(60.0, 2000.0, TIME_STEP), 1)
    if measure == "robot_task_share":
        return balanced_shares()
    if measure == "conflicts":
        return np.arange(0.0, 8 * 7 + 1)
    items = GODSPEED_ITEMS[measure]
    low, high = GODSPEED_SCALE
    return np.arange(low * items, high * items + 1) / items


def participant_summaries(
    targets: Mapping[str, Mapping],
    conditions: tuple[str, ...],
    n: int,
    rho: float,
    rng: np.random.Generator,
) -> dict[str, np.ndarray]:
    """Per measure an (n, 2) array of per-participant values, columns = conditions."""
    out = {}
    for measure, spec in targets.items():
        z = _correlated_normals(n, rho, rng)
        columns = []
        for j, condition in enumerate(conditions):
            target = spec[condition]
            if isinstance(target, Mapping):
                columns.append(_pinned_counts(target, n, z[:, j]))
                continue
            goal = _target(target)
            start = standardise(z[:, j], goal.mean, goal.sd)
            # At the thesis's n every printed mean and SD is reached; at another n some are
            # not reachable by whole values, and the closest is taken (the ledger's
            # by-construction rows then show the difference).
            columns.append(calibrate(start, _allowed_values(measure), goal, closest=n != THESIS_N))
        out[measure] = np.column_stack(columns)
    return out


def _split_time(total: float, blocks: np.ndarray, rng: np.random.Generator) -> np.ndarray:
    """Character times (tenths of a second) summing exactly to the session total."""
    tenths = int(round(total / TIME_STEP))
    weights = blocks * rng.lognormal(0.0, 0.15, blocks.size)
    exact = tenths * weights / weights.sum()
    whole = np.floor(exact).astype(int)
    whole[np.argsort(-(exact - whole))[: tenths - whole.sum()]] += 1
    return whole * TIME_STEP


def _likert_items(score: float, items: int, rng: np.random.Generator) -> np.ndarray:
    """Item responses on the Godspeed scale whose mean is exactly `score`."""
    low, high = GODSPEED_SCALE
    total = int(round(score * items))
    values = np.full(items, total // items)
    values[rng.permutation(items)[: total - values.sum()]] += 1
    for _ in range(items):  # spread responses without changing their sum
        i, j = rng.choice(items, 2, replace=False)
        if values[i] < high and values[j] > low and rng.random() < 0.5:
            values[i] += 1
            values[j] -= 1
    return values


def simulate_hrc(
    targets: Mapping[str, Mapping[str, Mapping]],
    n_participants: int,
    within_subject_correlation: float,
    seed: int,
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The ``hrc_characters`` and ``questionnaire_items`` tables of Experiments 1 and 2."""
    if not -1 < within_subject_correlation < 1:
        raise ValueError("within_subject_correlation must lie in (-1, 1)")
    rng = seeds.stream(seed, "hrc_cohort")
    blocks = np.array([blocks_of(c) for c in HRC_CHARACTERS])
    characters, items = [], []
    for experiment in CHARACTER_EXPERIMENTS:
        conditions = HRC_CONDITIONS[experiment]
        values = participant_summaries(
            targets[experiment], conditions, n_participants, within_subject_correlation, rng
        )
        first = rng.permutation(np.arange(n_participants) % 2)
        for p in range(n_participants):
            participant = f"{experiment}_p{p + 1:02d}"
            for j, condition in enumerate(conditions):
                session = 1 if first[p] == j else 2
                order = rng.permutation(len(HRC_CHARACTERS))
                time_s = _split_time(values["completion_time"][p, j], blocks, rng)
                robot = robot_blocks_for_share(values["robot_task_share"][p, j], rng)
                conflicts = rng.multinomial(int(values["conflicts"][p, j]), blocks / blocks.sum())
                for c, character in enumerate(HRC_CHARACTERS):
                    characters.append(
                        (
                            experiment,
                            participant,
                            condition,
                            session,
                            int(order[c]) + 1,
                            character,
                            int(blocks[c]),
                            int(robot[c]),
                            round(float(time_s[c]), 1),
                            int(conflicts[c]),
                        )
                    )
                for dimension, n_items in GODSPEED_ITEMS.items():
                    scores = _likert_items(values[dimension][p, j], n_items, rng)
                    for item, score in enumerate(scores, start=1):
                        items.append(
                            (
                                experiment,
                                participant,
                                condition,
                                session,
                                "godspeed",
                                dimension,
                                item,
                                int(score),
                            )
                        )
    hrc = pd.DataFrame(
        characters,
        columns=[
            "experiment",
            "participant",
            "condition",
            "session_order",
            "character_order",
            "character",
            "blocks_total",
            "blocks_robot",
            "time_s",
            "conflicts",
        ],
    ).sort_values(["experiment", "participant", "session_order", "character_order"])
    questionnaire = pd.DataFrame(
        items,
        columns=[
            "experiment",
            "participant",
            "condition",
            "trial",
            "instrument",
            "dimension",
            "item",
            "score",
        ],
    )
    return hrc.reset_index(drop=True), questionnaire
