"""How far the awns stand off the spike axis, in the two views a photograph of an ear is measured in.

At heading the ear stands along +z with its plane of distichy y-z (``ear_frames.npz``'s frame): the
edge view is the y-z plane, the face view the x-z plane. An awn's direction is the chord from the
centre of its base ring to the centre of its tip ring (:mod:`spica.surfaces.gencyl`'s layout: the
last two vertices). Measured on photographs of an awned bread wheat ear (Chang et al., 3dCAP-Wheat):
9.6 degrees off the rachis in the edge view and 11.7 in the face view (``default_ear.lsys``,
``AWN_EDGE_ANGLE`` and ``AWN_ANGLE``).
"""

from __future__ import annotations

import numpy as np

__all__ = ["AWN_ANGLES_AT_HEADING", "awn_angles"]

#: (low, high) degrees, by view: where an awn of the default ear stands at heading. The measured 9.6
#: (edge) and 11.7 (face) as drawn (10.6-11.9), and a floret that contact separation turns at heading
#: turns its awn with it: a degree either way in the edge view; the face view from upright to 15
AWN_ANGLES_AT_HEADING = {"edge": (8.6, 12.7), "face": (0.0, 15.0)}


def awn_angles(run, frame: int = 0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The awns present at ``frame`` of ``run`` (an :class:`~spica.run.EarRun`) and their angles off +z.

    Returns
    -------
    organs : (a,) int64
        The awn organs.
    edge, face : (a,) float64
        Degrees off +z in the edge view (y-z) and the face view (x-z), 0 to 180.
    """
    organs = np.flatnonzero((np.asarray(run.organ_type) == "awn") & np.asarray(run.present[frame]))
    vertex_organ = np.asarray(run.vertex_organ)
    chords = np.zeros((len(organs), 3))
    for row, organ in enumerate(organs):
        points = np.asarray(run.vertices[frame][vertex_organ == organ], dtype=np.float64)
        chords[row] = points[-1] - points[-2]
    edge = np.degrees(np.arctan2(np.abs(chords[:, 1]), chords[:, 2]))
    face = np.degrees(np.arctan2(np.abs(chords[:, 0]), chords[:, 2]))
    return organs.astype(np.int64), edge, face
