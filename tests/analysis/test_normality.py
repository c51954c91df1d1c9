"""Jarque-Bera: statistic against scipy, and the MATLAB-compatible p branch."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import stats

from analysis.normality import (
    P_MAX,
    P_MIN,
    critical_values,
    jarque_bera,
    jb_statistic,
    p_value,
    shipped_table,
)


def test_statistic_and_chi2_p_match_scipy():
    rng = np.random.default_rng(11)
    for n in (8, 40, 500):
        x = rng.gamma(2.0, size=n)
        ref = stats.jarque_bera(x)
        ours = jarque_bera(x)
        assert ours.statistic == pytest.approx(ref.statistic, rel=1e-12)
        assert ours.p_chi2 == pytest.approx(ref.pvalue, rel=1e-10)


def test_lower_clamp_is_exact_and_flagged():
    x = np.r_[np.zeros(35), 10.0 * np.ones(5)]  # strongly skewed
    result = jarque_bera(x)
    assert result.p_matlab == P_MIN == 0.001
    assert result.p_bound == "lower"
    assert result.h == 1


def test_upper_clamp_is_exact_and_flagged():
    x = stats.norm.ppf((np.arange(1, 41) - 0.5) / 40)  # as normal as 40 values get
    result = jarque_bera(x)
    assert result.p_matlab == P_MAX == 0.5
    assert result.p_bound == "upper"
    assert result.h == 0


def test_interpolated_p_has_no_flag_and_lies_inside_bounds():
    rng = np.random.default_rng(2)
    x = rng.standard_t(5, size=40)
    stat = jb_statistic(x)
    cv = critical_values(40)
    if cv.min() < stat < cv.max():
        result = jarque_bera(x)
        assert result.p_bound is None and P_MIN < result.p_matlab < P_MAX


def test_large_n_tends_to_chi_square():
    table = shipped_table()
    limit = stats.chi2.isf(table.alphas, df=2)
    assert critical_values(10**8) == pytest.approx(limit, rel=1e-4)
    stat = stats.chi2.isf(0.05, df=2)
    p, bound = p_value(stat, 10**8)
    assert bound is None and p == pytest.approx(0.05, rel=1e-3)


def test_small_samples_differ_from_chi_square():
    # at n = 10 the 5% critical value is far below chi2(2)'s 5.99 (known small-sample bias)
    assert critical_values(10)[list(shipped_table().alphas).index(0.05)] < 3.0


@settings(max_examples=60, deadline=None)
@given(n=st.integers(5, 3000), a=st.floats(0, 40), b=st.floats(0, 40))
def test_p_is_monotone_in_the_statistic(n, a, b):
    low, high = sorted((a, b))
    assert p_value(low, n)[0] >= p_value(high, n)[0]


def test_shipped_table_agrees_with_a_fresh_monte_carlo():
    """A fresh, smaller, independently seeded simulation: the share of its JB values above
    each shipped critical value must equal alpha within 4 combined standard errors."""
    table = shipped_table()
    rng = np.random.default_rng(987654)
    m = 20_000
    for n in (10, 40):
        i = list(table.sizes).index(n)
        fresh = jb_statistic(rng.standard_normal((m, n)))
        for j, alpha in enumerate(table.alphas):
            if alpha < 0.01:
                continue  # too few exceedances in 20 000 draws for a meaningful check
            exceed = np.mean(fresh > table.values[i, j])
            se = np.sqrt(alpha * (1 - alpha) * (1 / m + 1 / table.replicates))
            assert abs(exceed - alpha) < 4 * se, (n, alpha, exceed)


def test_rejects_tiny_or_constant_samples():
    with pytest.raises(ValueError, match="below the smallest"):
        jarque_bera(np.array([1.0, 2.0, 3.0]))
    with pytest.raises(ValueError, match="constant"):
        jarque_bera(np.ones(20))
