"""Collision resolution during growth (Xue et al. 2018, section 2.5): the colliding organ turns and moves as a
rigid body, as Xue et al. 2019 ("Wheat ear growth modeling based on a polygon") do with a colliding grain.

Growth proposes a target mesh for every frame. Between consecutive frames every vertex moves
linearly, and continuous collision detection (:mod:`spica.ccd`) finds the organ pairs that would
touch during the step. The arrangement at the first frame must be free of intersections: :func:`separate_start` turns
organs that overlap there apart with the same corrections (a static intersection test drives it)
and the pipeline refuses a start it cannot free. For each step:

1. apply every organ's accumulated rigid correction to its target;
2. detect; drop pairs of organs attached to each other (parent and child) and pairs with an
   organ that does not take part (see below) or is absent;
3. for each colliding pair, the *yielding* organ turns about its attachment point by
   ``step_angle`` degrees, around the axis that moves its centroid away from the other organ's
   centroid (``k = (c - p) x (c - c_other)``); after half of the rounds it also slides by the
   same arc length along that direction. The correction is stored on the organ: it persists in
   every later frame (the organ keeps leaning), and organs carried by it (its awn) move with it;
4. repeat up to ``max_iterations`` rounds; an organ still colliding then is *held*: its vertices
   stop at the time of impact of the step (just before it), and if that still touches, at the
   start of the step. Held organs are counted, and the turns of the step are taken back from
   them: corrections keep only what freed an organ. (Kept, the turns that failed would pile
   up frame after frame, ``max_iterations`` steps each, and swing a stuck awn through ever more
   neighbours, and the ear's growth would slow down frame after frame.)

Who takes part and who yields (``ORGAN_STIFFNESS``): the rachis, peduncle and leaf never yield;
glumes yield to the rachis; florets yield to the rachis and glumes, and between two florets the
one that flowers later (younger) yields -- the grain that fills later finds its room among the
older ones. Awns take part by default (``awns = true``) and yield to everything: on a compact ear
an awn leaving its floret's tip runs past the glumes of the spikelets above, and a turn of the
thin awn is what keeps it out of them; ``awns = false`` skips them (faster, and their crossings
do not change the ear's shape, but ``spica check`` then reports them). Attached organs (a floret and its awn) are never tested against each other.

Pressing pairs (``press_group`` of the rig, :mod:`spica.collisions.contact`): the florets and glumes of one
side of the ear (by default; or of one spikelet), and each of them with the rachis, are left out
here too. They do not turn apart: after
resolution the pipeline flattens them against each other where they meet, which keeps them apart
exactly at every frame.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numba
import numpy as np
from numpy.typing import NDArray

from spica.ccd import CollisionDetector, GroupCollisions
from spica.collisions.contact import presses
from spica.errors import SpicaError

__all__ = ["ORGAN_STIFFNESS", "ResolutionSettings", "CollisionStats", "OrganRig", "resolve_growth",
           "separate_start", "free_start", "intersecting_organs", "rotation_about"]

#: higher yields less; equal stiffness: the organ with the later clock yields
ORGAN_STIFFNESS = {"rachis": 10.0, "peduncle": 10.0, "leaf": 9.0, "glume": 5.0, "floret": 3.0, "awn": 1.0}


@dataclass(frozen=True)
class ResolutionSettings:
    """Collision handling options (the ``[collisions]`` config section)."""

    enabled: bool = True
    min_distance: float = 0.0
    max_iterations: int = 12
    step_angle: float = 1.5
    awns: bool = True
    press: bool = True
    press_gap: float = 0.02
    press_scope: str = "side"
    press_shape: str = "flatten"


@dataclass
class CollisionStats:
    """Counts over a run (``run.json``) and per frame (``traits.csv``)."""

    candidates: int = 0
    contacts: int = 0
    resolved: int = 0
    held: int = 0
    detections: int = 0
    separated: int = 0
    pressed: int = 0
    press_unresolved: int = 0
    resolved_per_frame: NDArray[np.int64] = field(default_factory=lambda: np.zeros(0, dtype=np.int64))

    def as_dict(self) -> dict:
        return {"candidates": int(self.candidates), "contacts": int(self.contacts),
                "resolved": int(self.resolved), "held": int(self.held), "detections": int(self.detections),
                "separated_at_start": int(self.separated), "pressed": int(self.pressed),
                "press_unresolved": int(self.press_unresolved)}


@dataclass(frozen=True, eq=False)
class OrganRig:
    """What resolution needs to know about the organs.

    Attributes
    ----------
    vertex_organ : (n,) int64
        Organ of every vertex.
    pivot : (k, 3) float64
        Attachment point of every organ (its base), the centre of its corrective rotation.
    parent : (k,) int64
        Organ each organ is attached to (-1 none); attached pairs never collide.
    carrier : (k,) int64
        Organ whose correction an organ also undergoes (an awn's floret), -1 for none.
    stiffness : (k,) float64
        Higher yields less (see ``ORGAN_STIFFNESS``).
    clock : (k,) float64
        Developmental order (anthesis time); between equals, the later yields.
    participates : (k,) bool
        Whether an organ is tested at all.
    press_group : (k,) int64, optional
        Organs of one group >= 0 (the florets and glumes of a spikelet) press on each other
        instead of turning apart (:mod:`spica.collisions.contact`): rigid resolution leaves their pairs out.
    """

    vertex_organ: NDArray[np.int64]
    pivot: NDArray[np.float64]
    parent: NDArray[np.int64]
    carrier: NDArray[np.int64]
    stiffness: NDArray[np.float64]
    clock: NDArray[np.float64]
    participates: NDArray[np.bool_]
    press_group: NDArray[np.int64] | None = None

    @property
    def n_organs(self) -> int:
        return len(self.pivot)


def rotation_about(axis: NDArray[np.float64], degrees: float) -> NDArray[np.float64]:
    """(3, 3) right-handed rotation about a unit axis (Rodrigues)."""
    angle = np.radians(degrees)
    x, y, z = axis
    cross = np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])
    return np.eye(3) + np.sin(angle) * cross + (1.0 - np.cos(angle)) * (cross @ cross)


@numba.njit(cache=True, nogil=True)
def _moved_rigidly(rotation, translation, vertex_organ, vertices):
    """(n, 3) R x + t with each vertex's organ's (k, 3, 3) R and (k, 3) t: no (n, 3, 3) gather per call."""
    out = np.empty_like(vertices)
    for v in range(vertices.shape[0]):
        o = vertex_organ[v]
        x, y, z = vertices[v, 0], vertices[v, 1], vertices[v, 2]
        for i in range(3):
            out[v, i] = (rotation[o, i, 0] * x + rotation[o, i, 1] * y + rotation[o, i, 2] * z) + translation[o, i]
    return out


class _Corrections:
    """Rigid corrections x' = R (x - p) + p + t per organ, composed with the carrier's."""

    def __init__(self, rig: OrganRig) -> None:
        self.rig = rig
        k = rig.n_organs
        self.rotation = np.repeat(np.eye(3)[None], k, axis=0)
        self.translation = np.zeros((k, 3))

    def effective(self) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
        """Per organ (R, t) such that x' = R x + t, including the carrier's correction."""
        pivot = self.rig.pivot
        own_r = self.rotation
        own_t = pivot + self.translation - np.einsum("kij,kj->ki", own_r, pivot)
        carrier = self.rig.carrier
        has = carrier >= 0
        r, t = own_r.copy(), own_t.copy()
        c = carrier[has]
        # carried organ: first its own correction, then its carrier's
        r[has] = np.einsum("kij,kjl->kil", own_r[c], own_r[has])
        t[has] = np.einsum("kij,kj->ki", own_r[c], own_t[has]) + own_t[c]
        return r, t

    def apply(self, vertices: NDArray[np.float64]) -> NDArray[np.float64]:
        r, t = self.effective()
        return _moved_rigidly(r, t, self.rig.vertex_organ, np.ascontiguousarray(vertices, dtype=np.float64))

    def restore(self, organs: NDArray[np.int64], rotation: NDArray[np.float64],
                translation: NDArray[np.float64]) -> None:
        """Set the own corrections of ``organs`` (q,) back to earlier ``rotation`` (k, 3, 3), ``translation`` (k, 3)."""
        self.rotation[organs] = rotation[organs]
        self.translation[organs] = translation[organs]

    def push(self, organ: int, away_from: NDArray[np.float64], centroid: NDArray[np.float64],
             degrees: float, slide: bool) -> None:
        pivot = self.rig.pivot[organ]
        lever = centroid - pivot
        direction = centroid - away_from
        axis = np.cross(lever, direction)
        norm = np.linalg.norm(axis)
        if norm < 1e-12 * max(np.linalg.norm(lever) * np.linalg.norm(direction), 1e-300):
            # centroid straight in line with the other organ: turn about any axis across the lever
            axis = np.cross(lever, np.eye(3)[int(np.argmin(np.abs(lever)))])
            norm = np.linalg.norm(axis)
        if norm > 0:
            rotation = rotation_about(axis / norm, degrees)
            # rotate about the pivot, after what is already there
            self.rotation[organ] = rotation @ self.rotation[organ]
            self.translation[organ] = rotation @ self.translation[organ]
        if slide:
            length = np.linalg.norm(direction)
            if length > 0:
                self.translation[organ] += direction / length * np.radians(degrees) * np.linalg.norm(lever)


#: slack (mm) of the broad phase's vertex reference boxes (:class:`spica.ccd.broad_phase.CoherentSweep`):
#: from frame to frame most organs move less (a floret about 0.005 mm, a glume 0.05), so their pairs
#: are reused for several frames (the value is not critical: 0.05 to 0.3 mm serve about equally)
SWEEP_SLACK = 0.1


class _Detector:
    """CCD over the participating organs only (their vertices compacted), reporting organ pairs."""

    def __init__(self, faces: NDArray[np.int64], rig: OrganRig, min_distance: float) -> None:
        self.tested = rig.participates[rig.vertex_organ]
        self.every_vertex = bool(self.tested.all())  # as a rule: then no copy of every frame's vertices
        index = np.full(len(self.tested), -1)
        index[self.tested] = np.arange(int(self.tested.sum()))
        chosen = faces[self.tested[faces[:, 0]]]
        # attached organs (a floret on its internode, an awn on its floret) are never tested, nor
        # organs carried by another or pressing on each other (see _relevant)
        self.detector = CollisionDetector(index[chosen], int(self.tested.sum()), groups=rig.vertex_organ[self.tested],
                                          min_distance=min_distance, group_parent=rig.parent,
                                          group_skip=_never_relevant(rig), slack=SWEEP_SLACK)

    def group_collisions(self, vertices_t0: NDArray[np.float64], vertices_t1: NDArray[np.float64], among=None):
        if not self.every_vertex:
            vertices_t0, vertices_t1 = vertices_t0[self.tested], vertices_t1[self.tested]
        return self.detector.group_collisions(np.ascontiguousarray(vertices_t0), np.ascontiguousarray(vertices_t1),
                                              among=among)

    def again(self, last, vertices_t0, vertices_t1, changed: NDArray[np.bool_]):
        """:meth:`group_collisions` after only the organs in ``changed`` ((k,) bool) moved since the
        call that answered ``last``: pairs of two unchanged organs keep their answer, the others
        are detected again. The same pairs, in the same order, with the same toi as a full call."""
        fresh = self.group_collisions(vertices_t0, vertices_t1, among=changed)
        kept = _untouched(last.pairs, changed)
        pairs = np.concatenate([last.pairs[kept], fresh.pairs])
        toi = np.concatenate([last.toi[kept], fresh.toi])
        order = np.lexsort((pairs[:, 1], pairs[:, 0]))
        return GroupCollisions(np.ascontiguousarray(pairs[order]), np.ascontiguousarray(toi[order]))


def _moved_organs(before: NDArray[np.float64], after: NDArray[np.float64], rig: OrganRig) -> NDArray[np.bool_]:
    """(k,) bool: the organs with a vertex that differs between ``before`` and ``after`` (n, 3)."""
    return np.bincount(rig.vertex_organ[np.any(after != before, axis=1)], minlength=rig.n_organs).astype(bool)


def _untouched(pairs: NDArray[np.int64], moved: NDArray[np.bool_]) -> NDArray[np.bool_]:
    """(P,) bool: the organ pairs (P, 2) of which neither organ moved (their earlier answer stands)."""
    return ~(moved[pairs[:, 0]] | moved[pairs[:, 1]])


def _centroids(vertices: NDArray[np.float64], vertex_organ: NDArray[np.int64], k: int) -> NDArray[np.float64]:
    sums = np.zeros((k, 3))
    np.add.at(sums, vertex_organ, vertices)
    counts = np.bincount(vertex_organ, minlength=k).astype(np.float64)
    return sums / np.maximum(counts, 1)[:, None]


def _attached(rig: OrganRig, a: NDArray[np.int64], b: NDArray[np.int64]) -> NDArray[np.bool_]:
    """Whether organs a and b (index arrays) never collide: attached, one carrying the other, or pressing."""
    attached = (rig.parent[a] == b) | (rig.parent[b] == a) | (rig.carrier[a] == b) | (rig.carrier[b] == a)
    if rig.press_group is not None:
        attached |= presses(rig.press_group, a, b)
    return attached


def _never_relevant(rig: OrganRig) -> NDArray[np.bool_]:
    """(k, k) bool: the pairs :func:`_attached` holds for, which :func:`_relevant` always drops (the broad phase skips them)."""
    k = len(rig.parent)
    a, b = np.meshgrid(np.arange(k), np.arange(k), indexing="ij")
    return _attached(rig, a.ravel(), b.ravel()).reshape(k, k)


def _relevant(pairs: NDArray[np.int64], rig: OrganRig, present: NDArray[np.bool_]) -> NDArray[np.bool_]:
    a, b = pairs[:, 0], pairs[:, 1]
    return ~_attached(rig, a, b) & rig.participates[a] & rig.participates[b] & present[a] & present[b]


def _yielding(a: int, b: int, rig: OrganRig) -> tuple[int, int]:
    """(yielding, other) of a colliding pair."""
    sa, sb = rig.stiffness[a], rig.stiffness[b]
    if sa != sb:
        return (a, b) if sa < sb else (b, a)
    if rig.clock[a] != rig.clock[b]:
        return (a, b) if rig.clock[a] > rig.clock[b] else (b, a)
    return (a, b) if a > b else (b, a)


def separate_start(vertices: NDArray[np.float64], rig: OrganRig, present: NDArray[np.bool_],
                   settings: ResolutionSettings, intersecting, *, max_rounds: int = 60) -> tuple[_Corrections, int, int]:
    """Free the first frame of intersections with the same rigid corrections as during growth.

    Parameters
    ----------
    vertices : (n, 3) float64
        The first frame's targets.
    intersecting : callable (vertices (n, 3), among (k,) bool or None) -> (P, 2) int
        Organ pairs ``(a, b)``, ``a < b``, sorted and unique, that intersect (a static test),
        attached pairs already left out. With ``among``, only the pairs with an organ in
        ``among`` are asked for: after the first round only the organs that the last round
        moved (and what they carry) are tested again, and the other pairs keep their answer
        (a pair's answer depends on its two organs alone, so this is the full answer).

    Returns
    -------
    corrections, rounds, moved : the corrections to apply to every frame, the rounds used, and
    how many organs were moved. ``intersecting(corrections.apply(vertices), None)`` is empty
    unless ``rounds == max_rounds``.
    """
    corrections = _Corrections(rig)
    moved: set[int] = set()
    found = before = None
    for round_ in range(max_rounds):
        current = corrections.apply(vertices)
        if found is None:
            found = np.asarray(intersecting(current, None), dtype=np.int64).reshape(-1, 2)
        else:
            changed = _moved_organs(before, current, rig)
            fresh = np.asarray(intersecting(current, changed), dtype=np.int64).reshape(-1, 2)
            kept = found[_untouched(found, changed)]
            found = np.unique(np.concatenate([kept, fresh]), axis=0).reshape(-1, 2)
        pairs = found[_relevant(found, rig, present)] if len(found) else found
        if len(pairs) == 0:
            return corrections, round_, len(moved)
        centroids = _centroids(current, rig.vertex_organ, rig.n_organs)
        turned: set[int] = set()
        for a, b in pairs:
            yielding, other = _yielding(int(a), int(b), rig)
            if yielding not in turned:
                turned.add(yielding)
                corrections.push(yielding, centroids[other], centroids[yielding], settings.step_angle,
                                 slide=round_ >= max_rounds // 2)
        moved |= turned
        before = current
    return corrections, max_rounds, len(moved)


def resolve_growth(targets: NDArray[np.float64], faces: NDArray[np.int64], rig: OrganRig,
                   present: NDArray[np.bool_], settings: ResolutionSettings, *, progress=None,
                   corrections: _Corrections | None = None,
                   on_frame=None) -> tuple[NDArray[np.float32], CollisionStats]:
    """Grow through the target frames without letting organs pass through each other.

    Parameters
    ----------
    targets : (T, n, 3) float64
        Uncorrected growth positions of every vertex at every frame.
    faces : (m, 3) int64
        Triangles over all organs.
    rig : OrganRig
    present : (T, k) bool
        Organs that exist at each frame.
    settings : ResolutionSettings
    progress : callable (fraction,) -> None, optional
    corrections : optional
        Corrections already found (by :func:`separate_start`); they apply to every frame.
    on_frame : callable (frame, (n, 3) float32) -> None, optional
        Called with each frame's corrected vertices as soon as they are final, in frame order:
        the row of the returned array, which this function neither reads nor writes again, so the
        callee may replace it in place (with the frame pressed and nodded, say), at once or later.

    Returns
    -------
    vertices : (T, n, 3) float32
        Corrected frames (the rows as ``on_frame`` left them).
    stats : CollisionStats
    """
    n_frames = len(targets)
    stats = CollisionStats(resolved_per_frame=np.zeros(n_frames, dtype=np.int64))
    corrections = corrections or _Corrections(rig)
    out = np.zeros(targets.shape, dtype=np.float32)
    done = on_frame or (lambda frame, vertices: None)
    if not settings.enabled:
        out[:] = targets
        for frame in range(n_frames):
            done(frame, out[frame])
        return out, stats
    out[0] = corrections.apply(np.asarray(targets[0], dtype=np.float64))
    previous = out[0].astype(np.float64)  # before on_frame may change the row
    done(0, out[0])
    if n_frames < 2:
        return out, stats
    organ = rig.vertex_organ
    detector = _Detector(faces, rig, settings.min_distance)
    k = rig.n_organs
    for frame in range(1, n_frames):
        alive = present[frame] & present[frame - 1]
        current = corrections.apply(np.asarray(targets[frame], dtype=np.float64))
        pushed: set[int] = set()
        frame_start = corrections.rotation.copy(), corrections.translation.copy()
        colliding = np.zeros((0, 2), dtype=np.int64)
        toi = np.zeros(0)
        groups = changed = None
        for round_ in range(settings.max_iterations + 1):
            if changed is None:
                groups = detector.group_collisions(previous, current)
            else:  # only the organs the last round moved (and what they carry) need detecting again
                groups = detector.again(groups, previous, current, changed)
            stats.detections += 1
            keep = _relevant(groups.pairs, rig, alive)
            colliding, toi = groups.pairs[keep], groups.toi[keep]
            if round_ == 0:
                stats.candidates += int(len(groups.pairs))
                stats.contacts += int(len(colliding))
            if len(colliding) == 0 or round_ == settings.max_iterations:
                break
            centroids = _centroids(current, organ, k)
            moved: set[int] = set()
            for a, b in colliding:
                yielding, other = _yielding(int(a), int(b), rig)
                if yielding in moved:
                    continue
                moved.add(yielding)
                corrections.push(yielding, centroids[other], centroids[yielding], settings.step_angle,
                                 slide=round_ >= settings.max_iterations // 2)
            pushed |= moved
            before, current = current, corrections.apply(np.asarray(targets[frame], dtype=np.float64))
            changed = _moved_organs(before, current, rig)
        if len(colliding):
            current, held = _hold(previous, current, colliding, toi, rig, detector, alive, stats)
            corrections.restore(held, *frame_start)
        stats.resolved += len(pushed)
        stats.resolved_per_frame[frame] = len(pushed)
        out[frame] = current
        done(frame, out[frame])
        previous = current
        if progress is not None:
            progress(frame / (n_frames - 1))
    return out, stats


def _hold(previous, current, colliding, toi, rig: OrganRig, detector, alive, stats: CollisionStats):
    """Stop the yielding organs of unresolved pairs at the time of impact, else at the step start.

    At the start of the step everything is collision-free, so growing the held set (both organs of
    every pair still in contact) until the check passes always ends.

    Returns
    -------
    vertices : (n, 3) float64
        The step's end with the held organs stopped.
    held : (h,) int64
        The held organs, sorted.
    """
    organ = rig.vertex_organ
    held = {_yielding(int(a), int(b), rig)[0]: float(t) for (a, b), t in zip(colliding, toi)}

    def stopped(times: dict) -> np.ndarray:
        moved = current.copy()
        for index, time in times.items():
            mask = organ == index
            moved[mask] = previous[mask] + time * (current[mask] - previous[mask])
        return moved

    def remaining(moved):
        groups = detector.group_collisions(previous, moved)
        return groups.pairs[_relevant(groups.pairs, rig, alive)]

    moved = stopped({index: max(0.0, 0.999 * time) for index, time in held.items()})
    left = remaining(moved)
    while len(left):
        for a, b in left:
            held[int(a)] = held[int(b)] = 0.0
        moved = stopped({index: 0.0 for index in held})
        left = remaining(moved)
    stats.held += len(held)
    return moved, np.array(sorted(held), dtype=np.int64)


def intersecting_organs(vertices: NDArray[np.float64], faces: NDArray[np.int64], rig: OrganRig,
                        present: NDArray[np.bool_], among: NDArray[np.bool_] | None = None) -> NDArray[np.int64]:
    """(P, 2) organ pairs ``(a, b)``, ``a < b``, sorted, not attached, whose meshes intersect (static
    test, independent of the CCD: :func:`spica.ccd.intersecting_groups`, which stops at a pair's
    first intersecting faces).

    Parameters
    ----------
    vertices : (n, 3) float64
    faces : (m, 3) int
    rig : OrganRig
    present : (k,) bool
        Organs that exist in this frame; absent ones and those that take no part are left out.
    among : (k,) bool, optional
        Only pairs with an organ in ``among`` are examined.
    """
    from spica.ccd import intersecting_groups

    face_organ = rig.vertex_organ[faces[:, 0]]
    tested = rig.participates[face_organ] & present[face_organ]
    organs = np.arange(rig.n_organs)
    # an organ and what it carries (a floret's awn) are never paired
    allowed = (rig.carrier[:, None] != organs[None, :]) & (rig.carrier[None, :] != organs[:, None])
    if among is not None:
        allowed &= among[:, None] | among[None, :]
    return intersecting_groups(vertices, faces[tested], face_organ[tested], rig.parent, allowed=allowed)


def free_start(vertices: NDArray[np.float64], faces: NDArray[np.int64], rig: OrganRig, present: NDArray[np.bool_],
               settings: ResolutionSettings, names) -> tuple[_Corrections, int]:
    """Separate the organs of one frame statically (:func:`separate_start`) and refuse what stays stuck.

    Parameters
    ----------
    vertices : (n, 3) float64
    names : (k,) str
        Organ names, for the error message.

    Returns
    -------
    corrections, moved : the rigid corrections and the number of organs they move.

    Raises
    ------
    SpicaError
        Organs still intersect after separation (resolution needs a free start).
    """
    corrections, _, moved = separate_start(vertices, rig, present, settings,
                                           lambda current, among: intersecting_organs(current, faces, rig, present,
                                                                                      among))
    pairs = intersecting_organs(corrections.apply(vertices), faces, rig, present)
    pairs = pairs[_relevant(pairs, rig, present)] if len(pairs) else pairs
    if len(pairs):
        first = ", ".join(f"{names[a]} and {names[b]}" for a, b in pairs[:3])
        raise SpicaError(f"the ear intersects itself at heading ({len(pairs)} organ pairs: {first}"
                         f"{', ...' if len(pairs) > 3 else ''}); collision resolution needs a free start: "
                         f"give the organs more room in the L-system")
    return corrections, moved
