"""A pinned start (config chapter4.start) reaches every fit through the command line: the fit
records it with its error replayed on the training data, and a GA of one individual and no
generations (the start itself) returns it as the fit, with that error."""

import json

import numpy as np
import pytest

from dnf_core.negotiation import as_policy
from pipeline import config as pipeline_config
from pipeline.chapter4.result import FitResult
from pipeline.cli.main import main
from tests.conftest import ROOT
from tests.pipeline.chapter4.cohort import fit_input_dir, write_cohort

CONFIG = pipeline_config.load(ROOT / "config" / "config.yaml", ROOT / "config" / "test.yaml")
POLICY = {"tau": 7.0, "h": -2.7, "c_e": 7.4, "s_e": 1.25, "c_i": 12.0, "s_i": 13.0,
          "beta": 8.0, "c_gi": -2.0, "s_w": 10.0}  # fmt: skip


@pytest.fixture(scope="module")
def cohort(tmp_path_factory):
    """The test config's small motion cohort and fitting input, written as the pipeline does."""
    return write_cohort(tmp_path_factory.mktemp("cohort"), CONFIG)


def _arguments(cohort, experiment: str, pinned: dict, out) -> list[str]:
    section = CONFIG["chapter4"]
    settings = {
        "profile": "pinned",
        "optimiser": {"optimizer": "ga", "population": 1, "max_generations": 0,
                      "stall_generations": 1},
        "grid_cell_m": section["grid_cell_m"],
        "train_share": section["train_share"],
        "substeps": section["substeps"],
        "bounds": section["bounds"],
        "negotiation_training": section["negotiation_training"],
    }  # fmt: skip
    start = {"source": "a test's start", "note": "pinned by hand", "parameters": pinned}
    return [
        "--fit-input", str(fit_input_dir(cohort, experiment)),
        "--replicate", "1",
        "--seed", str(CONFIG["seed"]),
        "--settings", json.dumps(settings),
        "--start", json.dumps(start),
        "--workers", "1",
        "--checkpoint", str(out / "checkpoint.pkl"),
        "--out", str(out / "fit.json"),
        "--replay", str(out / "replay.parquet"),
    ]  # fmt: skip


def _started(fit: FitResult, pinned: dict) -> None:
    assert fit.start is not None and fit.start["parameters"] == pinned
    assert fit.start["replayed_train_error"] == pytest.approx(fit.train_error)
    np.testing.assert_allclose([fit.parameters[k] for k in pinned], list(pinned.values()))


def test_the_command_line_delivers_a_pinned_start_to_a_policy_fit(cohort, tmp_path):
    args = _arguments(cohort, "individual", POLICY, tmp_path)
    assert main(["fit-policy", "--model", "distance", *args]) == 0
    _started(FitResult.read(tmp_path / "fit.json"), POLICY)


@pytest.mark.parametrize("layer", ["distance", "colour_distance_serial"])
def test_the_command_line_delivers_a_pinned_start_to_every_layer_fit(cohort, tmp_path, layer):
    policy = tmp_path / "policy"
    model = "distance" if layer == "distance" else "colour_distance"
    assert (
        main(["fit-policy", "--model", model, *_arguments(cohort, "individual", POLICY, policy)])
        == 0
    )
    pinned = {k: float(v[0]) for k, v in as_policy(POLICY).items()} | {"c_i": 5.0, "s_i": 2.0}
    args = _arguments(cohort, "dyadic", pinned, tmp_path)
    command = ["fit-negotiation", "--layer", layer, "--individual-fit", str(policy / "fit.json")]
    assert main([*command, *args]) == 0
    _started(FitResult.read(tmp_path / "fit.json"), pinned)
