"""Constants of the HRC experiments and their instruments (Chapters 5-6, Sections 5.4, 5.6).

The 7-segment characters are in ``pipeline.characters`` and Chapter 4's study (its
participants, models and layers) in ``pipeline.motion_study``: a rule's code fingerprint
follows its imports, so the model fits do not rerun when a label of Chapters 5-6 changes.

Kept in ``pipeline`` and handed to ``dnf_core``/``analysis`` as plain values, never
hard-coded inside them (README.md, "Layout": imports point down).
"""

from __future__ import annotations

from types import MappingProxyType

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
# The thesis's tables of the objective measures' means and SDs per HRC experiment.
DESCRIPTIVE_TABLES = MappingProxyType({"exp1": "5.2", "exp2": "5.7"})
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
