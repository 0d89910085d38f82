"""The narrow phase's drivers: batches of queries through the filter and the interval search.

Each query is first offered to the quick rejection, then to the filter-driven search
(:mod:`~spica.ccd.narrow_phase.filter`), or to the interval search alone
(:mod:`~spica.ccd.narrow_phase.arithmetic`) where the filter's range condition fails. The kernels
run batches of queries given as rows of mesh vertex indices, on one thread or in parallel blocks
(from :data:`PARALLEL_MIN` queries, read here at each call), each compiled for one explicit
signature when first called. On top: the public entry points, :func:`vertex_face_ccd` and
:func:`edge_edge_ccd` on point arrays, :func:`pairs_ccd` and :func:`segments_earliest_toi` on
the rows of one mesh, :func:`query_points` on stacked queries with a choice of method.
"""

from __future__ import annotations

import functools

import numba
import numpy as np

from spica.ccd.narrow_phase.arithmetic import (MAX_DEPTH, SLOTS, ieee_jit, interval_search, setup_edge_edge,
                                               setup_vertex_face)
from spica.ccd.narrow_phase.filter import filter_search, filter_setup_edge_edge, filter_setup_vertex_face, quick_free
from spica.errors import InputError

__all__ = ["vertex_face_ccd", "edge_edge_ccd", "query_points", "pairs_ccd", "segments_earliest_toi", "check_distance",
           "preload", "MODES", "PARALLEL_MIN"]


def _jit_signature(signature, parallel=False):
    """Kernels compiled for one explicit signature, when first called (:class:`_OnFirstCall`)."""
    return lambda function: _OnFirstCall(function, signature, parallel)


class _OnFirstCall:
    """A kernel for one explicit signature, compiled or loaded from numba's cache when first called,
    not at import: a run loads only the kernels it calls (the default run one of the four)."""

    def __init__(self, function, signature, parallel: bool) -> None:
        functools.update_wrapper(self, function)
        self._options = dict(cache=True, nogil=True, fastmath=False, error_model="numpy", parallel=parallel)
        self._signature = signature
        self._kernel = None

    @property
    def kernel(self):
        """The numba dispatcher (compiled or loaded now if not yet)."""
        if self._kernel is None:
            self._kernel = numba.njit(self._signature, **self._options)(self.__wrapped__)
        return self._kernel

    def __call__(self, *arguments):
        return self.kernel(*arguments)


@ieee_jit
def _query(kind, vertices_t0, vertices_t1, pairs, i, d, coef, a, s, err, masks, until, mode):
    """One query on mesh row i (4 vertex indices) that the quick rejection (:func:`quick_free`, inlined
    into the loops over rows) did not settle: (toi or inf, filter and interval evaluations).

    ``mode`` 0: the filter-driven search, or the interval search alone where the filter's
    range condition fails (coordinate differences beyond 2**101, or not finite); 1: the
    filter alone (doubtful intervals kept; for tests); 2: the interval search alone; 3: mode 0
    without skipping dead tests (same answers; for tests and benchmarks).
    """
    i0 = pairs[i, 0]
    i1 = pairs[i, 1]
    i2 = pairs[i, 2]
    i3 = pairs[i, 3]
    p0, q0, r0, s0 = vertices_t0[i0], vertices_t0[i1], vertices_t0[i2], vertices_t0[i3]
    p1, q1, r1, s1 = vertices_t1[i0], vertices_t1[i1], vertices_t1[i2], vertices_t1[i3]
    if kind == 0:
        usable = filter_setup_vertex_face(a, s, err, p0, q0, r0, s0, p1, q1, r1, s1)
    else:
        usable = filter_setup_edge_edge(a, s, err, p0, q0, r0, s0, p1, q1, r1, s1)
    if usable and mode != 2:
        return filter_search(a, s, err, coef, masks, kind, d, until, mode != 1, mode != 3, p0, q0, r0, s0, p1, q1,
                             r1, s1)
    if kind == 0:
        setup_vertex_face(coef, p0, q0, r0, s0, p1, q1, r1, s1)
    else:
        setup_edge_edge(coef, p0, q0, r0, s0, p1, q1, r1, s1)
    toi, evaluations = interval_search(coef, kind, d, until)
    return toi, 0, evaluations


