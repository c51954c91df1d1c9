"""Builders of Chapter 5's tables from per-participant measures and interviews (Tables
5.1-5.9, 5.12-5.14, the within-subject and time-per-block tables); Tables 6.2 and 6.4
reuse `descriptives`.

Each has the signature of ``pipeline.exhibits.build``'s builders: (data, experiment,
measures, alpha, **options) -> BuiltTable. Builders that print numbers take ``precision``,
the format spec of each printed quantity as the registry states it.
"""

from __future__ import annotations

from collections.abc import Mapping

import pandas as pd

from analysis import anova1, cohens_d, cohens_dz, difference_of_proportions, jarque_bera
from analysis.within_subject import holm, paired_comparison
from pipeline.constants import CONDITION_LABELS, HRC_CONDITIONS, MEASURE_LABELS
from pipeline.exhibits.table import (
    BuiltTable,
    format_p,
    formatted,
    long_values,
    mean_and_sd,
    spec_for,
)
from pipeline.measures.hrc import paired_values

JB_COLUMNS = ("JB test H", "JB test p", "JB statistic", "p (chi-square)")


# Tables 5.1-5.8's columns, then those the thesis does not print
NORMALITY_COLUMNS = [
    "Measure",
    "Condition",
    "JB test H",
    "JB test p",
    "Cohen d effect size",
    "JB statistic",
    "p (chi-square)",
    "d (signed)",
    "d_z (paired)",
]


def normality_effect(
    measures: pd.DataFrame,
    experiment: str,
    items: list[str],
    alpha: float,
    precision: Mapping[str, str],
) -> BuiltTable:
    """Tables 5.1, 5.3, 5.6, 5.8: JB H and p per condition, Cohen's d per measure."""
    labels = CONDITION_LABELS[experiment]
    rows, records, undefined = [], [], []
    for measure in items:
        wide = paired_values(measures, experiment, measure)
        first, second = (wide[c].to_numpy() for c in wide.columns)
        d, dz = cohens_d(first, second), cohens_dz(first, second)
        records.append((measure, "cohen_d", abs(d.value)))
        effect = {  # printed once per measure, on its first condition's row
            "Cohen d effect size": formatted(abs(d.value), precision, "cohen_d"),
            "d (signed)": formatted(d.value, precision, "d_signed"),
            "d_z (paired)": formatted(dz.value, precision, "d_z"),
        }
        for k, condition in enumerate(wide.columns):
            try:
                jb = jarque_bera(wide[condition].to_numpy(), alpha=alpha)
            except ValueError as err:  # a constant sample: n/a with the reason, not a crash
                undefined.append(f"{MEASURE_LABELS[measure]}, {labels[condition]}: {err}")
                cells = dict.fromkeys(JB_COLUMNS, "n/a")
            else:
                records += [
                    (f"{measure}/{condition}", "jb_h", jb.h),
                    (f"{measure}/{condition}", "jb_p", jb.p_matlab),
                ]
                cells = {
                    "JB test H": formatted(jb.h, precision, "jb_h"),
                    "JB test p": format_p(jb.p_matlab, jb.p_bound, spec_for(precision, "jb_p")),
                    "JB statistic": formatted(jb.statistic, precision, "jb_statistic"),
                    "p (chi-square)": formatted(jb.p_chi2, precision, "jb_p_chi2"),
                }
            rows.append(
                {
                    "Measure": MEASURE_LABELS[measure] if k == 0 else "",
                    "Condition": labels[condition],
                }
                | cells
                | (effect if k == 0 else dict.fromkeys(effect, ""))
            )
    names = list(labels.values())
    notes = (
        f"JB p is MATLAB-jbtest-compatible (interpolated Monte-Carlo critical values, clamped to "
        f"[0.001, 0.5]); H = 1 rejects normality at alpha = {alpha}. 'p (chi-square)' is the "
        "asymptotic p.",
        f"Cohen d effect size: |d| with the pooled SD (n-1 weights); 'd (signed)' is "
        f"{names[0]} minus {names[1]}; d_z divides the mean paired difference by its SD.",
    )
    if undefined:
        notes += ("Not computable (n/a): " + "; ".join(undefined) + ".",)
    return BuiltTable(pd.DataFrame(rows, columns=NORMALITY_COLUMNS), long_values(records), notes)


