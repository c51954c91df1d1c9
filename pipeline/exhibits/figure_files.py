"""Write a figure as PNG and PDF with its caption under the plot, reproducibly."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from pipeline import registry  # noqa: E402
from pipeline.exhibits.render import caption  # noqa: E402


def save(fig: plt.Figure, caption: str, prefix: Path) -> None:
    """Write fig with its caption as <prefix>.png and .pdf, without timestamps, atomically."""
    fig.text(0.01, 0.005, caption, fontsize=7.5, ha="left", va="bottom", wrap=True)
    engine = fig.get_layout_engine()
    if engine is None:
        fig.tight_layout(rect=(0, 0.08, 1, 1))
    else:  # a constrained layout (figures with colour bars) leaves room for the caption too
        engine.set(rect=(0, 0.08, 1, 0.9))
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
