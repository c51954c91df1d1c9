"""The closed-loop pace calibration: the interpolation on a closed-form case, its refusals,
and a think time that lengthens the simulated sessions."""

import pytest

from pipeline.synthetic.pace import PaceCalibration, calibrate, interpolate, mean_session_time
from pipeline.synthetic.sessions import SessionSettings
from tests.pipeline.synthetic.test_sessions import LAYER, POLICY


def test_a_linear_session_time_gives_its_exact_think_time():
    grid = [0.0, 5.0, 10.0, 20.0]
    times = [100 + 40 * t for t in grid]  # 40 s more a session per second of think time
    assert interpolate(grid, times, 300.0) == pytest.approx(5.0)
    assert interpolate(grid, times, 700.0) == pytest.approx(15.0)


@pytest.mark.parametrize(
    "times, target, message",
    [
        ([100, 90, 300], 200, "do not rise with the think time"),
        ([100, 200, 300], 400, "outside the 100.0-300.0 s"),
    ],
)
def test_a_grid_that_cannot_settle_the_target_is_refused(times, target, message):
    with pytest.raises(ValueError, match=message):
        interpolate([0, 5, 10], times, target)


def test_the_record_keeps_the_grid_it_came_from():
    calibration = PaceCalibration("exp1", "no_negotiation", 3, (0.0, 10.0))
    record = calibrate(lambda t: 60 + 30 * t, calibration, 210.0)
    assert record["think_s"] == pytest.approx(5.0)
    assert [g["session_time_s"] for g in record["grid"]] == [60.0, 360.0]


def test_thinking_longer_lengthens_the_sessions():
    calibration = PaceCalibration("exp1", "no_negotiation", 2, (0.0, 6.0))
    at = mean_session_time(SessionSettings(participants=2), POLICY, LAYER, 3, calibration)
    quick, slow = at(0.0), at(6.0)
    # 8 characters of at least 5 blocks, the person deciding for at least some of them
    assert slow > quick + 8 * 6.0
