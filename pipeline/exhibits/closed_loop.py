"""Exhibits of the closed-loop sessions: effects beside the thesis's, power, ROPE widths.

- Effects: per experiment and objective measure, the sessions' means per condition, the
  difference, Cohen's d (pooled SD) and d_z (paired), the paired t and the thesis's one-way
  ANOVA p, beside the means the thesis prints (Tables 5.2, 5.7) and whether the direction
  agrees (the thesis: the layer reduces conflicts and time; model and wizard similar).
- Power: Monte Carlo power of each Chapter 5 test at the thesis's n = 40 and the smallest
  n of a grid with 80 % power, by resampling participants (with replacement) from the
  simulated population: how often the test rejects at alpha.
- ROPE sensitivity: the Bayesian correlated t-test's probability of a negligible
  difference (model vs wizard) as the ROPE widens, and the width from which "similar" is
  automatic (P(ROPE) >= 0.95) for the spread the sessions show.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from scipy import stats  # noqa: E402

from analysis import anova1, cohens_d, cohens_dz  # noqa: E402
from analysis.bayesian import correlated_ttest, normalise  # noqa: E402
from pipeline.constants import (  # noqa: E402
    CONDITION_LABELS,
    DESCRIPTIVE_TABLES,
    HRC_CONDITIONS,
    MEASURE_LABELS,
)
from pipeline.exhibits.chapter5 import normalisation_of  # noqa: E402
from pipeline.exhibits.table import BuiltTable, long_values  # noqa: E402
from pipeline.measures.hrc import paired_values  # noqa: E402

OBJECTIVE = ("completion_time", "robot_task_share", "conflicts")
SIMILAR = 0.95  # P(ROPE) from which the comparison reads "similar"


def _printed(reported: pd.DataFrame, table: str, row: str, column: str) -> float:
    hit = reported[
        (reported["table"] == table) & (reported["row"] == row) & (reported["column"] == column)
    ]
    return float(hit["value"].iloc[0]) if len(hit) and not pd.isna(hit["value"].iloc[0]) else np.nan


def _sign(value: float) -> str:
    return "-" if not np.isfinite(value) else ("lower" if value < 0 else "higher")


def effects_table(
    measures: pd.DataFrame, reported: pd.DataFrame, pace: Mapping | None = None
) -> BuiltTable:
    """Rows: experiment x measure; closed-loop effects beside the thesis's means. `pace` is
    the calibration record (pipeline.synthetic.pace): the one mean fitted to the thesis is
    marked so in the Kind column, every other number is a prediction."""
    calibrated = None if pace is None else (pace["experiment"], pace["condition"])
    rows, values = [], []
    for experiment in DESCRIPTIVE_TABLES:
        first, second = HRC_CONDITIONS[experiment]
        labels = CONDITION_LABELS[experiment]
        for measure in OBJECTIVE:
            wide = paired_values(measures, experiment, measure)
            a, b = wide[first].to_numpy(), wide[second].to_numpy()
            table = DESCRIPTIVE_TABLES[experiment]
            thesis_a = _printed(reported, table, measure, f"{first}/mean")
            thesis_b = _printed(reported, table, measure, f"{second}/mean")
            diff, thesis_diff = a.mean() - b.mean(), thesis_a - thesis_b
            paired = stats.ttest_rel(a, b)
            anova_p = anova1({first: a, second: b}).p
            rows.append(
                {
                    "Experiment": experiment,
                    "Measure": MEASURE_LABELS[measure],
                    f"Sessions: {labels[first]}": f"{a.mean():.3f}",
                    "Sessions: other": f"{b.mean():.3f} ({labels[second]})",
                    "Difference": f"{diff:+.3f}",
                    "d (pooled)": f"{cohens_d(a, b).value:+.3f}",
                    "d_z (paired)": f"{cohens_dz(a, b).value:+.3f}",
                    "p (paired t)": f"{paired.pvalue:.3g}",
                    "p (ANOVA, as the thesis)": f"{anova_p:.3g}",
                    "Thesis difference": f"{thesis_diff:+.3f}" if np.isfinite(thesis_diff) else "-",
                    "Same direction": (
                        "-"
                        if not np.isfinite(thesis_diff)
                        else ("yes" if _sign(diff) == _sign(thesis_diff) else "no")
                    ),
                    "Kind": (
                        f"prediction; the {labels[calibrated[1]]} mean is calibration"
                        if measure == "completion_time"
                        and calibrated is not None
                        and calibrated[0] == experiment
                        else "prediction"
                    ),
                }
            )
            values += [
                (f"{experiment}/{measure}", "difference", diff),
                (f"{experiment}/{measure}", "d", cohens_d(a, b).value),
            ]
    notes = (
        "Sessions: the closed-loop simulation with the fitted Chapter 4 architecture as the "
        "robot (Experiment 1: with vs without the negotiation layer; Experiment 2: with it vs "
        "the wizard). Difference: the first condition minus the other, per-participant "
        "measures (Section 5.6). Thesis difference: from the means of Tables 5.2 and 5.7.",
        "d: difference over the pooled SD; d_z: mean paired difference over its SD.",
        "Calibration: none; every number is a prediction of the simulation."
        if pace is None
        else f"Calibration: the person's think time before each block, {pace['think_s']:g} s, "
        f"fitted so that {pace['experiment']}'s {pace['condition']} mean session time is "
        f"{pace['source']}'s {pace['target_s']:g} s (on its first {pace['participants']} "
        "participants; pipeline/synthetic/pace.py): that mean is calibration, not evidence. "
        "Every other number (the other conditions' times, task shares, conflicts) is a "
        "prediction.",
    )
    return BuiltTable(pd.DataFrame(rows), long_values(values), notes)


def _tests(a: np.ndarray, b: np.ndarray) -> dict[str, float]:
    """p of the thesis's test (one-way ANOVA) and of the paired t for one sample."""
    with np.errstate(all="ignore"):
        paired = stats.ttest_rel(a, b).pvalue if np.any(a != b) else 1.0
        anova = anova1({"a": a, "b": b}).p if np.ptp(np.r_[a, b]) > 0 else 1.0
    return {"anova": float(anova), "paired t": float(np.nan_to_num(paired, nan=1.0))}


