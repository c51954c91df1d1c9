"""The reference fits shipped with the project (data/chapter4/reference_fits/).

A fit at a thorough budget takes longer than a default run should, so the project ships the
fit results of one such run of the default cohort (every replicate's `fit.json`) with their
provenance: the commit, config and command that made them, the cohort's fitting inputs
(SHA-256) and the time it took. The default run builds Tables 4.1-4.3 from them beside its
own quick fits, and says whether its cohort is the one they were fitted to.
"""

from __future__ import annotations

import hashlib
import shutil
from collections.abc import Iterable, Mapping
from pathlib import Path

import yaml

from pipeline.chapter4.result import FitResult, read_fits

PROVENANCE = "provenance.yaml"


def sha256(path: Path) -> str:
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


def ship(fits: Iterable[Path], fit_inputs: Mapping[str, Path], out: Path, about: Mapping) -> dict:
    """Copy fit results under out/<fit>/r<k>/fit.json and write out/provenance.yaml: `about`
    (commit, config, command, seconds, machine) and each fitting input's SHA-256."""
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
        "fits": shipped,
    }
    (out / PROVENANCE).write_text(yaml.safe_dump(provenance, sort_keys=False, width=100))
    return provenance


def read_shipped(root: Path) -> tuple[dict, dict[str, list[FitResult]]]:
    """The provenance and the fits (by id, replicates in order) of a shipped directory."""
    provenance = yaml.safe_load((root / PROVENANCE).read_text())
    return provenance, read_fits(root / f for f in provenance["fits"])


def provenance_note(provenance: Mapping, fit_inputs: Mapping[str, Path]) -> str:
    """What the shipped fits are and whether this run's cohort is the one they were fitted
    to (the same fitting inputs, byte for byte)."""
    same = all(
        provenance["fit_inputs"].get(name) == sha256(path) for name, path in fit_inputs.items()
    )
    cohort = (
        "This run's fitting inputs are the ones they were fitted to."
        if same
        else "This run's fitting inputs are NOT the ones they were fitted to (another seed, "
        "config or data): the fits describe that cohort, not this run's."
    )
    return (
        f"Reference fits shipped in data/chapter4/reference_fits/: {provenance['profile']} "
        f"profile ({provenance['optimiser']}), {provenance['replicates']} seeded replicates, "
        f"made with commit {provenance['commit'][:12]} from {provenance['config']} in "
        f"{provenance['minutes']} min on {provenance['machine']}. {cohort}"
    )
