"""The claims' verdict rule: checks over rounding intervals, planted rows that move a verdict,
the simulation's findings, and rows that cannot fail never making a claim hold."""

import dataclasses
import fnmatch

import pandas as pd
import pytest

from pipeline.reproduction import claims, ledger
from pipeline.reproduction.compare import COLUMNS as COMPARISON_COLUMNS
from pipeline.reproduction.compare import read_reported
from tests.conftest import ROOT

CLAIMS = ROOT / "data" / "reported" / "claims.yaml"


@pytest.fixture(scope="module")
def reported():
    return read_reported(ROOT / "data" / "reported" / "thesis_numbers.csv")


def thesis_ledger(reported: pd.DataFrame) -> pd.DataFrame:
    """The ledger of the thesis's own numbers (no input data)."""
    return ledger.build(reported, pd.DataFrame(columns=COMPARISON_COLUMNS))


def judged(reported, effects=None, ledger_rows=None) -> pd.DataFrame:
    rows = thesis_ledger(reported) if ledger_rows is None else ledger_rows
    table = claims.verdicts(claims.read_claims(CLAIMS), reported, rows, effects, 0.05)
    return table.set_index("id")


def planted(reported: pd.DataFrame, cell: tuple[str, str, str], printed: str) -> pd.DataFrame:
    """The thesis's numbers with one cell printed otherwise."""
    frame = reported.copy()
    at = (frame.table == cell[0]) & (frame.row == cell[1]) & (frame.column == cell[2])
    assert at.sum() == 1, cell
    frame.loc[at, ["printed", "value", "status", "bound"]] = [printed, float(printed), "ok", ""]
    return frame


def test_checks_are_judged_over_rounding_intervals_and_bounds():
    intervals = {
        ("T", "r", "p"): (0.05155, 0.05165),  # printed 0.0516
        ("T", "r", "q"): (-float("inf"), 0.2446),  # printed p<0.2446
        ("T", "r", "n/count"): (17.0, 17.0),
        ("T", "r", "m/count"): (17.0, 17.0),
    }
    assert claims.judge_check("T|r|p < 0.05", intervals) == "false"
    assert claims.judge_check("T|r|p >= 0.05", intervals) == "true"
    assert claims.judge_check("T|r|p < 0.0516", intervals) == "unsettled"
    assert claims.judge_check("T|r|q >= 0.05", intervals) == "unsettled"
    assert claims.judge_check("T|r|q < 0.3", intervals) == "true"
    assert claims.judge_check("T|r|n/count == T|r|m/count", intervals) == "true"
    assert claims.judge_check("T|r|n/count == 16", intervals) == "false"
    assert claims.judge_check("T|r|missing > 1", intervals) == "unreadable"


def test_the_shipped_claims_name_only_numbers_the_thesis_prints(reported):
    found = claims.read_claims(CLAIMS)
    assert len(found) >= 25 and len({c.id for c in found}) == len(found)
    keys = set(reported.table + "|" + reported.row + "|" + reported.column)
    for claim in found:
        for check in claim.checks:
            for cell in claims.check_cells(check):
                assert "|".join(cell) in keys, (claim.id, check)
        for pattern in claim.evidence:
            assert any(fnmatch.fnmatchcase(k, pattern) for k in keys), (claim.id, pattern)


def test_the_thesis_contradicts_some_of_its_claims_and_says_why(reported):
    table = judged(reported)
    assert set(table.verdict) <= set(claims.VERDICTS)
    # Appendix A prints p = 0.0911, 0.0516 and 0.2232 for three Godspeed categories
    assert table.loc["exp1-all-measures", "verdict"] == claims.CONTRADICTED
    assert "A.5|Columns|p < 0.05" in table.loc["exp1-all-measures", "why"]
    # "32 of 33 who preferred the layer": Section 5.8.1 counts 30 who preferred it
    assert table.loc["exp1-prefer-human-like", "verdict"] == claims.CONTRADICTED
    assert "Q2's count" in table.loc["exp1-prefer-human-like", "why"]
    assert table.loc["exp2-no-difference", "verdict"] == claims.HOLDS


def test_a_planted_significant_p_contradicts_no_difference(reported):
    before = judged(reported).loc["exp2-no-difference"]
    after = judged(planted(reported, ("A.9", "Columns", "p"), "0.01")).loc["exp2-no-difference"]
    assert before.verdict == claims.HOLDS
    assert after.verdict == claims.CONTRADICTED
    assert "A.9|Columns|p >= 0.05" in after.why


def test_a_count_that_agrees_with_its_source_lifts_the_contradiction(reported):
    # if Section 5.8.1 had counted 33 who preferred the layer (and 7 without), 32 of 33 holds
    fixed = planted(reported, ("text_5.8.1", "Q2", "negotiation/count"), "33")
    fixed = planted(fixed, ("text_5.8.1", "Q2", "no_negotiation/count"), "7")
    assert judged(fixed).loc["exp1-prefer-human-like", "verdict"] == claims.HOLDS


def effects(p: float, difference: float) -> pd.DataFrame:
    return pd.DataFrame(
        {
            "Experiment": ["exp1"],
            "Measure": ["Conflicts"],
            "Difference": [f"{difference:+.3f}"],
            "p (ANOVA, as the thesis)": [f"{p:.3g}"],
        }
    )


