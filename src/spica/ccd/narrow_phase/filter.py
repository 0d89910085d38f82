"""The narrow phase's floating-point filter: the interval search on plain float64, with error bounds.

The same polynomials as :mod:`~spica.ccd.narrow_phase.arithmetic`, in plain float64 with an a
priori bound of each one's error from its absolute-value shadow: an interval the filter proves
free is dropped, one it keeps for sure is kept, and only a doubtful one (a test within its error
bound of deciding) goes to the interval tests. Tests that cannot reject anywhere in an interval
are skipped below it. Before any search, a quick rejection decides most pairs on the whole step
at once (the end-point boxes, and the Bernstein coefficients of the coplanarity cubic). Why the
answers equal the interval search's guarantees: ``docs/explanation/ccd.md`` ("Floating-point
filter", "Quick rejection", "Earliest time only", "Dead tests").
"""

from __future__ import annotations

import numpy as np

from spica.ccd.narrow_phase.arithmetic import (CONDITIONS, CUBIC, CUBIC_BIT, FIRST_CONDITION_BIT, MAX_DEPTH,
                                               MAX_EVALUATIONS, NORMAL, ieee_inline, ieee_jit, interval_doubtful,
                                               setup_edge_edge, setup_vertex_face)

__all__ = ["filter_setup_vertex_face", "filter_setup_edge_edge", "filter_search", "quick_free"]

#: relative error constant K of the filter: |computed Taylor bound - exact one| <= K S_k + ETA
_FILTER_K = 2.0**-44
_FILTER_ETA = 2.0**-900
#: coordinate differences the filter accepts: magnitudes up to 2**101, nonzero ones from
#: 2**-300 (no underflow of the absolute-value shadow); otherwise the interval search alone
_FILTER_RANGE = 2.0**101
_FILTER_SMALLEST = 2.0**-300
_SLACK_UP = 1.0 + 2.0**-48
_SLACK_DOWN = 1.0 - 2.0**-48


@ieee_jit
def _f_error(s, k):
    total = ((s[k, 0] + s[k, 1]) + s[k, 2]) + s[k, 3]
    return _FILTER_K * total + _FILTER_ETA if total > 0.0 else 0.0  # a zero shadow: exactly zero


@ieee_jit
def _f_linear(a, s, err, k, x0, y0, x1, y1, j):
    """Poly k := component j of (x - y)(t); returns the end-point magnitude test (see _FILTER_RANGE)."""
    v0 = x0[j] - y0[j]
    v1 = x1[j] - y1[j]
    a[k, 0] = v0
    a[k, 1] = v1 - v0
    a[k, 2] = 0.0
    a[k, 3] = 0.0
    s[k, 0] = abs(v0)
    s[k, 1] = abs(v1) + abs(v0)
    s[k, 2] = 0.0
    s[k, 3] = 0.0
    err[k] = _f_error(s, k)
    m0 = abs(v0)
    m1 = abs(v1)
    return (m0 <= _FILTER_RANGE and m1 <= _FILTER_RANGE and (m0 == 0.0 or m0 >= _FILTER_SMALLEST)
            and (m1 == 0.0 or m1 >= _FILTER_SMALLEST))  # False also for NaN


# Called with literal slot numbers, so numba compiles one specialization per call: constant indices for
# the per-query setup (read from a table at run time, as the interval search's are, it runs slower).
@ieee_jit
def _f_cross(a, s, err, out, x, y, extra, extra_sign):
    """Polys out..out+2 := (x) x (y) + extra_sign * (extra), with the absolute-value shadow in s."""
    for j in range(3):
        k = (j + 1) % 3
        m = (j + 2) % 3
        o = out + j
        for i in range(4):
            a[o, i] = 0.0
            s[o, i] = 0.0
        for p in range(2):
            for q in range(2):
                a[o, p + q] += a[x + k, p] * a[y + m, q] - a[x + m, p] * a[y + k, q]
                s[o, p + q] += s[x + k, p] * s[y + m, q] + s[x + m, p] * s[y + k, q]
        if extra >= 0:
            for i in range(3):
                a[o, i] += extra_sign * a[extra + j, i]
                s[o, i] += s[extra + j, i]
        err[o] = _f_error(s, o)


