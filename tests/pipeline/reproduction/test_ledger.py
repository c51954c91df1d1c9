"""The ledger's derived checks on cases whose answers are known."""

import numpy as np
import pandas as pd
import pytest

from analysis import anova1
from pipeline.reproduction import ledger
from pipeline.reproduction.compare import COLUMNS as COMPARISON_COLUMNS
from pipeline.reproduction.compare import read_reported
from tests.conftest import ROOT


def reported_frame(rows):
    frame = pd.DataFrame(rows, columns=["table", "row", "column", "printed"])
    frame["value"] = frame["printed"].str.replace("p<", "").astype(float)
    frame["status"] = "ok"
    frame["bound"] = np.where(frame["printed"].str.startswith("p<"), "<", "")
    return frame


def anova_rows(table, a, b, f_override=None):
    t = anova1([a, b])
    g = lambda v: f"{v:.6g}"  # noqa: E731 - MATLAB-like printing
    f = f_override if f_override is not None else g(t.f)
    return [
        (table, "Columns", "SS", g(t.ss_columns)),
        (table, "Columns", "df", "1"),
        (table, "Columns", "MS", g(t.ms_columns)),
        (table, "Columns", "F", f),
        (table, "Columns", "p", g(t.p)),
        (table, "Error", "SS", g(t.ss_error)),
        (table, "Error", "df", "78"),
        (table, "Error", "MS", g(t.ms_error)),
        (table, "Total", "SS", g(t.ss_total)),
        (table, "Total", "df", "79"),
    ]


@pytest.fixture
def groups():
    rng = np.random.default_rng(2)
    return rng.normal(440, 64, 40), rng.normal(495, 58, 40)


def test_a_table_printed_from_real_data_is_consistent(groups):
    rows = ledger.derived_rows(reported_frame(anova_rows("A.1", *groups)))
    assert len(rows) >= 9 and (rows.verdict == "match").all()


def test_a_wrong_f_is_flagged_with_a_reason(groups):
    table = ledger.derived_rows(reported_frame(anova_rows("A.1", *groups, f_override="99.5")))
    bad = ledger.inconsistencies(table)
    # the F is not its MS ratio, and the (correct) p is not the p of that F
    assert list(zip(bad.table, bad.row, bad.column, strict=True)) == [
        ("A.1", "Columns", "F"),
        ("A.1", "Columns", "p"),
    ]
    assert "Columns MS / Error MS" in bad.reason.iloc[0]
    assert "p from F" in bad.reason.iloc[1]


def test_printed_bound_is_an_inequality():
    rows = [
        ("text_5.9", "time_per_block_negotiation", "F", "1.37"),
        ("text_5.9", "time_per_block_negotiation", "p", "p<0.9"),  # true bound
        ("text_5.9", "time_per_block_no_negotiation", "F", "7.16"),
        ("text_5.9", "time_per_block_no_negotiation", "p", "p<0.001"),  # false: p(7.16) = 0.009
    ]
    table = ledger.derived_rows(reported_frame(rows)).set_index("row")
    assert table.loc["time_per_block_negotiation", "verdict"] == "match"
    assert table.loc["time_per_block_no_negotiation", "verdict"] == "differs"


def _d_reading(reported, printed: str | None = None) -> pd.Series:
    """Table 5.1's time row of the d readings, with its printed d replaced if given."""
    if printed is not None:
        reported = reported.copy()
        cell = (
            (reported.table == "5.1")
            & (reported.row == "completion_time")
            & (reported.column == "cohen_d")
        )
        reported.loc[cell, ["printed", "value"]] = [printed, float(printed)]
    table = ledger.dz_diagnostics(ledger.build(reported, pd.DataFrame(columns=COMPARISON_COLUMNS)))
    return table.set_index(["table", "measure"]).loc[("5.1", "completion_time")]


def test_each_printed_d_is_read_as_d_and_as_d_z():
    reported = read_reported(ROOT / "data" / "reported" / "thesis_numbers.csv")
    # printed 0.4234: A.1's F = 17.03 gives the pooled d 0.9228, and as d_z it needs
    # SD(diff) = 55.6 / 0.4234 = 131.3 > 64.18 + 57.78 = 121.96: no correlation allows it
    row = _d_reading(reported)
    assert row["pooled d (most precise source)"].startswith("0.9228 (Table A.1's F)")
    assert row["d_z possible"] == "no" and float(row["implied r"]) < -1
    assert row["reading the numbers admit"] == "neither"
    # planted: the F's own d is read as d
    assert _d_reading(reported, "0.9228")["reading the numbers admit"] == "d"
    # planted: a d above the pooled d fits only as a d_z, with the r it needs
    planted = _d_reading(reported, "1.5000")
    assert planted["pooled d matches"] == "no"
    r = float(planted["implied r"])
    assert 0.5 < r < 1 and planted["reading the numbers admit"] == f"d_z, if r = {r:.2f}"


