"""The one definition of a fit result (`results/chapter4/<fit>/r<k>/fit.json`).

Written by the fit steps, read by Tables 4.1-4.3, the Section 4.9 correlations and the
Chapter 4 figures, so its fields are declared once here. Optional fields are left out of
the JSON when they do not apply (the uninstructed score belongs to the Distance fit; the
frozen policy, training trials and per-dyad accuracy to a negotiation layer; `start` to a
fit started from pinned parameters).
"""

from __future__ import annotations

import dataclasses
import json
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


@dataclass
class FitResult:
    """A fitted model: its parameters, how it was fitted, and how well it scores.

    model: the fit's id (a policy model, or a negotiation layer's id); replicate and seed:
    which of its seeded replicates this is, and the optimiser's seed; bounds: the search box
    it was fitted in; trace: [evaluations, best training error] after each generation;
    restarts: CMA-ES's runs; accuracy: per scorer ("model" and baselines; for a layer
    "with", "without", "uncoupled", "nearest_block") and set (train, test, all), as
    `pipeline.chapter4.fit.accuracy_summary` (mean, sd, n, by label kind, regime);
    conflicts: a layer's predicted conflicts per scorer and set beside the logs'
    (`pipeline.chapter4.conflicts.summary`).
    """

    model: str
    replicate: int
    seed: int
    profile: str
    optimiser: dict
    generations: int
    evaluations: int
    train_error: float
    parameters: dict[str, float]
    split: dict[str, str]
    bounds: dict[str, list[float]] | None = None
    trace: list[list[float]] | None = None
    restarts: list[dict] | None = None
    start: dict | None = None
    individual_model: str | None = None
    policy: dict[str, float] | None = None
    training_trials: list[dict] | None = None
    accuracy: dict[str, dict] = field(default_factory=dict)
    uninstructed: dict | None = None
    per_dyad: dict[str, float] | None = None
    conflicts: dict[str, dict] | None = None

    def parameter_arrays(self) -> dict[str, np.ndarray]:
        """The parameters as one-set arrays, as `dnf_core` takes them."""
        return {k: np.array([v]) for k, v in self.parameters.items()}

    def policy_arrays(self) -> dict[str, np.ndarray]:
        """A negotiation layer's frozen policy parameters as one-set arrays."""
        if self.policy is None:
            raise ValueError(f"{self.model} is not a negotiation layer: it has no policy")
        return {k: np.array([v]) for k, v in self.policy.items()}

    def to_json(self) -> str:
        fields = dataclasses.asdict(self)
        return json.dumps({k: v for k, v in fields.items() if v is not None}, indent=2) + "\n"

    @classmethod
    def read(cls, path: Path | str) -> FitResult:
        data = json.loads(Path(path).read_text())
        known = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(data) - known)
        if unknown:
            raise ValueError(f"{path}: unknown fit-result fields {unknown}")
        return cls(**data)


def read_fits(paths: Iterable[Path | str]) -> dict[str, list[FitResult]]:
    """Fit results by fit id, each id's replicates in order."""
    fits: dict[str, list[FitResult]] = {}
    for path in paths:
        result = FitResult.read(path)
        fits.setdefault(result.model, []).append(result)
    return {k: sorted(v, key=lambda f: f.replicate) for k, v in fits.items()}
