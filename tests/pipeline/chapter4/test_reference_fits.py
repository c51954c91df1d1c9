"""The shipped reference fits are what they say they are: fitted to the default cohort (its
fitting inputs' SHA-256 as recorded), and each replays its recorded training error with
this code, so a change to the models that would move them fails here."""

import numpy as np
import pytest

from dnf_core.negotiation import NEGOTIATION_PARAMETERS, layer_error
from dnf_core.policies import PARAMETERS, replay_error
from pipeline import config as pipeline_config
from pipeline.chapter4.fit import as_params, dyad_interaction
from pipeline.chapter4.layer_fit import LAYER_BUCKETS, training_rows
from pipeline.chapter4.reference import read_shipped, sha256
from pipeline.chapter4.run import Chapter4Settings, prepare
from pipeline.motion_study import INDIVIDUAL_MODELS, NEGOTIATION_LAYERS
from tests.conftest import ROOT
from tests.pipeline.chapter4.cohort import write_cohort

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
    provenance, fits = read_shipped(SHIPPED)
    for experiment in ("individual", "dyadic"):
        assert provenance["fit_inputs"][experiment] == sha256(
            cohort / f"{experiment}_fit_input.parquet"
        )
    assert len(provenance["commit"]) == 40 and provenance["replicates"] == 3
    assert all(len(fits[f"negotiation_{k}"]) == 3 for k in NEGOTIATION_LAYERS)


def test_each_shipped_fit_replays_its_recorded_training_error(cohort):
    _, fits = read_shipped(SHIPPED)
    settings = _settings()
    for model, condition in INDIVIDUAL_MODELS.items():
        job = prepare(
            settings, cohort / "individual_fit_input.parquet", cohort / "individual",
            condition, model == "colour_distance", False,
        )  # fmt: skip
        train = job.scenes.subset(job.rows("train"))
        fit = fits[model][0]
        genes = np.array([[fit.parameters[p] for p in PARAMETERS]])
        error = replay_error(as_params(genes), train, 4, substeps=settings.substeps)[0]
        assert error == pytest.approx(fit.train_error, abs=1e-12), model
    for layer_id, spec in NEGOTIATION_LAYERS.items():
        job = prepare(
            settings, cohort / "dyadic_fit_input.parquet", cohort / "dyadic",
            spec.condition, spec.condition != "distance", True,
        )  # fmt: skip
        rows, _ = training_rows(job, dyad_interaction(job.index, cohort / "dyadic"), spec.styles)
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
    individual = prepare(
        settings, cohort / "individual_fit_input.parquet", cohort / "individual",
        "distance", False, False,
    )  # fmt: skip
    dyadic = prepare(
        settings, cohort / "dyadic_fit_input.parquet", cohort / "dyadic", "distance", False, True
    )
    figures = model_figures(
        individual, fits["distance"][0], dyadic, fits["negotiation_distance"][0], None
    )
    assert set(figures) == {"fig_4_3", "fig_4_4", "fig_4_5"}
    for figure_id, (fig, _) in figures.items():
        titles = [ax.get_title() for ax in fig.axes if ax.get_title()]
        assert titles and all("predicted" in t for t in titles), figure_id
        assert not any("undecided" in t for t in titles), (figure_id, titles)
        plt.close(fig)
