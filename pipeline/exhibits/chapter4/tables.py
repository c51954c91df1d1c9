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
MODEL_LABELS = {
    "distance": "Distance",
    "colour": "Colour",
    "colour_distance": "Colour and Distance",
}
LAYER_LABELS = {
    "distance": "Distance",
    "colour": "Colour",
    "colour_distance": "Colour and Distance",
    "colour_distance_serial": "Colour and Distance, serial trials",
}
ROWS = {
    "model": "DNF model",
    "nearest_block": "Baseline: nearest of the model's blocks",
    "most_frequent_block": "Baseline: most frequent block",
}
SETS = {"train": "Training set", "test": "Test set"}


def printed_cell(reported: pd.DataFrame, table: str, row: str, column: str) -> str:
    """A number as the thesis prints it ("-" when the reported numbers lack it)."""
    hit = reported[
        (reported["table"] == table) & (reported["row"] == row) & (reported["column"] == column)
    ]
    return hit["printed"].iloc[0] if len(hit) else "-"


def over_replicates(
    fits: Sequence[FitResult], source: str, part: str, kind: str | None = None
) -> dict:
    """Mean accuracy over the replicates, the participants' SD (mean over replicates) and
    the SD of the replicates' means; `kind` "block" or "no_block" takes the accuracy on
    those samples only (`pipeline.chapter4.fit.accuracy_summary`)."""
    cells = [f.accuracy[source][part] for f in fits]
    if kind is not None:
        cells = [c[kind] for c in cells]
    means = np.array([c["mean"] for c in cells if c["mean"] is not None])
    sds = [c["sd"] for c in cells if c["sd"] is not None]
    return {
        "mean": float(means.mean()) if means.size else float("nan"),
        "sd": float(np.mean(sds)) if sds else None,
        "seed_sd": float(means.std(ddof=1)) if len(means) > 1 else None,
        "n": cells[0]["n"],
    }


def regime_cell(fits: Sequence[FitResult], source: str, part: str, spec: str) -> str:
    """The field's regime, mean over replicates: % of samples with no block, one and
    several above threshold, as "none / one / several"."""
    shares = [f.accuracy[source][part]["regime"] for f in fits]
    return " / ".join(
        format_number(100 * float(np.mean([s[k] for s in shares])), spec)
        for k in ("none", "one", "several")
    )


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


KINDS = {None: "all", "block": "block next", "no_block": "no block next"}


def _accuracy_cells(acc: dict, label: str, specs, gain: float | None) -> dict:
    accuracy, sd, seed_sd, gain_spec = specs
    return {
        label: percent(acc["mean"], accuracy),
        f"{label} STD": sd_cell(acc["sd"], sd),
        f"{label} seed SD": sd_cell(acc["seed_sd"], seed_sd),
        f"{label} gain over nearest": "-" if gain is None else format_number(gain, gain_spec),
    }


def _regime_row(fits: Fits, models, source, part, scorer, part_label, specs) -> dict:
    row = {"Scored by": scorer, "Set": part_label, "Samples": "blocks above threshold, %"}
    for m in models:
        label = MODEL_LABELS[m]
        row |= {
            label: regime_cell(fits[m], source, part, specs[0]),
            f"{label} STD": "-",
            f"{label} seed SD": "-",
            f"{label} gain over nearest": "-",
        }
    return row


