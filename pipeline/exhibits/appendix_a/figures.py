"""Appendix A's boxplots (Figs A.1-A.6), MATLAB style."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from pipeline.constants import CONDITION_LABELS, MEASURE_LABELS  # noqa: E402
from pipeline.exhibits.style import MATLAB_COLOURS, UNITS  # noqa: E402
from pipeline.measures.hrc import paired_values  # noqa: E402


def boxplots(measures: pd.DataFrame, experiment: str, items: list[str]) -> plt.Figure:
    """One MATLAB-style boxplot panel per measure, conditions side by side (Figs A.1-A.6)."""
    fig, axes = plt.subplots(1, len(items), figsize=(3.3 * len(items), 3.8), squeeze=False)
    labels = CONDITION_LABELS[experiment]
    for k, (ax, measure) in enumerate(zip(axes[0], items, strict=True)):
        wide = paired_values(measures, experiment, measure)
        ax.boxplot(
            [wide[c].to_numpy() for c in labels],
            tick_labels=[labels[c] for c in labels],
            widths=0.5,
            whis=1.5,
            boxprops={"color": MATLAB_COLOURS[0]},
            medianprops={"color": "red"},
            whiskerprops={"color": "black", "linestyle": "--"},
            capprops={"color": "black"},
            flierprops={"marker": "+", "markeredgecolor": "red", "markersize": 6},
        )
        ax.set_title(f"{chr(97 + k)}. {MEASURE_LABELS[measure]}", fontsize=10)
        ax.set_ylabel(UNITS.get(measure, "mean score (1-5)"))
        ax.tick_params(axis="x", labelsize=8)
    return fig