@ieee_jit
def _f_dot(a, s, err, out, n, w):
    """Poly out := (degree-2 vector n) . (degree-1 vector w)."""
    for i in range(4):
        a[out, i] = 0.0
        s[out, i] = 0.0
    for j in range(3):
        for p in range(3):
            for q in range(2):
                a[out, p + q] += a[n + j, p] * a[w + j, q]
                s[out, p + q] += s[n + j, p] * s[w + j, q]
    err[out] = _f_error(s, out)


@ieee_jit
def filter_setup_vertex_face(a, s, err, p0, a0, b0, c0, p1, a1, b1, c1):
    usable = True
    for j in range(3):
        usable &= _f_linear(a, s, err, 0 + j, p0, a0, p1, a1, j)
        usable &= _f_linear(a, s, err, 3 + j, p0, b0, p1, b1, j)
        usable &= _f_linear(a, s, err, 6 + j, p0, c0, p1, c1, j)
        usable &= _f_linear(a, s, err, 9 + j, c0, a0, c1, a1, j)
        usable &= _f_linear(a, s, err, 12 + j, b0, a0, b1, a1, j)
        usable &= _f_linear(a, s, err, 15 + j, c0, b0, c1, b1, j)
    _f_cross(a, s, err, NORMAL, 12, 9, -1, 1.0)
    _f_dot(a, s, err, CUBIC, NORMAL, 0)
    return usable


@ieee_jit
def filter_setup_edge_edge(a, s, err, a0_t0, a1_t0, b0_t0, b1_t0, a0_t1, a1_t1, b0_t1, b1_t1):
    usable = True
    for j in range(3):
        usable &= _f_linear(a, s, err, 0 + j, b0_t0, a0_t0, b0_t1, a0_t1, j)
        usable &= _f_linear(a, s, err, 3 + j, b1_t0, a0_t0, b1_t1, a0_t1, j)
        usable &= _f_linear(a, s, err, 6 + j, b0_t0, a1_t0, b0_t1, a1_t1, j)
        usable &= _f_linear(a, s, err, 9 + j, b1_t0, a1_t0, b1_t1, a1_t1, j)
        usable &= _f_linear(a, s, err, 12 + j, a1_t0, a0_t0, a1_t1, a0_t1, j)
        usable &= _f_linear(a, s, err, 15 + j, b1_t0, b0_t0, b1_t1, b0_t1, j)
    _f_cross(a, s, err, NORMAL, 12, 15, -1, 1.0)
    _f_dot(a, s, err, CUBIC, NORMAL, 0)
    return usable


@ieee_jit
def _f_conditions(a, s, err, kind):
    """The sign-condition pairs (P, Q) as plain cross products of the linear polys.

    Same polynomials as the interval search's ``P -+ n``, written without the cancellation:
    vertex-face ``w x e2 - n = wb x e2``, ``w x e1 + n = wc x e1``, ``wb x e3 + n = w x e3``
    (n = e1 x e2 = e1 x e3); edge-edge ``A x w0 + m = A x w1``, ``B x w0 + m = B x w2``.
    """
    if kind == 0:
        _f_cross(a, s, err, CONDITIONS + 0, 0, 9, -1, 1.0)
        _f_cross(a, s, err, CONDITIONS + 3, 3, 9, -1, 1.0)
        _f_cross(a, s, err, CONDITIONS + 6, 0, 12, -1, 1.0)
        _f_cross(a, s, err, CONDITIONS + 9, 6, 12, -1, 1.0)
        _f_cross(a, s, err, CONDITIONS + 12, 3, 15, -1, 1.0)
        _f_cross(a, s, err, CONDITIONS + 15, 0, 15, -1, 1.0)
    else:
        _f_cross(a, s, err, CONDITIONS + 0, 12, 0, -1, 1.0)
        _f_cross(a, s, err, CONDITIONS + 3, 12, 3, -1, 1.0)
        _f_cross(a, s, err, CONDITIONS + 6, 15, 0, -1, 1.0)
        _f_cross(a, s, err, CONDITIONS + 9, 15, 6, -1, 1.0)


