"""The reproduction ledger: every reported number beside what recomputes it, and how.

Kinds (docs/ledger.md): ``derived`` from the thesis's own other numbers (each
check evaluated over the rounding intervals of its inputs, like statcheck); ``data`` from
the input data; ``by-construction`` where the synthetic cohort was calibrated to it;
``setting`` for a value copied from the config (never a match of any kind); ``design``
for a row whose recomputed value the study's design alone fixes (a degree of freedom, a
word's letters), which therefore cannot fail on data calibrated to that design (the
``DESIGN_*`` rules below decide it, not a hand-made list). A derived or design number is
internally inconsistent when no check that recomputes it agrees.
"""

from __future__ import annotations

from itertools import product

import numpy as np
import pandas as pd

from analysis.consistency import implied_correlation
from analysis.granularity import PrintedSummary, check_mean_sd
from pipeline.reproduction import bayes_conventions, external
from pipeline.reproduction import claims as claims_module
from pipeline.reproduction.derived import (
    DF_ERROR,
    EXP1,
    EXP1_SUBJECTIVE_ANOVA,
    EXP2,
    Check,
    checks,
    word_checks,
)
from pipeline.reproduction.match import TRUNCATED_TABLES, agrees, by_truncation, tolerance

DZ_SOURCES = (
    ("5.1", "5.2", EXP1, ("robot_task_share", "completion_time", "conflicts")),
    ("5.6", "5.7", EXP2, ("robot_task_share", "completion_time", "conflicts")),
    ("5.8", "5.9", EXP2, tuple(EXP1_SUBJECTIVE_ANOVA)),
)
# Printed means and SDs of values on a grid: (table, row, mean and SD columns, n, values
# per unit). Conflicts are whole counts per participant (Sections 5.5.1-5.5.2: 40 per
# condition; the text of 5.9: the 12 who had no negotiation first); Table 6.4's are each
# participant's mean over 3 trials, 16 participants (Section 6.4).
GRID_SUMMARIES = (
    ("5.2", "conflicts", "negotiation/mean", "negotiation/sd", 40, 1),
    ("5.2", "conflicts", "no_negotiation/mean", "no_negotiation/sd", 40, 1),
    ("5.7", "conflicts", "negotiation/mean", "negotiation/sd", 40, 1),
    ("5.7", "conflicts", "wizard/mean", "wizard/sd", 40, 1),
    ("text_5.9", "conflicts_first_trial_no_negotiation", "mean", "sd", 12, 1),
    ("6.4", "conflicts", "model/mean", "model/sd", 16, 3),
    ("6.4", "conflicts", "wizard/mean", "wizard/sd", 16, 3),
)
# A row is `design` when its value follows from the design alone: a data row of these
# columns (a df counts participants and groups, which the input's design sets), a derived
# check whose method starts so (the design's df; a word's letters against its length).
DESIGN_COLUMNS = ("df",)
DESIGN_METHODS = ("design:", "letters of the word")
TRUNCATION_NOTE = "; matches as truncated (the thesis cuts this table's digits)"
INTERNAL_KINDS = ("derived", "design")  # kinds that judge the thesis's numbers by each other
COLUMNS = [
    "table",
    "row",
    "column",
    "printed",
    "status",
    "reported",
    "tolerance",
    "kind",
    "input",
    "method",
    "recomputed",
    "low",
    "high",
    "difference",
    "verdict",
]


def _readable(reported: pd.DataFrame) -> dict[tuple, tuple[float, float]]:
    """(table, row, column) -> (value, half unit of printed precision) for readable cells."""
    out = {}
    for r in reported.itertuples(index=False):
        if not pd.isna(r.value):
            tol = tolerance(r.printed, r.status, r.value, r.column)
            out[(r.table, r.row, r.column)] = (float(r.value), tol)
    return out


