"""Geometry and task constants of the human-human pick-and-place experiments (Sections 4.1-4.4).

The thesis gives no dimensions of its table, template or blocks, so every length below
is an ASSUMPTION, stated once here and handed to the simulator, the checks and (later)
the DNF core as plain arrays (docs/real_data.md, "Motion logs").

Table frame: metres, origin at the table centre, x along the table's length, y across
it (participant p1 sits at y < 0 facing +y, p2 at y > 0 facing -y), z up from the top.
The 7-segment template lies "horizontally" with segment d at the table centre (Fig 4.1):
the digit's height runs along +x from d (bottom) to a (top).
"""

from __future__ import annotations

from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from pipeline.characters import SEGMENTS_OF_CHARACTER

TABLE_SIZE_M = (1.20, 0.80)  # assumption: length (x) and width (y)
SEGMENT_LENGTH_M = 0.10  # assumption: one template segment
BLOCK_SIZE_M = 0.04  # assumption: the edge of a block; Fitts' target width
BLOCK_SPACING_M = 0.06  # assumption: centre-to-centre in the initial line
BLOCK_LINE_CENTRE_M = (-0.25, 0.0)  # assumption: the line of blocks, beside the template
BLOCK_HEIGHT_M = 0.03  # assumption: the wrist's height over the table at grasp and place
REST_M = (0.15, 0.32)  # assumption: |x| and |y| of a resting dominant hand

# Section 4.3: the characters of the human-human experiments, in the order performed.
MOTION_CHARACTERS: tuple[str, ...] = ("H", "3", "E", "9", "6", "2", "5", "8")
EXPERIMENTS: tuple[str, ...] = ("individual", "dyadic")
CONDITIONS: tuple[str, ...] = ("distance", "colour", "colour_distance", "uninstructed")
AGENTS: tuple[str, ...] = ("p1", "p2")

# Seven blocks in four colours, three pairs and a single (assumption: the thesis names only
# blue and black blocks, in Figs 4.3-4.5). The colour order of the colour conditions is the
# order of this mapping; blocks are numbered 1-7 in it.
BLOCK_COLOURS = MappingProxyType({"blue": 2, "black": 1, "red": 2, "green": 2})
COLOUR_ORDER: tuple[str, ...] = tuple(BLOCK_COLOURS)
BLOCK_IDS: tuple[int, ...] = tuple(range(1, 1 + sum(BLOCK_COLOURS.values())))
COLOUR_OF_BLOCK = MappingProxyType(
    dict(zip(BLOCK_IDS, [c for c, n in BLOCK_COLOURS.items() for _ in range(n)], strict=True))
)

_L = SEGMENT_LENGTH_M
# Segment centres in the table frame (a top ... g middle, standard 7-segment naming).
SEGMENT_POSITIONS = MappingProxyType(
    {
        "a": (2.0 * _L, 0.0),
        "b": (1.5 * _L, 0.5 * _L),
        "c": (0.5 * _L, 0.5 * _L),
        "d": (0.0, 0.0),
        "e": (0.5 * _L, -0.5 * _L),
        "f": (1.5 * _L, -0.5 * _L),
        "g": (1.0 * _L, 0.0),
    }
)


COLOUR_RULE_CONDITIONS: tuple[str, ...] = ("colour", "colour_distance")


def current_colour_blocks(blocks_left: list[int], candidates: list[int]) -> list[int]:
    """The candidates of the current colour: the first colour of the order that still has a
    block among blocks_left (the instructed colour rule of Section 4.3)."""
    current = next(c for c in COLOUR_ORDER if any(COLOUR_OF_BLOCK[b] == c for b in blocks_left))
    return [b for b in candidates if COLOUR_OF_BLOCK[b] == current]


def segment_xy(segment: str) -> np.ndarray:
    """Centre of a template segment in the table frame (m)."""
    return np.asarray(SEGMENT_POSITIONS[segment], dtype=float)


def placement_order(character: str) -> tuple[str, ...]:
    """The order segments are filled: the first block to the central segment (Section 4.3).

    That is d, or for a character without d (H) its segment nearest the table centre; the
    thesis fixes only the first, so the rest follow by distance from it (ties by name).
    """
    segments = sorted(SEGMENTS_OF_CHARACTER[character])
    first = min(segments, key=lambda s: (np.hypot(*segment_xy(s)), s))
    rest = sorted(
        (s for s in segments if s != first),
        key=lambda s: (np.hypot(*(segment_xy(s) - segment_xy(first))), s),
    )
    return (first, *rest)


def initial_layout(trial_index: int, line_order: np.ndarray) -> np.ndarray:
    """(7, 2) block centres: a line, horizontal on even and vertical on odd trials (Fig 4.2).

    line_order[k] is the block (index into BLOCK_IDS) at line slot k, randomised per trial.
    """
    offsets = (np.arange(len(BLOCK_IDS)) - (len(BLOCK_IDS) - 1) / 2) * BLOCK_SPACING_M
    along = np.zeros((len(BLOCK_IDS), 2))
    along[:, trial_index % 2] = offsets
    xy = np.empty_like(along)
    xy[np.asarray(line_order)] = np.asarray(BLOCK_LINE_CENTRE_M) + along
    return xy


def rest_xy(agent: str, handedness: str) -> np.ndarray:
    """Where an agent's dominant wrist rests at the start (in front of it, on its hand's side)."""
    facing = 1.0 if agent == "p1" else -1.0  # p1 faces +y, so its right is +x
    side = -1.0 if handedness == "left" else 1.0
    return np.array([facing * side * REST_M[0], -facing * REST_M[1]])


def table_bounds(margin: float = 0.5) -> tuple[float, float, float]:
    """Half-length, half-width and height (m) within which a wrist sample must lie."""
    return TABLE_SIZE_M[0] / 2 + margin, TABLE_SIZE_M[1] / 2 + margin, 1.0 + margin


@dataclass(frozen=True)
class Grid:
    """Cells over the table top: rows along y, columns along x, about cell_m metres each
    (the counts are rounded so that the cells tile the table exactly)."""

    cell_m: float

    @property
    def shape(self) -> tuple[int, int]:
        return (
            int(round(TABLE_SIZE_M[1] / self.cell_m)),
            int(round(TABLE_SIZE_M[0] / self.cell_m)),
        )

    def cells(self, x: np.ndarray, y: np.ndarray) -> np.ndarray:
        """(..., 2) fractional (row, column) of table points; cell centres are whole."""
        rows, cols = self.shape
        row = (np.asarray(y) / TABLE_SIZE_M[1] + 0.5) * rows - 0.5
        col = (np.asarray(x) / TABLE_SIZE_M[0] + 0.5) * cols - 0.5
        return np.stack([row, col], axis=-1)
