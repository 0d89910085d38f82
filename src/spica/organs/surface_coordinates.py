"""Each chaff vertex's place on its own organ: how far up it is and how far across, from the template.

A floret's or a glume's mesh is its template re-polygonized once (:mod:`spica.meshing`): vertex i
of every floret is the same surface point ``(patch, u, v)`` at every frame and in every ear, so its
place on the organ is a property of the template, not of where the organ stands. The pictures
read it to draw veins and keels that follow each organ (:mod:`spica.images.photoreal`).

Two numbers per vertex, both in [0, 1], from the built-in template surface (its template frame:
base at the origin, heading +z, the turtle's up +y, :meth:`~spica.surfaces.lstudio.Surface.local_patches`)
evaluated at the vertex's ``(patch, u, v)``:

- ``along``: the point's height along the heading over the template's tip height (0 at the base,
  1 at the tip);
- ``across``: a glume's ``u`` (its control rows run across it: 0 and 1 the margins, 1/2 the keel);
  a floret's azimuth about its heading from its up side, ``|atan2(x, y)| / pi``: 0 on the lemma's
  midrib (the floret's up side, its dorsal lemma, faces away from the rachilla), 1 on the palea's
  middle. A floret's four patches are the hull's quarters, meeting on its meridians (their edges
  through the tip corner, :func:`~spica.meshing.repolygonization.detect_charts`), whose vertices
  take the quarter turns 0, 1/2 and 1 exactly: no triangle straddles the fold at 0 or 1, so the
  coordinate interpolates linearly over every triangle (but the fan about the tip vertex, where
  the azimuth has no value: it takes 0, the midrib's, where the nerves meet).
"""

from __future__ import annotations

import functools

import numpy as np
from numpy.typing import NDArray

from spica.meshing.repolygonization import ParameterMesh, detect_charts
from spica.organs.geometry import organ_templates
from spica.surfaces.templates import surface_template

__all__ = ["VEINED_ORGANS", "template_surface_coordinates", "organ_surface_coordinates"]

#: the organ types whose vertices carry surface coordinates
VEINED_ORGANS = ("floret", "glume")


def template_surface_coordinates(mesh: ParameterMesh, local_patches: NDArray[np.float64],
                                 organ_type: str) -> NDArray[np.float64]:
    """(n, 2) ``(along, across)`` of every vertex of a floret's or a glume's template mesh.

    Parameters
    ----------
    mesh : ParameterMesh
        The template's fixed mesh (its vertices' ``patch`` and ``uv``).
    local_patches : (P, p, q, 3) float64
        The template surface in its template frame (the nets ``mesh`` was made of).
    organ_type : {"floret", "glume"}
    """
    if organ_type not in VEINED_ORGANS:
        raise ValueError(f"surface coordinates are defined for {', '.join(VEINED_ORGANS)}, not {organ_type!r}")
    points = mesh.evaluate(np.asarray(local_patches, dtype=np.float64))
    along = np.clip(points[:, 2] / points[:, 2].max(), 0.0, 1.0)
    if organ_type == "glume":
        across = mesh.uv[:, 0].copy()
    else:
        across = np.abs(np.arctan2(points[:, 0], points[:, 1])) / np.pi
        # the meridian edges of every quarter (through its tip corner) lie on x = 0 and y = 0 to a
        # few thousandths of the width: snap their vertices onto the quarter turns exactly
        for patch, (_, (a, b)) in enumerate(detect_charts(local_patches)):
            edge = (mesh.patch == patch) & ((mesh.uv[:, 0] == a) | (mesh.uv[:, 1] == b))
            across[edge] = np.round(2.0 * across[edge]) / 2.0
    return np.stack([along, np.clip(across, 0.0, 1.0)], axis=1)


@functools.lru_cache(maxsize=None)
def _builtin_coordinates(organ_type: str, quality: str) -> NDArray[np.float64]:
    template = organ_templates(np.array([organ_type]), quality).surfaces[organ_type]
    coordinates = template_surface_coordinates(template.mesh, surface_template(organ_type).local_patches(), organ_type)
    coordinates.flags.writeable = False
    return coordinates


def organ_surface_coordinates(organ_type: NDArray[np.str_], vertex_organ: NDArray[np.int64], quality: str, *,
                              own_templates: tuple[str, ...] = ()) -> NDArray[np.float64]:
    """(n, 2) ``(along, across)`` of every vertex of an ear's mesh, NaN off florets and glumes.

    An organ's vertices are its template's, in the template's order (the run's meshes are the
    templates placed, :func:`~spica.organs.geometry.organ_geometry`). An organ whose vertex count is
    not its built-in template's at ``quality``, and the types of ``own_templates`` (the run's own
    ``.s`` key poses), get NaN: their mesh is another template's.

    Parameters
    ----------
    organ_type : (k,) str
    vertex_organ : (n,) int
        Organ of every vertex; an organ's vertices in one run, in template order.
    quality : {"draft", "normal", "fine"}
        The run's mesh quality.
    own_templates : tuple of str
        Organ types meshed from the user's own surfaces.
    """
    types = np.asarray(organ_type, dtype=str)
    vertex_organ = np.asarray(vertex_organ, dtype=np.int64)
    coordinates = np.full((len(vertex_organ), 2), np.nan)
    counts = np.bincount(vertex_organ, minlength=len(types))
    starts = np.searchsorted(vertex_organ, np.arange(len(types)))
    for name in VEINED_ORGANS:
        chosen = np.flatnonzero(types == name)
        if not len(chosen) or name in own_templates:
            continue
        template = _builtin_coordinates(name, quality)
        for organ in chosen[counts[chosen] == len(template)]:
            block = slice(starts[organ], starts[organ] + counts[organ])
            if (vertex_organ[block] == organ).all():
                coordinates[block] = template
    return coordinates
