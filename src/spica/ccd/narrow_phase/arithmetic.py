"""The narrow phase's arithmetic: outward-rounded intervals, the query polynomials, the interval search.

A query's necessary conditions of contact (boxes, Provot's coplanarity cubic, the barycentric
sign conditions) are polynomials in t, built here with interval coefficients that enclose the
exact ones; their ranges over an interval of t come from Taylor forms, and the depth-first
bisection of [0, 1] drops an interval only when a condition provably fails on it. This is the
method the floating-point filter (:mod:`~spica.ccd.narrow_phase.filter`) refines, and the judge of
the intervals it cannot decide. The conditions, the error bounds and why the answers are
conservative: ``docs/explanation/ccd.md`` ("Method", "Error bounds").
"""

from __future__ import annotations

import numba
import numpy as np

__all__ = ["MAX_DEPTH", "MAX_EVALUATIONS", "ieee_jit", "ieee_inline", "NORMAL", "CUBIC", "CONDITIONS", "SLOTS",
           "setup_vertex_face", "setup_edge_edge", "interval_search", "FIRST_CONDITION_BIT", "CUBIC_BIT",
           "interval_doubtful"]

#: bisection depth: intervals of width 2**-MAX_DEPTH are reported as contacts
MAX_DEPTH = 24
#: interval evaluations allowed per query before it is reported as a (conservative) hit
MAX_EVALUATIONS = 2048

_REL = 2.0**-50
_TINY = 2.0**-1020

#: the narrow phase's kernels: no fastmath (the error bounds assume every operation as written,
#: rounded to nearest), numpy's error model (a division by zero gives inf or NaN, never an exception)
ieee_jit = numba.njit(fastmath=False, error_model="numpy")
#: the same, inlined where called: no call (nor reference counting of its arrays) per use. numba copies
#: the callee's IR into each caller, costly to compile for a large body used in many places: small
#: leaves (``_f_range``, ``_det``) are plain ieee_jit calls instead, which LLVM inlines
ieee_inline = numba.njit(fastmath=False, error_model="numpy", inline="always")


@ieee_jit
def _down(x):
    return x - (abs(x) * _REL + _TINY)


@ieee_jit
def _up(x):
    return x + (abs(x) * _REL + _TINY)


@ieee_jit
def _mul(alo, ahi, blo, bhi):
    p1 = alo * blo
    p2 = alo * bhi
    p3 = ahi * blo
    p4 = ahi * bhi
    return _down(min(min(p1, p2), min(p3, p4))), _up(max(max(p1, p2), max(p3, p4)))


@ieee_jit
def _sub(alo, ahi, blo, bhi):
    return _down(alo - bhi), _up(ahi - blo)


@ieee_jit
def _add(alo, ahi, blo, bhi):
    return _down(alo + blo), _up(ahi + bhi)


@ieee_jit
def _scale(c, lo, hi):
    # c >= 0 exact
    return _down(c * lo), _up(c * hi)


@ieee_jit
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


@ieee_jit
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


@ieee_jit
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


@ieee_jit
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


@ieee_jit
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
NORMAL = 18
CUBIC = 21
CONDITIONS = 22
SLOTS = 40

# The cross products of each kind, rows (out, a, b, extra, extra_sign) of :func:`_set_cross`: int64
# tables read at run time, all of one type, rather than literal arguments (numba would compile
# _set_cross once for each literal row, and _set_crosses once for each table type).
_VF_NORMAL = np.array([(NORMAL, 12, 9, -1, 1)])                        # n = e1 x e2
# P = (w x e2)_j, (w x e1)_j, (wb x e3)_j; Q = P - n_j, P + n_j, P + n_j
_VF_CONDITIONS = np.array([(CONDITIONS + 0, 0, 9, -1, 1), (CONDITIONS + 3, 0, 9, NORMAL, -1),
                           (CONDITIONS + 6, 0, 12, -1, 1), (CONDITIONS + 9, 0, 12, NORMAL, 1),
                           (CONDITIONS + 12, 3, 15, -1, 1), (CONDITIONS + 15, 3, 15, NORMAL, 1)])