def evaluate(check: Check, known: dict) -> tuple[float, float, float] | None:
    """Central value and the [low, high] range over the corners of the inputs' rounding
    intervals; None when an input cannot be read."""
    if any(k not in known for k in check.inputs):
        return None
    values = [known[k][0] for k in check.inputs]
    central = float(check.func(*values))
    corners = [
        float(
            check.func(
                *(v + s * known[k][1] for v, s, k in zip(values, signs, check.inputs, strict=True))
            )
        )
        for signs in product((-1, 1), repeat=len(values))
    ]
    return central, min(corners + [central]), max(corners + [central])


def derived_rows(reported: pd.DataFrame) -> pd.DataFrame:
    known = _readable(reported)
    meta = reported.set_index(["table", "row", "column"])
    rows = []
    for check in checks() + word_checks(reported):
        if check.target not in known or check.target in check.inputs:
            continue
        result = evaluate(check, known)
        if result is None:
            continue
        central, low, high = result
        value, tol = known[check.target]
        r = meta.loc[check.target]
        matched = agrees(value, r.printed, check.target[2], r.bound, tol, low, high)
        cut = not matched and by_truncation(check.target[0], value, tol, low, high)
        rows.append(
            {
                "table": check.target[0],
                "row": check.target[1],
                "column": check.target[2],
                "printed": r.printed,
                "status": r.status,
                "reported": value,
                "tolerance": tol,
                "kind": "derived",
                "method": check.method + (TRUNCATION_NOTE if cut else ""),
                "recomputed": central,
                "low": low,
                "high": high,
                "difference": central - value,
                "verdict": "match" if matched or cut else "differs",
            }
        )
    return pd.DataFrame(rows, columns=COLUMNS)


def data_rows(comparisons: pd.DataFrame) -> pd.DataFrame:
    """The per-table comparisons with the input data, in the ledger's columns."""
    truncated = comparisons.get("truncated", pd.Series(False, index=comparisons.index))
    method = np.where(
        truncated.fillna(False).astype(bool),
        "recomputed from the input data" + TRUNCATION_NOTE,
        "recomputed from the input data",
    )
    frame = comparisons.assign(method=method, low=np.nan, high=np.nan)
    return frame.reindex(columns=COLUMNS)


def build(reported: pd.DataFrame, comparisons: pd.DataFrame) -> pd.DataFrame:
    """Ledger rows for every reported number: derived checks, then data comparisons;
    numbers nothing recomputes appear once with verdict not-recomputed or not-reported."""
    frames = [derived_rows(reported), data_rows(comparisons)]
    ledger = with_design_kind(pd.concat([f for f in frames if not f.empty], ignore_index=True))
    covered = set(zip(ledger.table, ledger.row, ledger.column, strict=True))
    rest = []
    for r in reported.itertuples(index=False):
        if (r.table, r.row, r.column) not in covered:
            rest.append(
                {
                    "table": r.table,
                    "row": r.row,
                    "column": r.column,
                    "printed": r.printed,
                    "status": r.status,
                    "reported": r.value,
                    "tolerance": (
                        np.nan
                        if pd.isna(r.value)
                        else tolerance(r.printed, r.status, r.value, r.column)
                    ),
                    "kind": "none",
                    "verdict": "not-reported" if pd.isna(r.value) else "not-recomputed",
                }
            )
    if rest:
        ledger = pd.concat([ledger, pd.DataFrame(rest, columns=COLUMNS)], ignore_index=True)
    order = {t: i for i, t in enumerate(dict.fromkeys(reported.table))}
    ledger["_order"] = ledger.table.map(order)
    return (
        ledger.sort_values(["_order", "row", "column", "kind", "method"], kind="stable")
        .drop(columns="_order")
        .reset_index(drop=True)
    )