_BLOCK = 64  # queries per parallel task
#: batches below this many queries run on one thread (a parallel launch costs more than it saves)
PARALLEL_MIN = 4096

_PAIRS_SIGNATURE = ("void(int64, float64[:, ::1], float64[:, ::1], int64[:, ::1], float64, float64[::1], int64[:, ::1], "
                    "int64)")
_EARLIEST_SIGNATURE = ("void(float64[:, ::1], float64[:, ::1], int64[:, ::1], int64[::1], int64[::1], float64, "
                       "float64[::1])")


@ieee_jit
def _pairs_range(kind, vertices_t0, vertices_t1, pairs, d, toi, evaluations, start, stop, mode):
    coef = np.empty((SLOTS, 4, 2))
    a = np.empty((SLOTS, 4))
    s = np.empty((SLOTS, 4))
    err = np.empty(SLOTS)
    masks = np.empty(MAX_DEPTH + 2, dtype=np.int64)
    # first the quick rejection of every row in one tight loop, then the searches
    rest = np.empty(stop - start, dtype=np.int64)
    n_rest = 0
    for i in range(start, stop):
        if mode != 2 and quick_free(kind, vertices_t0, vertices_t1, pairs[i, 0], pairs[i, 1], pairs[i, 2], pairs[i, 3],
                                    d):
            toi[i] = np.inf
            evaluations[i, 0] = 1
            evaluations[i, 1] = 0
        else:
            rest[n_rest] = i
            n_rest += 1
    for r in range(n_rest):
        i = rest[r]
        toi[i], evaluations[i, 0], evaluations[i, 1] = _query(kind, vertices_t0, vertices_t1, pairs, i, d, coef, a,
                                                              s, err, masks, np.inf, mode)


@_jit_signature(_PAIRS_SIGNATURE)
def _pairs_serial(kind, vertices_t0, vertices_t1, pairs, d, toi, evaluations, mode):
    """Run queries on mesh pairs: rows of 4 vertex indices (p, a, b, c) or (a0, a1, b0, b1)."""
    _pairs_range(kind, vertices_t0, vertices_t1, pairs, d, toi, evaluations, 0, pairs.shape[0], mode)


