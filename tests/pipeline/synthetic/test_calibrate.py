import numpy as np
import pytest

from pipeline.precision import half_unit
from pipeline.synthetic.calibrate import Target, calibrate


@pytest.mark.parametrize(
    "printed,expected",
    [("0.03", 0.005), ("440.2", 0.05), ("9.15531e-05", 5e-11), ("79", 0.5), ("p<0.0091", 5e-5)],
)
def test_half_unit_of_printed_precision(printed, expected):
    assert half_unit(printed) == pytest.approx(expected)


def test_calibrate_hits_window_on_integer_lattice():
    rng = np.random.default_rng(0)
    target = Target(mean=5.85, sd=2.28, mean_tol=0.005, sd_tol=0.005)
    values = calibrate(rng.normal(5, 2, 40), np.arange(0, 30), target)
    assert np.all(values == np.round(values)) and values.min() >= 0
    assert abs(values.mean() - 5.85) <= 0.005 + 1e-12
    assert abs(values.std(ddof=1) - 2.28) <= 0.005 + 1e-12


def test_calibrate_reports_unreachable_window():
    target = Target(mean=0.5, sd=3.0, mean_tol=0.005, sd_tol=0.005)
    with pytest.raises(ValueError, match="could not reach"):
        calibrate(np.zeros(10), np.array([0.0, 1.0]), target)


def test_a_mean_no_whole_counts_give_is_approached_as_closely_as_they_allow():
    # 12 participants' conflict counts sum to a whole number: 0.73 (Table 5.2) is no mean of them
    target = Target(0.73, 0.78, 0.005, 0.005)
    x0 = np.random.default_rng(3).normal(0.73, 0.78, 12)
    with pytest.raises(ValueError, match="could not reach"):
        calibrate(x0, np.arange(0.0, 10.0), target)
    values = calibrate(x0, np.arange(0.0, 10.0), target, closest=True)
    assert values.mean() in (8 / 12, 9 / 12)  # the two means either side of 0.73
    assert np.all(values == np.round(values))
