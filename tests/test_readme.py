"""The README's code example runs and does what it says."""

import re

from tests.conftest import ROOT


def test_readme_python_example_runs():
    text = (ROOT / "README.md").read_text()
    (code,) = re.findall(r"```python\n(.*?)```", text, re.S)
    namespace: dict = {}
    exec(code, namespace)
    assert namespace["trace"]["u.activation"].shape == (4, 1, 1, 40, 60)
