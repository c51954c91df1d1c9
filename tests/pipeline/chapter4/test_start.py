"""The pinned starting parameters (config chapter4.start) are the fits they say they are:
replayed on the default cohort's training data, each gives its recorded training error."""

from pathlib import Path

import numpy as np
import pytest
import yaml

from dnf_core.negotiation import NEGOTIATION_PARAMETERS, layer_error, layer_inputs
from dnf_core.policies import PARAMETERS, replay_error
from pipeline import config as pipeline_config
from pipeline.chapter4.fit import as_params
from pipeline.chapter4.run import Chapter4Settings, _training_rows, prepare
from pipeline.ingest.motion import TABLES, write_parquet
from pipeline.measures.motion import fit_input
from pipeline.motion_study import INDIVIDUAL_MODELS, NEGOTIATION_LAYERS
from pipeline.synthetic.motion import motion_settings, simulate_motion
from tests.conftest import ROOT

CONFIG = pipeline_config.load(ROOT / "config" / "config.yaml")
START = CONFIG["chapter4"]["start"]
pytestmark = pytest.mark.skipif(START is None, reason="the default config pins no start")


@pytest.fixture(scope="module")
def cohort(tmp_path_factory):
    """The default config's motion cohort and fitting input, written as the pipeline does."""
    root = tmp_path_factory.mktemp("cohort")
    settings = motion_settings(CONFIG["synthetic"]["motion"])
    for experiment in ("individual", "dyadic"):
        logs = simulate_motion(experiment, CONFIG["seed"], settings)
        for name in TABLES:
            write_parquet(root / experiment / f"{name}.parquet", logs[name])
        samples = fit_input(logs["samples"], logs["picks"], CONFIG["motion"]["downsample"])
        write_parquet(root / f"{experiment}_fit_input.parquet", samples)
    return root


def _settings() -> Chapter4Settings:
    section = CONFIG["chapter4"]
    return Chapter4Settings(
        seed=CONFIG["seed"],
        profile=section["profile"],
        optimiser=section["profiles"][section["profile"]],
        grid_cell_m=section["grid_cell_m"],
        train_share=section["train_share"],
        substeps=section["substeps"],
        negotiation_training=section["negotiation_training"],
    )


def _pins() -> dict:
    return yaml.safe_load((ROOT / START).read_text())


def test_the_pins_say_where_they_come_from():
    provenance = _pins()["provenance"]
    assert {"command", "commit", "config"} <= set(provenance)
    assert "thesis_profile.yaml" in provenance["config"]
    assert len(provenance["commit"]) == 40


def test_each_pinned_policy_replays_its_recorded_training_error(cohort):
    pins = _pins()["fits"]
    for model, condition in INDIVIDUAL_MODELS.items():
        job = prepare(
            _settings(), cohort / "individual_fit_input.parquet", cohort / "individual",
            condition, model == "colour_distance", False,
        )  # fmt: skip
        train = job.scenes.subset(job.rows("train"))
        genes = np.array([[pins[model]["parameters"][p] for p in PARAMETERS]])
        assert replay_error(as_params(genes), train, 4)[0] == pytest.approx(
            pins[model]["train_error"], abs=1e-12
        ), model


def test_each_pinned_layer_replays_its_recorded_training_error(cohort):
    pins = _pins()["fits"]
    for layer_id, spec in NEGOTIATION_LAYERS.items():
        job = prepare(
            _settings(), cohort / "dyadic_fit_input.parquet", cohort / "dyadic",
            spec.condition, spec.condition != "distance", True,
        )  # fmt: skip
        rows, _ = _training_rows(job, Path(cohort / "dyadic"), spec.styles)
        policy = {k: np.array([v]) for k, v in pins[spec.model]["parameters"].items()}
        train = layer_inputs(policy, job.scenes.subset(rows), job.settings.substeps)
        pin = pins[f"negotiation_{layer_id}"]
        genes = np.array([[pin["parameters"][p] for p in NEGOTIATION_PARAMETERS]])
        assert layer_error(as_params(genes, NEGOTIATION_PARAMETERS), train, 4)[0] == pytest.approx(
            pin["train_error"], abs=1e-12
        ), layer_id
