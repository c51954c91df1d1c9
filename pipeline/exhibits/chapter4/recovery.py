"""The parameter-recovery tables and figure (`pipeline.chapter4.recovery`'s records).

Convergence before identifiability: a fit whose training error ends above the generating
set's own error (by more than CONVERGED_TOLERANCE) has not found the optimum, and what it
recovered says nothing about the data. Only converged sets are read for a parameter:
"pinned down" when moving it alone by up to a quarter of its box from its true value raises
the training error by at least PROFILE_DEPTH (a deep profile) and
the converged fits recover it within RECOVERY_ERROR of its box on average; "trades off"
when its profile is deep but the recovered values still miss (other parameters compensate:
the error surface has a ridge); "not pinned" when its profile is flat (the data say little
about it); "cannot tell" when no set converged. A profile's depth is the median over the
converged sets, so that one flat set does not decide for all.
"""

from __future__ import annotations

from collections.abc import Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from dnf_core.policies import PARAMETERS  # noqa: E402
from pipeline.exhibits.table import BuiltTable, long_values  # noqa: E402

CONVERGED_TOLERANCE = 0.002  # training error above the generating set's own: one sample in 500
PROFILE_DEPTH = 0.02  # rise of the training error (2 accuracy points) along the box
RECOVERY_ERROR = 0.15  # mean |recovered - true| as a share of the box


def converged(record: dict) -> bool:
    """Whether the fit reached a training error at or below the generating set's own."""
    errors = record["train_error"]
    return errors["recovered"] <= errors["true"] + CONVERGED_TOLERANCE


def _span(record: dict, name: str) -> float:
    low, high = record["bounds"][name]
    return high - low


def _relative_error(records: Sequence[dict], name: str) -> float:
    return float(
        np.mean([abs(r["recovered"][name] - r["true"][name]) / _span(r, name) for r in records])
    )


def _depth(records: Sequence[dict], name: str) -> float:
    """The median, over the sets, rise of the error along the parameter's profile above its
    value at the truth (the profile's first point)."""
    return float(
        np.median(
            [max(r["profiles"][name]["error"]) - r["profiles"][name]["error"][0] for r in records]
        )
    )


def verdict(records: Sequence[dict], name: str) -> str:
    """The parameter's verdict from the converged sets only."""
    usable = [r for r in records if converged(r)]
    if not usable:
        return "cannot tell"
    if _depth(usable, name) < PROFILE_DEPTH:
        return "not pinned"
    return "pinned down" if _relative_error(usable, name) <= RECOVERY_ERROR else "trades off"


def recovery_table(records: Sequence[dict]) -> BuiltTable:
    """Rows: the generating sets; columns: the training error of the generating and of the
    fitted parameters, whether the fit converged, the test accuracy of both models beside
    the nearest-block baseline, the field's regime and the draws it took."""
    rows, values = [], []
    for r in records:
        acc = r["accuracy"]
        rows.append(
            {
                "Set": r["set"],
                "Training error: generating": f"{r['train_error']['true']:.4f}",
                "Training error: fitted": f"{r['train_error']['recovered']:.4f}",
                "Converged": "yes" if converged(r) else "no",
                "Test accuracy (%): generating": f"{acc['generating']['test']['mean']:.2f}",
                "Test accuracy (%): fitted": f"{acc['fitted']['test']['mean']:.2f}",
                "Test accuracy (%): nearest block": f"{acc['nearest_block']['test']['mean']:.2f}",
                "Blocks above threshold (%): 0 / 1 / 2+": " / ".join(
                    f"{100 * r['regime'][k]:.1f}" for k in ("none", "one", "several")
                ),
                "Draws": r["draws"],
            }
        )
        values += [
            (f"set{r['set']}", "generating_test", acc["generating"]["test"]["mean"]),
            (f"set{r['set']}", "fitted_test", acc["fitted"]["test"]["mean"]),
            (f"set{r['set']}", "converged", float(converged(r))),
        ]
    first = records[0]
    n_converged = sum(converged(r) for r in records)
    notes = (
        f"{len(records)} generating sets, {n_converged} converged; each: "
        f"{first['participants']['train']} training and {first['participants']['test']} test "
        "participants of the Distance condition who decide with the set's field; fitted from "
        f"the search box with {first['evaluations']} evaluations. 'generating': the set's own "
        "field replayed on its trials (the ceiling); 'fitted': the fitted model.",
        "Converged: the fit's training error is at most the generating set's own plus "
        f"{CONVERGED_TOLERANCE:g}; a fit above it has not found the optimum. A generating set "
        "is drawn again until its field holds several blocks above threshold at no more than "
        "5% of its cohort's samples and one at least at 50% (selective, as the fitted models, "
        "and decisive: a field that mostly holds none leaves its people to the nearest-block "
        "fallback).",
    )
    return BuiltTable(pd.DataFrame(rows), long_values(values), notes)


