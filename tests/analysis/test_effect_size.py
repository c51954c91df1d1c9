"""Cohen's d and d_z against t statistics from scipy and pingouin's d."""

import numpy as np
import pingouin
import pytest
from scipy import stats

from analysis import cohens_d, cohens_dz


@pytest.fixture
def samples():
    rng = np.random.default_rng(8)
    x = rng.normal(5, 1.5, 30)
    return x, 0.6 * x + rng.normal(1.5, 1.0, 30)


def test_pooled_d_from_independent_t(samples):
    x, y = samples
    t = stats.ttest_ind(x, y).statistic  # pooled-variance t
    d = cohens_d(x, y)
    assert d.value == pytest.approx(t * np.sqrt(1 / 30 + 1 / 30), rel=1e-12)
    assert d.kind == "d" and "pooled" in d.denominator


def test_pooled_d_matches_pingouin(samples):
    x, y = samples
    ref = pingouin.compute_effsize(x, y, paired=False, eftype="cohen")
    assert cohens_d(x, y).value == pytest.approx(ref, rel=1e-10)


def test_dz_from_paired_t(samples):
    x, y = samples
    t = stats.ttest_rel(x, y).statistic
    dz = cohens_dz(x, y)
    assert dz.value == pytest.approx(t / np.sqrt(30), rel=1e-12)
    assert dz.kind == "d_z"


def test_dz_rejects_unequal_sizes():
    with pytest.raises(ValueError, match="equal sizes"):
        cohens_dz([1, 2, 3], [1, 2])
