"""Jarque-Bera: statistic against scipy, MATLAB jbtest's grid and p rule, its documented example."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy import stats
from scipy.interpolate import PchipInterpolator

from analysis.normality import (
    MATLAB_ALPHAS,
    MATLAB_SIZES,
    P_MAX,
    P_MIN,
    critical_values,
    jarque_bera,
    jb_statistic,
    p_value,
    shipped_table,
)
from pipeline.reproduction.external import carbig_mpg, jbtest_example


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
    for n in (10, 40, 500):
        i = list(table.sizes).index(n)
        fresh = jb_statistic(rng.standard_normal((m, n)))
        for j, alpha in enumerate(table.alphas):
            if alpha < 0.01:
                continue  # too few exceedances in 20 000 draws for a meaningful check
            exceed = np.mean(fresh > table.values[i, j])
            se = np.sqrt(alpha * (1 - alpha) * (1 / m + 1 / table.replicates[i]))
            assert abs(exceed - alpha) < 4 * se, (n, alpha, exceed)


def test_shipped_table_is_on_matlabs_grid_with_its_errors_stated():
    table = shipped_table()
    assert len(table.alphas) == 17 and len(table.sizes) == 32  # + the chi-square row: 33
    np.testing.assert_allclose(table.alphas, MATLAB_ALPHAS, rtol=1e-6)
    assert tuple(table.sizes) == MATLAB_SIZES
    # quantiles of one sample fall as alpha rises; every cell has a positive error estimate
    assert np.all(np.diff(table.values, axis=1) <= 0)
    assert table.se.shape == table.values.shape and np.all(table.se[3:] > 0)
    # every row: a tail probability's Monte-Carlo error sqrt(alpha (1 - alpha) / N) <= 1e-4,
    # one unit of the four decimals the thesis prints
    assert np.all(np.sqrt(0.25 / table.replicates) <= 1e-4)


def test_p_is_where_the_alpha_spline_meets_the_statistic():
    """MATLAB's rule: p solves pchip_alpha(cv)(p) = JB. Inverting the other way round
    (a pchip of alpha over the critical values) gives a different p between the knots."""
    table = shipped_table()
    rng = np.random.default_rng(5)
    for n in (16, 40, 137):
        cv = critical_values(n)
        spline = PchipInterpolator(table.alphas, cv)
        for stat in rng.uniform(cv[-1], cv[0], size=20):
            p, bound = p_value(stat, n)
            assert bound is None
            assert spline(p) == pytest.approx(stat, rel=1e-10)
    cv = critical_values(40)
    stat = float(PchipInterpolator(table.alphas, cv)(0.35))  # between the knots 0.25 and 0.5
    order = np.argsort(cv)
    inverse = float(PchipInterpolator(cv[order], table.alphas[order])(stat))
    assert p_value(stat, 40)[0] == pytest.approx(0.35, abs=1e-9)
    assert abs(inverse - 0.35) > 1e-3


def test_matlab_documentation_example_carbig_mpg():
    """MATLAB's jbtest page: load carbig; [h,p] = jbtest(MPG,0.01) gives h = 1, p = 0.0022,
    and jbstat = 18.2275. Our table is our own Monte Carlo, so p may differ from MATLAB's
    by the two tables' errors: we allow half a printed unit plus two of our standard errors."""
    mpg = carbig_mpg()
    assert np.isnan(mpg).sum() == 8  # jbtest ignores the NaNs
    result = jarque_bera(mpg, alpha=0.01)
    assert result.n == 398
    assert round(result.statistic, 4) == 18.2275
    assert result.h == 1 and result.p_bound is None
    assert abs(result.p_matlab - 0.0022) <= 0.00005 + 2 * result.p_mc_se
    assert set(jbtest_example().verdict) == {"match"}  # the ledger's row of it


def test_edge_cases_follow_jbtest():
    two = jarque_bera(np.array([1.0, 5.0]))  # jbtest: JBSTAT = 1/3, P = 1, H = 0, CV = NaN
    assert (two.statistic, two.p_matlab, two.h) == (1 / 3, 1.0, 0) and np.isnan(two.critical_value)
    assert jb_statistic(np.array([1.0, 5.0])) == pytest.approx(1 / 3)  # the constant it is
    with_nan = jarque_bera(np.r_[np.arange(20.0) ** 2, np.nan])
    assert with_nan.n == 20
    assert with_nan.p_matlab == jarque_bera(np.arange(20.0) ** 2).p_matlab
    three = jarque_bera(np.array([0.0, 1.0, 3.0]))  # n = 3 is MATLAB's smallest tabulated size
    assert three.p_bound == "upper"
    with pytest.raises(ValueError, match="at least 2"):
        jarque_bera(np.array([1.0, np.nan]))
    with pytest.raises(ValueError, match="constant"):  # jbtest(ones(1,10)): JB is 0/0
        jarque_bera(np.ones(10))
    with pytest.raises(ValueError, match="alpha"):
        jarque_bera(np.arange(10.0), alpha=0.6)
