"""Broad phase: overlapping pairs of axis-aligned boxes, two interchangeable methods.

Both return exactly the brute-force set of overlapping pairs after the same filters
(shared vertex; same or attached groups); only their cost differs.

- :func:`sweep_pairs` (default of :class:`~spica.ccd.CollisionDetector` with groups): two levels. The
  boxes of each group (organ) are bounded first; only group pairs that may collide (not
  the same group, not parent and child) and whose group boxes overlap are examined, and
  only on the elements of each group that meet the intersection of the two group boxes,
  by sort and sweep along the longest axis of that intersection. Elements spanning groups
  (group -1) form one extra group that meets every group and itself. For organs that are
  close but separate this never touches the (many) overlapping pairs inside one organ.
- :class:`HashGrid`: the time-stamped voxel grid of the paper, described below.

Hash grid: boxes of one set are inserted into every grid cell they overlap; boxes of the other set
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

__all__ = ["HashGrid", "brute_force_pairs", "element_boxes", "sweep_pairs"]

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
def _cell_range(lower, upper, index, origin, inverse):
    """Grid cells (i0, j0, k0, i1, j1, k1) covered by box ``index``, inclusive."""
    return (_cell(lower[index, 0], origin[0], inverse), _cell(lower[index, 1], origin[1], inverse),
            _cell(lower[index, 2], origin[2], inverse), _cell(upper[index, 0], origin[0], inverse),
            _cell(upper[index, 1], origin[1], inverse), _cell(upper[index, 2], origin[2], inverse))


@numba.njit
def _insert(a, lower_a, upper_a, origin, inverse, stamps, heads, stamp, item, item_next, item_element, item_cell):
    size = stamps.shape[0]
    i0, j0, k0, i1, j1, k1 = _cell_range(lower_a, upper_a, a, origin, inverse)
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
           origin, inverse, stamps, heads, stamp, item_next, item_element, item_cell, pairs, count, limit):
    """Append the pairs (a, b) with a < limit whose boxes overlap (reported in one cell)."""
    size = stamps.shape[0]
    i0, j0, k0, i1, j1, k1 = _cell_range(lower_b, upper_b, b, origin, inverse)
    for i in range(i0, i1 + 1):
        for j in range(j0, j1 + 1):
            for k in range(k0, k1 + 1):
                h = _bucket(i, j, k, size)
                if stamps[h] != stamp:
                    continue
                it = heads[h]
                while it >= 0:
                    a = item_element[it]
                    if a < limit and item_cell[it, 0] == i and item_cell[it, 1] == j and item_cell[it, 2] == k:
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
                                  item_cell, pairs, count, lower_a.shape[0])
            item = _insert(b, lower_a, upper_a, origin, inverse, stamps, heads, stamp, item, item_next,
                           item_element, item_cell)
    else:
        for a in range(lower_a.shape[0]):
            item = _insert(a, lower_a, upper_a, origin, inverse, stamps, heads, stamp, item, item_next,
                           item_element, item_cell)
        for b in range(lower_b.shape[0]):
            pairs, count = _visit(b, lower_a, upper_a, elements_a, group_a, lower_b, upper_b, elements_b, group_b,
                                  group_parent, origin, inverse, stamps, heads, stamp, item_next, item_element,
                                  item_cell, pairs, count, lower_a.shape[0])
    return pairs[:count].copy()


#: visiting sets from this size are split into _CHUNKS parts visited in parallel
PARALLEL_GRID_MIN = 8192
_CHUNKS = 32  # fixed, so the output order does not depend on the number of threads


@numba.njit(cache=True, nogil=True, parallel=True)
def _grid_pairs_parallel(lower_a, upper_a, elements_a, group_a, lower_b, upper_b, elements_b, group_b,
                         same_set, group_parent, origin, inverse, stamps, heads, stamp, n_items, capacity):
    """:func:`_grid_pairs` with every element inserted first, then the visiting set in chunks in
    parallel (a chunk's pairs in its own block of ``capacity`` rows; a full block is redone
    serially). Pairs come out chunk by chunk: the same order for any number of threads."""
    item_next = np.empty(n_items, dtype=np.int64)
    item_element = np.empty(n_items, dtype=np.int64)
    item_cell = np.empty((n_items, 3), dtype=np.int64)
    item = 0
    for a in range(lower_a.shape[0]):
        item = _insert(a, lower_a, upper_a, origin, inverse, stamps, heads, stamp, item, item_next,
                       item_element, item_cell)
    nb = lower_b.shape[0]
    size = (nb + _CHUNKS - 1) // _CHUNKS
    blocks = np.empty((_CHUNKS, capacity, 2), dtype=np.int64)
    counts = np.zeros(_CHUNKS, dtype=np.int64)
    for chunk in numba.prange(_CHUNKS):
        block = blocks[chunk]
        count = 0
        for b in range(chunk * size, min(nb, (chunk + 1) * size)):
            limit = b if same_set else lower_a.shape[0]
            block, count = _visit(b, lower_a, upper_a, elements_a, group_a, lower_b, upper_b, elements_b, group_b,
                                  group_parent, origin, inverse, stamps, heads, stamp, item_next, item_element,
                                  item_cell, block, count, limit)
            if block.shape[0] > capacity:  # grew beyond its block: redone below
                count = -1
                break
        counts[chunk] = count
    pieces = []
    for chunk in range(_CHUNKS):
        if counts[chunk] >= 0:
            pieces.append(blocks[chunk, :counts[chunk]].copy())
        else:
            pairs = np.empty((capacity, 2), dtype=np.int64)
            count = 0
            for b in range(chunk * size, min(nb, (chunk + 1) * size)):
                limit = b if same_set else lower_a.shape[0]
                pairs, count = _visit(b, lower_a, upper_a, elements_a, group_a, lower_b, upper_b, elements_b,
                                      group_b, group_parent, origin, inverse, stamps, heads, stamp, item_next,
                                      item_element, item_cell, pairs, count, limit)
            pieces.append(pairs[:count].copy())
    total = 0
    for piece in pieces:
        total += piece.shape[0]
    out = np.empty((total, 2), dtype=np.int64)
    start = 0
    for piece in pieces:
        out[start:start + piece.shape[0]] = piece
        start += piece.shape[0]
    return out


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
        self._last_pairs = 0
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
        if len(lower_b) >= PARALLEL_GRID_MIN and numba.get_num_threads() > 1:
            # room for twice the pairs per chunk of the previous parallel pass (or 8 a box)
            capacity = max(64, 2 * self._last_pairs // _CHUNKS, 8 * len(lower_b) // _CHUNKS)
            pairs = _grid_pairs_parallel(lower_a, upper_a, elements_a, group_a, lower_b, upper_b, elements_b,
                                         group_b, same_set, group_parent, origin, inverse, self._stamps,
                                         self._heads, self._stamp, n_items, capacity)
            self._last_pairs = len(pairs)
            return pairs
        return _grid_pairs(lower_a, upper_a, elements_a, group_a, lower_b, upper_b, elements_b, group_b,
                           same_set, group_parent, origin, inverse, self._stamps, self._heads,
                           self._stamp, n_items)


@numba.njit
def _group_lists(group, k):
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
def _group_boxes(lower, upper, start, order, k):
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
def _meets(lower, upper, e, box_lower, box_upper):
    for d in range(3):
        if lower[e, d] > box_upper[d] or box_lower[d] > upper[e, d]:
            return False
    return True


@numba.njit
def _restrict(lower, upper, start, order, g, box_lower, box_upper, out):
    """Elements of group g whose boxes meet the box; written to out, returns their count."""
    n = 0
    for i in range(start[g], start[g + 1]):
        e = order[i]
        if _meets(lower, upper, e, box_lower, box_upper):
            out[n] = e
            n += 1
    return n


@numba.njit(inline="always")
def _overlap(a, b, lower_a, upper_a, lower_b, upper_b):
    for d in range(3):
        if lower_a[a, d] > upper_b[b, d] or lower_b[b, d] > upper_a[a, d]:
            return False
    return True


@numba.njit
def _emit(a, b, elements_a, group_a, elements_b, group_b, group_parent, same_set, pairs, count):
    """Append (a, b) (ordered when one set) unless the filters skip it."""
    if _filtered(a, b, elements_a, elements_b, group_a, group_b, group_parent):
        return pairs, count
    if count == pairs.shape[0]:
        grown = np.empty((2 * pairs.shape[0], 2), dtype=np.int64)
        grown[:count] = pairs[:count]
        pairs = grown
    if same_set and b < a:
        a, b = b, a
    pairs[count, 0] = a
    pairs[count, 1] = b
    return pairs, count + 1


@numba.njit
def _sort_by_key(keys, items, n):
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


@_jit
def _sweep_pairs(lower_a, upper_a, elements_a, group_a, lower_b, upper_b, elements_b, group_b, same_set,
                 group_parent):
    k = group_parent.shape[0]
    start_a, order_a = _group_lists(group_a, k)
    box_lower_a, box_upper_a, sides_a = _group_boxes(lower_a, upper_a, start_a, order_a, k)
    if same_set:
        start_b, order_b, box_lower_b, box_upper_b, sides_b = start_a, order_a, box_lower_a, box_upper_a, sides_a
    else:
        start_b, order_b = _group_lists(group_b, k)
        box_lower_b, box_upper_b, sides_b = _group_boxes(lower_b, upper_b, start_b, order_b, k)
    list_a = np.empty(lower_a.shape[0], dtype=np.int64)
    list_b = np.empty(lower_b.shape[0], dtype=np.int64)
    key_a = np.empty(lower_a.shape[0])
    key_b = np.empty(lower_b.shape[0])
    meet_lower = np.empty(3)
    meet_upper = np.empty(3)
    pairs = np.empty((1024, 2), dtype=np.int64)
    count = 0
    for g in range(k + 1):
        if start_a[g + 1] == start_a[g]:
            continue
        for h in range(g if same_set else 0, k + 1):
            if start_b[h + 1] == start_b[h]:
                continue
            if g == h and g < k:
                continue  # one group
            if g < k and h < k and (group_parent[g] == h or group_parent[h] == g):
                continue  # attached groups
            overlap = True
            for d in range(3):
                meet_lower[d] = max(box_lower_a[g, d], box_lower_b[h, d])
                meet_upper[d] = min(box_upper_a[g, d], box_upper_b[h, d])
                if meet_lower[d] > meet_upper[d]:
                    overlap = False
            if not overlap:
                continue
            # sweep axis: the most elements side by side (extent over mean element side)
            longest = 0
            best = -1.0
            na_all = start_a[g + 1] - start_a[g]
            nb_all = start_b[h + 1] - start_b[h]
            for d in range(3):
                side = sides_a[g, d] / na_all + sides_b[h, d] / nb_all
                score = (meet_upper[d] - meet_lower[d]) / side if side > 0.0 else np.inf
                if score > best:
                    best = score
                    longest = d
            # every overlapping pair (a in g, b in h) meets inside the intersection of the group boxes
            na = _restrict(lower_a, upper_a, start_a, order_a, g, meet_lower, meet_upper, list_a)
            if na == 0:
                continue
            if same_set and g == h:
                # mixed elements among themselves: one sorted list, each pair once
                for i in range(na):
                    key_a[i] = lower_a[list_a[i], longest]
                _sort_by_key(key_a, list_a, na)
                for i in range(na):
                    a = list_a[i]
                    top = upper_a[a, longest]
                    for j in range(i + 1, na):
                        if key_a[j] > top:
                            break
                        b = list_a[j]
                        if _overlap(a, b, lower_a, upper_a, lower_a, upper_a):
                            pairs, count = _emit(a, b, elements_a, group_a, elements_a, group_a, group_parent,
                                                 same_set, pairs, count)
                continue
            nb = _restrict(lower_b, upper_b, start_b, order_b, h, meet_lower, meet_upper, list_b)
            if nb == 0:
                continue
            for i in range(na):
                key_a[i] = lower_a[list_a[i], longest]
            for j in range(nb):
                key_b[j] = lower_b[list_b[j], longest]
            _sort_by_key(key_a, list_a, na)
            _sort_by_key(key_b, list_b, nb)
            sorted_a, sorted_b, low_a, low_b = list_a, list_b, key_a, key_b
            # pairs with lower_a <= lower_b <= upper_a along the axis ...
            first = 0
            for i in range(na):
                a = sorted_a[i]
                while first < nb and low_b[first] < low_a[i]:
                    first += 1
                top = upper_a[a, longest]
                for j in range(first, nb):
                    if low_b[j] > top:
                        break
                    b = sorted_b[j]
                    if _overlap(a, b, lower_a, upper_a, lower_b, upper_b):
                        pairs, count = _emit(a, b, elements_a, group_a, elements_b, group_b, group_parent,
                                             same_set, pairs, count)
            # ... and those with lower_b < lower_a <= upper_b: each overlapping pair exactly once
            first = 0
            for j in range(nb):
                b = sorted_b[j]
                while first < na and low_a[first] <= low_b[j]:
                    first += 1
                top = upper_b[b, longest]
                for i in range(first, na):
                    if low_a[i] > top:
                        break
                    a = sorted_a[i]
                    if _overlap(a, b, lower_a, upper_a, lower_b, upper_b):
                        pairs, count = _emit(a, b, elements_a, group_a, elements_b, group_b, group_parent,
                                             same_set, pairs, count)
    return pairs[:count].copy()


def _default_parent(group_a, group_b):
    n_groups = int(max(group_a.max(initial=-1), group_b.max(initial=-1))) + 1
    return np.full(max(n_groups, 1), -1, dtype=np.int64)


def _sorted_rows(pairs, n_b):
    if len(pairs) < 2:
        return pairs
    return np.ascontiguousarray(pairs[np.argsort(pairs[:, 0] * max(n_b, 1) + pairs[:, 1], kind="stable")])


def sweep_pairs(lower_a, upper_a, elements_a, group_a, lower_b=None, upper_b=None, elements_b=None,
                group_b=None, *, group_parent=None) -> np.ndarray:
    """Overlapping box pairs by group boxes, then sort and sweep inside each group pair.

    Same arguments, filters and answer as :meth:`HashGrid.pairs` and
    :func:`brute_force_pairs`; boxes must satisfy ``lower <= upper``.

    Parameters
    ----------
    lower_a, upper_a : (na, 3) float64
        Box corners of the first set.
    elements_a : (na, ka) int64
        Mesh vertices of each element; pairs sharing a vertex are skipped.
    group_a : (na,) int64
        Group of each element, -1 for an element spanning several groups (never skipped).
    lower_b, upper_b, elements_b, group_b : optional
        The second set; omitted means set a against itself (pairs with a < b).
    group_parent : (k,) int64, optional
        Parent group of each group (-1 for none), covering every group id used: pairs in
        the same group or in a parent and child group are skipped. Default: only the
        same group.

    Returns
    -------
    (P, 2) int64
        Indices into set a and set b, rows sorted.

    Notes
    -----
    Work is spent only where groups meet: the elements of group g that meet the
    intersection of the boxes of g and h, swept along that intersection's longest axis.
    Pairs inside one group are never enumerated. Without groups (all -1) this is a plain
    sort and sweep of the whole set along its longest axis.
    """
    same_set = lower_b is None
    if same_set:
        lower_b, upper_b, elements_b, group_b = lower_a, upper_a, elements_a, group_a
    if len(lower_a) == 0 or len(lower_b) == 0:
        return np.zeros((0, 2), dtype=np.int64)
    if group_parent is None:
        group_parent = _default_parent(group_a, group_b)
    group_parent = np.ascontiguousarray(group_parent, dtype=np.int64)
    pairs = _sweep_pairs(lower_a, upper_a, elements_a, group_a, lower_b, upper_b, elements_b, group_b,
                         same_set, group_parent)
    return _sorted_rows(pairs, len(lower_b))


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
