"""Conservative narrow phase: vertex-face and edge-edge continuous collision detection.

Every point moves linearly over the step, ``x(t) = (1 - t) x_t0 + t x_t1``, t in [0, 1].
A vertex-face query asks whether the moving point comes within ``min_distance`` of the
moving triangle at some t; an edge-edge query asks the same of two moving segments. The
answer is *conservative*: a true contact is never reported as a miss, and the reported
time of impact is never later than the true earliest one. False positives are possible
(near misses closer than the solver's resolution) and are counted by the tests.

Method
------
Provot's test says a contact needs the four points to be coplanar, ``F(t) = 0`` with the
cubic ``F(t) = ((b - a) x (c - a)) . (p - a)`` (vertex-face) or
``((a1 - a0) x (b1 - b0)) . (b0 - a0)`` (edge-edge). Plain solvers find the roots of F in
floating point and then test "inside" at each root; both steps fail in degenerate cases
(F identically zero for coplanar motion, double roots at grazing contact, parallel edges).

Here the roots are never computed. The time interval is bisected depth first, earliest
half first, and on each interval T = [c - h, c + h] a set of *necessary* conditions for a
contact at some t in T is evaluated; T is discarded only when one condition provably
fails for every t in T. The first interval that survives to the depth limit (width
2**-MAX_DEPTH) gives ``toi = c - h``; every earlier interval was proved free, so ``toi`` is
a lower bound of the true earliest contact. The conditions are polynomials in t, built
once per query from vectors relative to one moving point (so a common translation
cancels): with w = p - a, wb = p - b, wc = p - c, e1 = b - a, e2 = c - a, e3 = c - b,
n = e1 x e2 (vertex-face), and w0 = b0 - a0, w1 = b1 - a0, w2 = b0 - a1, w3 = b1 - a1,
A = a1 - a0, B = b1 - b0, m = A x B (edge-edge); r is the contact offset, |r| <= d:

- boxes (degree 1): along some axis every ``(point - corner)`` difference exceeds d, or
  every one is below -d (w, wb, wc; edges: w0 ... w3);
- coplanarity (degree 3): ``|F| <= d |n|``, Provot's cubic ``F = n . w`` (``m . w0``);
- barycentric signs as vectors (degree 2): a contact ``p = a + alpha e1 + beta e2 + r``
  gives ``w x e2 = alpha n + r x e2``, ``w x e1 = -beta n + r x e1``,
  ``wb x e3 = -gamma n + r x e3`` with alpha, beta, gamma in [0, 1]. Component j is
  rejected when both ``P = (w x e2)_j`` and ``Q = P - n_j`` exceed ``d |e2|`` on T, or both
  are below ``-d |e2|`` (likewise ``Q = P + n_j`` for the other two). For edges
  ``A x w0 = -u m - A x r`` and ``B x w0 = -s m - B x r`` with s, u in [0, 1].

For d = 0 and a single instant these conditions are exact, including the degenerate
cases: a zero-area triangle (n = 0) forces ``w x e = 0``, i.e. p on the segment's line, and
the boxes then place it on the segment; parallel edges (m = 0) need ``A x w0 = 0``
(collinear lines) and the boxes decide the overlap; coplanar motion (F identically zero)
is decided by the other conditions alone. So intervals around a true miss are eventually
discarded; the only false positives are misses closer than the depth limit and rounding
can resolve.

The range of each polynomial over T comes from its Taylor form at the midpoint,
``q(c) + q1 s + q2 s**2 + q3 s**3`` (q1, q2, q3 the Taylor coefficients at c) with s in
[-h, h]: the odd terms range over ``+-|q_k| h**k`` and the even one over ``[0, h**2]``
times q2. The overestimate is O(h**2), also at a double root (grazing contact), so few
intervals are needed (about 36 evaluations for a true hit, 1 to 10 for most misses).

Error bounds
------------
Inputs are float64 and exact. All coefficients and ranges are intervals computed with
emulated outward rounding: every interval endpoint is the round-to-nearest result of one
``+``, ``-`` or ``*`` on floats, within ``|x| 2**-53`` (plus ``2**-1075`` on underflow) of
the exact result of that operation; after each operation the lower endpoint is moved down
and the upper one up by ``|x| 2**-50 + 2**-1020``, which exceeds that error including the
rounding of the move itself. By induction each interval contains the exact value of its
quantity (the exact polynomial coefficients of the exact input differences, then the exact
range over T). Midpoints c and half-widths h are dyadic, hence exact. Norms are bounded
above by the L1 norm with upward rounding. Every rejection is written ``if lower > upper``,
so a NaN (overflow) never rejects. The guarantee holds for finite inputs whose degree-3
products stay finite (|coordinates| below about 1e100).

Cost is bounded: at most ``MAX_EVALUATIONS`` interval evaluations a query; a query that
reaches the budget is reported as a hit at the start of the interval being examined
(still conservative). The sign-condition polynomials are only built for queries that
survive the box and cubic tests. One numba kernel (``cache=True``, one signature) serves
both the array API and mesh pairs.
"""