@ieee_jit
def _f_range(a, k, degree, c, h, h2, h3):
    """Taylor form of poly k over [c - h, c + h] in plain float64 (error: see _f_error)."""
    q0 = a[k, 0]
    q1 = a[k, 1]
    if degree == 1:
        v = q1 * c + q0
        r = abs(q1) * h
        return v - r, v + r
    q2 = a[k, 2]
    if degree == 2:
        t = q2 * c
        v = (t + q1) * c + q0
        r = abs((t + t) + q1) * h
        cu = q2 * h2
        return (v - r) + min(0.0, cu), (v + r) + max(0.0, cu)
    q3 = a[k, 3]
    t3 = q3 * c
    curvature = (t3 + t3 + t3) + q2
    slope = (curvature + q2) * c + q1
    v = ((t3 + q2) * c + q1) * c + q0
    r = abs(slope) * h + abs(q3) * h3
    cu = curvature * h2
    return (v - r) + min(0.0, cu), (v + r) + max(0.0, cu)


@ieee_inline
def _f_slack(a, err, first, degree, d, c, h, h2, h3):
    """Bounds (upper, lower) of the interval search's slack d * |v| (L1 norm) on the interval."""
    if d == 0.0:
        return 0.0, 0.0
    upper = 0.0
    lower = 0.0
    for j in range(3):
        lo, hi = _f_range(a, first + j, degree, c, h, h2, h3)
        e = err[first + j]
        m = max(abs(lo), abs(hi))
        upper += m + e
        lower += max(0.0, m - e)
    return d * upper * _SLACK_UP, d * lower * _SLACK_DOWN


#: 2**-(level + 1), the half-width of an interval at each level (dyadic, exact)
_HALF_WIDTH = np.array([2.0 ** (-level - 1) for level in range(MAX_DEPTH + 2)])


@ieee_inline
def _f_evaluate(a, s, err, kind, n_box, n_conditions, ready, d, c, h, h2, h3, dead):
    """One interval: returns (state, ready, dead, doubtful); state 0 = proved free, 1 = survives,
    2 = survives but some test came within its error bound of rejecting (the interval search
    might reject): ``doubtful`` marks those tests (bits as for ``dead``).

    ``dead`` (in) marks the tests that cannot reject anywhere in an enclosing interval: they are
    skipped. ``dead`` (out) adds those that cannot reject anywhere in this one (see "Dead tests"
    in ``docs/explanation/ccd.md``), for the intervals inside it.
    """
    doubtful = 0
    for j in range(3):
        if dead & (1 << j):
            continue
        above = True
        above_maybe = True
        below = True
        below_maybe = True
        above_never = False
        below_never = False
        for q in range(n_box):
            k = 3 * q + j
            lo, hi = _f_range(a, k, 1, c, h, h2, h3)
            e = err[k]
            if not lo - e > d:
                above = False
            if not lo + e > d:
                above_maybe = False
            if not hi + e < -d:
                below = False
            if not hi - e < -d:
                below_maybe = False
            if hi + e <= d:  # this difference is <= d all over the interval
                above_never = True
            if lo - e >= -d:
                below_never = True
        if above or below:
            return 0, ready, dead, 0
        if above_maybe or below_maybe:
            doubtful |= 1 << j
        if above_never and below_never:
            dead |= 1 << j
    upper, lower = _f_slack(a, err, NORMAL, 2, d, c, h, h2, h3)
    lo, hi = _f_range(a, CUBIC, 3, c, h, h2, h3)
    e = err[CUBIC]
    if lo - e > upper or hi + e < -upper:
        return 0, ready, dead, 0
    if lo + e > lower or hi - e < -lower:
        doubtful |= CUBIC_BIT
    if not ready:
        _f_conditions(a, s, err, kind)
        ready = True
    for i in range(n_conditions):
        upper, lower = -1.0, -1.0
        base = CONDITIONS + 6 * i
        for j in range(3):
            bit = 1 << (FIRST_CONDITION_BIT + 3 * i + j)
            if dead & bit:
                continue
            if upper < 0.0:
                upper, lower = _f_slack(a, err, 3 * n_box + 3 * i, 1, d, c, h, h2, h3)
            lo, hi = _f_range(a, base + j, 2, c, h, h2, h3)
            e = err[base + j]
            p_never_above = hi + e <= 0.0  # P <= 0 all over the interval
            p_never_below = lo - e >= 0.0
            if p_never_above and p_never_below:
                dead |= bit
                continue
            if lo + e > lower or hi - e < -lower or p_never_above or p_never_below:
                lo_q, hi_q = _f_range(a, base + 3 + j, 2, c, h, h2, h3)
                e_q = err[base + 3 + j]
                if (lo - e > upper and lo_q - e_q > upper) or (hi + e < -upper and hi_q + e_q < -upper):
                    return 0, ready, dead, 0
                if (lo + e > lower and lo_q + e_q > lower) or (hi - e < -lower and hi_q - e_q < -lower):
                    doubtful |= bit
                # the pair cannot be > slack together (one is <= 0 throughout), nor < -slack together
                if (p_never_above or hi_q + e_q <= 0.0) and (p_never_below or lo_q - e_q >= 0.0):
                    dead |= bit
    return (2 if doubtful else 1), ready, dead, doubtful


