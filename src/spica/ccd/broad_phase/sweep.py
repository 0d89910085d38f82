"""Broad phase by group boxes, then sort and sweep: :func:`sweep_pairs`, for elements in groups.

Only group pairs that may collide (not one group, not parent and child, not skipped) and whose
group boxes overlap are examined; inside them, runs of consecutive elements
(:func:`~spica.ccd.broad_phase.boxes.run_boxes`) that meet the intersection of the two group
boxes are sorted and swept along one axis, and only the elements of overlapping runs are
compared. Close organs that do not touch are settled by their runs' boxes, and the many
overlapping pairs inside one organ are never enumerated. The method: ``docs/explanation/ccd.md``
("Sort and sweep").
"""

from __future__ import annotations

import numba
import numpy as np

from spica.ccd.broad_phase.boxes import (RUN, box_meets, boxes_overlap, default_parent, elements_meeting, group_boxes,
                                         group_lists, grown_rows, pair_skipped, run_boxes, skip_matrix, sort_by_key,
                                         sorted_rows)

__all__ = ["sweep_pairs", "sweep_structure", "swept_pairs"]

_jit = numba.njit(cache=True, nogil=True)


@numba.njit
def _emit(a, b, elements_a, group_a, elements_b, group_b, group_parent, same_set, pairs, count):
    """Append (a, b) (ordered when one set) unless the filters skip it."""
    if pair_skipped(a, b, elements_a, elements_b, group_a, group_b, group_parent):
        return pairs, count
    if count == pairs.shape[0]:
        pairs = grown_rows(pairs, count)
    if same_set and b < a:
        a, b = b, a
    pairs[count, 0] = a
    pairs[count, 1] = b
    return pairs, count + 1


@numba.njit
def _meeting_runs(runs, g, box_lower, box_upper, out):
    """Runs of group g whose boxes meet the box, written to out in run order; returns their count."""
    first, run_lower, run_upper = runs
    n = 0
    for r in range(first[g], first[g + 1]):
        if box_meets(run_lower, run_upper, r, box_lower, box_upper):
            out[n] = r
            n += 1
    return n


#: rounds of narrowing two groups' meeting runs to the box of the other's (see _sweep_runs); on the
#: default ear one round halves the runs swept and leaves 80 % of the group pairs with none, a second
#: takes a fifth of the rest
_NARROWING_ROUNDS = 2


@numba.njit
def _runs_box(run_lower, run_upper, runs, n, box_lower, box_upper):
    """Bounding box of the runs runs[:n], into box_lower and box_upper."""
    for d in range(3):
        box_lower[d] = np.inf
        box_upper[d] = -np.inf
    for i in range(n):
        r = runs[i]
        for d in range(3):
            box_lower[d] = min(box_lower[d], run_lower[r, d])
            box_upper[d] = max(box_upper[d], run_upper[r, d])


@numba.njit
def _kept_meeting(run_lower, run_upper, runs, n, box_lower, box_upper):
    """Keep (in order) the runs of runs[:n] whose boxes meet the box; returns their count."""
    m = 0
    for i in range(n):
        if box_meets(run_lower, run_upper, runs[i], box_lower, box_upper):
            runs[m] = runs[i]
            m += 1
    return m


@numba.njit
def _sorted_runs(run_lower, runs, n, axis, keys):
    """Sort runs[:n] by their lower corner along axis (written to keys)."""
    for i in range(n):
        keys[i] = run_lower[runs[i], axis]
    sort_by_key(keys, runs, n)


@numba.njit
def _run_pair(ra, rb, g, h, lower_a, upper_a, elements_a, group_a, start_a, order_a, runs_a, lower_b, upper_b,
              elements_b, group_b, start_b, order_b, runs_b, same_set, group_parent, pairs, count):
    """Emit the overlapping element pairs of run ra (of group g, set a) and run rb (of group h, set b)."""
    begin_a = start_a[g] + (ra - runs_a[0][g]) * RUN
    begin_b = start_b[h] + (rb - runs_b[0][h]) * RUN
    box_lower, box_upper = runs_b[1][rb], runs_b[2][rb]
    for i in range(begin_a, min(begin_a + RUN, start_a[g + 1])):
        a = order_a[i]
        if not box_meets(lower_a, upper_a, a, box_lower, box_upper):
            continue
        for j in range(begin_b, min(begin_b + RUN, start_b[h + 1])):
            b = order_b[j]
            if boxes_overlap(a, b, lower_a, upper_a, lower_b, upper_b):
                pairs, count = _emit(a, b, elements_a, group_a, elements_b, group_b, group_parent, same_set,
                                     pairs, count)
    return pairs, count


