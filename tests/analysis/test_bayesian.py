"""The baycomp wrapper against the closed-form posterior (Student t with n-1 df)."""

import numpy as np
import pytest
from scipy import stats

from analysis.bayesian import correlated_ttest, normalise, posterior_from_tails


@pytest.fixture
def pair():
    rng = np.random.default_rng(21)
    x = rng.normal(0.46, 0.04, 40)
    return x, x + rng.normal(0.006, 0.03, 40)


def test_probabilities_equal_the_hand_computed_posterior(pair):
    x, y = pair
    rope = 0.01
    result = correlated_ttest(x, y, rope=rope, runs=1)
    diff = y - x
    n = diff.size
    scale = np.sqrt(diff.var(ddof=1) * (1 / n + 1 / (n - 1)))  # Nadeau-Bengio, n folds
    posterior = stats.t(df=n - 1, loc=diff.mean(), scale=scale)
    assert result.scale == pytest.approx(scale) and result.df == n - 1
    assert result.p_below == pytest.approx(posterior.cdf(-rope), rel=1e-9)
    assert result.p_above == pytest.approx(posterior.sf(rope), rel=1e-9)
    assert result.p_rope == pytest.approx(posterior.cdf(rope) - posterior.cdf(-rope), rel=1e-9)
    assert result.p_below + result.p_rope + result.p_above == pytest.approx(1.0)


def test_normalisations(pair):
    x, y = pair
    nx, ny = normalise(x, y, "max")
    assert max(nx.max(), ny.max()) == pytest.approx(1.0)
    fx, _ = normalise(x, y, "fixed", divisor=2.0)
    np.testing.assert_allclose(fx, x / 2)
    with pytest.raises(ValueError, match="divisor"):
        normalise(x, y, "fixed")


def test_a_rope_of_zero_leaves_the_two_tails_of_the_student_t_posterior():
    x = np.array([1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
    y = x + np.array([0.1, 0.3, -0.1, 0.2, 0.4, 0.0])
    result = correlated_ttest(x, y, rope=0.0)
    posterior = stats.t(df=result.df, loc=result.mean, scale=result.scale)
    assert result.p_rope == 0.0
    assert result.p_below == pytest.approx(posterior.cdf(0.0), rel=1e-9)
    assert result.p_below + result.p_above == pytest.approx(1.0)


def test_either_side_reads_its_own_tails(pair):
    """y clearly above x: y's "higher" tail is the large one; x's is the small one, and the
    two sides are the same test swapped (the posterior of x - y mirrors that of y - x)."""
    x, y = pair
    y = y + 0.05
    result = correlated_ttest(x, y, rope=0.01)
    swapped = correlated_ttest(y, x, rope=0.01)
    y_higher, y_lower = result.higher_lower(of_y=True)
    assert y_higher > 0.99 > 0.01 > y_lower
    assert result.higher_lower(of_y=False) == pytest.approx((y_lower, y_higher))
    assert swapped.higher_lower(of_y=False) == pytest.approx((y_higher, y_lower))


@pytest.mark.parametrize(
    ("shift", "rope", "runs"), [(0.02, 0.01, 1), (-0.03, 0.02, 10), (0.0, 0.05, 1)]
)
def test_two_tails_give_back_baycomps_posterior(shift, rope, runs):
    rng = np.random.default_rng(11)
    x = rng.normal(0.5, 0.1, 40)
    y = x + rng.normal(shift, 0.05, 40)
    result = correlated_ttest(x, y, rope=rope, runs=runs)
    inverted = posterior_from_tails(result.p_below, result.p_above, rope, result.df)
    assert inverted.mean == pytest.approx(result.mean, rel=1e-6, abs=1e-9)
    assert inverted.scale == pytest.approx(result.scale, rel=1e-6)


def test_tails_that_leave_no_rope_are_refused():
    with pytest.raises(ValueError, match="summing below 1"):
        posterior_from_tails(0.6, 0.5, 0.1, 39)
    with pytest.raises(ValueError, match="positive ROPE"):
        posterior_from_tails(0.01, 0.02, 0.0, 39)
