"""The shipped reference fits are what they say they are: fitted to the default cohort (its
fitting inputs' SHA-256 as recorded), and each replays its recorded training error with
this code, so a change to the models that would move them fails here."""

import numpy as np
import pandas as pd
import pytest

from dnf_core.negotiation import NEGOTIATION_PARAMETERS, layer_error
from dnf_core.policies import PARAMETERS, replay, replay_error
from pipeline import config as pipeline_config
from pipeline.chapter4.fit import as_params, dyad_interaction
from pipeline.chapter4.layer_fit import LAYER_BUCKETS, training_rows
from pipeline.chapter4.reference import cohort_match, column_sums, read_shipped
from pipeline.chapter4.run import Chapter4Settings, prepare
from pipeline.motion_study import INDIVIDUAL_MODELS, NEGOTIATION_LAYERS
from tests.conftest import ROOT
from tests.pipeline.chapter4.cohort import fit_input_dir, write_cohort

SHIPPED = ROOT / "data" / "chapter4" / "reference_fits"
CONFIG = pipeline_config.load(ROOT / "config" / "config.yaml")


@pytest.fixture(scope="module")
def cohort(tmp_path_factory):
    """The default config's motion cohort and fitting input, written as the pipeline does."""
    return write_cohort(tmp_path_factory.mktemp("cohort"), CONFIG)


def _settings() -> Chapter4Settings:
    section = CONFIG["chapter4"]
    return Chapter4Settings(
        seed=CONFIG["seed"], profile="reference", optimiser={},
        grid_cell_m=section["grid_cell_m"], train_share=section["train_share"],
        substeps=section["substeps"], bounds=section["bounds"],
        negotiation_training=section["negotiation_training"],
    )  # fmt: skip


def test_the_shipped_fits_were_fitted_to_the_default_cohort(cohort):
    """Byte for byte on the CPU they were made on; to floating-point rounding on another
    (their column sums), where the replays below show the fits see the same scenes."""
    provenance, fits = read_shipped(SHIPPED)
    inputs = {e: fit_input_dir(cohort, e) / "fit_input.parquet" for e in ("individual", "dyadic")}
    assert cohort_match(provenance, inputs) in ("bytes", "rounding")
    assert len(provenance["commit"]) == 40 and provenance["replicates"] == 3
    assert all(len(fits[f"negotiation_{k}"]) == 3 for k in NEGOTIATION_LAYERS)


def test_the_cohort_check_tells_rounding_from_another_cohort(cohort, tmp_path):
    provenance, _ = read_shipped(SHIPPED)
    samples = pd.read_parquet(fit_input_dir(cohort, "individual") / "fit_input.parquet")
    recorded = {**provenance, "fit_inputs": {"individual": "no such digest"}}
    recorded["fit_input_sums"] = {"individual": column_sums_of(samples, tmp_path / "a.parquet")}
    nudged = samples.assign(wrist_x=np.nextafter(samples["wrist_x"], np.inf))  # one ulp
    assert cohort_match(recorded, {"individual": _written(nudged, tmp_path / "b.parquet")}) == (
        "rounding"
    )
    moved = samples.assign(wrist_x=samples["wrist_x"] + 1e-4)  # 0.1 mm: another cohort
    other = cohort_match(recorded, {"individual": _written(moved, tmp_path / "c.parquet")})
    assert other == "other"


def _written(frame: pd.DataFrame, path):
    frame.to_parquet(path)
    return path


def column_sums_of(frame: pd.DataFrame, path) -> dict:
    return column_sums(_written(frame, path))


def test_each_shipped_policy_fit_replays_its_recorded_accuracies(cohort):
    _, fits = read_shipped(SHIPPED)
    settings = _settings()
    for model, condition in INDIVIDUAL_MODELS.items():
        job = prepare(
            settings, fit_input_dir(cohort, "individual"), condition,
            model == "colour_distance", False,
        )  # fmt: skip
        for fit in fits[model]:
            scored = job.score(replay(fit.parameter_arrays(), job.scenes, settings.substeps)[0])
            for part in ("train", "test"):
                assert scored[part]["mean"] == pytest.approx(
                    fit.accuracy["model"][part]["mean"], abs=1e-9
                ), (model, fit.replicate, part)


def test_each_shipped_fit_replays_its_recorded_training_error(cohort):
    _, fits = read_shipped(SHIPPED)
    settings = _settings()
    for model, condition in INDIVIDUAL_MODELS.items():
        job = prepare(
            settings, fit_input_dir(cohort, "individual"),
            condition, model == "colour_distance", False,
        )  # fmt: skip
        train = job.scenes.subset(job.rows("train"))
        fit = fits[model][0]
        genes = np.array([[fit.parameters[p] for p in PARAMETERS]])
        error = replay_error(as_params(genes), train, 4, substeps=settings.substeps)[0]
        assert error == pytest.approx(fit.train_error, abs=1e-12), model
    for layer_id, spec in NEGOTIATION_LAYERS.items():
        job = prepare(
            settings, fit_input_dir(cohort, "dyadic"),
            spec.condition, spec.condition != "distance", True,
        )  # fmt: skip
        interaction = dyad_interaction(job.index, fit_input_dir(cohort, "dyadic"))
        rows, _ = training_rows(job, interaction, spec.styles)
        fit = fits[f"negotiation_{layer_id}"][0]
        genes = np.array([[fit.parameters[p] for p in NEGOTIATION_PARAMETERS]])
        error = layer_error(
            fit.policy_arrays(), as_params(genes, NEGOTIATION_PARAMETERS),
            job.scenes.subset(rows), LAYER_BUCKETS, substeps=settings.substeps,
        )[0]  # fmt: skip
        assert error == pytest.approx(fit.train_error, abs=1e-12), layer_id


def test_figs_4_3_to_4_5_of_the_shipped_fits_show_one_peak_or_none(cohort):
    """Read as the thesis reads a field: at each figure's moment, every panel's field holds
    one block above threshold or none, never several (the panel title says 'undecided')."""
    import matplotlib.pyplot as plt

    from pipeline.exhibits.chapter4.figures import model_figures

    _, fits = read_shipped(SHIPPED)
    settings = _settings()
    individual = prepare(settings, fit_input_dir(cohort, "individual"), "distance", False, False)
    dyadic = prepare(settings, fit_input_dir(cohort, "dyadic"), "distance", False, True)
    figures = model_figures(
        individual, fits["distance"][0], dyadic, fits["negotiation_distance"][0]
    )
    assert set(figures) == {
        "first_approach",
        "second_approach",
        "conflict_moment",
        "trial_animation",
    }
    del figures["trial_animation"]
    for figure_id, (fig, _) in figures.items():
        titles = [ax.get_title() for ax in fig.axes if ax.get_title()]
        assert titles and all("predicted" in t for t in titles), figure_id
        assert not any("undecided" in t for t in titles), (figure_id, titles)
        plt.close(fig)