@numba.njit
def _sweep_runs(g, h, axis, meet_lower, meet_upper, lower_a, upper_a, elements_a, group_a, start_a, order_a, runs_a,
                lower_b, upper_b, elements_b, group_b, start_b, order_b, runs_b, same_set, group_parent,
                run_list_a, run_list_b, run_key_a, run_key_b, box_lower, box_upper, pairs, count):
    """Overlapping element pairs of groups g (set a) and h (set b), two groups or two sets.

    Every overlapping pair meets inside the intersection of the two group boxes, so only the runs
    (:func:`run_boxes`) that meet it take part. Each side's runs are then narrowed to those that
    meet the box of the other side's (:data:`_NARROWING_ROUNDS` times, in turn): a run of an
    overlapping run pair lies in the other side's list, so in its box, and survives. The rest are
    sorted and swept along ``axis``, and the elements of each overlapping run pair are tested
    against each other. A run's box bounds its elements, so every overlapping element pair lies in
    an overlapping run pair; an element is in one run, so each pair is found once. Close organs
    that do not touch are settled by run boxes. ``box_lower``, ``box_upper``: (3,) scratch.
    """
    lower_run_a, upper_run_a, lower_run_b, upper_run_b = runs_a[1], runs_a[2], runs_b[1], runs_b[2]
    na = _meeting_runs(runs_a, g, meet_lower, meet_upper, run_list_a)
    if na == 0:
        return pairs, count
    nb = _meeting_runs(runs_b, h, meet_lower, meet_upper, run_list_b)
    for _ in range(_NARROWING_ROUNDS):
        if nb == 0:
            return pairs, count
        _runs_box(lower_run_b, upper_run_b, run_list_b, nb, box_lower, box_upper)
        na = _kept_meeting(lower_run_a, upper_run_a, run_list_a, na, box_lower, box_upper)
        if na == 0:
            return pairs, count
        _runs_box(lower_run_a, upper_run_a, run_list_a, na, box_lower, box_upper)
        nb = _kept_meeting(lower_run_b, upper_run_b, run_list_b, nb, box_lower, box_upper)
    if nb == 0:
        return pairs, count
    _sorted_runs(lower_run_a, run_list_a, na, axis, run_key_a)
    _sorted_runs(lower_run_b, run_list_b, nb, axis, run_key_b)
    # side 0: run pairs with lower_a <= lower_b <= upper_a along the axis; side 1: lower_b < lower_a <= upper_b.
    # Together each overlapping run pair exactly once.
    for side in range(2):
        if side == 0:
            list_p, key_p, upper_p, n_p, list_q, key_q, n_q = run_list_a, run_key_a, upper_run_a, na, run_list_b, run_key_b, nb
        else:
            list_p, key_p, upper_p, n_p, list_q, key_q, n_q = run_list_b, run_key_b, upper_run_b, nb, run_list_a, run_key_a, na
        first = 0
        for p in range(n_p):
            while first < n_q and (key_q[first] < key_p[p] or (side == 1 and key_q[first] == key_p[p])):
                first += 1
            top = upper_p[list_p[p], axis]
            for q in range(first, n_q):
                if key_q[q] > top:
                    break
                ra, rb = (list_p[p], list_q[q]) if side == 0 else (list_q[q], list_p[p])
                if boxes_overlap(ra, rb, lower_run_a, upper_run_a, lower_run_b, upper_run_b):
                    pairs, count = _run_pair(ra, rb, g, h, lower_a, upper_a, elements_a, group_a, start_a, order_a,
                                             runs_a, lower_b, upper_b, elements_b, group_b, start_b, order_b,
                                             runs_b, same_set, group_parent, pairs, count)
    return pairs, count


@_jit
def _sweep_pairs(lower_a, upper_a, elements_a, group_a, lower_b, upper_b, elements_b, group_b, same_set,
                 group_parent, group_skip):
    k = group_parent.shape[0]
    structure_a = sweep_structure(lower_a, upper_a, group_a, k)
    structure_b = structure_a if same_set else sweep_structure(lower_b, upper_b, group_b, k)
    return swept_pairs(lower_a, upper_a, elements_a, group_a, structure_a, lower_b, upper_b, elements_b, group_b,
                        structure_b, same_set, group_parent, group_skip)


@_jit
def sweep_structure(lower, upper, group, k):
    """What the sweep knows of one set before it pairs: each group's list of elements (CSR ``start``,
    ``order``), its box and summed element sides, and its runs' boxes."""
    start, order = group_lists(group, k)
    box_lower, box_upper, sides = group_boxes(lower, upper, start, order, k)
    return start, order, box_lower, box_upper, sides, run_boxes(lower, upper, start, order, k)


