"""The closed-loop sessions' effects beside the thesis's: per experiment and objective
measure, the sessions' means per condition, the difference, Cohen's d (pooled SD) and d_z
(paired), the paired t and the thesis's one-way ANOVA p, beside the means the thesis prints
(Tables 5.2, 5.7 and the car task's 6.4) and whether the findings agree; and what the
robot decided. Power for target effects is in `power`, the ROPE sensitivity in
`rope_sensitivity` (this package).
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd
from scipy import stats

from analysis import anova1, cohens_d, cohens_dz
from pipeline import registry
from pipeline.constants import CONDITION_LABELS, DESCRIPTIVE_TABLES, HRC_CONDITIONS, MEASURE_LABELS
from pipeline.exhibits.table import BuiltTable, long_values
from pipeline.findings import finding
from pipeline.measures.hrc import paired_values

OBJECTIVE = ("completion_time", "robot_task_share", "conflicts")
# The thesis's means of each experiment's conditions: Chapter 5's and the car task's.
MEANS_TABLES = {**DESCRIPTIVE_TABLES, "car": "6.4"}


def _printed(reported: pd.DataFrame, table: str, row: str, column: str) -> float:
    hit = reported[
        (reported["table"] == table) & (reported["row"] == row) & (reported["column"] == column)
    ]
    return float(hit["value"].iloc[0]) if len(hit) and not pd.isna(hit["value"].iloc[0]) else np.nan


def thesis_difference(reported: pd.DataFrame, experiment: str, measure: str) -> float:
    """The thesis's first-minus-second difference of condition means (Tables 5.2, 5.7, 6.4)."""
    first, second = HRC_CONDITIONS[experiment]
    table = MEANS_TABLES[experiment]
    return _printed(reported, table, measure, f"{first}/mean") - _printed(
        reported, table, measure, f"{second}/mean"
    )


def thesis_anova_p(reported: pd.DataFrame) -> dict[tuple[str, str], tuple[str, float, str]]:
    """(experiment, measure) -> (source, p, as printed) for the objective measures: the
    printed ANOVA p of the registry's one-way ANOVA tables (Appendix A; NaN where
    illegible), and for the car task the text's bound (Section 6.6: "No significant
    difference ... in any of the measures", p > 0.05)."""
    out = {}
    for entry in registry.tables().values():
        if entry.get("builder") == "anova" and len(entry.get("measures", [])) == 1:
            table = entry["reported"]
            key = (entry["experiment"], entry["measures"][0])
            p = _printed(reported, table, "Columns", "p")
            out[key] = (table, p, f"{p:.3g}")
    for measure in OBJECTIVE:
        row = f"model_vs_wizard/{measure}"
        hit = reported[(reported.table == "text_6.6") & (reported.row == row)]
        if len(hit) and not pd.isna(hit["value"].iloc[0]):
            out[("car", measure)] = (
                "text_6.6",
                float(hit["value"].iloc[0]),
                hit["printed"].iloc[0],
            )
    return out


