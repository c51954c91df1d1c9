"""The direction of imports (DESIGN: `pipeline -> {dnf_core, analysis}`, wings downward):
analysis imports neither dnf_core nor pipeline; dnf_core only numpy, scipy, its optimiser
libraries and the standard library; a pipeline wing never imports a wing above it."""

import ast
import sys

import pytest

from tests.conftest import ROOT

# pipeline's wings, lowest first; modules directly in pipeline/ are the base (0), and the
# entry points (the command line, the Snakefile's helpers) sit on top with the cli
WINGS = {"ingest": 1, "synthetic": 1, "measures": 1, "chapter4": 2, "exhibits": 2}
WINGS |= {"reproduction": 3, "report": 3, "cli": 4, "__main__": 4, "workflow": 4}
DNF_CORE_MAY_IMPORT = {"numpy", "scipy", "cma", "deap", "threadpoolctl", "dnf_core"}


def _imports(path):
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            yield from (alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            yield node.module


def _rank(module: str) -> int | None:
    parts = module.split(".")
    if parts[0] != "pipeline":
        return None
    return WINGS.get(parts[1], 0) if len(parts) > 1 else 0


def _module(path, root) -> str:
    return ".".join(path.relative_to(root).with_suffix("").parts).removesuffix(".__init__")


def _upward_imports(root) -> list[str]:
    wrong = []
    for path in sorted((root / "pipeline").rglob("*.py")):
        own = _rank(_module(path, root))
        for name in _imports(path):
            rank = _rank(name)
            if rank is not None and rank > own:
                wrong.append(f"{_module(path, root)} imports {name}")
    return wrong


@pytest.mark.parametrize("package", ["analysis", "dnf_core"])
def test_the_libraries_do_not_import_the_pipeline(package):
    wrong = []
    for path in sorted((ROOT / package).rglob("*.py")):
        for name in _imports(path):
            top = name.split(".")[0]
            allowed = (
                top not in {"pipeline", "dnf_core"}
                if package == "analysis"
                else top in DNF_CORE_MAY_IMPORT or top in sys.stdlib_module_names
            )
            if not allowed:
                wrong.append(f"{path.relative_to(ROOT)} imports {name}")
    assert wrong == []


def test_pipeline_wings_import_downward_only():
    assert _upward_imports(ROOT) == []


def test_a_planted_upward_import_is_found(tmp_path):
    (tmp_path / "pipeline" / "ingest").mkdir(parents=True)
    (tmp_path / "pipeline" / "io.py").write_text("from pipeline.report.page import build\n")
    (tmp_path / "pipeline" / "ingest" / "x.py").write_text(
        "import pipeline.exhibits.table\nfrom pipeline.errors import InputError\n"
    )
    assert _upward_imports(tmp_path) == [
        "pipeline.ingest.x imports pipeline.exhibits.table",
        "pipeline.io imports pipeline.report.page",
    ]
