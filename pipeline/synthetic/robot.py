"""The robot arm of the HRC sessions (Chapter 5) as a planar kinematic model.

The thesis used a Franka Emika Panda driven through libfranka (Section 5.2) and gives no
timings, so every constant here is an ASSUMPTION stated in the config (closed_loop.robot):
the end effector moves in straight lines over the table with a minimum-jerk profile at a
mean Cartesian speed, grasping and placing take fixed times, and between actions the arm
returns to a ready position on its side of the table. Decisions reach the controller only
at two moments of each action (Section 5.2): at the ready position and at the
ready-to-grasp pose above the chosen block; once the grasp starts it cannot be changed.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class RobotSettings:
    """The arm's kinematics and its decision loop (all assumptions)."""

    ready_xy: tuple[float, float] = (-0.25, 0.28)  # m: above the block line, robot's side
    speed_m_s: float = 0.15  # mean Cartesian speed of a move (a cautious collaborative arm)
    min_move_s: float = 1.0  # the shortest move (accelerate, settle)
    grasp_s: float = 2.5  # descend, close the gripper, lift
    place_s: float = 2.0  # descend, open, lift
    wait_s: float = 1.0  # a waiting decision is read again after this (Section 5.3)


def _minimum_jerk(s: np.ndarray) -> np.ndarray:
    s = np.clip(s, 0.0, 1.0)
    return s**3 * (10 - 15 * s + 6 * s**2)


class Arm:
    """The end effector's planar path: a start and straight minimum-jerk moves."""

    def __init__(self, settings: RobotSettings) -> None:
        self.s = settings
        self.moves: list[tuple[float, float, np.ndarray, np.ndarray]] = []
        self.home = np.asarray(settings.ready_xy, dtype=float)

    def end(self) -> np.ndarray:
        return self.moves[-1][3] if self.moves else self.home

    def move_to(self, t0: float, xy: np.ndarray) -> float:
        """A move from where the last one ends to xy starting at t0; its arrival time."""
        start = self.end()
        duration = max(self.s.min_move_s, float(np.hypot(*(xy - start))) / self.s.speed_m_s)
        self.moves.append((t0, duration, start, np.asarray(xy, dtype=float)))
        return t0 + duration

    def hold(self, t0: float, seconds: float) -> float:
        """Stay where the last move ends (a grasp or a place) for `seconds`."""
        return t0 + seconds

    def xy(self, t: float) -> np.ndarray:
        position = self.home
        for t0, duration, start, goal in self.moves:
            if t < t0:
                break
            position = start + _minimum_jerk(np.array((t - t0) / duration)) * (goal - start)
        return position