from __future__ import annotations

import numba
import numpy as np

from spica.errors import InputError

__all__ = ["vertex_face_ccd", "edge_edge_ccd", "query_points", "pairs_ccd", "segments_earliest_toi", "MAX_DEPTH",
           "MAX_EVALUATIONS"]

#: bisection depth: intervals of width 2**-MAX_DEPTH are reported as contacts
MAX_DEPTH = 24
#: interval evaluations allowed per query before it is reported as a (conservative) hit
MAX_EVALUATIONS = 2048

_REL = 2.0**-50
_TINY = 2.0**-1020

_jit = numba.njit(cache=True, nogil=True, fastmath=False, error_model="numpy")
_jit_parallel = numba.njit(cache=True, nogil=True, fastmath=False, error_model="numpy", parallel=True)
_inline = numba.njit(fastmath=False, error_model="numpy")


@_inline
def _down(x):
    return x - (abs(x) * _REL + _TINY)


@_inline
def _up(x):
    return x + (abs(x) * _REL + _TINY)


@_inline
def _mul(alo, ahi, blo, bhi):
    p1 = alo * blo
    p2 = alo * bhi
    p3 = ahi * blo
    p4 = ahi * bhi
    return _down(min(min(p1, p2), min(p3, p4))), _up(max(max(p1, p2), max(p3, p4)))


@_inline
def _sub(alo, ahi, blo, bhi):
    return _down(alo - bhi), _up(ahi - blo)


@_inline
def _add(alo, ahi, blo, bhi):
    return _down(alo + blo), _up(ahi + bhi)


@_inline
def _scale(c, lo, hi):
    # c >= 0 exact
    return _down(c * lo), _up(c * hi)


@_inline
def _range(coef, k, degree, c, h, h2, h3):
    """Enclosure of polynomial k over [c - h, c + h], by its Taylor form at c.

    ``coef[k, i]`` is the interval [lo, hi] of the coefficient of t**i; c, h are dyadic.
    q(c + s) = q(c) + q'(c) s + q''(c)/2 s**2 + q'''/6 s**3 with s in [-h, h]: the linear
    and cubic terms range over +-|.| h**k, the quadratic one over [0, h**2] times its
    coefficient. Near a double root (grazing) this is tight to O(h**2).
    """
    q0l, q0h = coef[k, 0, 0], coef[k, 0, 1]
    q1l, q1h = coef[k, 1, 0], coef[k, 1, 1]
    if degree == 1:
        vl, vh = _scale(c, q1l, q1h)
        vl, vh = _add(vl, vh, q0l, q0h)
        r = _up(max(abs(q1l), abs(q1h)) * h)
        return _down(vl - r), _up(vh + r)
    q2l, q2h = coef[k, 2, 0], coef[k, 2, 1]
    if degree == 2:
        # value ((q2 c) + q1) c + q0, slope 2 c q2 + q1, curvature q2
        al, ah = _scale(c, q2l, q2h)
        dl, dh = _add(al, ah, al, ah)
        dl, dh = _add(dl, dh, q1l, q1h)
        al, ah = _add(al, ah, q1l, q1h)
        vl, vh = _scale(c, al, ah)
        vl, vh = _add(vl, vh, q0l, q0h)
        r = _up(max(abs(dl), abs(dh)) * h)
        cl, ch = _scale(h2, q2l, q2h)
        return _down(_down(vl - r) + min(0.0, cl)), _up(_up(vh + r) + max(0.0, ch))
    q3l, q3h = coef[k, 3, 0], coef[k, 3, 1]
    # cubic: value Horner; slope (3 q3 c + 2 q2) c + q1; curvature 3 q3 c + q2; q3
    t3l, t3h = _scale(c, q3l, q3h)
    u3l, u3h = _add(t3l, t3h, t3l, t3h)
    u3l, u3h = _add(u3l, u3h, t3l, t3h)
    kl, kh = _add(u3l, u3h, q2l, q2h)          # 3 q3 c + q2
    sl, sh = _add(kl, kh, q2l, q2h)            # 3 q3 c + 2 q2
    sl, sh = _scale(c, sl, sh)
    sl, sh = _add(sl, sh, q1l, q1h)            # slope
    vl, vh = _add(t3l, t3h, q2l, q2h)
    vl, vh = _scale(c, vl, vh)
    vl, vh = _add(vl, vh, q1l, q1h)
    vl, vh = _scale(c, vl, vh)
    vl, vh = _add(vl, vh, q0l, q0h)            # value
    r = _up(_up(max(abs(sl), abs(sh)) * h) + _up(max(abs(q3l), abs(q3h)) * h3))
    cl, ch = _scale(h2, kl, kh)
    return _down(_down(vl - r) + min(0.0, cl)), _up(_up(vh + r) + max(0.0, ch))


