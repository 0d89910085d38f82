"""Pressed contact: florets and glumes flatten where they press on each other and on the rachis.

Rigid turns (:mod:`spica.collisions.resolution`) keep organs apart by leaving them touching at points at
best: a section through rigid convex organs is a set of separate islands, far from the nearly
solid section of a real ear (docs/reference-data.md, section Packing). But the glumes clasp the lower florets,
the florets of a spikelet are "closely applied" to each other and the spikelets are appressed on
the rachis, "excavated where the spikelet presses on it": the lemmas are thin shells that give
where they press. This module models that give, and it is the response that rigid turns alone
cannot provide (``docs/explanation/model.md``, Contact: pressing takes in-spikelet contacts out
of the rigid resolution, so that the organs can be packed as closely as a real spikelet's).

Press groups (:func:`press_groups`): the florets and glumes of one side of the ear, whose
spikelets imbricate (or, with ``scope="spikelet"``, of one spikelet); the rachis is an anvil that
every group presses on and that never gives.
Pairs that press are left out of rigid resolution and are drawn slightly overlapping. At every
frame, for every pressing pair (a, b), not attached to each other, whose meshes intersect (the
exact static test of :mod:`spica.ccd`):

1. the direction ``n`` from ``a`` to ``b``: the difference of their centroids, with its component
   along the pair's mean long axis removed when both are elongated (organs of a spikelet stand
   side by side, so their contact faces run along their length);
2. the contact plane ``n . x = c``: halfway between b's lowest and a's highest vertex along
   ``n`` among the vertices that lie in the other organ's bounding box (the local overlap); when
   ``b`` is the anvil, just below all of ``b``;
3. ``a`` and ``b`` give on either side of the plane, in one of three ways (``shape``, the
   ``collisions.press_shape`` setting). With ``s = n . x`` over an organ's vertices, from
   ``s_min`` to ``s_max``, and its limit ``L`` (``c - gap / 2`` for ``a``; ``b`` the same along ``-n``
   with ``c + gap / 2``; an anvil does not move):

   - ``"flatten"`` (the default): the organ's cap past the knee ``K = L - w`` is compressed into
     the band of width ``w`` below the plane, ``s' = K + k (s - K)`` for ``s > K`` with
     ``k = w / (s_max - K)``, and the rest stays where it is (then the cap's vertices on ill-shaped
     triangles slide along the plane: below). The cap lies flush against its
     neighbour, within ``w`` of the plane, as a lemma gives where it presses; the organ keeps its
     volume but for its cap's. ``w`` is the first of :data:`FLATTEN_BANDS`, 0.05 mm (a CT voxel),
     widened for an organ in which the map made a fold (see below); when the band takes in the
     whole organ (``K <= s_min``), the map is the squash;
   - ``"plane"``: every vertex past ``L`` moves along ``-n`` onto ``s = L`` (the limit ``k -> 0`` of
     the flattening, which folds ridged organs: see below);
   - ``"squash"``: the whole organ is squashed along ``n`` until its highest vertex lies on the
     plane: ``s' = L - k (s_max - s)``, the slope ``k = 1 - e / (s_max - s_min)`` for ``s_max`` past
     ``L`` by ``e``. The side away from the contact stays where it is and the displacement fades
     linearly between them: the organ flattens as a whole, not only its cap, and meets its
     neighbour at a point of a curved face rather than flush. (An organ that would keep less than
     :data:`MIN_SLOPE` of its depth keeps that much, and its far side moves back too; an organ
     whose squashes in one frame would keep less than :data:`MIN_VOLUME` of its volume is moved
     back whole instead, not flattened to nothing.)

The test is then repeated, because a flattened organ can reach a third one, and the new pairs
get their planes too; pairs that do not intersect are never touched.

Pressing into another group's room: a pressed organ moves into room that it did not hold (the
flattening's cap keeps its footprint, and slides move vertices along the plane), and an organ
outside its group can stand there, since rigid resolution parted the two as they were before
pressing (on a fitted ear whose florets splay to 47 degrees, the florets of the other side). So
from the second round on, the test also takes every pair of an organ pressed so far with a floret
or glume of another group, which then press on each other as a pair of one group does (both
give), and with an organ of no group that takes part in the collision response (``fixed``: an awn,
the leaf, the peduncle), which gives no more than the anvil: the pressed organ alone gives, to a
plane clear of the fixed organ's local overlap (step 2). Pairs that do not intersect are never
touched here either: on the default ear there is no such pair.

An organ pressed by several neighbours must satisfy all its half-spaces at once: the maps
(``"plane"``: alternating projections onto convex sets, which converge to a point of their
intersection when it is not empty; ``"flatten"`` and ``"squash"``: each plane's on the organ as the
others left it) are repeated in turn until every vertex lies within ``gap / 4`` of its half-spaces.

Why two pressed organs cannot intersect: a triangle is the convex hull of its vertices, so a mesh
whose vertices all lie in a half-space lies in it entirely. After pressing, ``a`` lies in
``n . x <= c - gap / 4`` and ``b`` in ``n . x >= c + gap / 4``: the two meshes are separated by a
slab at least ``gap / 2`` wide and cannot intersect, whatever their shapes. A pair left
intersecting (an organ squeezed between neighbours whose half-spaces leave it no room) is counted
and reported (``press_unresolved`` in ``run.json``); the final static test decides, not the
construction.

Why a squashed organ cannot fold through itself (``"squash"``): a squash is the affine map
``x -> x + ((k - 1) (n . x) + L - k s_max) n`` of all space, whose determinant is ``k > 0``: an
affine bijection. An affine map sends every convex combination of points to the same combination
of their images, so the triangle on the squashed corners is exactly the image of the triangle on
the old ones, and the squashed mesh is the image of the organ under a bijection of space: two
triangles share a point after the squash exactly when they shared one before (its image), and no
triangle loses its area. Squashes in turn compose to an affine bijection again. So an organ that
is one embedded surface before pressing (as grown, every organ is) stays one: no fold, no two
of its triangles crossing, whichever planes and however many. (In float64 the corners are the
images up to rounding, about 1e-14 mm here; ``spica check`` tests every frame exactly.)

Why a flattened organ cannot fold through itself (``"flatten"``): a flattening is the map
``phi: s -> s`` below the knee, ``s -> K + k (s - K)`` above it, of all space along ``n``: continuous
and strictly increasing in ``s`` (``k > 0``), so a homeomorphism, and affine on each of the two
half-spaces ``s <= K`` and ``s >= K``. A triangle whose corners lie in one of them (closed) is
convex and lies in it whole, so the triangle on its moved corners is exactly its image under
``phi``, as under a squash. Only the triangles the knee cuts (a ring around the contact, marked
*inexact*) are not images: their chord lies up to ``(1 - k) a b / (a + b)`` below the bent image, for
corners ``a`` below and ``b`` above the knee. The maps of all planes in turn compose to one
homeomorphism, so after pressing, two triangles that were never cut share a point exactly when
they did before; a pair with an inexact triangle is tested, after the frame is pressed, with the
exact predicates of ``spica check --self``
(:func:`spica.ccd.intersections.self_intersecting_faces`, rational arithmetic where floats cannot
tell). An organ found crossing itself is pressed again, the frame from its start, with the next
wider band of :data:`FLATTEN_BANDS`, the last of which, infinite, is the squash: no triangle is
cut and nothing needs testing. So every flattened organ is an embedded surface, by proof for
the triangles no knee cut and by the exact test for the others. On the default ear (seed 0,
100 frames) the narrowest band made no fold in any frame: no organ was pressed again.

Sliding the flattened vertices (``"flatten"``): inside the band the steep triangles of the cap are
compressed by ``k`` along the normal, and a triangle standing across the band becomes a sliver
(the worst floret angle at maturity fell to 1.7 degrees, against the template's 32.3). So after
each round's flattening, the vertices the two-piece maps moved that lie on a face with an angle
under :data:`RELAX_BELOW` (or on a face next to one) slide along the plane that moved them, each
to where the worst of its own triangles' smallest angles is larger, sweep after sweep
(:func:`_relax`), while a face of its own is under :data:`RELAX_UNTIL`; a vertex that the sweeps
leave on a face still under :data:`RELAX_BELOW` then searches the plane around it more widely
(16 directions, three step lengths), and the sweeps resume. The flat contact stays flat: a slide
keeps the vertex's height ``s`` over its plane. What keeps the proofs:

- pairs: a slide is taken only if the vertex stays in every half-space of its organ that it
  satisfied, and no further out of one it did not, so the organ lies in its half-spaces as
  before and the slab between two pressed organs still parts them;
- the organ itself: every face of a vertex that slid is marked inexact, so it is tested exactly
  after the frame with the triangles the knee cut, and an organ found crossing itself is pressed
  again with the next band; a squash's vertices never slide, so the last band needs no test;
- other organs: the slid frame is tested again by the next round, as any flattened one is;
- shape: a slide is taken only when every triangle of the vertex keeps its orientation and has a
  smallest angle larger than the worst of them before, by a margin (:data:`_GAIN`), so a slide
  never makes an organ's worst triangle worse.

On the default ear the florets' worst angle at maturity is 19.5 degrees (18.4-19.5 over seeds
0-9, 17.3 on ``lax.toml``, 20.0 on ``dense.toml``), within a factor of 2 of the floret template's
32.3; the glumes' 20.0-20.5 against their template's 24.4. Over all 100 frames of a run the florets'
worst is 12.4-17.0 degrees (seeds 0-9), under 16 in at most 5 frames of a run.

Why ``"plane"`` folds an organ: snapping every vertex past the plane onto it is a map of ``s`` that
is constant past the plane (``k = 0``), not a bijection: separate parts of a ridged organ land on
the same plane and cross (4-31 of the 90 florets of the default ear, per frame, before the
flattening replaced it). Any strictly increasing map ``s -> g(s)`` keeps a smooth surface embedded,
but a mesh moves at its vertices and its triangles stay flat between them: a curved ``g`` can carry
a vertex lying 0.05 mm above the middle of a triangle below it, when it lowers that middle more than
the triangle's corners; the two-piece flattening is curved only at its knee, which is why only the
triangles the knee cuts need the test.

What each costs: the flattening keeps the volume and the flush contacts the ear is calibrated
under (the mature default ear 5,341 mm³ and 83.1 mm² against 5,425 and 84.6 snapped onto the
plane), and with its slides its triangles keep half the template's angles. The squash keeps the
triangles best shaped for a given depth (florets' worst angle at maturity 12.6 degrees against the
template's 32.3) but the ear encloses about 40 % less (3,303 mm³, 46.4 mm²): squashed florets
touch at points and their sections are separate islands.

Topology is unchanged (vertices move, faces do not), so the mesh keeps its fixed connectivity.
A pair that pressing's rounds leave intersecting, of one group or reached, is counted
(``press_unresolved``); the exact static test over every frame (``spica check``, the tests)
decides. The default ear, the examples and the benchmark's fitted WATDE0020 ear have none.
"""

