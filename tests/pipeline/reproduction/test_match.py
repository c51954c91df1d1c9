"""The match rule's truncation: only in a table the thesis is shown to truncate."""

import pandas as pd

from pipeline.reproduction.compare import compare, read_reported
from pipeline.reproduction.match import by_truncation
from tests.conftest import ROOT


def test_a_cut_value_matches_only_in_a_truncating_table():
    share = 148 / 336  # 0.440476...: Table 6.4 prints 0.44047
    assert by_truncation("6.4", 0.44047, 0.000005, share)
    assert not by_truncation("5.7", 0.44047, 0.000005, share)  # a rounding table
    assert not by_truncation("6.4", 0.44047, 0.000005, 0.440481)  # cut, it reads 0.44048
    assert not by_truncation("6.4", 0.44047, 0.000005, 0.440469)  # below the printed digits


def test_table_6_4s_share_matches_as_truncated_and_says_so():
    reported = read_reported(ROOT / "data" / "reported" / "thesis_numbers.csv")
    values = pd.DataFrame(
        {"row": ["robot_task_share", "completion_time"], "column": ["model/mean", "model/mean"],
         "value": [148 / 336, 54.2084]}
    )  # fmt: skip
    rows = compare(reported, "6.4", values).set_index("row")
    assert rows.loc["robot_task_share", "verdict"] == "match"
    assert rows.loc["robot_task_share", "truncated"]
    assert rows.loc["completion_time", "verdict"] == "differs"  # 54.2084 neither rounds nor cuts
    assert not rows.loc["completion_time", "truncated"]
