"""Reading decisions off a field (Section 4.5): activation at locations, the one candidate
above threshold.

Section 4.8 reads a decision as the peak on the approached block: a candidate is chosen
when its location carries supra-threshold activation and no other does. A field with
global inhibition selects, so it holds one such peak or none; a field with several
candidates above threshold has not decided (SEVERAL), which is neither a choice nor "no
decision".
"""

from __future__ import annotations

import numpy as np

NO_DECISION = -1
SEVERAL = -2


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


def candidates_above(
    values: np.ndarray, threshold: float = 0.0, valid: np.ndarray | None = None
) -> np.ndarray:
    """How many candidates (last axis) are above threshold; ``valid`` masks some out."""
    above = np.asarray(values) > threshold
    if valid is not None:
        above &= valid
    return above.sum(axis=-1)


def selected_candidate(
    values: np.ndarray, threshold: float = 0.0, valid: np.ndarray | None = None
) -> np.ndarray:
    """Index of the one candidate above threshold, along the last axis; ``NO_DECISION``
    where none is above it and ``SEVERAL`` where more than one is. ``valid`` masks
    candidates out (False)."""
    values = np.asarray(values)
    above = values > threshold
    if valid is not None:
        above &= valid
    count = above.sum(axis=-1)
    index = np.argmax(above, axis=-1)
    return np.where(count == 1, index, np.where(count == 0, NO_DECISION, SEVERAL))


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
