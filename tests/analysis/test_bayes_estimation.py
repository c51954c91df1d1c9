"""The PyMC paired-difference model recovers a known difference."""

import numpy as np
import pytest

from analysis.bayes_estimation import PairedDifferenceModel, SamplerSettings


@pytest.fixture(scope="module")
def model():
    return PairedDifferenceModel(200)


def test_recovers_a_known_difference_within_its_hdi(model):
    rng = np.random.default_rng(5)
    d = rng.normal(0.5, 1.0, 200)
    fit = model.fit(d, rope=0.1, seed=11, settings=SamplerSettings(draws=500, tune=500))
    assert fit.hdi_low < 0.5 < fit.hdi_high
    assert fit.mean == pytest.approx(0.5, abs=0.2)
    assert fit.p_below + fit.p_rope + fit.p_above == pytest.approx(1.0)
    assert fit.p_above > 0.95  # a difference of 0.5 sits well above a ROPE of 0.1
    assert fit.r_hat < 1.05


def test_same_seed_same_posterior_and_units_follow_the_data(model):
    rng = np.random.default_rng(6)
    d = rng.normal(0.0, 1.0, 200)
    settings = SamplerSettings(draws=300, tune=300)
    a = model.fit(d, rope=0.2, seed=3, settings=settings)
    b = model.fit(d, rope=0.2, seed=3, settings=settings)
    assert a == b
    scaled = model.fit(100 * d, rope=20, seed=3, settings=settings)
    assert scaled.mean == pytest.approx(100 * a.mean, rel=1e-9)  # standardised internally
    assert scaled.p_rope == pytest.approx(a.p_rope)