@ieee_jit
def _refine(coef, kind, n_box, n_conditions, d, level, index, interval_setup, interval_ready, doubtful, p0, q0, r0,
            s0, p1, q1, r1, s1):
    """Interval tests on a doubtful interval (a call of its own: rare, and kept out of the hot loop);
    their coefficients are set up on first need: (survives, interval_setup, interval_ready)."""
    h = _HALF_WIDTH[level]
    c = (2 * index + 1) * h
    if not interval_setup:
        if kind == 0:
            setup_vertex_face(coef, p0, q0, r0, s0, p1, q1, r1, s1)
        else:
            setup_edge_edge(coef, p0, q0, r0, s0, p1, q1, r1, s1)
        interval_setup = True
    maybe, interval_ready = interval_doubtful(coef, kind, n_box, n_conditions, interval_ready, d, c, h, h * h,
                                              h * h * h, doubtful)
    return maybe, interval_setup, interval_ready


@ieee_jit
def filter_search(a, s, err, coef, masks, kind, d, until, refine, skip_dead, p0, q0, r0, s0, p1, q1, r1, s1):
    """The search of :func:`interval_search` driven by the filter: (toi or inf, filter evaluations,
    interval evaluations).

    An interval the filter proves free is dropped; one it keeps for sure is kept; a doubtful
    one (a test within its error bound of rejecting) is decided by the interval tests, whose
    coefficients are set up on first need from the end points p0 ... s1 (or kept, when
    ``refine`` is False: the filter alone, for tests).

    ``masks[level]`` holds the dead tests of the current interval's parent (``masks[top] = 0``):
    the tests that cannot reject anywhere inside it are skipped below it (unless ``skip_dead`` is
    False: every test on every interval, for tests; the answers are the same).

    With ``until < 1`` only intervals starting before it matter, all inside the smallest
    dyadic ``[0, 2**-k]`` that holds ``[0, until)``: the search starts there, and only when it
    finds a contact are the k enclosing intervals ``[0, 2**-j]`` tested (any of them proved
    free means no contact before ``until``). Same answer as the search from ``[0, 1]``, whose
    first k steps are those intervals (they are counted first, for the same budget).
    """
    n_box = 3 if kind == 0 else 4
    n_conditions = 3 if kind == 0 else 2
    # np.bool_ and np.int64 values passed to calls, not literals: numba would compile the callee for the
    # literal types too (its first round of typing sees only the initial value of a loop variable)
    ready = np.bool_(False)
    interval_setup = np.bool_(False)
    interval_ready = np.bool_(False)
    top = 0
    while top < MAX_DEPTH and _HALF_WIDTH[top] >= until:
        top += 1
    level = top
    index = np.int64(0)
    evaluations = top
    interval_evaluations = 0
    masks[top] = 0
    # from the first contact found on: the enclosing interval [0, 2**-enclosing] under test (one loop
    # for both, so that numba inlines _f_evaluate once: its inlining is costly to compile)
    enclosing = -1
    while True:
        if enclosing < 0:
            start = index * (2.0 * _HALF_WIDTH[level])
            if start >= until:
                return np.inf, evaluations, interval_evaluations
            evaluations += 1
            node_level, node_index, node_dead = level, index, masks[level]
        else:
            node_level, node_index, node_dead = enclosing, np.int64(0), 0
        h = _HALF_WIDTH[node_level]
        c = (2 * node_index + 1) * h
        h2 = h * h
        state, ready, dead, doubtful = _f_evaluate(a, s, err, kind, n_box, n_conditions, ready, d, c, h, h2, h2 * h,
                                                   node_dead)
        survives = state != 0
        if state == 2 and refine:
            survives, interval_setup, interval_ready = _refine(coef, kind, n_box, n_conditions, d, node_level,
                                                               node_index, interval_setup, interval_ready, doubtful,
                                                               p0, q0, r0, s0, p1, q1, r1, s1)
            interval_evaluations += 1
        if enclosing >= 0:
            if not survives:  # no contact before until
                return np.inf, evaluations, interval_evaluations
            enclosing += 1
        elif survives:
            if level < MAX_DEPTH and evaluations < MAX_EVALUATIONS:
                level += 1
                index *= 2
                masks[level] = dead if skip_dead else 0
                continue
            enclosing = 0  # a contact at start: now the enclosing intervals, skipped above
        else:
            while index & 1:
                index >>= 1
                level -= 1
            if level == top:
                return np.inf, evaluations, interval_evaluations
            index += 1
            continue
        if enclosing == top:
            return start, evaluations, interval_evaluations


