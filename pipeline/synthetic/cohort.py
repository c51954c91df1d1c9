"""The whole calibrated HRC cohort: Experiments 1-2 (Chapter 5) and the car task (Chapter 6)."""

from __future__ import annotations

from collections.abc import Mapping

import pandas as pd

from pipeline.synthetic.car import simulate_car
from pipeline.synthetic.hrc import simulate_hrc


def simulate_cohort(
    targets: Mapping,
    orders: pd.DataFrame | None,
    n_participants: int,
    correlation: float,
    seed: int,
) -> tuple[pd.DataFrame, pd.DataFrame]:
    """hrc_characters and questionnaire_items of both experiments and, when the targets
    have a car section, of the car task in Table 6.1's trial orders."""
    characters, questionnaire = simulate_hrc(targets, n_participants, correlation, seed)
    if "car" in targets:
        if orders is None:
            raise ValueError("the targets have a car section: the trial orders are needed")
        car_characters, car_items = simulate_car(targets["car"], orders, correlation, seed)
        characters = pd.concat([characters, car_characters], ignore_index=True)
        questionnaire = pd.concat([questionnaire, car_items], ignore_index=True)
    return characters, questionnaire
