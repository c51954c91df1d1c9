"""The parameter-recovery table and figure (`pipeline.chapter4.recovery`'s records).

A parameter is "pinned down" when moving it alone by up to a quarter of its box from its
true value raises the training error by at least PROFILE_DEPTH (a deep profile, the
generating model's error the floor) and the fits recover it within
RECOVERY_ERROR of its box on average; "trades off" when its profile is deep but the
recovered values still miss (other parameters compensate: the error surface has a ridge);
"not pinned" when its profile is flat (the data say little about it).
"""

from __future__ import annotations

from collections.abc import Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from dnf_core.policies import PARAMETERS  # noqa: E402
from pipeline.chapter4.fit import BOUNDS  # noqa: E402
from pipeline.exhibits.table import BuiltTable, long_values  # noqa: E402

PROFILE_DEPTH = 0.02  # rise of the training error (2 accuracy points) along the box
RECOVERY_ERROR = 0.15  # mean |recovered - true| as a share of the box


def _relative_error(records: Sequence[dict], name: str) -> float:
    low, high = BOUNDS[name]
    return float(
        np.mean([abs(r["recovered"][name] - r["true"][name]) / (high - low) for r in records])
    )


def _depth(records: Sequence[dict], name: str) -> float:
    """The smallest, over the sets, rise of the error along the parameter's profile above
    its value at the truth (the profile's first point)."""
    return float(
        min(max(r["profiles"][name]["error"]) - r["profiles"][name]["error"][0] for r in records)
    )


def verdict(records: Sequence[dict], name: str) -> str:
    if _depth(records, name) < PROFILE_DEPTH:
        return "not pinned"
    return "pinned down" if _relative_error(records, name) <= RECOVERY_ERROR else "trades off"


def recovery_table(records: Sequence[dict]) -> BuiltTable:
    """Rows: the nine parameters, then the test accuracies; columns: per set true and
    recovered, the mean recovery error, the profile depth and the verdict."""
    rows, values = [], []
    for name in PARAMETERS:
        row = {"Parameter": name}
        for r in records:
            row[f"Set {r['set']}: true"] = f"{r['true'][name]:.3f}"
            row[f"Set {r['set']}: recovered"] = f"{r['recovered'][name]:.3f}"
        error, depth = _relative_error(records, name), _depth(records, name)
        row |= {
            "Mean error (% of box)": f"{100 * error:.1f}",
            "Profile depth (points)": f"{100 * depth:.1f}",
            "Verdict": verdict(records, name),
        }
        values += [(name, "relative_error", error), (name, "profile_depth", depth)]
        rows.append(row)
    for label, key in (
        ("Test accuracy (%): generating model, fitted model", ("generating", "fitted")),
        ("Test accuracy (%): block nearest the wrist", ("nearest_block", None)),
    ):
        row = {"Parameter": label}
        for r in records:
            first, second = key
            row[f"Set {r['set']}: true"] = f"{r['accuracy'][first]['test']['mean']:.2f}"
            row[f"Set {r['set']}: recovered"] = (
                f"{r['accuracy'][second]['test']['mean']:.2f}" if second else "-"
            )
        row |= {"Mean error (% of box)": "-", "Profile depth (points)": "-", "Verdict": "-"}
        rows.append(row)
    for r in records:
        values += [
            (f"set{r['set']}", "generating_test", r["accuracy"]["generating"]["test"]["mean"]),
            (f"set{r['set']}", "fitted_test", r["accuracy"]["fitted"]["test"]["mean"]),
        ]
    first = records[0]
    notes = (
        f"{len(records)} generating sets; each: {first['participants']['train']} training and "
        f"{first['participants']['test']} test participants of the Distance condition who decide "
        f"with the set's field; fitted from the search box with {first['evaluations']} "
        "evaluations. 'true' accuracy: the generating model replayed on its own trials (the "
        "ceiling); 'recovered': the fitted model.",
        "Profile depth: the smallest, over the sets, rise of the training error when the "
        "parameter alone moves up to a quarter of its box from its true value, the others at "
        "their true values. Verdicts: "
        f"pinned down (depth >= {100 * PROFILE_DEPTH:g} points and mean error <= "
        f"{100 * RECOVERY_ERROR:g}% of the box), trades off (deep profile, recovered values "
        "off: other parameters compensate), not pinned (flat profile).",
    )
    return BuiltTable(pd.DataFrame(rows), long_values(values), notes)


def recovery_figure(records: Sequence[dict]) -> plt.Figure:
    """Recovered against true, each parameter scaled to its box, one point per set; and
    each set's test accuracy, generating beside fitted model."""
    fig, axes = plt.subplots(2, 5, figsize=(13, 5.8), layout="constrained")
    for ax, name in zip(axes.flat, PARAMETERS, strict=False):
        low, high = BOUNDS[name]
        true = [(r["true"][name] - low) / (high - low) for r in records]
        found = [(r["recovered"][name] - low) / (high - low) for r in records]
        ax.plot([0, 1], [0, 1], color="0.6", lw=0.8)
        ax.scatter(true, found, color="#0072BD", zorder=3)
        for r, x, y in zip(records, true, found, strict=True):
            ax.annotate(
                str(r["set"]), (x, y), textcoords="offset points", xytext=(4, 3), fontsize=7
            )
        ax.set(xlim=(0, 1), ylim=(0, 1), title=f"{name}: {verdict(records, name)}")
        ax.set_xlabel("true (share of box)", fontsize=8)
        ax.set_ylabel("recovered", fontsize=8)
    ax = axes.flat[-1]
    sets = np.arange(len(records))
    for offset, key, colour, label in (
        (-0.2, "generating", "0.55", "generating model (ceiling)"),
        (0.2, "fitted", "#D95319", "fitted model"),
    ):
        ax.bar(
            sets + offset,
            [r["accuracy"][key]["test"]["mean"] for r in records],
            0.4,
            color=colour,
            label=label,
        )
    ax.set_xticks(sets, [f"set {r['set']}" for r in records])
    ax.set(ylim=(0, 100), ylabel="test accuracy (%)", title="accuracy")
    ax.legend(fontsize=7, loc="lower right")
    return fig
