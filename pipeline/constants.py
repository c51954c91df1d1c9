"""Task and instrument constants of the thesis, in one place (Sections 4.2, 5.4, 5.6).

Kept in ``pipeline`` and handed to ``dnf_core``/``analysis`` as plain values, never
hard-coded inside them (../DESIGN.md section 3).
"""

from __future__ import annotations

from dataclasses import dataclass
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

# Section 5.4: the characters of the HRC experiments.
HRC_CHARACTERS: tuple[str, ...] = ("H", "2", "5", "3", "E", "6", "9", "8")

# HRC experiments of Chapter 5 and their two within-subject conditions (model first).
HRC_CONDITIONS = MappingProxyType(
    {
        "exp1": ("negotiation", "no_negotiation"),
        "exp2": ("negotiation", "wizard"),
        "car": ("model", "wizard"),
    }
)
# The experiments whose trials are the characters of Section 5.4 (the car task has its own).
CHARACTER_EXPERIMENTS: tuple[str, ...] = ("exp1", "exp2")
CONDITION_LABELS = MappingProxyType(
    {
        "exp1": {"negotiation": "With negotiation", "no_negotiation": "Without negotiation"},
        "exp2": {"negotiation": "With negotiation", "wizard": "Human decision-maker"},
        "car": {"model": "Model", "wizard": "Wizard of Oz"},
    }
)

# Godspeed questionnaire (Bartneck et al.): dimension -> number of items, 1-5 scale.
GODSPEED_ITEMS = MappingProxyType(
    {
        "anthropomorphism": 5,
        "animacy": 6,
        "likeability": 5,
        "perceived_intelligence": 5,
        "perceived_safety": 3,
    }
)
GODSPEED_SCALE = (1, 5)

# Chapter 6: seven car parts a trial; PeRDITA dimensions used (Section 6.5) with their items,
# each scored 0-100 (an assumption matching the printed maxima /500, /500, /800, /300).
CAR_PARTS = 7
PERDITA_ITEMS = MappingProxyType(
    {"collaboration": 5, "interaction": 5, "robot_perception": 8, "acting": 3}
)
PERDITA_ITEM_MAX = 100

OBJECTIVE_MEASURES: tuple[str, ...] = ("completion_time", "robot_task_share", "conflicts")
SUBJECTIVE_MEASURES: tuple[str, ...] = tuple(GODSPEED_ITEMS)

MEASURE_LABELS = MappingProxyType(
    {
        "completion_time": "Task Completion Time",
        "robot_task_share": "Robot Task Share",
        "conflicts": "Conflicts",
        "anthropomorphism": "Anthropomorphism",
        "animacy": "Animacy",
        "likeability": "Likeability",
        "perceived_intelligence": "Perceived Intelligence",
        "perceived_safety": "Perceived Safety",
        "collaboration": "Collaboration (/500)",
        "interaction": "Interaction (/500)",
        "robot_perception": "Robot perception (/800)",
        "acting": "Acting (/300)",
    }
)


def blocks_of(character: str) -> int:
    """Blocks needed to form a character: one per lit segment."""
    return len(SEGMENTS_OF_CHARACTER[character])


@dataclass(frozen=True)
class Demographics:
    """Section 4.4's summary of one experiment's participants."""

    n: int
    male: int
    left_handed: int
    dual_handed: int
    age: tuple[float, float, float, float]  # mean, SD, min, max (years)
    height: tuple[float, float, float, float]  # mean, SD, min, max (cm)


# Section 4.4. The dyadic text lists 85 right-, 11 left- and 2 dual-handed among 96 people
# (98); we read the 85 as including the two dual-handed, who used their right hand.
DEMOGRAPHICS = MappingProxyType(
    {
        "individual": Demographics(60, 44, 11, 0, (28.78, 5.7, 20, 48), (175.4, 8.63, 157, 191)),
        "dyadic": Demographics(96, 48, 11, 2, (30.92, 10.87, 18, 67), (171.27, 10.26, 148, 193)),
    }
)
DYAD_GENDER_MIX = MappingProxyType({"MM": 16, "FF": 16, "MF": 16})  # Section 4.4, 48 dyads


# Chapter 4's models: each individual policy model and the condition it is fitted to
# (Table 4.1, Table 4.2 rows 1-2).
INDIVIDUAL_MODELS = MappingProxyType({"distance": "distance", "colour_distance": "colour_distance"})


@dataclass(frozen=True)
class NegotiationLayer:
    """One fitted negotiation layer (Table 4.2 rows 3-6): the dyadic condition it is fitted
    to, the individual model it rides on (the colour conditions use the integrator: the
    colour shortlist, distance among it), and the styles of its training dyads ("mixed":
    Section 4.6's serial and parallel trials; "serial": turn-taking only, Table 4.2's row 6)."""

    condition: str
    model: str
    styles: str = "mixed"


NEGOTIATION_LAYERS = MappingProxyType(
    {
        "distance": NegotiationLayer("distance", "distance"),
        "colour": NegotiationLayer("colour", "colour_distance"),
        "colour_distance": NegotiationLayer("colour_distance", "colour_distance"),
        "colour_distance_serial": NegotiationLayer("colour_distance", "colour_distance", "serial"),
    }
)
