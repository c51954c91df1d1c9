"""Tables 4.4 and 4.5: the MLP and the LSTM network beside the DNF (Section 4.10).

Table 4.4 is the thesis's layout: per network, experiment and set, the accuracy per condition
(mean over the runs of the mean over participants or dyads) and its SD over the runs, as the
thesis's caption says ("calculated over 10 runs"). Table 4.5 puts the DNF, the MLP, the LSTM and
the nearest-block baseline side by side per condition; the thesis prints its caption only.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd

from pipeline.exhibits.chapter4.tables import Fits, over_replicates, percent, printed_cell, sd_cell
from pipeline.exhibits.table import BuiltTable, long_values, spec_for

NETWORK_LABELS = {"mlp": "MLP", "lstm": "RNN (LSTM)"}
EXPERIMENT_LABELS = {"individual": "Individual", "dyadic": "Dyad"}
CONDITION_LABELS = {
    "distance": "Distance",
    "colour": "Colour",
    "colour_distance": "Distance & Colour",
}
SETS = {"train": "Training Set", "test": "Test Set"}


def _over_runs(runs: Sequence[Mapping], part: str) -> tuple[float, float | None]:
    """Mean over the runs and the SD of the runs' accuracies (Table 4.4's STD)."""
    means = np.array([r["accuracy"][part]["mean"] for r in runs])
    return float(means.mean()), (float(means.std(ddof=1)) if len(means) > 1 else None)


def _budget_note(runs: Sequence[Mapping], search: Mapping) -> str:
    first = runs[0]
    budget = first["budget"]
    tried = search["search"]
    best = ", ".join(f"{k} {v}" for k, v in search["best"].items())
    return (
        f"Budget '{first['profile']}': {budget['runs']} seeded run(s) per condition (the thesis: "
        f"10), at most {budget['max_epochs']} epochs, early stopping on held-out training "
        f"trials. MLP hyper-parameters from a randomised search of {tried['iterations']} "
        f"combinations with {tried['folds']}-fold cross validation by participant (the thesis: "
        f"500 with 5 folds): {best}. LSTM: the thesis's topology "
        f"({', '.join(f'{k} {v}' for k, v in _lstm(runs).items())})."
    )


def _lstm(runs: Sequence[Mapping]) -> Mapping:
    return next((r["hyper_parameters"] for r in runs if r["network"] == "lstm"), {})


def table_4_4(
    runs: Sequence[Mapping], search: Mapping, reported: pd.DataFrame, precision: Mapping[str, str]
) -> BuiltTable:
    """Rows (network, experiment, set) with the thesis's printed row above each; columns per
    condition: accuracy and STD over the runs, at the registry's precision."""
    accuracy, sd_spec = spec_for(precision, "accuracy"), spec_for(precision, "sd")
    by_key = {(r["network"], r["experiment"]): r for r in runs}
    rows, values = [], []
    for network, experiment in by_key:
        result = by_key[(network, experiment)]
        for part, part_label in SETS.items():
            key = f"{network}/{experiment}/{part}"
            head = {
                "ANN": NETWORK_LABELS[network],
                "Experiment": EXPERIMENT_LABELS[experiment],
                "Set": part_label,
            }
            thesis = head | {"Source": "Thesis (Table 4.4)"}
            ours = head | {"Source": "Recomputed"}
            for condition, label in CONDITION_LABELS.items():
                mean, sd = _over_runs(result["conditions"][condition]["runs"], part)
                thesis |= {
                    label: printed_cell(reported, "4.4", key, condition),
                    f"{label} STD": printed_cell(reported, "4.4", key, f"{condition}/sd"),
                }
                ours |= {label: percent(mean, accuracy), f"{label} STD": sd_cell(sd, sd_spec)}
                values.append((key, condition, mean))
                if sd is not None:
                    values.append((key, f"{condition}/sd", sd))
            rows += [thesis, ours]
    notes = (
        _budget_note(runs, search),
        "Accuracy as the DNF's (Eq 4.6-4.7): per sample, the predicted block against the block "
        "grasped next, the mean over the participants (individual) or dyads of the set; the same "
        "training and test participants as the DNF fits (Tables 4.1 and 4.3). STD: over the runs. "
        "Inputs per sample: which blocks are on the table, where they are, the wrist (and the "
        "partner's wrist in dyads); the LSTM sees the window x_{t-w} .. x_t.",
    )
    return BuiltTable(pd.DataFrame(rows), long_values(values), notes)


