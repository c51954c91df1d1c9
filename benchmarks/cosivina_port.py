"""A plain port of COSIVINA's 2D field update, one field at a time, for comparison.

Two 1D convolution passes per Gaussian per step (x then y), circular borders through
COSIVINA's extended index, exactly as LateralInteractions2D.step does with conv2.
"""

from __future__ import annotations

import numpy as np
from scipy.signal import convolve2d

from dnf_core.kernels import gauss_taps, kernel_range


def _extended(size: int, left: int, right: int) -> np.ndarray:
    return np.r_[np.arange(size - right, size), np.arange(size), np.arange(left)]


class PortedField:
    """u, its lateral interactions and a fixed stimulus, stepped like COSIVINA."""

    def __init__(self, shape, tau, h, beta, c_e, s_e, c_i, s_i, c_gi, stimulus):
        self.tau, self.h, self.beta, self.c_gi = tau, h, beta, c_gi
        self.stimulus = stimulus
        ny, nx = shape
        self.passes = []
        for amp, sigma in ((c_e, s_e), (-c_i, s_i)):
            lx, rx = (int(v[0]) for v in kernel_range(np.array([sigma]), 5, nx, True))
            ly, ry = (int(v[0]) for v in kernel_range(np.array([sigma]), 5, ny, True))
            self.passes.append(
                (
                    amp * gauss_taps(sigma, lx, rx, True),
                    _extended(nx, lx, rx),
                    gauss_taps(sigma, ly, ry, True),
                    _extended(ny, ly, ry),
                )
            )
        self.u = np.full(shape, float(h))
        self.f = 1 / (1 + np.exp(-beta * self.u))
        self.lateral = np.zeros(shape)

    def step(self) -> None:
        self.u += 1 / self.tau * (-self.u + self.h + self.stimulus + self.lateral)
        self.f = 1 / (1 + np.exp(-self.beta * self.u))
        out = self.c_gi * self.f.sum()
        for kx, ix, ky, iy in self.passes:
            along_x = convolve2d(self.f[:, ix], kx[None, :], mode="valid")
            out = out + convolve2d(along_x[iy, :], ky[:, None], mode="valid")
        self.lateral = out
