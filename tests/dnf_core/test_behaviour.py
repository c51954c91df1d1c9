"""The three kernel regimes of Fig 3.4, batching, readout."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.signal import convolve2d

from dnf_core import (
    NO_DECISION,
    Architecture,
    Connection,
    GaussStimulus,
    MixtureKernel,
    NeuralField,
    ShardedSimulation,
    Simulation,
    activation_at,
    axis_operator,
    best_candidate,
    gauss_taps,
)
from dnf_core.kernels import kernel_range

SHAPE = (100,)


def one_field(kernel: MixtureKernel, positions, amplitudes, h=-5.0, tau=10.0):
    stimulus = GaussStimulus(
        name="s", shape=SHAPE, positions=positions, sigma=4, amplitude=amplitudes
    )
    arch = Architecture(
        elements=[stimulus, NeuralField(name="u", shape=SHAPE, tau=tau, h=h, beta=4), kernel],
        connections=[
            Connection(source="s", target="u"),
            Connection(source="u", target="k"),
            Connection(source="k", target="u"),
        ],
    )
    return Simulation(arch)


def peaks(sim):
    u = sim.get("u", "activation")[0, 0]
    return u > 0


def test_selection_field_picks_the_stronger_and_keeps_it():
    strength = {"now": np.array([7.0, 6.0])}
    sim = one_field(
        MixtureKernel(name="k", shape=SHAPE, c_e=20, s_e=4, c_i=0, s_i=10, c_gi=-1.0),
        positions=np.array([[30], [70]]),
        amplitudes=lambda k: strength["now"],
    )
    sim.run(300)
    above = peaks(sim)
    assert above[30] and not above[70]
    strength["now"] = np.array([6.0, 6.6])  # the other one becomes slightly stronger
    sim.run(300)
    above = peaks(sim)
    assert above[30] and not above[70]  # the choice holds (hysteresis of selection)


def test_memory_field_keeps_its_peak_after_the_stimulus_is_removed():
    on = {"amp": 8.0}
    sim = one_field(
        MixtureKernel(name="k", shape=SHAPE, c_e=25, s_e=4, c_i=0, s_i=10, c_gi=-0.2),
        positions=np.array([[40]]),
        amplitudes=lambda k: on["amp"],
    )
    sim.run(200)
    assert peaks(sim)[40]
    on["amp"] = 0.0
    sim.run(500)
    above = peaks(sim)
    assert above[40] and above.sum() < 50 and not above[90]  # self-sustained and localised


def test_detection_field_peaks_only_where_input_is_strong():
    on = {"amp": np.array([7.0, 3.0])}
    sim = one_field(
        MixtureKernel(name="k", shape=SHAPE, c_e=8, s_e=4, c_i=8, s_i=8, c_gi=0.0),
        positions=np.array([[25], [75]]),
        amplitudes=lambda k: on["amp"],
    )
    sim.run(300)
    above = peaks(sim)
    assert above[25] and not above[75]
    on["amp"] = np.array([0.0, 0.0])
    sim.run(300)
    assert not peaks(sim).any()  # no input, no peak: detection is not memory


def test_batch_of_parameter_sets_and_trials_equals_single_runs():
    rng = np.random.default_rng(4)
    n_sets, n_trials, shape = 5, 3, (20, 30)
    params = dict(
        tau=rng.uniform(5, 30, n_sets),
        h=rng.uniform(-6, -2, n_sets),
        beta=rng.uniform(1, 6, n_sets),
        c_e=rng.uniform(5, 30, n_sets),
        s_e=rng.uniform(1, 4, n_sets),
        c_i=rng.uniform(0, 20, n_sets),
        s_i=rng.uniform(4, 9, n_sets),
        c_gi=rng.uniform(-1, 0, n_sets),
    )
    positions = rng.uniform(0, 19, (1, n_trials, 3, 2))

    def build(sel, pos):
        p = {k: v[sel] for k, v in params.items()}
        return Architecture(
            elements=[
                GaussStimulus(
                    name="s", shape=shape, positions=pos, sigma=2, amplitude=6, circular=False
                ),
                NeuralField(name="u", shape=shape, tau=p["tau"], h=p["h"], beta=p["beta"]),
                MixtureKernel(
                    name="k",
                    shape=shape,
                    c_e=p["c_e"],
                    s_e=p["s_e"],
                    c_i=p["c_i"],
                    s_i=p["s_i"],
                    c_gi=p["c_gi"],
                    circular=False,
                ),
            ],
            connections=[
                Connection(source="s", target="u"),
                Connection(source="u", target="k"),
                Connection(source="k", target="u"),
            ],
        )

    batch = Simulation(build(slice(None), positions), n_sets=n_sets, n_trials=n_trials)
    batch.run(60)
    for i in range(n_sets):
        for t in range(n_trials):
            single = Simulation(build(slice(i, i + 1), positions[:, t : t + 1]))
            single.run(60)
            np.testing.assert_allclose(
                batch.get("u", "activation")[i, t],
                single.get("u", "activation")[0, 0],
                rtol=0,
                atol=1e-12,
            )


def test_readout():
    field = np.zeros((1, 2, 5, 6))
    field[0, 0, 1, 2] = 3.0
    field[0, 1, 4, 5] = -0.5
    locations = np.array([[1, 2], [4, 5], [0, 0]])
    values = activation_at(field, locations)
    np.testing.assert_array_equal(values, [[[3.0, 0.0, 0.0], [0.0, -0.5, 0.0]]])
    assert best_candidate(values[0], threshold=0.0).tolist() == [0, NO_DECISION]
    masked = best_candidate(values[0], threshold=-1.0, valid=np.array([False, True, True]))
    assert masked.tolist() == [1, 2]  # first of equal maxima, as numpy.argmax


@settings(max_examples=40, deadline=None)
@given(sigma=st.floats(0.3, 12.0), size=st.integers(5, 64), normalized=st.booleans())
def test_circular_operator_is_circulant_and_normalised(sigma, size, normalized):
    m = axis_operator(np.array([sigma]), size, circular=True, normalized=normalized)[0]
    np.testing.assert_allclose(np.roll(np.roll(m, 1, 0), 1, 1), m, atol=1e-15)
    if normalized:
        np.testing.assert_allclose(m.sum(axis=1), 1.0, atol=1e-12)
    else:
        assert m.max() == pytest.approx(1.0)
    if size % 2 == 1 or np.ceil(5 * sigma) < (size - 1) // 2:
        np.testing.assert_allclose(m, m.T, atol=1e-15)  # symmetric unless the range is lopsided


@settings(max_examples=40, deadline=None)
@given(sigma=st.floats(0.3, 12.0), size=st.integers(5, 64))
def test_zero_padded_operator_is_symmetric_with_unit_interior_rows(sigma, size):
    m = axis_operator(np.array([sigma]), size, circular=False, normalized=True)[0]
    np.testing.assert_allclose(m, m.T, atol=1e-15)
    reach = int(min(np.ceil(5 * sigma), size - 1))
    interior = range(reach, size - reach)
    for n in interior:
        assert m[n].sum() == pytest.approx(1.0, abs=1e-12)
    taps = gauss_taps(sigma, reach, reach, normalized=True)
    assert taps.sum() == pytest.approx(1.0) and np.allclose(taps, taps[::-1])


@settings(max_examples=25, deadline=None)
@given(
    s_e=st.floats(0.5, 5),
    s_i=st.floats(0.5, 8),
    c_e=st.floats(0, 30),
    c_i=st.floats(0, 30),
    c_gi=st.floats(-2, 0),
)
def test_2d_kernel_of_a_centred_impulse_is_mirror_symmetric(s_e, s_i, c_e, c_i, c_gi):
    shape = (21, 31)
    kernel = MixtureKernel(
        name="k", shape=shape, c_e=c_e, s_e=s_e, c_i=c_i, s_i=s_i, c_gi=c_gi, circular=False
    )
    state = kernel.init(1, 1, np.float64)
    impulse = np.zeros((1, 1, *shape))
    impulse[0, 0, 10, 15] = 1.0
    w = MixtureKernel.apply(state, impulse)[0, 0]
    np.testing.assert_allclose(w, w[::-1, :], atol=1e-12)
    np.testing.assert_allclose(w, w[:, ::-1], atol=1e-12)
    # normalised Gaussians: the local part integrates to c_e - c_i where nothing is cut off
    if 5 * max(s_e, s_i) < 10:
        assert (w - c_gi).sum() == pytest.approx(c_e - c_i, abs=1e-9)


def test_sharded_simulation_equals_one_simulation():
    rng = np.random.default_rng(9)
    n_sets, shape = 7, (12, 16)
    arch = Architecture(
        elements=[
            GaussStimulus(
                name="s",
                shape=shape,
                positions=lambda k: np.array([[[[5, k % 16]]]]),
                sigma=2,
                amplitude=5,
            ),
            NeuralField(name="u", shape=shape, tau=rng.uniform(5, 20, n_sets), h=-4, beta=4),
            MixtureKernel(
                name="k",
                shape=shape,
                c_e=rng.uniform(5, 20, n_sets),
                s_e=2,
                c_i=rng.uniform(0, 10, n_sets),
                s_i=5,
                c_gi=-0.2,
            ),
        ],
        connections=[
            Connection(source="s", target="u"),
            Connection(source="u", target="k"),
            Connection(source="k", target="u"),
        ],
    )
    whole = Simulation(arch, n_sets=n_sets, n_trials=2)
    expected = whole.run(30, record=["u.activation"], every=10)["u.activation"]
    sharded = ShardedSimulation(arch, n_sets=n_sets, n_trials=2, shards=3)
    got = sharded.run(30, record=["u.activation"], every=10)["u.activation"]
    np.testing.assert_array_equal(got, expected)
    np.testing.assert_array_equal(sharded.get("u", "activation"), whole.get("u", "activation"))


def _reference_convolution(f: np.ndarray, sigma: float, amplitude: float) -> np.ndarray:
    """Zero-padded 2D convolution with a separable normalised truncated Gaussian (scipy)."""
    taps = []
    for size in f.shape:
        (reach,), _ = kernel_range(np.array([sigma]), 5.0, size, circular=False)
        taps.append(gauss_taps(sigma, reach, reach, normalized=True))
    return amplitude * convolve2d(f, np.outer(*taps), mode="same")


def test_a_link_can_carry_another_component():
    shape = (5, 6)
    arch = Architecture.from_links(
        [
            NeuralField(name="u", shape=shape, tau=10, h=-5, beta=4),
            MixtureKernel(name="k", shape=shape, c_e=1, s_e=1, c_i=1, s_i=2),
            NeuralField(name="v", shape=shape, tau=10, h=-5, beta=4),
        ],
        [("u", "k"), ("u.activation", "v")],
    )
    (link,) = arch.inputs_of("v")
    assert (link.source, link.component) == ("u", "activation")


def test_both_forms_of_the_sigmoid_are_the_logistic_function_to_float32_rounding():
    """dnf_core picks the tanh or the exp form by the CPU (elements._fast_tanh): either must
    give 1/(1+exp(-beta u)) to 1e-6, as float64 computes it."""
    from dnf_core import elements

    u = np.linspace(-30, 30, 20001).astype(np.float32)
    half_beta = np.float32(1.7)
    exact = 1 / (1 + np.exp(-2 * 1.7 * u.astype(np.float64)))
    for form in (elements._sigmoid_tanh, elements._sigmoid_exp):
        out = np.empty_like(u)
        np.testing.assert_allclose(form(u, half_beta, out), exact, rtol=0, atol=1e-6)
