"""The thesis's figure look shared by the chapters' figures: MATLAB's colours, axis units."""

from __future__ import annotations

MATLAB_COLOURS = ("#0072BD", "#D95319")  # MATLAB's first two default line colours
UNITS = {
    "completion_time": "time (s)",
    "robot_task_share": "share of blocks",
    "conflicts": "number of conflicts",
}
