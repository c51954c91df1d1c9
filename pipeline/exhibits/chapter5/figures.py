"""Chapter 5's figures: the Godspeed bar graphs (Figs 5.2, 5.5) and the NVivo word counts the
thesis prints (Figs 5.3-5.7, Table A.18 drawn as bars). Figure signature as in
``pipeline.exhibits.figures``.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

from pipeline.constants import CONDITION_LABELS, GODSPEED_SCALE, MEASURE_LABELS  # noqa: E402
from pipeline.exhibits.style import MATLAB_COLOURS  # noqa: E402
from pipeline.measures.hrc import paired_values  # noqa: E402


def godspeed_bars(measures: pd.DataFrame, experiment: str, items: list[str]) -> plt.Figure:
    """Mean per Godspeed dimension and condition, error bars +-1 SEM (Figs 5.2, 5.5)."""
    fig, ax = plt.subplots(figsize=(7.5, 4.2))
    labels = CONDITION_LABELS[experiment]
    positions = np.arange(len(items))
    width = 0.38
    for k, condition in enumerate(labels):
        means, sems = [], []
        for measure in items:
            values = paired_values(measures, experiment, measure)[condition]
            means.append(values.mean())
            sems.append(values.std(ddof=1) / np.sqrt(values.size))
        ax.bar(
            positions + (k - 0.5) * width,
            means,
            width,
            yerr=sems,
            capsize=4,
            color=MATLAB_COLOURS[k],
            edgecolor="black",
            linewidth=0.6,
            label=labels[condition],
            error_kw={"elinewidth": 1.0},
        )
    ax.set_xticks(positions, [MEASURE_LABELS[m].replace(" ", "\n") for m in items])
    ax.set_ylim(GODSPEED_SCALE[0] - 1, GODSPEED_SCALE[1])
    ax.set_ylabel("mean score (1-5)")
    ax.legend(loc="upper left", frameon=True)
    ax.grid(axis="y", color="0.9")
    ax.set_axisbelow(True)
    return fig


def word_counts(
    reported: pd.DataFrame, experiment: str, items: list[str], table: str, prefix: str = ""
) -> plt.Figure:
    """Figs 5.3-5.7 as word-frequency bars, drawn from the counts the thesis prints (its
    NVivo word maps are pictures): one panel per condition, most frequent word on top.

    Rows of ``table`` in data/reported named ``<prefix>/<condition>/<word>`` (or just the
    word when there is no prefix), their ``mentions/count`` column."""
    rows = reported[(reported["table"] == table) & (reported["column"] == "mentions/count")]
    rows = rows[rows["value"].notna()]
    if prefix:
        rows = rows[rows["row"].str.startswith(f"{prefix}/")]
        parts = rows["row"].str.split("/", n=2, expand=True)
        rows = rows.assign(condition=parts[1], word=parts[2])
    else:
        rows = rows.assign(condition=items[0] if items else "", word=rows["row"])
    labels = CONDITION_LABELS.get(experiment, {})
    conditions = list(dict.fromkeys(rows["condition"]))
    longest = max((len(c) for c in rows["word"]), default=8)
    tallest = max((rows["condition"] == c).sum() for c in conditions)
    fig, axes = plt.subplots(
        1,
        len(conditions),
        figsize=(max(4.5, (1.8 + 0.09 * longest) * len(conditions) + 1), 0.8 + 0.32 * tallest),
        squeeze=False,
        sharex=True,  # the conditions' counts on one scale
    )
    for k, (ax, condition) in enumerate(zip(axes[0], conditions, strict=True)):
        own = rows[rows["condition"] == condition].sort_values(
            ["value", "word"], ascending=[True, False], kind="stable"
        )
        ax.barh(own["word"], own["value"], color=MATLAB_COLOURS[k % 2], edgecolor="black", lw=0.6)
        for y, v in enumerate(own["value"]):
            ax.text(v, y, f" {v:g}", va="center", fontsize=8)
        ax.set_xlim(0, rows["value"].max() * 1.18)
        ax.set_xlabel("times used")
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.set_title(labels.get(condition, condition), fontsize=10)
        ax.tick_params(axis="y", labelsize=8)
        ax.grid(axis="x", color="0.9")
        ax.set_axisbelow(True)
    return fig
