"""Broad phase: axis-aligned boxes in a hashed uniform grid with time-stamped cells.

Boxes of one set are inserted into every grid cell they overlap; boxes of the other set
then visit their cells and test the boxes found there. The grid is a hash table
(Teschner, Heidelberger, Mueller, Pomeranets, Gross, "Optimized spatial hashing for
collision detection of deformable objects", VMV 2003): cell (i, j, k) goes to bucket
``(73856093 i xor 19349663 j xor 83492791 k) mod T``. Each bucket carries the stamp of the
pass that last wrote it; a pass starts by taking a new stamp, so buckets left from earlier
passes count as empty and are reset when first written. No clearing pass is needed and the
table is reused between calls (keep the :class:`HashGrid` alive).

Exactness: a pair is reported once, in the cell holding the lower corner of the two boxes'
intersection; items remember their cell, so hash collisions never duplicate or lose a
pair. Cell indices ``floor((x - origin) / cell)`` are monotone in x, so every overlapping
pair shares that reference cell and the output equals the brute-force set of overlapping
pairs (after the vertex and group filters).
"""

from __future__ import annotations

import numba
import numpy as np

__all__ = ["HashGrid", "brute_force_pairs", "element_boxes"]

_jit = numba.njit(cache=True, nogil=True)


@numba.njit
def _cell(x, origin, inverse):
    return np.int64(np.floor((x - origin) * inverse))


@numba.njit
def _bucket(i, j, k, size):
    h = (i * np.int64(73856093)) ^ (j * np.int64(19349663)) ^ (k * np.int64(83492791))
    h = h % size
    if h < 0:
        h += size
    return h


@numba.njit
def _filtered(a, b, elements_a, elements_b, group_a, group_b, group_parent):
    """True when the pair is skipped: a shared vertex, or the same or attached groups."""
    for p in range(elements_a.shape[1]):
        for q in range(elements_b.shape[1]):
            if elements_a[a, p] == elements_b[b, q]:
                return True
    ga = group_a[a]
    gb = group_b[b]
    if ga >= 0 and gb >= 0:
        if ga == gb or group_parent[ga] == gb or group_parent[gb] == ga:
            return True
    return False


@_jit
def _count_items(lower, upper, origin, inverse):
    total = 0
    for a in range(lower.shape[0]):
        cells = 1
        for j in range(3):
            cells *= _cell(upper[a, j], origin[j], inverse) - _cell(lower[a, j], origin[j], inverse) + 1
        total += cells
    return total


@numba.njit
def _insert(a, lower_a, upper_a, origin, inverse, stamps, heads, stamp, item, item_next, item_element, item_cell):
    size = stamps.shape[0]
    i0 = _cell(lower_a[a, 0], origin[0], inverse)
    j0 = _cell(lower_a[a, 1], origin[1], inverse)
    k0 = _cell(lower_a[a, 2], origin[2], inverse)
    i1 = _cell(upper_a[a, 0], origin[0], inverse)
    j1 = _cell(upper_a[a, 1], origin[1], inverse)
    k1 = _cell(upper_a[a, 2], origin[2], inverse)
    for i in range(i0, i1 + 1):
        for j in range(j0, j1 + 1):
            for k in range(k0, k1 + 1):
                h = _bucket(i, j, k, size)
                if stamps[h] != stamp:  # stale bucket from an earlier pass: reuse it
                    stamps[h] = stamp
                    heads[h] = -1
                item_next[item] = heads[h]
                item_element[item] = a
                item_cell[item, 0] = i
                item_cell[item, 1] = j
                item_cell[item, 2] = k
                heads[h] = item
                item += 1
    return item


