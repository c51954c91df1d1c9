"""The registry of exhibits (pipeline/registry.yaml): the single list rules come from.

Every thesis table and figure the pipeline builds has one entry; Snakemake's rules, their
targets, the report's order and the exhibit list of docs/exhibits.md are generated from it.
"""

from __future__ import annotations

from collections.abc import Mapping
from functools import lru_cache
from importlib import resources
from pathlib import Path

import yaml

TABLE_FORMATS = ("md", "tex", "csv")
FIGURE_FORMATS = ("png", "pdf")


@lru_cache(maxsize=1)
def _registry() -> dict:
    return yaml.safe_load(resources.files("pipeline").joinpath("registry.yaml").read_text())


def _by_id(kind: str) -> dict[str, dict]:
    entries = _registry()[kind]
    out = {e["id"]: e for e in entries}
    if len(out) != len(entries):
        raise ValueError(f"pipeline/registry.yaml: duplicate {kind} ids")
    return out


def tables() -> dict[str, dict]:
    """Table entries by id, in the order the thesis prints them."""
    return _by_id("tables")


def figures() -> dict[str, dict]:
    """Figure entries by id, in the order the thesis prints them."""
    return _by_id("figures")


def generic_tables() -> dict[str, dict]:
    """The table entries the generic `table` rule builds (no rule of their own)."""
    return {k: e for k, e in tables().items() if "rule" not in e}


def generic_figures() -> dict[str, dict]:
    """The figure entries the generic `figure` rule builds."""
    return {k: e for k, e in figures().items() if "rule" not in e}


def of_rule(rule: str) -> dict[str, dict]:
    """Entries (tables and figures) a named rule builds."""
    return {k: e for k, e in (tables() | figures()).items() if e.get("rule") == rule}


def precision_of(rule: str) -> dict[str, dict]:
    """The printed precision (options.precision) of each table a named rule builds, by the
    builder its entry names."""
    return {
        e["builder"]: e.get("options", {}).get("precision", {})
        for e in of_rule(rule).values()
        if e["id"] in tables()
    }


def by_id(rule: str, built: Mapping[str, object]) -> dict[str, object]:
    """What a rule's step built, keyed by builder name, re-keyed by the registry ids of the
    entries the rule builds (each entry's `builder` names its artefact), so that an exhibit's
    id is written once, here in registry.yaml. An entry that names no artefact, or an
    artefact that no entry names, is an error naming both."""
    entries = of_rule(rule)
    named = {exhibit_id: e.get("builder") for exhibit_id, e in entries.items()}
    missing = sorted(i for i, b in named.items() if b not in built)
    unnamed = sorted(set(built) - set(named.values()))
    if missing or unnamed:
        raise KeyError(
            f"pipeline/registry.yaml, rule {rule!r}: entries {missing} name no builder of its"
            f" step (it builds {sorted(built)}); builders {unnamed} are named by no entry"
        )
    return {exhibit_id: built[builder] for exhibit_id, builder in named.items()}


def compared(entry: Mapping) -> bool:
    """Whether an exhibit has a comparison CSV (a table with printed numbers to set beside
    it; tables of the generic rule always write one)."""
    return entry["id"] in tables() and ("rule" not in entry or entry["reported"] != "none")


def input_of(entry: Mapping) -> str:
    """The run input an exhibit's numbers are computed from, as `input` names it in the
    config: 'motion' (Chapter 4), 'interviews', 'reported' (counts the thesis prints), else
    'hrc' (the characters and questionnaires, the car task's too)."""
    if entry["chapter"] == "4":
        return "motion"
    dataset = entry.get("dataset", "measures")
    return dataset if dataset in ("interviews", "reported") else "hrc"


def outputs(entry: Mapping) -> list[str]:
    """The files an exhibit's rule writes for it."""
    if entry["id"] in tables():
        files = [f"reports/tables/{entry['id']}.{x}" for x in TABLE_FORMATS]
        if compared(entry):
            files.append(f"reports/comparison/{entry['id']}.csv")
        return files
    return [f"reports/figures/{entry['id']}.{x}" for x in entry.get("formats", FIGURE_FORMATS)]


def entry(exhibit_id: str) -> dict:
    """One table or figure entry; a clear error for an unknown id."""
    known = tables() | figures()
    try:
        return known[exhibit_id]
    except KeyError:
        raise KeyError(f"unknown exhibit {exhibit_id!r}; known: {', '.join(known)}") from None


def title(exhibit_id: str) -> str:
    """'Table 5.1' / 'Figure 5.2' for a thesis exhibit, or the entry's label."""
    found = entry(exhibit_id)
    if "label" in found:
        return found["label"]
    kind, _, number = exhibit_id.partition("_")
    return {"table": "Table ", "fig": "Figure "}[kind] + number.replace("_", ".")


def for_table(section: Mapping, table: str | None) -> dict:
    """A config section with its per-table overrides (`tables: {<thesis table>: {...}}`)
    applied for one table: each key given there replaces the section's."""
    overrides = dict(section.get("tables") or {}).get(table, {})
    return {k: v for k, v in section.items() if k != "tables"} | dict(overrides)


def run_options(exhibit: Mapping, config: Mapping) -> dict:
    """The run's values an entry's builder receives: the config sections it names
    (`config_section`: a section's name, or `{section: [keys]}` for some of its keys; with
    the overrides for the thesis table it reproduces or follows, `conventions_of`) and the
    seed if it is `seeded`."""
    sections = exhibit.get("config_section", [])
    table = exhibit.get("conventions_of", exhibit.get("reported"))
    options: dict = {}
    for section in [sections] if isinstance(sections, str | dict) else sections:
        named = section if isinstance(section, dict) else {section: None}
        for name, keys in named.items():
            values = for_table(config.get(name, {}), table)
            options |= values if keys is None else {k: values[k] for k in keys if k in values}
    if exhibit.get("seeded"):
        options["seed"] = config["seed"]
    return options


def markdown_list() -> str:
    """Every exhibit with its target and its other files, as docs/exhibits.md's table."""
    rows = ["| Exhibit | Target | Also written (under reports/) |", "| --- | --- | --- |"]
    for exhibit_id, found in (tables() | figures()).items():
        files = outputs(found)
        shown = ", ".join(f"`{Path(f).relative_to('reports')}`" for f in files[1:])
        rows.append(f"| {title(exhibit_id)}: {found['caption']} | `{files[0]}` | {shown} |")
    return "\n".join(rows) + "\n"
