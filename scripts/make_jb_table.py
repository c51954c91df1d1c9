"""Generate analysis/data/jb_critical_values.csv: Monte-Carlo critical values of Jarque-Bera.

For each sample size n, draw REPLICATES standard-normal samples (seeded), compute the JB
statistic of each and take the (1 - alpha) empirical quantile for every alpha. The result
is our own table, playing the role MATLAB's shipped table plays in ``jbtest``.

    python scripts/make_jb_table.py --replicates 200000 --seed 20240101
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from analysis.normality import jb_statistic

SIZES = (
    4,
    5,
    6,
    7,
    8,
    9,
    10,
    12,
    15,
    20,
    25,
    30,
    35,
    40,
    50,
    60,
    80,
    100,
    150,
    200,
    300,
    500,
    1000,
    2000,
)
ALPHAS = (0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5)
OUT = Path(__file__).resolve().parents[1] / "analysis" / "data" / "jb_critical_values.csv"


def simulate(n: int, replicates: int, rng: np.random.Generator, chunk: int = 10**7) -> np.ndarray:
    """JB statistics of `replicates` normal samples of size n, in memory-bounded chunks."""
    per_chunk = max(1, chunk // n)
    parts = []
    done = 0
    while done < replicates:
        m = min(per_chunk, replicates - done)
        parts.append(jb_statistic(rng.standard_normal((m, n))))
        done += m
    return np.concatenate(parts)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--replicates", type=int, default=200_000)
    parser.add_argument("--seed", type=int, default=20240101)
    parser.add_argument("--out", type=Path, default=OUT)
    args = parser.parse_args()
    rng = np.random.default_rng(args.seed)
    lines = [
        f"# Jarque-Bera upper critical values; replicates={args.replicates} seed={args.seed}",
        "# made by scripts/make_jb_table.py; rows: sample size n; columns: alpha",
        "n," + ",".join(f"{a:g}" for a in ALPHAS),
    ]
    for n in SIZES:
        jb = simulate(n, args.replicates, rng)
        cv = np.quantile(jb, 1 - np.asarray(ALPHAS))
        lines.append(f"{n}," + ",".join(f"{v:.6f}" for v in cv))
        print(f"n={n}: cv(0.05)={cv[ALPHAS.index(0.05)]:.4f}", flush=True)
    args.out.write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
