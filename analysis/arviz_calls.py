"""Every ArviZ call of the project, in one module (ArviZ 0.23 now, 1.x on Python 3.12)."""

from __future__ import annotations

import arviz as az
import numpy as np


def hdi(draws: np.ndarray, prob: float) -> tuple[float, float]:
    """Highest-density interval of a 1-D array of posterior draws."""
    low, high = az.hdi(np.asarray(draws, dtype=float), hdi_prob=prob)
    return float(low), float(high)


def convergence(idata, var_name: str) -> tuple[float, float]:
    """R-hat and bulk effective sample size of one variable."""
    summary = az.summary(idata, var_names=[var_name], kind="diagnostics")
    return float(summary["r_hat"].iloc[0]), float(summary["ess_bulk"].iloc[0])