def with_design_kind(rows: pd.DataFrame) -> pd.DataFrame:
    """Rows the design alone fixes moved to kind `design` (DESIGN_COLUMNS, DESIGN_METHODS)."""
    data_design = (rows.kind == "data") & rows.column.isin(DESIGN_COLUMNS)
    derived_design = (rows.kind == "derived") & rows.method.fillna("").str.startswith(
        DESIGN_METHODS
    )
    return rows.assign(kind=rows.kind.mask(data_design | derived_design, "design"))


def inconsistencies(ledger: pd.DataFrame) -> pd.DataFrame:
    """Numbers no derived or design check reproduces, with the closest check as the reason."""
    derived = ledger[ledger.kind.isin(INTERNAL_KINDS)]
    keys = ["table", "row", "column"]
    ok = derived[derived.verdict == "match"][keys].drop_duplicates()
    bad = derived.merge(ok, on=keys, how="left", indicator=True)
    bad = bad[bad["_merge"] == "left_only"].drop(columns="_merge")
    if bad.empty:
        return bad
    bad = bad.assign(gap=(bad.recomputed - bad.reported).abs())
    closest = bad.sort_values("gap", kind="stable").groupby(keys, sort=False).head(1)
    order = {k: i for i, k in enumerate(zip(ledger.table, ledger.row, ledger.column, strict=True))}
    closest = closest.assign(
        _order=[order[k] for k in zip(closest.table, closest.row, closest.column, strict=True)]
    ).sort_values("_order")
    reason = closest.apply(
        lambda r: (
            f"{r.method} gives {r.recomputed:.6g} (range {r.low:.6g} to {r.high:.6g}); "
            f"printed {r.printed}"
        ),
        axis=1,
    )
    return closest.assign(reason=reason)[[*keys, "printed", "reason"]].reset_index(drop=True)


def summary(ledger: pd.DataFrame) -> pd.DataFrame:
    """Numbers per kind and verdict; a number counts once per kind (match if any method of
    that kind matches)."""
    keys = ["table", "row", "column", "kind"]
    best = (
        ledger.assign(ok=ledger.verdict == "match")
        .groupby(keys, sort=False)
        .agg(ok=("ok", "any"), verdict=("verdict", "first"))
    )
    best["verdict"] = np.where(best.ok, "match", best.verdict)
    return best.reset_index().groupby(["kind", "verdict"]).size().unstack(fill_value=0)


def contradicted(ledger: pd.DataFrame) -> pd.DataFrame:
    """Numbers some derived check reproduces while another contradicts (e.g. an F that is
    its own table's MS ratio but not what Table 5.2's SDs give)."""
    derived = ledger[ledger.kind.isin(INTERNAL_KINDS)]
    keys = ["table", "row", "column"]
    ok = derived[derived.verdict == "match"][keys].drop_duplicates()
    failing = derived[derived.verdict == "differs"].merge(ok, on=keys)
    grouped = failing.groupby([*keys, "printed"], sort=False)
    return (
        grouped.apply(
            lambda g: "; ".join(
                f"{m} gives {v:.6g}" for m, v in zip(g.method, g.recomputed, strict=True)
            ),
            include_groups=False,
        )
        .rename("contradicting checks")
        .reset_index()
    )


