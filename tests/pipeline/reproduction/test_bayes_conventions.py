"""The search for the Bayesian tables' conventions: its enumerations, a planted convention
it must find, and what it finds in the thesis's own numbers."""

import numpy as np
import pytest

from analysis.bayesian import correlated_ttest, normalise
from analysis.granularity import PrintedSummary, check_mean_sd, pairings, samples_with_summary
from pipeline.reproduction import bayes_conventions as bc
from pipeline.reproduction.compare import read_reported
from pipeline.reproduction.match import tolerance


@pytest.mark.parametrize(
    "mean, sd",
    [(0.145833, 0.171), (0.0833, 0.149), (0.3, 0.31), (0.2, 0.5), (0.21, 0.3), (0.01, 0.05)],
)
def test_listed_samples_exist_exactly_when_granularity_says_they_do(mean, sd):
    mean_tol, sd_tol = 0.5 * 10 ** -len(str(mean).split(".")[1]), 0.0005
    printed = PrintedSummary(mean, mean_tol, sd, sd_tol, 16, granularity=3)
    listed, exact = samples_with_summary(printed), check_mean_sd(printed)
    assert bool(listed) == exact.possible
    for counts in listed:
        values = np.repeat(np.arange(len(counts)) / 3, counts)
        assert abs(values.mean() - mean) <= mean_tol + 1e-12
        assert abs(values.std(ddof=1) - sd) <= sd_tol + 1e-12


@pytest.mark.parametrize("a, b, n", [(7, 4, 16), (3, 3, 5), (10, 12, 14)])
def test_two_value_pairings_are_counted_in_closed_form(a, b, n):
    # 2 x 2 tables with margins (n - a, a) and (n - b, b): the overlap k runs over an interval
    tables = pairings((n - a, a), (n - b, b))
    assert len(tables) == min(a, b) - max(0, a + b - n) + 1
    for t in tables:
        assert [sum(r) for r in t] == [n - a, a] and [sum(c) for c in zip(*t, strict=True)] == [
            n - b,
            b,
        ]


def test_pairings_keep_both_margins():
    tables = pairings((24, 10, 6), (25, 12, 3))
    assert len({str(t) for t in tables}) == len(tables) > 100
    assert all([sum(c) for c in zip(*t, strict=True)] == [25, 12, 3] for t in tables)


def _known_printed(cells: dict) -> tuple[dict, dict]:
    printed = {k: f"{v:.4g}" for k, v in cells.items()}
    known = {k: (float(p), tolerance(p, "ok", float(p), k[2])) for k, p in printed.items()}
    return known, printed


def test_a_planted_convention_is_found_and_the_others_are_not(monkeypatch):
    """Print a table from known data under one convention (max, runs 2, 'model lower'); the
    search must name that convention, and not the one the thesis's Table 6.8 uses."""
    model = np.repeat([0.0, 1.0, 2.0], [6, 6, 4])
    other = np.repeat([0.0, 1.0, 2.0], [10, 4, 2])
    x, y = normalise(model, other, "max")
    r = correlated_ttest(x, y, rope=0.2, runs=2)
    cells = {
        ("6.8", "conflicts", "model_better"): r.p_above,
        ("6.8", "conflicts", "negligible"): r.p_rope,
        ("6.8", "conflicts", "human_better"): r.p_below,
        ("6.8", "conflicts", "rope"): 0.2,
    }
    known, printed = _known_printed(cells)
    monkeypatch.setattr(
        bc,
        "pinned_samples",
        lambda _: {("6.8", "conflicts"): bc.PinnedPairs("planted", [(model, other)])},
    )
    found = bc.reproductions(known, printed)
    whole = found.groupby(["normalise", "runs", "label"]).reproduced.all()
    assert whole[("max", 2, "model lower")]
    assert not whole[("none", 1, "model higher")]
    assert "max, 2, model lower" in bc.settled(found)["every cell"].iloc[0]