_EE_NORMAL = np.array([(NORMAL, 12, 15, -1, 1)])                       # m = A x B
# P = (A x w0)_j, Q = P + m_j; then the same for B x w0
_EE_CONDITIONS = np.array([(CONDITIONS + 0, 12, 0, -1, 1), (CONDITIONS + 3, 12, 0, NORMAL, 1),
                           (CONDITIONS + 6, 15, 0, -1, 1), (CONDITIONS + 9, 15, 0, NORMAL, 1)])


@ieee_jit
def _set_crosses(coef, rows):
    """:func:`_set_cross` for each row of a table above."""
    for r in range(rows.shape[0]):
        _set_cross(coef, rows[r, 0], rows[r, 1], rows[r, 2], rows[r, 3], rows[r, 4])


@ieee_jit
def setup_vertex_face(coef, p0, a0, b0, c0, p1, a1, b1, c1):
    for j in range(3):
        _set_linear(coef, 0 + j, p0, a0, p1, a1, j)    # w = p - a
        _set_linear(coef, 3 + j, p0, b0, p1, b1, j)    # wb = p - b
        _set_linear(coef, 6 + j, p0, c0, p1, c1, j)    # wc = p - c
        _set_linear(coef, 9 + j, c0, a0, c1, a1, j)    # e2 = c - a
        _set_linear(coef, 12 + j, b0, a0, b1, a1, j)   # e1 = b - a
        _set_linear(coef, 15 + j, c0, b0, c1, b1, j)   # e3 = c - b
    _set_crosses(coef, _VF_NORMAL)                             # n = e1 x e2
    _set_dot(coef, CUBIC, NORMAL, 0)                           # F = n . w


@ieee_jit
def _conditions_vertex_face(coef):
    _set_crosses(coef, _VF_CONDITIONS)


@ieee_jit
def setup_edge_edge(coef, a0_t0, a1_t0, b0_t0, b1_t0, a0_t1, a1_t1, b0_t1, b1_t1):
    for j in range(3):
        _set_linear(coef, 0 + j, b0_t0, a0_t0, b0_t1, a0_t1, j)   # w0 = b0 - a0
        _set_linear(coef, 3 + j, b1_t0, a0_t0, b1_t1, a0_t1, j)   # w1 = b1 - a0
        _set_linear(coef, 6 + j, b0_t0, a1_t0, b0_t1, a1_t1, j)   # w2 = b0 - a1
        _set_linear(coef, 9 + j, b1_t0, a1_t0, b1_t1, a1_t1, j)   # w3 = b1 - a1
        _set_linear(coef, 12 + j, a1_t0, a0_t0, a1_t1, a0_t1, j)  # A = a1 - a0
        _set_linear(coef, 15 + j, b1_t0, b0_t0, b1_t1, b0_t1, j)  # B = b1 - b0
    _set_crosses(coef, _EE_NORMAL)                              # m = A x B
    _set_dot(coef, CUBIC, NORMAL, 0)                            # F = m . w0


@ieee_jit
def _conditions_edge_edge(coef):
    _set_crosses(coef, _EE_CONDITIONS)


@ieee_jit
def _norm_slack(coef, first, degree, d, c, h, h2, h3):
    """Upper bound of d * |v(t)| over the interval, v = polys first..first+2 (L1 norm)."""
    if d == 0.0:
        return 0.0
    total = 0.0
    for j in range(3):
        lo, hi = _range(coef, first + j, degree, c, h, h2, h3)
        total = _up(total + max(abs(lo), abs(hi)))
    return _up(d * total)


@ieee_jit
def _box_axis_free(coef, n_box, j, d, c, h, h2, h3):
    """True when along axis j every (point - corner) difference is beyond d (or below -d)."""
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
    return above or below


@ieee_jit
def _maybe_box_cubic(coef, n_box, d, c, h, h2, h3):
    """False when the boxes or the cubic prove there is no contact for t in [c - h, c + h]."""
    # boxes: some coordinate with every (point - corner) difference beyond +-d
    for j in range(3):
        if _box_axis_free(coef, n_box, j, d, c, h, h2, h3):
            return False
    # Provot's coplanarity cubic, enlarged by the thickness
    slack = _norm_slack(coef, NORMAL, 2, d, c, h, h2, h3)
    lo, hi = _range(coef, CUBIC, 3, c, h, h2, h3)
    if lo > slack or hi < -slack:
        return False
    return True