def test_the_simulation_reproduces_or_misses_by_direction_and_significance(reported):
    rows = thesis_ledger(reported)
    hit = judged(reported, effects(0.001, -3.0), ledger_rows=rows).loc["exp1-conflicts"]
    weak = judged(reported, effects(0.4, -0.2), ledger_rows=rows).loc["exp1-conflicts"]
    reversed_ = judged(reported, effects(0.001, 2.0), ledger_rows=rows).loc["exp1-conflicts"]
    assert hit.verdict == claims.SIMULATION_REPRODUCED
    assert weak.verdict == claims.SIMULATION_MISSED and "no difference" in weak.why
    assert reversed_.verdict == claims.SIMULATION_MISSED
    assert hit.thesis_numbers == "holds"  # the thesis's own verdict is kept beside it


def test_a_claim_of_several_predictions_is_reproduced_only_when_each_is(reported):
    rows = thesis_ledger(reported)
    measures = ["Task Completion Time", "Robot Task Share", "Conflicts"]

    def car(ps: list[float]) -> pd.DataFrame:
        return pd.DataFrame(
            {
                "Experiment": ["car"] * 3,
                "Measure": measures,
                "Difference": ["+1.000"] * 3,
                "p (ANOVA, as the thesis)": [f"{p:.3g}" for p in ps],
            }
        )

    alike = judged(reported, car([0.4, 0.5, 0.6]), ledger_rows=rows).loc["car-no-difference"]
    one_off = judged(reported, car([0.4, 0.001, 0.6]), ledger_rows=rows).loc["car-no-difference"]
    lacking = judged(reported, car([0.4, 0.5, 0.6])[:2], ledger_rows=rows).loc["car-no-difference"]
    assert alike.verdict == claims.SIMULATION_REPRODUCED
    assert one_off.verdict == claims.SIMULATION_MISSED and "robot_task_share: higher" in one_off.why
    assert lacking.simulation == "-"  # a prediction the sessions lack judges nothing


def test_a_check_nothing_else_tests_never_makes_a_claim_hold(reported):
    restating = claims.Claim("c", "4.8", "84.69 %", checks=("4.1|model/test|distance > 80",))
    row = claims.judge(
        restating, claims.printed_intervals(reported), thesis_ledger(reported), None, 0.05
    )
    assert row["thesis_numbers"] == "holds, untested"
    assert row["verdict"] == claims.NEEDS_DATA
    compared = dataclasses.replace(
        restating, checks=("4.1|model/test|distance > 4.4|mlp/individual/test|distance",)
    )
    row = claims.judge(
        compared, claims.printed_intervals(reported), thesis_ledger(reported), None, 0.05
    )
    assert row["verdict"] == claims.HOLDS


def _with_data_rows(reported, inputs: dict[str, str]) -> pd.DataFrame:
    """The thesis's ledger with a differing data row per Table 4.1 column, from the given
    input kind."""
    rows = thesis_ledger(reported)
    data = pd.DataFrame(
        [
            {
                "table": "4.1",
                "row": "model/test",
                "column": column,
                "kind": "data",
                "input": kind,
                "verdict": "differs",
            }
            for column, kind in inputs.items()
        ]
    )
    return pd.concat([rows, data.reindex(columns=rows.columns)], ignore_index=True)


@pytest.mark.parametrize(
    "inputs, verdict",
    [
        ({"distance": "simulated"}, claims.NEEDS_DATA),
        ({"distance": "real"}, claims.DATA_MISSED),
        # a claim resting on a real and a simulated row is not judged by the data
        ({"distance": "real", "distance/sd": "simulated"}, claims.NEEDS_DATA),
    ],
)
def test_data_rows_count_only_when_their_input_is_real(reported, inputs, verdict):
    claim = judged(reported, ledger_rows=_with_data_rows(reported, inputs)).loc["distance-accuracy"]
    assert claim.verdict == verdict
    simulated = sum(kind == "simulated" for kind in inputs.values())
    assert (f"{simulated} of {len(inputs)} data rows from simulated inputs" in claim.why) == (
        simulated > 0
    )


@pytest.mark.parametrize(
    "text, message",
    [
        ("claims:\n  - {id: a, section: s, words: w, colour: red}\n", "unknown fields ['colour']"),
        ("claims:\n  - {id: a, section: s, words: w, checks: ['4.1 > 3']}\n", "check '4.1 > 3'"),
        (
            "claims:\n  - {id: a, section: s, words: w}\n  - {id: a, section: s, words: w}\n",
            "id given twice",
        ),
        (
            "claims:\n  - {id: a, section: s, words: w, simulation: {experiment: exp1}}\n",
            "simulation",
        ),
        ("claims: [\n", "not valid YAML"),
    ],
)
def test_a_bad_claims_file_names_the_file_and_the_claim(tmp_path, text, message):
    path = tmp_path / "claims.yaml"
    path.write_text(text)
    with pytest.raises(claims.ClaimsError, match="claims.yaml") as error:
        claims.read_claims(path)
    assert message in str(error.value)


def test_the_ledger_opens_with_the_claims(reported):
    rows = thesis_ledger(reported)
    text = ledger.markdown(rows, "test", judged(reported, ledger_rows=rows).reset_index())
    assert text.index("## The thesis's claims") < text.index("## Summary")


def test_rows_the_design_fixes_get_their_own_kind():
    rows = pd.DataFrame(
        {
            "table": ["A.1"] * 4,
            "row": ["Error", "Columns", "Error", "Columns"],
            "column": ["df", "F", "df", "p"],
            "kind": ["data", "data", "derived", "derived"],
            "method": [
                "recomputed from the input data",
                "recomputed from the input data",
                "design: 80 observations - 2 groups",
                "p from F(1, 78)",
            ],
        }
    )
    assert ledger.with_design_kind(rows).kind.tolist() == ["design", "data", "design", "derived"]
