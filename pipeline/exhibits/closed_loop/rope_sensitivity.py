"""How the Bayesian "similar" verdict of model vs wizard (Tables 5.10-5.11) depends on the
ROPE: the Bayesian correlated t-test's probability of a negligible difference as the ROPE
widens, and the width from which "similar" is automatic (P(ROPE) >= 0.95), on two
spreads: the closed-loop sessions' and the HRC input's (by default the synthetic cohort
whose SDs were calibrated to Table 5.7; a real dataset's when given)."""

from __future__ import annotations

from collections.abc import Mapping

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from analysis.bayesian import correlated_ttest, normalise  # noqa: E402
from pipeline.constants import MEASURE_LABELS  # noqa: E402
from pipeline.errors import NoData  # noqa: E402
from pipeline.exhibits.chapter5.bayes import normalisation_of  # noqa: E402
from pipeline.exhibits.closed_loop.tables import OBJECTIVE  # noqa: E402
from pipeline.exhibits.table import BuiltTable, long_values  # noqa: E402
from pipeline.measures.hrc import paired_values  # noqa: E402

SIMILAR = 0.95  # P(ROPE) from which the comparison reads "similar"
COLOURS = ("#0072BD", "#D95319", "#EDB120")


def rope_curves(
    measures: pd.DataFrame, widths: np.ndarray, bayes: Mapping
) -> dict[str, np.ndarray]:
    """P(ROPE) of the model-vs-wizard comparison (Experiment 2) per measure and width, with
    the config's conventions (normalisation, runs); measures without Experiment 2 values
    are left out."""
    out = {}
    for measure in OBJECTIVE:
        try:
            wide = paired_values(measures, "exp2", measure).dropna()
        except NoData:
            continue
        x, y = normalise(
            wide["negotiation"].to_numpy(),
            wide["wizard"].to_numpy(),
            normalisation_of(measure, bayes["normalise"], bayes.get("normalise_measures")),
            (bayes.get("divisor") or {}).get(measure),
        )
        out[measure] = np.array(
            [correlated_ttest(x, y, rope=w, runs=bayes["runs"]).p_rope for w in widths]
        )
    return out


def rope_table(
    curves: Mapping[str, Mapping[str, np.ndarray]], widths: np.ndarray, bayes: Mapping
) -> BuiltTable:
    """Rows: spread x measure. `curves` maps a spread's name to its rope_curves."""
    rows, values = [], []
    for spread, per_measure in curves.items():
        for measure, p in per_measure.items():
            automatic = widths[p >= SIMILAR]
            rope = bayes["rope"][measure]
            rows.append(
                {
                    "Spread": spread,
                    "Measure": MEASURE_LABELS[measure],
                    "ROPE used (config)": f"{rope:g}",
                    "P(negligible) at that ROPE": f"{float(np.interp(rope, widths, p)):.3f}",
                    f"Smallest ROPE with P >= {SIMILAR}": f"{automatic[0]:.3g}"
                    if automatic.size
                    else f"> {widths[-1]:g}",
                }
            )
            values.append(
                (
                    f"{spread}/{measure}",
                    "automatic_width",
                    float(automatic[0]) if automatic.size else np.nan,
                )
            )
    notes = (
        "Bayesian correlated t-test (baycomp) of the wizard minus the model on the "
        "per-participant measures, normalised as the config's bayes section says "
        f"({bayes['normalise']}, exceptions: {bayes.get('normalise_measures') or 'none'}). "
        "From the smallest ROPE in the last column on, 'the difference is negligible' "
        "follows from the spread alone: a ROPE that wide cannot fail to call the two similar.",
        "Spreads: 'sessions' are the closed-loop simulation's; 'HRC input' is the data the "
        "thesis tables are built from (the synthetic cohort by default, calibrated to Table "
        "5.7's means and SDs, so its widths are those of a study with the thesis's spread).",
    )
    return BuiltTable(pd.DataFrame(rows), long_values(values), notes)


def rope_figure(
    curves: Mapping[str, Mapping[str, np.ndarray]], widths: np.ndarray, bayes: Mapping
) -> plt.Figure:
    """One panel per spread: P(negligible) against the ROPE, the configured ROPE dotted."""
    fig, axes = plt.subplots(
        1, len(curves), figsize=(4.2 * len(curves), 4.0), sharey=True, squeeze=False
    )
    for ax, (spread, per_measure) in zip(axes[0], curves.items(), strict=True):
        for (measure, p), colour in zip(per_measure.items(), COLOURS, strict=False):
            ax.plot(widths, p, color=colour, lw=1.8, label=MEASURE_LABELS[measure])
            rope = bayes["rope"][measure]
            ax.plot([rope], [np.interp(rope, widths, p)], "o", color=colour)
        ax.axhline(SIMILAR, color="0.5", lw=0.8, ls="--")
        ax.set(title=spread, xlabel="ROPE half-width (normalised units)", ylim=(0, 1.02))
    axes[0][0].set_ylabel("P(difference is negligible)")
    axes[0][0].legend(frameon=True, fontsize=8)
    return fig
