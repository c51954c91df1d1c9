"""Field-steps per second of dnf_core against a plain COSIVINA port and the machine's own
floor, in the same run, with one BLAS thread (as the pipeline runs).

- A 40 x 60 field with lateral interactions (Eq 4.2) and 8 stimuli (7 blocks + wrist), at
  batch 1, 20 and 200 parameter sets (a GA population), float64 and float32, beside a plain
  one-field-at-a-time port of COSIVINA's update.
- The Chapter 4 replay's field (27 x 40, float32, 10 parameter sets x 20 trials, the
  Distance policy's stimuli) beside the floor this machine sets for it: its kernel's
  floating-point operations at the GEMM rate measured on the same matrix shapes, plus its
  elementwise passes at the rate measured for one such pass.
- The two forms of the sigmoid (tanh and exp) on this CPU, and which one dnf_core uses.

COSIVINA itself runs under Octave, which is not installed here: the port stands in for it.

    make bench            # or: .venv/bin/python -m benchmarks.bench_field_steps
"""

from __future__ import annotations

import argparse
import time

import numpy as np
from threadpoolctl import threadpool_limits

from benchmarks.cosivina_port import PortedField
from dnf_core import (
    Architecture,
    Connection,
    GaussStimulus,
    MixtureKernel,
    NeuralField,
    ShardedSimulation,
    Simulation,
)

SHAPE = (40, 60)


def architecture(n_sets: int, rng: np.random.Generator) -> Architecture:
    positions = rng.uniform([0, 0], [39, 59], (1, 1, 8, 2))
    return Architecture(
        elements=[
            GaussStimulus(name="s", shape=SHAPE, positions=positions, sigma=3, amplitude=6),
            NeuralField(
                name="u",
                shape=SHAPE,
                tau=rng.uniform(10, 30, n_sets),
                h=rng.uniform(-6, -3, n_sets),
                beta=rng.uniform(2, 6, n_sets),
            ),
            MixtureKernel(
                name="k",
                shape=SHAPE,
                c_e=rng.uniform(10, 25, n_sets),
                s_e=rng.uniform(2, 4, n_sets),
                c_i=rng.uniform(5, 20, n_sets),
                s_i=rng.uniform(5, 8, n_sets),
                c_gi=rng.uniform(-1, 0, n_sets),
            ),
        ],
        connections=[
            Connection(source="s", target="u"),
            Connection(source="u", target="k"),
            Connection(source="k", target="u"),
        ],
    )


def time_per_step(step, min_seconds: float) -> float:
    step()  # warm-up
    n, start = 0, time.perf_counter()
    while (elapsed := time.perf_counter() - start) < min_seconds:
        step()
        n += 1
    return elapsed / n


def port_of(arch: Architecture) -> PortedField:
    """The plain port with the first parameter set and the same stimulus."""
    field, kernel = arch.elements[1], arch.elements[2]
    first = {
        name: float(np.atleast_1d(getattr(e, name))[0])
        for e, names in (
            (field, ("tau", "h", "beta")),
            (kernel, ("c_e", "s_e", "c_i", "s_i", "c_gi")),
        )
        for name in names
    }
    stimulus = Simulation(arch, n_sets=len(np.atleast_1d(field.tau))).get("s")[0, 0]
    return PortedField(SHAPE, stimulus=stimulus, **first)


REPLAY_SHAPE, REPLAY_SETS, REPLAY_TRIALS = (27, 40), 10, 20
ELEMENTWISE_PASSES = 16  # one field step: 7 for the Euler update and the inputs, 4 for the
# sigmoid, 1 for the wrist's outer product, 2 for the kernel's global sum and its addition,
# 2 for the readout and the trial masks (counted in dnf_core/elements.py's step)


def replay_field(rng: np.random.Generator) -> Simulation:
    """The Chapter 4 Distance policy's field: blocks and a wrist, 10 sets x 20 trials."""
    from dnf_core.policies import SampleClock, Scenes, table_field

    n, samples = REPLAY_TRIALS, 2
    scenes = Scenes(
        REPLAY_SHAPE,
        rng.uniform([3, 3], [24, 37], (n, 7, 2)),
        np.ones((n, samples, 7), bool),
        rng.uniform([0, 0], [26, 39], (n, samples, 2)),
        np.ones((n, samples), bool),
        np.zeros((n, samples), int),
    )
    params = {
        "tau": rng.uniform(2, 10, REPLAY_SETS), "h": rng.uniform(-4, -2, REPLAY_SETS),
        "c_e": rng.uniform(5, 30, REPLAY_SETS), "s_e": rng.uniform(1, 4, REPLAY_SETS),
        "c_i": rng.uniform(5, 30, REPLAY_SETS), "s_i": rng.uniform(4, 12, REPLAY_SETS),
        "beta": rng.uniform(4, 10, REPLAY_SETS), "c_gi": rng.uniform(-3, 0, REPLAY_SETS),
        "s_w": rng.uniform(3, 12, REPLAY_SETS),
    }  # fmt: skip
    arch = table_field(params, scenes, SampleClock())
    return Simulation(arch, n_sets=REPLAY_SETS, n_trials=n, dtype=np.float32)