def markdown(ledger: pd.DataFrame, data_label: str, claims: pd.DataFrame | None = None) -> str:
    """ledger.md: the claims' verdicts, the summary, the inconsistencies with reasons, then
    every row."""
    counts = summary(ledger).reset_index()
    inconsistent = inconsistencies(ledger)
    partly = contradicted(ledger)
    shown = ledger.assign(
        recomputed=ledger.recomputed.map(lambda v: "" if pd.isna(v) else f"{v:.6g}"),
        interval=[
            "" if pd.isna(lo) else f"{lo:.6g} to {hi:.6g}"
            for lo, hi in zip(ledger.low, ledger.high, strict=True)
        ],
    )
    lines = [
        "# Reproduction ledger: Chapters 4-6 and Appendix A",
        "",
        f"Data: {data_label}. Every number the thesis prints "
        "(data/reported/thesis_numbers.csv) beside what recomputes it. Kinds: `derived` = "
        "from the thesis's own other numbers, over the rounding intervals of the inputs "
        "(evidence about the thesis itself); `data` = from the input data "
        "(evidence only when the data is real); `by-construction` = the synthetic "
        "cohort was calibrated to it (no evidence); `setting` = a value the config sets, "
        "printed beside the thesis's (no evidence, never a match); `none` = nothing "
        "recomputes it yet; `design` = fixed by the study's design alone (a df, a word's "
        "letters): it can contradict the thesis but is no evidence for it. A number "
        "counts once per kind, as a match if any method of that kind matches. Tables the "
        "thesis prints by cutting digits, whose numbers match as truncated too (the method "
        "says so): " + "; ".join(f"Table {t}: {why}" for t, why in TRUNCATED_TABLES.items()) + ".",
        "",
        *_claims_section(claims),
        "## Summary",
        "",
        counts.to_markdown(index=False),
        "",
        "## Cohen's d: the pooled-SD d or the paired d_z?",
        "",
        "Each printed d read both ways. As the pooled-SD d it is checked against its most "
        "precise printed source (Appendix A's F where one is printed, else the two-decimal SDs,"
        " whose coarseness admits ds the F excludes). As d_z = mean difference / SD of "
        "differences (SD(diff)^2 = s1^2 + s2^2 - 2 r s1 s2) it needs a within-subject r, which "
        "no table prints: a d_z reading is possible for |r| <= 1 but never a match, because any"
        " printed d above half the pooled d fits some r. The last column is the reading the "
        "numbers admit: d where the pooled d matches; d_z with the r it needs where only that "
        "fits; neither where no r in [-1, 1] gives the printed value.",
        "",
        _table(dz_diagnostics(ledger)),
        "",
        "## Means and SDs no data can give",
        "",
        "Conflicts are whole counts (Table 6.4: a mean of 3 trials' counts), so only some "
        "means and SDs exist for n participants (GRIM and GRIMMER, exact: "
        "analysis/granularity.py). Per printed mean and SD, whether any data round to "
        "them with the sample SD (n - 1, MATLAB's std) and with the population SD (n), "
        "and the nearest pair that exists when none does.",
        "",
        _table(granularity_diagnostics(ledger)),
        "",
        *_bayes_section(ledger),
        "",
        "## External check: MATLAB's documented jbtest example",
        "",
        "`load carbig; [h,p] = jbtest(MPG,0.01)` as MATLAB's documentation prints it, beside "
        "analysis.normality on the same 398 values (pipeline/reproduction/external.py).",
        "",
        _table(external.jbtest_example()),
        "",
        f"## Internally inconsistent numbers ({len(inconsistent)})",
        "",
        "No derived check reproduces these; the reason shows the closest check.",
        "",
        _table(inconsistent),
        "",
        f"## Reproduced by one check, contradicted by another ({len(partly)})",
        "",
        _table(partly),
        "",
        "## All rows",
        "",
        _table(
            shown[
                [
                    "table",
                    "row",
                    "column",
                    "printed",
                    "kind",
                    "method",
                    "recomputed",
                    "interval",
                    "verdict",
                ]
            ]
        ),
        "",
    ]
    return "\n".join(lines)


def _claims_section(claims: pd.DataFrame | None) -> list[str]:
    """The claims table (pipeline/reproduction/claims.py's rule), first in the ledger."""
    if claims is None:
        return []
    shown = claims[["id", "section", "claim", "verdict", "thesis_numbers", "simulation", "why"]]
    shown = shown.rename(columns={"thesis_numbers": "thesis's own numbers"})
    tally = claims_module.counts(claims)
    return [
        f"## The thesis's claims ({len(claims)})",
        "",
        "Each headline claim (data/reported/claims.yaml) judged by one rule, from evidence "
        "that can fail: its checks against the printed numbers, the derived checks of the "
        "cells it rests on, the closed-loop sessions' finding where they predict it, and the "
        "data rows only when the input is real.",
        "",
        _table(tally),
        "",
        _table(shown),
        "",
    ]


