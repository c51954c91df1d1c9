"""The decision-making architecture of Fig 3.1 run online, step by step: the robot of the
closed-loop sessions. Fed its own hand, the partner's wrist and the blocks on the table,
it returns the decision with the negotiation layer and without it (the own integrator
alone), read as the replays read theirs (Section 4.8), and the highest activation at a
shortlisted block, which says how far a field is from deciding.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from dnf_core.colour_policy import OnlineColour
from dnf_core.negotiation import layer_architecture
from dnf_core.online import LiveClock, OnlinePolicy
from dnf_core.policies import PARAMETERS, StimulusSettings, read_decisions
from dnf_core.readout import activation_at
from dnf_core.simulation import Simulation


class OnlineArchitecture:
    """The decision-making architecture of Fig 3.1 run online over T scenes: the Colour
    policy's shortlist (its trace demonstrated the colour order), the policy integrator as
    the agent's own model alone, and the negotiation layer (`dnf_core.negotiation`): the own
    field fed its own hand and the partner field fed the partner's wrist, coupled. Each step
    returns both decisions, with the layer and without it (the own integrator alone).

    colour_of_block (K,) or (T, K): each block's colour index in the colour order, the same
    in every scene or per scene (a task whose items' kinds stand for the colours); blocks
    (T, K, 2).
    """

    def __init__(
        self,
        policy: dict[str, np.ndarray],
        layer: dict[str, np.ndarray],
        shape: tuple[int, int],
        blocks: np.ndarray,
        colour_of_block: np.ndarray,
        trace: np.ndarray,
        stimuli: StimulusSettings | None = None,
        substeps: int = 1,
    ) -> None:
        self.colour_of_block = np.asarray(colour_of_block)
        n_colours = int(self.colour_of_block.max()) + 1
        self.trace = trace
        self.colour = OnlineColour(trace, len(blocks), n_colours)
        self.own = OnlinePolicy(policy, shape, blocks, stimuli, substeps)
        n, k = self.own.blocks.shape[:2]
        # one-sample dyadic scenes, sharing the own policy's blocks, overwritten each step
        self.scenes = dataclasses.replace(
            self.own.scenes,
            partner_wrist=np.zeros((n, 1, 2)),
            partner_labels=np.zeros((n, 1), dtype=np.int64),
        )
        first = {p: np.atleast_1d(np.asarray(layer[p], dtype=float))[:1] for p in PARAMETERS}
        self.layer = Simulation(
            layer_architecture(policy, first, self.scenes, LiveClock(), stimuli),
            n_trials=n,
            dtype=np.float32,
        )
        self.substeps = substeps

    @property
    def blocks(self) -> np.ndarray:
        return self.own.blocks

    @property
    def shortlist(self) -> np.ndarray:
        """(T, K) the blocks on the colour shortlist at the last step."""
        return self.scenes.present[:, 0]

    def new_scene(self, rows: np.ndarray, blocks: np.ndarray) -> None:
        """New block positions for the given scenes, every field there back at rest."""
        self.own.blocks[rows] = blocks
        for sim in (self.own.sim, self.layer, self.colour.sim):
            sim.reset_trials(rows)
        self.colour.sim.states["memory"]["output"][:, rows] = self.trace

    def step(
        self, own_hand: np.ndarray, partner_wrist: np.ndarray, on_table: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """One sample: own_hand, partner_wrist (T, 2) cells; on_table (T, K). Returns the
        decisions with the layer and without it, (T,) blocks 1..K, NO_BLOCK or UNDECIDED."""
        kinds = np.broadcast_to(self.colour_of_block, on_table.shape)
        colours = np.stack(
            [(on_table & (kinds == c)).any(axis=1) for c in range(self.colour.present.shape[1])],
            axis=1,
        )
        selected = self.colour.step(colours)
        shortlist = on_table & (kinds == selected[:, None])
        without = self.own.step(own_hand, shortlist)  # writes the shared wrist and shortlist
        self.scenes.partner_wrist[:, 0] = partner_wrist
        for _ in range(self.substeps):
            self.layer.step()
        with_layer = read_decisions(
            self.layer.get("own", "activation")[0], self.blocks, self.shortlist
        )
        return with_layer, without

    def peaks(self) -> dict[str, np.ndarray]:
        """(T,) the highest activation at a shortlisted block of the own field with the layer
        and of the integrator without it (NaN where the shortlist is empty): a field decides
        once this crosses 0."""
        shortlist = self.shortlist
        out = {}
        for name, field in (
            ("with_layer", self.layer.get("own", "activation")[0]),
            ("without", self.own.activation),
        ):
            at_blocks = np.where(shortlist, activation_at(field, self.blocks), -np.inf)
            top = at_blocks.max(axis=1)
            out[name] = np.where(np.isfinite(top), top, np.nan)
        return out

    def fields(self) -> dict[str, np.ndarray]:
        """The current activations (T, *shape): the own policy alone, and the layer's own and
        partner field. For figures."""
        return {
            "own_policy": self.own.activation,
            "own_layer": self.layer.get("own", "activation")[0],
            "partner_layer": self.layer.get("partner", "activation")[0],
        }
