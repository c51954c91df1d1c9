"""The registry of thesis tables (pipeline/registry.yaml): the single list rules come from."""

from __future__ import annotations

from functools import lru_cache
from importlib import resources

import yaml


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


def generic_tables() -> dict[str, dict]:
    """The table entries the generic `table` rule builds (no rule of their own)."""
    return {k: e for k, e in tables().items() if "rule" not in e}


def figures() -> dict[str, dict]:
    """Figure entries by id, in the order the thesis prints them."""
    return _by_id("figures")


def entry(table_id: str) -> dict:
    """One table or figure entry; a clear error for an unknown id."""
    known = tables() | figures()
    try:
        return known[table_id]
    except KeyError:
        raise KeyError(f"unknown exhibit {table_id!r}; known: {', '.join(known)}") from None
