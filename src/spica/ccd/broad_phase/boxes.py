"""Boxes of elements and of groups, and the tests and orders the broad phases share.

An *element* is a row of mesh vertex indices (a vertex, an edge, a face); its box bounds its
vertices at both ends of a step. Elements belong to *groups* (organs; -1 for an element spanning
groups). The helpers here are what :mod:`~spica.ccd.broad_phase.sweep`,
:mod:`~spica.ccd.broad_phase.hash_grid` and :mod:`~spica.ccd.broad_phase.coherent_sweep` have in
common, public because :mod:`spica.ccd.intersections` and :mod:`spica.collisions.contact` build on
them too: the element boxes, the lists and boxes of each group's elements, the boxes of runs of
consecutive elements, the overlap tests, the pair filter, and the element order that keeps a run's
elements close.
"""

from __future__ import annotations

import numba
import numpy as np

__all__ = ["element_bounds", "element_boxes", "pair_skipped", "group_lists", "group_boxes", "box_meets", "RUN",
           "run_boxes", "elements_meeting", "boxes_overlap", "sort_by_key", "skip_matrix", "default_parent",
           "sorted_rows", "group_order", "grown_rows"]

_jit = numba.njit(cache=True, nogil=True)


@numba.njit(inline="always")
def element_bounds(vertices_t0, vertices_t1, elements, e, d, enlarge, margin):
    """Element ``e``'s extent along axis ``d`` over both positions, moved outward as in :func:`element_boxes`."""
    lo = np.inf
    hi = -np.inf
    for q in range(elements.shape[1]):
        v = elements[e, q]
        lo = min(lo, vertices_t0[v, d], vertices_t1[v, d])
        hi = max(hi, vertices_t0[v, d], vertices_t1[v, d])
    if enlarge > 0.0 or margin > 0.0:
        lo = lo - (enlarge + abs(lo) * margin)
        hi = hi + (enlarge + abs(hi) * margin)
    return lo, hi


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
            lower[e, d], upper[e, d] = element_bounds(vertices_t0, vertices_t1, elements, e, d, enlarge, margin)
    return lower, upper


@numba.njit(inline="always")  # no call (nor reference counting of its arrays) per pair
def pair_skipped(a, b, elements_a, elements_b, group_a, group_b, group_parent):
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


@_jit  # cached: also called from Python (pressing, intersecting_groups)
def group_lists(group, k):
    """CSR lists of element indices per group (mixed, -1, last as group k), ascending within a group."""
    counts = np.zeros(k + 2, dtype=np.int64)
    for e in range(group.shape[0]):
        g = group[e] if group[e] >= 0 else k
        counts[g + 1] += 1
    for g in range(k + 1):
        counts[g + 1] += counts[g]
    fill = counts[:-1].copy()
    order = np.empty(group.shape[0], dtype=np.int64)
    for e in range(group.shape[0]):
        g = group[e] if group[e] >= 0 else k
        order[fill[g]] = e
        fill[g] += 1
    return counts, order


@numba.njit
def group_boxes(lower, upper, start, order, k):
    """Bounding box of each group's element boxes (empty groups: +inf lower, -inf upper), and the
    summed side lengths of its elements along each axis."""
    box_lower = np.full((k + 1, 3), np.inf)
    box_upper = np.full((k + 1, 3), -np.inf)
    sides = np.zeros((k + 1, 3))
    for g in range(k + 1):
        for i in range(start[g], start[g + 1]):
            e = order[i]
            for d in range(3):
                box_lower[g, d] = min(box_lower[g, d], lower[e, d])
                box_upper[g, d] = max(box_upper[g, d], upper[e, d])
                sides[g, d] += upper[e, d] - lower[e, d]
    return box_lower, box_upper, sides


@numba.njit
def box_meets(lower, upper, e, box_lower, box_upper):
    """True when box ``e`` of ``lower``, ``upper`` ((n, 3)) and the box ``box_lower``, ``box_upper`` ((3,))
    overlap (closed boxes)."""
    for d in range(3):
        if lower[e, d] > box_upper[d] or box_lower[d] > upper[e, d]:
            return False
    return True


