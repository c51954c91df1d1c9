"""The ledger counts nothing that cannot fail: calibration is by-construction wherever it
happens, config values are settings, and no derived check confirms its own input."""

import pandas as pd
import pytest
import yaml

from pipeline.reproduction.compare import calibrated_rows, compare, read_reported
from pipeline.reproduction.derived import checks
from tests.conftest import ROOT


@pytest.fixture(scope="module")
def reported():
    return read_reported(ROOT / "data" / "reported" / "thesis_numbers.csv")


@pytest.fixture(scope="module")
def targets():
    return yaml.safe_load((ROOT / "config" / "synthetic_targets.yaml").read_text())


def _tables_named(node, found=None):
    """Every thesis table a calibration target names (its `table`)."""
    found = set() if found is None else found
    for value in node.values():
        if isinstance(value, dict):
            if "table" in value:
                found.add(value["table"])
            _tables_named(value, found)
    return found


def _echo(reported: pd.DataFrame, table: str) -> pd.DataFrame:
    """Values that reproduce every printed number of the table (what calibration gives)."""
    rows = reported[(reported["table"] == table) & reported["value"].notna()]
    return rows[["row", "column", "value"]]


def test_every_calibrated_number_is_by_construction(reported, targets):
    # Table 6.3's 48 PeRDITA means and SDs were labelled data: the class must not come back.
    for table in sorted(_tables_named(targets)):
        rows = calibrated_rows(targets, table)
        compared = compare(reported, table, _echo(reported, table), rows)
        matched_as_data = compared[(compared.kind == "data") & (compared.verdict == "match")]
        calibrated = matched_as_data[
            matched_as_data["row"].str.split("/").str[0].isin(rows | {"*"})
        ]
        assert calibrated.empty, (table, calibrated[["row", "column"]].to_dict("records"))
    six_three = compare(reported, "6.3", _echo(reported, "6.3"), calibrated_rows(targets, "6.3"))
    assert len(six_three) == 48 and set(six_three.kind) == {"by-construction"}


def test_an_anova_of_a_calibrated_measure_is_by_construction_and_of_sessions_data(
    reported, targets
):
    """Appendix A's ANOVA of a measure follows from its per-condition means and SDs: where
    the cohort was calibrated to them the table is by construction (A.4 even names its own
    SS as the calibration's source); where the closed-loop sessions give the measure, data."""
    for table, anova_of in (
        ("A.1", ("exp1", "completion_time")),
        ("A.4", ("exp1", "anthropomorphism")),
    ):
        rows = calibrated_rows(targets, table, anova_of=anova_of)
        compared = compare(reported, table, _echo(reported, table), rows)
        assert len(compared) >= 6 and set(compared.kind) == {"by-construction"}
    sessions = calibrated_rows(targets, "A.1", ("exp1", "exp2"), ("exp1", "completion_time"))
    compared = compare(reported, "A.1", _echo(reported, "A.1"), sessions)
    assert set(compared.kind) == {"data"}  # the rule moves the rows: now they can fail
    # a subjective measure stays calibrated under the closed loop (it has no mechanism there)
    assert calibrated_rows(targets, "A.4", ("exp1",), ("exp1", "anthropomorphism")) == {"*"}
    # a measure without calibration targets is data
    assert calibrated_rows(targets, "A.1", anova_of=("exp1", "no_such_measure")) == set()


def test_a_config_value_printed_in_a_table_is_a_setting_not_a_match(reported):
    for table in ("5.10", "6.8"):
        compared = compare(reported, table, _echo(reported, table))
        rope = compared[compared.column == "rope"]
        assert len(rope) >= 3
        assert set(rope.kind) == {"setting"} and set(rope.verdict) == {"setting"}
        assert not (compared[compared.column != "rope"].kind == "setting").any()


def test_no_derived_check_recomputes_the_numbers_its_inputs_were_solved_from():
    # Table 5.13's counts were solved from its z values: they may check other tables
    # (5.6, 5.7), never those z values again.
    for check in checks():
        if "Table 5.13's z values pin" in check.method:
            assert check.target[0] != "5.13", check
    targets = {c.target for c in checks()}
    assert not {t for t in targets if t[0] == "5.13" and t[2] == "z"}


def test_a_no_difference_claim_is_checked_and_can_fail(reported):
    """Section 6.6's "no significant difference" (printed p>0.05) holds for the printed
    means and SDs, and is reported as differing once the means are made far apart."""
    from pipeline.reproduction.ledger import derived_rows

    key = ("text_6.6", "model_vs_wizard/completion_time", "p")

    def verdicts(frame):
        rows = derived_rows(frame)
        rows = rows[(rows.table == key[0]) & (rows.row == key[1]) & (rows.column == key[2])]
        return set(rows.verdict)

    assert verdicts(reported) == {"match"}
    planted = reported.copy()
    mean = (planted.table == "6.4") & (planted.row == "completion_time")
    planted.loc[mean & (planted.column == "model/mean"), ["printed", "value"]] = ["64.2", 64.2]
    assert verdicts(planted) == {"differs"}


def test_word_counts_are_checked_and_the_length_criteria_fail(reported):
    """A printed word length is its letters (a wrong one differs); the text's "more than 5
    (4) letters" is contradicted by the 5 (4) letter words Tables A.18 (A.19) print; and
    "faster/quicker" (21) is "faster" (15) plus "quicker" (6)."""
    from pipeline.reproduction.ledger import derived_rows

    def verdict(frame, table, row, column):
        rows = derived_rows(frame)
        hit = rows[(rows.table == table) & (rows.row == row) & (rows.column == column)]
        return set(hit.verdict)

    assert verdict(reported, "A.18", "watchful", "length/count") == {"match"}
    assert verdict(reported, "text_5.8.1_nvivo", "word_frequency_query", "min_length/count") == {
        "differs"
    }
    assert verdict(reported, "text_5.8.2_nvivo", "word_frequency_query", "min_length/count") == {
        "differs"
    }
    faster = ("text_5.8.2_nvivo", "positive/wizard/faster or quicker", "mentions/count")
    assert verdict(reported, *faster) == {"match"}
    planted = reported.copy()
    wrong = (
        (planted.table == "A.18") & (planted.row == "watchful") & (planted.column == "length/count")
    )
    planted.loc[wrong, ["printed", "value"]] = ["9", 9.0]
    assert verdict(planted, "A.18", "watchful", "length/count") == {"differs"}