from __future__ import annotations

import numba
import numpy as np
from numpy.typing import NDArray

from spica.ccd.broad_phase.boxes import group_lists

__all__ = ["PRESSING_TYPES", "PRESS_SCOPES", "PRESS_SHAPES", "ANVIL", "press_groups", "presses", "press_contacts",
           "contact_plane"]

#: organ types that give where they press on a neighbour of their own spikelet, or on the rachis
PRESSING_TYPES = ("floret", "glume")
#: what a press group is: one spikelet, or one side of the ear (:func:`press_groups`)
PRESS_SCOPES = ("spikelet", "side")
#: how a pressed organ gives (step 3 of the module notes): its cap is flattened into a band below the
#: plane (the default; never folds), its vertices past the plane snap onto it (can fold a
#: non-convex organ), or it is squashed affinely along the normal (never folds, encloses less)
PRESS_SHAPES = ("flatten", "plane", "squash")
#: press group of the rachis: florets and glumes of every spikelet press on it, and it never gives
ANVIL = -2

_ROUNDS = 40
#: least slope of a squash (step 3): an organ that would need less (more than half its depth
#: along the normal past its plane) keeps this much of its depth and is moved back as a whole
MIN_SLOPE = 0.5
#: widths of the band below the contact plane that a ``"flatten"`` map compresses an organ's cap
#: into, mm, tried in turn on an organ that the narrower one folded (step 3): the first is a CT
#: voxel (organs that close are one in a scan), the last takes in the whole organ, the affine squash.
#: 3.2 before it: a floret pressed deep enough to fold under 0.8 keeps far better triangles there than
#: squashed (a fitted ear's: 18.9 degrees against 7.6, the template's 32.3)
FLATTEN_BANDS = np.array([0.05, 0.2, 0.8, 3.2, np.inf])
#: least product of the slopes of all an organ's squashes in one frame (its volume kept): an organ
#: squeezed between neighbours that leave it no room is moved back whole past this, not flattened to
#: nothing (its pairs are then left unresolved and counted)
MIN_VOLUME = 0.3
#: a flattened face with a smaller angle than this (degrees) has its flattened vertices slid along their
#: contact planes (:func:`_relax`): within a factor of 2 of the floret template's smallest angle, 32 degrees
RELAX_BELOW = 20.0
#: ... each of them while a face of its own has an angle smaller than this (degrees): a little above
#: RELAX_BELOW, so that a slid vertex stops once its faces clear it (a higher aim moves many more vertices for
#: no gain in the worst angle)
RELAX_UNTIL = 22.0
_SWEEPS = 50
#: rounds of the wider search (:func:`_slide_vertex`, ``thorough``) for vertices the sweeps left on ill-shaped faces
_THOROUGH = 3
#: a slide is taken when it raises ``1 - cos`` of the worst of a vertex's smallest angles by this factor
_GAIN = 1.05
#: faces at a vertex that :func:`_relax` can slide (a template's vertices have at most 8)
_MOST_FACES = 32
#: an organ is elongated (its long axis is defined) when its largest second moment is this many times the next
_ELONGATED = 2.0


