"""dnf_core against COSIVINA itself, in one run: COSIVINA (Matlab code) under GNU Octave and
cosivina_python with numba, on the same 40 x 60 field as `bench_field_steps` (lateral
interactions of Eq 4.2, a fixed input of 8 Gaussians), with one BLAS thread everywhere.

Each reference runs the field one at a time, as COSIVINA does; dnf_core runs it batched (1,
20 and 200 parameter sets, a GA population). Before timing, each reference's activation after
20 steps is compared with dnf_core's (float64), so the ratios compare the same computation.
The references are not dependencies: pass their checkouts (or set COSIVINA_DIR and
COSIVINA_PYTHON_DIR); a reference that is absent, or Octave missing, is reported and skipped.

    .venv/bin/python -m benchmarks.bench_cosivina --cosivina DIR --cosivina-python DIR
"""

from __future__ import annotations

import argparse
import os
import platform
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np
from threadpoolctl import threadpool_limits

from benchmarks.bench_field_steps import SHAPE, architecture, time_per_step
from dnf_core import Simulation

AGREEMENT_STEPS = 20
ROUNDS = 5  # each case is timed in rounds, interleaved, and its fastest round kept: on a shared
# machine the fastest round is the one least disturbed by other work (timeit's rule)
ONE_THREAD = {v: "1" for v in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")}

# The field in COSIVINA's own elements: a CustomStimulus holding the same input, a NeuralField
# and a LateralInteractions2D with circular, normalised kernels cut at 5 sigma (dnf_core's
# MixtureKernel). Timed inside Octave (tic/toc), so Octave's start-up is not counted.
OCTAVE_SCRIPT = """
addpath(genpath('{cosivina}'));
pattern = dlmread('stimulus.csv');
sim = Simulator();
sim.addElement(CustomStimulus('s', pattern));
sim.addElement(NeuralField('u', [{ny} {nx}], {tau!r}, {h!r}, {beta!r}), 's');
sim.addElement(LateralInteractions2D('u -> u', [{ny} {nx}], {s_e!r}, {s_e!r}, {c_e!r}, ...
  {s_i!r}, {s_i!r}, {c_i!r}, {c_gi!r}, true, true, true, 5), 'u', 'output', 'u', 'output');
sim.init();
for i = 1:{steps}
  sim.step();
end
dlmwrite('activation.csv', sim.getComponent('u', 'activation'), 'precision', 17);
for round = 1:{rounds}
  n = 0; t0 = tic;
  while toc(t0) < {seconds}
    sim.step(); n = n + 1;
  end
  printf('%d %.9f\\n', n, toc(t0));
end
"""


def octave_copy(cosivina: Path, into: Path) -> Path:
    """A copy of COSIVINA that Octave 7 can load. Octave lacks `matlab.mixin.Copyable`, abstract
    members and `==` between handles of different classes, so three edits, none in any
    element's init or step: Element derives from `handle` (the header COSIVINA's own Element.m
    gives for Matlab before 2011a), its abstract declarations go, and Simulator.addElement's
    duplicate-handle check goes (this benchmark adds each element once)."""
    copy = into / "cosivina"
    shutil.copytree(cosivina, copy, ignore=shutil.ignore_patterns(".git", "*.pdf"))
    edits = {
        "base/Element.m": [
            (r"classdef Element < matlab\.mixin\.Copyable", "classdef Element < handle"),
            (r"  properties \(Abstract, Constant\)\n.*?\n  end\n", ""),
            (r"  methods \(Abstract\)\n.*?\n  end\n", ""),
        ],
        "base/Simulator.m": [
            (r"      for i = 1 : obj\.nElements\n        if element == obj\.elements\{i\}\n"
             r".*?\n        end\n      end\n", ""),
        ],
    }  # fmt: skip
    for name, substitutions in edits.items():
        text = (copy / name).read_text()
        for pattern, replacement in substitutions:
            text, count = re.subn(pattern, replacement, text, count=1, flags=re.S)
            if count != 1:
                raise SystemExit(f"{cosivina / name}: no {pattern!r}; another COSIVINA version?")
        (copy / name).write_text(text)
    return copy


def first_set(arch) -> dict[str, float]:
    """The first parameter set of `architecture(1, ...)`, as plain floats."""
    field, kernel = arch.elements[1], arch.elements[2]
    names = ((field, ("tau", "h", "beta")), (kernel, ("c_e", "s_e", "c_i", "s_i", "c_gi")))
    return {n: float(np.atleast_1d(getattr(e, n))[0]) for e, ns in names for n in ns}


def dnf_core_activation(arch, steps: int) -> tuple[np.ndarray, np.ndarray]:
    """dnf_core's activation after `steps` steps, and the fixed input it was given."""
    sim = Simulation(arch)
    stimulus = sim.get("s")[0, 0].copy()
    for _ in range(steps):
        sim.step()
    return sim.get("u", "activation")[0, 0].copy(), stimulus


def run_octave(cosivina: Path, params: dict, stimulus: np.ndarray, seconds: float):
    """(activation after AGREEMENT_STEPS, us per step) of COSIVINA under Octave."""
    with tempfile.TemporaryDirectory() as work:
        np.savetxt(Path(work) / "stimulus.csv", stimulus, delimiter=",", fmt="%.17g")
        script = OCTAVE_SCRIPT.format(
            cosivina=octave_copy(cosivina, Path(work)), ny=SHAPE[0], nx=SHAPE[1],
            steps=AGREEMENT_STEPS, seconds=seconds, rounds=ROUNDS, **params,
        )  # fmt: skip
        done = subprocess.run(
            ["octave", "--no-gui", "--no-window-system", "--quiet", "--eval", script],
            cwd=work, capture_output=True, text=True, env={**os.environ, **ONE_THREAD},
            check=False,
        )  # fmt: skip
        if done.returncode != 0:
            raise RuntimeError(f"Octave failed:\n{done.stderr[-2000:]}")
        rounds = [line.split() for line in done.stdout.splitlines()[-ROUNDS:]]
        activation = np.loadtxt(Path(work) / "activation.csv", delimiter=",")
    return activation, min(float(t) / int(n) for n, t in rounds) * 1e6


def run_cosivina_python(checkout: Path, params: dict, stimulus: np.ndarray, seconds: float):
    """(activation after AGREEMENT_STEPS, us per step) of cosivina_python in numba mode,
    timed after a first run has compiled it."""
    sys.path.insert(0, str(checkout.resolve()))
    import cosivina.numba as cv  # noqa: PLC0415 - a checkout given at run time

    if not cv.options.useNumba:
        raise RuntimeError("cosivina_python could not use numba")
    sim = cv.Simulator()
    sim.addElement(cv.CustomStimulus("s", stimulus))
    sim.addElement(cv.NeuralField("u", SHAPE, params["tau"], params["h"], params["beta"]), "s")
    sim.addElement(
        cv.LateralInteractions2D(
            "u -> u", SHAPE, params["s_e"], params["s_e"], params["c_e"],
            params["s_i"], params["s_i"], params["c_i"], params["c_gi"], True, True, True, 5.0,
        ),
        "u", "output", "u", "output",
    )  # fmt: skip
    sim.init()
    for _ in range(AGREEMENT_STEPS):
        sim.step()
    activation = np.array(sim.getComponent("u", "activation"))
    return activation, best_of(sim.step, seconds) * 1e6


def best_of(step, seconds: float) -> float:
    """Seconds per call of `step`: the fastest of ROUNDS rounds of at least `seconds` each."""
    return min(time_per_step(step, seconds) for _ in range(ROUNDS))


def dnf_core_rows(rng: np.random.Generator, seconds: float) -> list[tuple[str, int, float]]:
    rows = []
    for dtype in (np.float64, np.float32):
        for batch in (1, 20, 200):
            runner = Simulation(architecture(batch, rng), n_sets=batch, dtype=dtype)
            us = best_of(lambda r=runner: r.run(10), seconds) * 1e6 / (10 * batch)
            rows.append((np.dtype(dtype).name, batch, us))
    return rows


def cpu_name() -> str:
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return platform.processor() or "unknown CPU"


def checkout(text: str | None) -> Path | None:
    """A checkout's path; empty (an unset make variable) means none."""
    return Path(text) if text else None


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cosivina", type=checkout, default=os.environ.get("COSIVINA_DIR"),
                        help="a checkout of COSIVINA (Matlab), run under Octave")  # fmt: skip
    parser.add_argument("--cosivina-python", type=checkout,
                        default=os.environ.get("COSIVINA_PYTHON_DIR"),
                        help="a checkout of cosivina_python, run with numba")  # fmt: skip
    parser.add_argument("--seconds", type=float, default=1.0,
                        help=f"minimum time of each of a case's {ROUNDS} rounds")  # fmt: skip
    args = parser.parse_args()
    with threadpool_limits(1):
        run(args.cosivina, args.cosivina_python, args.seconds)