@ieee_jit
def _maybe_conditions(coef, n_box, n_conditions, d, c, h, h2, h3):
    """False when a barycentric (or segment-parameter) sign condition fails on the interval."""
    for i in range(n_conditions):
        slack = _norm_slack(coef, 3 * n_box + 3 * i, 1, d, c, h, h2, h3)
        base = CONDITIONS + 6 * i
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


@ieee_jit
def _interval_node(coef, kind, n_box, n_conditions, ready, d, c, h, h2, h3):
    """Interval tests on [c - h, c + h]: (False when the interval is proved free, ready)."""
    maybe = _maybe_box_cubic(coef, n_box, d, c, h, h2, h3)
    if maybe:
        if not ready:
            if kind == 0:
                _conditions_vertex_face(coef)
            else:
                _conditions_edge_edge(coef)
            ready = True
        maybe = _maybe_conditions(coef, n_box, n_conditions, d, c, h, h2, h3)
    return maybe, ready


@ieee_jit
def interval_search(coef, kind, d, until):
    """Depth-first bisection of [0, 1], earliest half first; returns (toi or inf, evaluations).

    Stackless: the current interval is [index, index + 1] * 2**-level. The condition
    polynomials are only built once boxes and cubic fail to discard an interval.
    Intervals are visited in increasing order of their start, so when the current one
    starts at or after ``until`` the answer (if any) is no earlier than ``until`` and the
    search stops with inf; ``until = inf`` gives the full search.
    """
    n_box = 3 if kind == 0 else 4
    n_conditions = 3 if kind == 0 else 2
    ready = np.bool_(False)  # not a literal: numba would compile _interval_node for it too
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
        maybe, ready = _interval_node(coef, kind, n_box, n_conditions, ready, d, c, h, h2, h3)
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


#: bit of each test in a dead-test or doubtful-test mask: box axis j is bit j, sign condition
#: i, component j bit 3 + 3 i + j, Provot's cubic bit 12 (never dead: it is never skipped)
FIRST_CONDITION_BIT = 3
CUBIC_BIT = 1 << 12


@ieee_jit
def interval_doubtful(coef, kind, n_box, n_conditions, ready, d, c, h, h2, h3, doubtful):
    """The interval tests of :func:`_interval_node`, on the tests marked ``doubtful`` only:
    (False when the interval is proved free, ready). The same decision as all of them: a test
    the filter keeps for sure (it fails to reject by at least its error bound) cannot reject
    in interval arithmetic either, whose enclosure contains the exact Taylor range."""
    for j in range(3):
        if doubtful & (1 << j) and _box_axis_free(coef, n_box, j, d, c, h, h2, h3):
            return False, ready
    if doubtful & CUBIC_BIT:
        slack = _norm_slack(coef, NORMAL, 2, d, c, h, h2, h3)
        lo, hi = _range(coef, CUBIC, 3, c, h, h2, h3)
        if lo > slack or hi < -slack:
            return False, ready
    if doubtful >> FIRST_CONDITION_BIT & ((1 << (3 * n_conditions)) - 1):
        if not ready:
            if kind == 0:
                _conditions_vertex_face(coef)
            else:
                _conditions_edge_edge(coef)
            ready = True
        for i in range(n_conditions):
            if not doubtful >> (FIRST_CONDITION_BIT + 3 * i) & 7:
                continue
            slack = _norm_slack(coef, 3 * n_box + 3 * i, 1, d, c, h, h2, h3)
            base = CONDITIONS + 6 * i
            for j in range(3):
                if doubtful & (1 << (FIRST_CONDITION_BIT + 3 * i + j)):
                    lo, hi = _range(coef, base + j, 2, c, h, h2, h3)
                    lo_q, hi_q = _range(coef, base + 3 + j, 2, c, h, h2, h3)
                    if (lo > slack and lo_q > slack) or (hi < -slack and hi_q < -slack):
                        return False, ready
    return True, ready