@_inline
def _set_linear(coef, k, x0, y0, x1, y1, j):
    """Polynomial k := component j of (x - y)(t), from exact float end points."""
    v0 = x0[j] - y0[j]
    v1 = x1[j] - y1[j]
    v0l, v0h = _down(v0), _up(v0)
    sl, sh = _sub(_down(v1), _up(v1), v0l, v0h)
    coef[k, 0, 0] = v0l
    coef[k, 0, 1] = v0h
    coef[k, 1, 0] = sl
    coef[k, 1, 1] = sh
    for i in range(2, 4):
        coef[k, i, 0] = 0.0
        coef[k, i, 1] = 0.0


@_inline
def _product_into(coef, out, a, b, sign):
    """Add sign * (poly a) * (poly b), degree-1 factors, into the coefficients of poly out."""
    for p in range(2):
        for q in range(2):
            lo, hi = _mul(coef[a, p, 0], coef[a, p, 1], coef[b, q, 0], coef[b, q, 1])
            if sign < 0:
                lo, hi = -hi, -lo
            lo, hi = _add(coef[out, p + q, 0], coef[out, p + q, 1], lo, hi)
            coef[out, p + q, 0] = lo
            coef[out, p + q, 1] = hi


@_inline
def _set_cross(coef, out, a, b, extra, extra_sign):
    """Polys out..out+2 := (vector a) x (vector b) + extra_sign * (vector extra).

    a, b are the first of 3 consecutive degree-1 polys; extra (if >= 0) the first of 3
    degree-2 polys.
    """
    for j in range(3):
        k = (j + 1) % 3
        m = (j + 2) % 3
        o = out + j
        for i in range(4):
            coef[o, i, 0] = 0.0
            coef[o, i, 1] = 0.0
        _product_into(coef, o, a + k, b + m, 1.0)
        _product_into(coef, o, a + m, b + k, -1.0)
        if extra >= 0:
            for i in range(3):
                lo, hi = coef[extra + j, i, 0], coef[extra + j, i, 1]
                if extra_sign < 0:
                    lo, hi = -hi, -lo
                lo, hi = _add(coef[o, i, 0], coef[o, i, 1], lo, hi)
                coef[o, i, 0] = lo
                coef[o, i, 1] = hi


@_inline
def _set_dot(coef, out, n, w):
    """Poly out := (degree-2 vector n) . (degree-1 vector w), a cubic."""
    for i in range(4):
        coef[out, i, 0] = 0.0
        coef[out, i, 1] = 0.0
    for j in range(3):
        for p in range(3):
            for q in range(2):
                lo, hi = _mul(coef[n + j, p, 0], coef[n + j, p, 1], coef[w + j, q, 0], coef[w + j, q, 1])
                lo, hi = _add(coef[out, p + q, 0], coef[out, p + q, 1], lo, hi)
                coef[out, p + q, 0] = lo
                coef[out, p + q, 1] = hi


# polynomial slots (both kinds): box vectors from 0; norm vectors from 3 * n_box;
# the normal n (or m) at 18-20; Provot's cubic F at 21; conditions (P, Q) from 22
_NORMAL = 18
_CUBIC = 21
_CONDITIONS = 22
_SLOTS = 40


