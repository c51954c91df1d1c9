"""Difference-of-proportion z (Eq 5.1-5.2) against statsmodels and Table 5.13."""

import pytest
from statsmodels.stats.proportion import proportions_ztest

from analysis import difference_of_proportions


@pytest.mark.parametrize("c1,n1,c2,n2", [(24, 40, 25, 40), (6, 40, 3, 40), (13, 30, 30, 45)])
def test_matches_statsmodels(c1, n1, c2, n2):
    ours = difference_of_proportions(c1, n1, c2, n2)
    z, p_larger = proportions_ztest([c1, c2], [n1, n2], alternative="larger")
    _, p_two = proportions_ztest([c1, c2], [n1, n2], alternative="two-sided")
    _, p_smaller = proportions_ztest([c1, c2], [n1, n2], alternative="smaller")
    assert ours.z == pytest.approx(z, rel=1e-12)
    assert ours.p_upper == pytest.approx(p_larger, rel=1e-10)
    assert ours.p_lower == pytest.approx(p_smaller, rel=1e-10)
    assert ours.p_two_sided == pytest.approx(p_two, rel=1e-10)


@pytest.mark.parametrize(
    "model,human,z,p",
    [(24, 25, -0.2295, 0.591), (10, 12, -0.5008, 0.692), (6, 3, 1.0615, 0.144)],
)
def test_reproduces_table_5_13_from_the_counts_its_z_values_imply(model, human, z, p):
    """The printed z values are met by these counts of 40 (a worked example from the thesis);
    the printed p values are the one-sided upper tail."""
    result = difference_of_proportions(model, 40, human, 40)
    assert result.z == pytest.approx(z, abs=5e-5)
    assert result.p_upper == pytest.approx(p, abs=5e-4)


def test_rejects_impossible_counts():
    with pytest.raises(ValueError, match="count1"):
        difference_of_proportions(41, 40, 3, 40)
    with pytest.raises(ValueError, match="undefined"):
        difference_of_proportions(0, 40, 0, 40)
