"""Monte Carlo power of the Chapter 5 tests against statsmodels' analytic power."""

import numpy as np
import pytest
from statsmodels.stats.power import TTestIndPower, TTestPower

from analysis.effect_size import pooled_sd
from analysis.power import power_for_difference, shifted_pairs

RESAMPLES = 4000
MC_TOLERANCE = 0.035  # about 4.5 binomial SDs at power 0.5 and 4000 resamples


def _normal_pairs(rho: float, n: int = 20000, seed: int = 3) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return rng.multivariate_normal([10.0, 10.0], [[4.0, 4.0 * rho], [4.0 * rho, 4.0]], size=n)


@pytest.mark.parametrize("rho", [0.0, 0.6])
def test_paired_t_power_matches_the_analytic_power_on_normal_data(rho):
    pairs = _normal_pairs(rho)
    curve = power_for_difference(
        pairs[:, 0], pairs[:, 1], 1.0, [10, 20, 40], RESAMPLES, 0.05, np.random.default_rng(1)
    )
    for n, mc in zip(curve.n, curve.monte_carlo["paired t"], strict=True):
        exact = TTestPower().power(effect_size=curve.d_z, nobs=n, alpha=0.05)
        assert mc == pytest.approx(exact, abs=MC_TOLERANCE)
    assert curve.analytic["paired t"][1] == pytest.approx(
        TTestPower().power(effect_size=curve.d_z, nobs=20, alpha=0.05)
    )


def test_anova_power_matches_two_independent_groups_when_conditions_do_not_correlate():
    pairs = _normal_pairs(0.0)
    curve = power_for_difference(
        pairs[:, 0], pairs[:, 1], 1.0, [10, 40], RESAMPLES, 0.05, np.random.default_rng(2)
    )
    for n, mc in zip(curve.n, curve.monte_carlo["anova"], strict=True):
        exact = TTestIndPower().power(effect_size=curve.d, nobs1=n, ratio=1.0, alpha=0.05)
        assert mc == pytest.approx(exact, abs=MC_TOLERANCE)


def test_correlated_conditions_make_the_paired_t_stronger_than_the_anova():
    pairs = _normal_pairs(0.6)
    curve = power_for_difference(
        pairs[:, 0], pairs[:, 1], 1.0, [20], RESAMPLES, 0.05, np.random.default_rng(4)
    )
    assert curve.monte_carlo["paired t"][0] > curve.monte_carlo["anova"][0] + 0.2


def test_no_difference_rejects_at_about_alpha():
    pairs = _normal_pairs(0.0)
    curve = power_for_difference(
        pairs[:, 0], pairs[:, 1], 0.0, [30], RESAMPLES, 0.05, np.random.default_rng(5)
    )
    assert curve.monte_carlo["paired t"][0] == pytest.approx(0.05, abs=0.015)
    assert curve.monte_carlo["anova"][0] == pytest.approx(0.05, abs=0.015)


def test_the_shift_sets_the_mean_difference_and_keeps_the_spread():
    pairs = _normal_pairs(0.3, n=50)
    shifted = shifted_pairs(pairs[:, 0], pairs[:, 1], -2.5)
    assert (shifted[:, 0] - shifted[:, 1]).mean() == pytest.approx(-2.5)
    np.testing.assert_allclose(shifted.std(axis=0), pairs.std(axis=0))
    np.testing.assert_allclose(np.corrcoef(shifted.T), np.corrcoef(pairs.T))
    # equal n: the pooled SD is the root mean of the two variances (Cohen's d's denominator)
    a, b = pairs[:, 0], pairs[:, 1]
    assert pooled_sd(a, b) == pytest.approx(np.sqrt((a.var(ddof=1) + b.var(ddof=1)) / 2))


def test_a_spread_without_variance_has_no_power_and_no_analytic_value():
    curve = power_for_difference(
        [1.0, 1.0, 1.0], [1.0, 1.0, 1.0], 0.0, [5], 50, 0.05, np.random.default_rng(0)
    )
    assert curve.monte_carlo == {"anova": (0.0,), "paired t": (0.0,)}
    assert np.isnan(curve.analytic["paired t"][0])


def test_the_n_for_a_goal_is_the_first_grid_point_that_reaches_it():
    pairs = _normal_pairs(0.0)
    curve = power_for_difference(
        pairs[:, 0], pairs[:, 1], 1.0, [5, 20, 80, 160], 1000, 0.05, np.random.default_rng(6)
    )
    assert curve.n_for(0.8, "paired t") == 80  # analytic: 0.32 at n = 20, 0.88 at 80
    assert curve.n_for(0.999999, "anova") is None


def test_bad_input_is_named():
    with pytest.raises(ValueError, match="at least 2 participants"):
        power_for_difference([1.0], [2.0], 0.0, [5], 10, 0.05, np.random.default_rng(0))
    with pytest.raises(ValueError, match="finite"):
        shifted_pairs([1.0, np.nan], [2.0, 3.0], 0.0)