def table_4_1(fits: Fits, reported: pd.DataFrame, precision: Mapping[str, str]) -> BuiltTable:
    """Rows: (scorer, set, samples); per model: accuracy, SD over participants, SD over
    seeds, and the gain over the nearest-block baseline, each at the registry's precision.
    Each scorer is scored on all samples, those whose label is a block and those whose
    label is "no block"; the model's field regime (0 / 1 / 2+ blocks above threshold) has a
    row of its own."""
    specs = accuracy_specs(precision)
    rows, values = [], []
    models = [m for m in MODEL_LABELS if m in fits]
    for part, part_label in SETS.items():
        thesis = {"Scored by": "Thesis (Table 4.1)", "Set": part_label, "Samples": "all"}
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
            for kind, samples in KINDS.items():
                if source == "most_frequent_block" and kind is not None:
                    continue
                row = {"Scored by": scorer, "Set": part_label, "Samples": samples}
                for m in models:
                    acc = over_replicates(fits[m], source, part, kind)
                    nearest = over_replicates(fits[m], "nearest_block", part, kind)
                    gain = acc["mean"] - nearest["mean"] if source == "model" else None
                    row |= _accuracy_cells(acc, MODEL_LABELS[m], specs, gain)
                    key = f"{source}/{part}" if kind is None else f"{source}/{part}/{kind}"
                    values.append((key, m, acc["mean"]))
                    if acc["sd"] is not None and kind is None:
                        values.append((key, f"{m}/sd", acc["sd"]))
                    if gain is not None:
                        gain_key = (
                            "gain_over_nearest/" + part + ("" if kind is None else "/" + kind)
                        )
                        values.append((gain_key, m, gain))
                rows.append(row)
            if source == "model":
                rows.append(_regime_row(fits, models, source, part, "DNF field", part_label, specs))
    fitted = {m: fits[m] for m in models if fits[m][0].profile != "fixed"}
    notes = (
        _fitted_with(fitted)
        + (
            " Colour: the Colour policy alone (fixed parameters, Section 4.5.2), right when the "
            "block grasped next has the colour it selects (and, after the last grasp, when it "
            "selects none); it has no seeds."
            if "colour" in fits
            else ""
        ),
        "Participants per set: "
        + ", ".join(
            f"{MODEL_LABELS[m]} {fits[m][0].accuracy['model']['train']['n']} train / "
            f"{fits[m][0].accuracy['model']['test']['n']} test"
            for m in models
        )
        + ". Colour and Distance is the policy integrator fed the colour policy's shortlist. "
        "STD: over participants (the thesis's); seed SD: over the replicates' means. Gain: "
        "percentage points over the baseline on the same samples. Baseline: the block nearest "
        "the wrist among those the model is fed (every block on the table for Distance, the "
        "colour shortlist for Colour and Distance; Table 4.5's is among every block). The accuracy "
        "a model can reach is set by the data: on the synthetic cohort, by the simulator's "
        "adherence to the instructed rule (config synthetic.motion.adherence).",
        "Samples: 'block next' are the samples whose label is the block the participant "
        "grasps next, 'no block next' those after the last grasp of a trial. The predicted "
        "block is the one block above threshold (Section 4.8's peak on the approached block); "
        "none above threshold predicts no block, and several is undecided, never right. "
        "'DNF field' gives the share of samples at which the field holds no block, one and "
        "several above threshold: a selective field holds one or none.",
    )
    if "distance" in fits and fits["distance"][0].uninstructed:
        scores = [f.uninstructed for f in fits["distance"]]
        mean = float(np.mean([s["mean"] for s in scores]))
        spread = float(np.mean([s["sd"] for s in scores]))
        printed = printed_cell(reported, "text_4.11", "uninstructed/all", "distance")
        notes += (
            f"Uninstructed condition scored with the Distance model (all {scores[0]['n']} "
            f"participants, no training): {percent(mean, specs[0])} "
            f"(SD {sd_cell(spread, specs[1])}); "
            f"the thesis reports {printed}.",
        )
        values.append(("uninstructed/all", "distance", mean))
    return BuiltTable(pd.DataFrame(rows), long_values(values), notes)


def _on_bound(fits: Sequence[FitResult], name: str) -> bool:
    """Whether some replicate's fitted value sits on (within 0.1% of the range of) a bound
    of the box it was fitted in."""
    for f in fits:
        if f.bounds is None or name not in f.bounds:
            continue
        low, high = f.bounds[name]
        margin = 1e-3 * (high - low)
        if min(f.parameters[name] - low, high - f.parameters[name]) <= margin:
            return True
    return False


def _parameter_cell(fits: Sequence[FitResult], name: str, spec: str) -> str:
    if name not in fits[0].parameters:
        return "-"
    values = np.array([f.parameters[name] for f in fits])
    mark = " (b)" if _on_bound(fits, name) else ""
    if len(values) == 1:
        return format_number(values[0], spec) + mark
    return (
        f"{format_number(values.mean(), spec)} ({format_number(values.std(ddof=1), spec)})" + mark
    )


def _box(fits: Sequence[FitResult]) -> str:
    bounds = fits[0].bounds or {}
    return "; ".join(f"{k} [{lo:g}, {hi:g}]" for k, (lo, hi) in bounds.items())