def press_groups(types: NDArray[np.str_], spikelets: NDArray[np.int64], scope: str = "side") -> NDArray[np.int64]:
    """(k,) int64 press group of every organ.

    Florets and glumes press on the others of their group: with ``scope="side"`` (the default) a
    group is one side of the ear, the spikelets of one orthostichy (every other node, with the
    rachis rolling 180 degrees per node), which imbricate and press on each other, and the
    terminal spikelet (the highest index) is a group of its own; with ``scope="spikelet"`` a
    group is one spikelet, and neighbouring spikelets turn apart rigidly. The rachis is :data:`ANVIL`: every
    group presses on it and it never gives. Other organs get -1: they never press.
    """
    if scope not in PRESS_SCOPES:
        raise ValueError(f"press scope {scope!r}: expected one of {', '.join(PRESS_SCOPES)}")
    groups = spikelets
    if scope == "side" and len(spikelets) and spikelets.max() >= 0:
        terminal = spikelets.max()
        groups = np.where(spikelets == terminal, 2, spikelets % 2)
    groups = np.where(np.isin(types, PRESSING_TYPES) & (spikelets >= 0), groups, -1)
    return np.where(types == "rachis", ANVIL, groups).astype(np.int64)


def presses(groups: NDArray[np.int64], a: NDArray[np.int64], b: NDArray[np.int64]) -> NDArray[np.bool_]:
    """Whether organs ``a`` and ``b`` (arrays of indices) press on each other instead of turning apart."""
    ga, gb = groups[a], groups[b]
    return ((ga == gb) & (ga >= 0)) | ((ga == ANVIL) & (gb >= 0)) | ((gb == ANVIL) & (ga >= 0))


@numba.njit(cache=True, nogil=True)
def _moments(points, start, order, organs):
    """Of each organ o of ``organs`` (N,), over its points ``points[order[start[o]:start[o + 1]]]``:
    the (N, 3) centroid, (N, 3, 3) scatter about it, and (N, 3), (N, 3) bounding box. One pass per
    organ in one kernel (not a Python loop over the pressed organs, every round)."""
    n = organs.shape[0]
    centroid, scatter = np.zeros((n, 3)), np.zeros((n, 3, 3))
    low, high = np.full((n, 3), np.inf), np.full((n, 3), -np.inf)
    for j in range(n):
        first, last = start[organs[j]], start[organs[j] + 1]
        for q in range(first, last):
            for d in range(3):
                x = points[order[q], d]
                centroid[j, d] += x
                low[j, d] = min(low[j, d], x)
                high[j, d] = max(high[j, d], x)
        for d in range(3):
            centroid[j, d] /= last - first
        for q in range(first, last):
            for r in range(3):
                offset = points[order[q], r] - centroid[j, r]
                for c in range(3):
                    scatter[j, r, c] += offset * (points[order[q], c] - centroid[j, c])
    return centroid, scatter, low, high


def _shapes(points: NDArray[np.float64], start: NDArray[np.int64], order: NDArray[np.int64],
            organs: NDArray[np.int64]) -> tuple:
    """What a contact plane needs of each organ of ``organs`` (N,) (points as in :func:`_moments`),
    computed once per organ and round: its (N, 3) centroid, (N, 3) unit long axis (zero where the
    organ is not clearly elongated), (N,) whether it is, and (N, 3), (N, 3) bounding box. One
    eigen-decomposition call for all N organs."""
    centroid, scatter, low, high = _moments(points, start, order, np.ascontiguousarray(organs, dtype=np.int64))
    values, vectors = np.linalg.eigh(scatter) if len(organs) else (np.zeros((0, 3)), np.zeros((0, 3, 3)))
    elongated = values[:, 2] >= _ELONGATED * values[:, 1]
    return centroid, np.where(elongated[:, None], vectors[:, :, -1], 0.0), elongated, low, high


def contact_plane(points_a: NDArray[np.float64], points_b: NDArray[np.float64], gap: float) -> tuple[NDArray[np.float64], float]:
    """The contact plane ``n . x = c`` of two organs that overlap (steps 1 and 2 of the module notes).

    Parameters
    ----------
    points_a, points_b : (p, 3), (q, 3) float64
        The two organs' vertices.
    gap : float
        Margin of the local overlap boxes, mm.

    Returns
    -------
    normal : (3,) float64
        Unit direction from ``a`` towards ``b``.
    offset : float
        ``c``.
    """
    points = np.concatenate([points_a, points_b]).astype(np.float64)
    start = np.array([0, len(points_a), len(points)], dtype=np.int64)
    order = np.arange(len(points))
    centroid, axis, elongated, low, high = _shapes(points, start, order, np.array([0, 1]))
    normals, offsets = _pair_planes(points, start, order, np.array([0]), np.array([1]),
                                    np.array([False]), np.array([False]), centroid, axis, elongated, low, high, gap)
    return normals[0], float(offsets[0])


@numba.njit(cache=True, nogil=True, inline="always")
def _dot(x, y):
    return x[0] * y[0] + x[1] * y[1] + x[2] * y[2]


@numba.njit(cache=True, nogil=True)
def _pair_planes(points, start, order, a, b, anvil, fixed, centroid, axis, elongated, low, high, gap):
    """Contact planes of organ pairs (steps 1 and 2 of the module notes), one pass over all pairs.

    Parameters
    ----------
    points : (n, 3) float64
    start, order : (u + 1,), (n',) int64
        CSR lists of vertices: organ ``o``'s are ``order[start[o]:start[o + 1]]``.
    a, b : (P,) int64
        Organs of each pair (indices into the lists and the per-organ arrays).
    anvil : (P,) bool
        b is the anvil: the plane just clears all of b.
    fixed : (P,) bool
        b does not give either (an awn that a pressed floret reached): the plane just clears b's
        local overlap.
    centroid, axis : (u, 3) float64
        Per organ; axis is used where ``elongated``.
    elongated : (u,) bool
    low, high : (u, 3) float64
        Bounding boxes.
    gap : float

    Returns
    -------
    normals : (P, 3) float64
        Unit directions from a towards b.
    offsets : (P,) float64
        ``c`` of the contact plane; for an anvil pair, the plane's offset ``c - gap / 2`` below all of b;
        for a fixed one, below b's local overlap.
    """
    n_pairs = a.shape[0]
    normals = np.empty((n_pairs, 3))
    offsets = np.empty(n_pairs)
    for p in range(n_pairs):
        i, j = a[p], b[p]
        between = centroid[j] - centroid[i]
        normal = between
        if elongated[i] and elongated[j]:
            sign = 1.0 if _dot(axis[i], axis[j]) >= 0 else -1.0
            joint = axis[i] + sign * axis[j]
            across = between - (_dot(between, joint) / _dot(joint, joint)) * joint
            if np.sqrt(_dot(across, across)) > 0.1 * np.sqrt(_dot(between, between)):
                normal = across
        length = np.sqrt(_dot(normal, normal))
        if length > 0.0:
            normal = normal / length
        else:  # coincident centroids: any plane separates
            normal = np.array([1.0, 0.0, 0.0])
        for d in range(3):  # a loop, not an array assignment (see spica.ccd.broad_phase.boxes.grown_rows)
            normals[p, d] = normal[d]
        if anvil[p]:
            lowest = np.inf
            for q in range(start[j], start[j + 1]):
                lowest = min(lowest, _dot(points[order[q]], normal))
            offsets[p] = lowest - gap / 2
            continue
        # the local overlap: vertices of each organ inside the other's box (all of them if none are)
        highest_a = _extreme_near(points, order, start[i], start[i + 1], low[j] - gap, high[j] + gap, normal, _HIGHEST)
        lowest_b = _extreme_near(points, order, start[j], start[j + 1], low[i] - gap, high[i] + gap, normal, _LOWEST)
        offsets[p] = lowest_b - gap / 2 if fixed[p] else 0.5 * (highest_a + lowest_b)
    return normals, offsets


