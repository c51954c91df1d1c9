"""The two tasks of the closed-loop sessions: Chapter 5's characters from seven coloured
blocks (Section 5.4) and Chapter 6's toy car from seven parts (Section 6.3).

A task says of what kind each of its seven items is, in which order the kinds are
instructed, and where each item goes once grasped. The car is the block task with its
"order of the assembling part ... only mapped to the colour order in the colour policy"
(Chapter 6): its kinds chassis, cabin, wheel and spoiler take the place of the colours, the
four wheels in any order, so the fitted architecture runs on it unchanged. Its parts lie in
the blocks' line of seven (the wizard numbers them "1 to 7 ... far-right to far-left", as it
does the blocks: Section 6.2); where each part is mounted is an ASSUMPTION below, since the
thesis gives no dimensions.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np

from pipeline.task_geometry import (
    BLOCK_IDS,
    COLOUR_OF_BLOCK,
    COLOUR_ORDER,
    SEGMENT_LENGTH_M,
    placement_order,
    segment_xy,
)

N_KINDS = len(COLOUR_ORDER)  # the Colour policy's colours: every task has as many kinds
CAR = "car"  # the trial's name in the hrc_characters schema (its `character`)
# Section 6.3's assembly order; the parts of a kind in any order among themselves.
CAR_PART_ORDER: tuple[str, ...] = ("chassis", "cabin", "wheel", "spoiler")
CAR_PART_COUNTS = MappingProxyType({"chassis": 1, "cabin": 1, "wheel": 4, "spoiler": 1})
_L = SEGMENT_LENGTH_M
# ASSUMPTION: where each part is mounted, on the template's place (the car along +x, its
# centre at the template's middle segment): chassis and cabin at the centre, the wheels at
# the chassis's corners, the spoiler at its back.
CAR_MOUNTS = MappingProxyType(
    {
        "chassis": ((1.0 * _L, 0.0),),
        "cabin": ((1.0 * _L, 0.0),),
        "wheel": ((0.5 * _L, -0.5 * _L), (0.5 * _L, 0.5 * _L), (1.5 * _L, -0.5 * _L),
                  (1.5 * _L, 0.5 * _L)),
        "spoiler": ((0.3 * _L, 0.0),),
    }
)  # fmt: skip


@dataclass(frozen=True)
class Slot:
    """Where a grasped item goes: its position, and the kind it takes (None: any)."""

    kind: str | None
    xy: np.ndarray


@dataclass(frozen=True)
class SessionTask:
    """One task: the kind of each item 1..7, the instructed order of the kinds, and the slots
    of a trial (a character, or the car) in the order they are filled."""

    name: str
    kind_of_item: Mapping[int, str]
    kind_order: tuple[str, ...]

    @property
    def kind_index(self) -> np.ndarray:
        """(7,) each item's kind as its index in the instructed order (the Colour policy's
        colour of the block)."""
        return np.array([self.kind_order.index(self.kind_of_item[b]) for b in BLOCK_IDS])

    def current(self, remaining: Sequence[int], candidates: Sequence[int]) -> list[int]:
        """The candidates of the current kind: the first kind of the order with an item
        still among `remaining` (Section 4.3's colour rule; Section 6.3's assembly order).
        The block task's is task_geometry.current_colour_blocks, written again here over
        the task's kinds so that the Chapter 4 simulator's code, and so its fits'
        fingerprints, stay as they are."""
        kind = next(
            (k for k in self.kind_order if any(self.kind_of_item[b] == k for b in remaining)),
            None,
        )
        return [b for b in candidates if self.kind_of_item[b] == kind]

    def slots(self, trial: str) -> list[Slot]:
        """The slots of a trial in the order they are filled."""
        if self.name == CAR:
            return [Slot(kind, np.asarray(xy)) for kind in self.kind_order
                    for xy in CAR_MOUNTS[kind]]  # fmt: skip
        return [Slot(None, segment_xy(s)) for s in placement_order(trial)]


def take_slot(slots: list[Slot], kind: str) -> Slot:
    """Remove and return the first slot that takes an item of this kind."""
    k = next(i for i, slot in enumerate(slots) if slot.kind in (None, kind))
    return slots.pop(k)


BLOCKS = SessionTask("blocks", COLOUR_OF_BLOCK, COLOUR_ORDER)
CAR_TASK = SessionTask(
    CAR,
    MappingProxyType(
        dict(zip(BLOCK_IDS, [k for k in CAR_PART_ORDER for _ in range(CAR_PART_COUNTS[k])],
                 strict=True))
    ),
    CAR_PART_ORDER,
)  # fmt: skip
TASKS = MappingProxyType({"exp1": BLOCKS, "exp2": BLOCKS, "car": CAR_TASK})