#: elements of a group's list bounded together (consecutive in mesh order: close in space). On the
#: default ear's steps 4 settles edge pairs faster than the element sweep, 16 slower (runs too wide)
RUN = 4


@numba.njit
def run_boxes(lower, upper, start, order, k):
    """Boxes of runs of RUN consecutive elements of each group's list: run r of group g covers
    list positions ``start[g] + RUN (r - first[g])`` on (up to ``start[g + 1]``)."""
    first = np.empty(k + 2, dtype=np.int64)
    n = 0
    for g in range(k + 1):
        first[g] = n
        n += (start[g + 1] - start[g] + RUN - 1) // RUN
    first[k + 1] = n
    run_lower = np.full((n, 3), np.inf)
    run_upper = np.full((n, 3), -np.inf)
    for g in range(k + 1):
        for i in range(start[g], start[g + 1]):
            r = first[g] + (i - start[g]) // RUN
            e = order[i]
            for d in range(3):
                run_lower[r, d] = min(run_lower[r, d], lower[e, d])
                run_upper[r, d] = max(run_upper[r, d], upper[e, d])
    return first, run_lower, run_upper


@numba.njit
def elements_meeting(lower, upper, start, order, g, box_lower, box_upper, out, runs):
    """Elements of group g whose boxes meet the box; written to out (in list order), returns their
    count. Runs whose box misses it are skipped whole."""
    first, run_lower, run_upper = runs
    n = 0
    for r in range(first[g], first[g + 1]):
        if not box_meets(run_lower, run_upper, r, box_lower, box_upper):
            continue
        begin = start[g] + (r - first[g]) * RUN
        for i in range(begin, min(begin + RUN, start[g + 1])):
            e = order[i]
            if box_meets(lower, upper, e, box_lower, box_upper):
                out[n] = e
                n += 1
    return n


@numba.njit(inline="always")
def boxes_overlap(a, b, lower_a, upper_a, lower_b, upper_b):
    """True when box ``a`` of set a and box ``b`` of set b ((n, 3) corners each) overlap (closed boxes)."""
    for d in range(3):
        if lower_a[a, d] > upper_b[b, d] or lower_b[b, d] > upper_a[a, d]:
            return False
    return True


@numba.njit
def grown_rows(rows, count):
    """A copy of the (n, k) int64 ``rows`` with room for 2 n rows, its first ``count`` rows copied. The copy
    is a loop: an array assignment would also compile numba's shape-mismatch error, seconds from a cold
    cache."""
    grown = np.empty((2 * rows.shape[0], rows.shape[1]), dtype=np.int64)
    for i in range(count):
        for j in range(rows.shape[1]):
            grown[i, j] = rows[i, j]
    return grown


@numba.njit
def sort_by_key(keys, items, n):
    """Sort keys[:n] ascending in place, moving items[:n] along (quicksort, insertion sort below 16)."""
    stack = np.empty(128, dtype=np.int64)
    top = 0
    left, right = 0, n - 1
    while True:
        while right - left >= 16:
            middle = (left + right) >> 1
            # median of three as pivot
            if keys[middle] < keys[left]:
                keys[middle], keys[left] = keys[left], keys[middle]
                items[middle], items[left] = items[left], items[middle]
            if keys[right] < keys[left]:
                keys[right], keys[left] = keys[left], keys[right]
                items[right], items[left] = items[left], items[right]
            if keys[right] < keys[middle]:
                keys[right], keys[middle] = keys[middle], keys[right]
                items[right], items[middle] = items[middle], items[right]
            pivot = keys[middle]
            i, j = left, right
            while i <= j:
                while keys[i] < pivot:
                    i += 1
                while keys[j] > pivot:
                    j -= 1
                if i <= j:
                    keys[i], keys[j] = keys[j], keys[i]
                    items[i], items[j] = items[j], items[i]
                    i += 1
                    j -= 1
            # continue with the smaller part, keep the larger one: the stack stays O(log n)
            if j - left < right - i:
                stack[top] = i
                stack[top + 1] = right
                right = j
            else:
                stack[top] = left
                stack[top + 1] = j
                left = i
            top += 2
        for i in range(left + 1, right + 1):
            key = keys[i]
            item = items[i]
            j = i - 1
            while j >= left and keys[j] > key:
                keys[j + 1] = keys[j]
                items[j + 1] = items[j]
                j -= 1
            keys[j + 1] = key
            items[j + 1] = item
        if top == 0:
            return
        top -= 2
        left = stack[top]
        right = stack[top + 1]