#: the ``highest`` flags of _extreme_near as np.bool_ values, not literals: numba compiles it once, not once for each
_HIGHEST, _LOWEST = np.bool_(True), np.bool_(False)


@numba.njit(cache=True, nogil=True)
def _extreme_near(points, order, begin, end, box_low, box_high, normal, highest):
    """Highest (or lowest) ``normal . x`` over the listed vertices inside the box, over all of them
    when none is."""
    best_in = -np.inf if highest else np.inf
    best_all = best_in
    inside = False
    for q in range(begin, end):
        x = points[order[q]]
        value = _dot(x, normal)
        best_all = max(best_all, value) if highest else min(best_all, value)
        if (x[0] >= box_low[0] and x[1] >= box_low[1] and x[2] >= box_low[2]
                and x[0] <= box_high[0] and x[1] <= box_high[1] and x[2] <= box_high[2]):
            inside = True
            best_in = max(best_in, value) if highest else min(best_in, value)
    return best_in if inside else best_all


@numba.njit(cache=True, nogil=True, inline="always")
def _worst_excess(points, order, begin, end, normals, limits, plane_begin, plane_end):
    """The largest ``normals[j] . x - limits[j]`` over the listed vertices and the planes
    ``plane_begin:plane_end`` (-inf for none): how far an organ still stands out of its half-spaces."""
    worst = -np.inf
    for j in range(plane_begin, plane_end):
        for q in range(begin, end):
            worst = max(worst, _dot(points[order[q]], normals[j]) - limits[j])
    return worst


@numba.njit(cache=True, nogil=True)
def _project(points, start, order, organs, plane_start, normals, limits, tolerance, rounds):
    """Move each listed organ's vertices in place into all its half-spaces ``normals[j] . x <= limits[j]``,
    ``j`` in ``plane_start[u]:plane_start[u + 1]`` for the u-th organ (alternating projections, until all
    hold within ``tolerance`` or the rounds run out: the caller's exact test decides)."""
    for u in range(organs.shape[0]):
        o = organs[u]
        for _ in range(rounds):
            for j in range(plane_start[u], plane_start[u + 1]):
                for q in range(start[o], start[o + 1]):
                    v = order[q]
                    excess = _dot(points[v], normals[j]) - limits[j]
                    if excess > 0.0:
                        for d in range(3):
                            points[v, d] -= excess * normals[j, d]
            if _worst_excess(points, order, start[o], start[o + 1], normals, limits,
                             plane_start[u], plane_start[u + 1]) <= tolerance:
                break


@numba.njit(cache=True, nogil=True, inline="always")
def _span(points, order, begin, end, normal):
    """Highest and lowest ``normal . x`` over the listed vertices."""
    highest, lowest = -np.inf, np.inf
    for q in range(begin, end):
        s = _dot(points[order[q]], normal)
        highest = max(highest, s)
        lowest = min(lowest, s)
    return highest, lowest


@numba.njit(cache=True, nogil=True)
def _squash(points, start, order, organs, plane_start, normals, limits, tolerance, rounds, volume):
    """Squash each listed organ in place into all its half-spaces ``normals[j] . x <= limits[j]``,
    ``j`` in ``plane_start[u]:plane_start[u + 1]`` for the u-th organ: for each violated plane in
    turn, the affine squash of the module notes (step 3), until all hold within ``tolerance`` or
    the rounds run out (the caller's exact test decides). ``volume`` (k,): the product of the
    slopes each organ has had, read and updated; it never falls below :data:`MIN_VOLUME`."""
    for u in range(organs.shape[0]):
        o = organs[u]
        for _ in range(rounds):
            for j in range(plane_start[u], plane_start[u + 1]):
                highest, lowest = _span(points, order, start[o], start[o + 1], normals[j])
                excess = highest - limits[j]
                if excess <= 0.0:
                    continue
                extent = highest - lowest
                slope = max(1.0 - excess / extent, MIN_SLOPE) if extent > 0.0 else 1.0
                slope = min(1.0, max(slope, MIN_VOLUME / volume[o]))
                volume[o] *= slope
                for q in range(start[o], start[o + 1]):
                    v = order[q]
                    s = _dot(points[v], normals[j])
                    shift = (limits[j] - slope * (highest - s)) - s
                    for d in range(3):
                        points[v, d] += shift * normals[j, d]
            if _worst_excess(points, order, start[o], start[o + 1], normals, limits,
                             plane_start[u], plane_start[u + 1]) <= tolerance:
                break


@numba.njit(cache=True, nogil=True)
def _flatten(points, start, order, face_start, face_order, faces, organs, plane_start, normals, limits, tolerance,
             rounds, band, inexact, slide):
    """Flatten each listed organ in place into all its half-spaces ``normals[j] . x <= limits[j]``
    (``j`` as in :func:`_squash`): for each violated plane in turn, the two-piece map of the module
    notes (step 3, ``"flatten"``) with the organ's ``band`` (k,) width, until all hold within
    ``tolerance`` or the rounds run out. An organ whose band reaches below its lowest vertex is
    squashed whole instead (one affine map). ``inexact`` (m,) bool, per face of ``faces`` (listed
    per organ by ``face_start``, ``face_order``): set for every face a map's knee passes through,
    the faces whose flattened triangle is not the image of the old one. ``slide`` (n, 3): set to the
    normal of the plane for every vertex a two-piece map moves (not a squash's)."""
    for u in range(organs.shape[0]):
        o = organs[u]
        for _ in range(rounds):
            for j in range(plane_start[u], plane_start[u + 1]):
                highest, lowest = _span(points, order, start[o], start[o + 1], normals[j])
                if highest <= limits[j]:
                    continue
                knee = limits[j] - band[o]
                two_piece = knee > lowest
                if not two_piece:  # the band holds the whole organ: the squash, one affine map
                    extent = highest - lowest
                    knee = lowest
                    slope = max((limits[j] - lowest) / extent, MIN_SLOPE) if extent > 0.0 else 1.0
                    shift_far = limits[j] - (lowest + slope * extent)
                else:
                    slope = (limits[j] - knee) / (highest - knee)
                    shift_far = 0.0
                    for q in range(face_start[o], face_start[o + 1]):
                        f = face_order[q]
                        below = above = False
                        for c in range(3):
                            s = _dot(points[faces[f, c]], normals[j])
                            below = below or s < knee
                            above = above or s > knee
                        if below and above:
                            inexact[f] = True
                for q in range(start[o], start[o + 1]):
                    v = order[q]
                    s = _dot(points[v], normals[j])
                    shift = shift_far + (knee + slope * (s - knee) - s if s > knee else 0.0)
                    for d in range(3):
                        points[v, d] += shift * normals[j, d]
                    if two_piece and shift != 0.0:
                        for d in range(3):  # a loop, not an array assignment (see boxes.grown_rows)
                            slide[v, d] = normals[j, d]
            if _worst_excess(points, order, start[o], start[o + 1], normals, limits,
                             plane_start[u], plane_start[u + 1]) <= tolerance:
                break