def effects_table(
    measures: pd.DataFrame, reported: pd.DataFrame, alpha: float, pace: Mapping | None = None
) -> BuiltTable:
    """Rows: experiment x measure; closed-loop effects beside the thesis's: the difference
    with its 95 % CI over participants, and each side's finding at alpha by the thesis's
    ANOVA. `pace` is the calibration record (pipeline.synthetic.pace): the one mean fitted
    to the thesis is marked so in the Kind column, every other number is a prediction."""
    calibrated = None if pace is None else (pace["experiment"], pace["condition"])
    printed_p = thesis_anova_p(reported)
    rows, values = [], []
    present = set(measures["experiment"])
    for experiment in (e for e in MEANS_TABLES if e in present):
        first, second = HRC_CONDITIONS[experiment]
        labels = CONDITION_LABELS[experiment]
        for measure in OBJECTIVE:
            wide = paired_values(measures, experiment, measure)
            a, b = wide[first].to_numpy(), wide[second].to_numpy()
            diff = a.mean() - b.mean()
            thesis_diff = thesis_difference(reported, experiment, measure)
            paired = stats.ttest_rel(a, b)
            low, high = paired.confidence_interval(0.95)
            anova_p = anova1({first: a, second: b}).p
            source, thesis_p, printed = printed_p.get((experiment, measure), ("-", np.nan, ""))
            thesis_finding = finding(thesis_diff, thesis_p, alpha)
            sessions_finding = finding(diff, anova_p, alpha)
            rows.append(
                {
                    "Experiment": experiment,
                    "Measure": MEASURE_LABELS[measure],
                    "Sessions: model": f"{a.mean():.3f} ({labels[first]})",
                    "Sessions: other": f"{b.mean():.3f} ({labels[second]})",
                    "Difference": f"{diff:+.3f}",
                    "95% CI (paired t)": f"[{low:+.3f}, {high:+.3f}]",
                    "d (pooled)": f"{cohens_d(a, b).value:+.3f}",
                    "d_z (paired)": f"{cohens_dz(a, b).value:+.3f}",
                    "p (paired t)": f"{paired.pvalue:.3g}",
                    "p (ANOVA, as the thesis)": f"{anova_p:.3g}",
                    "Thesis difference": f"{thesis_diff:+.3f}" if np.isfinite(thesis_diff) else "-",
                    "Thesis ANOVA p": f"{printed} ({source})"
                    if np.isfinite(thesis_p)
                    else f"illegible ({source})",
                    "Thesis finding": thesis_finding,
                    "Sessions finding": sessions_finding,
                    "Agrees": "-"
                    if thesis_finding == "-"
                    else ("yes" if thesis_finding == sessions_finding else "no"),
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
        "robot (Experiment 1: with vs without the negotiation layer; Experiment 2 and the car "
        "task: with it vs the wizard). Difference: the first condition minus the other, "
        "per-participant measures (Section 5.6; the car task's, means over the three trials "
        "of a condition, Table 6.4). Thesis difference: from the means of Tables 5.2, 5.7 "
        "and 6.4.",
        "d: difference over the pooled SD; d_z: mean paired difference over its SD. 95% CI: "
        "of the mean paired difference over the participants (paired t).",
        f"Findings at alpha = {alpha:g}, by the thesis's one-way ANOVA: 'lower' or 'higher' "
        "(the first condition against the other) where p < alpha, else 'no difference'; the "
        "thesis's from its Appendix A p (the car task's from Section 6.6's text: no "
        "difference in any measure, p > 0.05), '-' where that p is illegible (the claims "
        "table takes the finding from the thesis's text there). Agrees: the two findings are the "
        "same; a difference in the same direction that one side finds significant and the "
        "other does not is a disagreement.",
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


def decisions_table(samples: pd.DataFrame, characters: pd.DataFrame) -> BuiltTable:
    """Where the robot's time goes, per experiment and condition: the share of session
    steps it stands at the ready pose, how often its decider names a block there (the
    model's readout; the wizard's decisions are not logged per step), how often the model's
    field holds several peaks, and the blocks and conflicts per character. It shows why a
    robot that waits leaves the person most of the blocks."""
    without = samples["condition"] == "no_negotiation"
    model = samples["model_without_layer"].where(without, samples["model_with_layer"])
    peak = samples["peak_without_layer"].where(without, samples["peak_with_layer"])
    rows, values = [], []
    for (experiment, condition), group in samples.assign(model=model, peak=peak).groupby(
        ["experiment", "condition"], sort=False
    ):
        at_ready = group["robot_state"] == "ready"
        built = characters[
            (characters["experiment"] == experiment) & (characters["condition"] == condition)
        ]
        is_model = condition != "wizard"
        picks = float((group.loc[at_ready, "model"] > 0).mean()) if is_model else np.nan
        several = float((group["model"] < 0).mean()) if is_model else np.nan
        peak_at_ready = float(group.loc[at_ready, "peak"].median()) if is_model else np.nan
        robot_blocks = float(built["blocks_robot"].mean())
        rows.append(
            {
                "Experiment": experiment,
                "Condition": CONDITION_LABELS[experiment][condition],
                "At the ready pose (share of steps)": f"{at_ready.mean():.3f}",
                "Model names a block there": "-" if not is_model else f"{picks:.3f}",
                "Field's peak at a block there (median)": "-"
                if not is_model
                else f"{peak_at_ready:+.3f}",
                "Model undecided (several peaks)": "-" if not is_model else f"{several:.3f}",
                "Blocks by the robot per character": f"{robot_blocks:.2f}",
                "Blocks per character": f"{built['blocks_total'].mean():.2f}",
                "Conflicts per character": f"{built['conflicts'].mean():.3f}",
            }
        )
        key = f"{experiment}/{condition}"
        values += [
            (key, "ready_share", float(at_ready.mean())),
            (key, "picks_at_ready", picks),
            (key, "peak_at_ready", peak_at_ready),
            (key, "robot_blocks", robot_blocks),
        ]
    notes = (
        "Steps: the architecture's samples (every 0.15 s) while a character is built. The "
        "ready pose is where the robot waits for a decision (Section 5.2); a decision of no "
        "block there is read again a second later. The model's readout is the Chapter 4 "
        "one: the block under the one supra-threshold peak, no block, or undecided. Field's "
        "peak: the highest activation of the deciding field (the layer's own field, or the "
        "integrator without the layer) at a block on the colour shortlist; the field names a "
        "block once it is above 0.",
        "The wizard (Section 5.3 protocol) decides at the ready pose as soon as the robot is "
        "there, so its robot hardly stands there; its decisions are not logged per step.",
        "In the car task a character is one trial, its seven parts the blocks, and the model "
        "is the whole architecture (with the negotiation layer).",
    )
    return BuiltTable(pd.DataFrame(rows), long_values(values), notes)
