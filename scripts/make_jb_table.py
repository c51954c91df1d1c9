"""Generate the Jarque-Bera critical-value table on MATLAB ``jbtest``'s grid.

``jbtest`` interpolates in a table of Monte-Carlo critical values: 17 significance levels
(logspace(-3, -1, 10) and 0.01, 0.025, 0.05, 0.15, 0.2, 0.25, 0.5) by 32 sample sizes
(3 ... 2000) plus the chi-square(2) row at n = Inf. This script simulates our own table on
that grid (MATLAB's numbers are not ours to ship): for each size n it draws standard-normal
samples from a stream spawned from the seed and n, and takes the (1 - alpha) quantiles of
their JB statistics.

Every size gets N = 25 million replicates, so the Monte-Carlo standard error of a tail
probability, sqrt(alpha (1 - alpha) / N), is at most 1e-4 (the thesis prints JB p to four
decimals) at every tabulated point. The standard error of each critical value is estimated by
batch means (20 batches) and written beside the table. The normals come from SFC64, numpy's
fastest bit generator: on our machine it draws normals three times as fast as PCG64, which is
what makes 25 million replicates of the large sizes affordable.

    python scripts/make_jb_table.py --jobs 2   # about 55 minutes on two cores
"""

from __future__ import annotations

import argparse
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from analysis.normality import MATLAB_ALPHAS, MATLAB_SIZES, jb_statistic

DATA = Path(__file__).resolve().parents[1] / "analysis" / "data"
BATCHES = 20
REPLICATES = 25_000_000  # p standard error <= sqrt(0.25 / N) = 1e-4 at every alpha


def simulate(
    n: int, replicates: int, rng: np.random.Generator, chunk: int = 4 * 10**6
) -> np.ndarray:
    """JB statistics of `replicates` standard-normal samples of size n, in bounded chunks."""
    per_chunk = max(1, chunk // n)
    out = np.empty(replicates)
    for start in range(0, replicates, per_chunk):
        stop = min(start + per_chunk, replicates)
        out[start:stop] = jb_statistic(rng.standard_normal((stop - start, n)))
    return out


def row(n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Critical values at MATLAB_ALPHAS for size n and their batch-means standard errors."""
    rng = np.random.Generator(np.random.SFC64(np.random.SeedSequence([seed, n])))
    jb = simulate(n, REPLICATES, rng)
    levels = 1 - np.asarray(MATLAB_ALPHAS)
    cv = np.quantile(jb, levels)
    batch_cv = np.quantile(jb.reshape(BATCHES, -1), levels, axis=1)
    se = batch_cv.std(axis=1, ddof=1) / np.sqrt(BATCHES)
    return cv, se


def write(path: Path, header: list[str], rows: list[str]) -> None:
    """Write atomically: a half-written table must never be shipped."""
    tmp = path.with_suffix(".tmp")
    tmp.write_text("\n".join(header + rows) + "\n")
    tmp.replace(path)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=20240101)
    parser.add_argument("--out-dir", type=Path, default=DATA)
    parser.add_argument(
        "--jobs",
        type=int,
        default=1,
        help="sizes simulated in parallel (each row has its own "
        "stream, so the table is the same for any number of jobs)",
    )
    args = parser.parse_args()
    columns = "n,replicates," + ",".join(f"{a:.7g}" for a in MATLAB_ALPHAS)
    rows = {}
    largest_first = sorted(MATLAB_SIZES, reverse=True)  # the costliest rows start first
    with ProcessPoolExecutor(args.jobs) as pool:
        results = pool.map(row, largest_first, [args.seed] * len(largest_first))
        for n, (cv, se) in zip(largest_first, results, strict=True):
            rows[n] = cv, se
            print(f"n={n}: N={REPLICATES} cv(0.05)={cv[MATLAB_ALPHAS.index(0.05)]:.4f}", flush=True)

    def lines(k: int) -> list[str]:
        return [
            f"{n},{REPLICATES}," + ",".join(f"{v:.6f}" for v in rows[n][k]) for n in MATLAB_SIZES
        ]

    values, errors = lines(0), lines(1)
    made = (
        f"# made by scripts/make_jb_table.py --seed {args.seed}; "
        "rows: sample size n; columns: alpha"
    )
    write(
        args.out_dir / "jb_critical_values.csv",
        [
            "# Jarque-Bera upper critical values on MATLAB jbtest's grid (our own Monte Carlo)",
            made,
            columns,
        ],
        values,
    )
    write(
        args.out_dir / "jb_critical_values_se.csv",
        [
            f"# Monte-Carlo standard error of each critical value ({BATCHES} batch means)",
            made,
            columns,
        ],
        errors,
    )


if __name__ == "__main__":
    main()
