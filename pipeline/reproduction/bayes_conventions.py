"""Which conventions reproduce the thesis's Bayesian comparisons (Tables 5.10 and 6.8).

The thesis leaves most of a Bayesian comparison's conventions unsaid: whether and how the
data were rescaled, how many cross-validation runs baycomp's correlation correction
assumed, and which tail it labels "Model is better". Its own numbers settle some of them:

- **Tail labels, every row.** baycomp's posterior of a mean difference is a Student t,
  symmetric about the sample mean difference, so the larger of the two printed tails lies
  on the side of the printed means. Each labelling ("Model is better" = P(model - other >
  ROPE), the model's value higher; or P(model - other < -ROPE), lower) either agrees with
  the means' order or does not. Swapping x and y mirrors the posterior, so the x/y order
  is the same choice as the label.
- **Everything, where the data are pinned.** Table 6.4's conflict means and SDs allow one
  sample per condition (16 participants, each a mean of 3 trials' whole counts; exact
  enumeration), and Table 5.13's z values pin Experiment 2's conflict counts (40 per
  condition). Only the pairing of participants across conditions is free, so every
  pairing is tried under every convention: a convention reproduces a printed number when
  some pairing gives it within half a unit of its print.

- **Rescaling, every row with printed means.** A Student t posterior has two free
  parameters and a row prints two tails, so the tails give back the posterior's location:
  the mean difference in the units the test saw (`analysis.bayesian.posterior_from_tails`).
  The printed means' difference over it is the divisor the data were rescaled by, whatever
  the runs (they change the scale only): 1 is no rescaling; the largest value in the data
  is at least the larger printed mean ("max").

Tables 5.11 and 6.9 have no transcribed body, and no other row's data are pinned.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
import pandas as pd

from analysis.bayesian import correlated_ttest, normalise, posterior_from_tails
from analysis.granularity import PrintedSummary, pairings, samples_with_summary
from pipeline.reproduction.derived import BAYES_TABLES, PINNED_CONFLICTS
from pipeline.reproduction.match import agrees

CELLS = ("model_better", "negligible", "human_better")
# Where each Bayesian table's printed means are: (table, the model's and the other's columns)
MEANS_OF = {"5.10": ("5.7", "negotiation", "wizard"), "6.8": ("6.4", "model", "wizard")}
NORMALISATIONS = ("none", "max")
LABELS = ("model higher", "model lower")
CAR_PARTICIPANTS, CAR_TRIALS = 16, 3  # Section 6.4
PARTICIPANTS = {"5.10": 40, "6.8": CAR_PARTICIPANTS}  # Sections 5.5.2 and 6.4
MAX_SPREAD = 4.0  # SDs above the larger mean that the largest of n <= 40 values can reach
# The step of a measure's per-participant values where it has one: the largest value is a
# multiple of it (Experiment 2's conflicts are whole counts; the car task's, means of 3)
VALUE_STEP = {("5.10", "conflicts"): 1.0, ("6.8", "conflicts"): 1 / CAR_TRIALS}
Known = Mapping[tuple, tuple[float, float]]  # (table, row, column) -> (value, tolerance)


@dataclass(frozen=True)
class PinnedPairs:
    """The samples a table's printed numbers allow: every pairing of them, as arrays."""

    source: str
    pairs: list[tuple[np.ndarray, np.ndarray]]


def _paired(model_counts, other_counts, unit: float) -> list[tuple[np.ndarray, np.ndarray]]:
    """Each pairing as (model values, other values), participant i in both arrays."""
    out = []
    for table in pairings(tuple(model_counts), tuple(other_counts)):
        cells = [(r, c, k) for r, row in enumerate(table) for c, k in enumerate(row)]
        model = np.array([r * unit for r, _, k in cells for _ in range(k)])
        other = np.array([c * unit for _, c, k in cells for _ in range(k)])
        out.append((model, other))
    return out