@numba.njit
def _visit(b, lower_a, upper_a, elements_a, group_a, lower_b, upper_b, elements_b, group_b, group_parent,
           origin, inverse, stamps, heads, stamp, item_next, item_element, item_cell, pairs, count):
    size = stamps.shape[0]
    i0 = _cell(lower_b[b, 0], origin[0], inverse)
    j0 = _cell(lower_b[b, 1], origin[1], inverse)
    k0 = _cell(lower_b[b, 2], origin[2], inverse)
    i1 = _cell(upper_b[b, 0], origin[0], inverse)
    j1 = _cell(upper_b[b, 1], origin[1], inverse)
    k1 = _cell(upper_b[b, 2], origin[2], inverse)
    for i in range(i0, i1 + 1):
        for j in range(j0, j1 + 1):
            for k in range(k0, k1 + 1):
                h = _bucket(i, j, k, size)
                if stamps[h] != stamp:
                    continue
                it = heads[h]
                while it >= 0:
                    a = item_element[it]
                    if item_cell[it, 0] == i and item_cell[it, 1] == j and item_cell[it, 2] == k:
                        overlap = True
                        for d in range(3):
                            if lower_a[a, d] > upper_b[b, d] or lower_b[b, d] > upper_a[a, d]:
                                overlap = False
                                break
                        # report once: in the cell of the intersection's lower corner
                        if (overlap
                                and _cell(max(lower_a[a, 0], lower_b[b, 0]), origin[0], inverse) == i
                                and _cell(max(lower_a[a, 1], lower_b[b, 1]), origin[1], inverse) == j
                                and _cell(max(lower_a[a, 2], lower_b[b, 2]), origin[2], inverse) == k
                                and not _filtered(a, b, elements_a, elements_b, group_a, group_b, group_parent)):
                            if count == pairs.shape[0]:
                                grown = np.empty((2 * pairs.shape[0], 2), dtype=np.int64)
                                grown[:count] = pairs[:count]
                                pairs = grown
                            pairs[count, 0] = a
                            pairs[count, 1] = b
                            count += 1
                    it = item_next[it]
    return pairs, count


@_jit
def _grid_pairs(lower_a, upper_a, elements_a, group_a, lower_b, upper_b, elements_b, group_b,
                same_set, group_parent, origin, inverse, stamps, heads, stamp, n_items):
    item_next = np.empty(n_items, dtype=np.int64)
    item_element = np.empty(n_items, dtype=np.int64)
    item_cell = np.empty((n_items, 3), dtype=np.int64)
    pairs = np.empty((1024, 2), dtype=np.int64)
    count = 0
    item = 0
    if same_set:
        # one sweep: each element meets the earlier ones already in the grid, then joins it
        for b in range(lower_b.shape[0]):
            pairs, count = _visit(b, lower_a, upper_a, elements_a, group_a, lower_b, upper_b, elements_b, group_b,
                                  group_parent, origin, inverse, stamps, heads, stamp, item_next, item_element,
                                  item_cell, pairs, count)
            item = _insert(b, lower_a, upper_a, origin, inverse, stamps, heads, stamp, item, item_next,
                           item_element, item_cell)
    else:
        for a in range(lower_a.shape[0]):
            item = _insert(a, lower_a, upper_a, origin, inverse, stamps, heads, stamp, item, item_next,
                           item_element, item_cell)
        for b in range(lower_b.shape[0]):
            pairs, count = _visit(b, lower_a, upper_a, elements_a, group_a, lower_b, upper_b, elements_b, group_b,
                                  group_parent, origin, inverse, stamps, heads, stamp, item_next, item_element,
                                  item_cell, pairs, count)
    return pairs[:count].copy()


@_jit
def element_boxes(vertices_t0, vertices_t1, elements, enlarge, margin):
    """Boxes of elements over both positions, moved outward by ``enlarge + |x| margin``.

    Parameters
    ----------
    vertices_t0, vertices_t1 : (n, 3) float64
    elements : (e, k) int64
    enlarge, margin : float

    Returns
    -------
    lower, upper : (e, 3) float64
    """
    lower = np.empty((elements.shape[0], 3))
    upper = np.empty((elements.shape[0], 3))
    for e in range(elements.shape[0]):
        for d in range(3):
            lo = np.inf
            hi = -np.inf
            for q in range(elements.shape[1]):
                v = elements[e, q]
                lo = min(lo, vertices_t0[v, d], vertices_t1[v, d])
                hi = max(hi, vertices_t0[v, d], vertices_t1[v, d])
            if enlarge > 0.0 or margin > 0.0:
                lo = lo - (enlarge + abs(lo) * margin)
                hi = hi + (enlarge + abs(hi) * margin)
            lower[e, d] = lo
            upper[e, d] = hi
    return lower, upper


def _next_prime(n: int) -> int:
    n = max(int(n), 11) | 1
    while any(n % p == 0 for p in range(3, int(n**0.5) + 1, 2)):
        n += 2
    return n