def descriptives(
    measures: pd.DataFrame,
    experiment: str,
    items: list[str],
    alpha: float,
    precision: Mapping[str, Mapping[str, str]],
) -> BuiltTable:
    """Tables 5.2, 5.4, 5.7, 5.9, 6.2, 6.4: mean (STD=sd) per measure and condition."""
    labels = CONDITION_LABELS[experiment]
    rows, records = [], []
    for measure in items:
        wide = paired_values(measures, experiment, measure)
        row = {"Measure": MEASURE_LABELS[measure]}
        for condition in wide.columns:
            mean, sd = wide[condition].mean(), wide[condition].std(ddof=1)
            records += [(measure, f"{condition}/mean", mean), (measure, f"{condition}/sd", sd)]
            row[labels[condition]] = mean_and_sd(mean, sd, precision, measure)
        rows.append(row)
    notes = (f"Per-participant values, n = {len(wide)} per condition; STD with n-1.",)
    return BuiltTable(pd.DataFrame(rows), long_values(records), notes)


def _codes_label(experiment: str, code: str) -> str:
    labels = {
        **CONDITION_LABELS[experiment],
        "no_preference": "No preference",
        "no_difference": "No difference",
        "unreported": "Not reported",
    }
    return labels.get(code, code)


def interview_crosstab(
    interviews: pd.DataFrame, experiment: str, items: list[str], alpha: float
) -> BuiltTable:
    """Preference (Q2) by more-like-a-human-partner (Q3) answers, with margins (Section 5.8)."""
    rows = interviews[interviews["experiment"] == experiment]
    q2 = rows[rows["question"] == "Q2"].set_index("participant")["code"]
    q3 = rows[rows["question"] == "Q3"].set_index("participant")["code"]
    table = pd.crosstab(q2, q3.reindex(q2.index), margins=True, margins_name="Total")
    records = [("Q2", f"{code}/count", float(n)) for code, n in q2.value_counts().items()]
    records += [("Q3", f"{code}/count", float(n)) for code, n in q3.value_counts().items()]
    records += _crosstab_records(table.drop(index="Total", columns="Total"), experiment)
    display = table.rename(
        index=lambda c: _codes_label(experiment, c), columns=lambda c: _codes_label(experiment, c)
    )
    display = (
        display.astype(str)
        .reset_index()
        .rename(columns={"code": "Preferred (Q2) \\ More human-like (Q3)"})
    )
    display.columns.name = None
    notes = (
        f"Counts of participants, n = {len(q2)}. Rows: Q2 'Which condition did you prefer?'; "
        "columns: Q3 'Which condition was more like working with a human partner?'.",
    )
    return BuiltTable(display, long_values(records), notes)


def _crosstab_records(table: pd.DataFrame, experiment: str) -> list[tuple[str, str, float]]:
    """The Q2-by-Q3 cells as Section 5.9 states them (keys of data/reported, text_5.9): per
    preference group its size and its Q3 answers, and how many preferred the condition they
    found more human-like (the diagonal)."""
    records = []
    for q2, cells in table.iterrows():
        group = (
            f"{experiment}_no_preference" if q2 == "no_preference" else f"{experiment}_prefer_{q2}"
        )
        records.append((group, "all/count", float(cells.sum())))
        records += [(group, f"human_like_{q3}/count", float(n)) for q3, n in cells.items()]
    diagonal = sum(table.loc[c, c] for c in table.index if c in table.columns)
    records.append((f"{experiment}_preferred_the_more_human_like", "all/count", float(diagonal)))
    return records


ATTITUDE_COLUMNS = ("Mixed", "Negative", "Neutral", "Positive")  # Table 5.14's A-D


def attitudes(
    interviews: pd.DataFrame, experiment: str, items: list[str], alpha: float
) -> BuiltTable:
    """Tables 5.5 and 5.14: how often each condition was described with each attitude (Q1)."""
    rows = interviews[(interviews["experiment"] == experiment) & (interviews["question"] == "Q1")]
    table = pd.crosstab(rows["condition"], rows["code"]).reindex(
        index=list(HRC_CONDITIONS[experiment]), columns=list(ATTITUDE_COLUMNS), fill_value=0
    )
    records = [(c, a, float(table.loc[c, a])) for c in table.index for a in table.columns]
    display = table.rename(index=CONDITION_LABELS[experiment]).astype(str).reset_index()
    display.columns = [
        "Condition",
        *[f"{chr(65 + i)}: {a}" for i, a in enumerate(ATTITUDE_COLUMNS)],
    ]
    notes = (
        "Q1 answers coded Positive, Negative, Mixed or Neutral, one code per participant "
        "and condition (Section 5.8).",
    )
    return BuiltTable(display, long_values(records), notes)


