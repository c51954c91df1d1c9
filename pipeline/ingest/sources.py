"""The record of a run's inputs: each file's role, path, hash, kind and size.

The validation steps write one record per input family (`results/inputs/*/sources.json`);
the report's provenance table and its synthetic banner are drawn from the records, so what
a page says about its data is what was validated, file by file.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Mapping
from pathlib import Path

from pipeline.ingest.motion import write_parquet
from pipeline.io import sha256, write_text

# Data are real or simulated (the calibrated cohort, or closed-loop sessions); reference
# files (the thesis's printed numbers, the synthetic targets) are what data are compared to.
SIMULATED = ("synthetic", "closed-loop")
DATA_KINDS = (*SIMULATED, "real")
KINDS = (*DATA_KINDS, "reference")


def source_record(
    role: str,
    path: Path | str,
    kind: str,
    rows: int | None,
    warnings: Iterable[str] = (),
) -> dict:
    """One input's entry: what it is, where it was read, its SHA-256, real or simulated,
    its data rows (None for a reference file) and what validation accepted but warns of."""
    if kind not in KINDS:
        raise ValueError(f"source kind {kind!r}; expected one of {KINDS}")
    return {
        "role": role,
        "path": str(path),
        "sha256": sha256(path),
        "kind": kind,
        "rows": rows,
        "warnings": list(warnings),
    }


def write_sources(path: Path | str, records: Iterable[Mapping]) -> None:
    """The records as JSON (sorted keys: same inputs, same bytes)."""
    write_text(path, json.dumps(list(records), indent=1, sort_keys=True) + "\n")


def write_typed_copies(out: Path, tables: Mapping, records: Iterable[Mapping]) -> None:
    """The validated tables as typed copies (Parquet) and, last, the record of the inputs they
    copy: a run whose record exists has all of its copies."""
    for name, frame in tables.items():
        write_parquet(out / f"{name}.parquet", frame)
    write_sources(out / "sources.json", records)


def read_sources(paths: Iterable[Path | str]) -> list[dict]:
    """Every record of the given files, in order."""
    return [record for p in paths for record in json.loads(Path(p).read_text())]


def input_warnings(records: Iterable[Mapping]) -> list[str]:
    """'<path>: <warning>' for every warning of every record (older records have none)."""
    return [f"{r['path']}: {w}" for r in records for w in r.get("warnings", [])]


def simulated_roles(records: Iterable[Mapping]) -> list[str]:
    """The inputs whose data are simulated (synthetic or closed-loop), for the banner: one
    name per family ('motion logs (dyadic)' for its four tables)."""
    roles = [r["role"].split(":")[0] for r in records if r["kind"] in SIMULATED]
    return list(dict.fromkeys(roles))