@_inline
def _setup_vertex_face(coef, p0, a0, b0, c0, p1, a1, b1, c1):
    for j in range(3):
        _set_linear(coef, 0 + j, p0, a0, p1, a1, j)    # w = p - a
        _set_linear(coef, 3 + j, p0, b0, p1, b1, j)    # wb = p - b
        _set_linear(coef, 6 + j, p0, c0, p1, c1, j)    # wc = p - c
        _set_linear(coef, 9 + j, c0, a0, c1, a1, j)    # e2 = c - a
        _set_linear(coef, 12 + j, b0, a0, b1, a1, j)   # e1 = b - a
        _set_linear(coef, 15 + j, c0, b0, c1, b1, j)   # e3 = c - b
    _set_cross(coef, _NORMAL, 12, 9, -1, 1.0)                    # n = e1 x e2
    _set_dot(coef, _CUBIC, _NORMAL, 0)                           # F = n . w


@_inline
def _conditions_vertex_face(coef):
    # P = (w x e2)_j, (w x e1)_j, (wb x e3)_j; Q = P - n_j, P + n_j, P + n_j
    _set_cross(coef, _CONDITIONS + 0, 0, 9, -1, 1.0)
    _set_cross(coef, _CONDITIONS + 3, 0, 9, _NORMAL, -1.0)
    _set_cross(coef, _CONDITIONS + 6, 0, 12, -1, 1.0)
    _set_cross(coef, _CONDITIONS + 9, 0, 12, _NORMAL, 1.0)
    _set_cross(coef, _CONDITIONS + 12, 3, 15, -1, 1.0)
    _set_cross(coef, _CONDITIONS + 15, 3, 15, _NORMAL, 1.0)


@_inline
def _setup_edge_edge(coef, a0_t0, a1_t0, b0_t0, b1_t0, a0_t1, a1_t1, b0_t1, b1_t1):
    for j in range(3):
        _set_linear(coef, 0 + j, b0_t0, a0_t0, b0_t1, a0_t1, j)   # w0 = b0 - a0
        _set_linear(coef, 3 + j, b1_t0, a0_t0, b1_t1, a0_t1, j)   # w1 = b1 - a0
        _set_linear(coef, 6 + j, b0_t0, a1_t0, b0_t1, a1_t1, j)   # w2 = b0 - a1
        _set_linear(coef, 9 + j, b1_t0, a1_t0, b1_t1, a1_t1, j)   # w3 = b1 - a1
        _set_linear(coef, 12 + j, a1_t0, a0_t0, a1_t1, a0_t1, j)  # A = a1 - a0
        _set_linear(coef, 15 + j, b1_t0, b0_t0, b1_t1, b0_t1, j)  # B = b1 - b0
    _set_cross(coef, _NORMAL, 12, 15, -1, 1.0)                    # m = A x B
    _set_dot(coef, _CUBIC, _NORMAL, 0)                            # F = m . w0


@_inline
def _conditions_edge_edge(coef):
    # P = (A x w0)_j, Q = P + m_j; then the same for B x w0
    _set_cross(coef, _CONDITIONS + 0, 12, 0, -1, 1.0)
    _set_cross(coef, _CONDITIONS + 3, 12, 0, _NORMAL, 1.0)
    _set_cross(coef, _CONDITIONS + 6, 15, 0, -1, 1.0)
    _set_cross(coef, _CONDITIONS + 9, 15, 0, _NORMAL, 1.0)


@_inline
def _norm_slack(coef, first, degree, d, c, h, h2, h3):
    """Upper bound of d * |v(t)| over the interval, v = polys first..first+2 (L1 norm)."""
    if d == 0.0:
        return 0.0
    total = 0.0
    for j in range(3):
        lo, hi = _range(coef, first + j, degree, c, h, h2, h3)
        total = _up(total + max(abs(lo), abs(hi)))
    return _up(d * total)