def table_4_2(fits: Fits, layers: Fits, precision: Mapping[str, str]) -> BuiltTable:
    """Rows 1-2: the policy models' nine parameters; rows 3-6: the negotiation layers' nine
    (their fields' tau, h, beta, s_w and their coupling kernel's c_e, s_e, c_i, s_i, c_gi).
    Mean (SD over the seeded replicates); (b): a value on a bound of its search box."""
    spec = spec_for(precision, "parameter")
    rows = [
        {"Model": label, "Fitted to": "individual experiment"}
        | {p: _parameter_cell(fits[m], p, spec) for p in PARAMETERS}
        for m, label in MODEL_LABELS.items()
        if m in fits and fits[m][0].profile != "fixed"  # the Colour field is not fitted
    ]
    rows += [
        {"Model": f"Negotiation layer, {label}", "Fitted to": "dyadic experiment"}
        | {p: _parameter_cell(layers[k], p, spec) for p in NEGOTIATION_PARAMETERS}
        for k, label in LAYER_LABELS.items()
        if k in layers
    ]
    n = len(next(iter(fits.values())))
    notes = (
        "Widths (s_e, s_i, s_w) in field cells, tau in field steps. Cells: mean (SD) over "
        f"{n} seeded replicate(s) of each fit; (b): a replicate's value lies on a bound of "
        "its search box (config chapter4.bounds, each bound's reason given there).",
        "Search boxes: policy models "
        + _box(next(iter(fits.values())))
        + (("; layers " + _box(next(iter(layers.values())))) if layers else "")
        + ".",
        "The negotiation layer's nine parameters per field (Section 4.6): its two fields' "
        "tau, h, beta and wrist width s_w, and the coupling kernel W of Eq 4.2 between them "
        "(c_e, s_e, c_i, s_i; c_gi of either sign: the kernel 'can either inhibit or "
        "excite'). Each field keeps the lateral kernel of its policy model (rows 1-2), which "
        "keeps it selective. The last row is trained on turn-taking (serial) trials only, as "
        "the thesis's Table 4.2 does.",
    )
    return BuiltTable(pd.DataFrame(rows), long_values(), notes)


def _styles(trials: list[dict]) -> str:
    counts = pd.Series([t["style"] for t in trials]).value_counts().sort_index()
    return ", ".join(f"{n} {style}" for style, n in counts.items())


def _gain(fits: Sequence[FitResult], part: str = "test", kind: str | None = None):
    """The layer's gain, mean and seed SD: with it on `part` minus without it on the same
    samples, or (part "thesis") the thesis's, test set with it minus all data without it."""

    def acc(f, source, p):
        cell = f.accuracy[source][p]
        return (cell if kind is None else cell[kind])["mean"]

    gains = np.array(
        [
            acc(f, "with", "test") - acc(f, "without", "all")
            if part == "thesis"
            else acc(f, "with", part) - acc(f, "without", part)
            for f in fits
        ]
    )
    return float(gains.mean()), (float(gains.std(ddof=1)) if len(gains) > 1 else None)


CONFLICT_ROWS = (
    ("Predicted conflicts per trial, with the layer", "with", "per_trial"),
    ("Predicted conflicts per trial, its fields without the coupling", "uncoupled", "per_trial"),
    ("Predicted conflicts per trial, without the layer", "without", "per_trial"),
    ("Conflicts per trial in the logs", "with", "logged_per_trial"),
)


def _conflict_cell(fits: Sequence[FitResult], source: str, part: str, key: str, spec: str):
    values = np.array([f.conflicts[source][part][key] for f in fits])
    seed = format_number(values.std(ddof=1), spec) if len(values) > 1 else "-"
    return format_number(values.mean(), spec), seed


