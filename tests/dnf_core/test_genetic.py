"""The GA on problems with known optima, its stopping rule, checkpoints and executors."""

from concurrent.futures import ThreadPoolExecutor
from dataclasses import replace

import numpy as np

from dnf_core.genetic import GASettings, elite_count, fit, stall_count, stalled

TARGET = np.array([0.3, -1.2, 2.0, 4.5])
BOUNDS = np.array([[-5.0, 5.0]] * 4)
SETTINGS = GASettings(population=40, max_generations=300, stall_generations=25, seed=3)


def sphere(x: np.ndarray) -> np.ndarray:
    return ((x - TARGET) ** 2).sum(axis=1)


def test_finds_the_minimum_of_a_sphere():
    state = fit(sphere, BOUNDS, SETTINGS)
    assert np.abs(state.best - TARGET).max() < 0.05
    assert state.generation < SETTINGS.max_generations  # stopped by the stall rule


def test_finds_an_optimum_on_the_bound_and_never_leaves_the_box():
    seen = []
    state = fit(lambda x: seen.append(x.copy()) or -x.sum(axis=1), BOUNDS, SETTINGS)
    assert np.all(np.vstack(seen) >= -5) and np.all(np.vstack(seen) <= 5)
    assert np.allclose(state.best, 5.0, atol=0.05)


def test_best_error_never_gets_worse_thanks_to_the_elite():
    state = fit(sphere, BOUNDS, replace(SETTINGS, max_generations=30))
    assert np.all(np.diff(state.best_history) <= 0) and elite_count(40, SETTINGS) == 2


def test_stall_rule():
    s = GASettings(stall_generations=3, tolerance=1e-6)
    assert not stalled([5, 4, 3, 2], s)
    assert stalled([5, 4, 4, 4, 4], s)


def test_stall_count_says_how_far_the_run_is_from_stopping():
    s = GASettings(stall_generations=3, tolerance=1e-6)
    assert [stall_count(h, s) for h in ([5], [5, 4], [5, 4, 4], [5, 4, 4, 4 - 1e-7])] == [
        0,
        0,
        1,
        2,
    ]
    state = fit(sphere, BOUNDS, replace(SETTINGS, max_generations=300))
    history = state.best_history
    stops = [stalled(history[: k + 1], SETTINGS) for k in range(len(history))]
    counts = [stall_count(history[: k + 1], SETTINGS) for k in range(len(history))]
    assert stops.index(True) == len(history) - 1  # the fit stopped at the first stall
    assert [c >= SETTINGS.stall_generations for c in counts] == stops


def test_a_resumed_fit_equals_an_uninterrupted_one():
    whole = fit(sphere, BOUNDS, replace(SETTINGS, max_generations=12))
    checkpoints = []
    fit(sphere, BOUNDS, replace(SETTINGS, max_generations=5), on_generation=checkpoints.append)
    resumed = fit(sphere, BOUNDS, replace(SETTINGS, max_generations=12), resume=checkpoints[-1])
    assert np.array_equal(whole.population, resumed.population)
    assert whole.best_history == resumed.best_history


def test_same_seed_same_result_and_an_executor_changes_nothing():
    settings = replace(SETTINGS, max_generations=8)
    alone = fit(sphere, BOUNDS, settings)
    with ThreadPoolExecutor(2) as pool:
        spread = fit(sphere, BOUNDS, replace(settings, chunks=3), executor=pool)
    assert np.array_equal(alone.population, spread.population)
    other = fit(sphere, BOUNDS, replace(settings, seed=4))
    assert not np.array_equal(alone.population, other.population)
