"""The architectures of the COSIVINA reference traces (tests/data/cosivina_oracle/README.md)."""

import numpy as np

from dnf_core import (
    Architecture,
    Connection,
    GaussStimulus,
    MemoryTrace,
    MixtureKernel,
    NeuralField,
    gauss_kernel,
)

VARIANTS = {"circ": (True, -0.9), "noncirc_gi005": (False, -0.05)}


def links(*pairs):
    return [Connection(source=a, target=b) for a, b in pairs]


def field_2d(variant: str, **overrides) -> Architecture:
    circular, c_gi = VARIANTS[variant]
    shape = (40, 60)
    params = dict(tau=20, h=-5, beta=4, c_e=17, s_e=3, c_i=15, s_i=6, c_gi=c_gi) | overrides
    return Architecture(
        elements=[
            # oracle positions are 1-based: (20, 15) and (20, 45); the third moves along row 20
            GaussStimulus(
                name="fixed",
                shape=shape,
                positions=np.array([[19, 14], [19, 44]]),
                sigma=3,
                amplitude=6,
                circular=circular,
            ),
            GaussStimulus(
                name="moving",
                shape=shape,
                positions=lambda k: np.array([[19, min(9 + k, 40) - 1]]),
                sigma=3,
                amplitude=6,
                circular=circular,
            ),
            NeuralField(
                name="u", shape=shape, tau=params["tau"], h=params["h"], beta=params["beta"]
            ),
            MixtureKernel(
                name="lateral",
                shape=shape,
                c_e=params["c_e"],
                s_e=params["s_e"],
                c_i=params["c_i"],
                s_i=params["s_i"],
                c_gi=params["c_gi"],
                circular=circular,
            ),
        ],
        connections=links(("fixed", "u"), ("moving", "u"), ("u", "lateral"), ("lateral", "u")),
    )


def field_1d_memory() -> Architecture:
    shape = (100,)
    return Architecture(
        elements=[
            GaussStimulus(
                name="A",
                shape=shape,
                positions=np.array([[29]]),
                sigma=5,
                amplitude=lambda k: 8.0 if 1 <= k <= 100 else 0.0,
            ),
            GaussStimulus(
                name="B",
                shape=shape,
                positions=np.array([[69]]),
                sigma=5,
                amplitude=lambda k: 8.0 if 301 <= k <= 400 else 0.0,
            ),
            NeuralField(name="u", shape=shape, tau=20, h=-5, beta=4),
            MixtureKernel(name="lateral", shape=shape, c_e=15, s_e=5, c_i=0, s_i=12.5, c_gi=-0.5),
            MemoryTrace(name="memory", shape=shape, tau_build=100, tau_decay=1000, threshold=0.5),
            gauss_kernel(name="memory_to_u", shape=shape, sigma=5, amplitude=2),
        ],
        connections=links(
            ("A", "u"),
            ("B", "u"),
            ("u", "lateral"),
            ("lateral", "u"),
            ("u", "memory"),
            ("memory", "memory_to_u"),
            ("memory_to_u", "u"),
        ),
    )