#: the quick rejection of a whole step, in registers ("Quick rejection" in docs/explanation/ccd.md)
_QUICK_K = 2.0**-44
_QUICK_D = 1.0 + 2.0**-50


@ieee_jit
def _det(x0, x1, x2, y0, y1, y2, z0, z1, z2):
    return x0 * (y1 * z2 - y2 * z1) + x1 * (y2 * z0 - y0 * z2) + x2 * (y0 * z1 - y1 * z0)


@ieee_jit
def _separated(v0, v1, i, r, j, limit, above, below):
    """Update the all-above / all-below flags with component j of row i minus row r at both times."""
    x = v0[i, j] - v0[r, j]
    y = v1[i, j] - v1[r, j]
    return above and x > limit and y > limit, below and x < -limit and y < -limit


@ieee_inline
def _bernstein_free(x, y, z):
    """True when det(x(t), y(t), z(t)) provably keeps one sign on [0, 1].

    x, y, z: 6-tuples (t0 components, then t1 components) of vectors moving linearly; the
    cubic's Bernstein coefficients times 1, 3, 3, 1 are sums of the 8 end-point determinants.
    """
    big = 0.0
    for q in (x, y, z):
        for k in range(6):
            big = max(big, abs(q[k]))
    if not big <= _FILTER_RANGE:
        return False
    d000 = _det(x[0], x[1], x[2], y[0], y[1], y[2], z[0], z[1], z[2])
    d100 = _det(x[3], x[4], x[5], y[0], y[1], y[2], z[0], z[1], z[2])
    d010 = _det(x[0], x[1], x[2], y[3], y[4], y[5], z[0], z[1], z[2])
    d001 = _det(x[0], x[1], x[2], y[0], y[1], y[2], z[3], z[4], z[5])
    d110 = _det(x[3], x[4], x[5], y[3], y[4], y[5], z[0], z[1], z[2])
    d101 = _det(x[3], x[4], x[5], y[0], y[1], y[2], z[3], z[4], z[5])
    d011 = _det(x[0], x[1], x[2], y[3], y[4], y[5], z[3], z[4], z[5])
    d111 = _det(x[3], x[4], x[5], y[3], y[4], y[5], z[3], z[4], z[5])
    b1 = (d100 + d010) + d001
    b2 = (d110 + d101) + d011
    e = _QUICK_K * (big * big * big) + _FILTER_ETA
    if d000 > e and b1 > 3.0 * e and b2 > 3.0 * e and d111 > e:
        return True
    return d000 < -e and b1 < -3.0 * e and b2 < -3.0 * e and d111 < -e


