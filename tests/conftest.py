"""Shared fixtures: the repository root and one synthetic cohort per session."""

from pathlib import Path

import pytest
import yaml

from pipeline.synthetic.hrc import simulate_hrc

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def root() -> Path:
    return ROOT


@pytest.fixture(scope="session")
def targets() -> dict:
    return yaml.safe_load((ROOT / "config" / "synthetic_targets.yaml").read_text())


@pytest.fixture(scope="session")
def cohort(targets):
    return simulate_hrc(targets, n_participants=40, within_subject_correlation=0.5, seed=123)
