"""Plane sections of a triangle mesh and the area they enclose (numba kernels).

:func:`section_segments` cuts a mesh, already turned so that the measuring axis is z, with
planes ``z = c``: a vertex with ``z < c`` is below, any other above, so a triangle crosses a
plane when ``min z < c <= max z``, and each crossing triangle gives one segment between the
points where two of its edges cross. Both triangles of an edge compute that point from the
edge's vertices in the same order, so the section curves of a closed mesh are closed
chains with bit-identical shared end points.

:func:`enclosed_areas` measures, per plane, the area enclosed by the segments: every
bounded region of the plane cut by the curves (holes and gaps closed off between organs
included), not what is connected to the outside (open concavities). It works on a grid of
cell centres ``h`` apart: two neighbouring centres are joined unless a segment passes between
them; a flood fill from the grid's border finds what is outside; the area is the number of
centres not reached times ``h**2``. Which side of a segment a centre lies on is decided
exactly, in integers (end points snapped to a lattice :data:`SNAP` times finer than the grid,
shared end points alike), with the centre moved by an infinitesimal (eps, eps**2) so that it
lies on no segment's line: every test of a centre against a segment agrees, along rows and
columns, so a closed curve lets no fill through, whatever its position on the grid. That is the exact enclosed area sampled at the centres (error
of the order of the perimeter over ``h``, averaging out; about 0.1 % on a 10 mm disc at
``h = 0.05`` mm); in addition, a channel narrower than about ``h`` between two curves does
not let the fill through, so ``h`` acts like the voxel size of a scan, below which
organs that nearly touch merge.
"""

from __future__ import annotations

import numba
import numpy as np

__all__ = ["section_segments", "enclosed_areas", "GRID_OFFSET", "MAX_CELLS", "SNAP"]

#: fraction of a cell between the lowest curve point and the first interior centre column
#: (irrational, so that round coordinates such as a box's walls do not fall on centres)
GRID_OFFSET = float(np.sqrt(2.0) - 1.0)

#: largest grid per plane; a plane that would need more cells gets a coarser h
MAX_CELLS = 4_000_000

#: lattice steps per grid cell that segment end points are snapped to (int64 products stay exact)
SNAP = 256

_jit = numba.njit(cache=True, nogil=True)


@_jit
def _first_above(value, planes, start, step):
    """The first plane index k with planes[k] > value (len(planes) if none); planes nearly evenly spaced."""
    n = planes.shape[0]
    k = min(max(int(np.floor((value - start) / step)) + 1, 0), n)
    while k > 0 and planes[k - 1] > value:
        k -= 1
    while k < n and planes[k] <= value:
        k += 1
    return k


@_jit
def _edge_point(points, a, b, c, out, k):
    # from the lower vertex index to the higher: both triangles of an edge get the same bits
    if a > b:
        a, b = b, a
    za, zb = points[a, 2], points[b, 2]
    t = (c - za) / (zb - za)
    out[k, 0] = points[a, 0] + t * (points[b, 0] - points[a, 0])
    out[k, 1] = points[a, 1] + t * (points[b, 1] - points[a, 1])


@_jit
def _section_segments(points, faces, planes):
    n_planes, n_faces = planes.shape[0], faces.shape[0]
    z = points[:, 2].copy()
    start = planes[0]
    step = (planes[-1] - start) / (n_planes - 1) if n_planes > 1 and planes[-1] > start else 1.0
    # a triangle crosses plane c when min z < c <= max z: planes first[f] .. last[f] - 1
    first = np.empty(n_faces, dtype=np.int64)
    last = np.empty(n_faces, dtype=np.int64)
    counts = np.zeros(n_planes + 1, dtype=np.int64)
    for f in range(n_faces):
        z0, z1, z2 = z[faces[f, 0]], z[faces[f, 1]], z[faces[f, 2]]
        first[f] = _first_above(min(z0, z1, z2), planes, start, step)
        last[f] = _first_above(max(z0, z1, z2), planes, start, step)
        for k in range(first[f], last[f]):
            counts[k + 1] += 1
    offsets = np.cumsum(counts)
    fill = offsets[:-1].copy()
    ends = np.empty((offsets[-1] * 2, 2), dtype=np.float64)
    for f in range(n_faces):
        for k in range(first[f], last[f]):
            c = planes[k]
            slot = fill[k]
            fill[k] += 1
            found = 0
            for e in range(3):
                a, b = faces[f, e], faces[f, (e + 1) % 3]
                if (z[a] < c) != (z[b] < c):
                    _edge_point(points, a, b, c, ends, 2 * slot + found)
                    found += 1
    return offsets, ends.reshape(-1, 4)


