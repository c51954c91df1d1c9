"""Chapter 4's human-human study: its participants (Section 4.4) and the models and negotiation
layers fitted to it (Tables 4.1-4.2)."""

from __future__ import annotations

from dataclasses import dataclass
from types import MappingProxyType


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
