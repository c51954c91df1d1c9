"""The Colour policy (Section 4.5.2): a 1D field over colours with a memory trace (Eq 4.3)
of the demonstrated colour order.

Demonstration: each colour of the order is shown to the field in turn; where the field
forms a peak the trace builds up, and it decays while later colours are shown, so the
trace ends lower the earlier a colour came (a recency gradient, the natural outcome of
Eq 4.3's decay term).

Execution: the field gets an input at every colour still on the table and, through an
inhibitory kernel, the trace: the colour demonstrated earliest among those left is the
least inhibited and wins the selection. Its peak holds while any block of that colour is
on the table and dies when the last one goes, so the order only advances then: the
thesis's "if condition", here a property of the dynamics. The output is the selected
colour per trial and sample, which the policy integrator turns into its shortlist.

Parameters are fixed, not fitted (the thesis took them from its reference [100]); the
values below are this project's, chosen so the field selects reliably.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dnf_core.architecture import Architecture
from dnf_core.elements import GaussStimulus, MemoryTrace, MixtureKernel, NeuralField
from dnf_core.policies import SampleClock
from dnf_core.readout import NO_DECISION, activation_at, best_candidate
from dnf_core.simulation import Simulation


@dataclass(frozen=True)
class ColourFieldSettings:
    """The colour field: size, colour sites, dynamics, demonstration and trace rates."""

    cells: int = 40
    tau: float = 2.0
    h: float = -2.0
    beta: float = 4.0
    c_e: float = 4.0  # input-driven peaks: a colour shown earlier does not block the next
    s_e: float = 2.0
    c_gi: float = -1.0
    input_sigma: float = 2.0
    input_amplitude: float = 5.0
    demo_steps: int = 50  # steps each colour is shown for
    build: float = 0.1  # Eq 4.3 lambda_build
    decay: float = 0.01  # Eq 4.3 lambda_decay
    order_inhibition: float = 2.0  # weight of the trace on the execution field
    settle_steps: int = 6  # field steps per sample during execution

    def sites(self, n_colours: int) -> np.ndarray:
        """(C, 1) cell of each colour, evenly spaced."""
        return ((np.arange(n_colours) + 0.5) * self.cells / n_colours)[:, None]


def _field(s: ColourFieldSettings) -> list:
    return [
        NeuralField(name="u", shape=(s.cells,), tau=s.tau, h=s.h, beta=s.beta),
        MixtureKernel(
            name="lateral", shape=(s.cells,), c_e=s.c_e, s_e=s.s_e, c_gi=s.c_gi, circular=False
        ),
    ]


def _colour_input(name: str, n_colours: int, amplitude, s: ColourFieldSettings) -> GaussStimulus:
    """A bump at each colour site, amplitudes (T, C) from a function of the step."""
    return GaussStimulus(
        name=name,
        shape=(s.cells,),
        positions=s.sites(n_colours),
        sigma=s.input_sigma,
        amplitude=amplitude,
        circular=False,
    )


def demonstrate(
    order: list[int], n_colours: int, s: ColourFieldSettings = ColourFieldSettings()
) -> np.ndarray:
    """The memory trace (cells,) after showing the colours of `order` one at a time."""
    shown = np.zeros(n_colours)

    def amplitude(step: int) -> np.ndarray:
        shown[:] = 0.0
        k = (step - 1) // s.demo_steps
        if k < len(order):
            shown[order[k]] = s.input_amplitude
        return shown

    elements = [
        _colour_input("shown", n_colours, amplitude, s),
        *_field(s),
        MemoryTrace(
            name="memory", shape=(s.cells,), tau_build=s.build, tau_decay=s.decay, rule="smooth"
        ),
    ]
    links = [("shown", "u"), ("u", "lateral"), ("lateral", "u"), ("u", "memory")]
    sim = Simulation(Architecture.from_links(elements, links))
    sim.run(s.demo_steps * len(order))
    return sim.get("memory")[0, 0].copy()


def _execution(
    trace: np.ndarray, n_colours: int, amplitude, n_trials: int, s: ColourFieldSettings
) -> Simulation:
    """The execution field: an input at every colour still on the table (amplitude(step),
    (T, C)), and the demonstrated trace inhibiting later colours."""
    elements = [
        _colour_input("present", n_colours, amplitude, s),
        *_field(s),
        # the demonstrated trace, held fixed: no build-up or decay while executing
        MemoryTrace(name="memory", shape=(s.cells,), tau_build=0.0, tau_decay=0.0, rule="smooth"),
        MixtureKernel(
            name="order",
            shape=(s.cells,),
            c_e=0.0,
            s_e=1.0,
            c_i=s.order_inhibition,
            s_i=0.5,
            circular=False,
        ),
    ]
    links = [
        ("present", "u"),
        ("u", "lateral"),
        ("lateral", "u"),
        ("u", "memory"),
        ("memory", "order"),
        ("order", "u"),
    ]
    sim = Simulation(Architecture.from_links(elements, links), n_trials=n_trials)
    sim.states["memory"]["output"][:] = trace
    return sim


def _selected(sim: Simulation, present: np.ndarray, s: ColourFieldSettings) -> np.ndarray:
    n_trials, n_colours = present.shape
    sites = np.broadcast_to(s.sites(n_colours), (n_trials, n_colours, 1))
    values = activation_at(sim.get("u", "activation")[0], sites)
    return best_candidate(values, 0.0, valid=present)


def select_colours(
    trace: np.ndarray, present: np.ndarray, s: ColourFieldSettings = ColourFieldSettings()
) -> np.ndarray:
    """The colour the field selects per trial and sample, (T, S), from present (T, S, C)
    (which colours still have a block on the table); NO_DECISION where none is selected."""
    n_trials, n_samples, n_colours = present.shape
    clock = SampleClock()
    sim = _execution(
        trace, n_colours, lambda _step: s.input_amplitude * present[:, clock.sample], n_trials, s
    )
    selected = np.full((n_trials, n_samples), NO_DECISION)
    for sample in range(n_samples):
        clock.sample = sample
        for _ in range(s.settle_steps):
            sim.step()
        selected[:, sample] = _selected(sim, present[:, sample], s)
    return selected


class OnlineColour:
    """The Colour policy over T scenes, stepped online: each `step(present)` takes which
    colours have a block on the table, (T, C), and returns the selected colour (T,)
    (NO_DECISION where none), as `select_colours` would for that sample."""

    def __init__(
        self, trace: np.ndarray, n_trials: int, n_colours: int, s: ColourFieldSettings | None = None
    ) -> None:
        self.s = s or ColourFieldSettings()
        self.present = np.zeros((n_trials, n_colours), dtype=bool)
        self.sim = _execution(
            trace, n_colours, lambda _step: self.s.input_amplitude * self.present, n_trials, self.s
        )

    def step(self, present: np.ndarray) -> np.ndarray:
        self.present[:] = present
        for _ in range(self.s.settle_steps):
            self.sim.step()
        return _selected(self.sim, self.present, self.s)
