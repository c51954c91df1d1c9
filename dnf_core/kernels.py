"""Gaussian interaction kernels as batched dense operators, following COSIVINA.

Conventions (COSIVINA's, each selectable where COSIVINA makes it a parameter):
- range: a kernel is cut off at ``ceil(cutoff * sigma)`` cells each side, clipped to the
  field: with circular borders to ``floor((N-1)/2)`` on the left and ``ceil((N-1)/2)`` on the
  right, with zero-padded borders to ``N-1`` (``computeKernelRange``).
- normalised: each 1D Gaussian is divided by the sum of its truncated taps, so an amplitude
  is the kernel's integral; not normalised: each 1D Gaussian has peak 1 (``gaussNorm`` /
  ``gauss``).
- borders: circular (wrap-around, COSIVINA's extended index) or zero-padded ('same').
- separable: a 2D kernel is a product of 1D Gaussians applied as two passes, here as small
  dense matrices ``out = M_y @ f @ M_x.T`` (one matrix per parameter set and axis).

``axis_operator`` returns ``M`` with ``(M @ v)[n] = sum_d g(d) v[n - d]`` for offsets ``d``
in ``[-left, right]`` (wrapped when circular), which is COSIVINA's convolution exactly.
"""

from __future__ import annotations

import numpy as np


def kernel_range(
    sigma: np.ndarray, cutoff: float, size: int, circular: bool
) -> tuple[np.ndarray, np.ndarray]:
    """Left and right kernel extent in cells for each sigma (COSIVINA computeKernelRange)."""
    reach = np.ceil(np.asarray(sigma, dtype=float) * cutoff).astype(int)
    if circular:
        return np.minimum(reach, (size - 1) // 2), np.minimum(reach, size // 2)
    reach = np.minimum(reach, size - 1)
    return reach, reach


def gauss_taps(sigma: float, left: int, right: int, normalized: bool) -> np.ndarray:
    """Taps for offsets -left..right: exp(-d^2 / 2 sigma^2), divided by their sum if
    normalized (sigma = 0 gives a unit impulse at d = 0)."""
    offsets = np.arange(-left, right + 1)
    if sigma == 0:
        taps = (offsets == 0).astype(float)
    else:
        taps = np.exp(-0.5 * offsets**2 / sigma**2)
    if normalized and taps.any():
        taps = taps / taps.sum()
    return taps


def axis_operator(
    sigma: np.ndarray,
    size: int,
    *,
    cutoff: float = 5.0,
    circular: bool = True,
    normalized: bool = True,
    reach_sigma: np.ndarray | None = None,
) -> np.ndarray:
    """Dense convolution matrices, shape (P, size, size), one per sigma in ``sigma`` (P,).

    ``reach_sigma`` sets the cut-off from another sigma (COSIVINA's LateralInteractions1D
    cuts both of its Gaussians at the range of the wider active one); default: sigma itself.
    """
    sigma = np.atleast_1d(np.asarray(sigma, dtype=float))
    reach = sigma if reach_sigma is None else np.atleast_1d(np.asarray(reach_sigma, dtype=float))
    left, right = kernel_range(np.broadcast_to(reach, sigma.shape), cutoff, size, circular)
    n = np.arange(size)
    diff = n[:, None] - n[None, :]  # (size, size): n - j
    lo, hi = left[:, None, None], right[:, None, None]
    if circular:
        offset = (
            np.mod(diff[None] + lo, size) - lo
        )  # the one d in [-left, right] with n-d = j mod N
    else:
        offset = np.broadcast_to(diff, (sigma.size, size, size))
    inside = (offset >= -lo) & (offset <= hi)
    s = sigma[:, None, None]
    with np.errstate(divide="ignore", invalid="ignore"):
        values = np.where(
            s > 0, np.exp(-0.5 * offset**2 / np.where(s > 0, s, 1.0) ** 2), offset == 0
        )
    matrix = np.where(inside, values, 0.0)
    if normalized:
        # sum of the truncated taps (independent of borders): offsets -left..right
        width = int(np.max(left + right + 1))
        d = np.arange(width)[None, :] - left[:, None]
        valid = d <= right[:, None]
        with np.errstate(divide="ignore", invalid="ignore"):
            taps = np.where(
                sigma[:, None] > 0,
                np.exp(-0.5 * d**2 / np.where(sigma[:, None] > 0, sigma[:, None], 1.0) ** 2),
                d == 0,
            )
        total = np.where(valid, taps, 0.0).sum(axis=1)
        matrix = matrix / np.where(total > 0, total, 1.0)[:, None, None]
    return matrix


def gauss_profile(
    positions: np.ndarray, sigma: np.ndarray, size: int, *, circular: bool = True
) -> np.ndarray:
    """exp(-d^2 / 2 sigma^2) over cells 0..size-1 for each position (COSIVINA circularGauss,
    'min' mode: d is the shorter way round when circular). Shape (*positions.shape, size)."""
    positions = np.asarray(positions, dtype=float)[..., None]
    sigma = np.asarray(sigma, dtype=float)[..., None]
    cells = np.arange(size)
    if circular:
        d = np.abs(cells - np.mod(positions, size))
        d = np.minimum(d, size - d)
    else:
        d = np.abs(cells - positions)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(
            sigma > 0, np.exp(-0.5 * d**2 / np.where(sigma > 0, sigma, 1.0) ** 2), d == 0
        )
