"""The registry of thesis tables (pipeline/registry.yaml): the single list rules come from."""

from __future__ import annotations

from functools import lru_cache
from importlib import resources

import yaml


@lru_cache(maxsize=1)
def tables() -> dict[str, dict]:
    """Registry entries by id, in the order the thesis prints them."""
    text = resources.files("pipeline").joinpath("registry.yaml").read_text()
    entries = yaml.safe_load(text)["tables"]
    out = {e["id"]: e for e in entries}
    if len(out) != len(entries):
        raise ValueError("pipeline/registry.yaml: duplicate table ids")
    return out


def entry(table_id: str) -> dict:
    """One registry entry; a clear error for an unknown id."""
    try:
        return tables()[table_id]
    except KeyError:
        raise KeyError(f"unknown table {table_id!r}; known: {', '.join(tables())}") from None
