"""A verdict per headline claim of the thesis, from evidence that can fail.

Each claim (data/reported/claims.yaml) names what it asserts about printed numbers
(``checks``), the ledger cells its numbers rest on (``evidence``) and, where the closed loop
predicts the same effect, that prediction (``simulation``). A check is judged over the
printed numbers' rounding intervals, and again with every internally inconsistent number in
it (one no derived check reproduces) replaced by what the thesis's other numbers give. The
rule, in order:

1. **contradicted by the thesis's own numbers**: a check is false, as printed or with the
   thesis's other numbers in place of an inconsistent one;
2. on real input, **reproduced by the data** / **not reproduced by the data**: every data row
   of the evidence matches, or one does not (only when every one of those rows comes from a
   real input: the ledger's ``input`` column);
3. **reproduced by the simulation** / **missed by the simulation**: the closed-loop sessions
   reach the thesis's finding (lower, higher, or no difference at the thesis's alpha) or not;
4. **holds in the thesis's own numbers**: every check is true, and at least one of them can
   fail (it compares two printed numbers, or a number derived checks test): the printed
   numbers agree with the words and with each other, which says nothing of whether they are
   right;
5. **needs the real data**: nothing above can test it here.

Rows that cannot fail never make a claim hold: ``by-construction``, ``setting`` and ``design``
rows are not evidence, a data row is evidence only when its input is real, and a check that merely
restates a number nothing else tests leaves the claim to the data. Internally inconsistent
numbers a claim cites are listed beside its verdict.
"""

from __future__ import annotations

import fnmatch
import math
import operator
import re
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from pipeline.constants import MEASURE_LABELS
from pipeline.findings import FINDINGS, finding
from pipeline.reproduction.match import tolerance

CONTRADICTED = "contradicted by the thesis's own numbers"
DATA_REPRODUCED = "reproduced by the data"
DATA_MISSED = "not reproduced by the data"
SIMULATION_REPRODUCED = "reproduced by the simulation"
SIMULATION_MISSED = "missed by the simulation"
HOLDS = "holds in the thesis's own numbers"
NEEDS_DATA = "needs the real data"
VERDICTS = (
    CONTRADICTED,
    DATA_REPRODUCED,
    DATA_MISSED,
    SIMULATION_REPRODUCED,
    SIMULATION_MISSED,
    HOLDS,
    NEEDS_DATA,
)
OPERATORS = {
    "<=": operator.le,
    ">=": operator.ge,
    "==": operator.eq,
    "<": operator.lt,
    ">": operator.gt,
}
CHECK = re.compile(r"^\s*(\S+)\s*(<=|>=|==|<|>)\s*(\S+)\s*$")
FIELDS = {"id", "section", "words", "checks", "evidence", "simulation", "note"}
EVIDENCE_KINDS = ("derived",)  # kinds that test the thesis's own numbers


class ClaimsError(ValueError):
    """A claims file that cannot be read as the rule needs it."""


@dataclass(frozen=True)
class Claim:
    id: str
    section: str
    words: str
    checks: tuple[str, ...] = ()
    evidence: tuple[str, ...] = ()
    simulation: tuple[Mapping, ...] = ()  # the closed-loop predictions of the claim's effects
    note: str = ""


def _cell(text: str) -> tuple[str, str, str] | None:
    parts = text.split("|")
    return tuple(parts) if len(parts) == 3 else None


def read_claims(path: Path) -> list[Claim]:
    """The claims of a YAML file, each field checked; errors name the file and the claim."""
    try:
        document = yaml.safe_load(Path(path).read_text(encoding="utf-8"))
    except yaml.YAMLError as error:
        raise ClaimsError(f"{path}: not valid YAML ({error})") from error
    entries = document.get("claims") if isinstance(document, dict) else None
    if not isinstance(entries, list) or not entries:
        raise ClaimsError(f"{path}: expected a non-empty list under 'claims'")
    claims, seen = [], set()
    for k, entry in enumerate(entries, start=1):
        name = entry.get("id", "no id") if isinstance(entry, dict) else repr(entry)
        where = f"{path}: claim {k} ({name})"
        if not isinstance(entry, dict):
            raise ClaimsError(f"{where}: expected a mapping")
        unknown = set(entry) - FIELDS
        missing = {"id", "section", "words"} - set(entry)
        if unknown or missing:
            raise ClaimsError(
                f"{where}: unknown fields {sorted(unknown)}, missing {sorted(missing)}; "
                f"expected {sorted(FIELDS)}"
            )
        if entry["id"] in seen:
            raise ClaimsError(f"{where}: id given twice")
        seen.add(entry["id"])
        for check in entry.get("checks", []):
            match = CHECK.match(str(check))
            if not match or _cell(match[1]) is None:
                raise ClaimsError(
                    f"{where}: check {check!r}: expected 'table|row|column OP table|row|column' "
                    f"or '... OP number', OP one of {' '.join(OPERATORS)}"
                )
        for cell in entry.get("evidence", []):
            if _cell(str(cell)) is None:
                raise ClaimsError(f"{where}: evidence {cell!r}: expected 'table|row|column'")
        simulation = entry.get("simulation", [])
        simulation = [simulation] if isinstance(simulation, dict) else simulation
        for effect in simulation:
            if (
                not isinstance(effect, dict)
                or set(effect) != {"experiment", "measure", "thesis"}
                or effect["thesis"] not in FINDINGS
            ):
                raise ClaimsError(
                    f"{where}: simulation {effect!r}: expected experiment, measure and thesis "
                    f"(one of {', '.join(FINDINGS)}), or a list of them"
                )
        claims.append(
            Claim(
                id=str(entry["id"]),
                section=str(entry["section"]),
                words=str(entry["words"]),
                checks=tuple(map(str, entry.get("checks", []))),
                evidence=tuple(map(str, entry.get("evidence", []))),
                simulation=tuple(simulation),
                note=str(entry.get("note", "")),
            )
        )
    return claims


