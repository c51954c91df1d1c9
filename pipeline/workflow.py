"""Helpers of the Snakefile's rules (kept here, not in the .smk files, as Snakemake's
linter asks): the jobs' environment, code fingerprints, exhibit outputs, input paths."""

from __future__ import annotations

import hashlib
import json
import os
import shlex
import sys
from collections.abc import Iterable, Mapping
from pathlib import Path

from pipeline import registry
from pipeline.codebase import fingerprint
from pipeline.errors import InputError
from pipeline.ingest.motion import TABLES as MOTION_TABLES


def prepare_job_environment() -> None:
    """Rules call `python` from the environment Snakemake runs in (or a rule's conda env
    with --use-conda), not an absolute path: a moved checkout or another environment keeps
    the rules' parameters, so nothing reruns for it. Step loops run with one BLAS thread (a
    multi-threaded BLAS on the fields' small products is many times slower on shared cores;
    parallelism comes from jobs and shards), which also keeps outputs' bytes host-independent."""
    os.environ["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), os.environ["PATH"]])
    for variable in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ[variable] = "1"


def code(project: Path | str, cli_module: str) -> str:
    """The fingerprint of the code a rule runs: its command-line module's imports."""
    return fingerprint(project, f"pipeline.cli.{cli_module}")


def registry_entries(*, rule: str | None = None, exhibit: str | None = None) -> str:
    """The registry entries a rule's step builds (all of a rule's, one exhibit's, or with
    neither every entry: the report's), as a JSON parameter: an edit to them reruns that
    rule and no other, since registry.yaml is in no code fingerprint
    (pipeline/codebase.py: PARAMETER_FILES)."""
    if rule is not None:
        entries = registry.of_rule(rule)
    elif exhibit is not None:
        entries = {exhibit: registry.entry(exhibit)}
    else:
        entries = registry.tables() | registry.figures()
    return json.dumps(entries, sort_keys=True)


def content_digest(files: Mapping[str, Iterable[str]]) -> str:
    """One SHA-256 over the bytes of a run's real input files (config key -> paths), a
    parameter of every job that reads their validated copies. Snakemake ignores a deleted
    intermediate file and reruns on mtimes only; with the content as a parameter, a changed
    real input reruns what reads it (even after a failed validation removed the typed
    copies), and a deleted one stops the run here, naming its config key."""
    digest = hashlib.sha256()
    for key, paths in files.items():
        for path in paths:
            try:
                digest.update(Path(path).read_bytes())
            except FileNotFoundError:
                raise InputError(f"config {key}: {path}: file not found") from None
    return digest.hexdigest()


def outputs_of(entries: Mapping[str, Mapping]) -> list[str]:
    """Every file the rules write for these registry entries."""
    return [path for e in entries.values() for path in registry.outputs(e)]


def of_dataset(values: Mapping[str, str], wildcards) -> str:
    """The value for the dataset a generic table or figure is built from (its file, or its
    data label): an input or params function."""
    name = wildcards.get("table") or wildcards.get("figure")
    return values[registry.entry(name).get("dataset", "measures")]


def motion_logs(directories: Mapping[str, str], experiment: str) -> list[str]:
    """The four Parquet tables of one experiment's motion logs."""
    return [f"{directories[experiment]}/{t}.parquet" for t in MOTION_TABLES]


def fits_of(replicates: Iterable[int], fit_ids: Iterable[str], name: str = "fit.json") -> list[str]:
    """Every replicate's result file of the given fits."""
    return [f"results/chapter4/{f}/r{k}/{name}" for f in fit_ids for k in replicates]


def start_argument(starts: Mapping[str, Mapping], source: str | None, fit_id: str) -> str:
    """The --start argument of a fit: its pinned parameters and their provenance."""
    if fit_id not in starts:
        return ""
    return "--start " + shlex.quote(json.dumps({"source": source, **starts[fit_id]}))
