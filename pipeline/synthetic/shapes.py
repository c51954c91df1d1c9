"""The HRC dataset shapes a user's own data may have, as synthetic cohorts: 6 to 40
participants per experiment, with or without the car task, each HRC experiment left out in
turn. One list for the in-process shape test (tests/pipeline/test_dataset_shapes.py) and the
whole-run check (scripts/check_shapes.py, `make check-shapes`)."""

from __future__ import annotations

from collections.abc import Mapping

import pandas as pd

from pipeline.synthetic.cohort import simulate_cohort
from pipeline.synthetic.interviews import simulate_interviews

# name: (participants per experiment, the car task's 16 participants in, experiments left out)
SHAPES: Mapping[str, tuple[int, bool, tuple[str, ...]]] = {
    "n6": (6, False, ()),
    "n12": (12, False, ()),
    "n20-car": (20, True, ()),
    "n40": (40, False, ()),
    "n12-car-no-exp1": (12, True, ("exp1",)),
    "n12-car-no-exp2": (12, True, ("exp2",)),
}


def shape_cohort(
    name: str,
    targets: Mapping,
    orders: pd.DataFrame,
    correlation: float,
    agreement: float,
    seed: int,
) -> dict[str, pd.DataFrame]:
    """The shape's characters, questionnaire and interview codes (the synthetic cohort's
    tables, `docs/real_data.md`), without the rows of the experiments it leaves out; the car
    task's `orders` are used only when the shape has the car task."""
    n, car, missing = SHAPES[name]
    cohort_targets = targets if car else {k: v for k, v in targets.items() if k != "car"}
    characters, questionnaire = simulate_cohort(
        cohort_targets, orders if car else None, n, correlation, seed
    )
    interviews = simulate_interviews(targets["interviews"], n, agreement, seed)
    tables = {"characters": characters, "questionnaire": questionnaire, "interviews": interviews}
    return {k: t[~t["experiment"].isin(missing)] for k, t in tables.items()}