def parameter_table(records: Sequence[dict]) -> BuiltTable:
    """Rows: the nine parameters; columns: the mean recovery error and the profile depth
    over the converged sets, and the verdict."""
    usable = [r for r in records if converged(r)]
    rows, values = [], []
    for name in PARAMETERS:
        error = _relative_error(usable, name) if usable else float("nan")
        depth = _depth(usable, name) if usable else float("nan")
        rows.append(
            {
                "Parameter": name,
                "Mean error (% of box)": "-" if not usable else f"{100 * error:.1f}",
                "Profile depth (points)": "-" if not usable else f"{100 * depth:.1f}",
                "Verdict": verdict(records, name),
            }
        )
        values += [(name, "relative_error", error), (name, "profile_depth", depth)]
    notes = (
        f"Read from the {len(usable)} of {len(records)} generating sets whose fit converged "
        "(table_recovery). Profile depth: the median, over those sets, rise of the training "
        "error when the parameter alone moves up to a quarter of its box from its true value, "
        "the others at their true values. Verdicts: "
        f"pinned down (depth >= {100 * PROFILE_DEPTH:g} points and mean error <= "
        f"{100 * RECOVERY_ERROR:g}% of the box), trades off (deep profile, recovered values "
        "off: other parameters compensate), not pinned (flat profile), cannot tell (no "
        "converged fit).",
    )
    return BuiltTable(pd.DataFrame(rows), long_values(values), notes)


def recovery_figure(records: Sequence[dict]) -> plt.Figure:
    """Recovered against true, each parameter scaled to its box, one point per set; and
    each set's test accuracy, generating beside fitted model."""
    fig, axes = plt.subplots(2, 5, figsize=(13, 5.8), layout="constrained")
    done = np.array([converged(r) for r in records])
    for ax, name in zip(axes.flat, PARAMETERS, strict=False):
        low = np.array([r["bounds"][name][0] for r in records])
        span = np.array([_span(r, name) for r in records])
        true = (np.array([r["true"][name] for r in records]) - low) / span
        found = (np.array([r["recovered"][name] for r in records]) - low) / span
        ax.plot([0, 1], [0, 1], color="0.6", lw=0.8)
        ax.scatter(true[done], found[done], color="#0072BD", zorder=3, label="converged")
        ax.scatter(true[~done], found[~done], facecolor="none", edgecolor="#0072BD", zorder=3,
                   label="not converged")  # fmt: skip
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
    nearest = [r["accuracy"]["nearest_block"]["test"]["mean"] for r in records]
    ax.plot(sets, nearest, "_", color="black", ms=14, mew=2, label="nearest block")
    ax.set_xticks(sets, [str(r["set"]) for r in records], fontsize=8)
    # the legend inside the axes, above the bars: one outside them made constrained layout's
    # positions differ in the last printed digit between runs (seen in check-reproducible)
    ax.set(ylim=(0, 125), xlabel="generating set", ylabel="test accuracy (%)", title="accuracy")
    ax.set_yticks([0, 20, 40, 60, 80, 100])
    ax.legend(fontsize=6, loc="upper center", ncol=2, frameon=False)
    return fig
