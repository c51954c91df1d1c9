"""A figure and its caption share the page: the plot's titles stay inside the figure and the
caption stays below the plot, whichever layout the figure uses."""

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402

from pipeline.exhibits.figure_files import save  # noqa: E402


@pytest.mark.parametrize(
    "layout, words",
    # a caption of 75 to 1,800 characters; tight_layout cannot fit two equal-aspect images
    # above the longest, which no figure of the registry has (theirs run to about 700)
    [("constrained", 5), ("constrained", 50), ("constrained", 120), (None, 5), (None, 50)],
)
def test_titles_stay_inside_the_figure_and_above_the_caption(tmp_path, layout, words):
    fig, axes = plt.subplots(1, 2, figsize=(11.2, 4.8), layout=layout)
    for ax in axes:
        image = ax.imshow(np.zeros((27, 40)))
        ax.set_title("sample 20: predicted block 5")
    if layout:
        fig.colorbar(image, ax=axes.tolist(), shrink=0.8, label="activation")
    save(fig, "Figure 4.5: " + "a caption word " * words, tmp_path / "fig")
    canvas = FigureCanvasAgg(fig)  # save closed the figure: draw its layout again
    canvas.draw()
    renderer = canvas.get_renderer()
    caption = fig.texts[-1].get_window_extent(renderer)
    for ax in axes:
        title = ax.title.get_window_extent(renderer)
        assert title.y1 <= fig.bbox.y1 + 0.5, "the title runs off the top"
        assert ax.get_tightbbox(renderer).y0 >= caption.y1 - 0.5, "the plot covers the caption"
