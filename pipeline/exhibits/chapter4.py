"""Tables 4.1-4.3 and the Section 4.9 correlations from the fit results.

Each fit has seeded replicates (`pipeline.chapter4.optimise.fit_seed`): a cell shows the
mean over replicates, the SD over participants the thesis prints (averaged over
replicates), and the SD over the replicates' means (the optimiser's spread). Beside each
model's accuracy stands its gain over the nearest-block baseline on the same samples, and
the thesis's printed numbers where it prints them (read from data/reported/thesis_numbers.csv,
the ledger's one source; each table's values are keyed like those rows).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd
from scipy import stats

from dnf_core.negotiation import NEGOTIATION_PARAMETERS
from dnf_core.policies import PARAMETERS
from pipeline.chapter4.result import FitResult
from pipeline.exhibits.table import BuiltTable, format_number, formatted, long_values, spec_for
from pipeline.motion_study import NEGOTIATION_LAYERS

Fits = Mapping[str, Sequence[FitResult]]
MODEL_LABELS = {"distance": "Distance", "colour_distance": "Colour and Distance"}
LAYER_LABELS = {
    "distance": "Distance",
    "colour": "Colour",
    "colour_distance": "Colour and Distance",
    "colour_distance_serial": "Colour and Distance, serial trials",
}
ROWS = {
    "model": "DNF model",
    "nearest_block": "Baseline: block nearest the wrist",
    "most_frequent_block": "Baseline: most frequent block",
}
SETS = {"train": "Training set", "test": "Test set"}


def printed_cell(reported: pd.DataFrame, table: str, row: str, column: str) -> str:
    """A number as the thesis prints it ("-" when the reported numbers lack it)."""
    hit = reported[
        (reported["table"] == table) & (reported["row"] == row) & (reported["column"] == column)
    ]
    return hit["printed"].iloc[0] if len(hit) else "-"


def over_replicates(fits: Sequence[FitResult], source: str, part: str) -> dict:
    """Mean accuracy over the replicates, the participants' SD (mean over replicates) and
    the SD of the replicates' means."""
    cells = [f.accuracy[source][part] for f in fits]
    means = np.array([c["mean"] for c in cells])
    sds = [c["sd"] for c in cells if c["sd"] is not None]
    return {
        "mean": float(means.mean()),
        "sd": float(np.mean(sds)) if sds else None,
        "seed_sd": float(means.std(ddof=1)) if len(means) > 1 else None,
        "n": cells[0]["n"],
    }


def sd_cell(value: float | None, spec: str) -> str:
    """An SD at the registry's spec, "-" where there is none (a single participant or seed)."""
    return "-" if value is None else format_number(value, spec)


def accuracy_specs(precision: Mapping[str, str]) -> tuple[str, str, str, str]:
    """The specs of Tables 4.1 and 4.3's accuracy, its SDs over participants and seeds, and
    the gain (the registry's ``accuracy_precision``)."""
    return tuple(spec_for(precision, k) for k in ("accuracy", "sd", "seed_sd", "gain"))


def percent(value: float, spec: str) -> str:
    """An accuracy as the thesis prints it, 89.52%."""
    return format_number(value, spec) + "%"


def _fitted_with(fits: Fits) -> str:
    replicates = next(iter(fits.values()))
    first = replicates[0]
    settings = ", ".join(f"{k} {v}" for k, v in first.optimiser.items())
    runs = "; ".join(
        f"{name}: " + ", ".join(f"{f.generations} gen / {f.evaluations} eval" for f in reps)
        for name, reps in fits.items()
    )
    started = (
        f" Started from the parameters pinned in {first.start['source']} ({first.start['note']})."
        if first.start
        else ""
    )
    return (
        f"Fitted with the '{first.profile}' profile ({settings}), "
        f"{len(replicates)} seeded replicate(s) per fit; {runs}." + started
    )