class HashGrid:
    """Spatial hash of boxes with time-stamped buckets, reused across passes.

    Not thread-safe: one grid per thread. Each :meth:`pairs` call is one pass with a new
    stamp; the table only grows.
    """

    def __init__(self) -> None:
        self._stamps = np.zeros(0, dtype=np.int64)
        self._heads = np.zeros(0, dtype=np.int64)
        self._stamp = 0
        self.passes = 0
        self.reallocations = 0

    @property
    def table_size(self) -> int:
        """Number of buckets."""
        return int(self._stamps.shape[0])

    def pairs(self, lower_a, upper_a, elements_a, group_a, lower_b=None, upper_b=None, elements_b=None,
              group_b=None, *, group_parent=None, cell_size=None) -> np.ndarray:
        """Overlapping box pairs (a, b) between set a and set b (or within set a, a < b).

        Parameters
        ----------
        lower_a, upper_a : (na, 3) float64
            Box corners of the inserted set.
        elements_a : (na, ka) int64
            Mesh vertices of each element; pairs sharing a vertex are skipped.
        group_a : (na,) int64
            Group of each element, -1 for none.
        lower_b, upper_b, elements_b, group_b : optional
            The visiting set; omitted means set a against itself (pairs with a < b).
        group_parent : (k,) int64, optional
            Parent group of each group (-1 for none): pairs in the same group or in a
            parent and child group are skipped. Default: only the same group.
        cell_size : float, optional
            Grid spacing; default the mean largest side of the visiting boxes.

        Returns
        -------
        (P, 2) int64
            Indices into set a and set b, in no particular order.
        """
        same_set = lower_b is None
        if same_set:
            lower_b, upper_b, elements_b, group_b = lower_a, upper_a, elements_a, group_a
        if len(lower_a) == 0 or len(lower_b) == 0:
            return np.zeros((0, 2), dtype=np.int64)
        if group_parent is None:
            n_groups = int(max(group_a.max(initial=-1), group_b.max(initial=-1))) + 1
            group_parent = np.full(max(n_groups, 1), -1, dtype=np.int64)
        origin = np.minimum(lower_a.min(axis=0), lower_b.min(axis=0))
        if cell_size is None:
            cell_size = float(np.mean(np.max(upper_b - lower_b, axis=1)))
        extent = float(np.max(np.maximum(upper_a.max(axis=0), upper_b.max(axis=0)) - origin))
        # a floor keeps the cell count per box bounded for degenerate (flat, static) input
        cell_size = max(cell_size, extent * 1e-6, np.finfo(float).tiny)
        inverse = 1.0 / cell_size
        n_items = int(_count_items(lower_a, upper_a, origin, inverse))
        wanted = 2 * n_items
        if self.table_size < wanted:
            size = _next_prime(wanted)
            self._stamps = np.zeros(size, dtype=np.int64)
            self._heads = np.full(size, -1, dtype=np.int64)
            self.reallocations += 1
        self._stamp += 1
        self.passes += 1
        return _grid_pairs(lower_a, upper_a, elements_a, group_a, lower_b, upper_b, elements_b, group_b,
                           same_set, group_parent, origin, inverse, self._stamps, self._heads,
                           self._stamp, n_items)


def brute_force_pairs(lower_a, upper_a, elements_a, group_a, lower_b=None, upper_b=None, elements_b=None,
                      group_b=None, *, group_parent=None) -> np.ndarray:
    """All overlapping box pairs by exhaustive comparison (reference for tests), same filters.

    Returns
    -------
    (P, 2) int64
        Sorted rows.
    """
    same_set = lower_b is None
    if same_set:
        lower_b, upper_b, elements_b, group_b = lower_a, upper_a, elements_a, group_a
    if group_parent is None:
        n_groups = int(max(group_a.max(initial=-1), group_b.max(initial=-1))) + 1
        group_parent = np.full(max(n_groups, 1), -1, dtype=np.int64)
    overlap = np.all((lower_a[:, None, :] <= upper_b[None, :, :]) & (lower_b[None, :, :] <= upper_a[:, None, :]),
                     axis=2)
    if same_set:
        overlap &= np.triu(np.ones_like(overlap), 1).astype(bool)
    shared = np.zeros_like(overlap)
    for p in range(elements_a.shape[1]):
        for q in range(elements_b.shape[1]):
            shared |= elements_a[:, p][:, None] == elements_b[:, q][None, :]
    ga = group_a[:, None]
    gb = group_b[None, :]
    both = (ga >= 0) & (gb >= 0)
    related = both & ((ga == gb) | (group_parent[np.maximum(ga, 0)] == gb) | (group_parent[np.maximum(gb, 0)] == ga))
    a, b = np.nonzero(overlap & ~shared & ~related)
    return np.stack([a, b], axis=1).astype(np.int64)
