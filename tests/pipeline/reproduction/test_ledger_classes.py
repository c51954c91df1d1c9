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
    for table, measure in (("A.1", "completion_time"), ("A.4", "anthropomorphism")):
        rows = calibrated_rows(targets, table, entry=_anova("exp1", measure))
        compared = compare(reported, table, _echo(reported, table), rows)
        assert len(compared) >= 6 and set(compared.kind) == {"by-construction"}
    sessions = calibrated_rows(targets, "A.1", ("exp1", "exp2"), _anova("exp1", "completion_time"))
    compared = compare(reported, "A.1", _echo(reported, "A.1"), sessions)
    assert set(compared.kind) == {"data"}  # the rule moves the rows: now they can fail
    # a subjective measure stays calibrated under the closed loop (it has no mechanism there)
    assert calibrated_rows(targets, "A.4", ("exp1",), _anova("exp1", "anthropomorphism")) == {"*"}
    # a measure without calibration targets is data
    assert calibrated_rows(targets, "A.1", entry=_anova("exp1", "no_such_measure")) == set()


def _anova(experiment: str, measure: str) -> dict:
    return {"builder": "anova", "experiment": experiment, "measures": [measure]}


TABLE_5_6 = {
    "builder": "normality_effect",
    "experiment": "exp2",
    "measures": ["robot_task_share", "completion_time", "conflicts"],
}


def test_cohens_d_of_calibrated_measures_and_jb_of_pinned_counts_are_by_construction(
    reported, targets
):
    """Table 5.6: the pooled-SD d of every calibrated measure follows from its means and
    SDs; the Jarque-Bera rows follow only for the conflicts, whose every value Table 5.13
    pins. Time and share keep a free shape, so their JB rows stay data (they can fail)."""
    cells = calibrated_rows(targets, "5.6", entry=TABLE_5_6)
    kinds = compare(reported, "5.6", _echo(reported, "5.6"), cells).set_index(["row", "column"])
    kind = kinds["kind"]
    assert kind[("conflicts", "cohen_d")] == "by-construction"
    assert kind[("conflicts/negotiation", "jb_p")] == "by-construction"
    assert kind[("completion_time", "cohen_d")] == "by-construction"
    assert kind[("completion_time/wizard", "jb_p")] == "data"
    assert kind[("robot_task_share/negotiation", "jb_p")] == "data"
    # under the closed loop the objective measures are the sessions': every row can fail
    sessions = calibrated_rows(targets, "5.6", ("exp2",), TABLE_5_6)
    compared = compare(reported, "5.6", _echo(reported, "5.6"), sessions)
    assert set(compared.kind) == {"data"}
    # the same conflicts given as a mean and an SD leave their shape free: JB moves to data
    loose = {
        **targets,
        "exp2": {**targets["exp2"], "conflicts": targets["exp2"]["completion_time"]},
    }
    assert ("conflicts", "cohen_d") in calibrated_rows(loose, "5.6", entry=TABLE_5_6)
    assert "conflicts" not in calibrated_rows(loose, "5.6", entry=TABLE_5_6)


def test_the_rule_agrees_with_what_reseeding_the_cohort_moves(targets):
    """What the rule calls fixed does not move when the synthetic cohort is drawn again
    with another seed; what it leaves as data does (so it could fail)."""
    import numpy as np

    from analysis.effect_size import cohens_d
    from analysis.normality import jarque_bera
    from pipeline.constants import HRC_CONDITIONS
    from pipeline.synthetic.hrc import participant_summaries

    def statistics(seed: int) -> dict:
        values = participant_summaries(
            targets["exp2"], HRC_CONDITIONS["exp2"], 40, 0.5, np.random.default_rng(seed)
        )
        return {
            m: (cohens_d(v[:, 0], v[:, 1]).value, jarque_bera(v[:, 0]).statistic)
            for m, v in values.items()
            if m in TABLE_5_6["measures"]
        }

    first, second = statistics(1), statistics(2)
    for measure in TABLE_5_6["measures"]:
        assert first[measure][0] == pytest.approx(second[measure][0], abs=1e-3), measure
    assert first["conflicts"][1] == pytest.approx(second["conflicts"][1], abs=1e-12)
    assert first["completion_time"][1] != pytest.approx(second["completion_time"][1], abs=1e-3)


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


def test_a_count_printed_twice_is_by_construction_in_both_places(reported, targets):
    """Section 5.9 prints Experiment 1's preference counts again: the cohort takes Section
    5.8.1's (30 and 10), so those two cells of 5.9 are by construction, while the cross of
    preference with human-likeness ("32 out of 33") stays data: the counts do not fix it."""
    cells = calibrated_rows(targets, "text_5.9")
    compared = compare(reported, "text_5.9", _echo(reported, "text_5.9"), cells)
    kind = compared.set_index(["row", "column"])["kind"]
    assert kind[("exp1_prefer_no_negotiation", "all/count")] == "by-construction"
    assert kind[("exp1_prefer_negotiation", "all/count")] == "by-construction"
    assert kind[("exp1_prefer_negotiation", "human_like_negotiation/count")] == "data"
    assert kind[("exp2_prefer_wizard", "human_like_wizard/count")] == "by-construction"
