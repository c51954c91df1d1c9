"""Which reported numbers follow from which other reported numbers (the `derived` kind).

Each ``Check`` recomputes one reported cell from other reported cells with a function
of ``analysis.consistency``; the ledger evaluates it over the rounding intervals of its
inputs. The table pairs follow the thesis: Tables 5.2 / 5.7 / 5.9 hold the means and SDs
behind Appendix A's ANOVA tables and the d of Tables 5.1 / 5.6 / 5.8.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from scipy import stats

from analysis.consistency import anova_from_summary, d_from_f, p_from_f, pooled_d
from analysis.normality import jarque_bera

Key = tuple[str, str, str]  # (table, row, column) as in data/reported/thesis_numbers.csv
N_PER_CONDITION = 40  # Sections 5.5.1-5.5.2
DF_COLUMNS, DF_ERROR = 1, 2 * N_PER_CONDITION - 2


@dataclass(frozen=True)
class Check:
    target: Key
    method: str
    inputs: tuple[Key, ...]
    func: Callable[..., float]


EXP1 = ("negotiation", "no_negotiation")
EXP2 = ("negotiation", "wizard")
OBJECTIVE_ANOVA = {
    "A.1": ("5.2", "completion_time", EXP1),
    "A.2": ("5.2", "robot_task_share", EXP1),
    "A.3": ("5.2", "conflicts", EXP1),
    "A.9": ("5.7", "completion_time", EXP2),
    "A.10": ("5.7", "robot_task_share", EXP2),
    "A.11": ("5.7", "conflicts", EXP2),
    "A.12": ("5.9", "anthropomorphism", EXP2),
    "A.13": ("5.9", "animacy", EXP2),
    "A.14": ("5.9", "likeability", EXP2),
    "A.15": ("5.9", "perceived_intelligence", EXP2),
    "A.16": ("5.9", "perceived_safety", EXP2),
}
EXP1_SUBJECTIVE_ANOVA = {
    "anthropomorphism": "A.4",
    "animacy": "A.5",
    "likeability": "A.6",
    "perceived_intelligence": "A.7",
    "perceived_safety": "A.8",
}
ANOVA_TABLES = [f"A.{i}" for i in range(1, 17)]
CELL = {"SS": "SS_", "MS": "MS_", "df": "df_"}


def _arithmetic(
    table: str, df_columns: int = DF_COLUMNS, df_error: int = DF_ERROR, groups: int = 2
) -> list[Check]:
    """ANOVA table arithmetic: Total = Columns + Error, MS = SS/df, F = MS ratio, p from F;
    degrees of freedom from the design (Appendix A: 2 groups x 40)."""
    k = lambda row, col: (table, row, col)  # noqa: E731
    n = df_columns + df_error + 1
    return [
        Check(
            k("Total", "SS"),
            "Columns SS + Error SS",
            (k("Columns", "SS"), k("Error", "SS")),
            lambda a, b: a + b,
        ),
        Check(
            k("Columns", "SS"),
            "Total SS - Error SS",
            (k("Total", "SS"), k("Error", "SS")),
            lambda t, e: t - e,
        ),
        Check(
            k("Columns", "MS"), "Columns SS / df", (k("Columns", "SS"),), lambda s: s / df_columns
        ),
        Check(k("Error", "MS"), "Error SS / df", (k("Error", "SS"),), lambda s: s / df_error),
        Check(
            k("Columns", "F"),
            "Columns MS / Error MS",
            (k("Columns", "MS"), k("Error", "MS")),
            lambda a, b: a / b,
        ),
        Check(
            k("Columns", "p"),
            f"p from F({df_columns}, {df_error})",
            (k("Columns", "F"),),
            lambda f: p_from_f(f, df_columns, df_error),
        ),
        Check(k("Columns", "df"), f"design: {groups} groups", (), lambda: df_columns),
        Check(
            k("Error", "df"), f"design: {n} observations - {groups} groups", (), lambda: df_error
        ),
        Check(k("Total", "df"), f"design: {n} observations - 1", (), lambda: n - 1),
    ]


def _from_descriptives(table: str, source: str, measure: str, conditions) -> list[Check]:
    """Appendix A cells recomputed from the means and SDs of Tables 5.2 / 5.7 / 5.9."""
    inputs = tuple((source, measure, f"{c}/{stat}") for stat in ("mean", "sd") for c in conditions)
    checks = []
    for ddof, label in ((1, "sample SD"), (0, "population SD")):

        def table_of(m1, m2, s1, s2, ddof=ddof):
            return anova_from_summary((m1, m2), (s1, s2), (N_PER_CONDITION,) * 2, sd_ddof=ddof)

        for row, col, key in (
            ("Columns", "SS", "SS_Columns"),
            ("Error", "SS", "SS_Error"),
            ("Total", "SS", "SS_Total"),
            ("Columns", "MS", "MS_Columns"),
            ("Error", "MS", "MS_Error"),
            ("Columns", "F", "F"),
            ("Columns", "p", "p"),
        ):
            checks.append(
                Check(
                    (table, row, col),
                    f"from Table {source} means and {label}s",
                    inputs,
                    lambda *v, key=key, f=table_of: f(*v)[key],
                )
            )
    return checks


def _effect_sizes() -> list[Check]:
    checks = []
    for d_table, source, conditions, measures in (
        ("5.1", "5.2", EXP1, ("robot_task_share", "completion_time", "conflicts")),
        ("5.6", "5.7", EXP2, ("robot_task_share", "completion_time", "conflicts")),
        ("5.8", "5.9", EXP2, tuple(EXP1_SUBJECTIVE_ANOVA)),
    ):
        for measure in measures:
            inputs = tuple(
                (source, measure, f"{c}/{stat}") for c in conditions for stat in ("mean", "sd")
            )
            checks.append(
                Check(
                    (d_table, measure, "cohen_d"),
                    f"pooled-SD d from Table {source}",
                    inputs,
                    lambda m1, s1, m2, s2: pooled_d(
                        m1, s1, N_PER_CONDITION, m2, s2, N_PER_CONDITION
                    ),
                )
            )
    # The most precise source of a d: the F of its Appendix A table where one is printed
    # (four to five digits, where Tables 5.2, 5.7 and 5.9 give two-decimal SDs).
    d_tables = {"5.2": "5.1", "5.7": "5.6", "5.9": "5.8"}
    for anova, (source, measure, _) in OBJECTIVE_ANOVA.items():
        checks.append(
            Check(
                (d_tables[source], measure, "cohen_d"),
                f"pooled-SD d from Table {anova}'s F",
                ((anova, "Columns", "F"),),
                lambda f: d_from_f(f, N_PER_CONDITION, N_PER_CONDITION),
            )
        )
    for measure, anova in EXP1_SUBJECTIVE_ANOVA.items():
        checks.append(
            Check(
                ("5.3", measure, "cohen_d"),
                f"pooled-SD d from Table {anova}'s F",
                ((anova, "Columns", "F"),),
                lambda f: d_from_f(f, N_PER_CONDITION, N_PER_CONDITION),
            )
        )
    checks.append(
        Check(
            ("5.3", "perceived_intelligence", "cohen_d"),
            "pooled-SD d from the text's F",
            (("text_5.8.1", "perceived_intelligence", "F"),),
            lambda f: d_from_f(f, N_PER_CONDITION, N_PER_CONDITION),
        )
    )
    return checks


def _p_of_printed_f(table: str, row: str, df1: int = DF_COLUMNS, df2: int = DF_ERROR) -> Check:
    """The p printed beside an F in the running text, from that F and its df."""
    return Check(
        (table, row, "p"),
        f"p from the text's F({df1}, {df2})",
        ((table, row, "F"),),
        lambda f: p_from_f(f, df1, df2),
    )


# Chapter 6 (car assembly): 16 participants, 6 trials, 3 per condition (Table 6.1).
CAR_PARTICIPANTS, CAR_TRIALS, CAR_TRIALS_PER_CONDITION = 16, 6, 3
CAR_CONDITIONS = ("model", "wizard")
CAR_DF = {  # the text's order ANOVAs of completion time: trial positions as groups
    "order_all": (CAR_TRIALS - 1, CAR_PARTICIPANTS * CAR_TRIALS - CAR_TRIALS),
    "order_wizard": (
        CAR_TRIALS_PER_CONDITION - 1,
        CAR_PARTICIPANTS * CAR_TRIALS_PER_CONDITION - CAR_TRIALS_PER_CONDITION,
    ),
}


def _chapter6() -> list[Check]:
    """Table 6.6's arithmetic, the text's p from its F (Section 6.6) and the text's F against
    Table 6.6 (Table 6.8's shares: _bayes_sums)."""
    df1, df2 = CAR_DF["order_wizard"]
    checks = _arithmetic("6.6", df1, df2, groups=CAR_TRIALS_PER_CONDITION)
    checks += [_p_of_printed_f("text_6.6", row, *df) for row, df in CAR_DF.items()]
    checks.append(
        Check(
            ("text_6.6", "order_wizard", "F"),
            "Table 6.6 F",
            (("6.6", "Columns", "F"),),
            lambda f: f,
        )
    )
    return checks


CAR_OBJECTIVE = ("completion_time", "robot_task_share", "conflicts")
CAR_SUBJECTIVE = ("collaboration", "interaction", "robot_perception", "acting")


def _no_difference_claims() -> list[Check]:
    """Section 6.6's "no significant difference" claims, from the printed means and SDs by a
    one-way ANOVA with the thesis's groups: Table 6.4's two conditions (16 participants'
    means of 3 trials each) and Table 6.3's six trial positions (16 each, as the text's
    F(5; 90) has them). Printed as p > 0.05."""
    checks = []
    for ddof, label in ((1, "sample SD"), (0, "population SD")):
        for measure in CAR_OBJECTIVE:
            inputs = tuple(
                ("6.4", measure, f"{c}/{stat}") for stat in ("mean", "sd") for c in CAR_CONDITIONS
            )
            checks.append(
                Check(
                    ("text_6.6", f"model_vs_wizard/{measure}", "p"),
                    f"one-way ANOVA from Table 6.4's means and {label}s, 16 per condition",
                    inputs,
                    lambda m1, m2, s1, s2, ddof=ddof: anova_from_summary(
                        (m1, m2), (s1, s2), (CAR_PARTICIPANTS,) * 2, sd_ddof=ddof
                    )["p"],
                )
            )
        for dimension in CAR_SUBJECTIVE:
            positions = [f"{dimension}/t{k}" for k in range(1, CAR_TRIALS + 1)]
            inputs = tuple(("6.3", row, stat) for stat in ("mean", "sd") for row in positions)
            checks.append(
                Check(
                    ("text_6.6", f"order/{dimension}", "p"),
                    f"one-way ANOVA from Table 6.3's means and {label}s, 6 trial positions x 16",
                    inputs,
                    lambda *v, ddof=ddof: anova_from_summary(
                        v[:CAR_TRIALS], v[CAR_TRIALS:], (CAR_PARTICIPANTS,) * CAR_TRIALS, ddof
                    )["p"],
                )
            )
    return checks


def _text() -> list[Check]:
    checks = []
    for measure, table in (
        ("completion_time", "A.1"),
        ("robot_task_share", "A.2"),
        ("conflicts", "A.3"),
    ):
        checks.append(
            Check(
                ("text_5.8.1", measure, "F"),
                f"Table {table} F",
                ((table, "Columns", "F"),),
                lambda f: f,
            )
        )
    for measure in (
        "completion_time",
        "conflicts",
        "robot_task_share",
        "anthropomorphism",
        "perceived_intelligence",
    ):
        checks.append(_p_of_printed_f("text_5.8.1", measure))
    checks.append(
        Check(
            ("text_5.8.1", "anthropomorphism", "F"),
            "Table A.4 (Total SS - Error SS) / Error MS",
            (("A.4", "Total", "SS"), ("A.4", "Error", "SS"), ("A.4", "Error", "MS")),
            lambda t, e, ms: (t - e) / ms,
        )
    )
    for cond in ("no_negotiation", "negotiation"):
        row = f"time_per_block_{cond}"
        inputs = tuple(
            ("text_5.9", f"{row}/{w}", s) for s in ("mean", "sd") for w in ("first", "last")
        )
        checks.append(
            Check(
                ("text_5.9", row, "F"),
                "from the text's means and SDs, 40 per group",
                inputs,
                lambda m1, m2, s1, s2: anova_from_summary((m1, m2), (s1, s2), (40, 40))["F"],
            )
        )
        checks.append(_p_of_printed_f("text_5.9", row))
    return checks


# The counts of participants with 0, 1 and 2 conflicts in Experiment 2 are pinned down
# jointly by Table 5.13's three z values (analysis.consistency.counts_from_z_categories).
PINNED_CONFLICTS = {"negotiation": {0: 24, 1: 10, 2: 6}, "wizard": {0: 25, 1: 12, 2: 3}}


def _pinned(condition: str) -> list[float]:
    return [float(k) for k, v in PINNED_CONFLICTS[condition].items() for _ in range(v)]


def _conflict_counts() -> list[Check]:
    checks = []
    for cond in EXP2:
        values = np.array(_pinned(cond))
        checks += [
            Check(
                ("5.7", "conflicts", f"{cond}/mean"),
                "from the counts Table 5.13's z values pin",
                (),
                lambda v=values: float(v.mean()),
            ),
            Check(
                ("5.7", "conflicts", f"{cond}/sd"),
                "sample SD of the counts Table 5.13's z values pin",
                (),
                lambda v=values: float(v.std(ddof=1)),
            ),
            Check(
                ("5.7", "conflicts", f"{cond}/sd"),
                "population SD of the counts Table 5.13's z values pin",
                (),
                lambda v=values: float(v.std(ddof=0)),
            ),
            Check(
                ("5.6", f"conflicts/{cond}", "jb_p"),
                "MATLAB-style JB p of the counts Table 5.13's z values pin",
                (),
                lambda v=values: jarque_bera(v).p_matlab,
            ),
        ]
    for category in ("no_conflicts", "one_conflict", "two_conflicts"):
        checks.append(
            Check(
                ("5.13", category, "p"),
                "upper-tail p of the reported z",
                (("5.13", category, "z"),),
                lambda z: float(stats.norm.sf(z)),
            )
        )
    # Not checked: the z values from the pinned counts (Eq 5.1). The counts were solved from
    # those very z values, so agreement could not fail; the counts are the z values' input
    # to the checks of Tables 5.6 and 5.7 above, which they can fail.
    return checks


INTERVIEW_COUNTS = {
    ("text_5.8.1", "Q2"): ("negotiation", "no_negotiation"),
    ("text_5.8.1", "Q3"): (
        "negotiation",
        "no_difference",
        "no_negotiation_faster",
        "no_negotiation_unpredictable",
    ),
    ("text_5.8.2", "Q2"): ("wizard", "negotiation", "no_preference"),
    ("text_5.8.2", "Q3"): ("negotiation", "wizard", "no_difference"),
}


def _interview_counts() -> list[Check]:
    """Every participant answered each question once: a count is 40 minus the others."""
    checks = []
    for (table, question), codes in INTERVIEW_COUNTS.items():
        for code in codes:
            others = tuple((table, question, f"{c}/count") for c in codes if c != code)
            checks.append(
                Check(
                    (table, question, f"{code}/count"),
                    "40 participants minus the other answers",
                    others,
                    lambda *v: N_PER_CONDITION - sum(v),
                )
            )
    return checks


# Section 5.9 crosses the interviews' Q2 (preference) with Q3 (more human-like): the size of
# each preference group it names is Q2's count of that answer (Sections 5.8.1-5.8.2).
PREFERENCE_GROUPS = {
    "exp1_prefer_negotiation": ("text_5.8.1", "negotiation"),
    "exp1_prefer_no_negotiation": ("text_5.8.1", "no_negotiation"),
    "exp2_prefer_wizard": ("text_5.8.2", "wizard"),
    "exp2_prefer_negotiation": ("text_5.8.2", "negotiation"),
    "exp2_no_preference": ("text_5.8.2", "no_preference"),
}


def _interview_crosstab() -> list[Check]:
    """The group sizes Section 5.9 states against Q2's counts, and its 'total of 25' who
    preferred the condition they found more human-like against the two groups it sums."""
    checks = [
        Check(
            ("text_5.9", group, "all/count"),
            f"Q2's count of '{answer}' (Section {table.removeprefix('text_')})",
            ((table, "Q2", f"{answer}/count"),),
            lambda n: n,
        )
        for group, (table, answer) in PREFERENCE_GROUPS.items()
    ]
    checks.append(
        Check(
            ("text_5.9", "exp2_preferred_the_more_human_like", "all/count"),
            "the text's 16 (wizard) + 11 (model) who preferred the one they found human-like",
            (
                ("text_5.9", "exp2_prefer_wizard", "human_like_wizard/count"),
                ("text_5.9", "exp2_prefer_negotiation", "human_like_negotiation/count"),
            ),
            lambda wizard, model: wizard + model,
        )
    )
    return checks


BAYES_TABLES = {
    "5.10": ("robot_task_share", "completion_time", "conflicts"),
    "5.11": (
        "anthropomorphism",
        "animacy",
        "likeability",
        "perceived_intelligence",
        "perceived_safety",
    ),
    "6.8": ("robot_task_share", "completion_time", "conflicts"),
}


def _bayes_sums() -> list[Check]:
    """A Bayesian comparison's three probabilities (either side better, or the difference
    inside the ROPE) partition the posterior: the middle one is 1 minus the other two."""
    return [
        Check(
            (table, measure, "negligible"),
            "1 minus the two tails printed beside it",
            ((table, measure, "model_better"), (table, measure, "human_better")),
            lambda model, human: 1.0 - model - human,
        )
        for table, measures in BAYES_TABLES.items()
        for measure in measures
    ]


WORD_TABLES = {"A.18": "text_5.8.1_nvivo", "A.19": "text_5.8.2_nvivo"}  # Exp 1, Exp 2


def word_checks(reported) -> list[Check]:
    """The NVivo word counts (Tables A.18-A.19, Section 5.8.2): each printed length is its
    word's letters; the shortest legible length against the text's "more than k letters";
    and Section 5.8.2's "faster/quicker" (21) as its "faster" (15) plus "quicker" (6)."""
    out = []
    for table, criterion in WORD_TABLES.items():
        printed = reported[
            (reported.table == table) & (reported.column == "length/count") & reported.value.notna()
        ]
        lengths = tuple((table, w, "length/count") for w in sorted(printed.row))
        out += [
            Check(key, "letters of the word", (), lambda w=key[1]: float(len(w))) for key in lengths
        ]
        out.append(
            Check(
                (criterion, "word_frequency_query", "min_length/count"),
                f"shortest word Table {table} prints",
                lengths,
                lambda *v: min(v),
            )
        )
    out.append(
        Check(
            ("text_5.8.2_nvivo", "positive/wizard/faster or quicker", "mentions/count"),
            "the text's 'faster' plus 'quicker'",
            tuple(
                ("text_5.8.2_nvivo", f"words/wizard/{w}", "mentions/count")
                for w in ("faster", "quicker")
            ),
            lambda faster, quicker: faster + quicker,
        )
    )
    return out


def checks() -> list[Check]:
    """Every derived check of the thesis's Chapter 5, Chapter 6 and Appendix A numbers."""
    out = []
    for table in ANOVA_TABLES:
        out += _arithmetic(table)
    for table, (source, measure, conditions) in OBJECTIVE_ANOVA.items():
        out += _from_descriptives(table, source, measure, conditions)
    return (
        out
        + _effect_sizes()
        + _text()
        + _conflict_counts()
        + _interview_counts()
        + _interview_crosstab()
        + _bayes_sums()
        + _chapter6()
        + _no_difference_claims()
    )
