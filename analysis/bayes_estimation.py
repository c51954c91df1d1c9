"""Bayesian estimation of a paired difference with PyMC (beside baycomp's closed form).

Model (Kruschke's BEST for one sample, on differences standardised by their SD so the
priors are weakly informative whatever the units): d / s ~ StudentT(nu, mu, sigma),
mu ~ Normal(0, 2), sigma ~ HalfNormal(2), nu - 1 ~ Exponential(1/29). The posterior of
s * mu is the mean difference; its 95% HDI and the shares of draws below, inside and above
the ROPE are reported. One compiled model is reused for every measure (pm.Data).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np
import pymc as pm

from analysis.arviz_calls import convergence, hdi


@dataclass(frozen=True)
class SamplerSettings:
    draws: int = 1000
    tune: int = 1000
    chains: int = 2
    target_accept: float = 0.9
    hdi_prob: float = 0.95

    def describe(self) -> str:
        return (
            f"PyMC {pm.__version__} NUTS, {self.chains} chains x {self.draws} draws after "
            f"{self.tune} tuning steps, target_accept {self.target_accept}, sequential"
        )


@dataclass(frozen=True)
class PairedEstimate:
    mean: float
    hdi_low: float
    hdi_high: float
    p_below: float  # share of draws of the mean difference below -rope
    p_rope: float
    p_above: float
    rope: float
    r_hat: float
    ess_bulk: float


class PairedDifferenceModel:
    """A compiled model for n paired differences; ``fit`` samples it for one data set.

    ``likelihood="normal"`` drops the Student-t's free nu: differences of counts are mostly
    exact ties, and a Student-t fits many identical values by shrinking sigma towards 0
    (an unbounded likelihood), which NUTS cannot sample; a normal likelihood has no such
    spike.
    """

    def __init__(self, n: int, likelihood: Literal["student_t", "normal"] = "student_t") -> None:
        if likelihood not in ("student_t", "normal"):
            raise ValueError(f"likelihood must be 'student_t' or 'normal', got {likelihood!r}")
        with pm.Model() as self.model:
            self._data = pm.Data("d", np.zeros(n))
            mu = pm.Normal("mu", 0.0, 2.0)
            sigma = pm.HalfNormal("sigma", 2.0)
            if likelihood == "student_t":
                nu = pm.Exponential("nu_minus_one", 1 / 29)
                pm.StudentT("obs", nu=nu + 1, mu=mu, sigma=sigma, observed=self._data)
            else:
                pm.Normal("obs", mu=mu, sigma=sigma, observed=self._data)
        self.n, self.likelihood = n, likelihood

    def fit(
        self, d: np.ndarray, rope: float, seed: int, settings: SamplerSettings
    ) -> PairedEstimate:
        d = np.asarray(d, dtype=float)
        if d.shape != (self.n,):
            raise ValueError(f"expected {self.n} paired differences, got shape {d.shape}")
        scale = d.std(ddof=1) or 1.0
        with self.model:
            pm.set_data({"d": d / scale})
            idata = pm.sample(
                draws=settings.draws,
                tune=settings.tune,
                chains=settings.chains,
                cores=1,
                target_accept=settings.target_accept,
                random_seed=seed,
                progressbar=False,
                compute_convergence_checks=False,
            )
        draws = scale * idata.posterior["mu"].to_numpy().ravel()
        low, high = hdi(draws, settings.hdi_prob)
        r_hat, ess = convergence(idata, "mu")
        return PairedEstimate(
            mean=float(draws.mean()),
            hdi_low=low,
            hdi_high=high,
            p_below=float(np.mean(draws < -rope)),
            p_rope=float(np.mean(np.abs(draws) <= rope)),
            p_above=float(np.mean(draws > rope)),
            rope=float(rope),
            r_hat=r_hat,
            ess_bulk=ess,
        )
