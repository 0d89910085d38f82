"""The ripening ear nods: a rigid turn at a bending peduncle top from soft dough to maturity.

Applied after collision resolution (wheat-data 2.9): the ear turns as one body, so it changes no
contact inside it.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from spica.phenology.frames import FrameSchedule

__all__ = ["nod_angles", "nod_ear"]


def nod_angles(schedule: FrameSchedule) -> NDArray[np.float64]:
    """(T,) nod of the ear in degrees: erect until soft dough (Z85), smoothly to its maximum at Z92."""
    p = schedule.parameters
    x = np.clip((schedule.thermal_time - p.dough) / (p.maturity - p.dough), 0.0, 1.0)
    return p.ear_bend_at_maturity * x * x * (3.0 - 2.0 * x)


def nod_ear(vertices: NDArray[np.float32], vertex_organ: NDArray[np.int64], types: NDArray[np.str_], organs,
            angles: NDArray[np.float64], zone: float):
    """Bend the top ``zone`` mm of the peduncle and nod the ear rigidly with it, after resolution.

    The ear turns as one rigid body, so no contact inside it changes; the peduncle's top bends
    progressively (angle growing linearly over the zone), so the stem stays continuous.

    Returns
    -------
    vertices : (T, n, 3) float32
    ear_axis : (T, 3) float64
        The ear's axis (initially +z) at every frame, for measuring along the ear.
    """
    axis = np.zeros((len(angles), 3))
    axis[:, 2] = 1.0
    if not np.any(angles > 0):
        return vertices, axis
    rachis = [o for o in organs if o.organ_type == "rachis" and o.axis is not None]
    base = rachis[0].axis[0] if rachis else np.zeros(3)
    pivot = base - np.array([0.0, 0.0, zone])
    ear = ~np.isin(types, ["peduncle", "leaf"])[vertex_organ]
    stem = (types == "peduncle")[vertex_organ]
    out = vertices.copy()
    radians = np.radians(angles)
    for frame in np.flatnonzero(angles > 0):
        relative = vertices[frame].astype(np.float64) - pivot
        weight = np.where(ear, 1.0, np.where(stem, np.clip(relative[:, 2] / zone, 0.0, 1.0), 0.0))
        phi = radians[frame] * weight
        cos, sin = np.cos(phi), np.sin(phi)
        y, z = relative[:, 1], relative[:, 2]
        # rotation about the x axis through the pivot: the ear nods towards -y
        out[frame, :, 1] = pivot[1] + y * cos - z * sin
        out[frame, :, 2] = pivot[2] + y * sin + z * cos
        axis[frame] = [0.0, -np.sin(radians[frame]), np.cos(radians[frame])]
    return out, axis