def table_4_1(fits: Fits, reported: pd.DataFrame, precision: Mapping[str, str]) -> BuiltTable:
    """Rows: (scorer, set); per model: accuracy, SD over participants, SD over seeds, and
    the gain over the nearest-block baseline, each at the registry's precision."""
    accuracy, sd, seed_sd, gain_spec = accuracy_specs(precision)
    rows, values = [], []
    models = [m for m in MODEL_LABELS if m in fits]
    for part, part_label in SETS.items():
        thesis = {"Scored by": "Thesis (Table 4.1)", "Set": part_label}
        for m in models:
            label = MODEL_LABELS[m]
            thesis |= {
                label: printed_cell(reported, "4.1", f"model/{part}", m),
                f"{label} STD": printed_cell(reported, "4.1", f"model/{part}", f"{m}/sd"),
                f"{label} seed SD": "-",
                f"{label} gain over nearest": "-",
            }
        rows.append(thesis)
        for source, scorer in ROWS.items():
            row = {"Scored by": scorer, "Set": part_label}
            for m in models:
                label = MODEL_LABELS[m]
                acc = over_replicates(fits[m], source, part)
                nearest = over_replicates(fits[m], "nearest_block", part)
                gain = acc["mean"] - nearest["mean"]
                row |= {
                    label: percent(acc["mean"], accuracy),
                    f"{label} STD": sd_cell(acc["sd"], sd),
                    f"{label} seed SD": sd_cell(acc["seed_sd"], seed_sd),
                    f"{label} gain over nearest": (
                        format_number(gain, gain_spec) if source == "model" else "-"
                    ),
                }
                values.append((f"{source}/{part}", m, acc["mean"]))
                if acc["sd"] is not None:
                    values.append((f"{source}/{part}", f"{m}/sd", acc["sd"]))
                if source == "model":
                    values.append((f"gain_over_nearest/{part}", m, gain))
            rows.append(row)
    notes = (
        _fitted_with({m: fits[m] for m in models}),
        "Participants per set: "
        + ", ".join(
            f"{MODEL_LABELS[m]} {fits[m][0].accuracy['model']['train']['n']} train / "
            f"{fits[m][0].accuracy['model']['test']['n']} test"
            for m in models
        )
        + ". Colour and Distance is the policy integrator fed the colour policy's shortlist. "
        "STD: over participants (the thesis's); seed SD: over the replicates' means. Gain: "
        "percentage points over the block nearest the wrist on the same samples. The accuracy "
        "a model can reach is set by the data: on the synthetic cohort, by the simulator's "
        "adherence to the instructed rule (config synthetic.motion.adherence).",
    )
    if "distance" in fits and fits["distance"][0].uninstructed:
        scores = [f.uninstructed for f in fits["distance"]]
        mean = float(np.mean([s["mean"] for s in scores]))
        spread = float(np.mean([s["sd"] for s in scores]))
        printed = printed_cell(reported, "text_4.11", "uninstructed/all", "distance")
        notes += (
            f"Uninstructed condition scored with the Distance model (all {scores[0]['n']} "
            f"participants, no training): {percent(mean, accuracy)} "
            f"(SD {sd_cell(spread, sd)}); "
            f"the thesis reports {printed}.",
        )
        values.append(("uninstructed/all", "distance", mean))
    return BuiltTable(pd.DataFrame(rows), long_values(values), notes)


def _parameter_cell(fits: Sequence[FitResult], name: str, spec: str) -> str:
    if name not in fits[0].parameters:
        return "-"
    values = np.array([f.parameters[name] for f in fits])
    if len(values) == 1:
        return format_number(values[0], spec)
    return f"{format_number(values.mean(), spec)} ({format_number(values.std(ddof=1), spec)})"


def table_4_2(fits: Fits, layers: Fits, precision: Mapping[str, str]) -> BuiltTable:
    """Rows 1-2: the policy models' nine parameters; rows 3-6: the negotiation layers' seven
    (its fields ride on the policies, which keep theirs: no h or s_w of its own). Mean
    (SD over the seeded replicates)."""
    spec = spec_for(precision, "parameter")
    rows = [
        {"Model": label, "Fitted to": "individual experiment"}
        | {p: _parameter_cell(fits[m], p, spec) for p in PARAMETERS}
        for m, label in MODEL_LABELS.items()
        if m in fits
    ]
    rows += [
        {"Model": f"Negotiation layer, {label}", "Fitted to": "dyadic experiment"}
        | {p: _parameter_cell(layers[k], p, spec) for p in PARAMETERS}
        for k, label in LAYER_LABELS.items()
        if k in layers
    ]
    n = len(next(iter(fits.values())))
    notes = (
        "Widths (s_e, s_i, s_w) in field cells, tau in field steps. Cells: mean (SD) over "
        f"{n} seeded replicate(s) of each fit.",
        "The negotiation layer's parameters: its two fields' time scale and slope (tau, beta) "
        "and the coupling kernel of Eq 4.2 between them (c_e, s_e, c_i, s_i; c_gi of either "
        f"sign): {', '.join(NEGOTIATION_PARAMETERS)}. Its own and partner fields ride on the "
        "policy model of rows 1-2, which keeps its fitted parameters (Section 4.11: reused "
        "without further training). The last row is trained on turn-taking (serial) trials "
        "only, as the thesis's Table 4.2 does.",
    )
    return BuiltTable(pd.DataFrame(rows), long_values(), notes)


def _styles(trials: list[dict]) -> str:
    counts = pd.Series([t["style"] for t in trials]).value_counts().sort_index()
    return ", ".join(f"{n} {style}" for style, n in counts.items())