def skip_matrix(group_skip, k):
    """(k, k) bool of the caller's group pairs to skip, or (0, 0) for none."""
    if group_skip is None:
        return np.zeros((0, 0), dtype=np.bool_)
    group_skip = np.asarray(group_skip, dtype=bool)
    if group_skip.ndim != 2 or group_skip.shape[0] != group_skip.shape[1] or group_skip.shape[0] < k:
        raise ValueError(f"group_skip: a square boolean matrix of at least ({k}, {k}) expected, got {group_skip.shape}")
    return np.ascontiguousarray(group_skip[:k, :k])


def default_parent(group_a, group_b):
    """(k,) int64 of -1: no group has a parent, for every group id of either set (at least one entry)."""
    n_groups = int(max(group_a.max(initial=-1), group_b.max(initial=-1))) + 1
    return np.full(max(n_groups, 1), -1, dtype=np.int64)


def sorted_rows(pairs, n_b):
    """The (P, 2) int64 rows of ``pairs`` sorted by (a, b), ``n_b`` the size of set b: the order
    :func:`sweep_pairs` returns whatever order its groups were visited in."""
    if len(pairs) < 2:
        return pairs
    return np.ascontiguousarray(pairs[np.argsort(pairs[:, 0] * max(n_b, 1) + pairs[:, 1], kind="stable")])


def group_order(group: np.ndarray, centres: np.ndarray) -> np.ndarray:
    """A spatially coherent order of elements for :func:`sweep_pairs`: by group, and inside a group
    along a Morton (Z-order) curve of their centres in the group's own box.

    :func:`sweep_pairs` bounds runs of consecutive elements together; listed in this order, a run's
    elements are close in every direction (in mesh order they follow a row: long thin runs, and
    far apart in memory when rows are long). Any order gives the same pairs.

    Parameters
    ----------
    group : (n,) int64
        Group of each element, -1 for mixed (listed last).
    centres : (n, 3) float
        A point of each element.

    Returns
    -------
    (n,) int64
        A permutation of the elements.
    """
    group = np.asarray(group, dtype=np.int64)
    centres = np.asarray(centres, dtype=np.float64)
    if len(group) == 0:
        return np.zeros(0, dtype=np.int64)
    label = np.where(group >= 0, group, group.max() + 1)
    k = int(label.max()) + 1
    lower = np.full((k, 3), np.inf)
    upper = np.full((k, 3), -np.inf)
    np.minimum.at(lower, label, centres)
    np.maximum.at(upper, label, centres)
    span = (upper - lower).max(axis=1)
    span = np.where(span > 0, span, 1.0)
    cells = np.clip(((centres - lower[label]) / span[label, None] * 1023.0).astype(np.int64), 0, 1023)
    code = _spread_bits(cells[:, 0]) | (_spread_bits(cells[:, 1]) << 1) | (_spread_bits(cells[:, 2]) << 2)
    return np.lexsort((np.arange(len(group)), code, label)).astype(np.int64)


def _spread_bits(x: np.ndarray) -> np.ndarray:
    """10-bit integers with two zero bits put after each bit (for a 30-bit Morton code)."""
    x = x & 0x3FF
    x = (x | (x << 16)) & 0x030000FF
    x = (x | (x << 8)) & 0x0300F00F
    x = (x | (x << 4)) & 0x030C30C3
    return (x | (x << 2)) & 0x09249249
