"""Build one registry table (pipeline/registry.yaml) with the builder its entry names."""

from __future__ import annotations

from collections.abc import Callable, Mapping

import pandas as pd

from pipeline.constants import HRC_CONDITIONS
from pipeline.exhibits.appendix_a import tables as appendix_a
from pipeline.exhibits.chapter5 import bayes
from pipeline.exhibits.chapter5 import tables as chapter5
from pipeline.exhibits.chapter6 import tables as chapter6
from pipeline.exhibits.table import BuiltTable, MissingPrecision
from pipeline.measures.hrc import require_experiment

BUILDERS: Mapping[str, Callable[..., BuiltTable]] = {
    "anova": appendix_a.anova,
    "attitudes": chapter5.attitudes,
    "bayes_estimation": bayes.bayes_estimation,
    "bayes_rope": bayes.bayes_rope,
    "conflict_counts": chapter5.conflict_counts,
    "conflict_proportions": chapter5.conflict_proportions,
    "descriptives": chapter5.descriptives,
    "interview_crosstab": chapter5.interview_crosstab,
    "normality_effect": chapter5.normality_effect,
    "time_per_block": chapter5.time_per_block,
    "within_subject": chapter5.within_subject,
    "car_orders": chapter6.orders,
    "car_by_position": chapter6.by_position,
    "car_order_anova": chapter6.order_anova,
    "car_mixed_order": chapter6.mixed_order,
}


def build(
    entry: Mapping, data: Mapping[str, pd.DataFrame], alpha: float, options: Mapping = ()
) -> BuiltTable:
    """Build one registry entry from its dataset ("measures" unless the entry names
    another), with the entry's own options and the run's `options` (the config sections
    the entry names, and the seed for seeded entries) as keyword arguments."""
    experiment = entry["experiment"]
    if experiment not in HRC_CONDITIONS:
        raise ValueError(f"unknown experiment {experiment!r} in registry entry {entry['id']}")
    try:
        builder = BUILDERS[entry["builder"]]
    except KeyError:
        raise KeyError(
            f"registry entry {entry['id']}: unknown builder {entry['builder']!r}; "
            f"known: {', '.join(BUILDERS)}"
        ) from None
    frame = data[entry.get("dataset", "measures")]
    require_experiment(frame, experiment)
    kwargs = dict(entry.get("options", {})) | dict(options)
    try:
        return builder(frame, experiment, list(entry.get("measures", [])), alpha, **kwargs)
    except MissingPrecision as err:
        raise ValueError(f"pipeline/registry.yaml, entry {entry['id']}: {err.args[0]}") from None
