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
CHUNK = 16  # parameter sets per kernel product (cache-sized operands)
Schedule = np.ndarray | Callable[[int], np.ndarray]


def per_set(value: Param, n_sets: int, dtype) -> np.ndarray:
    """A parameter as a (P,) array (a scalar applies to every parameter set)."""
    arr = np.asarray(value, dtype=dtype)
    if arr.ndim == 0:
        return np.full(n_sets, arr, dtype=dtype)
    if arr.shape != (n_sets,):
        raise ValueError(f"parameter has shape {arr.shape}; expected () or ({n_sets},)")
    return arr


def _sigmoid(u: np.ndarray, half_beta: np.ndarray, out: np.ndarray) -> np.ndarray:
    """1/(1+exp(-beta u)) computed as (1 + tanh(beta u / 2)) / 2 in place: the same
    function (equal to rounding), in fewer passes over memory."""
    np.multiply(u, half_beta, out=out)
    np.tanh(out, out=out)
    out *= 0.5
    out += 0.5
    return out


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
        u = np.broadcast_to(h, (n_sets, n_trials, *self.shape)).astype(dtype)
        output = np.empty_like(u)
        _sigmoid(u, beta / 2, out=output)
        return {
            "activation": u,
            "output": output,
            "_tau": tau,
            "_h": h,
            "_half_beta": beta / 2,
            "_rate": np.empty_like(tau),
            "_buffer": np.empty_like(u),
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
        return {"output": self._render(0, (n_sets, n_trials), dtype)}

    def _value(self, schedule: Schedule, time: int) -> np.ndarray:
        return np.asarray(schedule(time) if callable(schedule) else schedule, dtype=float)

    def _render(self, time: int, batch: tuple[int, int], dtype) -> np.ndarray:
        pos = self._value(self.positions, time)
        ndim = len(self.shape)
        if pos.shape[-1] != ndim:
            raise ValueError(
                f"{self.name}: positions end in {pos.shape[-1]} coordinates; field has {ndim}"
            )
        amp = self._value(self.amplitude, time)
        sigma = np.asarray(self.sigma, dtype=float)
        # Render only over the batch axes the inputs vary along (stimuli shared by every
        # parameter set are drawn once), then broadcast the result as a read-only view.
        lead = np.broadcast_shapes(pos.shape[:-1], sigma.shape[:-1], amp.shape)
        lead = (1,) * (3 - len(lead)) + lead
        if lead[0] not in (1, batch[0]) or lead[1] not in (1, batch[1]):
            raise ValueError(
                f"{self.name}: inputs vary over batch axes {lead[:2]}; expected {batch} or 1"
            )
        pos = np.broadcast_to(pos, (*lead, ndim))
        sigma = np.broadcast_to(sigma, pos.shape)
        amp = np.broadcast_to(amp, lead)
        profiles = [
            gauss_profile(pos[..., a], sigma[..., a], n, circular=self.circular)
            for a, n in enumerate(self.shape)
        ]
        if self.normalized:
            profiles = [
                p / np.where(p.sum(-1, keepdims=True) > 0, p.sum(-1, keepdims=True), 1)
                for p in profiles
            ]
        # The profiles are small; the field-sized product is formed in the state's dtype.
        weighted = (profiles[0] * amp[..., None]).astype(dtype)
        if ndim == 1:
            out = weighted.sum(axis=-2)
        elif ndim == 2 and weighted.shape[-2] == 1:
            # one bump (a wrist): an outer product; einsum beats matmul's inner length 1
            out = np.einsum(
                "...y,...x->...yx", weighted[..., 0, :], profiles[1][..., 0, :].astype(dtype)
            )
        elif ndim == 2:
            out = np.matmul(np.swapaxes(weighted, -1, -2), profiles[1].astype(dtype))
        else:
            raise ValueError("stimuli of 1 or 2 dimensions are supported")
        return np.broadcast_to(out.astype(dtype, copy=False), (*batch, *self.shape))

    def step(self, state: dict, inputs: list[np.ndarray], time: int, dt: float) -> None:
        if callable(self.positions) or callable(self.amplitude):
            out = state["output"]
            state["output"] = self._render(time, out.shape[:2], out.dtype)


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
        state = {
            "output": np.zeros((n_sets, n_trials, *self.shape), dtype=dtype),
            "_c_gi": _expand(c_gi.astype(dtype), len(self.shape)),
        }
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
            # x pass for both Gaussians in one product: f @ [c_e Mx_e^T, -c_i Mx_i^T]
            mx = np.concatenate(
                [
                    c_e[:, None, None] * np.swapaxes(axis_operator(s_e, nx, **opts), -1, -2),
                    -c_i[:, None, None] * np.swapaxes(axis_operator(s_i, nx, **opts), -1, -2),
                ],
                axis=-1,
            )
            # y pass: [My_e, My_i] @ [x-pass_e ; x-pass_i]
            my = np.concatenate(
                [axis_operator(s_e, ny, **opts), axis_operator(s_i, ny, **opts)], axis=-1
            )
            state["_mx"], state["_my"] = mx.astype(dtype), my.astype(dtype)
        else:
            raise ValueError("kernels of 1 or 2 dimensions are supported")
        return state

    @staticmethod
    def apply(state: dict, f: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
        """The kernel of an initialised state applied to f of shape (P, T, *shape)."""
        total = state["_c_gi"] * f.sum(axis=tuple(range(2, f.ndim)), keepdims=True)
        if f.ndim == 3:
            out = np.matmul(f, state["_matrix_t"], out=out)
            out += total
            return out
        n_sets, n_trials, ny, nx = f.shape
        if out is None:
            out = np.empty_like(f)
        mx, my = state["_mx"], state["_my"]
        # a few parameter sets at a time keep the operands in cache (about 20% faster at P=200)
        for start in range(0, n_sets, CHUNK):
            part = slice(start, start + CHUNK)
            passed = np.matmul(f[part].reshape(-1, n_trials * ny, nx), mx[part])  # (p, T*ny, 2nx)
            passed = passed.reshape(-1, n_trials, ny, 2 * nx)
            exc = np.matmul(my[part, None, :, :ny], passed[..., :nx])
            exc += np.matmul(my[part, None, :, ny:], passed[..., nx:])
            out[part] = exc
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


@dataclass(kw_only=True)
class ScheduledInput:
    """A pattern given per step (COSIVINA's TimedCustomStimulus, for recorded activations):
    ``values(step)`` returns an array broadcastable to (P, T, *shape)."""

    name: str
    shape: tuple[int, ...]
    values: Callable[[int], np.ndarray]

    def init(self, n_sets: int, n_trials: int, dtype) -> dict[str, np.ndarray]:
        return {"output": self._render(0, (n_sets, n_trials), dtype)}

    def _render(self, time: int, batch: tuple[int, int], dtype) -> np.ndarray:
        values = np.asarray(self.values(time), dtype=dtype)
        return np.broadcast_to(values, (*batch, *self.shape))

    def step(self, state: dict, inputs: list[np.ndarray], time: int, dt: float) -> None:
        out = state["output"]
        state["output"] = self._render(time, out.shape[:2], out.dtype)


@dataclass(kw_only=True)
class ModulatedField:
    """A field riding on another field's activation: the negotiation layer of Section
    4.5.4 in this project's reading (no COSIVINA element does this).

    Its activation is ``base + d``, where the first input is the base activation (a
    trained policy field's, recorded) and ``tau dd/dt = -d + sum(other inputs)`` with d
    starting at 0; its output is f(base + d) = 1/(1+exp(-beta (base + d))). With no other
    input, d stays 0 and the field is its base exactly, so a layer of such fields with its
    couplings off makes exactly the decisions of the fields it rides on.
    """

    name: str
    shape: tuple[int, ...]
    tau: Param
    beta: Param

    def init(self, n_sets: int, n_trials: int, dtype) -> dict[str, np.ndarray]:
        tau, beta = (
            _expand(per_set(v, n_sets, dtype), len(self.shape)) for v in (self.tau, self.beta)
        )
        zeros = np.zeros((n_sets, n_trials, *self.shape), dtype=dtype)
        return {
            "deviation": zeros,
            "activation": zeros.copy(),
            "output": np.full_like(zeros, 0.5),
            "_tau": tau,
            "_half_beta": beta / 2,
            "_rate": np.empty_like(tau),
            "_buffer": np.empty_like(zeros),
        }

    def step(self, state: dict, inputs: list[np.ndarray], time: int, dt: float) -> None:
        base, *drives = inputs
        d, total = state["deviation"], state["_buffer"]
        np.negative(d, out=total)
        for value in drives:
            total += value
        np.divide(dt, state["_tau"], out=state["_rate"])
        total *= state["_rate"]
        d += total
        np.add(base, d, out=state["activation"])
        _sigmoid(state["activation"], state["_half_beta"], out=state["output"])


Element = (
    NeuralField | GaussStimulus | MixtureKernel | MemoryTrace | ScheduledInput | ModulatedField
)