def printed_intervals(reported: pd.DataFrame) -> dict[tuple, tuple[float, float]]:
    """(table, row, column) -> the interval a printed number stands for: its rounding
    interval, or everything on the bound's side for a bound ("p<0.0091")."""
    out = {}
    for r in reported.itertuples(index=False):
        if pd.isna(r.value):
            continue
        value = float(r.value)
        if r.bound == "<":
            out[(r.table, r.row, r.column)] = (-math.inf, value)
        elif r.bound == ">":
            out[(r.table, r.row, r.column)] = (value, math.inf)
        else:
            half = tolerance(r.printed, r.status, value, r.column)
            out[(r.table, r.row, r.column)] = (value - half, value + half)
    return out


def _sides(check: str, intervals: Mapping) -> tuple[list, str] | None:
    left, op, right = CHECK.match(check).groups()
    sides = []
    for side in (left, right):
        cell = _cell(side)
        if cell is None:
            sides.append((float(side), float(side)))
        elif cell in intervals:
            sides.append(intervals[cell])
        else:
            return None
    return sides, op


def judge_check(check: str, intervals: Mapping[tuple, tuple[float, float]]) -> str:
    """'true', 'false', 'unsettled' (the intervals straddle it) or 'unreadable' (a cell the
    thesis does not print legibly)."""
    found = _sides(check, intervals)
    if found is None:
        return "unreadable"
    ((a_low, a_high), (b_low, b_high)), op = found
    if op == "==":
        if a_low == a_high == b_low == b_high:
            return "true"
        overlap = a_low <= b_high and b_low <= a_high
        return "unsettled" if overlap else "false"
    compare = OPERATORS[op]
    corners = [compare(a, b) for a in (a_low, a_high) for b in (b_low, b_high)]
    return "true" if all(corners) else "false" if not any(corners) else "unsettled"


def check_cells(check: str) -> list[tuple[str, str, str]]:
    """The printed cells a check compares."""
    left, _, right = CHECK.match(check).groups()
    return [c for c in (_cell(left), _cell(right)) if c is not None]


def derived_alternatives(ledger: pd.DataFrame) -> tuple[set, dict]:
    """Cells some derived check tests, and for each that none reproduces, the closest
    check's range: what the thesis's other numbers say the cell should be."""
    derived = ledger[ledger.kind.isin(EVIDENCE_KINDS)]
    tested, alternatives = set(), {}
    for key, group in derived.groupby(["table", "row", "column"], sort=False):
        tested.add(key)
        if group.verdict.eq("match").any():
            continue
        closest = group.loc[(group.recomputed - group.reported).abs().idxmin()]
        low = closest.recomputed if pd.isna(closest.low) else closest.low
        high = closest.recomputed if pd.isna(closest.high) else closest.high
        alternatives[key] = (float(low), float(high), str(closest.method))
    return tested, alternatives


def evidence_rows(ledger: pd.DataFrame, patterns: tuple[str, ...]) -> pd.DataFrame:
    """The ledger rows whose (table, row, column) match any evidence pattern."""
    keys = ledger.table + "|" + ledger.row + "|" + ledger.column
    chosen = np.zeros(len(ledger), dtype=bool)
    for pattern in patterns:
        chosen |= keys.map(lambda k, p=pattern: fnmatch.fnmatchcase(k, p)).to_numpy()
    return ledger[chosen]


def simulation_finding(effects: pd.DataFrame, experiment: str, measure: str, alpha: float):
    """The closed loop's finding for one effect ('lower', 'higher', 'no difference' at alpha,
    by the thesis's ANOVA), with its difference and p; None when the sessions lack it."""
    label = MEASURE_LABELS[measure]
    row = effects[(effects.Experiment == experiment) & (effects.Measure == label)]
    if row.empty:
        return None
    difference = float(row["Difference"].iloc[0])
    p = float(row["p (ANOVA, as the thesis)"].iloc[0])
    return finding(difference, p, alpha), difference, p


def _name(cell: tuple[str, str, str]) -> str:
    return "|".join(cell)


