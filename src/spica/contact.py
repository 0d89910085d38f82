"""Pressed contact: florets and glumes flatten where they press on each other and on the rachis.

Rigid turns (:mod:`spica.resolution`) keep organs apart by leaving them touching at points at
best: a section through rigid convex organs is a set of separate islands, far from the nearly
solid section of a real ear (``wheat-data.md`` 2.11). But the glumes clasp the lower florets,
the florets of a spikelet are "closely applied" to each other and the spikelets are appressed on
the rachis, "excavated where the spikelet presses on it": the lemmas are thin shells that give
where they press. This module models that give, and it is the response that rigid turns alone
cannot provide (measured in README "The default ear": pressing takes in-spikelet contacts out
of the rigid resolution, so that the organs can be packed as closely as a real spikelet's).

Press groups (:func:`press_groups`): the florets and glumes of one side of the ear, whose
spikelets imbricate (or, with ``scope="spikelet"``, of one spikelet); the rachis is an anvil that
every group presses on and that never gives.
Pairs that press are left out of rigid resolution and are drawn slightly overlapping. At every
frame, for every pressing pair (a, b), not attached to each other, whose meshes intersect (the
exact static test of :mod:`spica.ccd`):

1. the direction ``n`` from ``a`` to ``b``: the difference of their centroids, with its component
   along the pair's mean long axis removed when both are elongated (organs of a spikelet stand
   side by side, so their contact faces run along their length);
2. the contact plane ``n . x = c``: halfway between b's lowest and a's highest vertex along
   ``n`` among the vertices that lie in the other organ's bounding box (the local overlap); when
   ``b`` is the anvil, just below all of ``b``;
3. every vertex of ``a`` above ``c - gap / 2`` moves along ``-n`` onto ``n . x = c - gap / 2``, and
   every vertex of ``b`` below ``c + gap / 2`` onto ``n . x = c + gap / 2`` (an anvil does not move).

The test is then repeated, because a flattened organ can reach a third one, and the new pairs
get their planes too; pairs that do not intersect are never touched.

An organ pressed by several neighbours must satisfy all its half-spaces at once: the projections
are repeated in turn (alternating projections onto convex sets, which converge to a point of
their intersection when it is not empty) until every vertex lies within ``gap / 4`` of its
half-spaces.

Why this is exact: a triangle is the convex hull of its vertices, so a mesh whose vertices all
lie in a half-space lies in it entirely. After pressing, ``a`` lies in ``n . x <= c - gap / 4``
and ``b`` in ``n . x >= c + gap / 4``: the two meshes are separated by a slab at least ``gap / 2``
wide and cannot intersect, whatever their shapes. A pair left intersecting (an organ squeezed
between neighbours whose half-spaces leave it no room) is counted and reported
(``press_unresolved`` in ``run.json``); the final static test decides, not the construction.
Topology is unchanged (vertices move, faces do not), so the mesh keeps its fixed connectivity.
Pressing only moves an organ's vertices into the region its neighbour occupied; the exact
static test over every frame (``spica check``, the tests) confirms that no other pair is reached.
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

__all__ = ["PRESSING_TYPES", "PRESS_SCOPES", "ANVIL", "press_groups", "presses", "press_contacts", "contact_plane"]

#: organ types that give where they press on a neighbour of their own spikelet, or on the rachis
PRESSING_TYPES = ("floret", "glume")
#: what a press group is: one spikelet, or one side of the ear (:func:`press_groups`)
PRESS_SCOPES = ("spikelet", "side")
#: press group of the rachis: florets and glumes of every spikelet press on it, and it never gives
ANVIL = -2

_ROUNDS = 40
#: an organ is elongated (its long axis is defined) when its largest second moment is this many times the next
_ELONGATED = 2.0


def press_groups(types: NDArray[np.str_], spikelets: NDArray[np.int64], scope: str = "side") -> NDArray[np.int64]:
    """(k,) int64 press group of every organ.

    Florets and glumes press on the others of their group: with ``scope="side"`` (the default) a
    group is one side of the ear, the spikelets of one orthostichy (every other node, with the
    rachis rolling 180 degrees per node), which imbricate and press on each other, and the
    terminal spikelet (the highest index) is a group of its own; with ``scope="spikelet"`` a
    group is one spikelet, and neighbouring spikelets turn apart rigidly. The rachis is :data:`ANVIL`: every
    group presses on it and it never gives. Other organs get -1: they never press.
    """
    if scope not in PRESS_SCOPES:
        raise ValueError(f"press scope {scope!r}: expected one of {', '.join(PRESS_SCOPES)}")
    groups = spikelets
    if scope == "side" and len(spikelets) and spikelets.max() >= 0:
        terminal = spikelets.max()
        groups = np.where(spikelets == terminal, 2, spikelets % 2)
    groups = np.where(np.isin(types, PRESSING_TYPES) & (spikelets >= 0), groups, -1)
    return np.where(types == "rachis", ANVIL, groups).astype(np.int64)


def presses(groups: NDArray[np.int64], a: NDArray[np.int64], b: NDArray[np.int64]) -> NDArray[np.bool_]:
    """Whether organs ``a`` and ``b`` (arrays of indices) press on each other instead of turning apart."""
    ga, gb = groups[a], groups[b]
    return ((ga == gb) & (ga >= 0)) | ((ga == ANVIL) & (gb >= 0)) | ((gb == ANVIL) & (ga >= 0))


def _long_axis(centred: NDArray[np.float64]) -> NDArray[np.float64] | None:
    """(3,) unit principal axis of an elongated point set (given centred on its centroid), None when it
    is not clearly elongated."""
    values, vectors = np.linalg.eigh(centred.T @ centred)
    return vectors[:, -1] if values[2] >= _ELONGATED * values[1] else None


def _inside_box(points, low, high):
    return np.all((points >= low) & (points <= high), axis=1)


def _shape(points: NDArray[np.float64]) -> tuple:
    """What :func:`contact_plane` needs of one organ, computed once per organ and round: its (p, 3)
    points, (3,) centroid, long axis (or None) and (3,), (3,) bounding box."""
    centroid = points.mean(axis=0)
    return points, centroid, _long_axis(points - centroid), points.min(axis=0), points.max(axis=0)


def contact_plane(points_a: NDArray[np.float64], points_b: NDArray[np.float64], gap: float) -> tuple[NDArray[np.float64], float]:
    """The contact plane ``n . x = c`` of two organs that overlap (steps 1 and 2 of the module notes).

    Parameters
    ----------
    points_a, points_b : (p, 3), (q, 3) float64
        The two organs' vertices.
    gap : float
        Margin of the local overlap boxes, mm.

    Returns
    -------
    normal : (3,) float64
        Unit direction from ``a`` towards ``b``.
    offset : float
        ``c``.
    """
    return _plane(_shape(points_a), _shape(points_b), gap)


def _plane(shape_a: tuple, shape_b: tuple, gap: float) -> tuple[NDArray[np.float64], float]:
    """:func:`contact_plane` of two organs' :func:`_shape`."""
    points_a, centroid_a, axis_a, low_a, high_a = shape_a
    points_b, centroid_b, axis_b, low_b, high_b = shape_b
    between = centroid_b - centroid_a
    normal = between
    if axis_a is not None and axis_b is not None:
        axis = axis_a + (1.0 if axis_a @ axis_b >= 0 else -1.0) * axis_b
        across = between - (between @ axis) * axis / (axis @ axis)
        if np.linalg.norm(across) > 0.1 * np.linalg.norm(between):
            normal = across
    norm = float(np.linalg.norm(normal))
    normal = normal / norm if norm > 0.0 else np.array([1.0, 0.0, 0.0])  # coincident centroids: any plane separates
    near_a = points_a[_inside_box(points_a, low_b - gap, high_b + gap)]
    near_b = points_b[_inside_box(points_b, low_a - gap, high_a + gap)]
    near_a = near_a if len(near_a) else points_a
    near_b = near_b if len(near_b) else points_b
    return normal, 0.5 * (float((near_a @ normal).max()) + float((near_b @ normal).min()))


