"""Field-steps per second of dnf_core against a plain COSIVINA port, in the same run.

A 40 x 60 field with lateral interactions (Eq 4.2) and 8 stimuli (7 blocks + wrist), at
batch 1, 20 and 200 parameter sets (a GA population), float64 and float32.

    make bench            # or: .venv/bin/python benchmarks/bench_field_steps.py
"""

from __future__ import annotations

import argparse
import time

import numpy as np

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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=2.0, help="minimum time per case")
    args = parser.parse_args()
    rng = np.random.default_rng(0)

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