def pinned_samples(known: Known) -> dict[tuple[str, str], PinnedPairs]:
    """(table, measure) -> the paired samples the thesis's own numbers allow."""
    pinned = {}
    table, model, other = MEANS_OF["6.8"]
    samples = []
    for condition in (model, other):
        keys = [(table, "conflicts", f"{condition}/{statistic}") for statistic in ("mean", "sd")]
        if any(k not in known for k in keys):
            return pinned  # the thesis's file does not print them: nothing pins a sample
        (mean, mean_tol), (sd, sd_tol) = (known[k] for k in keys)
        found = samples_with_summary(
            PrintedSummary(mean, mean_tol, sd, sd_tol, CAR_PARTICIPANTS, CAR_TRIALS)
        )
        if len(found) != 1:
            return pinned  # the means and SDs no longer pin one sample: nothing to search
        samples.append(found[0])
    pinned[("6.8", "conflicts")] = PinnedPairs(
        f"Table 6.4's means and SDs allow one sample per condition ({CAR_PARTICIPANTS} "
        f"participants, means of {CAR_TRIALS} trials' counts)",
        _paired(*samples, unit=1 / CAR_TRIALS),
    )
    counts = [[PINNED_CONFLICTS[c].get(k, 0) for k in range(3)] for c in ("negotiation", "wizard")]
    pinned[("5.10", "conflicts")] = PinnedPairs(
        "Table 5.13's z values pin Experiment 2's conflict counts (40 per condition)",
        _paired(*counts, unit=1.0),
    )
    return pinned


def _labelled(model: np.ndarray, other: np.ndarray, how: str, runs: int, rope: float, label: str):
    x, y = normalise(model, other, how)
    result = correlated_ttest(x, y, rope=rope, runs=runs)  # x is the model
    higher, lower = result.higher_lower(of_y=False)
    first, last = (higher, lower) if label == "model higher" else (lower, higher)
    return dict(zip(CELLS, (first, result.p_rope, last), strict=True))


def reproductions(known: Known, printed: Mapping[tuple, str]) -> pd.DataFrame:
    """Per printed cell of Tables 5.10 and 6.8: each convention (rescaling, runs, tail
    label) and whether some pairing of the pinned data gives the printed number."""
    rows = []
    for (table, measure), pinned in pinned_samples(known).items():
        rope = known[(table, measure, "rope")][0]
        n = len(pinned.pairs[0][0])
        runs_options = [r for r in (1, 2, 4, 5, 8, 10) if n % r == 0]
        for how, runs, label in itertools.product(NORMALISATIONS, runs_options, LABELS):
            given = [_labelled(m, o, how, runs, rope, label) for m, o in pinned.pairs]
            # the pairing closest to all three printed cells at once, in tolerance units
            closest = min(
                given,
                key=lambda g: max(
                    abs(np.log(g[c] / known[(table, measure, c)][0])) if g[c] > 0 else np.inf
                    for c in CELLS
                ),
            )
            for cell in CELLS:
                value, tol = known[(table, measure, cell)]
                text = printed[(table, measure, cell)]
                hits = [g for g in given if agrees(value, text, cell, "", tol, g[cell])]
                nearest = min((g[cell] for g in given), key=lambda v: abs(v - value))
                rows.append(
                    {
                        "table": table,
                        "row": measure,
                        "column": cell,
                        "printed": text,
                        "normalise": how,
                        "runs": runs,
                        "label": label,
                        "pairings": f"{len(hits)} of {len(given)}",
                        "nearest": f"{nearest:.6g}",
                        "closest pairing": f"{closest[cell]:.6g}",
                        "reproduced": bool(hits),
                    }
                )
    return pd.DataFrame(rows)


def tail_order(known: Known) -> pd.DataFrame:
    """Per printed row of Tables 5.10 and 6.8: which tail label puts the larger printed tail
    on the side of the printed means (a symmetric posterior allows no other)."""
    rows = []
    for table, measures in BAYES_TABLES.items():
        if table not in MEANS_OF:
            continue
        source, model, other = MEANS_OF[table]
        for measure in measures:
            try:
                tails = [known[(table, measure, c)][0] for c in ("model_better", "human_better")]
                means = [known[(source, measure, f"{c}/mean")][0] for c in (model, other)]
            except KeyError:
                continue  # a cell not transcribed
            model_higher = means[0] > means[1]
            first_larger = tails[0] > tails[1]
            rows.append(
                {
                    "table": table,
                    "row": measure,
                    "means (model, other)": f"{means[0]:g}, {means[1]:g} (Table {source})",
                    "printed tails (model, other)": f"{tails[0]:g}, {tails[1]:g}",
                    "label the means allow": (
                        "model higher" if model_higher == first_larger else "model lower"
                    ),
                }
            )
    return pd.DataFrame(rows)