def _bayes_section(ledger: pd.DataFrame) -> list[str]:
    """What the thesis's numbers settle about its Bayesian tables' conventions."""
    known = ledger_reported(ledger)
    keys = zip(ledger.table, ledger.row, ledger.column, strict=True)
    printed = dict(zip(keys, ledger.printed, strict=True))
    found = bayes_conventions.reproductions(known, printed)
    lines = [
        "## Bayesian conventions the thesis's numbers settle",
        "",
        "Tail labels, every row with printed means: baycomp's posterior is symmetric about the "
        "sample mean difference, so the larger printed tail lies on the side of the printed "
        "means. 'model higher': \"Model is better\" = P(model - other > ROPE).",
        "",
        _table(bayes_conventions.tail_order(known)),
        "",
        "Rescaling, every row with printed means: a Student t posterior has two free "
        "parameters, so a row's two printed tails give back its location, the mean difference "
        "in the units the test saw (analysis.bayesian.posterior_from_tails, exact against "
        "baycomp). The printed means' difference over it is the divisor the data were "
        "rescaled by, whatever the runs; its range follows the printed digits of the tails "
        "and the means. 'max' admits a divisor from the larger mean to "
        f"{bayes_conventions.MAX_SPREAD:g} SDs above it (a multiple of the values' step for "
        "counts).",
        "",
        _table(bayes_conventions.implied_rescaling(known)),
        "",
        "Where the thesis's numbers pin the data (Table 6.4's conflicts; Table 5.13's for "
        "Experiment 2), every pairing of participants across the conditions is tried under "
        "every convention (rescaling, runs, tail label): which reproduce the printed cells "
        "within half a unit (pipeline/reproduction/bayes_conventions.py).",
        "",
        _table(bayes_conventions.settled(found)),
    ]
    if not found.empty:
        closest = found[(found.runs == 1) & (found.label == "model higher")]
        lines += [
            "",
            "The pairing closest to all three cells, at runs 1 and label 'model higher':",
            "",
            _table(closest[["table", "row", "column", "printed", "normalise", "closest pairing"]]),
        ]
    return lines


def _table(frame: pd.DataFrame) -> str:
    """Markdown as printed (no re-parsing of '1.0000e-03' into 0.001)."""
    if frame.empty:
        return "None."
    return frame.astype(str).replace({"nan": ""}).to_markdown(index=False, disable_numparse=True)


def ledger_reported(ledger: pd.DataFrame) -> dict[tuple, tuple[float, float]]:
    """The readable reported numbers of a ledger, keyed like data/reported."""
    rows = ledger.drop_duplicates(["table", "row", "column"])
    return {
        (r.table, r.row, r.column): (float(r.reported), float(r.tolerance))
        for r in rows.itertuples(index=False)
        if not pd.isna(r.reported) and not pd.isna(r.tolerance)
    }


def dz_diagnostics(ledger: pd.DataFrame) -> pd.DataFrame:
    """Which reading of each printed Cohen's d the thesis's numbers admit: the pooled-SD d
    (checked against its most precise printed source, Appendix A's F where there is one)
    or the paired d_z, which needs a within-subject r in [-1, 1] (analysis.consistency)."""
    known = ledger_reported(ledger)
    rows = []
    for d_table, measure, r in _implied_correlations(known):
        source, pooled, matches = _pooled_d_check(ledger, d_table, measure)
        possible = -1 <= r <= 1
        if matches:
            reading = "d"
        elif possible:
            reading = f"d_z, if r = {r:.2f}"
        else:
            reading = "neither"
        rows.append(
            {
                "table": d_table,
                "measure": measure,
                "printed d": f"{known[(d_table, measure, 'cohen_d')][0]:g}",
                "pooled d (most precise source)": f"{pooled:.4f} ({source})" if source else "",
                "pooled d matches": "yes" if matches else "no",
                "implied r": f"{r:.3f}",
                "d_z possible": "yes" if possible else "no",
                "reading the numbers admit": reading,
            }
        )
    return pd.DataFrame(rows)


