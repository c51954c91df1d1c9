"""What the black-box models of Section 4.10 see: per sample, the scene as numbers.

The thesis "hot-coded" the scene for its MLP and LSTM: ones for the objects present, zeros for
those absent, at each sample. Here each sample is a row of: which blocks are on the table
(one 0/1 per block), where each block is and where the wrist is (field cells scaled to
[0, 1] by the grid), and in dyads where the partner's wrist is. The rows are built from the
same `Scenes` the DNF replays, so the samples, labels and split are the DNF's.
"""

from __future__ import annotations

import numpy as np

from dnf_core.policies import Scenes


def sample_features(scenes: Scenes) -> np.ndarray:
    """(T, S, F) features of every sample: presence (K), block positions (2K), wrist (2),
    and the partner's wrist (2) when the scenes have a partner."""
    scale = np.asarray(scenes.shape, dtype=float)
    n_trials, n_samples = scenes.valid.shape
    blocks = (scenes.blocks / scale).reshape(n_trials, 1, -1)
    parts = [
        scenes.present.astype(float),
        np.broadcast_to(blocks, (n_trials, n_samples, blocks.shape[-1])),
        scenes.wrist / scale,
    ]
    if scenes.partner_wrist is not None:
        parts.append(scenes.partner_wrist / scale)
    return np.concatenate(parts, axis=-1)


def sample_rows(scenes: Scenes, trials: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(trial, sample) indices of the valid samples of some trials, trial by trial."""
    chosen = np.zeros(scenes.n_trials, dtype=bool)
    chosen[trials] = True
    t, s = np.nonzero(scenes.valid & chosen[:, None])
    return t, s


def windows(features: np.ndarray, t: np.ndarray, s: np.ndarray, width: int) -> np.ndarray:
    """(N, width + 1, F) sliding windows x_{s-width} .. x_s of sample s of trial t (Section
    4.10's LSTM input): past and present only, never a later sample. Before a trial's first
    sample the window repeats that first sample."""
    steps = s[:, None] + np.arange(-width, 1)[None, :]
    return features[t[:, None], np.clip(steps, 0, None)]


def predictions_grid(
    scenes: Scenes, t: np.ndarray, s: np.ndarray, labels: np.ndarray
) -> np.ndarray:
    """(T, S) predictions, from one per (trial, sample) row; 0 (no block) elsewhere."""
    grid = np.zeros(scenes.valid.shape, dtype=np.int64)
    grid[t, s] = labels
    return grid