def floor_us(seconds: float) -> tuple[float, float, float]:
    """This machine's floor for one replay field-step (us): the kernel's GEMMs at the rate
    measured on their own shapes, plus ELEMENTWISE_PASSES passes at the measured rate of
    one pass over the same arrays. Returns (floor, GEMM GFLOP/s, ns per element-pass)."""
    (ny, nx), t = REPLAY_SHAPE, REPLAY_TRIALS
    rng = np.random.default_rng(1)
    rows = rng.random((ny * t, nx), dtype=np.float32)
    mx, my = rng.random((nx, nx), dtype=np.float32), rng.random((ny, 2 * ny), dtype=np.float32)
    both = rng.random((2 * ny, t * nx), dtype=np.float32)

    def kernel():
        rows @ mx
        rows @ mx
        my @ both

    flops = 2 * (2 * ny * t * nx * nx) + 2 * ny * 2 * ny * t * nx
    gemm = flops / time_per_step(kernel, seconds)
    a = rng.random((REPLAY_SETS, ny, t, nx), dtype=np.float32)
    b = np.empty_like(a)
    per_pass = time_per_step(lambda: np.add(a, a, out=b), seconds) / a.size
    fields = REPLAY_SETS * t
    floor = (REPLAY_SETS * flops / gemm + ELEMENTWISE_PASSES * per_pass * a.size) / fields
    return floor * 1e6, gemm / 1e9, per_pass * 1e9


def sigmoid_forms(seconds: float) -> str:
    from dnf_core import elements

    u = np.random.default_rng(2).normal(0, 3, 1080 * 200).astype(np.float32)
    out, half = np.empty_like(u), np.float32(2.0)
    times = {
        name: time_per_step(lambda f=f: f(u, half, out), seconds) / u.size * 1e9
        for name, f in (("tanh", elements._sigmoid_tanh), ("exp", elements._sigmoid_exp))
    }
    chosen = "tanh" if elements._sigmoid is elements._sigmoid_tanh else "exp"
    return (
        f"sigmoid: tanh form {times['tanh']:.2f} ns a value, exp form {times['exp']:.2f} ns; "
        f"dnf_core uses the {chosen} form on this CPU"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=2.0, help="minimum time per case")
    args = parser.parse_args()
    with threadpool_limits(1):
        run(args.seconds)


def run(seconds: float) -> None:
    rng = np.random.default_rng(0)
    replay = replay_field(rng)
    replay_us = (
        time_per_step(lambda: replay.run(3), seconds) * 1e6 / (3 * REPLAY_SETS * REPLAY_TRIALS)
    )
    floor, gemm, per_pass = floor_us(seconds)
    print(
        f"Chapter 4 replay field (27 x 40, float32, {REPLAY_SETS} sets x {REPLAY_TRIALS} "
        f"trials, one BLAS thread): {replay_us:.2f} us/field-step; this machine's floor "
        f"{floor:.2f} us (GEMM {gemm:.0f} GFLOP/s on the kernel's shapes, "
        f"{per_pass:.3f} ns per element and pass, {ELEMENTWISE_PASSES} passes): "
        f"x{replay_us / floor:.2f} the floor"
    )
    print(sigmoid_forms(seconds))
    args = argparse.Namespace(seconds=seconds)

    arch = architecture(1, rng)
    sim, port = Simulation(arch), port_of(arch)
    for _ in range(20):
        sim.step()
        port.step()
    agreement = np.abs(sim.get("u", "activation")[0, 0] - port.u).max()
    port_us = time_per_step(port.step, args.seconds) * 1e6
    print(
        f"plain COSIVINA port (float64, one field at a time): {port_us:.1f} us/field-step; "
        f"agrees with dnf_core to {agreement:.1e} after 20 steps"
    )
    print(
        f"{'runner':22} {'dtype':8} {'batch':>5} {'us/field-step':>14} "
        f"{'field-steps/s':>14} {'x port':>7}"
    )
    for dtype in (np.float64, np.float32):
        for batch in (1, 20, 200):
            runners = [
                ("Simulation", lambda a, b, dtype=dtype: Simulation(a, n_sets=b, dtype=dtype))
            ]
            if batch > 1:
                runners.append(
                    (
                        "ShardedSimulation x2",
                        lambda a, b, dtype=dtype: ShardedSimulation(
                            a, n_sets=b, dtype=dtype, shards=2
                        ),
                    )
                )
            for label, make in runners:
                runner = make(architecture(batch, rng), batch)
                us = time_per_step(lambda r=runner: r.run(10), args.seconds) * 1e6 / (10 * batch)
                print(
                    f"{label:22} {np.dtype(dtype).name:8} {batch:5d} {us:14.1f} "
                    f"{1e6 / us:14.0f} {port_us / us:7.1f}"
                )


if __name__ == "__main__":
    main()
