"""IPOP-CMA-ES: restarts with a doubled population reach the global optimum of a multimodal
function that one run misses; checkpoints resume exactly; the box is never left."""

from dataclasses import replace

import numpy as np

from dnf_core.cmaes import CMASettings, fit

DIMS = 4
BOUNDS = np.array([[-5.12, 5.12]] * DIMS)


def rastrigin(x: np.ndarray) -> np.ndarray:
    """Rastrigin's function: global minimum 0 at the origin, a local minimum at every other
    point of the integer lattice (value about the squared distance to the origin)."""
    x = np.asarray(x)
    return 10 * x.shape[1] + (x**2 - 10 * np.cos(2 * np.pi * x)).sum(axis=1)


SETTINGS = CMASettings(evaluations=8000, population=8, sigma0=0.1, restarts=9, seed=2)


def test_restarts_with_larger_populations_reach_the_global_minimum_that_one_run_misses():
    start = (3.0, -3.0, 3.0, -3.0)  # inside a far basin; a small step size stays there
    alone = fit(rastrigin, BOUNDS, replace(SETTINGS, restarts=0, start=start))
    assert alone.best_score > 5  # one run converges to a local minimum
    state = fit(rastrigin, BOUNDS, replace(SETTINGS, start=start))
    assert state.best_score < 1e-3
    np.testing.assert_allclose(state.best, 0.0, atol=0.01)
    populations = [r["population"] for r in state.runs]
    assert len(populations) >= 1 and populations == [8 * 2**k for k in range(len(populations))]
    assert state.runs[0]["best"] > 5  # the first run, from the start, stayed in its basin


def test_a_run_ends_when_cma_says_it_converged_or_it_stalls():
    state = fit(rastrigin, BOUNDS, replace(SETTINGS, evaluations=3000, stall_generations=5))
    assert state.runs and all(r["generations"] >= 1 for r in state.runs)
    assert state.evaluations >= 3000 or state.run == SETTINGS.restarts


def test_a_resumed_search_ends_where_an_uninterrupted_one_does():
    settings = replace(SETTINGS, evaluations=2500, stall_generations=10)
    whole = fit(rastrigin, BOUNDS, settings)
    states = []
    fit(rastrigin, BOUNDS, replace(settings, evaluations=600), on_generation=states.append)
    resumed = fit(rastrigin, BOUNDS, settings, resume=states[-1])
    assert resumed.best_score == whole.best_score and resumed.evaluations == whole.evaluations
    np.testing.assert_array_equal(resumed.best, whole.best)
    assert resumed.runs == whole.runs


def test_every_candidate_lies_inside_the_box():
    seen = []

    def recording(x):
        seen.append(np.array(x))
        return rastrigin(x)

    fit(recording, BOUNDS, replace(SETTINGS, evaluations=2000, sigma0=0.9))
    points = np.vstack(seen)
    assert (points >= BOUNDS[:, 0]).all() and (points <= BOUNDS[:, 1]).all()
