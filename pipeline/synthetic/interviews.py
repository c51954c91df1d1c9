"""Seeded synthetic coding of the post-experiment interviews (Sections 5.6, 5.8).

Q2 (which condition was preferred) and Q3 (which was more like a human partner) take
exactly the counts the text reports; Q1 codes each participant's description of each
condition with an attitude (Positive, Mixed, Neutral, Negative) drawn from assumed shares,
because Tables 5.5 and 5.14 are not legible. Where the text pins the Q2-by-Q3 table
(``Q2_by_Q3``: Experiment 2, Section 5.9) each Q2 group gets exactly its Q3 answers;
elsewhere a participant's Q3 answer follows their Q2 answer with probability ``agreement``
where the counts leave room (an assumption too). For another number of participants than the
thesis's, the counts are rescaled to it and the cross-table is not pinned.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pandas as pd

from pipeline import seeds
from pipeline.constants import CHARACTER_EXPERIMENTS, HRC_CONDITIONS
from pipeline.synthetic.calibrate import largest_remainder

ATTITUDES = ("Positive", "Mixed", "Neutral", "Negative")
# Keys of a target entry that are not answer codes: where the counts come from, the table
# they are printed in, and other tables' cells they fix (pipeline.reproduction.compare).
METADATA = ("source", "table", "also")


def _answers(counts: Mapping[str, int], n: int) -> list[str]:
    """n answers with the printed counts; for another n than the thesis's, the counts
    rescaled to n by largest remainder (the thesis's shares, as near as n allows)."""
    printed = {code: k for code, k in counts.items() if code not in METADATA}
    total = sum(printed.values())
    if total != n:
        shares = np.array(list(printed.values())) * n / total
        printed = dict(zip(printed, largest_remainder(shares, n).tolist(), strict=True))
    return [code for code, k in printed.items() for _ in range(k)]


def _follow(preferences: list[str], likeness: list[str], agreement: float, rng) -> list[str]:
    """Q3 answers (a permutation of likeness) matched to Q2 answers where possible."""
    pool = list(rng.permutation(likeness))
    out = [None] * len(preferences)
    for i in rng.permutation(len(preferences)):
        if rng.random() < agreement and preferences[i] in pool:
            out[i] = pool.pop(pool.index(preferences[i]))
    rest = iter(rng.permutation(pool))
    return [code if code is not None else next(rest) for code in out]


def _pinned(preferences: list[str], spec: Mapping, rng) -> list[str]:
    """Q3 answers giving each Q2 group the cells of spec["Q2_by_Q3"], after checking that
    the table's margins are Q2's and Q3's counts."""
    table = {k: v for k, v in spec["Q2_by_Q3"].items() if isinstance(v, Mapping)}
    rows = {q2: sum(cells.values()) for q2, cells in table.items()}
    columns: dict[str, int] = {}
    for cells in table.values():
        for q3, n in cells.items():
            columns[q3] = columns.get(q3, 0) + n
    for name, margin, counts in (("Q2", rows, spec["Q2"]), ("Q3", columns, spec["Q3"])):
        wanted = {k: v for k, v in counts.items() if k not in METADATA and v}
        if {k: v for k, v in margin.items() if v} != wanted:
            raise ValueError(f"Q2_by_Q3 margins {margin} are not the {name} counts {wanted}")
    answers = {q2: list(rng.permutation(_answers(cells, rows[q2]))) for q2, cells in table.items()}
    return [str(answers[q2].pop()) for q2 in preferences]


def simulate_interviews(
    targets: Mapping[str, Mapping], n_participants: int, agreement: float, seed: int
) -> pd.DataFrame:
    """The ``interviews`` table: experiment, participant, question, condition, code."""
    rng = seeds.stream(seed, "interview_codes")
    rows = []
    for experiment in CHARACTER_EXPERIMENTS:  # the car experiment has no interviews
        conditions = HRC_CONDITIONS[experiment]
        spec = targets[experiment]
        preferences = list(rng.permutation(_answers(spec["Q2"], n_participants)))
        pinned_n = sum(v for k, v in spec["Q2"].items() if k not in METADATA)
        if "Q2_by_Q3" in spec and n_participants == pinned_n:  # the text's cross-table
            likeness = _pinned(preferences, spec, rng)
        else:
            likeness = _follow(preferences, _answers(spec["Q3"], n_participants), agreement, rng)
        shares = spec["Q1_assumed_attitudes"]
        for p in range(n_participants):
            participant = f"{experiment}_p{p + 1:02d}"
            for condition in conditions:
                weights = np.array([shares[condition][a] for a in ATTITUDES], dtype=float)
                attitude = ATTITUDES[rng.choice(len(ATTITUDES), p=weights / weights.sum())]
                rows.append((experiment, participant, "Q1", condition, attitude))
            rows.append((experiment, participant, "Q2", "", str(preferences[p])))
            rows.append((experiment, participant, "Q3", "", str(likeness[p])))
    return pd.DataFrame(
        rows, columns=["experiment", "participant", "question", "condition", "code"]
    )