def _thesis_status(claim: Claim, intervals: Mapping, tested: set, alternatives: dict):
    """What the printed numbers say of the claim: its checks judged as printed and again with
    each internally inconsistent cell replaced by what the thesis's other numbers give."""
    results, reasons, evidential = {}, [], 0
    for check in claim.checks:
        result = judge_check(check, intervals)
        cells = check_cells(check)
        replaced = [c for c in cells if c in alternatives]
        if result == "true" and replaced:
            swapped = dict(intervals) | {c: alternatives[c][:2] for c in replaced}
            if judge_check(check, swapped) == "false":
                result = "false"
                reasons.append(
                    f"false with {', '.join(_name(c) for c in replaced)} as "
                    f"{'; '.join(alternatives[c][2] for c in replaced)} gives: {check}"
                )
        elif result == "false":
            reasons.append(f"false as printed: {check}")
        elif result != "true":
            reasons.append(f"{result}: {check}")
        evidential += result == "true" and (len(cells) == 2 or any(c in tested for c in cells))
        results[check] = result
    values = list(results.values())
    if "false" in values:
        status = "contradicted"
    elif values and evidential and all(v == "true" for v in values):
        status = "holds"
    elif values and all(v == "true" for v in values):
        status = "holds, untested"  # every check restates a number nothing else tests
    else:
        status = "not settled" if values else "no printed test"
    return status, results, reasons


def judge(
    claim: Claim,
    intervals: Mapping[tuple, tuple[float, float]],
    ledger: pd.DataFrame,
    effects: pd.DataFrame | None,
    alpha: float,
    derived: tuple[set, dict] | None = None,
) -> dict:
    """One claim's verdict (the module's rule) and what it rests on."""
    tested, alternatives = derived if derived is not None else derived_alternatives(ledger)
    thesis, results, reasons = _thesis_status(claim, intervals, tested, alternatives)
    rows = evidence_rows(ledger, claim.evidence)
    cited = set(zip(rows.table, rows.row, rows.column, strict=True))
    inconsistent = sorted(c for c in cited if c in alternatives)
    if inconsistent:
        reasons.append(
            "internally inconsistent numbers cited: " + ", ".join(map(_name, inconsistent))
        )
    data = rows[rows.kind == "data"]
    data_status = ""
    simulated = int((data.input != "real").sum())
    if not data.empty and not simulated:
        data_status = "match" if data.verdict.eq("match").all() else "differs"
    elif simulated:
        reasons.append(f"{simulated} of {len(data)} data rows from simulated inputs")
    simulation, outcomes = "", []
    for effect in claim.simulation if effects is not None else ():
        found = simulation_finding(effects, effect["experiment"], effect["measure"], alpha)
        if found is not None:
            outcomes.append(found[0] == effect["thesis"])
            reasons.append(
                f"sessions{'' if len(claim.simulation) == 1 else ' ' + effect['measure']}: "
                f"{found[0]} (difference {found[1]:+.3g}, p {found[2]:.3g}); "
                f"thesis: {effect['thesis']}"
            )
    if outcomes and len(outcomes) == len(claim.simulation):  # every prediction, each reached
        simulation = "reproduced" if all(outcomes) else "missed"
    if thesis == "contradicted":
        verdict = CONTRADICTED
    elif data_status:
        verdict = DATA_REPRODUCED if data_status == "match" else DATA_MISSED
    elif simulation:
        verdict = SIMULATION_REPRODUCED if simulation == "reproduced" else SIMULATION_MISSED
    elif thesis == "holds":
        verdict = HOLDS
    else:
        verdict = NEEDS_DATA
    return {
        "id": claim.id,
        "section": claim.section,
        "claim": claim.words,
        "verdict": verdict,
        "thesis_numbers": thesis,
        "checks_true": f"{sum(r == 'true' for r in results.values())}/{len(results)}",
        "simulation": simulation or "-",
        "evidence": "; ".join(claim.evidence),
        "tables": "; ".join(
            dict.fromkeys(
                [c[0] for check in claim.checks for c in check_cells(check)]
                + [pattern.split("|")[0] for pattern in claim.evidence]
            )
        ),
        "why": "; ".join(reasons),
        "note": claim.note,
    }


def verdicts(
    claims: list[Claim],
    reported: pd.DataFrame,
    ledger: pd.DataFrame,
    effects: pd.DataFrame | None,
    alpha: float,
) -> pd.DataFrame:
    """The claims table: one row per claim, in the file's order."""
    intervals = printed_intervals(reported)
    derived = derived_alternatives(ledger)
    rows = [judge(c, intervals, ledger, effects, alpha, derived) for c in claims]
    return pd.DataFrame(rows)


def counts(table: pd.DataFrame) -> pd.DataFrame:
    """Claims per verdict, in the rule's order (zeros kept, so a reader sees every class)."""
    found = table.verdict.value_counts()
    return pd.DataFrame({"verdict": VERDICTS, "claims": [int(found.get(v, 0)) for v in VERDICTS]})