@ieee_inline
def quick_free(kind, v0, v1, i0, i1, i2, i3, d):
    """True when the whole step is provably contact free by the end-point box test or (d = 0)
    the Bernstein coefficients of the coplanarity cubic; False decides nothing."""
    limit = d * _QUICK_D
    for j in range(3):
        above = below = np.bool_(True)  # not literals: numba would compile _separated for them too
        if kind == 0:  # p - a, p - b, p - c
            above, below = _separated(v0, v1, i0, i1, j, limit, above, below)
            above, below = _separated(v0, v1, i0, i2, j, limit, above, below)
            above, below = _separated(v0, v1, i0, i3, j, limit, above, below)
        else:  # b0 - a0, b1 - a0, b0 - a1, b1 - a1
            above, below = _separated(v0, v1, i2, i0, j, limit, above, below)
            above, below = _separated(v0, v1, i3, i0, j, limit, above, below)
            above, below = _separated(v0, v1, i2, i1, j, limit, above, below)
            above, below = _separated(v0, v1, i3, i1, j, limit, above, below)
        if above or below:
            return True
    if d != 0.0:
        return False
    if kind == 0:  # F = det(b - a, c - a, p - a)
        x = (v0[i2, 0] - v0[i1, 0], v0[i2, 1] - v0[i1, 1], v0[i2, 2] - v0[i1, 2],
             v1[i2, 0] - v1[i1, 0], v1[i2, 1] - v1[i1, 1], v1[i2, 2] - v1[i1, 2])
        y = (v0[i3, 0] - v0[i1, 0], v0[i3, 1] - v0[i1, 1], v0[i3, 2] - v0[i1, 2],
             v1[i3, 0] - v1[i1, 0], v1[i3, 1] - v1[i1, 1], v1[i3, 2] - v1[i1, 2])
        z = (v0[i0, 0] - v0[i1, 0], v0[i0, 1] - v0[i1, 1], v0[i0, 2] - v0[i1, 2],
             v1[i0, 0] - v1[i1, 0], v1[i0, 1] - v1[i1, 1], v1[i0, 2] - v1[i1, 2])
    else:  # F = det(a1 - a0, b1 - b0, b0 - a0)
        x = (v0[i1, 0] - v0[i0, 0], v0[i1, 1] - v0[i0, 1], v0[i1, 2] - v0[i0, 2],
             v1[i1, 0] - v1[i0, 0], v1[i1, 1] - v1[i0, 1], v1[i1, 2] - v1[i0, 2])
        y = (v0[i3, 0] - v0[i2, 0], v0[i3, 1] - v0[i2, 1], v0[i3, 2] - v0[i2, 2],
             v1[i3, 0] - v1[i2, 0], v1[i3, 1] - v1[i2, 1], v1[i3, 2] - v1[i2, 2])
        z = (v0[i2, 0] - v0[i0, 0], v0[i2, 1] - v0[i0, 1], v0[i2, 2] - v0[i0, 2],
             v1[i2, 0] - v1[i0, 0], v1[i2, 1] - v1[i0, 1], v1[i2, 2] - v1[i0, 2])
    return _bernstein_free(x, y, z)
