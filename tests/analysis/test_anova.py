"""anova1 and Tukey-Kramer against scipy and statsmodels on the same data."""

import numpy as np
import pandas as pd
import pytest
import statsmodels.formula.api as smf
from scipy import stats
from statsmodels.stats.anova import anova_lm
from statsmodels.stats.multicomp import pairwise_tukeyhsd

from analysis import anova1, tukey_kramer


@pytest.fixture
def groups():
    rng = np.random.default_rng(3)
    return {
        "a": rng.normal(10, 2, 12),
        "b": rng.normal(11.5, 2, 17),
        "c": rng.normal(9, 3, 9),
    }


def test_f_and_p_match_scipy(groups):
    table = anova1(groups)
    ref = stats.f_oneway(*groups.values())
    assert table.f == pytest.approx(ref.statistic, rel=1e-12)
    assert table.p == pytest.approx(ref.pvalue, rel=1e-10)


def test_sums_of_squares_match_statsmodels(groups):
    frame = pd.DataFrame(
        [(k, v) for k, values in groups.items() for v in values], columns=["g", "y"]
    )
    ref = anova_lm(smf.ols("y ~ C(g)", data=frame).fit())
    table = anova1(groups).to_frame().set_index("Source")
    assert table.loc["Columns", "SS"] == pytest.approx(ref.loc["C(g)", "sum_sq"], rel=1e-10)
    assert table.loc["Error", "SS"] == pytest.approx(ref.loc["Residual", "sum_sq"], rel=1e-10)
    assert table.loc["Error", "df"] == ref.loc["Residual", "df"]
    assert table.loc["Total", "SS"] == pytest.approx(
        ((frame.y - frame.y.mean()) ** 2).sum(), rel=1e-10
    )
    assert list(table.index) == ["Columns", "Error", "Total"]


def test_tukey_kramer_matches_statsmodels_and_scipy(groups):
    ours = tukey_kramer(groups, alpha=0.05).to_frame()
    values = np.concatenate(list(groups.values()))
    labels = np.repeat(list(groups), [len(v) for v in groups.values()])
    ref = pairwise_tukeyhsd(values, labels, alpha=0.05)
    ref_frame = pd.DataFrame(ref.summary().data[1:], columns=ref.summary().data[0])
    scipy_ref = stats.tukey_hsd(*groups.values())
    ci = scipy_ref.confidence_interval(0.95)
    for row in ours.itertuples():
        match = ref_frame[(ref_frame.group1 == row.group_i) & (ref_frame.group2 == row.group_j)]
        # statsmodels reports mean_j - mean_i; multcompare reports mean_i - mean_j
        assert row.difference == pytest.approx(-float(match.meandiff.iloc[0]), abs=1e-4)
        i, j = row.i - 1, row.j - 1
        assert row.p == pytest.approx(scipy_ref.pvalue[i, j], rel=1e-6, abs=1e-9)
        assert row.lower == pytest.approx(ci.low[i, j], rel=1e-6)
        assert row.upper == pytest.approx(ci.high[i, j], rel=1e-6)


def test_two_groups_tukey_p_equals_anova_p():
    rng = np.random.default_rng(5)
    x, y = rng.normal(0, 1, 40), rng.normal(0.4, 1, 40)
    assert tukey_kramer([x, y]).table.p.iloc[0] == pytest.approx(anova1([x, y]).p, rel=1e-6)


def test_rejects_bad_groups():
    with pytest.raises(ValueError, match="at least two groups"):
        anova1([[1.0, 2.0]])
    with pytest.raises(ValueError, match="NaN"):
        anova1([[1.0, np.nan], [1.0, 2.0]])
