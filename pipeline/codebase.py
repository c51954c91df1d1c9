"""Fingerprints of the code a pipeline step runs, so a change reruns only what it affects.

The rules call the package through the shell, so Snakemake cannot see which Python code a
job runs. Each rule therefore passes, as a parameter, the fingerprint of the modules its
command-line module imports (followed through the project's own packages) and of the data
files those modules name (a template, a schema, the JB critical values: a file of the
module's package folder whose name appears in one of the module's strings; the registry is
passed to the rules as parameters instead, PARAMETER_FILES):
an edit to one of them changes the parameter and Snakemake's params trigger reruns the job;
an edit anywhere else does not. Paths are hashed relative to the project root, so a moved
checkout keeps its fingerprints.

Hand-written, because `modulefinder` follows every third-party import (numpy, pandas,
...) and reports no data files; only the edges inside this project matter here.
"""

from __future__ import annotations

import ast
import hashlib
from functools import cache
from pathlib import Path

PACKAGES = ("pipeline", "dnf_core", "analysis")
NOT_CODE = {"rules", "envs", "__pycache__"}  # rule files are Snakemake's own business
# Data the rules pass as parameters instead: each exhibit rule gets the registry entries it
# builds (pipeline/workflow.py: registry_entries), the report all of them,
# so a caption edit reruns that exhibit's rule, not every step that imports the registry.
PARAMETER_FILES = {"registry.yaml"}


def _module_file(root: Path, module: str) -> Path | None:
    base = root.joinpath(*module.split("."))
    for candidate in (base.with_suffix(".py"), base / "__init__.py"):
        if candidate.is_file():
            return candidate
    return None


# Files are parsed once per process (`cache`): the Snakefile fingerprints some 30 steps whose
# closures share most of their files (without it, 1,700 parses and 4 s of every Snakemake
# start). A process that edits code must not fingerprint it before and after.
@cache
def _imports(root: Path, path: Path, module: str) -> frozenset[str]:
    """Project modules a file imports (anywhere in it), with their parent packages."""
    found: set[str] = set()
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            names = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                parent = package.split(".")[: len(package.split(".")) - node.level + 1]
                base = ".".join([*parent, base] if base else parent)
            names = [base] + [f"{base}.{alias.name}" for alias in node.names]
        else:
            continue
        for name in names:
            if name.split(".")[0] in PACKAGES and _module_file(root, name):
                parts = name.split(".")
                found |= {".".join(parts[: k + 1]) for k in range(len(parts))}
    return frozenset(found)


@cache
def _closure(root: Path, module: str) -> frozenset[str]:
    seen, todo = set(), [module]
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        path = _module_file(root, name)
        if path is None:
            raise ModuleNotFoundError(f"{name} is not a module of this project")
        todo += sorted(_imports(root, path, name) - seen)
    return frozenset(seen)


@cache
def _package_data(directory: Path) -> tuple[Path, ...]:
    """Non-Python files of a package folder and of its sub-folders that are not packages."""
    out = []
    for path in directory.iterdir():
        if path.name in NOT_CODE or path.name.startswith("."):
            continue
        if path.is_file() and path.suffix not in (".py", ".pyc"):
            out.append(path)
        elif path.is_dir() and not (path / "__init__.py").exists():
            out += [p for p in path.rglob("*") if p.is_file() and "__pycache__" not in p.parts]
    return tuple(out)


@cache
def _named_data(path: Path) -> frozenset[Path]:
    """The data files of a module's package folder that the module names in a string."""
    strings = [
        node.value
        for node in ast.walk(ast.parse(path.read_text(), filename=str(path)))
        if isinstance(node, ast.Constant) and isinstance(node.value, str)
    ]
    return frozenset(
        f
        for f in _package_data(path.parent)
        if f.name not in PARAMETER_FILES and any(f.name in s for s in strings)
    )


def code_files(root: Path, module: str) -> list[str]:
    """Relative paths of every file the module's code depends on, sorted."""
    modules = _closure(root, module)
    files = {_module_file(root, m) for m in modules}
    for module_file in list(files):
        files |= _named_data(module_file)
    return sorted(str(f.relative_to(root)) for f in files)


def fingerprint(root: Path | str, module: str) -> str:
    """SHA-256 over the relative paths and contents of `code_files`."""
    root = Path(root).resolve()
    digest = hashlib.sha256()
    for name in code_files(root, module):
        digest.update(name.encode() + b"\0" + (root / name).read_bytes() + b"\0")
    return digest.hexdigest()