@pytest.fixture(scope="module")
def thesis(root):
    reported = read_reported(root / "data" / "reported" / "thesis_numbers.csv")
    readable = reported[reported.status.isin(["ok", "garbled"]) & reported.value.notna()]
    readable = readable[readable.column != "jb_p"]
    known = {
        (r.table, r.row, r.column): (
            float(r.value),
            tolerance(r.printed, r.status, float(r.value), r.column),
        )
        for r in readable.itertuples()
    }
    return known, {(r.table, r.row, r.column): r.printed for r in readable.itertuples()}


def test_table_6_4_pins_one_conflict_sample_per_condition_and_five_pairings(thesis):
    pinned = bc.pinned_samples(thesis[0])
    pairs = pinned[("6.8", "conflicts")].pairs
    assert len(pairs) == 5
    model, other = pairs[0]
    assert sorted(model * 3) == [0] * 9 + [1] * 7 and sorted(other * 3) == [0] * 12 + [1] * 4


def test_the_thesis_numbers_settle_table_6_8s_conflicts_and_nothing_settles_5_10s(thesis):
    found = bc.reproductions(*thesis)
    settled = bc.settled(found).set_index(["table", "row"])["every cell"]
    assert settled[("6.8", "conflicts")] == "none, 1, model higher"
    assert settled[("5.10", "conflicts")] == "none"


def test_tail_order_follows_the_printed_means(thesis):
    order = bc.tail_order(thesis[0]).set_index(["table", "row"])["label the means allow"]
    assert set(order[order.index.get_level_values(0) == "5.10"]) == {"model higher"}
    assert order[("6.8", "conflicts")] == "model higher"
    assert order[("6.8", "completion_time")] == order[("6.8", "robot_task_share")] == "model lower"


def _printed_row(model: np.ndarray, other: np.ndarray, divisor: float, rope: float) -> dict:
    """Table 5.10's completion-time row and Table 5.7's means and SDs, printed from data
    rescaled by a known divisor (x: the model, as baycomp is called)."""
    x, y = normalise(model, other, "fixed", divisor)
    r = correlated_ttest(x, y, rope=rope, runs=1)
    cells = {
        ("5.10", "completion_time", "model_better"): r.p_below,  # P(model - other > rope)
        ("5.10", "completion_time", "negligible"): r.p_rope,
        ("5.10", "completion_time", "human_better"): r.p_above,
        ("5.10", "completion_time", "rope"): rope,
    }
    for name, values in (("negotiation", model), ("wizard", other)):
        cells[("5.7", "completion_time", f"{name}/mean")] = round(values.mean(), 2)
        cells[("5.7", "completion_time", f"{name}/sd")] = round(values.std(ddof=1), 2)
    return cells


@pytest.mark.parametrize(("divisor", "admits"), [(1000.0, "neither none nor max"), (1.0, "none")])
def test_a_planted_rescaling_is_read_back_from_the_printed_tails(divisor, admits):
    rng = np.random.default_rng(5)
    other = rng.normal(464.0, 76.0, 40)
    model = other + rng.normal(22.0, 40.0, 40)
    rope = 0.01 if divisor > 1 else 10.0
    known, _ = _known_printed(_printed_row(model, other, divisor, rope))
    row = bc.implied_rescaling(known).set_index(["table", "row"]).loc[("5.10", "completion_time")]
    low, high = (float(v) for v in row["over the rounding"].split(" to "))
    assert low <= divisor <= high and high - low < 0.05 * divisor
    assert row["rescaling it admits"] == admits


def test_the_printed_tails_read_table_5_10s_time_as_divided_by_1000(thesis):
    rows = bc.implied_rescaling(thesis[0]).set_index(["table", "row"])
    time = rows.loc[("5.10", "completion_time")]
    low, high = (float(v) for v in time["over the rounding"].split(" to "))
    assert low <= 1000 <= high and high - low < 10  # 22.35 s between the means: 0.02234
    assert time["rescaling it admits"] == "neither none nor max"
    assert rows.loc[("5.10", "robot_task_share"), "rescaling it admits"] == "none"
    # conflicts are whole counts: no maximum lies between 0.80 and 0.98, and no 1 either
    assert rows.loc[("5.10", "conflicts"), "rescaling it admits"] == "neither none nor max"
    # Table 6.8's conflicts, settled by the pinned data as unscaled, read the same way here
    assert rows.loc[("6.8", "conflicts"), "rescaling it admits"] == "none"
