"""Write a figure as PNG and PDF with its caption under the plot, or an animation as a GIF,
reproducibly."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import animation  # noqa: E402

from pipeline import registry  # noqa: E402
from pipeline.exhibits.render import caption  # noqa: E402
from pipeline.io import atomic_path  # noqa: E402

CAPTION_POINTS = 7.5


def _caption_share(fig: plt.Figure, caption: str) -> float:
    """The share of the figure's height its wrapped caption needs (a short figure with a
    long caption needs more than a tall one), at about 0.55 em per character."""
    width, height = fig.get_size_inches()
    per_line = max(20, int(width * 72 / (CAPTION_POINTS * 0.55)))
    lines = -(-len(caption) // per_line)
    return min(0.45, max(0.08, (0.08 + lines * CAPTION_POINTS * 1.3 / 72) / height))


def not_drawn(reason: str) -> plt.Figure:
    """The figure of an exhibit the data cannot give: the reason where the plot would be."""
    fig, ax = plt.subplots(figsize=(6, 2.5))
    ax.axis("off")
    ax.text(0.5, 0.5, f"n/a: {reason}", ha="center", va="center", wrap=True)
    return fig


def save(fig: plt.Figure, caption: str, prefix: Path) -> None:
    """Write fig with its caption as <prefix>.png and .pdf, without timestamps, atomically."""
    fig.text(0.01, 0.005, caption, fontsize=CAPTION_POINTS, ha="left", va="bottom", wrap=True)
    bottom = _caption_share(fig, caption)
    engine = fig.get_layout_engine()
    if engine is None:
        fig.tight_layout(rect=(0, bottom, 1, 1))
    else:  # a constrained layout (figures with colour bars) leaves room for the caption too;
        # its rect is (left, bottom, width, height), not tight_layout's (.., right, top)
        engine.set(rect=(0, bottom, 1, 1 - bottom))
    prefix.parent.mkdir(parents=True, exist_ok=True)
    for suffix, metadata in (
        (".png", {"Software": None}),
        (".pdf", {"CreationDate": None, "Producer": None, "Creator": None}),
    ):
        tmp = prefix.with_name(f".{prefix.name}.tmp{suffix}")
        fig.savefig(tmp, dpi=150, metadata=metadata)
        tmp.replace(prefix.with_suffix(suffix))
    plt.close(fig)


def save_figure(
    fig: plt.Figure, figure_id: str, data_label: str | None, prefix: Path, detail: str = ""
) -> None:
    """A registry figure with "Figure 5.2: <caption> <detail> Data: <label>." under it."""
    save(fig, f"{registry.title(figure_id)}: {caption(figure_id, data_label, detail)}", prefix)


def save_animation(
    fig: plt.Figure, draw: Callable[[int], None], frames: Iterable[int], path: Path, fps: int
) -> None:
    """Write draw(k) for each frame k as a GIF, atomically, and close fig. The layout is
    computed once, on the first frame, and kept: a constrained layout redone for every
    frame, and FuncAnimation's three draws a frame, were 90 % of an animation's time."""
    frames = list(frames)
    draw(frames[0])
    fig.canvas.draw()
    fig.set_layout_engine("none")
    writer = animation.PillowWriter(fps=fps)
    with atomic_path(path) as tmp, writer.saving(fig, tmp, dpi=fig.dpi):
        for k in frames:
            draw(k)
            writer.grab_frame()
    plt.close(fig)