def section_segments(points: np.ndarray, faces: np.ndarray, planes: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The section segments of a mesh with the planes ``z = planes[k]``.

    Parameters
    ----------
    points : (n, 3) float64
        Vertices, turned so that the measuring axis is z.
    faces : (m, 3) int
        Triangles, indices into ``points``.
    planes : (S,) float64
        Plane heights, increasing.

    Returns
    -------
    offsets : (S + 1,) int64
        Plane k's segments are rows ``offsets[k]:offsets[k + 1]`` of ``segments``.
    segments : (N, 4) float64
        ``x0, y0, x1, y1`` of every segment, grouped by plane.
    """
    return _section_segments(np.ascontiguousarray(points, dtype=np.float64),
                             np.ascontiguousarray(faces, dtype=np.int64),
                             np.ascontiguousarray(planes, dtype=np.float64))


@_jit
def _side(ax, ay, bx, by, cx, cy):
    """Sign of orient2d(a, b, c + (eps, eps**2)) for integer points, eps infinitesimal: exact, never 0.

    The perturbed centre lies on no segment's line, so every test of one centre against one
    segment agrees, whichever grid line it is made along.
    """
    det = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
    if det != 0:
        return 1 if det > 0 else -1
    if by != ay:
        return 1 if by < ay else -1
    return 1 if bx > ax else -1


@_jit
def _block_row_crossings(ends, nx, ny, across):
    """across[i, j] = 1 where a segment passes between centres (i, j) and (i + 1, j)."""
    for s in range(ends.shape[0]):
        px, py, qx, qy = ends[s, 0], ends[s, 1], ends[s, 2], ends[s, 3]
        if py > qy:
            px, py, qx, qy = qx, qy, px, py
        # rows y = j SNAP + eps**2 it crosses: py <= j SNAP < qy
        for j in range(max(-(-py // SNAP), 0), min(-(-qy // SNAP), ny)):
            y = j * SNAP
            estimate = px + (y - py) * (qx - px) / (qy - py)
            i = min(max(int(np.floor(estimate / SNAP)), -1), nx - 1)
            # centre i left of the upward segment, centre i + 1 right of it
            while i >= 0 and _side(px, py, qx, qy, i * SNAP, y) < 0:
                i -= 1
            while i + 1 < nx and _side(px, py, qx, qy, (i + 1) * SNAP, y) > 0:
                i += 1
            if 0 <= i < nx - 1:
                across[i, j] = 1


@_jit
def _block_column_crossings(ends, nx, ny, along):
    """along[i, j] = 1 where a segment passes between centres (i, j) and (i, j + 1)."""
    for s in range(ends.shape[0]):
        px, py, qx, qy = ends[s, 0], ends[s, 1], ends[s, 2], ends[s, 3]
        if px > qx:
            px, py, qx, qy = qx, qy, px, py
        # columns x = i SNAP + eps it crosses: px <= i SNAP < qx
        for i in range(max(-(-px // SNAP), 0), min(-(-qx // SNAP), nx)):
            x = i * SNAP
            estimate = py + (x - px) * (qy - py) / (qx - px)
            j = min(max(int(np.floor(estimate / SNAP)), -1), ny - 1)
            # centre j below the rightward segment (on its right), centre j + 1 above it
            while j >= 0 and _side(px, py, qx, qy, x, j * SNAP) > 0:
                j -= 1
            while j + 1 < ny and _side(px, py, qx, qy, x, (j + 1) * SNAP) < 0:
                j += 1
            if 0 <= j < ny - 1:
                along[i, j] = 1


@_jit
def _fill_outside(right, up, nx, ny):
    """(nx ny,) 1 where a centre is reached from centre 0; right[c] blocks c - c + ny, up[c] blocks c - c + 1.

    Scanline fill: each seed grows to its whole run along j, and seeds the runs beside it in the
    rows i - 1 and i + 1, one seed per stretch of open links not split by a wall along j.
    """
    outside = np.zeros(nx * ny, dtype=np.uint8)
    stack = np.empty(2 * nx * ny + 1, dtype=np.int64)
    stack[0] = 0
    top = 1
    while top:
        top -= 1
        cell = stack[top]
        if outside[cell]:
            continue
        row = (cell // ny) * ny
        lo = hi = cell - row
        while lo > 0 and not up[row + lo - 1] and not outside[row + lo - 1]:
            lo -= 1
        while hi + 1 < ny and not up[row + hi] and not outside[row + hi + 1]:
            hi += 1
        for side in (-ny, ny):
            if not 0 <= row + side < nx * ny:
                continue
            seeded = False
            for j in range(lo, hi + 1):
                here, there = row + j, row + side + j
                link = right[here] if side > 0 else right[there]
                open_ = not link and not outside[there]
                # a new stretch starts after a closed link or a wall along j in the row beside
                if open_ and (not seeded or up[there - 1]):
                    stack[top] = there
                    top += 1
                seeded = open_
        for j in range(lo, hi + 1):
            outside[row + j] = 1
    return outside


@_jit
def _enclosed_area(segments, h_wanted, offset, max_cells):
    if segments.shape[0] == 0:
        return 0.0, h_wanted
    x_lo = min(segments[:, 0].min(), segments[:, 2].min())
    x_hi = max(segments[:, 0].max(), segments[:, 2].max())
    y_lo = min(segments[:, 1].min(), segments[:, 3].min())
    y_hi = max(segments[:, 1].max(), segments[:, 3].max())
    h = h_wanted
    span_x, span_y = x_hi - x_lo, y_hi - y_lo
    while (span_x / h + 4.0) * (span_y / h + 4.0) > max_cells:
        h *= 1.25
    # centre 0 lies (1 + offset) cells below the lowest point, the last one beyond the highest:
    # the border of the grid is outside every curve and free of walls
    x0, y0 = x_lo - (1.0 + offset) * h, y_lo - (1.0 + offset) * h
    nx = int(np.floor((x_hi - x0) / h)) + 2
    ny = int(np.floor((y_hi - y0) / h)) + 2
    # end points on a lattice SNAP times finer than the grid, in integers: exact side tests;
    # a shared end point snaps to the same lattice point, so closed chains stay closed
    ends = np.empty(segments.shape, dtype=np.int64)
    for s in range(segments.shape[0]):
        for c in range(4):
            origin = x0 if c % 2 == 0 else y0
            ends[s, c] = np.int64(np.round((segments[s, c] - origin) / h * SNAP))
    across = np.zeros((nx, ny), dtype=np.uint8)  # across[i, j]: link (i, j) - (i + 1, j) blocked
    along = np.zeros((nx, ny), dtype=np.uint8)  # along[i, j]: link (i, j) - (i, j + 1) blocked
    _block_row_crossings(ends, nx, ny, across)
    _block_column_crossings(ends, nx, ny, along)
    # flood fill from a corner over the flat cell index c = i ny + j, a run of j at a time
    outside = _fill_outside(across.ravel(), along.ravel(), nx, ny)
    return (nx * ny - int(outside.sum())) * h * h, h


@_jit
def _enclosed_areas(offsets, segments, h_wanted, offset, max_cells, stop_below):
    n = offsets.shape[0] - 1
    areas = np.full(n, np.nan)
    used = np.full(n, np.nan)
    for k in range(n):
        areas[k], used[k] = _enclosed_area(segments[offsets[k]:offsets[k + 1]], h_wanted, offset, max_cells)
        if areas[k] < stop_below:
            break
    return areas, used


def enclosed_areas(offsets: np.ndarray, segments: np.ndarray, resolution: float, *,
                   max_cells: int = MAX_CELLS, stop_below: float | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Area enclosed by each plane's section segments (see the module notes).

    Parameters
    ----------
    offsets : (S + 1,) int64
    segments : (N, 4) float64
        As :func:`section_segments` returns them.
    resolution : float
        Grid spacing h, in the units of the segments.
    max_cells : int, default :data:`MAX_CELLS`
        Largest grid of one plane; a larger section is sampled more coarsely.
    stop_below : float, optional
        Stop after the first plane whose area is below this; the planes after it are NaN.

    Returns
    -------
    areas : (S,) float64
        Enclosed area of each plane, in units squared.
    spacing : (S,) float64
        The grid spacing used on each plane (``resolution`` unless the plane needed more
        than ``max_cells`` cells).
    """
    if not resolution > 0:
        raise ValueError(f"resolution must be positive, got {resolution}")
    return _enclosed_areas(np.ascontiguousarray(offsets, dtype=np.int64),
                           np.ascontiguousarray(segments, dtype=np.float64), float(resolution),
                           GRID_OFFSET, int(max_cells), -np.inf if stop_below is None else float(stop_below))
