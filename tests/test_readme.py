"""The README and docs: the DNF example runs, the exhibit list is current, links resolve."""

import re

from tests.conftest import ROOT


def test_the_dnf_example_runs():
    text = (ROOT / "docs" / "dnf_core.md").read_text()
    (code,) = re.findall(r"```python\n(.*?)```", text, re.S)
    namespace: dict = {}
    exec(code, namespace)
    assert namespace["trace"]["u.activation"].shape == (4, 1, 1, 40, 60)


def test_the_docs_list_every_registry_exhibit():
    from pipeline import registry

    text = (ROOT / "docs" / "exhibits.md").read_text()
    listed = text.split("<!-- exhibits:start -->\n")[1].split("<!-- exhibits:end -->")[0]
    assert listed == registry.markdown_list()


def test_every_relative_link_of_the_readme_and_docs_resolves():
    pages = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
    for page in pages:
        for target in re.findall(r"\]\(([^)#]+)(?:#[^)]*)?\)", page.read_text()):
            if "://" in target:
                continue
            assert (page.parent / target).exists(), f"{page.name} links to missing {target}"
