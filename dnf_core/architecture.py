"""An architecture is data: elements plus connections between them (COSIVINA's design)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

from dnf_core.elements import Element


@dataclass(frozen=True, kw_only=True)
class Connection:
    """The ``component`` of ``source`` is an input of ``target`` (fields sum their inputs)."""

    source: str
    target: str
    component: str = "output"


@dataclass(frozen=True, kw_only=True)
class Architecture:
    """Elements in step order and the connections between them."""

    elements: Sequence[Element]
    connections: Sequence[Connection] = field(default_factory=tuple)

    def __post_init__(self) -> None:
        names = [e.name for e in self.elements]
        duplicates = {n for n in names if names.count(n) > 1}
        if duplicates:
            raise ValueError(f"duplicate element names: {sorted(duplicates)}")
        by_name = {e.name: e for e in self.elements}
        for c in self.connections:
            for end in (c.source, c.target):
                if end not in by_name:
                    raise ValueError(
                        f"connection {c.source} -> {c.target}: unknown element {end!r}"
                    )
            if tuple(by_name[c.source].shape) != tuple(by_name[c.target].shape):
                raise ValueError(
                    f"connection {c.source} -> {c.target}: shapes {by_name[c.source].shape} and "
                    f"{by_name[c.target].shape} differ"
                )

    @classmethod
    def from_links(
        cls, elements: Sequence[Element], links: Sequence[tuple[str, str]]
    ) -> Architecture:
        """An architecture from (source, target) pairs; a source is an element's output,
        or "element.component" for another of its components."""
        connections = []
        for source, target in links:
            name, _, component = source.partition(".")
            connections.append(
                Connection(source=name, target=target, component=component or "output")
            )
        return cls(elements=elements, connections=connections)

    def inputs_of(self, name: str) -> list[Connection]:
        return [c for c in self.connections if c.target == name]
