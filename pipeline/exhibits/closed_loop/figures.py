"""A closed-loop session seen from above: the robot's negotiation fields, the person's hand,
the robot's gripper and target, the blocks (a figure at one moment, and an animation)."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import TwoSlopeNorm  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402

from pipeline.exhibits.figure_files import save_animation  # noqa: E402
from pipeline.task_geometry import BLOCK_IDS, BLOCK_SIZE_M, COLOUR_OF_BLOCK, TABLE_SIZE_M  # noqa: E402

EXTENT = (-TABLE_SIZE_M[0] / 2, TABLE_SIZE_M[0] / 2, -TABLE_SIZE_M[1] / 2, TABLE_SIZE_M[1] / 2)
MAX_FRAMES = 80  # an animation shows at most this many steps (evenly spaced)
PANELS = (
    ("own_layer", "robot's own negotiation field"),
    ("partner_layer", "its simulation of the person (partner field)"),
)


def _draw(ax, frames: dict, k: int, field: str, title: str):
    activation = frames["fields"][k][field]
    low, high = min(float(activation.min()), -1.0), max(float(activation.max()), 1.0)
    image = ax.imshow(
        activation, origin="lower", extent=EXTENT, cmap="RdBu_r",
        norm=TwoSlopeNorm(0.0, low, high), interpolation="nearest",
    )  # fmt: skip
    xy, on_table = frames["blocks_xy"], frames["blocks"][k]
    (robot, target) = frames["robot"][k]
    for b in BLOCK_IDS:
        if on_table[b - 1]:
            edge = "black" if b == target else "none"
            ax.add_patch(
                Rectangle(
                    xy[b - 1] - BLOCK_SIZE_M / 2, BLOCK_SIZE_M, BLOCK_SIZE_M,
                    facecolor=COLOUR_OF_BLOCK[b], edgecolor=edge, lw=2.0, alpha=0.85,
                )
            )  # fmt: skip
    hand = frames["hand"][k]
    ax.plot(*hand, "o", color="#EDB120", ms=9, mec="black", label="person's hand")
    ax.plot(*robot, "^", color="0.2", ms=9, label="robot gripper")
    ax.set(xlim=EXTENT[:2], ylim=EXTENT[2:], xlabel="x (m)", ylabel="y (m)")
    ax.set_title(f"t = {frames['t'][k]:.1f} s: {title}", fontsize=9)
    return image


def session_snapshot(frames: dict, k: int) -> plt.Figure:
    fig, axes = plt.subplots(1, 2, figsize=(11.5, 4.6), layout="constrained")
    for ax, (field, title) in zip(axes, PANELS, strict=True):
        image = _draw(ax, frames, k, field, title)
    axes[0].legend(loc="lower left", fontsize=7)
    fig.colorbar(image, ax=axes.tolist(), shrink=0.8, label="activation (0 = threshold)")
    return fig


def busiest_moment(frames: dict) -> int:
    """The frame at which the robot has a target and the person's hand moves fastest."""
    hands = np.asarray(frames["hand"])
    speed = np.r_[0.0, np.linalg.norm(np.diff(hands, axis=0), axis=1)]
    targeted = np.array([target is not None for _, target in frames["robot"]])
    return int(np.argmax(np.where(targeted, speed, -1.0)))


def animate_session(frames: dict, path, fps: int = 4) -> None:
    """A GIF of the robot's two negotiation fields over the recorded character (at most
    MAX_FRAMES frames, evenly spaced)."""
    fig, axes = plt.subplots(1, 2, figsize=(10.0, 4.0), layout="constrained")

    def draw(k):
        for ax, (field, title) in zip(axes, PANELS, strict=True):
            ax.clear()
            _draw(ax, frames, k, field, title)

    shown = range(0, len(frames["t"]), -(-len(frames["t"]) // MAX_FRAMES))
    save_animation(fig, draw, shown, path, fps)
