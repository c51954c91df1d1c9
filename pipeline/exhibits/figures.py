"""Draw one registry figure with the function its entry names, in the thesis's look
(MATLAB-style bars and boxplots), as PNG and PDF. The caption printed under each figure
names the data source and seed; output bytes are reproducible (no timestamps).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

from pipeline.exhibits.appendix_a.figures import boxplots  # noqa: E402
from pipeline.exhibits.chapter5.figures import godspeed_bars, word_counts  # noqa: E402
from pipeline.exhibits.chapter6.figures import condition_bars, position_bars  # noqa: E402
from pipeline.measures.hrc import require_experiment  # noqa: E402

FIGURES: Mapping[str, Callable[..., plt.Figure]] = {
    "godspeed_bars": godspeed_bars,
    "boxplots": boxplots,
    "condition_bars": condition_bars,
    "position_bars": position_bars,
    "word_counts": word_counts,
}


def draw(entry: Mapping, data: pd.DataFrame) -> plt.Figure:
    """The figure of a registry entry (builder, experiment, measures, options) from its data
    (the thesis's printed numbers, for an entry whose dataset is ``reported``)."""
    if entry.get("dataset", "measures") != "reported":
        require_experiment(data, entry["experiment"])
    return FIGURES[entry["builder"]](
        data, entry["experiment"], list(entry.get("measures", [])), **entry.get("options", {})
    )
