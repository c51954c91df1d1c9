"""Chapter 6 tables built from the car experiment's per-trial rows (`car_trials`).

Table 6.1 (the trial orders), 6.3 and 6.7 (measures by trial position), 6.5 and 6.6 (the
one-way ANOVA of completion time over the trial positions, all trials and the Wizard's),
and a mixed model of each measure with condition and trial position as fixed effects and
a random intercept per participant, which the repeated design calls for (statsmodels).
Tables 6.2, 6.4, 6.8 and 6.9 are per-participant summaries built by Chapter 5's builders
(`pipeline.exhibits.chapter5`).
"""

from __future__ import annotations

import warnings
from collections.abc import Mapping

import numpy as np
import pandas as pd
import statsmodels.formula.api as smf

from analysis import anova1
from pipeline.constants import CONDITION_LABELS, MEASURE_LABELS
from pipeline.exhibits.table import (
    BuiltTable,
    anova_display,
    anova_records,
    formatted,
    long_values,
    mean_and_sd,
)

SHORT = {"model": "M", "wizard": "H"}  # Table 6.1's letters: H = Wizard of Oz, M = Model


def orders(trials: pd.DataFrame, experiment: str, items: list[str], alpha: float) -> BuiltTable:
    """Table 6.1: the condition of each participant's six trials."""
    wide = trials.pivot(index="participant", columns="trial", values="condition")
    display = wide.map(SHORT.get).reset_index()
    display.columns = ["Participant", *(f"Trial {t}" for t in wide.columns)]
    distinct = wide.apply(tuple, axis=1).nunique()
    notes = (f"H = Wizard of Oz, M = Model; {distinct} distinct orders of {len(wide)}.",)
    records = [
        (f"participant {p}", f"{c}_trials", float((row == c).sum()))
        for p, row in wide.iterrows()
        for c in SHORT
    ]
    return BuiltTable(display, long_values(records), notes)


def by_position(
    trials: pd.DataFrame,
    experiment: str,
    items: list[str],
    alpha: float,
    precision: Mapping[str, Mapping[str, str]],
) -> BuiltTable:
    """Tables 6.3 / 6.7: mean (STD) of each measure per trial position, both conditions."""
    rows, records = [], []
    for position, group in trials.groupby("trial", sort=True):
        row = {"Trial": f"T{position}"}
        for measure in items:
            mean, sd = group[measure].mean(), group[measure].std(ddof=1)
            row[MEASURE_LABELS[measure]] = mean_and_sd(mean, sd, precision, measure)
            records += [
                (f"{measure}/t{position}", "mean", mean),
                (f"{measure}/t{position}", "sd", sd),
            ]
        rows.append(row)
    return BuiltTable(pd.DataFrame(rows), long_values(records))


def _anova_of_positions(trials: pd.DataFrame, measure: str):
    groups = {f"T{t}": g[measure].to_numpy() for t, g in trials.groupby("trial", sort=True)}
    return anova1(groups)


def order_anova(
    trials: pd.DataFrame,
    experiment: str,
    items: list[str],
    alpha: float,
    precision: Mapping[str, str],
    condition: str | None = None,
) -> BuiltTable:
    """Tables 6.5 / 6.6: MATLAB anova1 of one measure with trial positions as groups, over
    all trials (6.5) or over one condition's trials numbered by their order in it (6.6),
    each column printed at the registry's precision.

    The values also carry the text's F and p of both analyses (Section 6.6)."""
    (measure,) = items
    ranked = trials.assign(
        trial=trials.groupby(["participant", "condition"])["trial"].rank().astype(int)
    )
    own = ranked[ranked["condition"] == condition] if condition else trials
    table = _anova_of_positions(own, measure).to_frame()
    records = anova_records(table)
    for row, frame in (
        ("order_all", trials),
        ("order_wizard", ranked[ranked["condition"] == "wizard"]),
    ):
        result = _anova_of_positions(frame, measure)
        records += [(row, "F", result.f), (row, "p", result.p)]
    display = anova_display(table, precision)
    which = (
        f"the {CONDITION_LABELS[experiment][condition]} condition's trials in their order"
        if condition
        else "all trials by position"
    )
    return BuiltTable(display, long_values(records), (f"{MEASURE_LABELS[measure]}, {which}.",))


def mixed_order(
    trials: pd.DataFrame,
    experiment: str,
    items: list[str],
    alpha: float,
    precision: Mapping[str, str],
) -> BuiltTable:
    """Per measure: value ~ condition + trial position + (1 | participant), REML (statsmodels
    MixedLM): the condition effect adjusted for learning, and the learning slope."""
    rows, records = [], []
    data = trials.assign(wizard=(trials["condition"] == "wizard").astype(float))
    for measure in items:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # boundary fits (zero random variance) warn
            fit = smf.mixedlm(f"{measure} ~ wizard + trial", data, groups=data["participant"]).fit(
                reml=True
            )
        effect, slope = fit.params["wizard"], fit.params["trial"]
        p_effect, p_slope = fit.pvalues["wizard"], fit.pvalues["trial"]
        low, high = fit.conf_int(alpha).loc["wizard"]
        ci = (formatted(v, precision, "wizard_effect") for v in (low, high))
        participant_sd = np.sqrt(max(fit.cov_re.iloc[0, 0], 0.0))
        rows.append(
            {
                "Measure": MEASURE_LABELS[measure],
                "Wizard - Model": formatted(effect, precision, "wizard_effect"),
                f"{100 * (1 - alpha):.0f}% CI": "[{}, {}]".format(*ci),
                "p (condition)": formatted(p_effect, precision, "p_condition"),
                "Per trial position": formatted(slope, precision, "position_slope"),
                "p (position)": formatted(p_slope, precision, "p_position"),
                "Participant SD": formatted(participant_sd, precision, "participant_sd"),
            }
        )
        records += [(measure, "wizard_effect", effect), (measure, "position_slope", slope)]
    notes = (
        "Linear mixed model per measure, REML, random intercept per participant; "
        "trial position 1-6 as a linear fixed effect.",
    )
    return BuiltTable(pd.DataFrame(rows), long_values(records), notes)
