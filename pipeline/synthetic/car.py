"""Seeded synthetic cohort of the car-assembly experiment (Chapter 6).

16 participants, six trials each in Table 6.1's orders (three with the model, three with
the human wizard), seven parts a trial. A model of the experiment, not a copy of its data:

- per participant and condition, the mean over the three trials of completion time
  (whole seconds a trial), robot task share (whole parts of 7) and conflicts (whole
  counts) are placed on the values the task allows so their means and SDs round to
  Table 6.4, from correlated normals (the within-subject correlation is the HRC one);
- each participant's three trials share that mean, with a learning trend over the trial
  position (an assumption sized from Table 6.6's spread of the Wizard's positions) and
  noise, as whole seconds;
- PeRDITA dimensions (Collaboration /500, Interaction /500, Robot perception /800, Acting
  /300: 5, 5, 8 and 3 items scored 0-100, an assumption the maxima allow) are calibrated
  per trial position to Table 6.3, then split into item scores.

Writes rows of the ``hrc_characters`` and ``questionnaire_items`` contracts (experiment
``car``, character ``car``, session_order = trial position).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd

from pipeline import seeds
from pipeline.constants import CAR_PARTS, PERDITA_ITEM_MAX, PERDITA_ITEMS
from pipeline.synthetic.calibrate import Target, calibrate, standardise
from pipeline.synthetic.hrc import _correlated_normals, _target

CONDITIONS = ("model", "wizard")
# Per-participant means over three trials live on these lattices.
LATTICES = {
    "completion_time": np.arange(20 * 3, 120 * 3 + 1) / 3,  # whole seconds per trial
    "robot_task_share": np.arange(0, 3 * CAR_PARTS + 1) / (3 * CAR_PARTS),
    "conflicts": np.arange(0, 3 * 3 + 1) / 3,
}


def _split_total(total: int, parts: int, cap: int, rng: np.random.Generator) -> np.ndarray:
    """total as `parts` whole numbers in [0, cap], as even as possible, at random."""
    base = np.full(parts, total // parts)
    base[rng.permutation(parts)[: total % parts]] += 1
    if base.max() > cap:
        raise ValueError(f"cannot split {total} into {parts} values of at most {cap}")
    return base


def _spread(total: int, wanted: np.ndarray) -> np.ndarray:
    """Whole numbers near `wanted` that add up to total (largest remainders)."""
    scaled = wanted + (total - wanted.sum()) / wanted.size
    out = np.floor(scaled).astype(int)
    out[np.argsort(scaled - out)[::-1][: total - out.sum()]] += 1
    return out


def _items(score: int, items: int, rng: np.random.Generator) -> np.ndarray:
    """A dimension score as whole item scores in [0, PERDITA_ITEM_MAX] adding up to it."""
    values = _split_total(score, items, PERDITA_ITEM_MAX, rng)
    for _ in range(items * 3):  # move points between items to look less uniform
        i, j = rng.choice(items, 2, replace=False)
        step = int(rng.integers(0, 15))
        step = min(step, values[i], PERDITA_ITEM_MAX - values[j])
        values[i] -= step
        values[j] += step
    return values


def _calibrate_or_near(
    start: np.ndarray, lattice: np.ndarray, target: Target, rng: np.random.Generator
) -> np.ndarray:
    """calibrate from the start and from a few jittered starts; where the lattice search
    still cannot hit an SD printed to many digits (Tables 6.3-6.4 print some to 1e-5), the
    same mean with the SD within 0.05: the comparison then shows the miss."""
    for attempt in range(6):
        jitter = 0 if attempt == 0 else rng.normal(0, 0.05 * target.sd, start.size)
        try:
            return calibrate(np.clip(start + jitter, lattice[0], lattice[-1]), lattice, target)
        except ValueError:
            continue
    near = Target(target.mean, target.sd, target.mean_tol, max(target.sd_tol, 0.05))
    return calibrate(np.clip(start, lattice[0], lattice[-1]), lattice, near)


def _inside(rng: np.random.Generator, n: int, target, lattice: np.ndarray) -> np.ndarray:
    """Normal draws mapped to the target's mean and SD, redrawn until all lie on the scale
    (a clipped start can leave the lattice search too far from the target)."""
    for _ in range(1000):
        start = standardise(rng.standard_normal(n), target.mean, target.sd)
        if lattice[0] <= start.min() and start.max() <= lattice[-1]:
            return start
    raise ValueError(
        f"mean {target.mean} and SD {target.sd} do not fit in [{lattice[0]}, {lattice[-1]}]"
    )


def _participant_means(
    targets: Mapping, orders: pd.DataFrame, rho: float, rng: np.random.Generator
) -> dict[str, pd.DataFrame]:
    """Per measure, a participants x conditions frame of three-trial means."""
    people = sorted(orders["participant"].unique())
    out = {}
    for measure, lattice in LATTICES.items():
        z = _correlated_normals(len(people), rho, rng)
        columns = {}
        for k, condition in enumerate(CONDITIONS):
            target = _target(targets[measure][condition])
            start = standardise(z[:, k], target.mean, target.sd)
            columns[condition] = _calibrate_or_near(start, lattice, target, rng)
        out[measure] = pd.DataFrame(columns, index=people)
    return out


def simulate_car(
    targets: Mapping, orders: pd.DataFrame, rho: float, seed: int
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """hrc_characters and questionnaire_items rows of the car experiment."""
    rng = seeds.stream(seed, "car_cohort")
    means = _participant_means(targets, orders, rho, rng)
    trend, noise = float(targets["learning_s_per_trial"]), float(targets["trial_noise_s"])
    rows = []
    for (person, condition), trials in orders.groupby(["participant", "condition"], sort=True):
        positions = trials["trial"].to_numpy()
        time_total = int(round(3 * means["completion_time"].at[person, condition]))
        wanted = (
            means["completion_time"].at[person, condition]
            - trend * (positions - positions.mean())
            + rng.normal(0, noise, positions.size)
        )
        times = _spread(time_total, wanted)
        parts = _split_total(
            int(round(3 * CAR_PARTS * means["robot_task_share"].at[person, condition])),
            3,
            CAR_PARTS,
            rng,
        )
        conflicts = _split_total(
            int(round(3 * means["conflicts"].at[person, condition])), 3, 3, rng
        )
        for position, time_s, robot, conflict in zip(
            positions, times, parts, conflicts, strict=True
        ):
            rows.append(
                {
                    "experiment": "car",
                    "participant": f"C{person:02d}",
                    "condition": condition,
                    "session_order": int(position),
                    "character_order": 1,
                    "character": "car",
                    "blocks_total": CAR_PARTS,
                    "blocks_robot": int(robot),
                    "time_s": float(time_s),
                    "conflicts": int(conflict),
                }
            )
    characters = pd.DataFrame(rows).sort_values(["participant", "session_order"])
    return characters.reset_index(drop=True), _perdita(targets["perdita"], orders, rng)


def _perdita(targets: Mapping, orders: pd.DataFrame, rng: np.random.Generator) -> pd.DataFrame:
    """Item scores whose dimension sums per trial position round to Table 6.3."""
    rows = []
    ordered = orders.sort_values(["trial", "participant"])
    for position, trials in ordered.groupby("trial", sort=True):
        for dimension, items in PERDITA_ITEMS.items():
            target = _target(targets[f"t{position}"][dimension])
            lattice = np.arange(0, items * PERDITA_ITEM_MAX + 1, dtype=float)
            scores = _calibrate_or_near(
                _inside(rng, len(trials), target, lattice), lattice, target, rng
            )
            for (person, condition), score in zip(
                zip(trials["participant"], trials["condition"], strict=True), scores, strict=True
            ):
                for item, value in enumerate(_items(int(score), items, rng), start=1):
                    rows.append(
                        {
                            "experiment": "car",
                            "participant": f"C{person:02d}",
                            "condition": condition,
                            "trial": int(position),
                            "instrument": "perdita",
                            "dimension": dimension,
                            "item": item,
                            "score": float(value),
                        }
                    )
    return pd.DataFrame(rows)
