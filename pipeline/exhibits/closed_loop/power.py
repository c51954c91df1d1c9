"""Power of the Chapter 5 tests for target effects, on the spreads a user has.

For each experiment and objective measure, power to detect a target difference at each n
of a grid, on two spreads: the closed-loop sessions' (the simulator's people and robot)
and the HRC input's per-participant measures (by default the synthetic cohort, whose SDs
were calibrated to Tables 5.2 and 5.7; a real dataset's when given). The targets are the
thesis's own difference (from the means of Tables 5.2 and 5.7), a smallest effect of
interest given as Cohen's d, and any difference a user gives in the measure's units
(config closed_loop.power). The power is Monte Carlo (`analysis.power`), with statsmodels'
analytic power beside it.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import pandas as pd

from analysis.effect_size import pooled_sd
from analysis.power import TESTS, PowerCurve, power_for_difference
from pipeline.constants import DESCRIPTIVE_TABLES, HRC_CONDITIONS, MEASURE_LABELS
from pipeline.errors import NoData
from pipeline.exhibits.closed_loop.tables import OBJECTIVE, thesis_difference
from pipeline.exhibits.table import BuiltTable, long_values
from pipeline.measures.hrc import paired_values

POWER_GOAL = 0.8
TEST_LABELS = {"anova": "ANOVA (as the thesis)", "paired t": "paired t"}


def targets(
    reported: pd.DataFrame,
    experiment: str,
    measure: str,
    spread: pd.DataFrame,
    smallest_d: float,
    differences: Mapping[str, float],
) -> list[tuple[str, float]]:
    """(name, difference in the measure's units) of every target for one measure: the
    thesis's, the smallest effect of interest on this spread (signed as the thesis's), and
    the user's."""
    out = []
    thesis = thesis_difference(reported, experiment, measure)
    if np.isfinite(thesis):
        out.append((f"thesis ({DESCRIPTIVE_TABLES[experiment]} means)", thesis))
    first, second = HRC_CONDITIONS[experiment]
    sign = -1.0 if np.isfinite(thesis) and thesis < 0 else 1.0
    sd = pooled_sd(spread[first], spread[second])
    out.append((f"d = {smallest_d:g} (smallest of interest)", sign * smallest_d * sd))
    key = f"{experiment}/{measure}"
    if key in differences:
        out.append(("given in the config", float(differences[key])))
    return out


def _row(spread: str, experiment: str, measure: str, target: str, curve: PowerCurve, test: str):
    enough = curve.n_for(POWER_GOAL, test)
    return {
        "Spread": spread,
        "Experiment": experiment,
        "Measure": MEASURE_LABELS[measure],
        "Target": target,
        "Difference": f"{curve.difference:+.3g}",
        "d": f"{curve.d:+.2f}",
        "d_z": f"{curve.d_z:+.2f}",
        "Test": TEST_LABELS[test],
        **{
            f"n = {n}": f"{mc:.2f} ({exact:.2f})"
            for n, mc, exact in zip(
                curve.n, curve.monte_carlo[test], curve.analytic[test], strict=True
            )
        },
        f"n for {POWER_GOAL:.0%}": str(enough) if enough else f"> {max(curve.n)}",
    }


def target_power_table(
    spreads: Mapping[str, pd.DataFrame],
    reported: pd.DataFrame,
    n_grid: Sequence[int],
    resamples: int,
    alpha: float,
    smallest_d: float,
    differences: Mapping[str, float],
    rng: np.random.Generator,
) -> BuiltTable:
    """Rows: spread x experiment x measure x target x test; power at each n of the grid.
    `spreads` maps a name to tidy per-participant measures (pipeline.measures.hrc)."""
    rows, values, missing = [], [], []
    for spread, measures in spreads.items():
        for experiment in DESCRIPTIVE_TABLES:
            for measure in OBJECTIVE:
                try:
                    wide = paired_values(measures, experiment, measure).dropna()
                except NoData:
                    missing.append(f"{spread}: {experiment} {measure}")
                    continue
                first, second = HRC_CONDITIONS[experiment]
                for target, difference in targets(
                    reported, experiment, measure, wide, smallest_d, differences
                ):
                    curve = power_for_difference(
                        wide[first], wide[second], difference, n_grid, resamples, alpha, rng
                    )
                    for test in TESTS:
                        rows.append(_row(spread, experiment, measure, target, curve, test))
                        by_n = dict(zip(curve.n, curve.monte_carlo[test], strict=True))
                        at_40 = by_n.get(40, np.nan)
                        values.append(
                            (f"{spread}/{experiment}/{measure}/{target}/{test}", "power_40", at_40)
                        )
    notes = (
        f"Power: the share of {resamples} resamples in which the test rejects at alpha = "
        f"{alpha}, with n participants each in both conditions, drawn with replacement "
        "from the spread's participants after shifting the first condition so that the mean "
        "difference (first minus second) is the target; in brackets statsmodels' analytic "
        "power for normal data (paired t: TTestPower on d_z; ANOVA: TTestIndPower on d, two "
        "independent groups). They part where the spread is not normal or, for the ANOVA, "
        "where the two conditions correlate.",
        "Targets: the thesis's difference of means; a smallest effect of interest as Cohen's "
        "d on the pooled SD of the spread (config closed_loop.power.smallest_d), signed as "
        "the thesis's; and any difference given in the measure's units "
        "(closed_loop.power.differences, keyed experiment/measure).",
        "Spreads: 'sessions' are the closed-loop simulation's people and robot; 'HRC input' "
        "is the per-participant measures of the HRC data the thesis tables are built from "
        "(the synthetic cohort by default, whose means and SDs were calibrated to Tables 5.2 "
        "and 5.7: its power says what a study with the thesis's spread could detect).",
        *([f"No values for: {', '.join(missing)}."] if missing else []),
    )
    return BuiltTable(pd.DataFrame(rows), long_values(values), notes)
