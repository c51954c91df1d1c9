"""Reading decisions off a field (Section 4.5): activation at locations, best candidate."""

from __future__ import annotations

import numpy as np

NO_DECISION = -1


def activation_at(field: np.ndarray, locations: np.ndarray) -> np.ndarray:
    """Activation of field (..., *shape) at integer cell locations (..., K, ndim) -> (..., K).

    Locations are 0-based cells; fractional ones are rounded to the nearest cell and
    clipped to the field.
    """
    shape = field.shape[-locations.shape[-1] :]
    cells = np.clip(np.rint(locations).astype(int), 0, np.array(shape) - 1)
    batch = field.shape[: field.ndim - len(shape)]
    flat = field.reshape(*batch, -1)
    index = np.ravel_multi_index(tuple(np.moveaxis(cells, -1, 0)), shape)
    index = np.broadcast_to(index, (*batch, index.shape[-1]))
    return np.take_along_axis(flat, index, axis=-1)


def best_candidate(
    values: np.ndarray, threshold: float = 0.0, valid: np.ndarray | None = None
) -> np.ndarray:
    """Index of the candidate with the highest value above threshold, along the last axis;
    ``NO_DECISION`` (-1) where none is above it. ``valid`` masks candidates out (False)."""
    values = np.asarray(values, dtype=float)
    if valid is not None:
        values = np.where(valid, values, -np.inf)
    best = np.argmax(values, axis=-1)
    top = np.take_along_axis(values, best[..., None], axis=-1)[..., 0]
    return np.where(top > threshold, best, NO_DECISION)
