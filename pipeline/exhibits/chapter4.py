"""Tables 4.1-4.3 and the Section 4.9 correlations from the fit results.

Table 4.1 puts the thesis's printed accuracies beside ours and two baselines scored on
the same participants; Tables 4.2 and 4.3 have no body in the thesis text, so there is
nothing to set beside them but the text's own remarks (the 26% gain for Colour); the
Section 4.9 correlations stand beside the printed ones. The printed numbers are read from
data/reported/thesis_numbers.csv (tables 4.1, 4.9, text_4.11), the ledger's one source;
each table's values are keyed like those rows so the ledger can set them side by side.
"""

from __future__ import annotations

from collections.abc import Mapping

import pandas as pd
from scipy import stats

from dnf_core.policies import PARAMETERS
from pipeline.chapter4.result import FitResult
from pipeline.constants import NEGOTIATION_MODELS
from pipeline.exhibits.table import BuiltTable, long_values

MODEL_LABELS = {"distance": "Distance", "colour_distance": "Colour and Distance"}
ROWS = {
    "model": "DNF model",
    "nearest_block": "Baseline: block nearest the wrist",
    "most_frequent_block": "Baseline: most frequent block",
}
SETS = {"train": "Training set", "test": "Test set"}


def _printed(reported: pd.DataFrame, table: str, row: str, column: str) -> str:
    """A number as the thesis prints it ("-" when the reported numbers lack it)."""
    hit = reported[
        (reported["table"] == table) & (reported["row"] == row) & (reported["column"] == column)
    ]
    return hit["printed"].iloc[0] if len(hit) else "-"


def table_4_1(fits: Mapping[str, FitResult], reported: pd.DataFrame) -> BuiltTable:
    """Rows: (source, set); per model, accuracy mean and SD over participants."""
    rows, values = [], []
    models = [m for m in MODEL_LABELS if m in fits]
    for part, part_label in SETS.items():
        thesis = {"Scored by": "Thesis (Table 4.1)", "Set": part_label}
        for m in models:
            thesis |= {
                MODEL_LABELS[m]: _printed(reported, "4.1", f"model/{part}", m),
                f"{MODEL_LABELS[m]} STD": _printed(reported, "4.1", f"model/{part}", f"{m}/sd"),
            }
        rows.append(thesis)
        for source, label in ROWS.items():
            row = {"Scored by": label, "Set": part_label}
            for m in models:
                acc = fits[m].accuracy[source][part]
                sd = "-" if acc["sd"] is None else f"{acc['sd']:.2f}"
                row |= {MODEL_LABELS[m]: f"{acc['mean']:.2f}%", f"{MODEL_LABELS[m]} STD": sd}
                values.append((f"{source}/{part}", m, acc["mean"]))
                if acc["sd"] is not None:
                    values.append((f"{source}/{part}", f"{m}/sd", acc["sd"]))
            rows.append(row)
    first = fits[models[0]]
    notes = (
        f"Fitted with the '{first.profile}' GA profile (population {first.ga['population']}, "
        f"at most {first.ga['max_generations']} generations, stall limit "
        f"{first.ga['stall_generations']}); generations run: "
        + ", ".join(f"{MODEL_LABELS[m]} {fits[m].generations}" for m in models)
        + ".",
        "Participants per set: "
        + ", ".join(
            f"{MODEL_LABELS[m]} {fits[m].accuracy['model']['train']['n']} train / "
            f"{fits[m].accuracy['model']['test']['n']} test"
            for m in models
        )
        + ". Colour and Distance is the policy integrator fed the colour policy's shortlist.",
    )
    if "distance" in fits and fits["distance"].uninstructed:
        acc = fits["distance"].uninstructed
        printed = _printed(reported, "text_4.11", "uninstructed/all", "distance")
        notes += (
            f"Uninstructed condition scored with the Distance model (all {acc['n']} participants, "
            f"no training): {acc['mean']:.2f}% (SD {acc['sd']:.2f}); the thesis reports "
            f"{printed}.",
        )
        values.append(("uninstructed/all", "distance", acc["mean"]))
    return BuiltTable(
        pd.DataFrame(rows), long_values(values), notes
    )


def table_4_2(fits: Mapping[str, FitResult]) -> BuiltTable:
    """One row per model: the nine fitted parameters (widths in field cells, tau in steps)."""
    labels = {**MODEL_LABELS} | {
        f"negotiation_{c}": f"Negotiation layer, {label}" for c, label in CONDITION_LABELS.items()
    }
    rows = [
        {"Model": label, **{p: f"{fits[m].parameters[p]:.3f}" for p in PARAMETERS}}
        for m, label in labels.items()
        if m in fits
    ]
    return BuiltTable(pd.DataFrame(rows), long_values())


CONDITION_LABELS = {
    "distance": "Distance",
    "colour": "Colour",
    "colour_distance": "Colour and Distance",
}


def _cell(acc: dict) -> tuple[str, str]:
    return f"{acc['mean']:.2f}%", "-" if acc["sd"] is None else f"{acc['sd']:.2f}"


def _styles(trials: list[dict]) -> str:
    counts = pd.Series([t["style"] for t in trials]).value_counts().sort_index()
    return ", ".join(f"{n} {style}" for style, n in counts.items())


