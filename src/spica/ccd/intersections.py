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
pairs inside one never enumerated, which is faster on an ear), else in the time-stamped hash
grid; both give the same pairs.

:func:`intersecting_groups` answers the coarser question of which groups intersect (the
pressing stage's), by the same predicate without listing face pairs: each overlapping group-box
pair is examined on the faces that meet the intersection of the two boxes; a separating plane
(GJK on their vertices, proven with forward error bounds on the dot products) settles it as apart,
else its faces are swept and tested at once up to the first sure hit, and only a pair without one
has its uncertain face pairs decided exactly. On the ear's pressing questions it is much faster
than :func:`intersecting_triangle_pairs` (``python -m benchmarks press`` compares them).
"""

from __future__ import annotations

from fractions import Fraction

import numba
import numpy as np

from spica.ccd.broad_phase import HashGrid, sweep_pairs
from spica.ccd.broad_phase.boxes import (boxes_overlap, elements_meeting, group_boxes, group_lists, grown_rows,
                                         run_boxes, sort_by_key)
from spica.ccd.exact import folded_over_edge, segment_meets_triangle, triangles_intersect

__all__ = ["triangle_pairs_intersect", "intersecting_triangle_pairs", "intersecting_groups",
           "self_intersecting_faces"]

_UNCERTAIN = 2
_ORIENT3D_BOUND = 1e-15
_ORIENT2D_BOUND = 1e-15
#: relative bound of a degree-4 expression of coordinate differences (two products of dot products)
_LAGRANGE_BOUND = 1e-14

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


@numba.njit(inline="always")
def _orient3d_at(points, a, b, c, d):
    """:func:`_orient3d` of the rows ``a, b, c, d`` of ``points``, read in place (no row views)."""
    bx, by, bz = points[b, 0] - points[a, 0], points[b, 1] - points[a, 1], points[b, 2] - points[a, 2]
    cx, cy, cz = points[c, 0] - points[a, 0], points[c, 1] - points[a, 1], points[c, 2] - points[a, 2]
    dx, dy, dz = points[d, 0] - points[a, 0], points[d, 1] - points[a, 1], points[d, 2] - points[a, 2]
    m1 = cy * dz - cz * dy
    m2 = cz * dx - cx * dz
    m3 = cx * dy - cy * dx
    det = bx * m1 + by * m2 + bz * m3
    permanent = (abs(bx) * (abs(cy * dz) + abs(cz * dy)) + abs(by) * (abs(cz * dx) + abs(cx * dz))
                 + abs(bz) * (abs(cx * dy) + abs(cy * dx)))
    if abs(det) > _ORIENT3D_BOUND * permanent:
        return 1 if det > 0 else -1
    if permanent == 0.0:
        return 0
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


#: corner counts and "no third corner" as np.int64 values, not literals: numba compiles _proven_apart
#: and _corners once, not once for each literal they are called with
_TRIANGLE, _SEGMENT, _NO_CORNER = np.int64(3), np.int64(2), np.int64(-1)


@numba.njit
def _self_face_pair(vertices, faces, a, b):
    """Faces ``a`` and ``b`` of one organ: 1 when they cross, 0 when they do not, 2 when the float
    filter cannot tell (decided exactly by the caller). Faces that share corners are not a crossing
    for what they share (see :func:`self_intersecting_faces`): sharing one vertex, they cross when
    the edge of either opposite the shared vertex meets the other; sharing an edge, when they lie in
    one plane (then 2: whether they fold onto each other is decided exactly)."""
    fa, fb = faces[a], faces[b]
    shared = 0
    for p in range(3):
        for q in range(3):
            if fa[p] == fb[q]:
                shared += 1
    if shared == 0:
        if _beside_plane(vertices[fa[0]], vertices[fa[1]], vertices[fa[2]],
                         vertices[fb[0]], vertices[fb[1]], vertices[fb[2]]):
            return 0
        result = _triangle_pair(vertices[fa[0]], vertices[fa[1]], vertices[fa[2]],
                                vertices[fb[0]], vertices[fb[1]], vertices[fb[2]])
        if result == _UNCERTAIN and _proven_apart(_corners(vertices, fa[0], fa[1], fa[2], np.empty((3, 3))), _TRIANGLE,
                                                  _corners(vertices, fb[0], fb[1], fb[2], np.empty((3, 3))), _TRIANGLE):
            return 0
        return result
    if shared >= 3:
        return 1  # the same triangle twice
    # the corners of a not in b (a0, a1) and of b not in a (b0, b1); sharing an edge, only a0 and b0
    a0 = a1 = b0 = b1 = _NO_CORNER
    for p in range(3):
        if fa[p] != fb[0] and fa[p] != fb[1] and fa[p] != fb[2]:
            if a0 < 0:
                a0 = fa[p]
            else:
                a1 = fa[p]
        if fb[p] != fa[0] and fb[p] != fa[1] and fb[p] != fa[2]:
            if b0 < 0:
                b0 = fb[p]
            else:
                b1 = fb[p]
    if shared == 1:
        # a's own corners strictly on one side of b's plane (or b's of a's): a meets that plane at the
        # shared vertex only, so it meets b nowhere else (the common case on a smooth surface)
        s0 = _orient3d_at(vertices, fb[0], fb[1], fb[2], a0)
        if s0 != 0 and s0 != _UNCERTAIN and s0 == _orient3d_at(vertices, fb[0], fb[1], fb[2], a1):
            return 0
        s0 = _orient3d_at(vertices, fa[0], fa[1], fa[2], b0)
        if s0 != 0 and s0 != _UNCERTAIN and s0 == _orient3d_at(vertices, fa[0], fa[1], fa[2], b1):
            return 0
        first = _segment_triangle(vertices[a0], vertices[a1], vertices[fb[0]], vertices[fb[1]], vertices[fb[2]])
        if first == 1:
            return 1
        if first == _UNCERTAIN and _proven_apart(_corners(vertices, a0, a1, _NO_CORNER, np.empty((3, 3))), _SEGMENT,
                                                 _corners(vertices, fb[0], fb[1], fb[2], np.empty((3, 3))), _TRIANGLE):
            first = 0
        second = _segment_triangle(vertices[b0], vertices[b1], vertices[fa[0]], vertices[fa[1]], vertices[fa[2]])
        if second == 1:
            return 1
        if second == _UNCERTAIN and _proven_apart(_corners(vertices, b0, b1, _NO_CORNER, np.empty((3, 3))), _SEGMENT,
                                                  _corners(vertices, fa[0], fa[1], fa[2], np.empty((3, 3))), _TRIANGLE):
            second = 0
        return _UNCERTAIN if (first == _UNCERTAIN or second == _UNCERTAIN) else 0
    # one shared edge (u, w): apart unless the four corners lie in one plane
    u = -1
    w = -1
    for p in range(3):
        if fa[p] != a0:
            if u < 0:
                u = fa[p]
            else:
                w = fa[p]
    side = _orient3d(vertices[u], vertices[w], vertices[a0], vertices[b0])
    if side == 1 or side == -1:
        return 0
    return 0 if _opposite_sides(vertices[u], vertices[w], vertices[a0], vertices[b0]) else _UNCERTAIN


@numba.njit
def _beside_plane(a, b, c, p, q, r):
    """True when p, q and r lie surely strictly on one side of the plane of a, b, c (then the
    triangles are apart: a shortcut before the six edge tests)."""
    s1 = _orient3d(a, b, c, p)
    if s1 == 0 or s1 == _UNCERTAIN:
        return False
    return _orient3d(a, b, c, q) == s1 and _orient3d(a, b, c, r) == s1


@numba.njit
def _opposite_sides(u, w, x, y):
    """True when surely ``((w - u) x (x - u)) . ((w - u) x (y - u)) < 0``: x and y on opposite sides of
    the line uw, seen across it, so the triangles (u, w, x) and (u, w, y) cannot lie folded onto each
    other whatever their dihedral angle. Lagrange's identity gives the product as
    ``|e|^2 (p . q) - (e . p)(e . q)`` (``e = w - u``, ``p = x - u``, ``q = y - u``), evaluated in
    float64 with a forward error bound on the sums of the absolute monomials."""
    ee = 0.0
    pq = 0.0
    ep = 0.0
    eq = 0.0
    ee_abs = 0.0
    pq_abs = 0.0
    ep_abs = 0.0
    eq_abs = 0.0
    for d in range(3):
        e, p, q = w[d] - u[d], x[d] - u[d], y[d] - u[d]
        ee += e * e
        pq += p * q
        ep += e * p
        eq += e * q
        ee_abs += e * e
        pq_abs += abs(p * q)
        ep_abs += abs(e * p)
        eq_abs += abs(e * q)
    product = ee * pq - ep * eq
    return product < -_LAGRANGE_BOUND * (ee_abs * pq_abs + ep_abs * eq_abs)


@numba.njit
def _cross_into(u, v, out):
    out[0] = u[1] * v[2] - u[2] * v[1]
    out[1] = u[2] * v[0] - u[0] * v[2]
    out[2] = u[0] * v[1] - u[1] * v[0]


@numba.njit
def _split_by(axis, points_a, na, points_b, nb):
    """:func:`_separates` along ``axis`` or against it."""
    if _separates(axis, points_a, na, points_b, nb):
        return True
    for d in range(3):
        axis[d] = -axis[d]
    found = _separates(axis, points_a, na, points_b, nb)
    for d in range(3):
        axis[d] = -axis[d]
    return found


@numba.njit
def _proven_apart(points_a, na, points_b, nb):
    """True when a plane provably separates the segment or triangle ``points_a[:na]`` (na = 2 or 3)
    from the triangle ``points_b[:nb]`` (nb = 3): the axes of the separating axis theorem (normals,
    edge cross products, in-plane edge normals), each computed in float64 and proven by
    :func:`_separates` either way (any direction may serve, only its proof must hold). The filter for
    (nearly) coplanar pairs, where the orientation signs are uncertain."""
    edges_a = np.empty((3, 3))
    edges_b = np.empty((3, 3))
    for i in range(na):
        for d in range(3):
            edges_a[i, d] = points_a[(i + 1) % na, d] - points_a[i, d]
    for i in range(nb):
        for d in range(3):
            edges_b[i, d] = points_b[(i + 1) % nb, d] - points_b[i, d]
    ea = na if na == 3 else 1
    normal_a = np.zeros(3)
    normal_b = np.empty(3)
    axis = np.empty(3)
    if na == 3:
        _cross_into(edges_a[0], edges_a[1], normal_a)
    _cross_into(edges_b[0], edges_b[1], normal_b)
    if na == 3 and _split_by(normal_a, points_a, na, points_b, nb):
        return True
    if _split_by(normal_b, points_a, na, points_b, nb):
        return True
    for i in range(ea):
        for j in range(nb):
            _cross_into(edges_a[i], edges_b[j], axis)
            if _split_by(axis, points_a, na, points_b, nb):
                return True
    for j in range(nb):
        _cross_into(normal_b, edges_b[j], axis)
        if _split_by(axis, points_a, na, points_b, nb):
            return True
    for i in range(ea):
        _cross_into(normal_b, edges_a[i], axis)
        if _split_by(axis, points_a, na, points_b, nb):
            return True
        if na == 3:
            _cross_into(normal_a, edges_a[i], axis)
            if _split_by(axis, points_a, na, points_b, nb):
                return True
    return False


@numba.njit
def _corners(vertices, i, j, k, out):
    for d in range(3):
        out[0, d] = vertices[i, d]
        out[1, d] = vertices[j, d]
        if k >= 0:
            out[2, d] = vertices[k, d]
    return out


@_jit
def _with_row(rows, count, g, a, b):
    """``rows`` (grown when full) with ``(g, min(a, b), max(a, b))`` as its row ``count``."""
    if count == rows.shape[0]:
        rows = grown_rows(rows, count)
    rows[count, 0], rows[count, 1], rows[count, 2] = g, min(a, b), max(a, b)
    return rows


@_jit
def _self_kernel(vertices, faces, lower, upper, start, order, moved, first_only):
    """Crossing face pairs of each group (rows (group, f, g), f < g) and the pairs the float filter
    left undecided (same rows): per group, its faces sorted by box along the group box's longest
    side and swept; a pair is tested when the boxes (closed) overlap and one face is ``moved``.
    With ``first_only`` a group's sweep stops at its first sure crossing."""
    k = start.shape[0] - 2
    m = faces.shape[0]
    items = np.empty(m, dtype=np.int64)
    keys = np.empty(m)
    hits = np.empty((64, 3), dtype=np.int64)
    uncertain = np.empty((64, 3), dtype=np.int64)
    n_hits = n_uncertain = np.int64(0)  # not literals: numba would compile _with_row for them too
    for g in range(k):
        n = start[g + 1] - start[g]
        if n < 2:
            continue
        axis = 0
        longest = -1.0
        for d in range(3):
            low = np.inf
            high = -np.inf
            for i in range(n):
                f = order[start[g] + i]
                low = min(low, lower[f, d])
                high = max(high, upper[f, d])
            if high - low > longest:
                longest = high - low
                axis = d
        for i in range(n):
            items[i] = order[start[g] + i]
            keys[i] = lower[items[i], axis]
        sort_by_key(keys, items, n)
        found = False
        for i in range(n):
            a = items[i]
            top = upper[a, axis]
            for j in range(i + 1, n):
                if keys[j] > top:
                    break
                b = items[j]
                if not (moved[a] or moved[b]) or not boxes_overlap(a, b, lower, upper, lower, upper):
                    continue
                result = _self_face_pair(vertices, faces, a, b)
                if result == 0:
                    continue
                if result == 1:
                    hits = _with_row(hits, n_hits, g, a, b)
                    n_hits += 1
                    if first_only:
                        found = True
                        break
                else:
                    uncertain = _with_row(uncertain, n_uncertain, g, a, b)
                    n_uncertain += 1
            if found:
                break
    return hits[:n_hits].copy(), uncertain[:n_uncertain].copy()


#: fraction of a cell that the grid of :func:`_self_kernel_moved` widens each query by (cell
#: coordinates are below 1e4 and rounded to 1e-12 of that: this is far above the rounding)
_CELL_MARGIN = 1e-6


@_jit
def _self_kernel_moved(vertices, faces, lower, upper, start, order, moved, first_only):
    """The rows of :func:`_self_kernel` when few faces moved: per group, its faces bucketed in a
    uniform grid by the corner of their box (cells the size of a mean face), and each moved face
    tested against the faces whose boxes (closed) overlap its own, found in the cells its box can
    reach; each pair once."""
    k = start.shape[0] - 2
    m = faces.shape[0]
    cell_of = np.empty(m, dtype=np.int64)
    cell_start = np.zeros(8 * m + 2, dtype=np.int64)
    cell_items = np.empty(m, dtype=np.int64)
    hits = np.empty((64, 3), dtype=np.int64)
    uncertain = np.empty((64, 3), dtype=np.int64)
    n_hits = n_uncertain = np.int64(0)  # not literals: numba would compile _with_row for them too
    origin, span, widest = np.empty(3), np.empty(3), np.empty(3)
    cells = np.empty(3, dtype=np.int64)
    for g in range(k):
        n = start[g + 1] - start[g]
        if n < 2:
            continue
        any_moved = False
        size = 0.0
        for d in range(3):
            origin[d] = np.inf
            widest[d] = 0.0
            span_high = -np.inf
            for i in range(n):
                f = order[start[g] + i]
                origin[d] = min(origin[d], lower[f, d])
                span_high = max(span_high, upper[f, d])
                widest[d] = max(widest[d], upper[f, d] - lower[f, d])
                any_moved = any_moved or moved[f]
                size += upper[f, d] - lower[f, d]
            span[d] = span_high - origin[d]
        if not any_moved:
            continue
        # cells of a mean face's extent, at most 8 n of them
        step = max(size / (3 * n), 1e-300)
        while (int(span[0] / step) + 1) * (int(span[1] / step) + 1) * (int(span[2] / step) + 1) > 8 * n:
            step *= 1.5
        for d in range(3):
            cells[d] = int(span[d] / step) + 1
        n_cells = cells[0] * cells[1] * cells[2]
        cell_start[:n_cells + 1] = 0
        for i in range(n):
            f = order[start[g] + i]
            c = 0
            for d in range(3):
                c = c * cells[d] + min(int((lower[f, d] - origin[d]) / step), cells[d] - 1)
            cell_of[i] = c
            cell_start[c + 1] += 1
        for c in range(n_cells):
            cell_start[c + 1] += cell_start[c]
        for i in range(n):
            c = cell_of[i]
            cell_items[cell_start[c]] = order[start[g] + i]
            cell_start[c] += 1
        for c in range(n_cells, 0, -1):
            cell_start[c] = cell_start[c - 1]
        cell_start[0] = 0
        found = False
        for i in range(n):
            a = order[start[g] + i]
            if not moved[a]:
                continue
            # a face b overlapping a's box has its lower corner in [lower_a - widest, upper_a] (widened
            # by a margin of a cell's width, against the rounding of the cell coordinates)
            x0 = min(max(int((lower[a, 0] - widest[0] - origin[0]) / step - _CELL_MARGIN), 0), cells[0] - 1)
            y0 = min(max(int((lower[a, 1] - widest[1] - origin[1]) / step - _CELL_MARGIN), 0), cells[1] - 1)
            z0 = min(max(int((lower[a, 2] - widest[2] - origin[2]) / step - _CELL_MARGIN), 0), cells[2] - 1)
            x1 = min(int((upper[a, 0] - origin[0]) / step + _CELL_MARGIN), cells[0] - 1)
            y1 = min(int((upper[a, 1] - origin[1]) / step + _CELL_MARGIN), cells[1] - 1)
            z1 = min(int((upper[a, 2] - origin[2]) / step + _CELL_MARGIN), cells[2] - 1)
            for x in range(x0, x1 + 1):
                for y in range(y0, y1 + 1):
                    base = (x * cells[1] + y) * cells[2]
                    for q in range(cell_start[base + z0], cell_start[base + z1 + 1]):
                        b = cell_items[q]
                        if b == a or (moved[b] and b < a) or not boxes_overlap(a, b, lower, upper, lower, upper):
                            continue
                        result = _self_face_pair(vertices, faces, a, b)
                        if result == 0:
                            continue
                        if result == 1:
                            hits = _with_row(hits, n_hits, g, a, b)
                            n_hits += 1
                            if first_only:
                                found = True
                                break
                        else:
                            uncertain = _with_row(uncertain, n_uncertain, g, a, b)
                            n_uncertain += 1
                    if found:
                        break
                if found:
                    break
            if found:
                break
    return hits[:n_hits].copy(), uncertain[:n_uncertain].copy()


def _self_pair_exact(vertices, faces, a: int, b: int) -> bool:
    """The exact answer of :func:`_self_face_pair` for one pair, in rational arithmetic."""
    first, second = [int(v) for v in faces[a]], [int(v) for v in faces[b]]
    shared = [v for v in first if v in second]

    def point(v):
        return [Fraction(float(x)) for x in vertices[v]]

    if not shared:
        return triangles_intersect([point(v) for v in first], [point(v) for v in second])
    if len(shared) >= 3:
        return True
    own_a = [v for v in first if v not in second]
    own_b = [v for v in second if v not in first]
    if len(shared) == 1:
        return (segment_meets_triangle([point(v) for v in own_a], [point(v) for v in second])
                or segment_meets_triangle([point(v) for v in own_b], [point(v) for v in first]))
    return folded_over_edge(point(shared[0]), point(shared[1]), point(own_a[0]), point(own_b[0]))


def self_intersecting_faces(vertices, faces, face_groups, n_groups: int, *, moved=None,
                            first_only: bool = False) -> np.ndarray:
    """Pairs of faces of one group (organ) that cross each other: the organ folds through itself.

    Two faces sharing no corner cross when the closed triangles share a point (the predicate of
    :func:`triangle_pairs_intersect`). Faces that share corners always meet there, and that is not
    a crossing; they cross when they meet beyond it: sharing one vertex ``v``, when the edge of
    either opposite ``v`` meets the other triangle (two triangles on ``v`` meet beyond ``v``
    exactly then: their common part is convex, holds ``v`` and, when larger, a segment from ``v``
    that ends on one of those edges); sharing an edge, when they lie in one plane on the same side
    of it (folded onto each other: :func:`spica.ccd.exact.folded_over_edge`); the same triangle
    twice always. Float predicates with forward error bounds decide most pairs; the others are
    decided exactly in rational arithmetic (:mod:`spica.ccd.exact`). Candidate pairs are those
    whose boxes (closed) overlap, by a sort and sweep per group: the answer is exact, not sampled.

    Parameters
    ----------
    vertices : (n, 3) float64
    faces : (m, 3) int64
        Only the faces to test.
    face_groups : (m,) int64
        Group of each face in ``0 .. n_groups - 1``; faces of group -1 are ignored.
    n_groups : int
    moved : (m,) bool, optional
        Only pairs with a face in ``moved`` are examined (the others are known not to cross,
        e.g. left as they were). Default: every pair.
    first_only : bool, default False
        One pair per crossing group is enough (the first found).

    Returns
    -------
    (P, 3) int64
        Rows ``(group, f, g)``, ``f < g`` (rows of ``faces``), sorted.
    """
    vertices = np.ascontiguousarray(vertices, dtype=np.float64)
    faces = np.ascontiguousarray(np.asarray(faces, dtype=np.int64).reshape(-1, 3))
    face_groups = np.ascontiguousarray(face_groups, dtype=np.int64)
    if face_groups.shape != (len(faces),):
        raise ValueError(f"face_groups: ({len(faces)},) expected, got {face_groups.shape}")
    moved = (np.ones(len(faces), dtype=np.bool_) if moved is None
             else np.ascontiguousarray(moved, dtype=np.bool_))
    if len(faces) == 0 or n_groups == 0:
        return np.zeros((0, 3), dtype=np.int64)
    lower, upper = _face_boxes(vertices, faces)
    start, order = group_lists(face_groups, int(n_groups))
    if moved.all():
        hits, uncertain = _self_kernel(vertices, faces, lower, upper, start, order, moved, bool(first_only))
    else:  # only pairs with a moved face: found from the moved faces
        hits, uncertain = _self_kernel_moved(vertices, faces, lower, upper, start, order, moved, bool(first_only))
    if first_only:
        uncertain = uncertain[~np.isin(uncertain[:, 0], hits[:, 0])]
    decided = []
    for group, a, b in uncertain:
        if first_only and decided and decided[-1][0] == group:
            continue
        if _self_pair_exact(vertices, faces, a, b):
            decided.append((group, a, b))
    rows = np.concatenate([hits, np.array(decided, dtype=np.int64).reshape(-1, 3)])
    return rows[np.lexsort((rows[:, 2], rows[:, 1], rows[:, 0]))] if len(rows) else rows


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


# ---------------------------------------------------------------------------------------------
# Which groups intersect: group-box pairs, a separating-plane certificate, early exit
# ---------------------------------------------------------------------------------------------

#: relative rounding bound of a three-term dot product evaluated in float64 with its bound added
#: (gamma_3 = 3.3e-16 for the dot product, 1.1e-16 for adding the bound; 1e-15 covers both)
_DOT_BOUND = 1e-15
#: absolute term covering underflow of the products (far below any mesh coordinate's rounding)
_DOT_TINY = 1e-290
_GJK_ITERATIONS = 48


@_jit
def _face_boxes(vertices, faces):
    lower = np.empty((faces.shape[0], 3))
    upper = np.empty((faces.shape[0], 3))
    for f in range(faces.shape[0]):
        for d in range(3):
            a, b, c = vertices[faces[f, 0], d], vertices[faces[f, 1], d], vertices[faces[f, 2], d]
            lower[f, d] = min(a, b, c)
            upper[f, d] = max(a, b, c)
    return lower, upper


@_jit
def _group_box_pairs(lower, upper, face_groups, group_parent):
    """Group lists and boxes, and the (g, h) pairs, g < h, of non-empty, not attached groups
    whose boxes overlap (closed boxes)."""
    k = group_parent.shape[0]
    start, order = group_lists(face_groups, k)
    box_lower, box_upper, sides = group_boxes(lower, upper, start, order, k)
    pairs = np.empty((1024, 2), dtype=np.int64)
    count = 0
    for g in range(k):
        if start[g + 1] == start[g]:
            continue
        for h in range(g + 1, k):
            if start[h + 1] == start[h] or group_parent[g] == h or group_parent[h] == g:
                continue
            if not boxes_overlap(g, h, box_lower, box_upper, box_lower, box_upper):
                continue
            if count == pairs.shape[0]:
                pairs = grown_rows(pairs, count)
            pairs[count, 0] = g
            pairs[count, 1] = h
            count += 1
    return start, order, box_lower, box_upper, sides, pairs[:count].copy()


@numba.njit
def _gather_points(vertices, faces, faces_list, n, stamps, stamp, points):
    """Distinct vertices of faces_list[:n] into points (returns their count)."""
    count = 0
    for i in range(n):
        f = faces_list[i]
        for q in range(3):
            v = faces[f, q]
            if stamps[v] != stamp:
                stamps[v] = stamp
                for d in range(3):
                    points[count, d] = vertices[v, d]
                count += 1
    return count


@numba.njit
def _separates(direction, points_a, na, points_b, nb):
    """True when ``direction . a < direction . b`` provably holds for every a and b (float
    evaluation with a forward error bound on each dot product): then the convex hulls, and so
    any triangles on these vertices, are disjoint."""
    for d in range(3):
        if not np.isfinite(direction[d]):
            return False
    high = -np.inf
    for i in range(na):
        s = 0.0
        value = 0.0
        for d in range(3):
            product = direction[d] * points_a[i, d]
            value += product
            s += abs(product)
        value = value + (_DOT_BOUND * s + _DOT_TINY)
        if value != value:
            return False
        if value > high:
            high = value
    low = np.inf
    for j in range(nb):
        s = 0.0
        value = 0.0
        for d in range(3):
            product = direction[d] * points_b[j, d]
            value += product
            s += abs(product)
        value = value - (_DOT_BOUND * s + _DOT_TINY)
        if value != value:
            return False
        if value < low:
            low = value
    return high < low


@numba.njit
def _closest_on_simplex(simplex, size, out_point, out_simplex):
    """Point of the convex hull of simplex[:size] (size <= 4) closest to the origin, by trying every
    face (affine hull solved by its Gram system, kept when its barycentric weights are all positive);
    the face's vertices are written to out_simplex. Returns the face's size (0 when none is
    solvable: a degenerate simplex)."""
    best = np.inf
    best_mask = 0
    weights = np.empty(4)
    best_weights = np.empty(4)
    gram = np.empty((3, 3))
    rhs = np.empty(3)
    members = np.empty(4, dtype=np.int64)
    for mask in range(1, 1 << size):
        m = 0
        for i in range(size):
            if mask & (1 << i):
                members[m] = i
                m += 1
        p0 = members[0]
        if m == 1:
            weights[0] = 1.0
        else:
            # minimise |p0 + sum_j t_j (p_j - p0)|: G t = -(e_j . p0)
            for i in range(m - 1):
                for j in range(m - 1):
                    s = 0.0
                    for d in range(3):
                        s += (simplex[members[i + 1], d] - simplex[p0, d]) * (simplex[members[j + 1], d] - simplex[p0, d])
                    gram[i, j] = s
                s = 0.0
                for d in range(3):
                    s -= (simplex[members[i + 1], d] - simplex[p0, d]) * simplex[p0, d]
                rhs[i] = s
            n = m - 1
            # Gaussian elimination with partial pivoting on the n x n system
            singular = False
            for c in range(n):
                pivot = c
                for r in range(c + 1, n):
                    if abs(gram[r, c]) > abs(gram[pivot, c]):
                        pivot = r
                if abs(gram[pivot, c]) <= 1e-300:
                    singular = True
                    break
                if pivot != c:
                    for j in range(n):
                        gram[c, j], gram[pivot, j] = gram[pivot, j], gram[c, j]
                    rhs[c], rhs[pivot] = rhs[pivot], rhs[c]
                for r in range(c + 1, n):
                    factor = gram[r, c] / gram[c, c]
                    for j in range(c, n):
                        gram[r, j] -= factor * gram[c, j]
                    rhs[r] -= factor * rhs[c]
            if singular:
                continue
            for c in range(n - 1, -1, -1):
                s = rhs[c]
                for j in range(c + 1, n):
                    s -= gram[c, j] * weights[j + 1]
                weights[c + 1] = s / gram[c, c]
            total = 0.0
            for j in range(1, m):
                total += weights[j]
            weights[0] = 1.0 - total
            positive = True
            for j in range(m):
                if not weights[j] > 0.0:
                    positive = False
            if not positive:
                continue
        norm = 0.0
        for d in range(3):
            x = 0.0
            for j in range(m):
                x += weights[j] * simplex[members[j], d]
            norm += x * x
        if norm < best:
            best = norm
            best_mask = mask
            for j in range(m):
                best_weights[j] = weights[j]
    if best_mask == 0:
        return 0
    m = 0
    for d in range(3):
        out_point[d] = 0.0
    for i in range(size):
        if best_mask & (1 << i):
            for d in range(3):
                out_simplex[m, d] = simplex[i, d]
                out_point[d] += best_weights[m] * simplex[i, d]
            m += 1
    return m


@numba.njit
def _separated(points_a, na, points_b, nb, directions, g, h):
    """Look for a plane separating the two point sets (GJK on the Minkowski difference B - A, whose
    closest point to the origin is the best direction) and prove it with :func:`_separates`. False
    means no proof was found (the sets may still be disjoint): the caller tests the triangles.

    ``directions`` ((k, k, 3), or (0, 0, 3) for none): a direction that proved groups g and h apart
    before is tried first, and the one that proves them apart now is stored there."""
    remember = directions.shape[0] > 0
    direction = np.zeros(3)
    if remember:
        for d in range(3):
            direction[d] = directions[g, h, d]
        if _separates(direction, points_a, na, points_b, nb):
            return True
    found = gjk_separated(points_a, na, points_b, nb, direction)
    if found and remember:
        for d in range(3):
            directions[g, h, d] = direction[d]
    return found


@numba.njit
def gjk_separated(points_a, na, points_b, nb, direction):
    """Whether a plane provably separates the point sets ``points_a[:na]`` and ``points_b[:nb]``
    ((n, 3) float64 each), so that their convex hulls, and any triangles on them, are disjoint: the
    centroids' direction tried first, then GJK on the Minkowski difference, each proven by
    :func:`_separates` (forward error bounds). The direction proven (``a . d < b . d``) is left in
    ``direction`` (3,). False: no proof found (the sets may still be disjoint). A numba function, for
    other kernels (the placement's runs of faces) as well as :func:`_separated`."""
    for d in range(3):
        ca = 0.0
        for i in range(na):
            ca += points_a[i, d]
        cb = 0.0
        for j in range(nb):
            cb += points_b[j, d]
        direction[d] = cb / nb - ca / na
    if _separates(direction, points_a, na, points_b, nb):
        return True
    simplex = np.empty((4, 3))
    reduced = np.empty((4, 3))
    point = np.empty(3)
    w = np.empty(3)
    size = 0
    v = direction  # search direction; after the first support point, the current closest point
    for iteration in range(_GJK_ITERATIONS):
        # support of B - A in direction -v: argmin_b v.b - argmax_a v.a
        ib = 0
        low = np.inf
        for j in range(nb):
            x = v[0] * points_b[j, 0] + v[1] * points_b[j, 1] + v[2] * points_b[j, 2]
            if x < low:
                low = x
                ib = j
        ia = 0
        high = -np.inf
        for i in range(na):
            x = v[0] * points_a[i, 0] + v[1] * points_a[i, 1] + v[2] * points_a[i, 2]
            if x > high:
                high = x
                ia = i
        for d in range(3):
            w[d] = points_b[ib, d] - points_a[ia, d]
        if iteration > 0:
            if low > high and _separates(v, points_a, na, points_b, nb):
                return True
            vv = v[0] * v[0] + v[1] * v[1] + v[2] * v[2]
            if vv - (low - high) <= 1e-12 * vv:
                return False  # converged without a provable gap (touching, or overlapping hulls)
            for s in range(size):
                if simplex[s, 0] == w[0] and simplex[s, 1] == w[1] and simplex[s, 2] == w[2]:
                    return False  # no progress
        for d in range(3):  # loops, not array assignments (see grown_rows)
            simplex[size, d] = w[d]
        size += 1
        size = _closest_on_simplex(simplex, size, point, reduced)
        if size == 0 or size == 4:
            return False  # degenerate, or the origin is inside: the hulls overlap
        for s in range(size):
            for d in range(3):
                simplex[s, d] = reduced[s, d]
        for d in range(3):
            v[d] = point[d]
        if v[0] == 0.0 and v[1] == 0.0 and v[2] == 0.0:
            return False
    return False


@numba.njit
def _shares_vertex(faces, a, b):
    for p in range(3):
        for q in range(3):
            if faces[a, p] == faces[b, q]:
                return True
    return False


@numba.njit
def _test_face_pair(vertices, faces, a, b, pair, uncertain, count):
    """1 when faces a and b surely intersect; else 0, with the pair appended to uncertain when the
    float filter could not decide it."""
    if _shares_vertex(faces, a, b):
        return 0, uncertain, count
    f = faces[a]
    g = faces[b]
    r = _triangle_pair(vertices[f[0]], vertices[f[1]], vertices[f[2]], vertices[g[0]], vertices[g[1]], vertices[g[2]])
    if r == 1:
        return 1, uncertain, count
    if r == _UNCERTAIN:
        if count == uncertain.shape[0]:
            uncertain = grown_rows(uncertain, count)
        uncertain[count, 0] = pair
        uncertain[count, 1] = a
        uncertain[count, 2] = b
        count += 1
    return 0, uncertain, count


@numba.njit
def _sweep_first_hit(vertices, faces, lower, upper, list_a, key_a, na, list_b, key_b, nb, axis, pair,
                     uncertain, count):
    """Sort and sweep of two face lists along axis, testing each box-overlapping pair at once;
    stops at the first sure hit (returns 1 and the two faces; the pair's uncertain rows are then
    dropped)."""
    begin = count
    for i in range(na):
        key_a[i] = lower[list_a[i], axis]
    for j in range(nb):
        key_b[j] = lower[list_b[j], axis]
    sort_by_key(key_a, list_a, na)
    sort_by_key(key_b, list_b, nb)
    # pairs with lower_a <= lower_b <= upper_a along the axis ...
    first = 0
    for i in range(na):
        a = list_a[i]
        while first < nb and key_b[first] < key_a[i]:
            first += 1
        top = upper[a, axis]
        for j in range(first, nb):
            if key_b[j] > top:
                break
            b = list_b[j]
            if boxes_overlap(a, b, lower, upper, lower, upper):
                hit, uncertain, count = _test_face_pair(vertices, faces, a, b, pair, uncertain, count)
                if hit:
                    return 1, uncertain, begin, a, b
    # ... and those with lower_b < lower_a <= upper_b: each overlapping pair once
    first = 0
    for j in range(nb):
        b = list_b[j]
        while first < na and key_a[first] <= key_b[j]:
            first += 1
        top = upper[b, axis]
        for i in range(first, na):
            if key_a[i] > top:
                break
            a = list_a[i]
            if boxes_overlap(a, b, lower, upper, lower, upper):
                hit, uncertain, count = _test_face_pair(vertices, faces, a, b, pair, uncertain, count)
                if hit:
                    return 1, uncertain, begin, a, b
    return (2 if count > begin else 0), uncertain, count, -1, -1


@_jit
def _groups_kernel(vertices, faces, lower, upper, start, order, box_lower, box_upper, sides, pairs, certify,
                   hints, hint_groups, directions, enough):
    """Status of each group pair: 0 apart, 1 intersecting, 2 undecided by the float filter (its
    uncertain face pairs are rows (pair, f, g) of the returned array); how it was settled; the
    two faces of each sure hit (-1 otherwise). ``hints`` (H, 2) are face pairs tried first, sorted by
    their groups ``hint_groups`` (H, 2), one per group pair. ``directions``: as for :func:`_separated`.
    ``enough`` > 0: stop once that many pairs surely intersect (the pairs after them keep status 0)."""
    k = start.shape[0] - 2
    runs = run_boxes(lower, upper, start, order, k)
    m = faces.shape[0]
    list_a = np.empty(m, dtype=np.int64)
    list_b = np.empty(m, dtype=np.int64)
    key_a = np.empty(m)
    key_b = np.empty(m)
    points_a = np.empty((3 * m, 3))
    points_b = np.empty((3 * m, 3))
    stamps = np.zeros(vertices.shape[0], dtype=np.int64)
    meet_lower = np.empty(3)
    meet_upper = np.empty(3)
    status = np.zeros(pairs.shape[0], dtype=np.int8)
    how = np.zeros(pairs.shape[0], dtype=np.int8)  # 0 no face in the box intersection, 1 plane, 2 swept, 3 hint,
    # -1 not examined (after ``enough`` hits)
    witness = np.full((pairs.shape[0], 2), -1, dtype=np.int64)
    uncertain = np.empty((64, 3), dtype=np.int64)
    count = np.int64(0)  # not a literal, nor `axis` below: numba would compile _sweep_first_hit for it too
    hint = 0
    sure = 0
    for p in range(pairs.shape[0]):
        if enough > 0 and sure >= enough:
            how[p:] = -1  # not examined
            break
        g, h = pairs[p, 0], pairs[p, 1]
        # pairs and hints both in (g, h) order: the hint of this pair, if any, is next
        while hint < hints.shape[0] and (hint_groups[hint, 0] < g or (hint_groups[hint, 0] == g
                                                                      and hint_groups[hint, 1] < h)):
            hint += 1
        if hint < hints.shape[0] and hint_groups[hint, 0] == g and hint_groups[hint, 1] == h:
            a, b = hints[hint, 0], hints[hint, 1]
            if not _shares_vertex(faces, a, b):
                f, e = faces[a], faces[b]
                if _triangle_pair(vertices[f[0]], vertices[f[1]], vertices[f[2]],
                                  vertices[e[0]], vertices[e[1]], vertices[e[2]]) == 1:
                    status[p], how[p], witness[p, 0], witness[p, 1] = 1, 3, a, b
                    sure += 1
                    continue
        for d in range(3):
            meet_lower[d] = max(box_lower[g, d], box_lower[h, d])
            meet_upper[d] = min(box_upper[g, d], box_upper[h, d])
        # a face pair can only meet inside the intersection of the two group boxes
        na = elements_meeting(lower, upper, start, order, g, meet_lower, meet_upper, list_a, runs)
        if na == 0:
            continue
        nb = elements_meeting(lower, upper, start, order, h, meet_lower, meet_upper, list_b, runs)
        if nb == 0:
            continue
        if certify:
            pa = _gather_points(vertices, faces, list_a, na, stamps, 2 * p + 1, points_a)
            pb = _gather_points(vertices, faces, list_b, nb, stamps, 2 * p + 2, points_b)
            if _separated(points_a, pa, points_b, pb, directions, g, h):
                how[p] = 1
                continue
        how[p] = 2
        axis = np.int64(0)
        best = -1.0
        for d in range(3):
            side = sides[g, d] / (start[g + 1] - start[g]) + sides[h, d] / (start[h + 1] - start[h])
            score = (meet_upper[d] - meet_lower[d]) / side if side > 0.0 else np.inf
            if score > best:
                best = score
                axis = d
        result, uncertain, count, a, b = _sweep_first_hit(vertices, faces, lower, upper, list_a, key_a, na, list_b,
                                                          key_b, nb, axis, p, uncertain, count)
        status[p], witness[p, 0], witness[p, 1] = result, a, b
        sure += result == 1
    return status, how, witness, uncertain[:count].copy()


def _allowed_pairs(pairs: np.ndarray, allowed, anvil: int, k: int) -> np.ndarray:
    if allowed is None or len(pairs) == 0:
        return pairs
    allowed = np.asarray(allowed)
    g, h = pairs[:, 0], pairs[:, 1]
    if allowed.ndim == 2:
        if allowed.shape != (k, k):
            raise ValueError(f"allowed: a ({k}, {k}) matrix expected, got {allowed.shape}")
        allowed = allowed.astype(bool)
        keep = allowed[g, h] | allowed[h, g]
    elif allowed.ndim == 1:
        if allowed.shape != (k,):
            raise ValueError(f"allowed: ({k},) labels expected, got {allowed.shape}")
        lg, lh = allowed[g], allowed[h]
        keep = ((lg == lh) & (lg >= 0)) | ((lg == anvil) & (lh >= 0)) | ((lh == anvil) & (lg >= 0))
    else:
        raise ValueError("allowed: (k,) labels or a (k, k) boolean matrix expected")
    return pairs[keep]


def intersecting_groups(vertices, faces, face_groups, group_parent, *, allowed=None, anvil: int = -2,
                        certify: bool = True, hints=None, directions=None, return_witnesses: bool = False,
                        return_stats: bool = False, enough: int = 0):
    """Pairs of groups (organs) whose meshes intersect: closed triangles of the two share a point.

    The answer is that of :func:`intersecting_triangle_pairs` mapped to the groups of its faces
    (same predicate: face pairs sharing a vertex are skipped, the float filter of
    :func:`triangle_pairs_intersect` with its exact rational fallback), without enumerating the
    face pairs: only group pairs whose group boxes overlap are examined, each on the faces that
    meet the intersection of the two group boxes (a face that does not cannot meet the other
    group); a plane found by GJK on their vertices and proven with forward error bounds settles a
    pair as apart (the convex hulls, hence all their triangles, are disjoint); otherwise its faces
    are swept and tested at once, stopping at the first sure hit. Uncertain face pairs of a group
    pair without a sure hit are decided afterwards in rational arithmetic, stopping at the first
    exact hit.

    Parameters
    ----------
    vertices : (n, 3) float64
    faces : (m, 3) int64
        Only the faces to test.
    face_groups : (m,) int64
        Group of each face in ``0 .. k-1``; faces with group -1 belong to no group and are ignored.
    group_parent : (k,) int64
        Parent group of each group, -1 for none; a group is never paired with itself, its parent
        or its children.
    allowed : optional
        Which group pairs are examined at all (others are never reported). ``None``: every pair.
        A ``(k,)`` integer array of labels: ``g`` and ``h`` are paired when their labels are equal
        and non-negative, or one is ``anvil`` and the other non-negative (the rule of
        :func:`spica.collisions.contact.presses`, with ``press_groups`` as labels). A ``(k, k)`` boolean
        matrix: paired when ``allowed[g, h] or allowed[h, g]``.
    anvil : int, default -2
        The label that pairs with every non-negative label (:data:`spica.collisions.contact.ANVIL`).
    certify : bool, default True
        Try the separating-plane proof before testing faces (False: faces only; same answer).
    hints : (H, 2) int, optional
        Face pairs (rows of ``faces``) to try first: a group pair whose hint surely intersects is
        settled by it, without its sweep (the witnesses of a previous, similar mesh, e.g. the last
        frame's). Only an accelerator: the answer is the same with any hints or none. Pairs of faces
        of one group or of none are ignored; for a group pair, the first of its hints is used.
    directions : (k, k, 3) float64 array, optional
        Separating directions, read and written in place: a direction that proved groups ``g < h``
        apart in an earlier call (``directions[g, h]``; NaN where none) is tried before GJK, and
        the direction that proves them apart now is stored. Only an accelerator, as ``hints``:
        every direction used is proven, so the answer is the same whatever the array holds (it
        may be shared by calls in several threads). Used with ``certify``.
    return_witnesses : bool, default False
        Also return (P, 2) int64: for each pair returned, two faces (rows of ``faces``, of ``g``
        then ``h``) that intersect.
    return_stats : bool, default False
        Also return a dict of counts: group pairs examined (``group_pairs``), settled by a hint
        (``hinted``), because no face meets the intersection of their boxes (``no_faces``) or by a
        plane (``separated``), swept (``swept``), found intersecting (``hits``), and face pairs
        decided in rational arithmetic (``exact``).
    enough : int, default 0
        Stop examining group pairs once this many are found surely intersecting (0: never). The
        answer is then some of the intersecting pairs (at least ``enough``, the first found), and
        none when there is none: for a caller who wants to know whether anything meets, not what.

    Returns
    -------
    (P, 2) int64
        Group pairs ``(g, h)`` with ``g < h``, sorted, unique. Then the witnesses and the dict, if asked.
    """
    vertices = np.ascontiguousarray(vertices, dtype=np.float64)
    faces = np.ascontiguousarray(np.asarray(faces, dtype=np.int64).reshape(-1, 3))
    face_groups = np.ascontiguousarray(face_groups, dtype=np.int64)
    group_parent = np.ascontiguousarray(group_parent, dtype=np.int64)
    k = len(group_parent)
    if face_groups.shape != (len(faces),):
        raise ValueError(f"face_groups: ({len(faces)},) expected, got {face_groups.shape}")
    if len(face_groups) and (face_groups.max() >= k or face_groups.min() < -1):
        raise ValueError(f"face_groups: values in -1 .. {k - 1} expected (one parent per group)")
    if directions is None:
        directions = np.zeros((0, 0, 3))
    elif (not isinstance(directions, np.ndarray) or directions.shape != (k, k, 3) or directions.dtype != np.float64
          or not directions.flags.c_contiguous or not directions.flags.writeable):
        raise ValueError(f"directions: a writeable C-contiguous ({k}, {k}, 3) float64 array expected")
    empty = np.zeros((0, 2), dtype=np.int64)
    stats = {"group_pairs": 0, "hinted": 0, "no_faces": 0, "separated": 0, "swept": 0, "hits": 0, "exact": 0}

    def answer(hits, witnesses):
        if not (return_witnesses or return_stats):
            return hits
        return (hits,) + ((witnesses,) if return_witnesses else ()) + ((stats,) if return_stats else ())

    if len(faces) == 0 or k == 0:
        return answer(empty, empty)
    hint_faces, hint_groups = _hint_rows(hints, face_groups)
    lower, upper = _face_boxes(vertices, faces)
    start, order, box_lower, box_upper, sides, pairs = _group_box_pairs(lower, upper, face_groups, group_parent)
    pairs = np.ascontiguousarray(_allowed_pairs(pairs, allowed, anvil, k))
    stats["group_pairs"] = len(pairs)
    if len(pairs) == 0:
        return answer(empty, empty)
    status, how, witness, uncertain = _groups_kernel(vertices, faces, lower, upper, start, order, box_lower,
                                                     box_upper, sides, pairs, bool(certify), hint_faces, hint_groups,
                                                     directions, int(enough))
    stats["hinted"] = int(np.sum(how == 3))
    stats["no_faces"] = int(np.sum(how == 0))
    stats["separated"] = int(np.sum(how == 1))
    stats["swept"] = int(np.sum(how == 2))
    undecided = np.flatnonzero(status == _UNCERTAIN)
    if len(undecided):
        rows = uncertain[np.isin(uncertain[:, 0], undecided)]
        for p in undecided:
            status[p] = 0
            for _, f, g in rows[rows[:, 0] == p]:
                stats["exact"] += 1
                first = [[Fraction(float(x)) for x in vertices[v]] for v in faces[f]]
                second = [[Fraction(float(x)) for x in vertices[v]] for v in faces[g]]
                if triangles_intersect(first, second):
                    status[p], witness[p] = 1, (f, g)
                    break
    stats["hits"] = int(np.sum(status == 1))
    hits = pairs[status == 1]  # pairs are generated in (g, h) order, g < h: already sorted and unique
    return answer(hits, np.ascontiguousarray(witness[status == 1]))


def _hint_rows(hints, face_groups) -> tuple[np.ndarray, np.ndarray]:
    """The usable hints as (H, 2) face rows, each of group g then h (g < h), sorted by (g, h), one per
    group pair, and their (H, 2) groups."""
    none = np.zeros((0, 2), dtype=np.int64)
    if hints is None or len(hints) == 0:
        return none, none
    hints = np.asarray(hints, dtype=np.int64).reshape(-1, 2)
    if hints.min() < 0 or hints.max() >= len(face_groups):
        raise ValueError(f"hints: face indices in 0 .. {len(face_groups) - 1} expected")
    groups = face_groups[hints]
    usable = (groups[:, 0] != groups[:, 1]) & (groups >= 0).all(axis=1)
    hints, groups = hints[usable], groups[usable]
    flip = groups[:, 0] > groups[:, 1]
    hints[flip], groups[flip] = hints[flip][:, ::-1], groups[flip][:, ::-1]
    order = np.lexsort((groups[:, 1], groups[:, 0]))  # stable: the first hint of a pair comes first
    hints, groups = hints[order], groups[order]
    first = np.r_[True, np.any(groups[1:] != groups[:-1], axis=1)] if len(groups) else np.zeros(0, dtype=bool)
    return np.ascontiguousarray(hints[first]), np.ascontiguousarray(groups[first])
