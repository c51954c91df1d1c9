"""Derived checks on cases whose answers are known by hand."""

import numpy as np
import pytest
from scipy import stats

from analysis import anova1
from analysis.consistency import (
    anova_from_summary,
    counts_from_z,
    counts_from_z_categories,
    d_from_f,
    implied_correlation,
    p_from_f,
    pooled_d,
)


def test_anova_from_summary_equals_anova_of_the_data():
    rng = np.random.default_rng(1)
    a, b = rng.normal(3, 1, 40), rng.normal(3.6, 1.3, 40)
    table = anova1([a, b])
    summary = anova_from_summary((a.mean(), b.mean()), (a.std(ddof=1), b.std(ddof=1)), (40, 40))
    assert summary["SS_Columns"] == pytest.approx(table.ss_columns)
    assert summary["SS_Error"] == pytest.approx(table.ss_error)
    assert summary["F"] == pytest.approx(table.f) and summary["p"] == pytest.approx(table.p)
    population = anova_from_summary((a.mean(), b.mean()), (a.std(), b.std()), (40, 40), sd_ddof=0)
    assert population["SS_Error"] == pytest.approx(table.ss_error)


def test_hand_computed_two_group_table():
    # means 1 and 3, SDs 1 and 1, n = 2 + 2: SS_columns = 4, SS_error = 2, F = 4 / (2/2) = 4
    t = anova_from_summary((1.0, 3.0), (1.0, 1.0), (2, 2))
    assert (t["SS_Columns"], t["SS_Error"], t["F"], t["df_Error"]) == (4.0, 2.0, 4.0, 2)
    assert t["p"] == pytest.approx(stats.f.sf(4.0, 1, 2))
    # F(1, 2) = T^2 with T ~ t(2): P(F > 4) = P(|T| > 2) = 1 - 2/sqrt(6)
    assert p_from_f(4.0, 1, 2) == pytest.approx(1 - 2 / np.sqrt(6), rel=1e-12)


def test_p_from_f_is_scipys_f_distribution_at_every_edge():
    """The direct call gives scipy.stats.f.sf's numbers exactly, at its support's edges too."""
    rng = np.random.default_rng(2)
    f, df1, df2 = rng.gamma(1.0, 3.0, 500), rng.integers(1, 5, 500), rng.integers(2, 200, 500)
    cases = list(zip(f, df1, df2, strict=True))
    cases += [(0.0, 1, 10), (np.inf, 1, 10), (-1.0, 1, 3), (np.nan, 1, 3), (17.03, 1, 78)]
    for f, df1, df2 in cases:
        np.testing.assert_equal(p_from_f(f, df1, df2), float(stats.f.sf(f, df1, df2)))


def test_d_from_f_and_pooled_d_agree():
    d = pooled_d(2.0, 1.0, 40, 1.5, 1.0, 40)
    assert d == pytest.approx(0.5)
    f = anova_from_summary((2.0, 1.5), (1.0, 1.0), (40, 40))["F"]
    assert d_from_f(f, 40, 40) == pytest.approx(0.5)


def test_implied_correlation_inside_and_outside_bounds():
    # SD 1 and 1, difference 1: d_z = 1 needs SD(diff) = 1 -> r = 0.5
    assert implied_correlation(1.0, 1.0, 1.0, 1.0) == pytest.approx(0.5)
    # d_z = 0.4 needs SD(diff) = 2.5 > s1 + s2 = 2: impossible (r < -1)
    assert implied_correlation(0.4, 1.0, 1.0, 1.0) < -1


def test_counts_from_z_solve_table_5_13_uniquely_when_categories_exhaust_n():
    # each z alone has a mirrored solution (p and 1 - p give the same |z| and se) ...
    assert counts_from_z(-0.2295, 40, 40, 5e-5) == [(15, 16), (24, 25)]
    # ... but 0, 1 and 2 conflicts exhaust the 40 participants of each condition
    solutions = counts_from_z_categories([-0.2295, -0.5008, 1.0615], 40, 40, 5e-5)
    assert solutions == [((24, 25), (10, 12), (6, 3))]
