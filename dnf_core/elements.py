"""The elements of a DNF architecture (COSIVINA's idea): fields, stimuli, kernels, memory.

Every element is a keyword-only dataclass holding its parameters; ``init`` returns its
state arrays and ``step`` updates them from its inputs. Parameters are scalars or arrays
with a leading parameter-set axis ``P`` (a GA population); states have shape
``(P, T, *field_shape)`` where ``T`` indexes independent trials.

Step rule (COSIVINA's Simulator): elements step in the order they are listed, each once
per step, reading the current outputs of their inputs. Listing stimuli, then a field,
then its kernel gives ``u(k) = u(k-1) + dt/tau (-u + h + S(k) + L(k-1))`` with ``L(0) = 0``.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Literal

import numpy as np

from dnf_core.kernels import axis_operator, gauss_profile

Param = float | np.ndarray
CHUNK = 4  # parameter sets per kernel product (cache-sized operands: measured in benchmarks/)
Schedule = np.ndarray | Callable[[int], np.ndarray]


def per_set(value: Param, n_sets: int, dtype) -> np.ndarray:
    """A parameter as a (P,) array (a scalar applies to every parameter set)."""
    arr = np.asarray(value, dtype=dtype)
    if arr.ndim == 0:
        return np.full(n_sets, arr, dtype=dtype)
    if arr.shape != (n_sets,):
        raise ValueError(f"parameter has shape {arr.shape}; expected () or ({n_sets},)")
    return arr


def field_array(batch: tuple[int, int], shape: tuple[int, ...], dtype) -> np.ndarray:
    """An empty (P, T, *shape) array. A 2D field's rows lie outside its trials in memory
    ((P, Y, T, X), seen through a transposed view), so that both passes of a separable
    kernel are single matrix products over all trials (`MixtureKernel.apply`)."""
    if len(shape) != 2:
        return np.empty((*batch, *shape), dtype=dtype)
    n_sets, n_trials = batch
    return np.empty((n_sets, shape[0], n_trials, shape[1]), dtype=dtype).transpose(0, 2, 1, 3)


def _rows_outside(a: np.ndarray) -> np.ndarray:
    """The (P, Y, T, X) array behind a (P, T, Y, X) field array (a copy if it is not one)."""
    return np.ascontiguousarray(a.transpose(0, 2, 1, 3))


def _sigmoid_tanh(u: np.ndarray, half_beta: np.ndarray, out: np.ndarray) -> np.ndarray:
    """1/(1+exp(-beta u)) as (1 + tanh(beta u / 2)) / 2, in place."""
    np.multiply(u, half_beta, out=out)
    np.tanh(out, out=out)
    out *= 0.5
    out += 0.5
    return out


def _sigmoid_exp(u: np.ndarray, half_beta: np.ndarray, out: np.ndarray) -> np.ndarray:
    """1/(1+exp(-beta u)), in place (exp overflowing to inf gives the right 0)."""
    np.multiply(u, -2 * half_beta, out=out)
    with np.errstate(over="ignore"):
        np.exp(out, out=out)
    out += 1
    np.reciprocal(out, out=out)
    return out


def _fast_tanh() -> bool:
    """Whether numpy's float tanh is vectorised on this CPU (AVX-512 builds: then the tanh form
    is the faster one, 0.81 against 1.03 ns a value; on AVX2 numpy's tanh costs 4.6 ns and the
    exp form wins, 1.2 ns: benchmarks/bench_field_steps.py measures both). Decided by the CPU,
    not by a timing, so that a machine always runs the same arithmetic."""
    try:
        from numpy._core._multiarray_umath import __cpu_features__ as features
    except ImportError:  # pragma: no cover - numpy < 2
        from numpy.core._multiarray_umath import __cpu_features__ as features
    return bool(features.get("AVX512_SKX"))


# The two forms agree to float32 rounding (tests/dnf_core/test_behaviour.py).
_sigmoid = _sigmoid_tanh if _fast_tanh() else _sigmoid_exp


def _expand(values: np.ndarray, ndim: int) -> np.ndarray:
    """(P,) -> (P, 1, 1[, 1]) to broadcast against (P, T, *shape)."""
    return values.reshape(values.shape + (1,) * (ndim + 1))


@dataclass(kw_only=True)
class NeuralField:
    """Amari field: tau du/dt = -u + h + sum(inputs); output f(u) = 1/(1+exp(-beta u)).

    Euler step with COSIVINA's order: u starts at h, the update uses the inputs' current
    outputs, the sigmoid threshold is 0.
    """

    name: str
    shape: tuple[int, ...]
    tau: Param
    h: Param
    beta: Param

    def init(self, n_sets: int, n_trials: int, dtype) -> dict[str, np.ndarray]:
        tau, h, beta = (
            _expand(per_set(v, n_sets, dtype), len(self.shape))
            for v in (self.tau, self.h, self.beta)
        )
        batch = (n_sets, n_trials)
        u = field_array(batch, self.shape, dtype)
        u[...] = h
        output = field_array(batch, self.shape, dtype)
        _sigmoid(u, beta / 2, out=output)
        return {
            "activation": u,
            "output": output,
            "_tau": tau,
            "_h": h,
            "_half_beta": beta / 2,
            "_rate": np.empty_like(tau),
            "_buffer": field_array(batch, self.shape, dtype),
        }

    def step(self, state: dict, inputs: list[np.ndarray], time: int, dt: float) -> None:
        """In place (arrays are reused: copy an output to keep it)."""
        u, total = state["activation"], state["_buffer"]
        np.subtract(state["_h"], u, out=total)
        for value in inputs:
            total += value
        np.divide(dt, state["_tau"], out=state["_rate"])
        total *= state["_rate"]
        u += total
        _sigmoid(u, state["_half_beta"], out=state["output"])


@dataclass(kw_only=True)
class GaussStimulus:
    """Sum of Gaussian bumps, peak = amplitude (or integral = amplitude if normalized).

    ``positions``: (..., K, ndim) 0-based cell coordinates (COSIVINA's 1-based position p
    is p - 1 here), broadcastable to (P, T, K, ndim); or a function of the step number
    returning such an array, to move the bumps every step. ``amplitude``: broadcastable to
    (P, T, K), or a function of the step number. ``sigma``: (ndim,) or broadcastable to
    (P, T, K, ndim). Circular bumps use the shorter way round (COSIVINA circularGauss).
    """

    name: str
    shape: tuple[int, ...]
    positions: Schedule
    sigma: Param
    amplitude: Schedule
    circular: bool = True
    normalized: bool = False

    def init(self, n_sets: int, n_trials: int, dtype) -> dict[str, np.ndarray]:
        batch = (n_sets, n_trials)
        pos, sigma, amp = self._inputs(0, batch)
        profiles = self._profiles(pos, sigma, dtype)
        # Drawn only over the batch axes the inputs vary along (stimuli shared by every
        # parameter set are drawn once) and broadcast as a read-only view of that drawing.
        base = field_array(amp.shape[:2], self.shape, dtype)
        self._draw(profiles, amp, base)
        state = {
            "output": np.broadcast_to(base, (*batch, *self.shape)),
            "_base": base,
            "_amplitude": amp.copy(),
        }
        if callable(self.positions):
            state["_positions"] = pos.copy()  # moving bumps: drawn again when they move
        else:
            state["_profiles"] = profiles  # fixed bumps: drawn again only where amplitudes change
        return state

    def _value(self, schedule: Schedule, time: int) -> np.ndarray:
        return np.asarray(schedule(time) if callable(schedule) else schedule, dtype=float)

    def _inputs(self, time: int, batch: tuple[int, int]):
        """Positions (Pl, Tl, K, ndim), sigma and amplitudes (Pl, Tl, K) at a step, over the
        batch axes they vary along (Pl is 1 or P, Tl 1 or T)."""
        pos = self._value(self.positions, time)
        ndim = len(self.shape)
        if pos.shape[-1] != ndim:
            raise ValueError(
                f"{self.name}: positions end in {pos.shape[-1]} coordinates; field has {ndim}"
            )
        if ndim not in (1, 2):
            raise ValueError("stimuli of 1 or 2 dimensions are supported")
        amp = self._value(self.amplitude, time)
        sigma = np.asarray(self.sigma, dtype=float)
        lead = np.broadcast_shapes(pos.shape[:-1], sigma.shape[:-1], amp.shape)
        lead = (1,) * (3 - len(lead)) + lead
        if lead[0] not in (1, batch[0]) or lead[1] not in (1, batch[1]):
            raise ValueError(
                f"{self.name}: inputs vary over batch axes {lead[:2]}; expected {batch} or 1"
            )
        pos = np.broadcast_to(pos, (*lead, ndim))
        return pos, np.broadcast_to(sigma, pos.shape), np.broadcast_to(amp, lead)

    def _profiles(self, pos: np.ndarray, sigma: np.ndarray, dtype) -> list[np.ndarray]:
        """Each bump's 1D Gaussian along each axis, (Pl, Tl, K, n)."""
        profiles = [
            gauss_profile(pos[..., a], sigma[..., a], n, circular=self.circular)
            for a, n in enumerate(self.shape)
        ]
        if self.normalized:
            profiles = [
                p / np.where(p.sum(-1, keepdims=True) > 0, p.sum(-1, keepdims=True), 1)
                for p in profiles
            ]
        # the first axis is weighted by the amplitudes before it is cast to the state's dtype
        return [profiles[0], *(p.astype(dtype) for p in profiles[1:])]

    @staticmethod
    def _draw(profiles: list[np.ndarray], amp: np.ndarray, out: np.ndarray) -> None:
        """The sum of the bumps into out (Pl, Tl, *shape), in place."""
        weighted = (profiles[0] * amp[..., None]).astype(out.dtype)
        if len(profiles) == 1:
            out[...] = weighted.sum(axis=-2)
        elif weighted.shape[-2] == 1:  # one bump (a wrist): an outer product
            np.multiply(weighted[..., 0, :, None], profiles[1][..., 0, None, :], out=out)
        else:
            out[...] = np.matmul(np.swapaxes(weighted, -1, -2), profiles[1])

    def step(self, state: dict, inputs: list[np.ndarray], time: int, dt: float) -> None:
        if not (callable(self.positions) or callable(self.amplitude)):
            return
        base = state["_base"]
        pos, sigma, amp = self._inputs(time, state["output"].shape[:2])
        if amp.shape != state["_amplitude"].shape:
            raise ValueError(f"{self.name}: the amplitudes changed their batch shape")
        if callable(self.positions):
            moved = not np.array_equal(pos, state["_positions"])
            if moved or not np.array_equal(amp, state["_amplitude"]):  # not between substeps
                self._draw(self._profiles(pos, sigma, base.dtype), amp, base)
                state["_positions"][...] = pos
        else:  # only the trials whose amplitudes changed (a block picked up) are drawn again
            rows = np.flatnonzero((amp != state["_amplitude"]).any(axis=(0, 2)))
            if rows.size:
                profiles = [p[:, rows] for p in state["_profiles"]]
                part = field_array((base.shape[0], rows.size), self.shape, base.dtype)
                self._draw(profiles, amp[:, rows], part)
                base[:, rows] = part
        state["_amplitude"][...] = amp


