"""The one definition of a fit result (`results/chapter4/<model>/fit.json`).

Written by the fit steps, read by Tables 4.1-4.3, the Section 4.9 correlations and the
Chapter 4 figures, so its fields are declared once here. Optional fields are left out of
the JSON when they do not apply (the uninstructed score belongs to the Distance fit, the
training trials and per-dyad accuracy to the negotiation layer).
"""

from __future__ import annotations

import dataclasses
import json
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


@dataclass
class FitResult:
    """A fitted model: its parameters, how it was fitted, and how well it scores.

    accuracy: per scorer ("model", baselines; "with"/"without" for the layer) and set
    (train, test, all), {"mean", "sd", "n"} as `pipeline.chapter4.fit.accuracy_summary`.
    """

    model: str
    profile: str
    ga: dict
    generations: int
    train_error: float
    parameters: dict[str, float]
    split: dict[str, str]
    individual_model: str | None = None
    training_trials: list[dict] | None = None
    accuracy: dict[str, dict] = field(default_factory=dict)
    uninstructed: dict | None = None
    per_dyad: dict[str, float] | None = None

    def parameter_arrays(self) -> dict[str, np.ndarray]:
        """The parameters as one-set arrays, as `dnf_core.policies` takes them."""
        return {k: np.array([v]) for k, v in self.parameters.items()}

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


def read_fits(paths: list[Path | str]) -> dict[str, FitResult]:
    """Fit results by model name."""
    fits = [FitResult.read(p) for p in paths]
    return {f.model: f for f in fits}