@numba.njit(cache=True, nogil=True, inline="always")
def _edges(points, faces, f, v, x):
    """The edge vectors ab, bc, ca of triangle ``f`` (9 floats), with vertex ``v`` at ``x`` (3,)."""
    i, j, k = faces[f, 0], faces[f, 1], faces[f, 2]
    a = x if i == v else points[i]
    b = x if j == v else points[j]
    c = x if k == v else points[k]
    return (b[0] - a[0], b[1] - a[1], b[2] - a[2], c[0] - b[0], c[1] - b[1], c[2] - b[2],
            a[0] - c[0], a[1] - c[1], a[2] - c[2])


@numba.njit(cache=True, nogil=True, inline="always")
def _corner_cosines(points, faces, f, v, x):
    """Largest cosine of triangle ``f``'s three corner angles (its smallest angle's) and its (unnormalised)
    normal, with vertex ``v`` at ``x`` (3,) instead of where it is."""
    ab0, ab1, ab2, bc0, bc1, bc2, ca0, ca1, ca2 = _edges(points, faces, f, v, x)
    lab = ab0 * ab0 + ab1 * ab1 + ab2 * ab2
    lbc = bc0 * bc0 + bc1 * bc1 + bc2 * bc2
    lca = ca0 * ca0 + ca1 * ca1 + ca2 * ca2
    largest = 1.0
    if lab > 0.0 and lbc > 0.0 and lca > 0.0:
        at_a = -(ab0 * ca0 + ab1 * ca1 + ab2 * ca2) / np.sqrt(lab * lca)
        at_b = -(ab0 * bc0 + ab1 * bc1 + ab2 * bc2) / np.sqrt(lab * lbc)
        at_c = -(bc0 * ca0 + bc1 * ca1 + bc2 * ca2) / np.sqrt(lbc * lca)
        largest = max(at_a, max(at_b, at_c))
    return largest, ab1 * bc2 - ab2 * bc1, ab2 * bc0 - ab0 * bc2, ab0 * bc1 - ab1 * bc0


@numba.njit(cache=True, nogil=True, inline="always")
def _shaped_within(points, faces, f, v, x, bound, before):
    """Whether triangle ``f``, with vertex ``v`` at ``x`` (3,), has no corner angle whose cosine exceeds
    ``bound`` (> 0) and its normal on the side of ``before`` (3,) (the same test as
    :func:`_corner_cosines`' without its square roots)."""
    ab0, ab1, ab2, bc0, bc1, bc2, ca0, ca1, ca2 = _edges(points, faces, f, v, x)
    if ((ab1 * bc2 - ab2 * bc1) * before[0] + (ab2 * bc0 - ab0 * bc2) * before[1]
            + (ab0 * bc1 - ab1 * bc0) * before[2]) <= 0.0:
        return False
    lab = ab0 * ab0 + ab1 * ab1 + ab2 * ab2
    lbc = bc0 * bc0 + bc1 * bc1 + bc2 * bc2
    lca = ca0 * ca0 + ca1 * ca1 + ca2 * ca2
    squared = bound * bound
    at_a = -(ab0 * ca0 + ab1 * ca1 + ab2 * ca2)
    at_b = -(ab0 * bc0 + ab1 * bc1 + ab2 * bc2)
    at_c = -(bc0 * ca0 + bc1 * ca1 + bc2 * ca2)
    return not ((at_a > 0.0 and at_a * at_a > squared * lab * lca) or (at_b > 0.0 and at_b * at_b > squared * lab * lbc)
                or (at_c > 0.0 and at_c * at_c > squared * lbc * lca))