def table_4_3(layers: Fits, reported: pd.DataFrame, precision: Mapping[str, str]) -> BuiltTable:
    """Rows: with the layer (train, test), its fields with the coupling off and without the
    layer (the individual models) on the test set and on all data, the nearest-block
    baseline; each on all samples, those whose label is a block and those whose label is no
    block; the with-layer field's regime; the conflicts each predicts per trial beside the
    logs' own. A column group per layer. The thesis's body is not in its text."""
    specs = accuracy_specs(precision)
    accuracy, sd, seed_sd, gain_spec = specs
    count_spec = spec_for(precision, "conflicts")
    ids = [k for k in LAYER_LABELS if k in layers]
    layout = (
        ("With Negotiation Layer", "Training set", "with", "train"),
        ("With Negotiation Layer", "Test set", "with", "test"),
        ("Its fields, coupling off", "Test set", "uncoupled", "test"),
        ("Without Negotiation Layer", "Test set", "without", "test"),
        ("Without Negotiation Layer", "All data", "without", "all"),
        ("Baseline: nearest of the model's blocks", "Test set", "nearest_block", "test"),
    )
    rows, values = [], []
    for system, part_label, source, part in layout:
        for kind, samples in KINDS.items():
            if part == "train" and kind is not None:
                continue
            row = {"System": system, "Set": part_label, "Samples": samples}
            for k in ids:
                acc = over_replicates(layers[k], source, part, kind)
                label = LAYER_LABELS[k]
                row |= {
                    label: percent(acc["mean"], accuracy),
                    f"{label} STD": sd_cell(acc["sd"], sd),
                    f"{label} seed SD": sd_cell(acc["seed_sd"], seed_sd),
                }
                key = f"{source}/{part}" if kind is None else f"{source}/{part}/{kind}"
                values.append((key, k, acc["mean"]))
            rows.append(row)
        if source == "with" and part == "test":
            row = {"System": "Own field, with the layer", "Set": part_label,
                   "Samples": "blocks above threshold, %"}  # fmt: skip
            for k in ids:
                label = LAYER_LABELS[k]
                row |= {label: regime_cell(layers[k], "with", "test", accuracy),
                        f"{label} STD": "-", f"{label} seed SD": "-"}  # fmt: skip
            rows.append(row)
    for system, source, key in CONFLICT_ROWS:
        row = {"System": system, "Set": "Test set", "Samples": "trials"}
        for k in ids:
            label = LAYER_LABELS[k]
            mean, seed = _conflict_cell(layers[k], source, "test", key, count_spec)
            row |= {label: mean, f"{label} STD": "-", f"{label} seed SD": seed}
            values.append((f"conflicts/{source}/{key}", k, float(mean)))
        rows.append(row)
    gains = {k: _gain(layers[k], "thesis") for k in ids}
    values += [(f"gain/{k}", "points", g) for k, (g, _) in gains.items()]
    by_kind = {
        kind: {k: _gain(layers[k], "test", kind) for k in ids} for kind in ("block", "no_block")
    }
    printed = printed_cell(reported, "text_4.11", "gain/colour", "points")

    def listed(table):
        return ", ".join(
            f"{LAYER_LABELS[k]} {format_number(g, gain_spec)} ({sd_cell(s, seed_sd)})"
            for k, (g, s) in table.items()
        )

    notes = (
        "Gain of the layer as the thesis computes it (test set with it minus all data "
        f"without it), percentage points, mean (SD over seeds): {listed(gains)}. The thesis "
        f"reports its largest gain, {printed}, for the Colour condition. On the test set, "
        f"with minus without on the same samples: block next {listed(by_kind['block'])}; "
        f"no block next {listed(by_kind['no_block'])}.",
        "Without the layer: the individual models of Table 4.1 (Distance; Colour and Distance "
        "for the colour conditions) applied to each agent, no training on dyadic data; with "
        "it, each agent's own field under the negotiation layer of Table 4.2; its fields with "
        "the coupling off: the layer's tau, h, beta and s_w without the kernel between the "
        "fields, so the difference to the layer is what the coupling does.",
        "A predicted conflict: a run of samples at which an agent's own field and its "
        "simulation of the partner (the partner's own field: the same model) predict the same "
        "block; per trial, counted once. The logs' conflicts: both wrists heading for the same "
        "block (within 25 degrees, faster than 0.1 m/s, not carrying) for at least 0.05 s "
        "(pipeline/measures/dyads.py).",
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
    """Every Chapter 4 table by builder name, from the individual fits and the layers;
    `precision` holds each table's printed precision by builder (the registry's)."""
    return {
        "policy_accuracy": table_4_1(fits, reported, precision["policy_accuracy"]),
        "parameters": table_4_2(fits, layers, precision["parameters"]),
        "layer_accuracy": table_4_3(layers, reported, precision["layer_accuracy"]),
        "demographic_correlations": demographics_correlations(
            layers, participants, reported, precision["demographic_correlations"]
        ),
    }