@_inline
def _maybe_box_cubic(coef, n_box, d, c, h, h2, h3):
    """False when the boxes or the cubic prove there is no contact for t in [c - h, c + h]."""
    # boxes: some coordinate with every (point - corner) difference beyond +-d
    for j in range(3):
        above = True
        below = True
        for q in range(n_box):
            lo, hi = _range(coef, 3 * q + j, 1, c, h, h2, h3)
            if not lo > d:
                above = False
            if not hi < -d:
                below = False
            if not (above or below):
                break
        if above or below:
            return False
    # Provot's coplanarity cubic, enlarged by the thickness
    slack = _norm_slack(coef, _NORMAL, 2, d, c, h, h2, h3)
    lo, hi = _range(coef, _CUBIC, 3, c, h, h2, h3)
    if lo > slack or hi < -slack:
        return False
    return True


@_inline
def _maybe_conditions(coef, n_box, n_conditions, d, c, h, h2, h3):
    """False when a barycentric (or segment-parameter) sign condition fails on the interval."""
    for i in range(n_conditions):
        slack = _norm_slack(coef, 3 * n_box + 3 * i, 1, d, c, h, h2, h3)
        base = _CONDITIONS + 6 * i
        for j in range(3):
            lo, hi = _range(coef, base + j, 2, c, h, h2, h3)
            if lo > slack:
                lo_q, hi_q = _range(coef, base + 3 + j, 2, c, h, h2, h3)
                if lo_q > slack:
                    return False
            elif hi < -slack:
                lo_q, hi_q = _range(coef, base + 3 + j, 2, c, h, h2, h3)
                if hi_q < -slack:
                    return False
    return True


@_inline
def _search(coef, kind, d, until):
    """Depth-first bisection of [0, 1], earliest half first; returns (toi or inf, evaluations).

    Stackless: the current interval is [index, index + 1] * 2**-level. The condition
    polynomials are only built once boxes and cubic fail to discard an interval.
    Intervals are visited in increasing order of their start, so when the current one
    starts at or after ``until`` the answer (if any) is no earlier than ``until`` and the
    search stops with inf; ``until = inf`` gives the full search.
    """
    n_box = 3 if kind == 0 else 4
    n_conditions = 3 if kind == 0 else 2
    ready = False
    level = 0
    index = 0
    evaluations = 0
    while True:
        h = 2.0 ** (-level - 1)
        c = (2 * index + 1) * h
        h2 = h * h
        h3 = h2 * h
        if c - h >= until:
            return np.inf, evaluations
        evaluations += 1
        maybe = _maybe_box_cubic(coef, n_box, d, c, h, h2, h3)
        if maybe:
            if not ready:
                if kind == 0:
                    _conditions_vertex_face(coef)
                else:
                    _conditions_edge_edge(coef)
                ready = True
            maybe = _maybe_conditions(coef, n_box, n_conditions, d, c, h, h2, h3)
        if maybe:
            if level >= MAX_DEPTH or evaluations >= MAX_EVALUATIONS:
                return c - h, evaluations
            level += 1
            index *= 2
            continue
        while index & 1:
            index >>= 1
            level -= 1
        if level == 0:
            return np.inf, evaluations
        index += 1


@_inline
def _query(kind, vertices_t0, vertices_t1, pairs, i, d, coef, until):
    """One query on mesh row i (4 vertex indices): (toi or inf, evaluations)."""
    i0 = pairs[i, 0]
    i1 = pairs[i, 1]
    i2 = pairs[i, 2]
    i3 = pairs[i, 3]
    if kind == 0:
        _setup_vertex_face(coef, vertices_t0[i0], vertices_t0[i1], vertices_t0[i2], vertices_t0[i3],
                           vertices_t1[i0], vertices_t1[i1], vertices_t1[i2], vertices_t1[i3])
    else:
        _setup_edge_edge(coef, vertices_t0[i0], vertices_t0[i1], vertices_t0[i2], vertices_t0[i3],
                         vertices_t1[i0], vertices_t1[i1], vertices_t1[i2], vertices_t1[i3])
    return _search(coef, kind, d, until)


_BLOCK = 64  # queries per parallel task