def _gain(fits: Sequence[FitResult]) -> tuple[float, float | None]:
    """The layer's gain (test set with it minus all data without it), mean and seed SD."""
    gains = np.array(
        [f.accuracy["with"]["test"]["mean"] - f.accuracy["without"]["all"]["mean"] for f in fits]
    )
    return float(gains.mean()), (float(gains.std(ddof=1)) if len(gains) > 1 else None)


def table_4_3(layers: Fits, reported: pd.DataFrame, precision: Mapping[str, str]) -> BuiltTable:
    """Rows: with the layer (train, test), without it (all dyads), the nearest-block
    baseline, and the partner field's prediction of the partner's next block with and
    without the layer; a column group per layer. The thesis's body is not in its text."""
    accuracy, sd, seed_sd, gain_spec = accuracy_specs(precision)
    ids = [k for k in LAYER_LABELS if k in layers]
    layout = (
        ("With Negotiation Layer", "Training set", "with", "train"),
        ("With Negotiation Layer", "Test set", "with", "test"),
        ("Without Negotiation Layer", "All data", "without", "all"),
        ("Baseline: block nearest the wrist", "All data", "nearest_block", "all"),
        ("Partner field, with the layer", "Test set", "partner_with", "test"),
        ("Partner field, without it", "All data", "partner_without", "all"),
    )
    rows, values = [], []
    for system, part_label, source, part in layout:
        row = {"System": system, "Set": part_label}
        for k in ids:
            acc = over_replicates(layers[k], source, part)
            label = LAYER_LABELS[k]
            row |= {
                label: percent(acc["mean"], accuracy),
                f"{label} STD": sd_cell(acc["sd"], sd),
                f"{label} seed SD": sd_cell(acc["seed_sd"], seed_sd),
            }
            values.append((f"{source}/{part}", k, acc["mean"]))
        rows.append(row)
    gains = {k: _gain(layers[k]) for k in ids}
    values += [(f"gain/{k}", "points", g) for k, (g, _) in gains.items()]
    printed = printed_cell(reported, "text_4.11", "gain/colour", "points")
    notes = (
        "Gain of the layer (test set with it minus all data without it), percentage points, "
        "mean (SD over seeds): "
        + ", ".join(
            f"{LAYER_LABELS[k]} {format_number(g, gain_spec)} ({sd_cell(s, seed_sd)})"
            for k, (g, s) in gains.items()
        )
        + f". The thesis reports its largest gain, {printed}, for the Colour condition.",
        "Without the layer: the individual models of Table 4.1 (Distance; Colour and Distance "
        "for the colour conditions) applied to each agent, no training on dyadic data; with "
        "it, the same models under the negotiation layer of Table 4.2. Partner field: each "
        "agent's internal simulation of the partner, scored against the partner's next block.",
    )
    trained = {k: layers[k][0].training_trials for k in ids}
    if any(trained.values()):
        notes += (
            "The layer trained on a few trials of the training dyads (Section 4.6), by the "
            "dyad's style measured from the wrists: "
            + "; ".join(f"{LAYER_LABELS[k]} {_styles(t)}" for k, t in trained.items() if t)
            + ". 'Training set' scores every trial of the training dyads.",
        )
    return BuiltTable(pd.DataFrame(rows), long_values(values), notes)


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
    layers: Fits, participants: pd.DataFrame, reported: pd.DataFrame, precision: Mapping[str, str]
) -> BuiltTable:
    """Pearson (point-biserial) correlation of dyad accuracy with each difference (Section
    4.9): each dyad's accuracy with its condition's layer (trained on the mixed styles),
    averaged over the replicates."""
    mixed = [k for k in layers if NEGOTIATION_LAYERS[k].styles == "mixed"]
    accuracy = pd.concat([pd.DataFrame([f.per_dyad for f in layers[k]]).mean() for k in mixed])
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
                "r": formatted(r, precision, "r"),
                "p": formatted(p, precision, "p"),
                "Thesis r": printed_cell(reported, "4.9", measure, "r"),
            }
        )
        values.append((measure, "r", r))
    notes = (
        f"{len(accuracy)} dyads of the {len(mixed)} conditions with a negotiation layer, "
        "all of their trials (train and test).",
    )
    return BuiltTable(pd.DataFrame(rows), long_values(values), notes)


def chapter4_tables(
    fits: Fits,
    layers: Fits,
    participants: pd.DataFrame,
    reported: pd.DataFrame,
    precision: Mapping[str, Mapping[str, str]],
) -> dict[str, BuiltTable]:
    """Every Chapter 4 table by registry id, from the individual fits and the layers;
    `precision` holds each table's printed precision by id (the registry's)."""
    return {
        "table_4_1": table_4_1(fits, reported, precision["table_4_1"]),
        "table_4_2": table_4_2(fits, layers, precision["table_4_2"]),
        "table_4_3": table_4_3(layers, reported, precision["table_4_3"]),
        "table_4_9_correlations": demographics_correlations(
            layers, participants, reported, precision["table_4_9_correlations"]
        ),
    }
