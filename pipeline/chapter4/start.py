"""Pinned starting parameters for the quick profile, with their provenance.

The default run is short, so its fits start from the parameters of a thesis-profile run of
the default config (allowed only with provenance: the commit, config, seed and command that
made them, and the training error they were recorded with, which a fit started from them
replays: `pipeline.chapter4.run`). `pinned` turns the replicate-1 fit results of such a run
into the file `config.chapter4.start` names.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

from pipeline.chapter4.result import FitResult


def pinned(fits: Iterable[FitResult], provenance: Mapping[str, str]) -> dict:
    """The start file's content: the provenance, then per fit id its parameters, the
    training error they were recorded with, and a note."""
    out: dict = {"provenance": dict(provenance), "fits": {}}
    for fit in sorted(fits, key=lambda f: f.model):
        test = fit.accuracy.get("model", fit.accuracy.get("with", {})).get("test", {})
        out["fits"][fit.model] = {
            "note": (
                f"{fit.profile}-profile fit, replicate {fit.replicate}, {fit.generations} "
                f"generations, test accuracy {test.get('mean', float('nan')):.2f}%"
            ),
            "train_error": fit.train_error,
            "parameters": dict(fit.parameters),
        }
    return out