def table_4_3(negotiation: Mapping[str, FitResult], reported: pd.DataFrame) -> BuiltTable:
    """Rows: with the layer (train, test), without it (all dyads), the nearest-block baseline;
    a column pair per dyadic condition. The thesis's body is not in its text."""
    conditions = [c for c in NEGOTIATION_MODELS if f"negotiation_{c}" in negotiation]
    layout = (
        ("With Negotiation Layer", "Training set", "with", "train"),
        ("With Negotiation Layer", "Test set", "with", "test"),
        ("Without Negotiation Layer", "All data", "without", "all"),
        ("Baseline: block nearest the wrist", "All data", "nearest_block", "all"),
    )
    rows, values = [], []
    for system, part_label, source, part in layout:
        row = {"System": system, "Set": part_label}
        for c in conditions:
            acc = negotiation[f"negotiation_{c}"].accuracy[source][part]
            mean, sd = _cell(acc)
            row |= {CONDITION_LABELS[c]: mean, f"{CONDITION_LABELS[c]} STD": sd}
            values.append((f"{source}/{part}", c, acc["mean"]))
        rows.append(row)
    gain = {
        c: negotiation[f"negotiation_{c}"].accuracy["with"]["test"]["mean"]
        - negotiation[f"negotiation_{c}"].accuracy["without"]["all"]["mean"]
        for c in conditions
    }
    values += [(f"gain/{c}", "points", g) for c, g in gain.items()]
    printed = _printed(reported, "text_4.11", "gain/colour", "points")
    notes = (
        "Gain of the layer (test set with it minus all data without it), percentage points: "
        + ", ".join(f"{CONDITION_LABELS[c]} {g:+.2f}" for c, g in gain.items())
        + f". The thesis reports its largest gain, {printed}, for the Colour condition.",
        "Without the layer: the individual models of Table 4.1 (Distance; Colour and Distance "
        "for the colour conditions) applied to each agent, no training on dyadic data.",
    )
    trained = {c: negotiation[f"negotiation_{c}"].training_trials for c in conditions}
    if any(trained.values()):
        notes += (
            "The layer trained on a few trials of the training dyads (Section 4.6), by the "
            "dyad's style measured from the wrists: "
            + "; ".join(f"{CONDITION_LABELS[c]} {_styles(t)}" for c, t in trained.items() if t)
            + ". 'Training set' scores every trial of those dyads.",
        )
    return BuiltTable(
        pd.DataFrame(rows), long_values(values), notes
    )


def dyad_differences(participants: pd.DataFrame) -> pd.DataFrame:
    """Per dyad, the binary demographic differences of Section 4.9."""
    hand = participants["handedness"].replace({"dual": "right"})  # the dual-handed used the right
    people = participants.assign(handedness=hand).sort_values(["group", "role"])
    pairs = people.groupby("group").agg(
        gender=("gender", "nunique"),
        hand=("handedness", "nunique"),
        height=("height_cm", lambda h: h.max() - h.min()),
        age=("age", lambda a: a.max() - a.min()),
    )
    out = pd.DataFrame(index=pairs.index)
    out["opposite handedness"] = pairs["hand"] > 1
    out["opposite gender"] = pairs["gender"] > 1
    for cm in (5, 10, 15, 20):
        out[f"height difference >= {cm} cm"] = pairs["height"] >= cm
    for years in (5, 10, 15, 20, 25):
        out[f"age difference >= {years} years"] = pairs["age"] >= years
    return out


def demographics_correlations(
    negotiation: Mapping[str, FitResult], participants: pd.DataFrame, reported: pd.DataFrame
) -> BuiltTable:
    """Pearson (point-biserial) correlation of dyad accuracy with each difference (Section 4.9)."""
    accuracy = pd.Series({g: a for fit in negotiation.values() for g, a in fit.per_dyad.items()})
    differences = dyad_differences(participants).loc[accuracy.index]
    rows, values = [], []
    for measure, flags in differences.items():
        if flags.nunique() < 2:
            r, p = float("nan"), float("nan")
        else:
            r, p = stats.pearsonr(flags.astype(float), accuracy.to_numpy())
        rows.append(
            {
                "Difference": measure,
                "Dyads with it": f"{int(flags.sum())}/{len(flags)}",
                "r": f"{r:.4f}",
                "p": f"{p:.3f}",
                "Thesis r": _printed(reported, "4.9", measure, "r"),
            }
        )
        values.append((measure, "r", r))
    notes = (
        f"{len(accuracy)} dyads of the {len(negotiation)} conditions with a negotiation layer, "
        "all of their trials (train and test).",
    )
    return BuiltTable(
        pd.DataFrame(rows), long_values(values), notes
    )


def chapter4_tables(
    fits: Mapping[str, FitResult],
    negotiation: Mapping[str, FitResult],
    participants: pd.DataFrame,
    reported: pd.DataFrame,
) -> dict[str, BuiltTable]:
    """Every Chapter 4 table by registry id, from the individual and negotiation fits."""
    return {
        "table_4_1": table_4_1(fits, reported),
        "table_4_2": table_4_2({**fits, **negotiation}),
        "table_4_3": table_4_3(negotiation, reported),
        "table_4_9_correlations": demographics_correlations(negotiation, participants, reported),
    }
