"""Named random streams: reproducible, and distinct per name and key."""

import numpy as np

from pipeline.chapter4.optimise import fit_seed
from pipeline.seeds import stream


def test_a_stream_is_reproducible_and_distinct_per_name_and_key():
    def draw(*args):
        return stream(*args).integers(1 << 30, size=4)

    np.testing.assert_array_equal(draw(5, "power"), draw(5, "power"))
    assert not np.array_equal(draw(5, "power"), draw(5, "sessions"))
    assert not np.array_equal(draw(5, "power", 0), draw(5, "power", 1))
    assert not np.array_equal(draw(5, "power"), draw(6, "power"))
    # and none is the run seed's plain stream, which older steps draw from
    assert not np.array_equal(draw(5, "power"), np.random.default_rng(5).integers(1 << 30, size=4))


def test_fit_seeds_are_spawned_per_fit_and_replicate():
    seeds = {fit_seed(1, fit, r) for fit in ("distance", "colour_distance") for r in (1, 2)}
    assert len(seeds) == 4
