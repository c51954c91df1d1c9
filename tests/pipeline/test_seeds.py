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
    # and none is the run seed's plain stream
    assert not np.array_equal(draw(5, "power"), np.random.default_rng(5).integers(1 << 30, size=4))


def test_fit_seeds_are_spawned_per_fit_and_replicate():
    seeds = {fit_seed(1, fit, r) for fit in ("distance", "colour_distance") for r in (1, 2)}
    assert len(seeds) == 4


def test_each_named_stream_has_one_consumer():
    """A stream's name is written at one call site under pipeline/, so two steps cannot
    share draws by reusing a name (keys then tell one consumer's streams apart)."""
    import ast
    from collections import Counter

    from tests.conftest import ROOT

    derive = {"stream", "sequence", "integer", "fit_seed"}
    names: Counter = Counter()
    for path in (ROOT / "pipeline").rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if not isinstance(node, ast.Call) or len(node.args) < 2:
                continue
            func = node.func
            called = func.attr if isinstance(func, ast.Attribute) else getattr(func, "id", "")
            name = node.args[1]
            if called in derive and isinstance(name, ast.Constant) and isinstance(name.value, str):
                names[name.value] += 1
    assert {"motion_cohort", "train_test_split", "negotiation_trials", "hrc_cohort"} <= set(names)
    assert [n for n, count in names.items() if count > 1] == []
