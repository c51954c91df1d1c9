"""A step's code fingerprint is the closure of its command-line module's imports
(`pipeline.codebase.code_files`): the expensive steps must not reach code they do not run,
or an edit there reruns them (the fits: about 18 min of job time; the recovery: 11 min)."""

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
