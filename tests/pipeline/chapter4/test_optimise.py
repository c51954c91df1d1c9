"""Each fit's own seed, the two optimisers on a closed-form objective, resumed checkpoints."""

import numpy as np
import pytest

from pipeline.chapter4.optimise import fit_seed, minimise, optimiser_settings

BOUNDS = np.array([[-2.0, 2.0], [-1.0, 3.0], [0.0, 5.0]])
OPTIMUM = np.array([0.5, 1.5, 4.0])


def sphere(genes: np.ndarray) -> np.ndarray:
    return ((np.asarray(genes) - OPTIMUM) ** 2).sum(axis=1)


def test_every_fit_and_replicate_gets_its_own_reproducible_seed():
    seeds = {
        fit_seed(20240101, fit, k) for fit in ("distance", "colour_distance") for k in (1, 2, 3)
    }
    assert len(seeds) == 6
    assert fit_seed(20240101, "distance", 1) == fit_seed(20240101, "distance", 1)
    assert fit_seed(20240101, "distance", 1) != fit_seed(7, "distance", 1)


@pytest.mark.parametrize(
    "profile",
    [
        {"optimizer": "ga", "population": 40, "max_generations": 30, "stall_generations": 50},
        {"optimizer": "cmaes", "evaluations": 600, "population": 12, "sigma0": 0.3},
    ],
)
def test_both_optimisers_find_the_minimum_of_a_sphere(profile, tmp_path):
    optimum = minimise(
        sphere, BOUNDS, profile, seed=3, name="sphere", checkpoint=tmp_path / "c.pkl", identity={}
    )
    assert optimum.score < 0.05
    np.testing.assert_allclose(optimum.best, OPTIMUM, atol=0.25)
    assert not (tmp_path / "c.pkl").exists()  # a finished fit leaves no checkpoint


@pytest.mark.parametrize("optimizer", ["ga", "cmaes"])
def test_a_resumed_fit_ends_where_an_uninterrupted_one_does(optimizer, tmp_path):
    budget = (
        {"optimizer": "ga", "population": 16, "max_generations": 6, "stall_generations": 50}
        if optimizer == "ga"
        else {"optimizer": "cmaes", "evaluations": 96, "population": 8}
    )
    whole = minimise(
        sphere, BOUNDS, budget, seed=5, name="x", checkpoint=tmp_path / "a.pkl", identity={}
    )
    calls = []

    def interrupted(genes):
        calls.append(1)
        if len(calls) == 4:
            raise KeyboardInterrupt
        return sphere(genes)

    with pytest.raises(KeyboardInterrupt):
        minimise(
            interrupted,
            BOUNDS,
            budget,
            seed=5,
            name="x",
            checkpoint=tmp_path / "b.pkl",
            identity={},
        )
    assert (tmp_path / "b.pkl").exists()
    resumed = minimise(
        sphere, BOUNDS, budget, seed=5, name="x", checkpoint=tmp_path / "b.pkl", identity={}
    )
    np.testing.assert_array_equal(resumed.best, whole.best)
    assert resumed.score == whole.score and resumed.evaluations == whole.evaluations


def test_a_start_is_part_of_the_first_generation():
    settings = optimiser_settings(
        {"optimizer": "ga", "population": 8, "max_generations": 0, "stall_generations": 5},
        seed=1,
        start=OPTIMUM,
        workers=1,
    )
    assert settings.start == tuple(OPTIMUM)
    from dnf_core import genetic

    state = genetic.fit(sphere, BOUNDS, settings)
    assert state.best_score == 0.0


def test_an_unknown_optimiser_is_named():
    with pytest.raises(ValueError, match="unknown optimizer 'adam'"):
        optimiser_settings({"optimizer": "adam"}, seed=1, start=None, workers=1)
