"""Chapter 6's figures: measures per condition (Figs 6.3, 6.7-6.9) and per trial position
(Figs 6.4-6.6, 6.10-6.12), as MATLAB-style grouped bars with +-1 SEM.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

from pipeline.constants import CONDITION_LABELS, MEASURE_LABELS  # noqa: E402
from pipeline.exhibits.style import MATLAB_COLOURS, UNITS  # noqa: E402
from pipeline.measures.hrc import paired_values  # noqa: E402


def _bars(ax: plt.Axes, groups: list[str], series: dict[str, list[np.ndarray]], ylabel: str):
    """Grouped bars (one colour per series) with +-1 SEM error bars, MATLAB colours."""
    colours = (*MATLAB_COLOURS, "#EDB120", "#7E2F8E", "#77AC30", "#4DBEEE")
    positions = np.arange(len(groups))
    width = 0.8 / len(series)
    for k, (label, samples) in enumerate(series.items()):
        means = [s.mean() for s in samples]
        sems = [s.std(ddof=1) / np.sqrt(s.size) for s in samples]
        ax.bar(
            positions + (k - (len(series) - 1) / 2) * width,
            means,
            width,
            yerr=sems,
            capsize=3,
            color=colours[k % len(colours)],
            edgecolor="black",
            linewidth=0.6,
            label=label,
            error_kw={"elinewidth": 1.0},
        )
    ax.set_xticks(positions, groups)
    ax.set_ylabel(ylabel)
    ax.grid(axis="y", color="0.9")
    ax.set_axisbelow(True)


def condition_bars(measures: pd.DataFrame, experiment: str, items: list[str]) -> plt.Figure:
    """Figs 6.3, 6.7-6.9: per-participant means per condition, error bars +-1 SEM."""
    fig, ax = plt.subplots(figsize=(max(4.5, 1.8 * len(items) + 2), 4.2))
    labels = CONDITION_LABELS[experiment]
    wide = {m: paired_values(measures, experiment, m) for m in items}
    series = {labels[c]: [wide[m][c].to_numpy() for m in items] for c in labels}
    _bars(
        ax,
        [MEASURE_LABELS[m].replace(" (", "\n(") for m in items],
        series,
        UNITS.get(items[0], "score") if len(items) == 1 else "mean score",
    )
    ax.legend(loc="upper right", frameon=True)
    return fig


def position_bars(
    trials: pd.DataFrame, experiment: str, items: list[str], condition: str | None = None
) -> plt.Figure:
    """Figs 6.4, 6.10-6.12 (all trials by position) and 6.5-6.6 (one condition's trials
    in their order): means per position, error bars +-1 SEM."""
    fig, ax = plt.subplots(figsize=(max(5.0, 1.8 * len(items) + 2.5), 4.2))
    if condition:
        trials = trials[trials["condition"] == condition]
        trials = trials.assign(trial=trials.groupby("participant")["trial"].rank().astype(int))
    positions = sorted(trials["trial"].unique())
    name = "Trial" if condition is None else f"{CONDITION_LABELS[experiment][condition]} trial"
    series = {
        f"{name} {p}": [trials.loc[trials["trial"] == p, m].to_numpy() for m in items]
        for p in positions
    }
    _bars(
        ax,
        [MEASURE_LABELS[m].replace(" (", "\n(") for m in items],
        series,
        UNITS.get(items[0], "score") if len(items) == 1 else "mean score",
    )
    ax.legend(loc="upper left", frameon=True, fontsize=7, ncol=2)
    return fig
