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
cell centres ``h`` apart: two neighbouring centres are joined unless a segment crosses the
link between them (a crossing is assigned to exactly one link by the same comparisons that
place the centres, so a closed curve separates the centres inside from those outside); a
flood fill from the grid's border finds what is outside; the area is the number of centres
not reached times ``h**2``. That is the exact enclosed area sampled at the centres (error
of the order of the perimeter over ``h``, averaging out; about 0.1 % on a 10 mm disc at
``h = 0.05`` mm); in addition, a channel narrower than about ``h`` between two curves does
not let the fill through, so ``h`` acts like the voxel size of a scan, below which
organs that nearly touch merge.
"""

from __future__ import annotations

import numba
import numpy as np

__all__ = ["section_segments", "enclosed_areas", "GRID_OFFSET", "MAX_CELLS"]

#: fraction of a cell between the lowest curve point and the first interior centre column
#: (irrational, so that round coordinates such as a box's walls do not fall on centres)
GRID_OFFSET = float(np.sqrt(2.0) - 1.0)

#: largest grid per plane; a plane that would need more cells gets a coarser h
MAX_CELLS = 4_000_000

_jit = numba.njit(cache=True, nogil=True)


@_jit
def _crossing_planes(lo, hi, planes):
    """First and one past the last plane index with lo < plane <= hi."""
    return np.searchsorted(planes, lo, side="right"), np.searchsorted(planes, hi, side="right")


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
    n_planes = planes.shape[0]
    counts = np.zeros(n_planes + 1, dtype=np.int64)
    for f in range(faces.shape[0]):
        z0, z1, z2 = points[faces[f, 0], 2], points[faces[f, 1], 2], points[faces[f, 2], 2]
        first, last = _crossing_planes(min(z0, z1, z2), max(z0, z1, z2), planes)
        for k in range(first, last):
            counts[k + 1] += 1
    offsets = np.cumsum(counts)
    fill = offsets[:-1].copy()
    ends = np.empty((offsets[-1] * 2, 2), dtype=np.float64)
    for f in range(faces.shape[0]):
        v = faces[f]
        z0, z1, z2 = points[v[0], 2], points[v[1], 2], points[v[2], 2]
        first, last = _crossing_planes(min(z0, z1, z2), max(z0, z1, z2), planes)
        for k in range(first, last):
            c = planes[k]
            slot = fill[k]
            fill[k] += 1
            found = 0
            for e in range(3):
                a, b = v[e], v[(e + 1) % 3]
                if (points[a, 2] < c) != (points[b, 2] < c):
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
def _link_index(value, origin, h, n):
    """The i with origin + i h <= value < origin + (i + 1) h, by the comparisons that place centres."""
    i = int(np.floor((value - origin) / h))
    while i + 1 < n and origin + (i + 1) * h <= value:
        i += 1
    while i >= 0 and origin + i * h > value:
        i -= 1
    return i


@_jit
def _block_crossings(segments, origin_a, origin_b, h, na, nb, axis_a, walls):
    """Block the links along axis a (between centres a, a + 1 on line b) that a segment crosses."""
    axis_b = 1 - axis_a
    for s in range(segments.shape[0]):
        pa, pb = segments[s, axis_a], segments[s, axis_b]
        qa, qb = segments[s, 2 + axis_a], segments[s, 2 + axis_b]
        lo, hi = min(pb, qb), max(pb, qb)
        j0 = max(int(np.floor((lo - origin_b) / h)) - 1, 0)
        j1 = min(int(np.floor((hi - origin_b) / h)) + 1, nb - 1)
        for j in range(j0, j1 + 1):
            line = origin_b + j * h
            if (pb < line) != (qb < line):
                crossing = pa + (line - pb) * (qa - pa) / (qb - pb)
                i = _link_index(crossing, origin_a, h, na)
                if 0 <= i < na - 1:
                    if axis_a == 0:
                        walls[i, j] = 1
                    else:
                        walls[j, i] = 1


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
    across = np.zeros((nx, ny), dtype=np.uint8)  # across[i, j]: link (i, j) - (i + 1, j) blocked
    along = np.zeros((nx, ny), dtype=np.uint8)  # along[i, j]: link (i, j) - (i, j + 1) blocked
    _block_crossings(segments, x0, y0, h, nx, ny, 0, across)
    _block_crossings(segments, y0, x0, h, ny, nx, 1, along)
    outside = np.zeros((nx, ny), dtype=np.uint8)
    stack = np.empty(nx * ny, dtype=np.int64)
    stack[0] = 0
    outside[0, 0] = 1
    top, reached = 1, 1
    while top:
        top -= 1
        cell = stack[top]
        i, j = cell // ny, cell % ny
        if i + 1 < nx and not across[i, j] and not outside[i + 1, j]:
            outside[i + 1, j] = 1
            stack[top] = cell + ny
            top += 1
            reached += 1
        if i > 0 and not across[i - 1, j] and not outside[i - 1, j]:
            outside[i - 1, j] = 1
            stack[top] = cell - ny
            top += 1
            reached += 1
        if j + 1 < ny and not along[i, j] and not outside[i, j + 1]:
            outside[i, j + 1] = 1
            stack[top] = cell + 1
            top += 1
            reached += 1
        if j > 0 and not along[i, j - 1] and not outside[i, j - 1]:
            outside[i, j - 1] = 1
            stack[top] = cell - 1
            top += 1
            reached += 1
    return (nx * ny - reached) * h * h, h


@_jit
def _enclosed_areas(offsets, segments, h_wanted, offset, max_cells):
    n = offsets.shape[0] - 1
    areas = np.zeros(n)
    used = np.zeros(n)
    for k in range(n):
        areas[k], used[k] = _enclosed_area(segments[offsets[k]:offsets[k + 1]], h_wanted, offset, max_cells)
    return areas, used


def enclosed_areas(offsets: np.ndarray, segments: np.ndarray, resolution: float, *,
                   max_cells: int = MAX_CELLS) -> tuple[np.ndarray, np.ndarray]:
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
                           GRID_OFFSET, int(max_cells))