def _pooled_d_check(ledger: pd.DataFrame, table: str, measure: str) -> tuple[str, float, bool]:
    """The derived pooled-SD d check of a printed d from its most precise source (an F
    before two-decimal SDs): that source, its d, and whether it matches. A coarser
    source's match is not counted: two-decimal SDs admit ds the F excludes."""
    checks = ledger[
        (ledger.kind == "derived")
        & (ledger.table == table)
        & (ledger.row == measure)
        & (ledger.column == "cohen_d")
        & ledger.method.str.startswith("pooled-SD d")
    ]
    if checks.empty:
        return "", np.nan, False
    best = checks.assign(from_f=checks.method.str.endswith("F")).sort_values(
        "from_f", ascending=False, kind="stable"
    )
    first = best.iloc[0]
    source = first.method.removeprefix("pooled-SD d from ")
    return source, float(first.recomputed), first.verdict == "match"


def _implied_correlations(known: dict):
    """(table, measure, r) for each printed d with the means and SDs (or Appendix A's SS)
    that give the r at which the d would be a paired d_z."""
    for d_table, source, conditions, measures in DZ_SOURCES:
        for measure in measures:
            d = known.get((d_table, measure, "cohen_d"))
            stats_ = [
                known.get((source, measure, f"{c}/{s}")) for c in conditions for s in ("mean", "sd")
            ]
            if d is None or any(v is None for v in stats_):
                continue
            (m1, _), (s1, _), (m2, _), (s2, _) = stats_
            yield d_table, measure, implied_correlation(d[0], m1 - m2, s1, s2)
    for measure, anova in EXP1_SUBJECTIVE_ANOVA.items():
        d = known.get(("5.3", measure, "cohen_d"))
        total, error = known.get((anova, "Total", "SS")), known.get((anova, "Error", "SS"))
        if d is None or total is None or error is None:
            continue
        diff = np.sqrt((total[0] - error[0]) / 20)  # SS_Columns = 20 diff^2 for 40 + 40
        sd = np.sqrt(error[0] / DF_ERROR)
        yield "5.3", measure, implied_correlation(d[0], diff, sd, sd)


def granularity_diagnostics(ledger: pd.DataFrame) -> pd.DataFrame:
    """GRIM / GRIMMER of each printed mean and SD of counts (GRID_SUMMARIES), whether or not
    anything else recomputes them."""
    rows = ledger.drop_duplicates(["table", "row", "column"]).dropna(subset=["reported"])
    known = {
        (r.table, r.row, r.column): (
            float(r.reported),
            tolerance(r.printed, r.status, r.reported, r.column),
        )
        for r in rows.itertuples(index=False)
    }
    rows = []
    for table, row, mean_key, sd_key, n, per_unit in GRID_SUMMARIES:
        mean, sd = known.get((table, row, mean_key)), known.get((table, row, sd_key))
        if mean is None or sd is None:
            continue
        record = {
            "table": table,
            "row": row,
            "mean, SD": f"{mean_key.removesuffix('mean').removesuffix('/') or 'all'}: "
            f"{mean[0]:g}, {sd[0]:g}",
            "n": f"{n} x 1/{per_unit}" if per_unit > 1 else str(n),
        }
        for label, ddof in (("sample SD", 1), ("population SD", 0)):
            found = check_mean_sd(PrintedSummary(mean[0], mean[1], sd[0], sd[1], n, per_unit, ddof))
            record[label] = (
                "possible"
                if found.possible
                else f"impossible (nearest {found.nearest_mean:.4g}, {found.nearest_sd:.4g})"
            )
        rows.append(record)
    return pd.DataFrame(rows)
