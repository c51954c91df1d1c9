"""Generation time, peak memory and size on disk of the full synthetic motion cohort.

The full cohort of Section 4.4 (60 individuals, 48 dyads, 8 characters, 100 Hz), with the
main config's seed and settings, simulated and written as Parquet, then read back and
validated. The baseline in the same run is the cost of writing the same tables as CSV,
the format a lab would export from its tracker.

    .venv/bin/python -m benchmarks.bench_motion_cohort
"""

from __future__ import annotations

import tempfile
import time
import tracemalloc
from pathlib import Path

import yaml

from pipeline.ingest.motion import TABLES, read_motion_logs, write_parquet
from pipeline.synthetic.motion import motion_settings, simulate_motion
from pipeline.task_geometry import EXPERIMENTS

ROOT = Path(__file__).resolve().parents[1]


def main() -> None:
    config = yaml.safe_load((ROOT / "config" / "config.yaml").read_text())
    settings = motion_settings(config["synthetic"]["motion"])
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        tracemalloc.start()
        start = time.perf_counter()
        rows, tables = 0, {}
        for experiment in EXPERIMENTS:
            tables[experiment] = simulate_motion(experiment, config["seed"], settings)
            rows += len(tables[experiment]["samples"])
        simulated = time.perf_counter()
        for experiment in EXPERIMENTS:
            for name in TABLES:
                write_parquet(out / experiment / f"{name}.parquet", tables[experiment][name])
        written = time.perf_counter()
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
        parquet = sum(p.stat().st_size for p in out.rglob("*.parquet"))
        for experiment in EXPERIMENTS:
            read_motion_logs({n: out / experiment / f"{n}.parquet" for n in TABLES})
        validated = time.perf_counter()
        csv_start = time.perf_counter()
        for experiment in EXPERIMENTS:
            tables[experiment]["samples"].to_csv(out / f"{experiment}.csv", index=False)
        csv_time = time.perf_counter() - csv_start
        csv_size = sum(p.stat().st_size for p in out.glob("*.csv"))
    print(f"samples: {rows} rows (both experiments, 100 Hz)")
    print(f"simulate: {simulated - start:.1f} s; write Parquet: {written - simulated:.1f} s")
    print(f"read + validate: {validated - written:.1f} s")
    print(f"Parquet on disk: {parquet / 1e6:.1f} MB; peak traced memory {peak / 1e6:.0f} MB")
    print(f"baseline, samples as CSV: {csv_time:.1f} s, {csv_size / 1e6:.1f} MB")


if __name__ == "__main__":
    main()