def run(cosivina: Path | None, cosivina_python: Path | None, seconds: float) -> None:
    rng = np.random.default_rng(0)
    arch = architecture(1, rng)
    params = first_set(arch)
    reference, stimulus = dnf_core_activation(arch, AGREEMENT_STEPS)
    print(f"CPU: {cpu_name()}; one BLAS thread; field {SHAPE[0]} x {SHAPE[1]}")
    references = {}
    for label, where, runner, needs in (
        ("COSIVINA (Octave)", cosivina, run_octave, "octave"),
        ("cosivina_python (numba)", cosivina_python, run_cosivina_python, None),
    ):
        if where is None or (needs and shutil.which(needs) is None):
            missing = "no checkout given" if where is None else f"{needs} not installed"
            print(f"{label}: skipped ({missing})")
            continue
        activation, us = runner(where, params, stimulus, seconds)
        gap = np.abs(activation - reference).max()
        print(f"{label}: {us:.1f} us/field-step; after {AGREEMENT_STEPS} steps its "
              f"activation differs from dnf_core's by at most {gap:.1e}")  # fmt: skip
        if gap > 1e-6:
            raise SystemExit(f"{label} does not compute dnf_core's field (gap {gap:.1e})")
        references[label] = us
    header = "".join(f" {'x ' + k.split()[0]:>18}" for k in references)
    print(f"{'dnf_core Simulation':22} {'batch':>5} {'us/field-step':>14}{header}")
    for dtype, batch, us in dnf_core_rows(rng, seconds):
        ratios = "".join(f" {ref / us:18.1f}" for ref in references.values())
        print(f"{dtype:22} {batch:5d} {us:14.1f}{ratios}")


if __name__ == "__main__":
    main()