@_jit_parallel
def _pairs_kernel(kind, vertices_t0, vertices_t1, pairs, d, toi, evaluations):
    """Run queries on mesh pairs: rows of 4 vertex indices (p, a, b, c) or (a0, a1, b0, b1).

    Blocks of queries run in parallel; each query's answer is independent of the others.
    """
    n = pairs.shape[0]
    for block in numba.prange((n + _BLOCK - 1) // _BLOCK):
        coef = np.empty((_SLOTS, 4, 2))
        for i in range(block * _BLOCK, min(n, (block + 1) * _BLOCK)):
            toi[i], evaluations[i] = _query(kind, vertices_t0, vertices_t1, pairs, i, d, coef, np.inf)


@_jit_parallel
def _earliest_kernel(vertices_t0, vertices_t1, pairs, kinds, starts, d, earliest):
    """Earliest toi of each segment ``starts[s]:starts[s + 1]`` of the rows (kinds 0 vf, 1 ee).

    Equal to the minimum of the full per-row answers: each search stops once it can only
    return times at or after the segment's best so far (a time some row reached), which
    cannot change the minimum. Segments run in parallel, rows of one segment in order.
    """
    for segment in numba.prange(starts.shape[0] - 1):
        coef = np.empty((_SLOTS, 4, 2))
        best = np.inf
        for i in range(starts[segment], starts[segment + 1]):
            if best <= 0.0:
                break
            toi, _ = _query(kinds[i], vertices_t0, vertices_t1, pairs, i, d, coef, best)
            best = min(best, toi)
        earliest[segment] = best


def _stack_points(arguments, names):
    arrays = [np.asarray(a, dtype=np.float64) for a in arguments]
    shape = arrays[0].shape
    for name, array in zip(names, arrays):
        if array.shape != shape or array.ndim not in (1, 2) or array.shape[-1] != 3:
            raise InputError(f"expected (N, 3) or (3,) float64 like {names[0]} "
                             f"with shape {shape}, got shape {array.shape}", parameter=name)
    points = np.ascontiguousarray(np.stack([a.reshape(-1, 3) for a in arrays]))
    if not np.isfinite(points).all():
        bad = names[int(np.nonzero(~np.isfinite(points).reshape(8, -1).all(axis=1))[0][0])]
        raise InputError("coordinates must be finite", parameter=bad)
    return points


def _check_distance(min_distance):
    d = float(min_distance)
    if not (np.isfinite(d) and d >= 0.0):
        raise InputError(f"expected a finite number >= 0, got {min_distance!r}",
                         parameter="min_distance")
    return d


def _run(kind, arguments, names, min_distance):
    d = _check_distance(min_distance)
    points = _stack_points(arguments, names)
    toi, _ = query_points("vf" if kind == 0 else "ee", points, d)
    return np.isfinite(toi), toi


def query_points(kind: str, points: np.ndarray, min_distance: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Narrow phase on stacked, already validated queries.

    Parameters
    ----------
    kind : {"vf", "ee"}
    points : (8, N, 3) float64
        The 8 arguments of :func:`vertex_face_ccd` or :func:`edge_edge_ccd`, stacked.
    min_distance : float

    Returns
    -------
    toi : (N,) float64
        Conservative earliest contact time, inf where there is none.
    evaluations : (N,) int64
        Interval evaluations spent on each query (a cost measure for benchmarks).
    """
    points = np.asarray(points, dtype=np.float64)
    n = points.shape[1]
    # one compiled kernel serves both entry points: queries become a 4n-vertex "mesh"
    vertices_t0 = np.ascontiguousarray(points[:4].transpose(1, 0, 2).reshape(4 * n, 3))
    vertices_t1 = np.ascontiguousarray(points[4:].transpose(1, 0, 2).reshape(4 * n, 3))
    rows = np.arange(4 * n, dtype=np.int64).reshape(n, 4)
    toi = np.empty(n)
    evaluations = np.empty(n, dtype=np.int64)
    if n:
        _pairs_kernel(0 if kind == "vf" else 1, vertices_t0, vertices_t1, rows, float(min_distance), toi,
                      evaluations)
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
    evaluations = np.empty(len(pairs), dtype=np.int64)
    if len(pairs):
        _pairs_kernel(0 if kind == "vf" else 1, vertices_t0, vertices_t1,
                      np.ascontiguousarray(pairs, dtype=np.int64), float(min_distance), toi, evaluations)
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
    if len(earliest):
        # segments differ widely in cost: hand them out one at a time
        previous = numba.set_parallel_chunksize(1)
        try:
            _earliest_kernel(vertices_t0, vertices_t1, np.ascontiguousarray(rows, dtype=np.int64),
                             np.ascontiguousarray(kinds, dtype=np.int64),
                             np.ascontiguousarray(starts, dtype=np.int64), float(min_distance), earliest)
        finally:
            numba.set_parallel_chunksize(previous)
    return earliest
