"""Small vectorised rotation kernels used by the key-pose interpolation.

All functions broadcast over leading axes. Frames are 3 x 3 rotation matrices whose columns are
(normal, binormal, tangent): the third column is the direction the frame travels along, as in the
template convention where organs run along local +z.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

__all__ = ["normalize", "angle_between", "slerp_unit", "rotation_from_z", "minimal_rotation",
           "reference_frame", "rotation_exp", "rotation_log", "best_rotation", "swing_twist_rotation"]


def normalize(vectors: NDArray[np.float64]) -> NDArray[np.float64]:
    """Unit vectors (..., 3); zero vectors stay zero."""
    norm = np.linalg.norm(vectors, axis=-1, keepdims=True)
    return vectors / np.where(norm > 0.0, norm, 1.0)


def angle_between(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    """Angle in radians between unit vectors (..., 3); atan2 is accurate near 0 and pi."""
    return np.arctan2(np.linalg.norm(np.cross(a, b), axis=-1), np.sum(a * b, axis=-1))


def _sinc(x: NDArray[np.float64]) -> NDArray[np.float64]:
    """sin(x) / x with the removable singularity filled (numpy's sinc is normalised by pi)."""
    return np.sinc(x / np.pi)


def slerp_unit(a: NDArray[np.float64], b: NDArray[np.float64], angle: NDArray[np.float64],
               s: NDArray[np.float64]) -> NDArray[np.float64]:
    """Spherical interpolation of unit vectors.

    Parameters
    ----------
    a, b : (..., 3) float64
        Unit vectors, not antiparallel.
    angle : (...) float64
        Their angle (from :func:`angle_between`).
    s : (...) float64
        Interpolation parameter in [0, 1].

    Returns
    -------
    (..., 3) float64
        Unit vectors on the great circle from a (s = 0, exactly) to b (s = 1, exactly).

    Notes
    -----
    The weights sin((1 - s) angle) / sin(angle) are written with sinc so that they stay exact and
    finite for tiny and zero angles (they tend to the linear weights 1 - s, s).
    """
    denominator = _sinc(angle)
    weight_a = (1.0 - s) * _sinc((1.0 - s) * angle) / denominator
    weight_b = s * _sinc(s * angle) / denominator
    return weight_a[..., None] * a + weight_b[..., None] * b


def rotation_from_z(direction: NDArray[np.float64]) -> NDArray[np.float64]:
    """The minimal rotation taking +z to a unit direction (..., 3), z component > -1.

    It turns about z x direction and so adds no twist about the tangent (discrete parallel
    transport of a frame whose tangent is +z).

    Returns
    -------
    (..., 3, 3) float64
    """
    x, y, z = direction[..., 0], direction[..., 1], direction[..., 2]
    k = 1.0 / (1.0 + z)
    rotation = np.empty(direction.shape[:-1] + (3, 3))
    rotation[..., 0, 0] = 1.0 - k * x * x
    rotation[..., 0, 1] = -k * x * y
    rotation[..., 0, 2] = x
    rotation[..., 1, 0] = -k * x * y
    rotation[..., 1, 1] = 1.0 - k * y * y
    rotation[..., 1, 2] = y
    rotation[..., 2, 0] = -x
    rotation[..., 2, 1] = -y
    rotation[..., 2, 2] = z
    return rotation


def _cross_matrix(vectors: NDArray[np.float64]) -> NDArray[np.float64]:
    matrix = np.zeros(vectors.shape[:-1] + (3, 3))
    matrix[..., 0, 1] = -vectors[..., 2]
    matrix[..., 0, 2] = vectors[..., 1]
    matrix[..., 1, 0] = vectors[..., 2]
    matrix[..., 1, 2] = -vectors[..., 0]
    matrix[..., 2, 0] = -vectors[..., 1]
    matrix[..., 2, 1] = vectors[..., 0]
    return matrix


def rotation_exp(rotation_vectors: NDArray[np.float64]) -> NDArray[np.float64]:
    """Rodrigues' formula: rotation matrices (..., 3, 3) from rotation vectors (..., 3)."""
    angle = np.linalg.norm(rotation_vectors, axis=-1)
    cross = _cross_matrix(rotation_vectors)
    first = _sinc(angle)[..., None, None]
    second = (0.5 * _sinc(0.5 * angle) ** 2)[..., None, None]  # (1 - cos a) / a^2
    return np.eye(3) + first * cross + second * (cross @ cross)


def rotation_log(rotation: NDArray[np.float64]) -> NDArray[np.float64]:
    """Rotation vector (3,) of a rotation matrix (3, 3), through its unit quaternion."""
    trace = np.trace(rotation)
    # Shepperd's choice of the largest quaternion component keeps the division well conditioned
    diagonal = np.diag(rotation)
    largest = int(np.argmax(np.append(diagonal, trace)))
    if largest == 3:
        w = 0.5 * np.sqrt(max(1.0 + trace, 0.0))
        vector = np.array([rotation[2, 1] - rotation[1, 2], rotation[0, 2] - rotation[2, 0],
                           rotation[1, 0] - rotation[0, 1]]) / (4.0 * w)
    else:
        i = largest
        j, k = (i + 1) % 3, (i + 2) % 3
        vector = np.zeros(3)
        vector[i] = 0.5 * np.sqrt(max(1.0 + rotation[i, i] - rotation[j, j] - rotation[k, k], 0.0))
        vector[j] = (rotation[j, i] + rotation[i, j]) / (4.0 * vector[i])
        vector[k] = (rotation[k, i] + rotation[i, k]) / (4.0 * vector[i])
        w = (rotation[k, j] - rotation[j, k]) / (4.0 * vector[i])
    if w < 0.0:
        w, vector = -w, -vector
    sine = np.linalg.norm(vector)
    if sine == 0.0:
        return np.zeros(3)
    return 2.0 * np.arctan2(sine, w) * vector / sine


def minimal_rotation(a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    """The rotation (3, 3) of smallest angle taking unit vector a to unit vector b (not antiparallel)."""
    axis = np.cross(a, b)
    sine = np.linalg.norm(axis)
    angle = np.arctan2(sine, float(np.dot(a, b)))
    if sine == 0.0:
        return np.eye(3)
    return rotation_exp(axis / sine * angle)


def reference_frame(direction: NDArray[np.float64]) -> NDArray[np.float64]:
    """A fixed frame (..., 3, 3) whose third column is the unit direction (..., 3).

    The normal is the coordinate axis least aligned with the direction, made orthogonal to it
    (well conditioned for every direction); +z gives the identity.
    """
    helper_index = np.argmin(np.abs(direction), axis=-1)
    helper = np.eye(3)[helper_index]
    normal = normalize(helper - np.sum(helper * direction, axis=-1, keepdims=True) * direction)
    binormal = np.cross(direction, normal)
    return np.stack([normal, binormal, direction], axis=-1)


#: below this ratio of the two largest singular values the directions count as nearly collinear
#: (the ratio is about the squared angular spread of the directions, here ~2 degrees)
NEARLY_COLLINEAR_BELOW = 1e-3
#: above this ratio the directions are spread well enough for the plain Kabsch solution (~6 degrees)
WELL_SPREAD_ABOVE = 1e-2
#: a pose whose weighted directions all lie within this angle (radians) of their axis is collinear
COLLINEAR_TOLERANCE = 1e-10


def _half_turn_or_swing(axis_a: NDArray[np.float64], axis_b: NDArray[np.float64]) -> NDArray[np.float64]:
    """The smallest rotation (3, 3) taking unit axis_a to axis_b; a half turn about a perpendicular if opposite."""
    if np.dot(axis_a, axis_b) <= -1.0 + 1e-12:
        return rotation_exp(np.pi * reference_frame(axis_a)[:, 0])
    return minimal_rotation(axis_a, axis_b)


def swing_twist_rotation(a: NDArray[np.float64], b: NDArray[np.float64], weights: NDArray[np.float64],
                         axis_a: NDArray[np.float64], axis_b: NDArray[np.float64], *,
                         collinear_tolerance: float = COLLINEAR_TOLERANCE) -> NDArray[np.float64]:
    """The rotation ``T S`` (3, 3): swing S of axis_a onto axis_b, then the best twist T about axis_b.

    The twist angle is the weighted two-dimensional best fit (Procrustes) of the components of
    the directions perpendicular to the axes, after the swing. Those components are taken as
    differences of unit vectors, so the twist keeps full relative precision however small they
    are; this is the well-conditioned form of the best rotation for nearly collinear directions,
    where Kabsch's correlation matrix holds the twist only in its tiny second singular value.

    For a rigid pair (``b_i = R a_i`` and ``axis_b = R axis_a``) the result is R to rounding. When
    every weighted direction of a, or every one of b, lies within ``collinear_tolerance`` radians
    of its axis, that pose is collinear: its spin about the axis is free (any twist maps it
    equally well) and the twist-free swing S is returned.

    Parameters
    ----------
    a, b : (n, 3) float64
        Unit directions.
    weights : (n,) float64
        Non-negative weights.
    axis_a, axis_b : (3,) float64
        Unit axes of a and b (the dominant directions, oriented alike).

    Returns
    -------
    (3, 3) float64
    """
    swing = _half_turn_or_swing(axis_a, axis_b)
    used = weights > 0.0
    w = weights[used]
    lateral_a = a[used] - (a[used] @ axis_a)[:, None] * axis_a
    lateral_b = b[used] - (b[used] @ axis_b)[:, None] * axis_b
    if (len(w) == 0 or np.max(np.linalg.norm(lateral_a, axis=1)) <= collinear_tolerance
            or np.max(np.linalg.norm(lateral_b, axis=1)) <= collinear_tolerance):
        return swing
    lateral_a = lateral_a @ swing.T
    cosine = np.sum(w * np.sum(lateral_a * lateral_b, axis=1))
    sine = np.sum(w * (np.cross(lateral_a, lateral_b) @ axis_b))
    return rotation_exp(np.arctan2(sine, cosine) * axis_b) @ swing


def best_rotation(a: NDArray[np.float64], b: NDArray[np.float64], weights: NDArray[np.float64], *,
                  nearly_collinear_below: float = NEARLY_COLLINEAR_BELOW,
                  well_spread_above: float = WELL_SPREAD_ABOVE,
                  collinear_tolerance: float = COLLINEAR_TOLERANCE) -> NDArray[np.float64]:
    """The rotation R (3, 3) that best maps unit directions a (n, 3) onto b (n, 3).

    Maximises sum_i w_i b_i . (R a_i) (Kabsch / Horn) when the directions are spread out (ratio
    of the two largest singular values of the correlation matrix above ``well_spread_above``).
    When they are nearly collinear (ratio below ``nearly_collinear_below``) Kabsch's twist about
    their common axis loses precision (its error grows like rounding / ratio), and the result is
    :func:`swing_twist_rotation` about the dominant directions instead; in between the two are
    blended smoothly along the geodesic between them.

    Guarantee: if ``b_i = R a_i`` for a rotation R (a rigid pair), the result is R to rounding
    for every spread of the directions (its spin about a nearly common axis to about rounding /
    spread in radians, which is as well as the rounded directions fix it), except when they are
    collinear (every weighted direction within ``collinear_tolerance`` radians of one axis): then
    R is determined only up to a spin about that axis and the twist-free swing of the axis is
    returned. The twist of a nearly straight pair that is not rigid follows its small sideways
    components like any other best fit (a slight bend that changes sides is a spin of the organ
    about its axis).

    Parameters
    ----------
    a, b : (n, 3) float64
        Unit directions.
    weights : (n,) float64
        Non-negative weights.

    Returns
    -------
    (3, 3) float64
        A proper rotation; the identity when every weight is zero.
    """
    correlation = (weights[:, None] * a).T @ b
    left, singular, right_t = np.linalg.svd(correlation)
    if not singular[0] > 0.0:
        return np.eye(3)
    right = right_t.T
    ratio = singular[1] / singular[0]
    sign = np.sign(np.linalg.det(right @ left.T)) or 1.0
    kabsch = right @ np.diag([1.0, 1.0, sign]) @ left.T
    if ratio >= well_spread_above:
        return kabsch
    # the dominant singular vectors are oriented alike (left[:, 0] . C right[:, 0] = singular[0] > 0)
    axial = swing_twist_rotation(a, b, weights, left[:, 0], right[:, 0], collinear_tolerance=collinear_tolerance)
    if ratio <= nearly_collinear_below:
        return axial
    u = (ratio - nearly_collinear_below) / (well_spread_above - nearly_collinear_below)
    blend = u * u * (3.0 - 2.0 * u)
    return axial @ rotation_exp(blend * rotation_log(axial.T @ kabsch))
