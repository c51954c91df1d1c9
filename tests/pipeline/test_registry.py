"""Exhibit ids are written once, in pipeline/registry.yaml: the steps with a rule of their own
build artefacts by builder name and the registry maps them to ids."""

import ast
from pathlib import Path

import pytest

from pipeline import registry

ROOT = Path(__file__).resolve().parents[2]


def test_a_rules_artefacts_are_renamed_to_the_ids_of_its_entries():
    built = {"convergence": 1, "identifiability": 2, "recovered_parameters": 3}
    assert registry.by_id("recovery_exhibits", built) == {
        "table_recovery": 1,
        "table_recovery_parameters": 2,
        "fig_recovery": 3,
    }


def test_an_entry_without_its_artefact_or_an_artefact_without_an_entry_is_an_error():
    with pytest.raises(KeyError, match=r"\['fig_recovery'\] name no builder"):
        registry.by_id("recovery_exhibits", {"convergence": 1, "identifiability": 2})
    with pytest.raises(KeyError, match=r"builders \['extra'\] are named by no entry"):
        registry.by_id(
            "recovery_exhibits",
            {"convergence": 1, "identifiability": 2, "recovered_parameters": 3, "extra": 4},
        )


def test_every_rule_entry_names_a_builder_unique_within_its_rule():
    entries = [e for e in (registry.tables() | registry.figures()).values() if "rule" in e]
    assert entries
    for rule in {e["rule"] for e in entries}:
        if rule == "motion_figure":  # one entry per job, chosen by its id
            continue
        builders = [e.get("builder") for e in registry.of_rule(rule).values()]
        assert None not in builders, rule
        assert len(set(builders)) == len(builders), rule


def test_no_step_or_builder_writes_an_exhibit_id():
    """The code under pipeline/ names no registry id in a string literal (the registry and
    the rules, which take the ids from it, are not code)."""
    ids = set(registry.tables()) | set(registry.figures())
    found = []
    for path in sorted((ROOT / "pipeline").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Constant) and node.value in ids:
                found.append(f"{path.relative_to(ROOT)}:{node.lineno} {node.value}")
    assert not found, found