def _project(points: NDArray[np.float64], normals: NDArray[np.float64], limits: NDArray[np.float64],
             tolerance: float) -> None:
    """Move ``points`` (p, 3) in place into every half-space ``normals[j] . x <= limits[j]`` (alternating
    projections, until all hold within ``tolerance`` or the rounds run out: the caller's exact test decides)."""
    for _ in range(_ROUNDS):
        for normal, limit in zip(normals, limits):
            excess = points @ normal - limit
            over = excess > 0
            points[over] -= excess[over, None] * normal
        if (points @ normals.T - limits).max() <= tolerance:
            return


def _intersecting_pressing(vertices, faces, face_organ, groups, parent) -> NDArray[np.int64]:
    """(P, 2) pressing organ pairs (a < b, not attached) whose meshes intersect (exact static test).

    Only the pairs that press (:func:`presses`) are examined: ``allowed=groups`` of
    :func:`spica.ccd.intersecting_groups` is that rule.
    """
    from spica.ccd import intersecting_groups

    if len(faces) == 0:
        return np.zeros((0, 2), dtype=np.int64)
    return intersecting_groups(vertices, faces, face_organ, parent, allowed=groups, anvil=ANVIL)


def press_contacts(vertices: NDArray[np.floating], faces: NDArray[np.int64], vertex_organ: NDArray[np.int64],
                   groups: NDArray[np.int64], gap: float, *, parent: NDArray[np.int64] | None = None,
                   present: NDArray[np.bool_] | None = None,
                   max_rounds: int = 6) -> tuple[NDArray[np.float64], int, int]:
    """Press the organs of one frame that intersect others of their group (see the module notes).

    Only pairs that intersect (the exact static test of :mod:`spica.ccd`) are pressed; the test is
    repeated after pressing, since a flattened organ can reach a third one, until none is left.

    Parameters
    ----------
    vertices : (n, 3) float
    faces : (m, 3) int64
        Triangles over all organs.
    vertex_organ : (n,) int64
    groups : (k,) int64
        Press group of every organ (:func:`press_groups`): -1 for none, :data:`ANVIL` for organs
        that others press on but that never give.
    gap : float
        Slab left between pressed organs, mm (> 0).
    parent : (k,) int64, optional
        Organ each organ is attached to (-1 none): attached pairs are left as they are.
    present : (k,) bool, optional
        Organs that exist in this frame (absent ones never press).
    max_rounds : int
        Rounds of test and pressing.

    Returns
    -------
    vertices : (n, 3) float64
        The pressed frame.
    contacts : int
        Organ pairs pressed.
    unresolved : int
        Pairs of one group that still intersect (0 unless an organ is squeezed between
        neighbours whose half-spaces leave it no room).
    """
    out = np.array(vertices, dtype=np.float64)
    parent = np.full(len(groups), -1, dtype=np.int64) if parent is None else np.asarray(parent, dtype=np.int64)
    face_organ = vertex_organ[faces[:, 0]]
    pressing = (groups >= 0) | (groups == ANVIL)
    pressing = pressing if present is None else pressing & present
    chosen = pressing[face_organ]
    faces, face_organ = faces[chosen], face_organ[chosen]
    members = {}
    planes: dict[int, list] = {}
    pressed: set[tuple[int, int]] = set()
    for _ in range(max_rounds):
        pairs = _intersecting_pressing(out, faces, face_organ, groups, parent)
        if len(pairs) == 0:
            return out, len(pressed), 0
        shapes = {}  # of this round's organs, as they stand before this round's pressing
        for organ in np.unique(pairs).tolist():
            if organ not in members:
                members[organ] = np.flatnonzero(vertex_organ == organ)
            shapes[organ] = _shape(out[members[organ]])
        for a, b in pairs:
            a, b = (int(b), int(a)) if groups[a] == ANVIL else (int(a), int(b))
            normal, offset = _plane(shapes[a], shapes[b], gap)
            if groups[b] == ANVIL:  # only a gives: the plane just clears all of b
                offset = float((shapes[b][0] @ normal).min()) - gap / 2
            else:
                planes.setdefault(b, []).append((-normal, -(offset + gap / 2)))
            planes.setdefault(a, []).append((normal, offset - gap / 2))
            pressed.add((a, b))
        for organ in {int(o) for o in pairs.ravel()} - {int(o) for o in np.flatnonzero(groups == ANVIL)}:
            normals = np.array([n for n, _ in planes[organ]])
            limits = np.array([c for _, c in planes[organ]])
            points = out[members[organ]]
            _project(points, normals, limits, gap / 4)
            out[members[organ]] = points
    return out, len(pressed), len(_intersecting_pressing(out, faces, face_organ, groups, parent))
