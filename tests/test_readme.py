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


def test_every_page_the_code_names_is_in_the_repository():
    """Docstrings and comments point to pages a clone has (README.md, docs/*.md), never to
    files outside the checkout."""
    named = re.compile(r"(?<![\w/.-])((?:\.\./)*(?:docs/[\w-]+|[A-Z][A-Z_]+)\.md)\b")
    packages = ("analysis", "dnf_core", "pipeline", "benchmarks", "scripts", "tests")
    sources = [p for package in packages for p in sorted((ROOT / package).rglob("*.py"))]
    sources.remove(ROOT / "tests" / "test_readme.py")  # its patterns name no page
    sources += [ROOT / "Snakefile", *sorted((ROOT / "pipeline" / "rules").glob("*.smk"))]
    missing = [
        f"{source.relative_to(ROOT)}: {page}"
        for source in sources
        for page in named.findall(source.read_text())
        if not (ROOT / page).resolve().is_relative_to(ROOT.resolve()) or not (ROOT / page).is_file()
    ]
    assert len(sources) > 100 and not missing, missing
