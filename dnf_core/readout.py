"""Reading decisions off a field (Section 4.5): activation at locations, best candidate."""

from __future__ import annotations

import numpy as np

NO_DECISION = -1


def activation_at(field: np.ndarray, locations: np.ndarray) -> np.ndarray:
    """Activation of field (..., *shape) at integer cell locations (..., K, ndim) -> (..., K).

    Locations are 0-based cells; fractional ones are rounded to the nearest cell and
    clipped to the field.
    """
    ndim = locations.shape[-1]
    shape = field.shape[-ndim:]
    cells = np.clip(np.rint(locations).astype(int), 0, np.array(shape) - 1)
    batch = field.shape[: field.ndim - ndim]
    # index the cells directly (a field array's memory need not be in (..., *shape) order)
    lead = np.broadcast_shapes(batch, cells.shape[:-2])
    field = np.broadcast_to(field, (*lead, *shape))
    grids = np.meshgrid(*(np.arange(n) for n in lead), indexing="ij", sparse=True)
    cells = np.broadcast_to(cells, (*lead, *cells.shape[-2:]))
    return field[(*(g[..., None] for g in grids), *np.moveaxis(cells, -1, 0))]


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
