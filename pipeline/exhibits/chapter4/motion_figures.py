"""Sanity figure per condition: a top view of one trial of each experiment.

The table, the 7-segment template, the blocks where they started (in their colours), the
wrist paths (dropouts leave gaps) and the picks numbered in the order they were grasped,
so a reader sees at a glance that the logs, the geometry and the labels agree.
"""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

from pipeline.task_geometry import (  # noqa: E402
    BLOCK_SIZE_M,
    SEGMENT_LENGTH_M,
    SEGMENT_POSITIONS,
    TABLE_SIZE_M,
)

AGENT_STYLES = {"p1": ("#0072BD", "p1 (sits at y < 0)"), "p2": ("#D95319", "p2 (sits at y > 0)")}
_HORIZONTAL = set("adg")  # segments along the digit's width, i.e. along y on the table


def _draw_trial(ax: plt.Axes, samples: pd.DataFrame, blocks: pd.DataFrame, picks: pd.DataFrame):
    half_x, half_y = TABLE_SIZE_M[0] / 2, TABLE_SIZE_M[1] / 2
    ax.add_patch(Rectangle((-half_x, -half_y), 2 * half_x, 2 * half_y, fc="0.96", ec="0.4"))
    for segment, (x, y) in SEGMENT_POSITIONS.items():
        long, short = SEGMENT_LENGTH_M * 0.9, SEGMENT_LENGTH_M * 0.25
        w, h = (short, long) if segment in _HORIZONTAL else (long, short)
        ax.add_patch(Rectangle((x - w / 2, y - h / 2), w, h, fc="white", ec="0.5", lw=0.8))
        ax.annotate(segment, (x, y), ha="center", va="center", fontsize=6, color="0.45")
    for block in blocks.itertuples():
        ax.add_patch(
            Rectangle(
                (block.x - BLOCK_SIZE_M / 2, block.y - BLOCK_SIZE_M / 2),
                BLOCK_SIZE_M,
                BLOCK_SIZE_M,
                fc=block.colour,
                ec="black",
                lw=0.6,
                alpha=0.85,
            )
        )
    for agent, track in samples.groupby("agent", sort=True):
        colour, label = AGENT_STYLES[agent]
        ax.plot(track["wrist_x"], track["wrist_y"], color=colour, lw=0.9, label=label)
    where = blocks.set_index("block_id")
    for order, pick in enumerate(picks.sort_values("t_grasp").itertuples(), start=1):
        x, y = where.loc[pick.block_id, ["x", "y"]]
        ax.annotate(
            str(order),
            (x, y),
            xytext=(0, 9),
            textcoords="offset points",
            ha="center",
            fontsize=7,
            color=AGENT_STYLES[pick.agent][0],
            fontweight="bold",
        )
    ax.set_xlim(-half_x - 0.02, half_x + 0.02)
    ax.set_ylim(-half_y - 0.02, half_y + 0.02)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.legend(loc="lower right", fontsize=7, frameon=True)


def trial_top_view(logs: dict[str, dict[str, pd.DataFrame]], condition: str) -> plt.Figure:
    """One panel per experiment: its first group's first trial in this condition."""
    fig, axes = plt.subplots(1, len(logs), figsize=(6.0 * len(logs), 4.6), squeeze=False)
    for ax, (experiment, tables) in zip(axes[0], logs.items(), strict=True):
        samples = tables["samples"][tables["samples"]["condition"] == condition]
        group = samples["group"].iloc[0]
        trial = samples.loc[samples["group"] == group, "trial"].iloc[0]

        def select(frame: pd.DataFrame, group=group, trial=trial) -> pd.DataFrame:
            return frame[(frame["group"] == group) & (frame["trial"] == trial)]

        _draw_trial(ax, select(samples), select(tables["blocks"]), select(tables["picks"]))
        ax.set_title(f"{experiment}: group {group}, character {trial}", fontsize=10)
    fig.suptitle(f"Condition: {condition.replace('_', ' ')}", fontsize=11)
    return fig
