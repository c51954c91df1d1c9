"""dnf_core reproduces the COSIVINA reference traces (tolerance 1e-10 in float64)."""

import filecmp

import numpy as np
import pytest

from dnf_core import MixtureKernel, Simulation, gauss_taps, kernel_range
from tests.conftest import ROOT
from tests.dnf_core.oracle_setups import VARIANTS, field_1d_memory, field_2d

ORACLE = ROOT / "tests" / "data" / "cosivina_oracle"
SHARED = ROOT.parent / "shared" / "oracle" / "cosivina"


def load(name: str) -> np.ndarray:
    return np.loadtxt(ORACLE / name, delimiter=",")


@pytest.mark.skipif(not SHARED.is_dir(), reason="no shared oracle beside the checkout")
def test_vendored_copy_equals_shared_oracle():
    names = sorted(p.name for p in SHARED.iterdir())
    match, mismatch, errors = filecmp.cmpfiles(SHARED, ORACLE, names, shallow=False)
    assert not mismatch and not errors


@pytest.mark.parametrize("variant", VARIANTS)
@pytest.mark.parametrize("part,sigma,amplitude", [("exc", 3, 17), ("inh", 6, 15)])
def test_kernel_taps(variant, part, sigma, amplitude):
    circular, _ = VARIANTS[variant]
    for axis, size, scale in (("X", 60, amplitude), ("Y", 40, 1)):
        left, right = kernel_range(np.array([sigma]), 5, size, circular)
        taps = scale * gauss_taps(sigma, int(left[0]), int(right[0]), normalized=True)
        np.testing.assert_allclose(
            taps, load(f"kernel_{variant}_{part}{axis}.csv"), rtol=0, atol=1e-13
        )


@pytest.mark.parametrize("variant", VARIANTS)
def test_static_stimulus_sum(variant):
    sim = Simulation(field_2d(variant))
    np.testing.assert_allclose(
        sim.get("fixed")[0, 0], load(f"stim_{variant}_static_sum.csv"), rtol=0, atol=1e-12
    )


@pytest.mark.parametrize("variant", VARIANTS)
def test_field_trace_2d(variant):
    sim = Simulation(field_2d(variant))
    for step in (50, 100, 200):
        sim.run(step - sim.time)
        np.testing.assert_allclose(
            sim.get("u", "activation")[0, 0],
            load(f"u_{variant}_step{step:03d}.csv"),
            rtol=0,
            atol=1e-10,
        )
    u = sim.get("u", "activation")[0, 0]
    if variant == "circ":  # the README's fingerprint
        assert u.max() == pytest.approx(0.367056, abs=5e-7)
        assert np.unravel_index(u.argmax(), u.shape) == (19, 42)
        assert u.mean() == pytest.approx(-8.588519, abs=5e-7)


def test_step_one_rule_is_caught_at_step_50():
    """Starting the lateral term at kernel(f(h)) instead of 0 (the common mistake) is visible
    at step 50 and has decayed below the tolerance by step 200: the step-50 file is the check."""
    sim = Simulation(field_2d("circ"))
    lateral = sim.states["lateral"]
    lateral["output"] = MixtureKernel.apply(lateral, sim.get("u"))
    sim.run(50)
    error_50 = np.abs(sim.get("u", "activation")[0, 0] - load("u_circ_step050.csv")).max()
    sim.run(150)
    error_200 = np.abs(sim.get("u", "activation")[0, 0] - load("u_circ_step200.csv")).max()
    assert error_50 > 50 * 1e-10  # 8e-9: far outside the oracle tolerance
    assert error_200 < 1e-10


def test_memory_trace_1d():
    sim = Simulation(field_1d_memory())
    record = sim.run(500, record=["u.activation", "memory"], every=50)
    np.testing.assert_allclose(
        record["u.activation"][:, 0, 0], load("mt_u_every50.csv"), rtol=0, atol=1e-10
    )
    np.testing.assert_allclose(
        record["memory.output"][:, 0, 0], load("mt_mem_every50.csv"), rtol=0, atol=1e-10
    )


def test_float32_stays_within_stated_tolerance():
    """float32 (for speed) keeps the 2D trace within 1e-4 of the float64 oracle."""
    sim = Simulation(field_2d("circ"), dtype=np.float32)
    sim.run(200)
    assert sim.get("u", "activation").dtype == np.float32
    np.testing.assert_allclose(
        sim.get("u", "activation")[0, 0], load("u_circ_step200.csv"), rtol=0, atol=1e-4
    )