CONFLICT_CATEGORIES = {0: "no_conflicts", 1: "one_conflict", 2: "two_conflicts"}


CONFLICT_LABELS = {
    "no_conflicts": "no conflicts",
    "one_conflict": "one conflict",
    "two_conflicts": "two conflicts",
}


def _conflict_counts(measures: pd.DataFrame, experiment: str) -> pd.DataFrame:
    """Participants per condition with 0, 1, 2 conflicts (more than 2 counted apart)."""
    wide = paired_values(measures, experiment, "conflicts")
    counts = {c: wide[c].value_counts() for c in wide.columns}
    frame = pd.DataFrame(
        {c: [int(counts[c].get(k, 0)) for k in CONFLICT_CATEGORIES] for c in wide.columns},
        index=list(CONFLICT_CATEGORIES.values()),
    )
    more = {c: int((wide[c] > max(CONFLICT_CATEGORIES)).sum()) for c in wide.columns}
    if any(more.values()):
        frame.loc["more_conflicts"] = more
    return frame


def conflict_counts(
    measures: pd.DataFrame, experiment: str, items: list[str], alpha: float
) -> BuiltTable:
    """Table 5.12: number of participants per condition with no, one and two conflicts."""
    frame = _conflict_counts(measures, experiment)
    labels = CONDITION_LABELS[experiment]
    records = [
        (row, f"{c}/count", float(frame.loc[row, c])) for row in frame.index for c in frame.columns
    ]
    display = (
        frame.rename(index=lambda r: CONFLICT_LABELS.get(r, "more than two"), columns=labels)
        .astype(str)
        .reset_index()
    )
    display = display.rename(columns={"index": "Number of conflicts"})
    notes = (
        f"Participants per condition (n = {int(frame.iloc[:, 0].sum())}); each participant "
        "counted once per condition by the conflicts over the whole session.",
    )
    return BuiltTable(display, long_values(records), notes)


def conflict_proportions(
    measures: pd.DataFrame,
    experiment: str,
    items: list[str],
    alpha: float,
    precision: Mapping[str, str],
) -> BuiltTable:
    """Table 5.13: difference-of-proportion z (Eq 5.1-5.2) per conflict count, with the
    upper-tail p the thesis prints and the two-sided p."""
    frame = _conflict_counts(measures, experiment)
    first, second = frame.columns
    n1, n2 = int(frame[first].sum()), int(frame[second].sum())
    rows, records, undefined = [], [], []
    for category in frame.index:
        counts = int(frame.loc[category, first]), int(frame.loc[category, second])
        try:
            test = difference_of_proportions(counts[0], n1, counts[1], n2)
        except ValueError as err:  # a degenerate cell: n/a with the reason, not a crash
            label = CONFLICT_LABELS.get(category, "more than two")
            undefined.append(f"{label}: {err} ({counts[0]}/{n1} and {counts[1]}/{n2})")
            rows.append(
                {"Number of Conflicts": label, "z": "n/a", "p": "n/a", "p (two-sided)": "n/a"}
            )
            continue
        records += [(category, "z", test.z), (category, "p", test.p_upper)]
        rows.append(
            {
                "Number of Conflicts": CONFLICT_LABELS.get(category, "more than two"),
                "z": formatted(test.z, precision, "z"),
                "p": formatted(test.p_upper, precision, "p"),
                "p (two-sided)": formatted(test.p_two_sided, precision, "p_two_sided"),
            }
        )
    labels = CONDITION_LABELS[experiment]
    notes = (
        f"z compares the share of {labels[first]} participants with that number of conflicts "
        f"with the share of {labels[second]} participants; p = P(Z > z), one-sided upper "
        "tail as the thesis prints; the two-sided p is 2 P(Z > |z|).",
    )
    if undefined:
        notes += ("Not computable (n/a): " + "; ".join(undefined) + ".",)
    return BuiltTable(pd.DataFrame(rows), long_values(records), notes)


