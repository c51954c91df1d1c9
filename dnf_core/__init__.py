"""Dynamic neural fields in numpy, batched for GA populations (Chapter 4).

An architecture is data (COSIVINA's design): elements (fields, stimuli, kernels, memory
traces) and connections between them; a ``Simulation`` advances P parameter sets x T trials
in one call. No file I/O, no config: arrays and parameters in, arrays out.
"""

from dnf_core.architecture import Architecture, Connection
from dnf_core.elements import (
    GaussStimulus,
    MemoryTrace,
    MixtureKernel,
    NeuralField,
    gauss_kernel,
)
from dnf_core.kernels import axis_operator, gauss_profile, gauss_taps, kernel_range
from dnf_core.parallel import ShardedSimulation, split_sets
from dnf_core.readout import NO_DECISION, SEVERAL, activation_at, best_candidate, selected_candidate
from dnf_core.simulation import Simulation

__all__ = [
    "NO_DECISION",
    "SEVERAL",
    "Architecture",
    "Connection",
    "GaussStimulus",
    "MemoryTrace",
    "MixtureKernel",
    "NeuralField",
    "ShardedSimulation",
    "Simulation",
    "activation_at",
    "axis_operator",
    "best_candidate",
    "selected_candidate",
    "gauss_kernel",
    "gauss_profile",
    "gauss_taps",
    "kernel_range",
    "split_sets",
]