@dataclass(kw_only=True)
class MixtureKernel:
    """Interaction kernel of Eq 4.2: w = c_gi + c_e G(s_e) - c_i G(s_i), applied to its input.

    Output = c_e G_e * f - c_i G_i * f + c_gi sum(f), with the conventions of
    ``dnf_core.kernels``. In 2D each Gaussian has its own cut-off and the two passes are
    x then y (LateralInteractions2D); in 1D both Gaussians share the cut-off of the wider
    one with non-zero amplitude (LateralInteractions1D). Output starts at 0. Used for
    lateral interactions and for field-to-field couplings alike.

    """

    name: str
    shape: tuple[int, ...]
    c_e: Param
    s_e: Param
    c_i: Param = 0.0
    s_i: Param = 1.0
    c_gi: Param = 0.0
    circular: bool = True
    normalized: bool = True
    cutoff: float = 5.0

    def init(self, n_sets: int, n_trials: int, dtype) -> dict[str, np.ndarray]:
        c_e, s_e, c_i, s_i, c_gi = (
            per_set(v, n_sets, float) for v in (self.c_e, self.s_e, self.c_i, self.s_i, self.c_gi)
        )
        output = field_array((n_sets, n_trials), self.shape, dtype)
        output[...] = 0
        state = {"output": output, "_c_gi": _expand(c_gi.astype(dtype), len(self.shape))}
        opts = dict(cutoff=self.cutoff, circular=self.circular, normalized=self.normalized)
        if len(self.shape) == 1:
            (n,) = self.shape
            reach = np.maximum((c_e != 0) * s_e, (c_i != 0) * s_i)
            combined = c_e[:, None, None] * axis_operator(s_e, n, reach_sigma=reach, **opts) - c_i[
                :, None, None
            ] * axis_operator(s_i, n, reach_sigma=reach, **opts)
            state["_matrix_t"] = np.swapaxes(combined, -1, -2).astype(dtype)  # (P, n, n)
        elif len(self.shape) == 2:
            ny, nx = self.shape
            # x pass, one product per Gaussian: f @ c_e Mx_e^T and f @ -c_i Mx_i^T
            state["_mx"] = np.stack(
                [
                    c_e[:, None, None] * np.swapaxes(axis_operator(s_e, nx, **opts), -1, -2),
                    -c_i[:, None, None] * np.swapaxes(axis_operator(s_i, nx, **opts), -1, -2),
                ],
                axis=1,
            ).astype(dtype)  # (P, 2, nx, nx)
            # y pass for both at once: [My_e, My_i] @ [x-pass_e ; x-pass_i]
            state["_my"] = np.concatenate(
                [axis_operator(s_e, ny, **opts), axis_operator(s_i, ny, **opts)], axis=-1
            ).astype(dtype)  # (P, ny, 2 ny)
            state["_passes"] = np.empty((min(CHUNK, n_sets), 2, ny * n_trials, nx), dtype=dtype)
        else:
            raise ValueError("kernels of 1 or 2 dimensions are supported")
        return state

    @staticmethod
    def apply(state: dict, f: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
        """The kernel of an initialised state applied to f of shape (P, T, *shape).

        In 2D both passes are single matrix products over all trials of a parameter set,
        on the (P, Y, T, X) memory of field arrays (`field_array`): x then y, as
        COSIVINA's LateralInteractions2D."""
        if f.ndim == 3:
            out = np.matmul(f, state["_matrix_t"], out=out)
            out += state["_c_gi"] * f.sum(axis=-1, keepdims=True)
            return out
        n_sets, n_trials, ny, nx = f.shape
        if out is None:
            out = field_array((n_sets, n_trials), (ny, nx), f.dtype)
        rows_f, rows_out = _rows_outside(f), out.transpose(0, 2, 1, 3)
        # the global term: rows summed first, in the order memory holds them
        total = state["_c_gi"] * rows_f.sum(axis=1).sum(axis=-1)[..., None, None]
        if not rows_out.flags.c_contiguous:
            raise ValueError("the kernel's output must be a field array (field_array)")
        mx, my, passes = state["_mx"], state["_my"], state["_passes"]
        # a few parameter sets at a time keep the operands in cache (benchmarks/)
        for start in range(0, n_sets, CHUNK):
            part = slice(start, start + CHUNK)
            p = len(range(n_sets)[part])
            flat, both = rows_f[part].reshape(p, ny * n_trials, nx), passes[:p]
            np.matmul(flat, mx[part, 0], out=both[:, 0])
            np.matmul(flat, mx[part, 1], out=both[:, 1])
            np.matmul(
                my[part],
                both.reshape(p, 2 * ny, n_trials * nx),
                out=rows_out[part].reshape(p, ny, n_trials * nx),
            )
        out += total
        return out

    def step(self, state: dict, inputs: list[np.ndarray], time: int, dt: float) -> None:
        (source,) = inputs
        self.apply(state, source, out=state["output"])


def gauss_kernel(
    *,
    name: str,
    shape: tuple[int, ...],
    sigma: Param,
    amplitude: Param,
    circular: bool = True,
    normalized: bool = True,
    cutoff: float = 5.0,
) -> MixtureKernel:
    """A single Gaussian coupling (COSIVINA GaussKernel1D/2D): a mixture with only c_e."""
    return MixtureKernel(
        name=name,
        shape=shape,
        c_e=amplitude,
        s_e=sigma,
        circular=circular,
        normalized=normalized,
        cutoff=cutoff,
    )


@dataclass(kw_only=True)
class MemoryTrace:
    """Memory trace P of a field output f, two rules:

    - ``"cosivina"`` (COSIVINA MemoryTrace): ignores dt; where f > threshold,
      P += (f - P)/tau_build, elsewhere P -= P/tau_decay, and only while some cell of that
      field is above threshold (otherwise P is frozen).
    - ``"smooth"`` (thesis Eq 4.3): tau_p dP/dt = lambda_build (f - P) f - lambda_decay P (1 - f),
      Euler with dt, ``tau_build`` read as lambda_build, ``tau_decay`` as lambda_decay.
    """

    name: str
    shape: tuple[int, ...]
    tau_build: Param = 100.0
    tau_decay: Param = 1000.0
    threshold: Param = 0.5
    rule: Literal["cosivina", "smooth"] = "cosivina"
    tau_p: Param = 1.0

    def init(self, n_sets: int, n_trials: int, dtype) -> dict[str, np.ndarray]:
        ndim = len(self.shape)
        if self.rule not in ("cosivina", "smooth"):
            raise ValueError(f"{self.name}: rule must be 'cosivina' or 'smooth', got {self.rule!r}")
        build, decay, theta, tau_p = (
            _expand(per_set(v, n_sets, dtype), ndim)
            for v in (self.tau_build, self.tau_decay, self.threshold, self.tau_p)
        )
        return {
            "output": np.zeros((n_sets, n_trials, *self.shape), dtype=dtype),
            "_build": build,
            "_decay": decay,
            "_theta": theta,
            "_tau_p": tau_p,
        }

    def step(self, state: dict, inputs: list[np.ndarray], time: int, dt: float) -> None:
        (f,) = inputs
        p = state["output"]
        if self.rule == "cosivina":
            active = f > state["_theta"]
            any_active = active.any(axis=tuple(range(2, f.ndim)), keepdims=True)
            change = np.where(active, (f - p) / state["_build"], -p / state["_decay"])
            p += np.where(any_active, change, 0.0)
        else:
            rate = state["_build"] * (f - p) * f - state["_decay"] * p * (1 - f)
            p += (dt / state["_tau_p"]) * rate


Element = NeuralField | GaussStimulus | MixtureKernel | MemoryTrace
