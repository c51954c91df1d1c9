"""The reference fits shipped with the project (data/chapter4/reference_fits/).

A fit at a thorough budget takes longer than a default run should, so the project ships the
fit results of one such run of the default cohort (every replicate's `fit.json`) with their
provenance: the commit, config and command that made them, the cohort's fitting inputs
(SHA-256, and the exact sum of each column) and the time it took. The default run builds
Tables 4.1-4.3 from them beside its own quick fits, and says whether its cohort is the one
they were fitted to: byte for byte, or to floating-point rounding where the CPU's vector
instructions change the synthetic cohort's bytes (the fits were made on AVX-512; an AVX2
CPU writes other bytes).
"""

from __future__ import annotations

import hashlib
import math
import shutil
from collections.abc import Iterable, Mapping
from pathlib import Path

import pandas as pd
import yaml

from pipeline.chapter4.result import FitResult, read_fits

PROVENANCE = "provenance.yaml"
ROUNDING = 1e-9  # relative: a CPU's last-digit noise is ~1e-16, another cohort's ~1e-3


def sha256(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def column_sums(path: Path) -> dict:
    """The row count and each numeric column's exactly rounded sum (math.fsum, so the same
    values give the same sums on any CPU) of a fitting input."""
    frame = pd.read_parquet(path)
    numeric = frame.select_dtypes("number")
    return {"rows": len(frame)} | {c: math.fsum(numeric[c].dropna()) for c in numeric.columns}


def same_sums(recorded: Mapping, found: Mapping) -> bool:
    """Whether two fitting inputs' column sums agree to floating-point rounding."""
    return recorded.keys() == found.keys() and all(
        math.isclose(recorded[k], found[k], rel_tol=ROUNDING, abs_tol=ROUNDING) for k in recorded
    )


def ship(fits: Iterable[Path], fit_inputs: Mapping[str, Path], out: Path, about: Mapping) -> dict:
    """Copy fit results under out/<fit>/r<k>/fit.json and write out/provenance.yaml: `about`
    (commit, config, command, seconds, machine) and each fitting input's SHA-256 and column
    sums."""
    shipped = []
    for path in sorted(map(Path, fits)):
        fit = FitResult.read(path)
        target = out / fit.model / f"r{fit.replicate}" / "fit.json"
        target.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(path, target)
        shipped.append(str(target.relative_to(out)))
    provenance = {
        **dict(about),
        "fit_inputs": {name: sha256(p) for name, p in sorted(fit_inputs.items())},
        "fit_input_sums": {name: column_sums(p) for name, p in sorted(fit_inputs.items())},
        "fits": shipped,
    }
    (out / PROVENANCE).write_text(yaml.safe_dump(provenance, sort_keys=False, width=100))
    return provenance


def read_shipped(root: Path) -> tuple[dict, dict[str, list[FitResult]]]:
    """The provenance and the fits (by id, replicates in order) of a shipped directory."""
    provenance = yaml.safe_load((root / PROVENANCE).read_text())
    return provenance, read_fits(root / f for f in provenance["fits"])


def cohort_match(provenance: Mapping, fit_inputs: Mapping[str, Path]) -> str:
    """'bytes', 'rounding' or 'other': how this run's fitting inputs compare with the ones
    the shipped fits were fitted to."""
    if all(provenance["fit_inputs"].get(k) == sha256(p) for k, p in fit_inputs.items()):
        return "bytes"
    sums = provenance.get("fit_input_sums", {})
    if all(k in sums and same_sums(sums[k], column_sums(p)) for k, p in fit_inputs.items()):
        return "rounding"
    return "other"


def provenance_note(provenance: Mapping, fit_inputs: Mapping[str, Path]) -> str:
    """What the shipped fits are and whether this run's cohort is the one they were fitted
    to: the same fitting inputs byte for byte, or to floating-point rounding (`same_sums`)."""
    cohort = {
        "bytes": "This run's fitting inputs are the ones they were fitted to.",
        "rounding": "This run's fitting inputs are the ones they were fitted to, to "
        "floating-point rounding (their bytes differ on this CPU; every column's sum agrees "
        "to 1e-9).",
        "other": "This run's fitting inputs are NOT the ones they were fitted to (another "
        "seed, config or data): the fits describe that cohort, not this run's.",
    }[cohort_match(provenance, fit_inputs)]
    return (
        f"Reference fits shipped in data/chapter4/reference_fits/: {provenance['profile']} "
        f"profile ({provenance['optimiser']}), {provenance['replicates']} seeded replicates, "
        f"made with commit {provenance['commit'][:12]} from {provenance['config']} in "
        f"{provenance['minutes']} min on {provenance['machine']}. {cohort}"
    )
