"""Random streams: every seeded step draws from a stream named for it, spawned from the
run's seed (numpy's SeedSequence), so that no two steps share a stream by accident and a
new step changes no other step's draws."""

from __future__ import annotations

import zlib

import numpy as np


def sequence(seed: int, name: str, *keys: int) -> np.random.SeedSequence:
    """The seed sequence of the stream `name` (and integer sub-keys, e.g. a replicate)."""
    return np.random.SeedSequence(seed, spawn_key=(zlib.crc32(name.encode()), *keys))


def stream(seed: int, name: str, *keys: int) -> np.random.Generator:
    """The generator of the stream `name` (and integer sub-keys)."""
    return np.random.default_rng(sequence(seed, name, *keys))


def integer(seed: int, name: str, *keys: int) -> int:
    """A 32-bit integer seed of the stream `name`, for a library that takes an int
    (PyMC, a fit's optimiser)."""
    return int(sequence(seed, name, *keys).generate_state(1)[0])