def power_table(
    measures: pd.DataFrame, n_grid: Sequence[int], resamples: int, alpha: float, seed: int
) -> BuiltTable:
    """Monte Carlo power per experiment, measure and test at each n of the grid."""
    rng = np.random.default_rng(seed)
    rows, values = [], []
    for experiment in DESCRIPTIVE_TABLES:
        first, second = HRC_CONDITIONS[experiment]
        for measure in OBJECTIVE:
            wide = paired_values(measures, experiment, measure)
            pairs = wide[[first, second]].to_numpy()
            power = {test: [] for test in ("anova", "paired t")}
            for n in n_grid:
                rejected = {test: 0 for test in power}
                for _ in range(resamples):
                    sample = pairs[rng.integers(len(pairs), size=n)]
                    for test, p in _tests(sample[:, 0], sample[:, 1]).items():
                        rejected[test] += p < alpha
                for test in power:
                    power[test].append(rejected[test] / resamples)
            for test, curve in power.items():
                enough = [n for n, p in zip(n_grid, curve, strict=True) if p >= 0.8]
                at_40 = curve[list(n_grid).index(40)] if 40 in n_grid else np.nan
                rows.append(
                    {
                        "Experiment": experiment,
                        "Measure": MEASURE_LABELS[measure],
                        "Test": test,
                        **{
                            f"power, n = {n}": f"{p:.2f}"
                            for n, p in zip(n_grid, curve, strict=True)
                        },
                        "n for 80% power": str(enough[0]) if enough else f"> {max(n_grid)}",
                    }
                )
                values.append((f"{experiment}/{measure}/{test}", "power_40", at_40))
    notes = (
        f"Share of {resamples} resamples (participants drawn with replacement from the "
        f"simulated sessions) in which the test rejects at alpha = {alpha}; n participants, "
        "each in both conditions. 'anova': the thesis's one-way ANOVA treating the conditions "
        "as independent groups; 'paired t': the within-subject test the design calls for.",
        "The population is the simulator's: the numbers say what this design can detect if "
        "people and robot behave as simulated, not what the thesis's experiment could.",
    )
    return BuiltTable(pd.DataFrame(rows), long_values(values), notes)


def rope_curves(
    measures: pd.DataFrame, widths: np.ndarray, bayes: Mapping
) -> dict[str, np.ndarray]:
    """P(ROPE) of the model-vs-wizard comparison (Experiment 2) per measure and width,
    with the config's conventions (normalisation, runs)."""
    out = {}
    for measure in OBJECTIVE:
        wide = paired_values(measures, "exp2", measure)
        x, y = normalise(
            wide["negotiation"].to_numpy(),
            wide["wizard"].to_numpy(),
            normalisation_of(measure, bayes["normalise"], bayes.get("normalise_measures")),
            (bayes.get("divisor") or {}).get(measure),
        )
        out[measure] = np.array(
            [correlated_ttest(x, y, rope=w, runs=bayes["runs"]).p_rope for w in widths]
        )
    return out


def rope_table(curves: Mapping[str, np.ndarray], widths: np.ndarray, bayes: Mapping) -> BuiltTable:
    rows, values = [], []
    for measure, p in curves.items():
        automatic = widths[p >= SIMILAR]
        rope = bayes["rope"][measure]
        at_rope = float(np.interp(rope, widths, p))
        rows.append(
            {
                "Measure": MEASURE_LABELS[measure],
                "ROPE used (config)": f"{rope:g}",
                "P(negligible) at that ROPE": f"{at_rope:.3f}",
                f"Smallest ROPE with P >= {SIMILAR}": f"{automatic[0]:.3g}"
                if automatic.size
                else f"> {widths[-1]:g}",
            }
        )
        values.append(
            (measure, "automatic_width", float(automatic[0]) if automatic.size else np.nan)
        )
    notes = (
        "Bayesian correlated t-test (baycomp) of the wizard minus the model on the sessions' "
        f"per-participant measures, normalised as the config's bayes section says "
        f"({bayes['normalise']}, exceptions: {bayes.get('normalise_measures') or 'none'}). "
        "From the smallest ROPE in the last column on, 'the "
        "difference is negligible' follows from the spread alone: a ROPE that wide cannot "
        "fail to call the two similar.",
    )
    return BuiltTable(pd.DataFrame(rows), long_values(values), notes)


def rope_figure(curves: Mapping[str, np.ndarray], widths: np.ndarray, bayes: Mapping) -> plt.Figure:
    fig, ax = plt.subplots(figsize=(6.5, 4.0))
    for (measure, p), colour in zip(
        curves.items(), ("#0072BD", "#D95319", "#EDB120"), strict=False
    ):
        ax.plot(widths, p, color=colour, lw=1.8, label=MEASURE_LABELS[measure])
        rope = bayes["rope"][measure]
        ax.plot([rope], [np.interp(rope, widths, p)], "o", color=colour)
    ax.axhline(SIMILAR, color="0.5", lw=0.8, ls="--")
    ax.set(
        xlabel="ROPE half-width (normalised units)",
        ylabel="P(difference is negligible)",
        ylim=(0, 1.02),
    )
    ax.legend(frameon=True, fontsize=8)
    return fig
