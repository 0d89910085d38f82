"""Static triangle-triangle intersection, independent of the continuous collision code.

Two closed triangles meet exactly when an edge of one meets the other (the intersection
is convex; each of its extreme points lies on an edge of one triangle and inside the
other). A segment meets a triangle when its end points are not strictly on one side of
the triangle's plane and the line through it passes the three edges on one side
(``orient3d(q0, q1, a, b)`` and its two siblings not of mixed strict signs); a segment
lying in the plane is tested in 2D, dropping the normal's largest axis.

Predicates are evaluated in float64 with a forward error bound (Shewchuk's orient3d /
orient2d bounds, ``|det| > 1e-15 * permanent``, for |coordinates| well inside the float
range); a pair where any needed sign is uncertain is decided exactly in rational
arithmetic by the separating-axis test of :mod:`spica.ccd.exact`. The answer is exact for
non-degenerate triangles. Pairs of triangles are first paired by their boxes in
:mod:`spica.ccd.broad_phase`: by group boxes and sweep when faces belong to groups (organs:
pairs inside one never enumerated, 4-5x faster on the ear), else in the time-stamped hash
grid; both give the same pairs.
"""

from __future__ import annotations

from fractions import Fraction

import numba
import numpy as np

from spica.ccd.broad_phase import HashGrid, sweep_pairs
from spica.ccd.exact import triangles_intersect

__all__ = ["triangle_pairs_intersect", "intersecting_triangle_pairs"]

_UNCERTAIN = 2
_ORIENT3D_BOUND = 1e-15
_ORIENT2D_BOUND = 1e-15

_jit = numba.njit(cache=True, nogil=True)


@numba.njit
def _orient3d(a, b, c, d):
    """Sign of det[b - a, c - a, d - a] (-1, 0, 1), or 2 when rounding could flip it."""
    bx, by, bz = b[0] - a[0], b[1] - a[1], b[2] - a[2]
    cx, cy, cz = c[0] - a[0], c[1] - a[1], c[2] - a[2]
    dx, dy, dz = d[0] - a[0], d[1] - a[1], d[2] - a[2]
    m1 = cy * dz - cz * dy
    m2 = cz * dx - cx * dz
    m3 = cx * dy - cy * dx
    det = bx * m1 + by * m2 + bz * m3
    permanent = (abs(bx) * (abs(cy * dz) + abs(cz * dy)) + abs(by) * (abs(cz * dx) + abs(cx * dz))
                 + abs(bz) * (abs(cx * dy) + abs(cy * dx)))
    if abs(det) > _ORIENT3D_BOUND * permanent:
        return 1 if det > 0 else -1
    if permanent == 0.0:
        return 0  # a difference vector is exactly zero (or the products vanish): det is exactly 0
    return _UNCERTAIN


@numba.njit
def _orient2d(a, b, c, i, j):
    """Sign of the 2D orientation of a, b, c in coordinates (i, j), or 2 when uncertain."""
    l1 = (b[i] - a[i]) * (c[j] - a[j])
    l2 = (b[j] - a[j]) * (c[i] - a[i])
    det = l1 - l2
    if abs(det) > _ORIENT2D_BOUND * (abs(l1) + abs(l2)):
        return 1 if det > 0 else -1
    if l1 == 0.0 and l2 == 0.0:
        return 0
    return _UNCERTAIN


@numba.njit
def _mixed(s1, s2, s3):
    return (s1 > 0 or s2 > 0 or s3 > 0) and (s1 < 0 or s2 < 0 or s3 < 0)


@numba.njit
def _on_collinear_segment(p, q, x, i, j):
    return (min(p[i], q[i]) <= x[i] <= max(p[i], q[i])) and (min(p[j], q[j]) <= x[j] <= max(p[j], q[j]))


@numba.njit
def _segments_meet_2d(p, q, r, s, i, j):
    """Closed segments pq and rs in coordinates (i, j): 1, 0 or 2 (uncertain)."""
    d1 = _orient2d(p, q, r, i, j)
    d2 = _orient2d(p, q, s, i, j)
    d3 = _orient2d(r, s, p, i, j)
    d4 = _orient2d(r, s, q, i, j)
    if d1 == _UNCERTAIN or d2 == _UNCERTAIN or d3 == _UNCERTAIN or d4 == _UNCERTAIN:
        return _UNCERTAIN
    if d1 * d2 < 0 and d3 * d4 < 0:
        return 1
    if (d1 == 0 and _on_collinear_segment(p, q, r, i, j)) or (d2 == 0 and _on_collinear_segment(p, q, s, i, j)):
        return 1
    if (d3 == 0 and _on_collinear_segment(r, s, p, i, j)) or (d4 == 0 and _on_collinear_segment(r, s, q, i, j)):
        return 1
    return 0


@numba.njit
def _inside_2d(x, a, b, c, i, j):
    s1 = _orient2d(a, b, x, i, j)
    s2 = _orient2d(b, c, x, i, j)
    s3 = _orient2d(c, a, x, i, j)
    if s1 == _UNCERTAIN or s2 == _UNCERTAIN or s3 == _UNCERTAIN:
        return _UNCERTAIN
    return 0 if _mixed(s1, s2, s3) else 1


