"""Tables 4.1 and 4.2 from the fit results, in the thesis's layout.

Table 4.1 puts the thesis's printed accuracies beside ours and two baselines scored on
the same participants; Table 4.2 lists the fitted field parameters (its body is not in the
thesis text, so there is nothing to set beside them).
"""

from __future__ import annotations

from collections.abc import Mapping

import pandas as pd

from dnf_core.policies import PARAMETERS
from pipeline.tables import BuiltTable

# Table 4.1 as printed: (mean %, SD) per model and set.
THESIS_TABLE_4_1 = {
    "distance": {"train": (89.52, 3.72), "test": (84.69, 4.28)},
    "colour_distance": {"train": (86.7, 2.94), "test": (86.26, 3.08)},
}
MODEL_LABELS = {"distance": "Distance", "colour_distance": "Colour and Distance"}
ROWS = {
    "model": "DNF model",
    "nearest_block": "Baseline: block nearest the wrist",
    "most_frequent_block": "Baseline: most frequent block",
}
SETS = {"train": "Training set", "test": "Test set"}


def table_4_1(fits: Mapping[str, dict]) -> BuiltTable:
    """Rows: (source, set); per model, accuracy mean and SD over participants."""
    rows, values = [], []
    models = [m for m in MODEL_LABELS if m in fits]
    for part, part_label in SETS.items():
        thesis = {"Scored by": "Thesis (Table 4.1)", "Set": part_label}
        for m in models:
            mean, sd = THESIS_TABLE_4_1[m][part]
            thesis |= {MODEL_LABELS[m]: f"{mean:.2f}%", f"{MODEL_LABELS[m]} STD": f"{sd:.2f}"}
        rows.append(thesis)
        for source, label in ROWS.items():
            row = {"Scored by": label, "Set": part_label}
            for m in models:
                acc = fits[m]["accuracy"][source][part]
                sd = "-" if acc["sd"] is None else f"{acc['sd']:.2f}"
                row |= {MODEL_LABELS[m]: f"{acc['mean']:.2f}%", f"{MODEL_LABELS[m]} STD": sd}
                values.append((f"{source}/{part}", m, acc["mean"]))
            rows.append(row)
    first = fits[models[0]]
    notes = (
        f"Fitted with the '{first['profile']}' GA profile (population {first['ga']['population']}, "
        f"at most {first['ga']['max_generations']} generations, stall limit "
        f"{first['ga']['stall_generations']}); generations run: "
        + ", ".join(f"{MODEL_LABELS[m]} {fits[m]['generations']}" for m in models)
        + ".",
        "Participants per set: "
        + ", ".join(
            f"{MODEL_LABELS[m]} {fits[m]['accuracy']['model']['train']['n']} train / "
            f"{fits[m]['accuracy']['model']['test']['n']} test"
            for m in models
        )
        + ". Colour and Distance is the policy integrator fed the colour policy's shortlist.",
    )
    return BuiltTable(
        pd.DataFrame(rows), pd.DataFrame(values, columns=["row", "column", "value"]), notes
    )


def table_4_2(fits: Mapping[str, dict]) -> BuiltTable:
    """One row per model: the nine fitted parameters (widths in field cells, tau in steps)."""
    rows = [
        {"Model": MODEL_LABELS[m], **{p: f"{fits[m]['parameters'][p]:.3f}" for p in PARAMETERS}}
        for m in MODEL_LABELS
        if m in fits
    ]
    return BuiltTable(pd.DataFrame(rows), pd.DataFrame(columns=["row", "column", "value"]))
