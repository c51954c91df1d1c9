"""Paired re-analysis against pingouin (an independent implementation) on the same data."""

import numpy as np
import pandas as pd
import pingouin
import pytest
from scipy import stats

from analysis.within_subject import holm, paired_comparison


@pytest.fixture
def pair():
    rng = np.random.default_rng(12)
    x = rng.normal(3.6, 0.7, 40)
    return x, 0.6 * x + rng.normal(1.2, 0.5, 40)


def test_against_pingouin(pair):
    x, y = pair
    result = paired_comparison(x, y, bound=0.3)
    t = pingouin.ttest(x, y, paired=True)
    assert result.t == pytest.approx(t["T"].iloc[0])
    assert result.t_p == pytest.approx(t["p_val"].iloc[0])
    w = pingouin.wilcoxon(x, y)
    assert result.wilcoxon_w == pytest.approx(w["W_val"].iloc[0])
    assert result.wilcoxon_p == pytest.approx(w["p_val"].iloc[0])
    long = pd.DataFrame(
        {
            "s": np.tile(np.arange(40), 2),
            "c": np.repeat(["a", "b"], 40),
            "v": np.concatenate([x, y]),
        }
    )
    rm = pingouin.rm_anova(data=long, dv="v", within="c", subject="s")
    assert result.rm_f == pytest.approx(rm["F"].iloc[0])
    assert result.rm_p == pytest.approx(rm["p_unc"].iloc[0])
    tost = pingouin.tost(x, y, bound=0.3, paired=True)
    assert result.tost_p == pytest.approx(tost["pval"].iloc[0])


def test_two_condition_identities(pair):
    x, y = pair
    result = paired_comparison(x, y, bound=0.3)
    assert result.rm_f == pytest.approx(result.t**2)  # RM-ANOVA with 2 levels = paired t squared
    assert result.anova_f == pytest.approx(stats.f_oneway(x, y).statistic)


def test_holm_matches_pingouin():
    p = [0.01, 0.04, 0.03, 0.2]
    reject, ref = pingouin.multicomp(p, method="holm")
    np.testing.assert_allclose(holm(p), ref)


def test_rejects_unmatched():
    with pytest.raises(ValueError, match="matched"):
        paired_comparison(np.ones(5), np.ones(4), bound=1)