@_jit
def swept_pairs(lower_a, upper_a, elements_a, group_a, structure_a, lower_b, upper_b, elements_b, group_b,
                 structure_b, same_set, group_parent, group_skip):
    """The pairs of :func:`sweep_pairs` from the two sets' :func:`sweep_structure` (the same one
    for one set)."""
    k = group_parent.shape[0]
    skipping = group_skip.shape[0] > 0
    start_a, order_a, box_lower_a, box_upper_a, sides_a, runs_a = structure_a
    start_b, order_b, box_lower_b, box_upper_b, sides_b, runs_b = structure_b
    list_a = np.empty(lower_a.shape[0], dtype=np.int64)
    key_a = np.empty(lower_a.shape[0])
    run_list_a = np.empty(runs_a[1].shape[0], dtype=np.int64)
    run_list_b = np.empty(runs_b[1].shape[0], dtype=np.int64)
    run_key_a = np.empty(runs_a[1].shape[0])
    run_key_b = np.empty(runs_b[1].shape[0])
    meet_lower = np.empty(3)
    meet_upper = np.empty(3)
    box_lower = np.empty(3)
    box_upper = np.empty(3)
    pairs = np.empty((1024, 2), dtype=np.int64)
    count = np.int64(0)  # not a literal, nor `longest` below: numba would compile the callees for it too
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
            if skipping and g < k and h < k and (group_skip[g, h] or group_skip[h, g]):
                continue  # a pair the caller does not ask about
            overlap = True
            for d in range(3):
                meet_lower[d] = max(box_lower_a[g, d], box_lower_b[h, d])
                meet_upper[d] = min(box_upper_a[g, d], box_upper_b[h, d])
                if meet_lower[d] > meet_upper[d]:
                    overlap = False
            if not overlap:
                continue
            # sweep axis: the most elements side by side (extent over mean element side)
            longest = np.int64(0)
            best = -1.0
            na_all = start_a[g + 1] - start_a[g]
            nb_all = start_b[h + 1] - start_b[h]
            for d in range(3):
                side = sides_a[g, d] / na_all + sides_b[h, d] / nb_all
                score = (meet_upper[d] - meet_lower[d]) / side if side > 0.0 else np.inf
                if score > best:
                    best = score
                    longest = d
            if same_set and g == h:
                na = elements_meeting(lower_a, upper_a, start_a, order_a, g, meet_lower, meet_upper, list_a, runs_a)
                # mixed elements among themselves: one sorted list, each pair once
                for i in range(na):
                    key_a[i] = lower_a[list_a[i], longest]
                sort_by_key(key_a, list_a, na)
                for i in range(na):
                    a = list_a[i]
                    top = upper_a[a, longest]
                    for j in range(i + 1, na):
                        if key_a[j] > top:
                            break
                        b = list_a[j]
                        if boxes_overlap(a, b, lower_a, upper_a, lower_a, upper_a):
                            pairs, count = _emit(a, b, elements_a, group_a, elements_a, group_a, group_parent,
                                                 same_set, pairs, count)
                continue
            pairs, count = _sweep_runs(g, h, longest, meet_lower, meet_upper, lower_a, upper_a, elements_a, group_a,
                                       start_a, order_a, runs_a, lower_b, upper_b, elements_b, group_b, start_b,
                                       order_b, runs_b, same_set, group_parent, run_list_a, run_list_b, run_key_a,
                                       run_key_b, box_lower, box_upper, pairs, count)
    return pairs[:count].copy()


def sweep_pairs(lower_a, upper_a, elements_a, group_a, lower_b=None, upper_b=None, elements_b=None,
                group_b=None, *, group_parent=None, group_skip=None) -> np.ndarray:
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
    group_skip : (k, k) bool, optional
        Group pairs the caller does not ask about: pairs of elements of groups ``g`` and ``h``
        with ``group_skip[g, h] or group_skip[h, g]`` are skipped too (never examined: their
        group boxes are not even compared). Default: none.

    Returns
    -------
    (P, 2) int64
        Indices into set a and set b, rows sorted.

    Notes
    -----
    Work is spent only where groups meet: the runs of group g that meet the intersection
    of the boxes of g and h, swept along an axis of that intersection against those of h,
    then the elements of overlapping runs. Pairs inside one group are never enumerated.
    Elements spanning groups (-1) among themselves: a plain sort and sweep.
    """
    same_set = lower_b is None
    if same_set:
        lower_b, upper_b, elements_b, group_b = lower_a, upper_a, elements_a, group_a
    if len(lower_a) == 0 or len(lower_b) == 0:
        return np.zeros((0, 2), dtype=np.int64)
    if group_parent is None:
        group_parent = default_parent(group_a, group_b)
    group_parent = np.ascontiguousarray(group_parent, dtype=np.int64)
    pairs = _sweep_pairs(lower_a, upper_a, elements_a, group_a, lower_b, upper_b, elements_b, group_b,
                         same_set, group_parent, skip_matrix(group_skip, len(group_parent)))
    return sorted_rows(pairs, len(lower_b))