def test_thesis_ledger_finds_the_known_inconsistencies():
    reported = read_reported(ROOT / "data" / "reported" / "thesis_numbers.csv")
    rows = ledger.derived_rows(reported)
    bad = ledger.inconsistencies(rows)
    keys = set(zip(bad.table, bad.row, bad.column, strict=True))
    assert ("5.1", "completion_time", "cohen_d") in keys  # 0.4234 vs pooled d 0.91
    assert ("A.1", "Error", "SS") in keys  # 283250.8 vs 290846 from Table 5.2's SDs
    # Section 5.9: "32 out of 33 who preferred the layer", but Q2 counts 30 who did; and
    # "a total of 25" who preferred the more human-like one, but its 16 + 11 make 27
    assert ("text_5.9", "exp1_prefer_negotiation", "all/count") in keys
    assert ("text_5.9", "exp2_preferred_the_more_human_like", "all/count") in keys
    assert ("text_5.9", "exp2_prefer_wizard", "all/count") not in keys  # 20 = Q2's 20
    # Table 5.10's robot-task-share shares: 1 - 1.46e-14 - 4.09e-13 prints as 1.0000000000
    # at the 10 decimals of its 0.9999999999
    assert ("5.10", "robot_task_share", "negligible") in keys
    assert ("5.10", "conflicts", "negligible") not in keys  # 1 - 0.00088 - 2.34e-06: 0.999
    assert ("5.6", "conflicts/negotiation", "jb_p") in keys  # counts pinned by Table 5.13
    fine = rows[(rows.table == "A.1") & (rows.row == "Columns") & (rows.column == "F")]
    assert "match" in set(fine.verdict)  # F = its own MS ratio
    z = rows[(rows.table == "5.13") & (rows.column == "p")]
    assert (z.verdict == "match").all()  # one-sided upper-tail p of the printed z


def car_anova_rows(groups, f_override=None):
    """A Table 6.6 printed from three groups of 16 (the Wizard's trial positions)."""
    t = anova1(groups)
    g = lambda v: f"{v:.6g}"  # noqa: E731
    return [
        ("6.6", "Columns", "SS", g(t.ss_columns)),
        ("6.6", "Columns", "df", "2"),
        ("6.6", "Columns", "MS", g(t.ms_columns)),
        ("6.6", "Columns", "F", f_override or g(t.f)),
        ("6.6", "Columns", "p", g(t.p)),
        ("6.6", "Error", "SS", g(t.ss_error)),
        ("6.6", "Error", "df", "45"),
        ("6.6", "Error", "MS", g(t.ms_error)),
        ("6.6", "Total", "SS", g(t.ss_total)),
        ("6.6", "Total", "df", "47"),
    ]


def test_chapter_6_anova_checks_use_its_own_design():
    rng = np.random.default_rng(5)
    groups = [rng.normal(m, 7, 16) for m in (57, 53, 51)]
    table = ledger.derived_rows(reported_frame(car_anova_rows(groups))).set_index(["row", "column"])
    assert (table["verdict"] == "match").all()
    assert table.loc[("Columns", "p"), "method"] == "p from F(2, 45)"
    bad = ledger.derived_rows(reported_frame(car_anova_rows(groups, f_override="9.5")))
    assert set(
        bad.loc[bad["verdict"] == "differs", "row"]
        + "/"
        + bad.loc[bad["verdict"] == "differs", "column"]
    ) == {"Columns/F", "Columns/p"}


def test_thesis_chapter_6_numbers():
    """On the transcribed thesis: Table 6.6 and the text's order F values hold; Table 6.8's
    completion-time shares add up to 1.000014, not 1."""
    rows = ledger.derived_rows(read_reported(ROOT / "data/reported/thesis_numbers.csv"))
    six = rows[rows["table"].isin(["6.6", "text_6.6", "6.8"])].set_index(["table", "row", "column"])
    assert (six.loc["6.6", "verdict"] == "match").all()
    assert six.loc[("text_6.6", "order_all", "p"), "recomputed"] == pytest.approx(0.0320, abs=5e-4)
    assert six.loc[("6.8", "completion_time", "negligible"), "verdict"] == "differs"
    assert six.loc[("6.8", "robot_task_share", "negligible"), "verdict"] == "match"


def test_the_ledger_names_count_summaries_no_data_can_give():
    reported = read_reported(ROOT / "data" / "reported" / "thesis_numbers.csv")
    built = ledger.build(reported, pd.DataFrame(columns=ledger.COLUMNS))
    table = ledger.granularity_diagnostics(built).set_index(["table", "mean, SD"])
    # Table 5.7's wizard conflicts: 40 counts with mean 0.45 have a sample SD of 0.6385 at
    # the nearest (25 zeros, 12 ones, 3 twos), never 0.63; 0.63 is their population SD
    wizard = table.loc[("5.7", "wizard: 0.45, 0.63")]
    assert wizard["sample SD"] == "impossible (nearest 0.45, 0.6385)"
    assert wizard["population SD"] == "possible"
    assert table.loc[("5.2", "negotiation: 0.73, 0.78"), "sample SD"] == "possible"


def test_each_d_is_also_judged_from_its_appendix_f():
    """Appendix A's F pins a pooled d to four digits where the means' table gives two-decimal
    SDs: d = sqrt(F (n1 + n2) / (n1 n2)), so Table A.1's F = 17.03 gives 0.9228, not 0.4234."""
    reported = read_reported(ROOT / "data" / "reported" / "thesis_numbers.csv")
    rows = ledger.derived_rows(reported)
    from_f = rows[rows.method == "pooled-SD d from Table A.1's F"]
    assert list(zip(from_f.table, from_f.row, strict=True)) == [("5.1", "completion_time")]
    assert from_f.recomputed.iloc[0] == pytest.approx(np.sqrt(17.03 * 80 / 1600))
    assert from_f.verdict.iloc[0] == "differs"
