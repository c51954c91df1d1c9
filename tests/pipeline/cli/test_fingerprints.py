"""A step's code fingerprint is the closure of its command-line module's imports
(`pipeline.codebase.code_files`): the expensive steps must not reach code they do not run,
or an edit there reruns them (the fits: about 18 min of job time; the recovery: 11 min)."""

import re
from collections import defaultdict

import pytest

from pipeline.codebase import code_files
from tests.conftest import ROOT


@pytest.mark.parametrize(
    ("module", "foreign"),
    [
        ("pipeline.cli.fit_policy", {"pipeline/chapter4/reference.py", "pipeline/registry.yaml"}),
        ("pipeline.cli.fit_negotiation", {"pipeline/chapter4/reference.py"}),
        # a policy fit does not run the negotiation layer: an edit there leaves it alone
        ("pipeline.cli.fit_policy", {"dnf_core/negotiation.py", "pipeline/chapter4/layer_fit.py"}),
        (
            "pipeline.cli.recovery",
            {"pipeline/registry.yaml", "pipeline/exhibits/chapter4/recovery.py"},
        ),
    ],
)
def test_a_fit_step_does_not_reach_the_exhibits_or_the_reference_fits(module, foreign):
    closure = set(code_files(ROOT, module))
    assert module.replace(".", "/") + ".py" in closure  # the closure is read at all
    assert not closure & foreign


def test_each_step_has_its_own_command_line_module():
    """A rule's code fingerprint is its step's module, so an edit to one step's code reruns
    that step alone. Two rules share a module only where they run the same step code: the
    Chapter 4 figures from this run's fits or from the shipped ones, and the networks'
    search and runs (both train with pipeline/chapter4/ann_run.py)."""
    uses = defaultdict(set)
    for rules in (ROOT / "pipeline" / "rules").glob("*.smk"):
        rule = None
        for line in rules.read_text().splitlines():
            if match := re.match(r"rule (\w+):", line):
                rule = match.group(1)
            if match := re.search(r'code=code\("(\w+)"\)', line):
                uses[match.group(1)].add(rule)
    shared = {module: rules for module, rules in uses.items() if len(rules) > 1}
    assert shared == {
        "chapter4_figures": {"chapter4_figures", "reference_figures"},
        "ann": {"ann_search", "fit_ann"},
    }
    assert all((ROOT / "pipeline" / "cli" / f"{module}.py").exists() for module in uses)