@_jit_signature(_PAIRS_SIGNATURE, parallel=True)
def _pairs_parallel(kind, vertices_t0, vertices_t1, pairs, d, toi, evaluations, mode):
    """:func:`_pairs_serial` with blocks of queries in parallel (answers are independent)."""
    n = pairs.shape[0]
    for block in numba.prange((n + _BLOCK - 1) // _BLOCK):
        _pairs_range(kind, vertices_t0, vertices_t1, pairs, d, toi, evaluations, block * _BLOCK,
                     min(n, (block + 1) * _BLOCK), mode)


@ieee_jit
def _earliest_segment(vertices_t0, vertices_t1, pairs, kinds, starts, d, earliest, segment, coef, a, s, err,
                      masks):
    best = np.inf
    for i in range(starts[segment], starts[segment + 1]):
        if best <= 0.0:
            break
        if quick_free(kinds[i], vertices_t0, vertices_t1, pairs[i, 0], pairs[i, 1], pairs[i, 2], pairs[i, 3], d):
            continue
        toi, _, _ = _query(kinds[i], vertices_t0, vertices_t1, pairs, i, d, coef, a, s, err, masks, best, 0)
        best = min(best, toi)
    earliest[segment] = best


@_jit_signature(_EARLIEST_SIGNATURE, parallel=True)
def _earliest_parallel(vertices_t0, vertices_t1, pairs, kinds, starts, d, earliest):
    """Earliest toi of each segment ``starts[s]:starts[s + 1]`` of the rows (kinds 0 vf, 1 ee).

    Equal to the minimum of the full per-row answers: each search stops once it can only
    return times at or after the segment's best so far (a time some row reached), which
    cannot change the minimum. Segments run in parallel, rows of one segment in order.
    """
    for segment in numba.prange(starts.shape[0] - 1):
        coef = np.empty((SLOTS, 4, 2))
        a = np.empty((SLOTS, 4))
        s = np.empty((SLOTS, 4))
        err = np.empty(SLOTS)
        masks = np.empty(MAX_DEPTH + 2, dtype=np.int64)
        _earliest_segment(vertices_t0, vertices_t1, pairs, kinds, starts, d, earliest, segment, coef, a, s, err,
                          masks)


@_jit_signature(_EARLIEST_SIGNATURE)
def _earliest_serial(vertices_t0, vertices_t1, pairs, kinds, starts, d, earliest):
    """:func:`_earliest_parallel` on one thread."""
    coef = np.empty((SLOTS, 4, 2))
    a = np.empty((SLOTS, 4))
    s = np.empty((SLOTS, 4))
    err = np.empty(SLOTS)
    masks = np.empty(MAX_DEPTH + 2, dtype=np.int64)
    for segment in range(starts.shape[0] - 1):
        _earliest_segment(vertices_t0, vertices_t1, pairs, kinds, starts, d, earliest, segment, coef, a, s, err,
                          masks)


MODES = {"filter": 0, "filter only": 1, "interval only": 2, "filter, all tests": 3}


def _run_pairs(kind, vertices_t0, vertices_t1, pairs, d, toi, evaluations, mode=0):
    if len(pairs) < PARALLEL_MIN or numba.get_num_threads() < 2:
        _pairs_serial(kind, vertices_t0, vertices_t1, pairs, d, toi, evaluations, mode)
        return
    # blocks handed out a few at a time: contacts cluster, and a core busy elsewhere takes fewer
    previous = numba.set_parallel_chunksize(4)
    try:
        _pairs_parallel(kind, vertices_t0, vertices_t1, pairs, d, toi, evaluations, mode)
    finally:
        numba.set_parallel_chunksize(previous)


def _gather(arguments, names):
    """The 8 query arguments as two (4 N, 3) vertex arrays (t0, t1): query i is rows 4 i .. 4 i + 3."""
    arrays = [np.asarray(a, dtype=np.float64) for a in arguments]
    shape = arrays[0].shape
    for name, array in zip(names, arrays):
        if array.shape != shape or array.ndim not in (1, 2) or array.shape[-1] != 3:
            raise InputError(f"expected (N, 3) or (3,) float64 like {names[0]} "
                             f"with shape {shape}, got shape {array.shape}", parameter=name)
    n = 1 if len(shape) == 1 else shape[0]
    vertices = np.empty((2, n, 4, 3))
    for k, array in enumerate(arrays):
        vertices[k // 4, :, k % 4] = array
    if not np.isfinite(vertices).all():
        bad = next(name for name, array in zip(names, arrays) if not np.isfinite(array).all())
        raise InputError("coordinates must be finite", parameter=bad)
    return vertices[0].reshape(4 * n, 3), vertices[1].reshape(4 * n, 3)


def check_distance(min_distance):
    """``min_distance`` as a float, or :class:`~spica.errors.InputError` unless finite and >= 0."""
    d = float(min_distance)
    if not (np.isfinite(d) and d >= 0.0):
        raise InputError(f"expected a finite number >= 0, got {min_distance!r}",
                         parameter="min_distance")
    return d


def _run(kind, arguments, names, min_distance):
    d = check_distance(min_distance)
    vertices_t0, vertices_t1 = _gather(arguments, names)
    n = len(vertices_t0) // 4
    toi = np.empty(n)
    _run_pairs(kind, vertices_t0, vertices_t1, np.arange(4 * n, dtype=np.int64).reshape(n, 4), d, toi,
               np.empty((n, 2), dtype=np.int64))
    return np.isfinite(toi), toi


def query_points(kind: str, points: np.ndarray, min_distance: float = 0.0,
                 method: str = "filter") -> tuple[np.ndarray, np.ndarray]:
    """Narrow phase on stacked, already validated queries.

    Parameters
    ----------
    kind : {"vf", "ee"}
    points : (8, N, 3) float64
        The 8 arguments of :func:`vertex_face_ccd` or :func:`edge_edge_ccd`, stacked.
    min_distance : float
    method : {"filter", "filter only", "interval only", "filter, all tests"}
        ``"filter"`` (the narrow phase); ``"filter only"`` keeps the intervals the filter
        cannot decide instead of asking the interval tests (conservative, for tests);
        ``"interval only"`` is the interval search without the filter (the slower method
        the filter refines; for tests and benchmarks); ``"filter, all tests"`` is ``"filter"``
        evaluating every test on every interval, dead ones included (same answers, slower).

    Returns
    -------
    toi : (N,) float64
        Conservative earliest contact time, inf where there is none.
    evaluations : (N, 2) int64
        Interval evaluations spent on each query by the filter and by the interval search
        (0 where the filter settled the query): a cost measure for benchmarks.
    """
    points = np.asarray(points, dtype=np.float64)
    n = points.shape[1]
    # the queries become a 4n-vertex "mesh" for the one kernel family
    vertices = np.ascontiguousarray(points.reshape(2, 4, n, 3).transpose(0, 2, 1, 3)).reshape(2, 4 * n, 3)
    toi = np.empty(n)
    evaluations = np.zeros((n, 2), dtype=np.int64)
    if n:
        _run_pairs(0 if kind == "vf" else 1, vertices[0], vertices[1],
                   np.arange(4 * n, dtype=np.int64).reshape(n, 4), float(min_distance), toi, evaluations,
                   MODES[method])
    return toi, evaluations


_VF_NAMES = ("p_t0", "a_t0", "b_t0", "c_t0", "p_t1", "a_t1", "b_t1", "c_t1")
_EE_NAMES = ("ea0_t0", "ea1_t0", "eb0_t0", "eb1_t0", "ea0_t1", "ea1_t1", "eb0_t1", "eb1_t1")


def vertex_face_ccd(p_t0, a_t0, b_t0, c_t0, p_t1, a_t1, b_t1, c_t1, *, min_distance=0.0):
    """Conservative continuous collision test of moving points against moving triangles.

    Parameters
    ----------
    p_t0, a_t0, b_t0, c_t0 : (N, 3) or (3,) float64
        The point and the triangle's corners at t = 0.
    p_t1, a_t1, b_t1, c_t1 : (N, 3) or (3,) float64
        The same at t = 1; every point moves linearly in between.
    min_distance : float, default 0.0
        Contact thickness: a distance at or below it counts as a contact.

    Returns
    -------
    hit : (N,) bool
        True where a contact is possible (never False for a true contact).
    toi : (N,) float64
        A lower bound of the earliest contact time in [0, 1]; inf where ``hit`` is False.
    """
    return _run(0, (p_t0, a_t0, b_t0, c_t0, p_t1, a_t1, b_t1, c_t1), _VF_NAMES, min_distance)


def edge_edge_ccd(ea0_t0, ea1_t0, eb0_t0, eb1_t0, ea0_t1, ea1_t1, eb0_t1, eb1_t1, *, min_distance=0.0):
    """Conservative continuous collision test of moving segments against moving segments.

    Parameters
    ----------
    ea0_t0, ea1_t0, eb0_t0, eb1_t0 : (N, 3) or (3,) float64
        End points of edge a and edge b at t = 0.
    ea0_t1, ea1_t1, eb0_t1, eb1_t1 : (N, 3) or (3,) float64
        The same at t = 1; every point moves linearly in between.
    min_distance : float, default 0.0
        Contact thickness: a distance at or below it counts as a contact.

    Returns
    -------
    hit : (N,) bool
        True where a contact is possible (never False for a true contact).
    toi : (N,) float64
        A lower bound of the earliest contact time in [0, 1]; inf where ``hit`` is False.
    """
    return _run(1, (ea0_t0, ea1_t0, eb0_t0, eb1_t0, ea0_t1, ea1_t1, eb0_t1, eb1_t1), _EE_NAMES, min_distance)


def pairs_ccd(kind: str, vertices_t0, vertices_t1, pairs, min_distance=0.0) -> np.ndarray:
    """Narrow phase on index rows of one mesh (used by :mod:`spica.ccd.detection`).

    Parameters
    ----------
    kind : {"vf", "ee"}
    vertices_t0, vertices_t1 : (n, 3) float64, C-contiguous
    pairs : (P, 4) int64
        ``(vertex, a, b, c)`` rows for "vf", ``(a0, a1, b0, b1)`` rows for "ee".
    min_distance : float

    Returns
    -------
    toi : (P,) float64
        Conservative earliest contact time, inf where there is none.
    """
    toi = np.empty(len(pairs))
    evaluations = np.empty((len(pairs), 2), dtype=np.int64)
    if len(pairs):
        _run_pairs(0 if kind == "vf" else 1, np.ascontiguousarray(vertices_t0, dtype=np.float64),
                   np.ascontiguousarray(vertices_t1, dtype=np.float64), np.ascontiguousarray(pairs, dtype=np.int64),
                   float(min_distance), toi, evaluations)
    return toi


def segments_earliest_toi(vertices_t0, vertices_t1, rows, kinds, starts, min_distance=0.0) -> np.ndarray:
    """Earliest conservative toi over each segment of mixed vertex-face and edge-edge rows.

    Equals ``min`` of :func:`pairs_ccd` over the rows of each segment (inf when none
    hits), but a row's search stops as soon as it can no longer beat the segment's best.

    Parameters
    ----------
    vertices_t0, vertices_t1 : (n, 3) float64, C-contiguous
    rows : (P, 4) int64
        ``(vertex, a, b, c)`` rows where ``kinds`` is 0, ``(a0, a1, b0, b1)`` where it is 1.
    kinds : (P,) int64
    starts : (S + 1,) int64
        Segment s is ``rows[starts[s]:starts[s + 1]]``; non-decreasing, from 0 to P.
    min_distance : float

    Returns
    -------
    (S,) float64
    """
    earliest = np.empty(len(starts) - 1)
    arguments = (np.ascontiguousarray(vertices_t0, dtype=np.float64),
                 np.ascontiguousarray(vertices_t1, dtype=np.float64), np.ascontiguousarray(rows, dtype=np.int64),
                 np.ascontiguousarray(kinds, dtype=np.int64), np.ascontiguousarray(starts, dtype=np.int64),
                 float(min_distance), earliest)
    if len(rows) < PARALLEL_MIN or len(earliest) < 2 or numba.get_num_threads() < 2:
        _earliest_serial(*arguments)
    elif len(earliest):
        # segments differ widely in cost: hand them out one at a time
        previous = numba.set_parallel_chunksize(1)
        try:
            _earliest_parallel(*arguments)
        finally:
            numba.set_parallel_chunksize(previous)
    return earliest


def preload() -> None:
    """Load the kernel that the ear's collision stage calls (:func:`segments_earliest_toi` on one
    thread) now. The first kernel a process loads also loads numba's target registries (the
    typing and lowering of numpy, which import scipy.linalg): ``spica grow`` does it while
    stages 1-4 run beside it, not in the collision stage."""
    _earliest_serial.kernel
