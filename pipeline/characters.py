"""The 7-segment characters both studies build, one block per lit segment (Sections 4.3, 5.4)."""

from __future__ import annotations

from types import MappingProxyType

# 7-segment display: a top, b top-right, c bottom-right, d bottom, e bottom-left,
# f top-left, g middle. The thesis places its first block on segment d.
SEGMENTS_OF_CHARACTER = MappingProxyType(
    {
        "H": "bcefg",
        "2": "abdeg",
        "5": "acdfg",
        "3": "abcdg",
        "E": "adefg",
        "6": "acdefg",
        "9": "abcdfg",
        "8": "abcdefg",
    }
)


def blocks_of(character: str) -> int:
    """Blocks needed to form a character: one per lit segment."""
    return len(SEGMENTS_OF_CHARACTER[character])