def within_subject(
    measures: pd.DataFrame,
    experiment: str,
    items: list[str],
    alpha: float,
    equivalence_bounds: Mapping[str, float],
    precision: Mapping[str, str],
) -> BuiltTable:
    """The thesis's test beside what the within-subject design calls for, per measure:
    paired t (Holm-corrected across the measures), Wilcoxon signed-rank, repeated-measures
    ANOVA, and a paired TOST equivalence test with bounds in raw units."""
    results = {}
    for measure in items:
        wide = paired_values(measures, experiment, measure)
        first, second = (wide[c].to_numpy() for c in wide.columns)
        results[measure] = paired_comparison(first, second, equivalence_bounds[measure])
    holm_p = dict(zip(results, holm([r.t_p for r in results.values()]), strict=True))
    rows, records = [], []

    for measure, r in results.items():
        records += [(measure, k, getattr(r, k)) for k in ("anova_f", "anova_p", "t", "t_p", "rm_f")]
        records.append((measure, "t_p_holm", float(holm_p[measure])))
        rows.append(
            {
                "Measure": MEASURE_LABELS[measure],
                "Difference": formatted(r.mean_difference, precision, "mean_difference"),
                f"ANOVA F(1, {2 * r.n - 2})": formatted(r.anova_f, precision, "anova_f"),
                "p (ANOVA)": formatted(r.anova_p, precision, "anova_p"),
                f"paired t({r.n - 1})": formatted(r.t, precision, "t"),
                "p (paired t)": formatted(r.t_p, precision, "t_p"),
                "p (Holm)": formatted(holm_p[measure], precision, "t_p_holm"),
                "Wilcoxon W": formatted(r.wilcoxon_w, precision, "wilcoxon_w"),
                "p (Wilcoxon)": formatted(r.wilcoxon_p, precision, "wilcoxon_p"),
                f"RM-ANOVA F(1, {r.n - 1})": formatted(r.rm_f, precision, "rm_f"),
                "p (RM-ANOVA)": formatted(r.rm_p, precision, "rm_p"),
                "TOST bound": "+-" + formatted(r.tost_bound, precision, "tost_bound"),
                "p (TOST)": formatted(r.tost_p, precision, "tost_p"),
            }
        )
    labels = list(CONDITION_LABELS[experiment].values())
    notes = (
        f"Difference = {labels[0]} minus {labels[1]}, per participant. The thesis's test is the "
        "one-way ANOVA treating the conditions as independent groups; the paired tests use each "
        "participant as their own control.",
        "Holm correction across the measures of this table (paired t). TOST: both one-sided "
        "paired t tests against the bounds; p < alpha supports equivalence within the bound. "
        "Bounds are this project's smallest differences of interest (pipeline/registry.yaml), "
        "not the thesis's.",
    )
    return BuiltTable(pd.DataFrame(rows), long_values(records), notes)


def time_per_block(
    characters: pd.DataFrame,
    experiment: str,
    items: list[str],
    alpha: float,
    precision: Mapping[str, str],
) -> BuiltTable:
    """Section 5.9: time per block of the first and the last character of each session, per
    condition, and the one-way ANOVA between them (the text's F = 7.16 and 1.37)."""
    rows = characters[characters["experiment"] == experiment]
    last = rows["character_order"].max()
    per_block = rows.assign(value=rows["time_s"] / rows["blocks_total"])
    out, records = [], []
    for condition in HRC_CONDITIONS[experiment]:
        mine = per_block[per_block["condition"] == condition]
        first = mine[mine["character_order"] == 1]["value"].to_numpy()
        final = mine[mine["character_order"] == last]["value"].to_numpy()
        table = anova1({"first": first, "last": final})
        key = f"time_per_block_{condition}"
        records += [
            (f"{key}/first", "mean", first.mean()),
            (f"{key}/first", "sd", first.std(ddof=1)),
            (f"{key}/last", "mean", final.mean()),
            (f"{key}/last", "sd", final.std(ddof=1)),
            (key, "F", table.f),
            (key, "p", table.p),
        ]
        out.append(
            {
                "Condition": CONDITION_LABELS[experiment][condition],
                "First character (s/block)": mean_and_sd(
                    first.mean(), first.std(ddof=1), precision, "time_per_block"
                ),
                "Last character (s/block)": mean_and_sd(
                    final.mean(), final.std(ddof=1), precision, "time_per_block"
                ),
                f"F(1, {table.df_error})": formatted(table.f, precision, "F"),
                "p": formatted(table.p, precision, "p"),
            }
        )
    notes = (
        "Character time divided by its number of blocks; first and last character of each "
        "session; one-way ANOVA of first vs last as independent groups, as the text does.",
    )
    return BuiltTable(pd.DataFrame(out), long_values(records), notes)
