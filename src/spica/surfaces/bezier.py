"""Tensor-product Bezier patches of any degree, vectorised over many (u, v) points.

A patch is a control net ``P`` of shape (p, q, 3): axis 0 runs along ``u``, axis 1 along ``v``,
degrees (p - 1, q - 1). ``S(u, v) = sum_ij P_ij B_i(u) B_j(v)`` with Bernstein polynomials, as
L-Studio evaluates its ``.s`` patches (row index i <-> u, column index j <-> v).

Evaluation is a matrix product: :func:`basis_matrix` turns (k, 2) parameter points into a
(k, p * q) weight matrix once, and any control net of the same layout -- one per growth frame --
is evaluated with ``weights @ net.reshape(p * q, 3)``. That is how the pipeline evaluates a fixed
(u, v) vertex set on a changing control net.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike, NDArray

from spica.errors import InputError

__all__ = [
    "bernstein",
    "bernstein_derivative",
    "basis_matrix",
    "evaluate_nets",
    "BezierPatch",
    "BezierSurface",
]


def bernstein(degree: int, t: ArrayLike) -> NDArray[np.float64]:
    """Bernstein polynomials of one degree.

    Parameters
    ----------
    degree : int
        Polynomial degree n >= 0.
    t : (k,) float
        Parameters, usually in [0, 1].

    Returns
    -------
    (k, n + 1) float64
        ``B[:, i] = C(n, i) t^i (1 - t)^(n - i)``.
    """
    t = np.asarray(t, dtype=np.float64).reshape(-1, 1)
    i = np.arange(degree + 1)
    # t**0 and (1 - t)**0 are 1 even at t = 0 or 1 (numpy defines 0**0 = 1)
    binomial = np.array([math.comb(degree, k) for k in range(degree + 1)], dtype=np.float64)  # exact
    return binomial * t**i * (1.0 - t) ** (degree - i)


def bernstein_derivative(degree: int, t: ArrayLike) -> NDArray[np.float64]:
    """First derivatives of the Bernstein polynomials, shape (k, n + 1)."""
    t = np.asarray(t, dtype=np.float64).reshape(-1)
    result = np.zeros((t.size, degree + 1))
    if degree == 0:
        return result
    lower = bernstein(degree - 1, t)
    # d/dt B_{i,n} = n (B_{i-1,n-1} - B_{i,n-1})
    result[:, 1:] += degree * lower
    result[:, :-1] -= degree * lower
    return result


def basis_matrix(uv: ArrayLike, shape: tuple[int, int], derivative: str = "") -> NDArray[np.float64]:
    """Weights that map a flattened control net to surface points (or partials).

    Parameters
    ----------
    uv : (k, 2) float
        Parameter points.
    shape : (p, q)
        Control-net layout.
    derivative : {"", "u", "v"}
        Evaluate the surface, dS/du or dS/dv.

    Returns
    -------
    (k, p * q) float64
        ``weights @ net.reshape(p * q, 3)`` gives (k, 3) points.
    """
    uv = np.asarray(uv, dtype=np.float64).reshape(-1, 2)
    p, q = shape
    bu = bernstein_derivative(p - 1, uv[:, 0]) if derivative == "u" else bernstein(p - 1, uv[:, 0])
    bv = bernstein_derivative(q - 1, uv[:, 1]) if derivative == "v" else bernstein(q - 1, uv[:, 1])
    return (bu[:, :, None] * bv[:, None, :]).reshape(len(uv), p * q)


def evaluate_nets(weights: NDArray[np.float64], nets: NDArray[np.float64]) -> NDArray[np.float64]:
    """Evaluate many control nets of one layout at fixed weights.

    Parameters
    ----------
    weights : (k, p * q) float64
        From :func:`basis_matrix`.
    nets : (..., p, q, 3) float64
        Control nets, e.g. one per frame.

    Returns
    -------
    (..., k, 3) float64
    """
    nets = np.asarray(nets, dtype=np.float64)
    flat = nets.reshape(*nets.shape[:-3], nets.shape[-3] * nets.shape[-2], 3)
    return np.matmul(weights, flat)


def _as_control_net(control_points: ArrayLike, name: str) -> NDArray[np.float64]:
    try:
        net = np.array(control_points, dtype=np.float64)
    except (TypeError, ValueError) as error:
        raise InputError(f"must be an array of numbers ({error})", parameter=name) from None
    if net.ndim != 3 or net.shape[2] != 3 or net.shape[0] < 2 or net.shape[1] < 2:
        raise InputError(f"must have shape (p, q, 3) with p, q >= 2, got {net.shape}", parameter=name)
    if not np.all(np.isfinite(net)):
        raise InputError("must be finite (no NaN or inf)", parameter=name)
    net.flags.writeable = False
    return net


@dataclass(frozen=True, eq=False)
class BezierPatch:
    """A tensor-product Bezier patch.

    Parameters
    ----------
    control_points : (p, q, 3) float64
        Control net; axis 0 runs along u, axis 1 along v; degrees (p - 1, q - 1).
    """

    control_points: NDArray[np.float64]

    def __post_init__(self) -> None:
        object.__setattr__(self, "control_points", _as_control_net(self.control_points, "control_points"))

    @property
    def shape(self) -> tuple[int, int]:
        """Control-net layout (p, q)."""
        return self.control_points.shape[0], self.control_points.shape[1]

    @property
    def degree(self) -> tuple[int, int]:
        """Degrees (p - 1, q - 1) in u and v."""
        p, q = self.shape
        return p - 1, q - 1

    def evaluate(self, uv: ArrayLike) -> NDArray[np.float64]:
        """Surface points at (k, 2) parameters -> (k, 3)."""
        return basis_matrix(uv, self.shape) @ self.control_points.reshape(-1, 3)

    def partials(self, uv: ArrayLike) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """dS/du and dS/dv at (k, 2) parameters, each (k, 3)."""
        flat = self.control_points.reshape(-1, 3)
        return basis_matrix(uv, self.shape, "u") @ flat, basis_matrix(uv, self.shape, "v") @ flat

    def normals(self, uv: ArrayLike) -> NDArray[np.float64]:
        """Unit normals ``S_u x S_v / |S_u x S_v|`` at (k, 2) parameters -> (k, 3).

        Where the partials are parallel (a degenerate corner) the normal is NaN.
        """
        du, dv = self.partials(uv)
        cross = np.cross(du, dv)
        length = np.linalg.norm(cross, axis=1, keepdims=True)
        with np.errstate(invalid="ignore", divide="ignore"):
            return cross / length

    def elevated(self, times_u: int = 1, times_v: int = 1) -> BezierPatch:
        """The same surface with degrees raised by ``times_u`` and ``times_v``."""
        net = self.control_points
        for _ in range(times_u):
            net = _elevate_axis0(net)
        for _ in range(times_v):
            net = _elevate_axis0(net.transpose(1, 0, 2)).transpose(1, 0, 2)
        return BezierPatch(net)

    def transformed(self, matrix: ArrayLike) -> BezierPatch:
        """Apply a (4, 4) affine matrix (or (3, 3) linear map) to the control net.

        Bezier surfaces are affine invariant: this equals transforming the surface points.
        """
        matrix = np.asarray(matrix, dtype=np.float64)
        flat = self.control_points.reshape(-1, 3)
        if matrix.shape == (3, 3):
            moved = flat @ matrix.T
        elif matrix.shape == (4, 4):
            moved = flat @ matrix[:3, :3].T + matrix[:3, 3]
        else:
            raise InputError(f"must be (3, 3) or (4, 4), got {matrix.shape}", parameter="matrix")
        return BezierPatch(moved.reshape(self.control_points.shape))


def _elevate_axis0(net: NDArray[np.float64]) -> NDArray[np.float64]:
    # degree elevation: Q_i = i/(n+1) P_{i-1} + (1 - i/(n+1)) P_i, i = 0..n+1
    n = net.shape[0] - 1
    alpha = (np.arange(n + 2) / (n + 1))[:, None, None]
    padded_prev = np.concatenate([net[:1], net], axis=0)
    padded_next = np.concatenate([net, net[-1:]], axis=0)
    return alpha * padded_prev + (1.0 - alpha) * padded_next


@dataclass(frozen=True, eq=False)
class BezierSurface:
    """Several patches of one layout, e.g. the 4 bicubic quarters of the Table 1 grain hull.

    Parameters
    ----------
    control_points : (P, p, q, 3) float64
        One control net per patch.
    """

    control_points: NDArray[np.float64]

    def __post_init__(self) -> None:
        nets = np.array(self.control_points, dtype=np.float64)
        if nets.ndim != 4:
            raise InputError(f"must have shape (P, p, q, 3), got {nets.shape}", parameter="control_points")
        for patch in nets:
            _as_control_net(patch, "control_points")
        nets.flags.writeable = False
        object.__setattr__(self, "control_points", nets)

    @property
    def n_patches(self) -> int:
        return self.control_points.shape[0]

    @cached_property
    def patches(self) -> tuple[BezierPatch, ...]:
        return tuple(BezierPatch(net) for net in self.control_points)

    def evaluate(self, patch_index: ArrayLike, uv: ArrayLike) -> NDArray[np.float64]:
        """Points (k, 3) at parameters ``uv`` (k, 2) on patches ``patch_index`` (k,)."""
        patch_index = np.asarray(patch_index, dtype=np.int64).reshape(-1)
        uv = np.asarray(uv, dtype=np.float64).reshape(-1, 2)
        result = np.zeros((len(uv), 3))
        for index, patch in enumerate(self.patches):
            mask = patch_index == index
            if mask.any():
                result[mask] = patch.evaluate(uv[mask])
        return result