def settled(reproduced: pd.DataFrame) -> pd.DataFrame:
    """Per pinned row: the conventions (rescaling, runs, label) under which some pairing gives
    the three printed cells, and per cell the conventions that reproduce it alone."""
    keys = ["normalise", "runs", "label"]
    out = []
    for (table, measure), group in reproduced.groupby(["table", "row"], sort=False):
        whole = group.groupby(keys, sort=False).reproduced.all()
        winners = [", ".join(map(str, k)) for k, ok in whole.items() if ok]
        row = {"table": table, "row": measure, "every cell": "; ".join(winners) or "none"}
        for cell, cells in group.groupby("column", sort=False):
            hits = int(cells.reproduced.sum())
            row[cell] = f"{cells.printed.iloc[0]}: {hits or 'no'} of {len(cells)} conventions"
        out.append(row)
    return pd.DataFrame(out)


def _location_range(known: Known, table: str, measure: str, label: str, df: int):
    """The posterior location (model minus other) over the printed tails' rounding."""
    rope = known[(table, measure, "rope")][0]
    (better, better_tol), (other, other_tol) = (
        known[(table, measure, c)] for c in ("model_better", "human_better")
    )
    # "model higher": Model is better = P(model - other > ROPE), the upper tail
    above, below = (better, other) if label == "model higher" else (other, better)
    above_tol, below_tol = (
        (better_tol, other_tol) if label == "model higher" else (other_tol, better_tol)
    )
    corners = [
        -posterior_from_tails(a, b, rope, df).mean  # the posterior is of other - model
        for a in (above - above_tol, above + above_tol)
        for b in (below - below_tol, below + below_tol)
        if a > 0 and b > 0
    ]
    centre = -posterior_from_tails(above, below, rope, df).mean
    return centre, min(corners), max(corners)


def implied_rescaling(known: Known) -> pd.DataFrame:
    """Per printed row of Tables 5.10 and 6.8, read with the tail label its means allow: the
    mean difference the tails imply (in the test's units), the divisor that takes the printed
    means' difference there, its range over the printed numbers' rounding, and which
    rescalings that range admits ('none': 1; 'max': from the larger mean to MAX_SPREAD SDs
    above it, on the measure's VALUE_STEP where it has one)."""
    labels = {
        (r["table"], r["row"]): r["label the means allow"] for _, r in tail_order(known).iterrows()
    }
    rows = []
    for (table, measure), label in labels.items():
        source, model, other = MEANS_OF[table]
        keys = [(source, measure, f"{c}/{s}") for c in (model, other) for s in ("mean", "sd")]
        if (table, measure, "rope") not in known or any(k not in known for k in keys):
            continue
        (m1, t1), (sd1, _), (m2, t2), (sd2, _) = (known[k] for k in keys)
        centre, low, high = _location_range(known, table, measure, label, PARTICIPANTS[table] - 1)
        difference = m1 - m2
        divisor = difference / centre
        bounds = sorted(
            (difference + sign * (t1 + t2)) / location
            for sign in (-1, 1)
            for location in (low, high)
        )
        largest = max(m1, m2)
        maximum = (max(largest, bounds[0]), min(largest + MAX_SPREAD * max(sd1, sd2), bounds[-1]))
        step = VALUE_STEP.get((table, measure))
        admits = [
            name
            for name, possible in {
                "none": bounds[0] <= 1.0 <= bounds[-1],
                "max": maximum[0] <= maximum[1]
                and (step is None or np.floor(maximum[1] / step) * step >= maximum[0]),
            }.items()
            if possible
        ]
        rows.append(
            {
                "table": table,
                "row": measure,
                "label": label,
                "printed difference": f"{difference:.6g} (Table {source})",
                "implied difference (test units)": f"{centre:.6g}",
                "implied divisor": f"{divisor:.6g}",
                "over the rounding": f"{bounds[0]:.6g} to {bounds[-1]:.6g}",
                "rescaling it admits": ", ".join(admits) or "neither none nor max",
            }
        )
    return pd.DataFrame(rows)
