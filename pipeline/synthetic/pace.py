"""The one closed-loop setting fitted to the thesis: how long the simulated person takes per
block (Chapter 5's sessions last about 10 s a block, Section 5.9; the simulator's hand alone
places one every 2 s).

The person's think time (`HumanSettings.think_s`, the mean of a gamma-distributed pause
before each of the person's decisions) is set so that the calibration condition's mean
session time equals the thesis's printed mean (config `closed_loop.calibration`: by default
Experiment 1 without the negotiation layer, Table 5.2's 495.8 s). The sessions are simulated
on a stated grid of think times, on the first participants of that experiment, with the run's
seed; the calibrated value interpolates linearly between the two grid points whose times
bracket the target. That one number is calibration, not evidence; every other closed-loop
number (the other conditions' times, robot shares, conflicts, Experiment 2) is a prediction.
"""

from __future__ import annotations

import dataclasses
import functools
import json
from collections.abc import Callable, Mapping, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from multiprocessing import get_context
from pathlib import Path

import numpy as np
from threadpoolctl import threadpool_limits

from pipeline.measures.hrc import objective_measures
from pipeline.synthetic.sessions import SessionSettings, simulate_sessions


@dataclass(frozen=True)
class PaceCalibration:
    """What is calibrated and how (config closed_loop.calibration)."""

    experiment: str
    condition: str
    participants: int
    think_s: tuple[float, ...]


def interpolate(grid: Sequence[float], times: Sequence[float], target: float) -> float:
    """The think time whose session time is target, linear between the bracketing grid
    points; ValueError when the times do not rise with the think time or miss the target."""
    grid, times = np.asarray(grid, dtype=float), np.asarray(times, dtype=float)
    if np.any(np.diff(grid) <= 0) or np.any(np.diff(times) <= 0):
        raise ValueError(
            f"session times {np.round(times, 1).tolist()} s at think times {grid.tolist()} s "
            "do not rise with the think time; expected a rising grid of times"
        )
    if not times[0] <= target <= times[-1]:
        raise ValueError(
            f"the target {target} s lies outside the {times[0]:.1f}-{times[-1]:.1f} s the "
            f"think times {grid.tolist()} s give; widen closed_loop.calibration.think_s"
        )
    return float(np.interp(target, times, grid))


def mean_session_time(
    settings: SessionSettings,
    policy: Mapping[str, float],
    layer: Mapping[str, float],
    seed: int,
    calibration: PaceCalibration,
) -> Callable[[float], float]:
    """think_s -> the calibration condition's mean session time (s) over its first
    participants, each on its own seeded random stream, as the full run simulates them (a
    picklable function, so the grid's points can run in processes of their own)."""
    return functools.partial(
        _mean_session_time,
        settings=settings,
        policy=policy,
        layer=layer,
        seed=seed,
        calibration=calibration,
    )


def _mean_session_time(think_s: float, *, settings, policy, layer, seed, calibration) -> float:
    first = [f"{calibration.experiment}_p{k + 1:02d}" for k in range(calibration.participants)]
    human = dataclasses.replace(settings.human, think_s=float(think_s))
    with threadpool_limits(1):  # whatever BLAS threads the job was given (sessions._shard)
        characters, _, _ = simulate_sessions(
            dataclasses.replace(settings, human=human), policy, layer, seed, only=first
        )
    measures = objective_measures(characters)
    chosen = measures[
        (measures.condition == calibration.condition) & (measures.measure == "completion_time")
    ]
    return float(chosen.value.mean())


def calibrate(
    session_time: Callable[[float], float],
    calibration: PaceCalibration,
    target_s: float,
    workers: int = 1,
) -> dict:
    """The calibrated think time and the grid it came from (a JSON-ready record); the grid's
    points on `workers` processes (each point is a run of its own)."""
    if workers > 1:
        with ProcessPoolExecutor(workers, mp_context=get_context("spawn")) as pool:
            times = list(pool.map(session_time, calibration.think_s))
    else:
        times = [session_time(t) for t in calibration.think_s]
    think = interpolate(calibration.think_s, times, target_s)
    return {
        "think_s": round(think, 3),
        "target_s": target_s,
        "experiment": calibration.experiment,
        "condition": calibration.condition,
        "participants": calibration.participants,
        "grid": [
            {"think_s": float(t), "session_time_s": round(s, 3)}
            for t, s in zip(calibration.think_s, times, strict=True)
        ],
    }


def read_pace(path: Path | str) -> float:
    """The calibrated think time of a calibrate-pace record."""
    return float(json.loads(Path(path).read_text())["think_s"])