def _dnf(fits: Fits, layers: Fits, experiment: str, condition: str, part: str) -> float | None:
    """The DNF's accuracy in a condition: Table 4.1's policy models for individuals, Table
    4.3's system with the negotiation layer for dyads; None where no DNF is fitted."""
    if experiment == "individual":
        return (
            over_replicates(fits[condition], "model", part)["mean"] if condition in fits else None
        )
    return over_replicates(layers[condition], "with", part)["mean"] if condition in layers else None


def table_4_5(
    runs: Sequence[Mapping], search: Mapping, fits: Fits, layers: Fits, precision: Mapping[str, str]
) -> BuiltTable:
    """Rows (experiment, condition, set); columns DNF, MLP, LSTM, nearest block; the
    highest of the three models per row is marked in bold, as in the thesis."""
    accuracy = spec_for(precision, "accuracy")
    by_key = {(r["network"], r["experiment"]): r for r in runs}
    rows, values = [], []
    for experiment, experiment_label in EXPERIMENT_LABELS.items():
        for condition, condition_label in CONDITION_LABELS.items():
            for part, part_label in SETS.items():
                key = f"{experiment}/{condition}/{part}"
                scores = {"DNF": _dnf(fits, layers, experiment, condition, part)}
                nearest = None
                for network, label in NETWORK_LABELS.items():
                    result = by_key.get((network, experiment))
                    if result is None:
                        scores[label] = None
                        continue
                    cell = result["conditions"][condition]
                    scores[label] = _over_runs(cell["runs"], part)[0]
                    nearest = cell["nearest_block"][part]["mean"]
                best = max((v for v in scores.values() if v is not None), default=None)
                row = {
                    "Experiment": experiment_label,
                    "Condition": condition_label,
                    "Set": part_label,
                }
                for label, value in scores.items():
                    text = "n/a" if value is None else percent(value, accuracy)
                    row[label] = f"**{text}**" if value is not None and value == best else text
                    if value is not None:
                        column = "dnf" if label == "DNF" else label.split()[0].lower()
                        values.append((key, column, value))
                row["Nearest block, any colour"] = (
                    "n/a" if nearest is None else percent(nearest, accuracy)
                )
                if nearest is not None:
                    values.append((key, "nearest_block", nearest))
                rows.append(row)
    notes = (
        _budget_note(runs, search),
        "DNF: the individual policy models of Table 4.1 (Distance; Colour and Distance) and, for "
        "dyads, the system with the negotiation layer of Table 4.3, mean over the fits' seeded "
        "replicates. The individual Colour condition's DNF is the Colour policy alone (Section "
        "4.5.2, fixed parameters, no fit): right when the block grasped next has the colour it "
        "selects, and after the last grasp when it selects none; the thesis reports 100 % for it. "
        "Nearest block, any colour: the block nearest the wrist among every block on the table, "
        "on the same samples as the networks (Table 4.1's baseline for Colour and Distance is "
        "the nearest of the colour shortlist, the integrator's own blocks). "
        "Bold: the highest of the three models in the row, not a claim of significance.",
    )
    return BuiltTable(pd.DataFrame(rows), long_values(values), notes)


def ann_tables(
    runs: Sequence[Mapping],
    search: Mapping,
    fits: Fits,
    layers: Fits,
    reported: pd.DataFrame,
    precision: Mapping[str, Mapping[str, str]],
) -> dict[str, BuiltTable]:
    """Tables 4.4 and 4.5 by builder name, each at its printed precision (by builder)."""
    return {
        "network_accuracy": table_4_4(runs, search, reported, precision["network_accuracy"]),
        "model_comparison": table_4_5(runs, search, fits, layers, precision["model_comparison"]),
    }