@numba.njit
def _segment_triangle(q0, q1, a, b, c):
    """Closed segment against closed triangle: 1 meet, 0 apart, 2 uncertain."""
    s0 = _orient3d(a, b, c, q0)
    s1 = _orient3d(a, b, c, q1)
    if s0 == _UNCERTAIN or s1 == _UNCERTAIN:
        return _UNCERTAIN
    if s0 * s1 > 0:
        return 0
    if s0 != 0 or s1 != 0:
        o1 = _orient3d(q0, q1, a, b)
        o2 = _orient3d(q0, q1, b, c)
        o3 = _orient3d(q0, q1, c, a)
        if o1 == _UNCERTAIN or o2 == _UNCERTAIN or o3 == _UNCERTAIN:
            return _UNCERTAIN
        return 0 if _mixed(o1, o2, o3) else 1
    # coplanar: 2D test in the plane of the two largest normal components
    nx = (b[1] - a[1]) * (c[2] - a[2]) - (b[2] - a[2]) * (c[1] - a[1])
    ny = (b[2] - a[2]) * (c[0] - a[0]) - (b[0] - a[0]) * (c[2] - a[2])
    nz = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
    ax, ay, az = abs(nx), abs(ny), abs(nz)
    if ax == 0.0 and ay == 0.0 and az == 0.0:
        return _UNCERTAIN  # zero-area triangle: let the exact test decide
    if ax >= ay and ax >= az:
        i, j = 1, 2
    elif ay >= az:
        i, j = 2, 0
    else:
        i, j = 0, 1
    uncertain = False
    for r in (_inside_2d(q0, a, b, c, i, j), _segments_meet_2d(q0, q1, a, b, i, j),
              _segments_meet_2d(q0, q1, b, c, i, j), _segments_meet_2d(q0, q1, c, a, i, j)):
        if r == 1:
            return 1
        if r == _UNCERTAIN:
            uncertain = True
    return _UNCERTAIN if uncertain else 0


@numba.njit
def _triangle_pair(p0, p1, p2, q0, q1, q2):
    uncertain = False
    for r in (_segment_triangle(p0, p1, q0, q1, q2), _segment_triangle(p1, p2, q0, q1, q2),
              _segment_triangle(p2, p0, q0, q1, q2), _segment_triangle(q0, q1, p0, p1, p2),
              _segment_triangle(q1, q2, p0, p1, p2), _segment_triangle(q2, q0, p0, p1, p2)):
        if r == 1:
            return 1
        if r == _UNCERTAIN:
            uncertain = True
    return _UNCERTAIN if uncertain else 0


@_jit
def _pairs_kernel(vertices, faces, pairs, status):
    for k in range(pairs.shape[0]):
        f = faces[pairs[k, 0]]
        g = faces[pairs[k, 1]]
        status[k] = _triangle_pair(vertices[f[0]], vertices[f[1]], vertices[f[2]],
                                   vertices[g[0]], vertices[g[1]], vertices[g[2]])


def triangle_pairs_intersect(vertices, faces, pairs, *, return_uncertain=False):
    """Exact intersection test of triangle pairs of one mesh.

    Parameters
    ----------
    vertices : (n, 3) float64
    faces : (m, 3) int
    pairs : (P, 2) int
        Face index pairs.
    return_uncertain : bool, default False
        Also return which pairs the float filter could not decide (decided exactly).

    Returns
    -------
    (P,) bool
        True where the closed triangles share a point. Also ``(P,) bool`` uncertain if asked.
    """
    vertices = np.ascontiguousarray(vertices, dtype=np.float64)
    faces = np.ascontiguousarray(faces, dtype=np.int64)
    pairs = np.ascontiguousarray(np.asarray(pairs, dtype=np.int64).reshape(-1, 2))
    status = np.zeros(len(pairs), dtype=np.int8)
    if len(pairs):
        _pairs_kernel(vertices, faces, pairs, status)
    uncertain = status == _UNCERTAIN
    for k in np.nonzero(uncertain)[0]:
        first = [[Fraction(float(x)) for x in vertices[v]] for v in faces[pairs[k, 0]]]
        second = [[Fraction(float(x)) for x in vertices[v]] for v in faces[pairs[k, 1]]]
        status[k] = triangles_intersect(first, second)
    hit = status == 1
    return (hit, uncertain) if return_uncertain else hit


def intersecting_triangle_pairs(vertices, faces, face_groups, group_parent, *, grid=None) -> np.ndarray:
    """Pairs of faces in different, non-attached groups that intersect (static).

    Parameters
    ----------
    vertices : (n, 3) float64
    faces : (m, 3) int64
        Only the faces to test (e.g. of present organs).
    face_groups : (m,) int64
        Group (organ) of each face, -1 for none.
    group_parent : (k,) int64
        Parent group of each group, -1 for none; parent-child pairs are skipped.
    grid : HashGrid, optional
        Reused between calls (its time stamps spare a clearing pass); used when no face has
        a group (with groups the group-box sweep pairs the boxes).

    Returns
    -------
    (P, 2) int64
        Face index pairs ``(f, g)`` with ``f < g``, sorted.
    """
    vertices = np.ascontiguousarray(vertices, dtype=np.float64)
    faces = np.ascontiguousarray(faces, dtype=np.int64)
    if len(faces) == 0:
        return np.zeros((0, 2), dtype=np.int64)
    corners = vertices[faces]
    lower = np.ascontiguousarray(corners.min(axis=1))
    upper = np.ascontiguousarray(corners.max(axis=1))
    face_groups = np.ascontiguousarray(face_groups, dtype=np.int64)
    group_parent = np.ascontiguousarray(group_parent, dtype=np.int64)
    if face_groups.max(initial=-1) >= 0:
        candidates = sweep_pairs(lower, upper, faces, face_groups, group_parent=group_parent)
    else:
        grid = grid if grid is not None else HashGrid()
        candidates = grid.pairs(lower, upper, faces, face_groups, group_parent=group_parent)
    hits = candidates[triangle_pairs_intersect(vertices, faces, candidates)]
    hits = np.sort(hits, axis=1)
    return hits[np.lexsort((hits[:, 1], hits[:, 0]))] if len(hits) else hits