@numba.njit(cache=True, nogil=True)
def _slide_vertex(points, faces, corner_start, corners, v, normal, normals, limits, plane_begin, plane_end, before,
                  enough, thorough):
    """Move vertex ``v`` along the plane of ``normal`` (3,) to where the worst of its triangles' smallest
    angles is larger, keeping every triangle's orientation and every half-space ``normals[j] . x <=
    limits[j]`` (``j`` in ``plane_begin:plane_end``) it met, or lies no further out of: True if it moved.
    A vertex whose faces' smallest angles all have cosines up to ``enough`` stays. ``before``: (d, 3)
    scratch, d at least the vertex's number of faces.

    Tried in turn: steps of 1, 1/2 and 1/4 towards the mean of its neighbours along the plane, then
    steps of a tenth and a fortieth of its mean edge along two directions of the plane and back; and
    when ``thorough``, steps of 0.3, 0.1 and 0.03 of it in 16 directions of the plane."""
    begin, end = corner_start[v], corner_start[v + 1]
    degree = end - begin
    if degree == 0 or degree > before.shape[0]:
        return False
    p0, p1, p2 = points[v, 0], points[v, 1], points[v, 2]
    n0, n1, n2 = normal[0], normal[1], normal[2]
    worst = -1.0
    m0 = m1 = m2 = 0.0
    edge = 0.0
    for r in range(degree):
        f = corners[begin + r] // 3
        largest, before[r, 0], before[r, 1], before[r, 2] = _corner_cosines(points, faces, f, -1, points[v])
        worst = max(worst, largest)
        for c in range(3):
            w = faces[f, c]
            if w != v:
                d0, d1, d2 = points[w, 0] - p0, points[w, 1] - p1, points[w, 2] - p2
                m0, m1, m2 = m0 + d0, m1 + d1, m2 + d2
                edge += np.sqrt(d0 * d0 + d1 * d1 + d2 * d2)
    if worst <= enough:
        return False
    # towards the neighbours' mean, along the plane
    t0, t1, t2 = m0 / (2 * degree), m1 / (2 * degree), m2 / (2 * degree)
    along = t0 * n0 + t1 * n1 + t2 * n2
    t0, t1, t2 = t0 - along * n0, t1 - along * n1, t2 - along * n2
    pull = np.sqrt(t0 * t0 + t1 * t1 + t2 * t2)
    if pull > 0.0:
        e0, e1, e2 = t0 / pull, t1 / pull, t2 / pull
    else:  # no pull: any direction of the plane
        e0, e1, e2 = (1.0, 0.0, 0.0) if abs(n0) < 0.9 else (0.0, 1.0, 0.0)
        along = e0 * n0 + e1 * n1 + e2 * n2
        e0, e1, e2 = e0 - along * n0, e1 - along * n1, e2 - along * n2
        size = np.sqrt(e0 * e0 + e1 * e1 + e2 * e2)
        e0, e1, e2 = e0 / size, e1 / size, e2 / size
    f0, f1, f2 = n1 * e2 - n2 * e1, n2 * e0 - n0 * e2, n0 * e1 - n1 * e0
    edge /= 2 * degree
    bound = 1.0 - _GAIN * (1.0 - worst)  # > 0: a triangle's smallest angle is at most 60 degrees
    x = np.empty(3)
    for t in range(59 if thorough else 11):
        if t < 3:
            scale = 0.5 ** t
            x[0], x[1], x[2] = p0 + scale * t0, p1 + scale * t1, p2 + scale * t2
        elif t >= 11:
            h = edge * (0.3, 0.1, 0.03)[(t - 11) // 16]
            turn = 2.0 * np.pi * ((t - 11) % 16) / 16.0
            c, s = h * np.cos(turn), h * np.sin(turn)
            x[0], x[1], x[2] = p0 + c * e0 + s * f0, p1 + c * e1 + s * f1, p2 + c * e2 + s * f2
        else:
            h = edge * (0.1 if t < 7 else 0.025) * (1.0 if t % 2 == 1 else -1.0)
            if (t - 3) % 4 < 2:
                x[0], x[1], x[2] = p0 + h * e0, p1 + h * e1, p2 + h * e2
            else:
                x[0], x[1], x[2] = p0 + h * f0, p1 + h * f1, p2 + h * f2
        inside = True
        for j in range(plane_begin, plane_end):
            if _dot(x, normals[j]) > max(limits[j], _dot(points[v], normals[j])):
                inside = False
                break
        if not inside:
            continue
        better = True
        for r in range(degree):
            if not _shaped_within(points, faces, corners[begin + r] // 3, v, x, bound, before[r]):
                better = False
                break
        if better:
            points[v, 0], points[v, 1], points[v, 2] = x[0], x[1], x[2]
            return True
    return False


@numba.njit(cache=True, nogil=True, inline="always")
def _touched(faces, corner_start, corners, v, inexact, stale):
    """Vertex ``v`` slid: its faces are ``inexact`` and their vertices ``stale`` (to be tried again)."""
    for r in range(corner_start[v], corner_start[v + 1]):
        g = corners[r] // 3
        inexact[g] = True
        for e in range(3):
            stale[faces[g, e]] = True


@numba.njit(cache=True, nogil=True)
def _slide_pass(points, faces, corner_start, corners, vertices, slide, normals, limits, plane_begin, plane_end,
                before, enough, thorough, inexact, stale):
    """One pass of :func:`_slide_vertex` over ``vertices`` (c,), each along its own plane ``slide[v]``:
    True if one moved. A sweep (not ``thorough``) tries only the ``stale`` ones and clears their flag (a
    vertex that failed with its neighbours where they are would fail again); the wider search tries
    every one. A vertex that moves marks its faces ``inexact`` and their vertices ``stale``."""
    changed = False
    for v in vertices:
        if not thorough:
            if not stale[v]:
                continue
            stale[v] = False
        if _slide_vertex(points, faces, corner_start, corners, v, slide[v], normals, limits, plane_begin, plane_end,
                         before, enough, thorough):
            changed = True
            _touched(faces, corner_start, corners, v, inexact, stale)
    return changed


@numba.njit(cache=True, nogil=True)
def _relax(points, faces, corner_start, corners, face_start, face_order, organs, plane_start, normals, limits,
           slide, largest_cosine, enough, sweeps, inexact):
    """Slide the flattened vertices of each listed organ's ill-shaped faces along their contact planes
    (:func:`_slide_vertex`), sweep after sweep until none moves or ``sweeps`` are done.

    A face is ill-shaped when its smallest angle's cosine exceeds ``largest_cosine``; the vertices
    that slide are those a flattening moved (``slide`` (n, 3): the normal of the plane that last
    moved each vertex, zero for none) on such a face or on a face next to one, while any of their
    faces' smallest angle has a cosine above ``enough``. Every face of a vertex
    that slides is marked ``inexact`` (m,) (its triangle is no longer the image of the old one)."""
    n = points.shape[0]
    chosen = np.full(n, -1, dtype=np.int64)
    active = np.empty(n, dtype=np.int64)
    before = np.empty((_MOST_FACES, 3))
    stale = np.zeros(n, dtype=np.bool_)  # its neighbourhood moved since it last tried
    origin = np.zeros(3)
    for u in range(organs.shape[0]):
        o = organs[u]
        count = 0
        for q in range(face_start[o], face_start[o + 1]):
            f = face_order[q]
            moved = False
            for c in range(3):
                moved = moved or _dot(slide[faces[f, c]], slide[faces[f, c]]) > 0.0
            if not moved or _corner_cosines(points, faces, f, -1, origin)[0] <= largest_cosine:
                continue
            for c in range(3):
                v = faces[f, c]
                for r in range(corner_start[v], corner_start[v + 1]):
                    g = corners[r] // 3
                    for e in range(3):
                        w = faces[g, e]
                        if chosen[w] != u and _dot(slide[w], slide[w]) > 0.0:
                            chosen[w] = u
                            active[count] = w
                            count += 1
        for a in range(count):
            stale[active[a]] = True
        # `thorough` as np.bool_ values, not literals: numba compiles _slide_pass (and _slide_vertex) once,
        # not once for each literal
        sweep, thorough = np.bool_(False), np.bool_(True)
        for search in range(_THOROUGH + 1):
            for _ in range(sweeps):
                if not _slide_pass(points, faces, corner_start, corners, active[:count], slide, normals, limits,
                                   plane_start[u], plane_start[u + 1], before, enough, sweep, inexact, stale):
                    break
            # the vertices of faces still ill-shaped search the plane around them more widely
            if search == _THOROUGH or not _slide_pass(points, faces, corner_start, corners, active[:count], slide,
                                                      normals, limits, plane_start[u], plane_start[u + 1], before,
                                                      largest_cosine, thorough, inexact, stale):
                break
        for a in range(count):
            stale[active[a]] = False


def _intersecting_pressing(vertices, faces, face_organ, groups, parent, hints=None, directions=None, moved=None,
                           fixed=None):
    """(P, 2) pressing organ pairs (a < b, not attached) whose meshes intersect (exact static test),
    and (P, 2) two intersecting faces (rows of ``faces``) of each.

    The pairs that press (:func:`presses`) are examined: ``allowed=groups`` of
    :func:`spica.ccd.intersecting_groups` is that rule. With ``moved`` (k,) bool, the organs pressed so
    far, also every pair of a moved organ with another pressing or ``fixed`` (k,) organ of another
    group (:func:`_reached`). ``hints``: face pairs to try first; ``directions``: separating directions
    to try first, and to keep.
    """
    from spica.ccd import intersecting_groups

    if len(faces) == 0:
        return np.zeros((0, 2), dtype=np.int64), np.zeros((0, 2), dtype=np.int64)
    allowed = groups if moved is None or not moved.any() else _reached(groups, moved, fixed)
    return intersecting_groups(vertices, faces, face_organ, parent, allowed=allowed, anvil=ANVIL, hints=hints,
                               directions=directions, return_witnesses=True)


def _reached(groups: NDArray[np.int64], moved: NDArray[np.bool_], fixed: NDArray[np.bool_]) -> NDArray[np.bool_]:
    """(k, k) bool: the organ pairs that press once the organs ``moved`` (k,) have been pressed. Those of
    :func:`presses`, and a moved organ with any other organ that gives (a floret or glume of another
    group) or is ``fixed`` (k,): pressing moves an organ into room that it did not hold, where an organ
    outside its group can stand (rigid resolution parted them as they were before pressing)."""
    organs = np.arange(len(groups))
    same = presses(groups, organs[:, None], organs[None, :])
    reachable = (groups >= 0) | fixed
    return same | (moved[:, None] & reachable[None, :] & (groups[:, None] != groups[None, :]))


def press_contacts(vertices: NDArray[np.floating], faces: NDArray[np.int64], vertex_organ: NDArray[np.int64],
                   groups: NDArray[np.int64], gap: float, *, shape: str = "flatten",
                   parent: NDArray[np.int64] | None = None,
                   present: NDArray[np.bool_] | None = None, max_rounds: int = 6,
                   hints: NDArray[np.int64] | None = None, directions: NDArray[np.float64] | None = None,
                   return_witnesses: bool = False, bands: NDArray[np.float64] = FLATTEN_BANDS,
                   fixed: NDArray[np.bool_] | None = None):
    """Press the organs of one frame that intersect others of their group (see the module notes).

    Only pairs that intersect (the exact static test of :mod:`spica.ccd`) are pressed; the test is
    repeated after pressing, since a flattened organ can reach a third one, until none is left. A
    pressed organ that reaches an organ outside its group presses on it too (module notes,
    "Pressing into another group's room").

    Parameters
    ----------
    vertices : (n, 3) float
    faces : (m, 3) int64
        Triangles over all organs.
    vertex_organ : (n,) int64
    groups : (k,) int64
        Press group of every organ (:func:`press_groups`): -1 for none, :data:`ANVIL` for organs
        that others press on but that never give.
    gap : float
        Slab left between pressed organs, mm (> 0).
    shape : {"flatten", "plane", "squash"}, default "flatten"
        How a pressed organ gives (:data:`PRESS_SHAPES`, step 3 of the module notes): ``"flatten"``
        compresses its cap into a band below the contact plane and slides the vertices of its
        ill-shaped triangles along the plane (never folds: tested exactly where not proved);
        ``"plane"`` snaps its vertices past the plane onto it (a non-convex organ can fold through
        itself); ``"squash"`` squashes it affinely along the normal (never folds, and encloses
        less).
    parent : (k,) int64, optional
        Organ each organ is attached to (-1 none): attached pairs are left as they are.
    present : (k,) bool, optional
        Organs that exist in this frame (absent ones never press).
    max_rounds : int
        Rounds of test and pressing.
    hints : (H, 2) int, optional
        Face pairs (rows of ``faces``) that the first intersection test tries first, e.g. the
        witnesses of the previous frame: only faster, the result is the same.
    directions : (k, k, 3) float64, optional
        Separating directions of organ pairs, read and updated by every test
        (:func:`spica.ccd.intersecting_groups`), e.g. one array over all frames of a run: only
        faster, the result is the same.
    return_witnesses : bool, default False
        Also return the witnesses of the first test: (W, 2) int64 intersecting face pairs (rows of
        ``faces``), one per organ pair found intersecting.
    bands : (B,) float64, default :data:`FLATTEN_BANDS`
        ``"flatten"``: the band widths an organ is tried with in turn, positive and increasing, mm.
        An organ still crossing itself at the last is left so (with the default, the last is
        infinite: the squash, which never folds).
    fixed : (k,) bool, optional
        Organs of no group that a pressed organ must not press into either (the awns, when they
        take part in the collision response): they never give, and a pressed organ that reaches
        one gives alone, to a plane clear of its local overlap.

    Returns
    -------
    vertices : (n, 3) float64
        The pressed frame.
    contacts : int
        Organ pairs pressed.
    unresolved : int
        Pressing pairs (of one group, or reached by a pressed organ) that still intersect (0 unless
        an organ is squeezed between neighbours whose half-spaces leave it no room).
    witnesses : (W, 2) int64
        With ``return_witnesses``.
    """
    if shape not in PRESS_SHAPES:
        raise ValueError(f"shape must be one of {PRESS_SHAPES}, got {shape!r}")
    k = len(groups)
    parent = np.full(k, -1, dtype=np.int64) if parent is None else np.asarray(parent, dtype=np.int64)
    face_organ = vertex_organ[faces[:, 0]]
    fixed = np.zeros(k, dtype=np.bool_) if fixed is None else np.asarray(fixed, dtype=np.bool_) & (groups == -1)
    pressing = (groups >= 0) | (groups == ANVIL)
    if present is not None:
        pressing, fixed = pressing & present, fixed & present
    chosen = np.flatnonzero(pressing[face_organ])  # the faces tested, as rows of the caller's faces
    reachable = np.flatnonzero(fixed[face_organ])  # and those tested once a pressed organ is near
    if hints is not None and len(hints):
        row = np.full(len(faces), -1, dtype=np.int64)
        row[chosen] = np.arange(len(chosen))
        hints = row[np.asarray(hints, dtype=np.int64).reshape(-1, 2)]
        hints = hints[(hints >= 0).all(axis=1)]
    press = _Press(np.asarray(vertices, dtype=np.float64), np.ascontiguousarray(faces[chosen], dtype=np.int64),
                   face_organ[chosen], groups, parent, gap, shape, max_rounds, directions, fixed,
                   np.ascontiguousarray(faces[reachable], dtype=np.int64), face_organ[reachable],
                   *group_lists(np.asarray(vertex_organ, dtype=np.int64), k))
    bands = np.asarray(bands, dtype=np.float64)
    if len(bands) == 0 or np.any(bands <= 0) or np.any(np.diff(bands) <= 0):
        raise ValueError(f"bands must be positive and increasing, got {bands}")
    band = np.zeros(k, dtype=np.int64)  # each organ's place in bands
    while True:
        out, pressed, remaining, found, inexact = press.rounds(bands[band], hints)
        crossing = press.crossing(out, inexact) if shape == "flatten" else np.zeros(0, dtype=np.int64)
        crossing = crossing[band[crossing] < len(bands) - 1]
        if len(crossing) == 0:
            break
        # a fold where a knee cut a triangle: those organs again with the next wider band (the
        # last, infinite, is the affine squash, which has no such triangle), the frame from its start
        band[crossing] += 1
    witnesses = chosen[found]
    return (out, pressed, remaining) + ((witnesses,) if return_witnesses else ())


class _Press:
    """The pressing of one frame (the rounds of :func:`press_contacts`), runnable again with other bands.

    ``vertices`` (n, 3) float64 as given; ``faces`` (m, 3) and ``face_organ`` (m,): the faces of the
    pressing organs; ``fixed`` (k,) bool, the organs of no group that a pressed organ presses on, and
    ``fixed_faces`` (f, 3), ``fixed_face_organ`` (f,) their faces; ``start``, ``order``: CSR lists of
    every organ's vertices.
    """

    def __init__(self, vertices, faces, face_organ, groups, parent, gap, shape, max_rounds, directions, fixed,
                 fixed_faces, fixed_face_organ, start, order):
        self.vertices, self.faces, self.face_organ = vertices, faces, face_organ
        self.groups, self.parent, self.gap, self.shape, self.max_rounds = groups, parent, gap, shape, max_rounds
        self.directions, self.fixed, self.start, self.order = directions, fixed, start, order
        self.fixed_faces, self.fixed_face_organ = fixed_faces, fixed_face_organ
        # the fixed organs' boxes: they never move while the frame is pressed
        self.fixed_organs = np.unique(fixed_face_organ)
        _, _, self.fixed_low, self.fixed_high = _moments(vertices, start, order, self.fixed_organs)
        self.face_start, self.face_order = group_lists(np.asarray(face_organ, dtype=np.int64), len(groups))
        # every vertex's faces: corners[corner_start[v]:corner_start[v + 1]] // 3
        self.corner_start, self.corners = group_lists(faces.ravel(), len(vertices))

    def rounds(self, band, hints):
        """Test and press until no pressing pair intersects or the rounds run out: the (n, 3)
        pressed frame, the pairs pressed, those left intersecting, the (W, 2) first test's
        witnesses (rows of ``faces``) and (m,) whether a flattening knee cut each face."""
        groups, gap, k = self.groups, self.gap, len(self.groups)
        start, order = self.start, self.order
        out = self.vertices.copy()
        inexact = np.zeros(len(self.faces), dtype=np.bool_)
        slide = np.zeros((len(out), 3))
        centroid, axis, low, high = np.zeros((k, 3)), np.zeros((k, 3)), np.zeros((k, 3)), np.zeros((k, 3))
        elongated = np.zeros(k, dtype=np.bool_)
        # every plane so far, in the order made (round by round, pair by pair, a's before b's)
        plane_organ, plane_normal, plane_limit = np.zeros(0, dtype=np.int64), np.zeros((0, 3)), np.zeros(0)
        pressed = np.zeros(0, dtype=np.int64)  # a k + b of the pairs pressed
        volume = np.ones(k)  # of each organ, what its squashes kept (the product of their slopes)
        moved = np.zeros(k, dtype=np.bool_)  # organs pressed so far
        gives = groups >= 0
        witnesses = None
        for round_ in range(self.max_rounds):
            faces, face_organ = self._tested(out, moved)
            pairs, found = _intersecting_pressing(out, faces, face_organ, groups, self.parent,
                                                  hints if round_ == 0 else None, self.directions, moved, self.fixed)
            if round_ == 0:
                witnesses = found
            if len(pairs) == 0:
                return out, len(pressed), 0, witnesses, inexact
            organs = np.unique(pairs)
            # as they stand before this round's pressing
            centroid[organs], axis[organs], elongated[organs], low[organs], high[organs] = _shapes(
                out, start, order, organs)
            swap = ~gives[pairs[:, 0]]  # the anvil, or a fixed organ, is always b
            a, b = np.where(swap, pairs[:, 1], pairs[:, 0]), np.where(swap, pairs[:, 0], pairs[:, 1])
            anvil = groups[b] == ANVIL
            normals, offsets = _pair_planes(out, start, order, a, b, anvil, ~gives[b] & ~anvil, centroid, axis,
                                            elongated, low, high, gap)
            # pair p gives a its plane, then b the opposite one (an anvil never gives)
            new_organ = np.stack([a, b], axis=1).ravel()
            new_normal = np.stack([normals, -normals], axis=1).reshape(-1, 3)
            new_limit = np.stack([offsets - gap / 2, -(offsets + gap / 2)], axis=1).ravel()
            giving = gives[new_organ]
            plane_organ = np.concatenate([plane_organ, new_organ[giving]])
            plane_normal = np.concatenate([plane_normal, new_normal[giving]])
            plane_limit = np.concatenate([plane_limit, new_limit[giving]])
            pressed = np.union1d(pressed, a * k + b)
            # each moving organ's planes, all rounds, in the order made
            moving = organs[gives[organs]]
            moved[moving] = True
            rows = np.flatnonzero(np.isin(plane_organ, moving))
            rows = rows[np.argsort(plane_organ[rows], kind="stable")]
            counts = np.bincount(plane_organ[rows], minlength=k)[moving]
            plane_start = np.r_[0, np.cumsum(counts)].astype(np.int64)
            normals, limits = np.ascontiguousarray(plane_normal[rows]), np.ascontiguousarray(plane_limit[rows])
            if self.shape == "flatten":
                _flatten(out, start, order, self.face_start, self.face_order, self.faces, moving, plane_start,
                         normals, limits, gap / 4, _ROUNDS, band, inexact, slide)
                _relax(out, self.faces, self.corner_start, self.corners, self.face_start, self.face_order, moving,
                       plane_start, normals, limits, slide, np.cos(np.radians(RELAX_BELOW)),
                       np.cos(np.radians(RELAX_UNTIL)), _SWEEPS, inexact)
            elif self.shape == "squash":
                _squash(out, start, order, moving, plane_start, normals, limits, gap / 4, _ROUNDS, volume)
            else:
                _project(out, start, order, moving, plane_start, normals, limits, gap / 4, _ROUNDS)
        faces, face_organ = self._tested(out, moved)
        remaining = len(_intersecting_pressing(out, faces, face_organ, groups, self.parent,
                                               directions=self.directions, moved=moved, fixed=self.fixed)[0])
        return out, len(pressed), remaining, witnesses, inexact

    def _tested(self, vertices, moved):
        """The (m', 3) faces and (m',) face organs a round tests on the frame ``vertices`` (n, 3), once the
        organs ``moved`` (k,) have been pressed: the pressing organs' faces (first, so that a witness
        is a row of ``faces``), and the faces of every fixed organ whose box meets a moved organ's."""
        if len(self.fixed_organs) == 0 or not moved.any():
            return self.faces, self.face_organ
        _, _, low, high = _moments(vertices, self.start, self.order, np.flatnonzero(moved))
        near = ((self.fixed_low[:, None, :] <= high[None, :, :]) & (low[None, :, :] <= self.fixed_high[:, None, :])
                ).all(axis=2).any(axis=1)
        if not near.any():
            return self.faces, self.face_organ
        wanted = np.zeros(len(self.groups), dtype=np.bool_)
        wanted[self.fixed_organs[near]] = True
        rows = np.flatnonzero(wanted[self.fixed_face_organ])
        return (np.concatenate([self.faces, self.fixed_faces[rows]]),
                np.concatenate([self.face_organ, self.fixed_face_organ[rows]]))

    def crossing(self, vertices, inexact):
        """(C,) organs of the pressed frame ``vertices`` (n, 3) that cross themselves: every pair of
        an organ's faces with one of them ``inexact`` (m,) tested exactly (the other pairs are images
        of pairs that did not cross under one homeomorphism: the module notes)."""
        from spica.ccd.intersections import self_intersecting_faces

        if not inexact.any():
            return np.zeros(0, dtype=np.int64)
        suspects = np.isin(self.face_organ, np.unique(self.face_organ[inexact]))
        rows = self_intersecting_faces(vertices, self.faces[suspects], self.face_organ[suspects], len(self.groups),
                                       moved=inexact[suspects], first_only=True)
        return np.unique(rows[:, 0])
