"""Nothing passes through anything: every culm turned, rigidly about its base, until it meets no other culm.

What is resolved: intersections between organs of *different* culms (an ear, its peduncle and flag
leaf, the internodes, sheaths and blades below it), at every plot frame. Intersections inside one
culm are the ear model's business (``spica grow`` resolves them) and are not looked at here.

How, in two passes.

1. The culms without their canopy blades (ear, peduncle, internodes, sheaths; a main stem with its
   flag leaf, a tiller without), the main stems first in the placing order (each half of the plot row
   by row, along each row: they stand nearly upright where their plant is), then the tillers (which lean far at their
   base and can turn about it). A culm is tried in its first pose (the stand's; a main stem turned
   so that its leaves lie across the row), then turned rigidly about its base by the candidates of
   :func:`turn_candidates` (about the vertical through its base, in steps of :data:`SPIN_STEP`, and
   in lean by :data:`LEAN_STEPS`), the smallest turns first; the first pose in which it meets none
   of the culms placed before it at any plot frame is kept (a candidate that repeats an earlier one's pose, as
   leans clamped at upright do, fails as that one did and is not tested again). Where none frees it, a wider set is
   tried (:func:`_wider_candidates`); a main stem that none frees with its flag leaf is placed
   without it (the leaf left to the second pass); a tiller that no turn frees is crowded out (it
   dies, as more than half the shoots of a dense crop do: 833 shoots/m2 for 375 ears in a UK
   plan), and counted; so is a main stem that no turn frees (among close, leaning neighbours: none
   of the default square metre's 250, 25 of the 1,000 of 4 m2 of the default stand), counted on its
   own, and its tillers are placed as any are.
2. The leaves of every culm, in the placing order: its flag leaf (the ear run's ``leaf`` organ)
   unless it was placed with its culm, then its canopy blades F-1, F-2, F-3, each turned about
   the vertical through its ligule (:func:`blade_candidates`) until it meets no organ of any
   other culm at any frame. A canopy blade that no turn frees keeps its own azimuth until the
   frame at which it first meets another culm (as the leaves droop, dying from the bottom up,
   they reach their neighbours) and is shed there: it is gone from that frame on (the lower
   leaves are the first to die and fall). One that meets another culm at the first frame is
   dropped, as is a flag leaf that no turn frees; both are counted (a dropped flag leaf is a
   shortcoming of a too dense plot, reported as such).

The test is exact (:func:`spica.ccd.intersecting_groups`: closed triangles sharing a point, float
filter with a rational fallback), organ against organ, and asked only where it can find something:

- every organ of a placed culm keeps its box at every plot frame (float32, rounded outward) and over
  all frames; a trial's organs are paired with the placed organs whose boxes over all frames meet
  theirs (binned in a grid, :func:`_grid_pairs`), and a pair is tested only at the frames where its two boxes meet;
- a pair found apart at a frame is apart at every frame where the plane that proved it apart there (or the
  plane across the line between their centres) still parts their vertices there: a culm's pose is the same
  at every frame and only its organs' growth and senescence move their vertices, so every organ's vertices
  at every frame are a known blend of stored vertex sets in a fixed pose (:meth:`_PlacedIndex._slot_motion`),
  and their projections on the plane's normal are cheap at all frames at once (:func:`_plane_parts`). A pair
  that no plane parts (a curved blade over a stem) is taken run of faces by run of faces (:func:`_chunk_parts`):
  each pair of runs apart at a frame by a plane (its boxes' own, else GJK's) or by a box gap larger than how
  far their vertices can have moved (:func:`_organ_travel`); else the least gap between the boxes of their
  faces, with that travel;
- the pairs that met in a culm's latest trials are tested first in its next one (its witnesses), then, at the
  frame of its latest hit, the pairs whose boxes meet deepest there (:data:`PROBES`), and at each frame its
  deepest pairs before the others (at the first frame of the whole test, all its pairs in runs deepest first,
  each :data:`DEEPER` times the last, and the proofs carried to other frames only once the frame has no hit):
  a turn that fails (nearly every trial in a dense stand) most often fails a small test. These choose only
  what is tested first, never the answer.

The vertices tested are those the outputs write, bit for bit: :meth:`spica.run.PlotRun.ear_points`
and :meth:`~spica.run.PlotRun.culm_organ_points` compute each vertex from its own coordinates alone
(:func:`spica.run.transform_points`), so an organ's slice is the whole culm's.

Every placed culm is clear of every culm placed before it, so the whole plot is clear: each pair
is tested when the later of the two is placed, in the pose both keep.

The order (:func:`placing_order`) cuts the stand's order in halves and alternates them, culm by culm (each half
in the stand's order), and a forked partner process places the second half
(:func:`spica.beside.decide_in_order`): each process places its culms ahead of their turn on what it knows
(:data:`LOOKAHEAD` at most), and when a culm's turn comes, every culm before it placed, its pose is kept if it
meets none of the other half's culms placed since (a trial that failed met a culm that stays placed, so it
fails still), else its search goes on from there, and this process's later culms are revised (:class:`_Placer`).
The placement is the one a single process finds placing in that order (``paired=False``, or
``SPICA_BESIDE=0``); only the count of exact tests (``tests``, both processes') depends on how far each ran
ahead.
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np

from spica.beside import decide_in_order
from spica.ccd import gjk_separated, intersecting_groups
from spica.plots.culms import rotation_y, rotation_z
from spica.run import PlotRun, transform_points

__all__ = ["turn_candidates", "culm_transform", "place_culms", "Placement", "SPIN_STEP", "LEAN_STEPS",
           "warm_placement_kernels"]

#: turns about the vertical through the base tried, in steps of (degrees), up to half a turn each way
SPIN_STEP = 20.0
#: extra leans tried (degrees): a culm leans a little further, or stands a little straighter
LEAN_STEPS = (0.0, 4.0, -4.0, 8.0, -8.0, 12.0, 16.0, 20.0)
_ANVIL = -2


def turn_candidates() -> np.ndarray:
    """(N, 2) turns (about the vertical, in lean), degrees, the smallest first: cost
    ``|spin| / SPIN_STEP + |lean| / 4``, ties broken by the order of generation."""
    spins = [0.0]
    for k in range(1, int(round(180.0 / SPIN_STEP)) + 1):
        spins += [k * SPIN_STEP, -k * SPIN_STEP] if k * SPIN_STEP < 180.0 else [180.0]
    rows = [(spin, lean) for lean in LEAN_STEPS for spin in spins]
    cost = [abs(s) / SPIN_STEP + abs(lean) / 4.0 for s, lean in rows]
    order = np.argsort(cost, kind="stable")
    return np.array(rows, dtype=np.float64)[order]


def culm_transform(position_mm: np.ndarray, azimuth: float, lean: float) -> np.ndarray:
    """(4, 4) culm frame to plot frame: turned ``azimuth`` about +z (its lean toward +x goes there),
    leaned ``lean`` degrees (toward +x before the azimuth), its base at ``position_mm`` on the ground."""
    out = np.eye(4)
    out[:3, :3] = rotation_z(azimuth) @ rotation_y(lean)
    out[:2, 3] = position_mm
    return out


@dataclass(frozen=True)
class Placement:
    """What :func:`place_culms` found: each culm's turn, its blades' turns, its kept organs and counts."""

    turn: np.ndarray          # (C, 2) degrees
    transform: np.ndarray     # (C, 4, 4)
    organ_turn: np.ndarray    # (C, K) degrees
    organ_kept: np.ndarray    # (C, K) bool
    leaf_turn: np.ndarray     # (C,) degrees
    leaf_kept: np.ndarray     # (C,) bool
    culm_kept: np.ndarray     # (C,) bool
    tests: int                # exact tests made (a trial against the organs near it, at one frame), in both processes
    turned: int               # culms turned away from their first pose
    blades_turned: int        # blades and flag leaves
    blades_dropped: int
    flag_leaves_dropped: int
    tillers_crowded_out: int
    organ_shed: np.ndarray    # (C, K) the plot frame each organ is gone from (F: never)
    blades_shed: int          # blades kept until the frame they would meet another culm
    main_stems_crowded_out: int


def _wider_candidates() -> np.ndarray:
    """(N, 2) the turns tried when none of :func:`turn_candidates` frees a culm: spins in half steps, leans to
    32 degrees either way, the smallest first."""
    spins = np.arange(-180.0, 180.0, 0.5 * SPIN_STEP)
    leans = np.arange(-32.0, 33.0, 4.0)
    rows = np.array([(s, lean) for lean in leans for s in spins])
    cost = np.abs(rows[:, 0]) / SPIN_STEP + np.abs(rows[:, 1]) / 4.0
    return rows[np.argsort(cost, kind="stable")]


def _wrap(degrees: float) -> float:
    return float((degrees + 180.0) % 360.0 - 180.0)


def blade_candidates() -> np.ndarray:
    """(N,) turns of a blade about the vertical through its collar, degrees, the smallest first."""
    turns = [0.0]
    for k in range(1, int(round(180.0 / SPIN_STEP)) + 1):
        turns += [k * SPIN_STEP, -k * SPIN_STEP] if k * SPIN_STEP < 180.0 else [180.0]
    return np.array(turns)


def place_culms(run: PlotRun, azimuth: np.ndarray, lean: np.ndarray, first_spin: np.ndarray,
                main_stem: np.ndarray, progress=None, *, paired: bool = True) -> Placement:
    """Turn every culm of ``run``, then every blade, until nothing meets another culm (module notes).

    Parameters
    ----------
    run : PlotRun
        The plot with every culm in the stand's pose; ``culm_transform`` holds only the translation
        of each culm (its base).
    azimuth, lean : (C,) float64
        The stand's turn of each culm, degrees (:func:`culm_transform`).
    first_spin : (C,) float64
        The spin about the vertical tried first (the smallest turns are tried about it).
    main_stem : (C,) bool
        Which culms are main stems: they are placed first. The culms are in the stand's order (row by row, along
        each row).
    progress : callable (fraction) -> None, optional
    paired : bool
        Whether a forked partner process places the second half (where forking is safe, there are two CPUs and
        the halves stand apart, :func:`halves_apart`): the same placement either way.

    """
    items, second_half = placing_order(np.asarray(main_stem, dtype=bool))
    placer = _Placer(run, azimuth, lean, first_spin, main_stem, items)
    paired = paired and halves_apart(run, second_half)
    decisions, partner_tests = decide_in_order(
        second_half[items[:, 0]].tolist(), placer.decide, placer.stands, placer.redecide, placer.undo, placer.take,
        revise=placer.revise, report=lambda: placer.index.tests, paired=paired, lookahead=LOOKAHEAD,
        progress=None if progress is None else lambda done: progress(done / len(items)))
    return placer.placement(decisions, placer.index.tests + (partner_tests or 0))


def placing_order(main_stem: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The order culms are placed in, and the half of the plot each is in.

    The stand's order (row by row, along each row) is cut in two halves of as many culms, and the two alternate,
    culm by culm, each in the stand's order: culms next to each other in the placing order stand about half the
    plot apart, and the culms either side of the cut are placed at opposite ends of it (each half is placed by
    one process, :func:`place_culms`). Pass 0, the main stems, then the tillers; pass 1, every culm's leaves.

    Parameters
    ----------
    main_stem : (C,) bool
        Which culms are main stems, in the stand's order.

    Returns
    -------
    items : (2C, 2) int64
        (culm, pass) in order: pass 0 places a culm's stem, pass 1 its leaves.
    second_half : (C,) bool
        The culms of the second half of the stand's order.
    """
    n = len(main_stem)
    second_half = np.arange(n) >= (n + 1) // 2

    def alternate(culms: np.ndarray) -> np.ndarray:
        first, second = culms[~second_half[culms]], culms[second_half[culms]]
        both = min(len(first), len(second))
        paired = np.stack([first[:both], second[:both]], axis=1).reshape(-1)
        return np.concatenate([paired, first[both:], second[both:]])

    culms = np.arange(n)
    stems = np.concatenate([alternate(culms[main_stem]), alternate(culms[~main_stem])])
    leaves = alternate(culms)
    items = np.concatenate([np.stack([stems, np.zeros_like(stems)], 1), np.stack([leaves, np.ones_like(leaves)], 1)])
    return items.astype(np.int64), second_half


def halves_apart(run: PlotRun, second_half: np.ndarray) -> bool:
    """Whether the culms placed side by side in the order (:func:`placing_order`'s ``second_half`` (C,)) stand far
    enough apart for two processes to place them each ahead of its turn: a median distance between the bases of
    the i-th culm of each half of at least :data:`APART` times the reach of a blade (the farthest a culm's organs
    stand from its axis, unturned). Closer (a small plot), so many of the culms found ahead meet the other half's
    found meanwhile and must be found again that one process is faster."""
    first, second = np.flatnonzero(~second_half), np.flatnonzero(second_half)
    n = min(len(first), len(second))
    if n == 0:
        return False
    reach = max(float(np.hypot(mesh.pose_vertices[..., 0], mesh.pose_vertices[..., 1]).max())
                for mesh in run.culm_meshes)
    bases = run.culm_transform[:, :2, 3]
    return float(np.median(np.hypot(*(bases[first[:n]] - bases[second[:n]]).T))) >= APART * reach


#: how many blade reaches apart (median) the culms placed side by side must stand for two processes to place them
#: (:func:`halves_apart`; a quarter square metre stands 1.8 reaches apart, the default square metre 3.9: the
#: measurements are in docs/plots.md)
APART = 3.0

#: how many of its culms or leaves a process places ahead of their turn (:func:`spica.beside.decide_in_order`)
LOOKAHEAD = 32

class _Placer:
    """The culms' and leaves' searches of :func:`place_culms`, as items decided in order (:func:`decide_in_order`).

    An item's decision is the index of the first trial pose that meets nothing (pass 0: the culm's turns with its
    flag leaf, then without; -1 when none frees a main stem, the number of trials when none frees a tiller), or
    for pass 1 one (index, frame) per leaf search (the flag leaf unless placed with its culm, then each canopy
    blade): the first leaf turn that meets nothing, else the number of turns and, for a blade, the first frame at
    which it meets another culm unturned (shed there; dropped at 0). A decision is a few numbers, the same in both
    processes, which turn it into the same poses.

    A search is monotone: a trial that meets a culm placed before meets it whatever else is placed. So a decision
    made ahead, before some culms earlier in the order were placed, stands if its pose meets none of them
    (:meth:`stands`): the trials before it met some of the others already. Each failed trial keeps the culm it
    met (its blame): when a decision made here is made again, a later one made ahead is kept (:meth:`revise`)
    unless one of its failed trials met a culm whose pose changed, or its pose meets the changed culms now.
    """

    def __init__(self, run, azimuth, lean, first_spin, main_stem, items):
        self.run, self.azimuth, self.lean, self.first_spin, self.main_stem = run, azimuth, lean, first_spin, main_stem
        self.items = items  # (I, 2) (culm, pass) in order (placing_order)
        self.bases = run.culm_transform[:, :3, 3].copy()
        self.turns = np.concatenate([turn_candidates(), _wider_candidates()])
        self.leaf_turns = blade_candidates()
        self.index = _PlacedIndex(run)
        n_rows = int(self.index.slot_start[-1])
        self.row_stamp = np.full(n_rows, -1, dtype=np.int64)  # when each slot was placed (decide_in_order's stamp)
        self.row_taken = np.zeros(n_rows, dtype=bool)  # placed by the other process
        self.leaf_placed = np.zeros(run.n_culms, dtype=bool)
        self._made: dict = {}  # item: (its stamp, the culm's state before it) for the items decided here, not undone
        self._blame: dict = {}  # item: the culm each failed trial met (per leaf search, and at each shed frame)
        self._visible = None  # (n_rows,) bool: the slots a search tests against, None: all
        self._changed: set = set()  # culms made again in this round of revisions
        self._undone: set = set()  # items undone in it, to be decided afresh
        self._repeats: dict = {}  # culm: its stem trials' first trials of their poses (_stem_repeats)

    # the trials
    def _with_leaf(self, culm: int) -> tuple[bool, ...]:
        return (True, False) if self.main_stem[culm] and self.index.leaf_slot(culm) is not None else (False,)

    def _n_stem_trials(self, culm: int) -> int:
        return len(self.turns) * len(self._with_leaf(culm))

    def _stem_pose(self, culm: int, k: int) -> tuple[bool, float, float]:
        """Stem trial ``k`` of the culm: with its flag leaf or not, and its azimuth and lean (:func:`culm_transform`)."""
        spin, extra = self.turns[k % len(self.turns)]
        return (self._with_leaf(culm)[k // len(self.turns)], float(self.azimuth[culm] + self.first_spin[culm] + spin),
                max(float(self.lean[culm] + extra), 0.0))

    def _stem_trial(self, culm: int, k: int) -> _Piece:
        with_leaf, azimuth, lean = self._stem_pose(culm, k)
        transform = culm_transform(self.bases[culm, :2], azimuth, lean)
        return self.index.piece(culm, self.index.stem_slots(culm, with_leaf=with_leaf), transform)

    def _stem_repeats(self, culm: int) -> np.ndarray:
        """(n,) int64 for each stem trial the first trial of the same pose (itself where it is the first): the
        candidates repeat poses, as leans clamped at upright coincide and the wider candidates hold the first
        ones. A repeat is the same piece, so it fails as its first did and is not tested again."""
        if culm not in self._repeats:
            first: dict = {}
            self._repeats[culm] = np.array([first.setdefault(self._stem_pose(culm, k), k)
                                            for k in range(self._n_stem_trials(culm))], dtype=np.int64)
        return self._repeats[culm]

    def _leaf_searches(self, culm: int) -> list[int]:
        """The slots searched in pass 1: the flag leaf unless placed with its culm, then the canopy blades."""
        if not self.index.culm_kept[culm]:
            return []
        leaf = self.index.leaf_slot(culm)
        return ([leaf] if leaf is not None and not self.leaf_placed[culm] else []) + self.index.blade_slots(culm)

    def _leaf_trial(self, culm: int, slot: int, k: int) -> _Piece:
        turn = float(self.leaf_turns[k]) if k < len(self.leaf_turns) else 0.0
        if slot == self.index.leaf_slot(culm):
            return self.index.piece(culm, np.array([slot]), self.index.transform[culm], leaf_turn=turn)
        return self.index.piece(culm, np.array([slot]), self.index.transform[culm], blade_turn=turn)

    def _first_free(self, trial, n: int, start: int, blame: list, repeats: np.ndarray | None = None) -> int:
        """The first of trials ``start .. n - 1`` that meets nothing visible (n: none); ``blame`` gets the culm that
        each failed one met (``blame[t]`` for trial t). ``repeats`` (n,): the first trial of each one's pose; a
        later one fails as that one did (it came first and failed, in this search or before ``start``), with its
        blame, untested."""
        del blame[start:]
        blame += [-1] * (start - len(blame))
        for k in range(start, n):
            if repeats is not None and repeats[k] < k:
                blame.append(blame[repeats[k]])
                continue
            frame, met = self.index.meets(trial(k), which=True, only=self._visible)
            if frame < 0:
                return k
            blame.append(met[0][1])
        return n

    def _shed_frame(self, culm: int, slot: int, only=None) -> tuple[int, int]:
        """(frame, culm): the first frame at which the blade, unturned, meets another culm, and that culm;
        (-1, -1) if it meets none."""
        frame, met = self.index.meets(self._leaf_trial(culm, slot, len(self.leaf_turns)), which=True, earliest=True,
                                      only=only)
        return frame, (met[0][1] if met else -1)

    # decide_in_order's callbacks
    def decide(self, item: int, stamp: int, starts=None):
        """Decide the item on the visible slots and apply it; ``starts``: where to take up its searches (an index
        for pass 0, (index, shed frame or -1) per leaf search), the failed trials before kept with their blame."""
        culm, leaves = map(int, self.items[item])
        old = self._blame.get(item) if starts is not None else None
        if not leaves:
            n = self._n_stem_trials(culm)
            blame = list(old) if old is not None else []
            k = self._first_free(lambda k: self._stem_trial(culm, k), n, 0 if starts is None else starts, blame,
                                 self._stem_repeats(culm))
            decision = k
        else:
            searches = self._leaf_searches(culm)
            blame = [list(b) for b in old[0]] if old is not None else [[] for _ in searches]
            met_at_shed = list(old[1]) if old is not None else [-1] * len(searches)
            decision = []
            for s, slot in enumerate(searches):
                start, frame = (0, -1) if starts is None else starts[s]
                k = self._first_free(lambda k: self._leaf_trial(culm, slot, k), len(self.leaf_turns), start, blame[s])
                if k < len(self.leaf_turns) or slot == self.index.leaf_slot(culm):
                    frame, met_at_shed[s] = -1, -1
                elif frame < 0:
                    frame, met_at_shed[s] = self._shed_frame(culm, slot, only=self._visible)
                decision.append((k, frame))
            decision, blame = tuple(decision), (blame, met_at_shed)
        self._blame[item] = blame
        self._apply(item, decision, stamp, taken=False)
        return decision

    def stands(self, item: int, decision, stamp: int) -> bool:
        late = self.row_taken & (self.row_stamp >= stamp)
        if not late.any():
            return True
        culm, leaves = map(int, self.items[item])
        if not leaves:
            return decision == self._n_stem_trials(culm) or not self.index.meets(self._stem_trial(culm, decision),
                                                                                 only=late)
        for slot, (k, frame) in zip(self._leaf_searches(culm), decision):
            if k < len(self.leaf_turns) and self.index.meets(self._leaf_trial(culm, slot, k), only=late):
                return False
            if frame > 0 and 0 <= self._shed_frame(culm, slot, only=late)[0] < frame:
                return False
        return True

    def redecide(self, item: int, decision, at: int, stamp: int, later=()):
        """The decision again, from where the one made at ``at`` stopped holding (the trials before it met culms
        placed then, and meet them still), on the slots placed before it (``later``: the items decided here after
        it, which stay placed but out of sight, and are revised next)."""
        culm, leaves = map(int, self.items[item])
        self._changed, self._undone = {culm}, set()
        self._hide(later)
        late = self.row_taken & (self.row_stamp >= at)
        self._undo_with_later(item, later)
        if not leaves:
            starts = decision + 1
        else:
            starts = []
            met_at_shed = self._blame[item][1]
            for s, (slot, (k, frame)) in enumerate(zip(self._leaf_searches(culm), decision)):
                if k < len(self.leaf_turns):
                    starts.append((k + 1 if self.index.meets(self._leaf_trial(culm, slot, k), only=late) else k, -1))
                elif frame >= 0:  # the earlier of the two first meetings
                    sooner, met = self._shed_frame(culm, slot, only=late)
                    if 0 <= sooner < frame:
                        frame, met_at_shed[s] = sooner, met
                    starts.append((k, frame))
                else:
                    starts.append((k, -1))
        new = self.decide(item, stamp, starts=starts)
        self._visible = None
        return new

    def revise(self, item: int, decision, stamp: int, later=()):
        """(decision, made again) of an item decided here ahead, after the ones before it were made again (their
        culms in ``_changed``): kept unless a failed trial met a changed culm (it may be free now) or its pose, or
        its shed blade's first meeting, meets a changed culm now; else made again from the first trial that may
        answer otherwise, on the slots placed before it."""
        culm, leaves = map(int, self.items[item])
        if item in self._undone or culm in self._changed:
            if item not in self._undone:
                self._undo_with_later(item, later)
            self._hide(later)
            new = self.decide(item, stamp)
            self._visible = None
            if new != decision:
                self._changed.add(culm)
            return new, True
        self._hide(later)
        moved = np.zeros(len(self.row_stamp), dtype=bool)
        for other in self._changed:
            moved[self.index.slot_start[other]:self.index.slot_start[other + 1]] = True
        if self._visible is not None:
            moved &= self._visible
        changed = self._changed

        def take_up(blame, k, n, trial, frame=-1, met_at_shed=-1, slot=-1):
            """Where to take the search up (None: it holds), and the shed frame to keep (-1: find it again)."""
            first = next((t for t, c in enumerate(blame[:k]) if c in changed), None)
            if first is not None:
                return first, -1
            if k < n and self.index.meets(trial(k), only=moved):
                return k + 1, -1
            if frame >= 0 and (met_at_shed in changed or 0 <= self._shed_frame(culm, slot, only=moved)[0] < frame):
                return k, -1
            return None, frame

        if not leaves:
            n = self._n_stem_trials(culm)
            start, _ = take_up(self._blame[item], decision, n, lambda t: self._stem_trial(culm, t))
            starts = start
        else:
            blame, met_at_shed = self._blame[item]
            starts, any_start = [], False
            for s, (slot, (k, frame)) in enumerate(zip(self._leaf_searches(culm), decision)):
                start, keep = take_up(blame[s], k, len(self.leaf_turns), lambda t, slot=slot: self._leaf_trial(
                    culm, slot, t), frame, met_at_shed[s], slot)
                any_start = any_start or start is not None
                starts.append((k, keep) if start is None else (start, -1))
            start = starts if any_start else None
        if start is None:
            self._visible = None
            return decision, False
        self._undo_with_later(item, later)
        new = self.decide(item, stamp, starts=starts)
        self._visible = None
        if new != decision:
            self._changed.add(culm)
        return new, True

    def _undo_with_later(self, item: int, later) -> None:
        """Undo the item, and first its culm's later item among ``later`` (a culm's state is undone newest first)."""
        culm = int(self.items[item, 0])
        for other in reversed(list(later)):
            if int(self.items[other, 0]) == culm and other in self._made:
                self.undo(other)
                self._undone.add(other)
        self.undo(item)

    def _hide(self, later) -> None:
        """Searches test against every placed slot but those of ``later`` (items decided here)."""
        stamps = [self._made[other][0] for other in later if other in self._made]
        self._visible = ~(np.isin(self.row_stamp, stamps) & ~self.row_taken) if stamps else None

    def take(self, item: int, decision, stamp: int) -> None:
        self._apply(item, decision, stamp, taken=True)

    def undo(self, item: int) -> None:
        culm = int(self.items[item, 0])
        _, (state, stamps, taken) = self._made.pop(item)
        self.index.restore(culm, state)
        rows = slice(self.index.slot_start[culm], self.index.slot_start[culm + 1])
        self.row_stamp[rows], self.row_taken[rows] = stamps, taken
        if not self.items[item, 1]:
            self.leaf_placed[culm] = False

    def _apply(self, item: int, decision, stamp: int, taken: bool) -> None:
        culm, leaves = map(int, self.items[item])
        index = self.index
        rows = slice(index.slot_start[culm], index.slot_start[culm + 1])
        if not taken:
            self._made[item] = (stamp, (index.state(culm), self.row_stamp[rows].copy(), self.row_taken[rows].copy()))
        before = index.slot_union[rows, 0, 0].copy()
        if not leaves:
            if decision == self._n_stem_trials(culm):
                index.crowd_out(culm)  # the culm dies
            else:
                piece = self._stem_trial(culm, decision)
                index.place(culm, piece.slots, piece.transform)
                self.leaf_placed[culm] = decision < len(self.turns) and self._with_leaf(culm)[0]
        else:
            for slot, (k, frame) in zip(self._leaf_searches(culm), decision):
                turn = float(self.leaf_turns[k]) if k < len(self.leaf_turns) else 0.0
                if k == len(self.leaf_turns) and frame <= 0:
                    continue  # dropped
                leaf = slot == index.leaf_slot(culm)
                index.place(culm, np.array([slot]), index.transform[culm], leaf_turn=turn if leaf else None,
                            blade_turn=None if leaf else turn, until=frame if frame > 0 else None)
        placed = np.isnan(before) & ~np.isnan(index.slot_union[rows, 0, 0])
        self.row_stamp[rows][placed] = stamp
        self.row_taken[rows][placed] = taken

    def placement(self, decisions: list, tests: int) -> Placement:
        """The :class:`Placement` of the decisions (every item's), counted from them."""
        index = self.index
        turns = np.zeros((self.run.n_culms, 2))
        turned = blades_turned = dropped = shed = leaves_dropped = crowded_out = main_crowded_out = 0
        for (culm, leaves), decision in zip(self.items.tolist(), decisions):
            if not leaves:
                if decision >= self._n_stem_trials(culm):
                    if self.main_stem[culm]:
                        main_crowded_out += 1
                    else:
                        crowded_out += 1
                    continue
                spin, extra = self.turns[decision % len(self.turns)]
                turns[culm] = (_wrap(self.first_spin[culm] + spin), extra)
                turned += bool(spin or extra)
                continue
            for slot, (k, frame) in zip(self._leaf_searches(culm), decision):
                if k < len(self.leaf_turns):
                    blades_turned += bool(self.leaf_turns[k])
                elif slot == index.leaf_slot(culm):
                    leaves_dropped += 1
                elif frame > 0:
                    shed += 1
                else:
                    dropped += 1
        return Placement(turns, index.transform.copy(), index.organ_turn.copy(), index.organ_kept.copy(),
                         index.leaf_turn.copy(), index.leaf_kept.copy(), index.culm_kept.copy(), tests, turned,
                         blades_turned, dropped, leaves_dropped, crowded_out, index.organ_shed.copy(), shed,
                         main_crowded_out)


#: placed organs' meshes kept at once (by organ and frame), the oldest forgotten first
CACHED_MESHES = 200_000
#: what a gap must exceed beyond the organs' travel (mm) to part them at another frame: far above the rounding
#: of vertices in float64 and of travels stored in float32 (a gap is measured on the vertices the exact test reads)
TRAVEL_MARGIN = 1e-3

#: faces in a run, where two organs are proven apart run by run (:func:`_chunk_parts`)
CHUNK_FACES = 48

#: pairs that met in a culm's latest trials, tested first in its next one
WITNESSES = 4

#: pairs whose boxes meet deepest at a frame, tested alone before that frame's other pairs
PROBES = 16

#: at the first frame of a trial's whole test, each run of its pairs (deepest first) is this many times the last
DEEPER = 4

#: side of the cells (mm) placed organs' boxes are binned in when a trial's organs are paired with them, and the
#: most cells along an axis (a culm's box is about 300 x 300 x 1,000 mm)
GRID_CELL = 30.0
GRID_CELLS = 16

#: boxes are widened by this (mm), so that the box of a box's moved corners holds the moved points whatever
#: the rounding of either (the exact test decides; the boxes only choose what it is asked)
BOX_PAD = 1e-3


def _organ_starts(vertex_organ: np.ndarray, faces: np.ndarray, k: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Each organ's rows of a mesh whose vertices and faces are sorted by organ: vertex starts (k + 1,),
    face starts (k + 1,), and the faces (m, 3) int64 numbered from their organ's first vertex."""
    face_organ = vertex_organ[faces[:, 0]]
    if np.any(np.diff(vertex_organ) < 0) or np.any(np.diff(face_organ) < 0):
        raise ValueError("a mesh whose vertices and faces are sorted by organ expected")
    vertex_start = np.searchsorted(vertex_organ, np.arange(k + 1))
    face_start = np.searchsorted(face_organ, np.arange(k + 1))
    return vertex_start, face_start, faces.astype(np.int64) - vertex_start[face_organ][:, None]


def _organ_boxes(vertices: np.ndarray, vertex_start: np.ndarray) -> np.ndarray:
    """(T, k, 2, 3) float64 box (lower, upper) of every organ in each of the vertex sets ``vertices`` (T, n, 3);
    an organ without vertices has the empty box (+inf, -inf)."""
    k = len(vertex_start) - 1
    out = np.empty((vertices.shape[0], k, 2, 3))
    out[:, :, 0], out[:, :, 1] = np.inf, -np.inf
    filled = vertex_start[1:] > vertex_start[:-1]
    starts = vertex_start[:-1][filled]
    if len(starts):
        out[:, filled, 0] = np.minimum.reduceat(vertices, starts, axis=1)
        out[:, filled, 1] = np.maximum.reduceat(vertices, starts, axis=1)
    return out


@numba.njit(cache=True, nogil=True)
def _grid_pairs(own_lower, own_upper, their_union, lower, upper):
    """(P, 2) int64 (own box, their box) of every pair of boxes that meet, and P: the own boxes ``own_lower``,
    ``own_upper`` (S, 3) and theirs ``their_union`` (M, 2, 3), all within the box ``lower``, ``upper`` (3,) but
    for what lies outside it (empty boxes, NaN or +inf, -inf, meet nothing).

    Their boxes are binned in a grid of cells of :data:`GRID_CELL` mm or more (at most :data:`GRID_CELLS` along
    each axis) over that box; each own box is tested against the boxes of the cells it covers, and a pair is kept
    only in the cell that holds the least corner of the two boxes' intersection, so each once."""
    cells = np.empty(3, dtype=np.int64)
    size = np.empty(3)
    for d in range(3):
        extent = upper[d] - lower[d]
        cells[d] = min(int(extent / GRID_CELL) + 1, GRID_CELLS) if extent >= 0.0 else 1
        size[d] = max(extent / cells[d], 1e-9) if extent >= 0.0 else 1.0
    n_cells = cells[0] * cells[1] * cells[2]
    n_theirs = their_union.shape[0]
    ranges = np.empty((n_theirs, 2, 3), dtype=np.int64)
    filled = np.zeros(n_theirs, dtype=np.bool_)
    start = np.zeros(n_cells + 1, dtype=np.int64)
    for m in range(n_theirs):
        filled[m] = True
        for d in range(3):
            if not their_union[m, 0, d] <= their_union[m, 1, d]:
                filled[m] = False
        if not filled[m]:
            continue
        for d in range(3):
            ranges[m, 0, d] = min(max(int((their_union[m, 0, d] - lower[d]) / size[d]), 0), cells[d] - 1)
            ranges[m, 1, d] = min(max(int((their_union[m, 1, d] - lower[d]) / size[d]), 0), cells[d] - 1)
        for i in range(ranges[m, 0, 0], ranges[m, 1, 0] + 1):
            for j in range(ranges[m, 0, 1], ranges[m, 1, 1] + 1):
                for k in range(ranges[m, 0, 2], ranges[m, 1, 2] + 1):
                    start[(i * cells[1] + j) * cells[2] + k + 1] += 1
    for c in range(n_cells):
        start[c + 1] += start[c]
    members = np.empty(start[n_cells], dtype=np.int64)
    put = start[:-1].copy()
    for m in range(n_theirs):
        if not filled[m]:
            continue
        for i in range(ranges[m, 0, 0], ranges[m, 1, 0] + 1):
            for j in range(ranges[m, 0, 1], ranges[m, 1, 1] + 1):
                for k in range(ranges[m, 0, 2], ranges[m, 1, 2] + 1):
                    c = (i * cells[1] + j) * cells[2] + k
                    members[put[c]] = m
                    put[c] += 1
    pairs = np.empty((64, 2), dtype=np.int64)
    count = 0
    low = np.empty(3, dtype=np.int64)
    high = np.empty(3, dtype=np.int64)
    for a in range(own_lower.shape[0]):
        empty = False
        for d in range(3):
            if not own_lower[a, d] <= own_upper[a, d]:
                empty = True
        if empty:
            continue
        for d in range(3):
            low[d] = min(max(int((own_lower[a, d] - lower[d]) / size[d]), 0), cells[d] - 1)
            high[d] = min(max(int((own_upper[a, d] - lower[d]) / size[d]), 0), cells[d] - 1)
        for i in range(low[0], high[0] + 1):
            for j in range(low[1], high[1] + 1):
                for k in range(low[2], high[2] + 1):
                    c = (i * cells[1] + j) * cells[2] + k
                    for q in range(start[c], start[c + 1]):
                        m = members[q]
                        meets = True
                        for d in range(3):
                            if own_lower[a, d] > their_union[m, 1, d] or their_union[m, 0, d] > own_upper[a, d]:
                                meets = False
                                break
                        if not meets:
                            continue
                        # the cell of the intersection's least corner: the later of the two boxes' first cells
                        if (max(low[0], ranges[m, 0, 0]) != i or max(low[1], ranges[m, 0, 1]) != j
                                or max(low[2], ranges[m, 0, 2]) != k):
                            continue
                        if count == pairs.shape[0]:
                            grown = np.empty((2 * count, 2), dtype=np.int64)
                            grown[:count] = pairs
                            pairs = grown
                        pairs[count, 0], pairs[count, 1] = a, m
                        count += 1
    return pairs, count


@numba.njit(cache=True, nogil=True)
def _frame_pairs(own_lower, own_upper, own_boxes, slot_union, slot_boxes, rows):
    """The slot pairs whose boxes meet at some frame: own columns (P,) int64, their slot rows (P,) int64, and at
    which frames (F, P) bool.

    ``own_lower``, ``own_upper`` (S, 3): the own slots' boxes over all frames; ``own_boxes`` (F, S, 2, 3)
    at each. ``slot_union`` (N, 2, 3) float64 and ``slot_boxes`` (N, F, 2, 3) float32: every slot's boxes,
    of which the rows ``rows`` (M,) are the others'. Their boxes over all frames that meet the own slots' box
    over all frames are paired with the own ones in a grid (:func:`_grid_pairs`).
    """
    n_frames, n_own = own_boxes.shape[0], own_lower.shape[0]
    lower = np.full(3, np.inf)
    upper = np.full(3, -np.inf)
    for a in range(n_own):
        for d in range(3):
            lower[d] = min(lower[d], own_lower[a, d])
            upper[d] = max(upper[d], own_upper[a, d])
    near = np.empty(len(rows), dtype=np.int64)
    n_theirs = 0
    for r in rows:
        meets = True
        for d in range(3):
            if not (slot_union[r, 0, d] <= upper[d] and lower[d] <= slot_union[r, 1, d]):
                meets = False  # also for an empty box (NaN or +inf, -inf)
                break
        if meets:
            near[n_theirs] = r
            n_theirs += 1
    near = near[:n_theirs]
    their_union = np.empty((n_theirs, 2, 3))
    for m in range(n_theirs):
        their_union[m] = slot_union[near[m]]
    pairs, count = _grid_pairs(own_lower, own_upper, their_union, lower, upper)
    # the pairs that meet at some frame, and where
    frames = np.zeros((n_frames, count), dtype=np.bool_)
    kept = 0
    for p in range(count):
        a, r = pairs[p, 0], near[pairs[p, 1]]
        found = False
        for f in range(n_frames):
            meets = True
            for d in range(3):
                if own_boxes[f, a, 0, d] > slot_boxes[r, f, 1, d] or slot_boxes[r, f, 0, d] > own_boxes[f, a, 1, d]:
                    meets = False
                    break
            if meets:
                frames[f, kept] = True
                found = True
        if found:
            pairs[kept, 0], pairs[kept, 1] = a, r
            kept += 1
    order = np.argsort(pairs[:kept, 0] * slot_union.shape[0] + pairs[:kept, 1])  # rows in a fixed order
    return pairs[:kept, 0][order].copy(), pairs[:kept, 1][order].copy(), frames[:, :kept][:, order].copy()


@numba.njit(cache=True, nogil=True)
def _face_box_gap(points_a, faces_a, points_b, faces_b):
    """The least gap, over the face pairs of two meshes, between their faces' boxes along the axis that parts
    them most (the largest per-axis gap of a pair; <= 0 for a pair whose boxes meet), +inf without faces."""
    lower_b = np.empty((faces_b.shape[0], 3))
    upper_b = np.empty((faces_b.shape[0], 3))
    for j in range(faces_b.shape[0]):
        for d in range(3):
            x, y, z = points_b[faces_b[j, 0], d], points_b[faces_b[j, 1], d], points_b[faces_b[j, 2], d]
            lower_b[j, d] = min(x, y, z)
            upper_b[j, d] = max(x, y, z)
    least = np.inf
    for i in range(faces_a.shape[0]):
        lower_a = np.empty(3)
        upper_a = np.empty(3)
        for d in range(3):
            x, y, z = points_a[faces_a[i, 0], d], points_a[faces_a[i, 1], d], points_a[faces_a[i, 2], d]
            lower_a[d] = min(x, y, z)
            upper_a[d] = max(x, y, z)
        for j in range(faces_b.shape[0]):
            gap = -np.inf
            for d in range(3):
                gap = max(gap, lower_b[j, d] - upper_a[d], lower_a[d] - upper_b[j, d])
            if gap < least:
                least = gap
                if least <= 0.0:
                    return least
    return least


@numba.njit(cache=True, nogil=True)
def _projected_range(basis, sets, weights, matrix, direction, rows, wanted):
    """(F, 2) least and greatest projection on the unit ``direction`` (3,) of a slot's vertices ``rows`` (r,) at
    each frame: at frame f they are ``matrix`` (4, 4) applied to ``weights[f, 0]`` times ``basis[sets[f, 0]]``
    plus ``weights[f, 1]`` times ``basis[sets[f, 1]]`` (``sets``, ``weights`` (F, 2); ``basis`` (Q, n, 3)); only
    at the ``wanted`` (F,) frames (the others hold NaN)."""
    axis = np.empty(3)
    for d in range(3):
        axis[d] = matrix[0, d] * direction[0] + matrix[1, d] * direction[1] + matrix[2, d] * direction[2]
    offset = matrix[0, 3] * direction[0] + matrix[1, 3] * direction[1] + matrix[2, 3] * direction[2]
    out = np.full((sets.shape[0], 2), np.nan)
    for f in range(sets.shape[0]):
        if not wanted[f]:
            continue
        first, second = sets[f, 0], sets[f, 1]
        w_first, w_second = weights[f, 0], weights[f, 1]
        low, high = np.inf, -np.inf
        for i in range(len(rows)):
            v = rows[i]
            value = offset + w_first * (basis[first, v, 0] * axis[0] + basis[first, v, 1] * axis[1] +
                                        basis[first, v, 2] * axis[2])
            if w_second != 0.0:
                value += w_second * (basis[second, v, 0] * axis[0] + basis[second, v, 1] * axis[1] +
                                     basis[second, v, 2] * axis[2])
            low = min(low, value)
            high = max(high, value)
        out[f, 0], out[f, 1] = low, high
    return out


@numba.njit(cache=True, nogil=True)
def _planes_part(a, rows_a, b, rows_b, direction, margin, wanted):
    """(F,) bool: the frames at which the planes normal to ``direction`` (3,) part the vertices ``rows_a`` of
    slot ``a`` from ``rows_b`` of slot ``b`` by more than ``margin``, one on either side (each slot a tuple
    (basis, sets, weights, matrix) as :func:`_projected_range` reads it); then their convex hulls, and so the
    triangles on them, are disjoint. Only at the ``wanted`` (F,) frames (False elsewhere)."""
    length = np.sqrt(direction[0] ** 2 + direction[1] ** 2 + direction[2] ** 2)
    out = np.zeros(a[1].shape[0], dtype=np.bool_)
    if not length > 0.0:
        return out
    unit = direction / length
    range_a = _projected_range(a[0], a[1], a[2], a[3], unit, rows_a, wanted)
    range_b = _projected_range(b[0], b[1], b[2], b[3], unit, rows_b, wanted)
    for f in range(len(out)):
        out[f] = wanted[f] and (range_b[f, 0] - range_a[f, 1] > margin or range_a[f, 0] - range_b[f, 1] > margin)
    return out


@numba.njit(cache=True, nogil=True)
def _plane_parts(a, b, direction, margin, wanted):
    """:func:`_planes_part` of two whole slots."""
    return _planes_part(a, np.arange(a[0].shape[1]), b, np.arange(b[0].shape[1]), direction, margin, wanted)


@numba.njit(cache=True, nogil=True)
def _chunks(points, faces, size):
    """Split a slot's faces (m, 3) into runs of ``size`` faces: for each run its vertices (rows of ``points``
    (n, 3)) and their box (2, 3). Returns the vertex rows of all runs end to end, each run's start in them
    (K + 1,), and the boxes (K, 2, 3)."""
    n_chunks = (faces.shape[0] + size - 1) // size
    starts = np.zeros(n_chunks + 1, dtype=np.int64)
    rows = np.empty(3 * faces.shape[0], dtype=np.int64)
    boxes = np.empty((n_chunks, 2, 3))
    stamp = np.full(points.shape[0], -1, dtype=np.int64)
    count = 0
    for c in range(n_chunks):
        boxes[c, 0], boxes[c, 1] = np.inf, -np.inf
        for f in range(c * size, min((c + 1) * size, faces.shape[0])):
            for k in range(3):
                v = faces[f, k]
                if stamp[v] != c:
                    stamp[v] = c
                    rows[count] = v
                    count += 1
                    for d in range(3):
                        boxes[c, 0, d] = min(boxes[c, 0, d], points[v, d])
                        boxes[c, 1, d] = max(boxes[c, 1, d], points[v, d])
        starts[c + 1] = count
    return rows[:count].copy(), starts, boxes


@numba.njit(cache=True, nogil=True)
def _chunk_parts(points_a, faces_a, a, points_b, faces_b, b, moved, margin, size, wanted):
    """(F,) bool the frames at which two slots are proven apart run of faces by run of faces (:func:`_chunks`,
    ``size`` faces each), where no one plane parts the whole slots (a curved blade over a stem): a pair of runs
    is apart at a frame where the gap between their boxes at this frame exceeds ``moved`` (F,), how far the
    two slots' vertices can have moved since, or where the plane that parts them here (the boxes' own, else
    GJK's) still parts their vertices there (:func:`_planes_part`). ``points_a`` (n, 3), ``faces_a``: the
    slot at this frame; ``a``: its motion. Only at the ``wanted`` (F,) frames; all False where a pair of runs
    has no plane here."""
    rows_a, starts_a, boxes_a = _chunks(points_a, faces_a, size)
    rows_b, starts_b, boxes_b = _chunks(points_b, faces_b, size)
    farthest = 0.0
    for f in range(len(moved)):
        farthest = max(farthest, moved[f])
    parted = wanted.copy()
    if not parted.any():
        return parted
    direction = np.zeros(3)
    gathered_a = np.empty((points_a.shape[0], 3))
    gathered_b = np.empty((points_b.shape[0], 3))
    for i in range(len(starts_a) - 1):
        chunk_a = rows_a[starts_a[i]:starts_a[i + 1]]
        for j in range(len(starts_b) - 1):
            chunk_b = rows_b[starts_b[j]:starts_b[j + 1]]
            gap, axis, sign = -np.inf, 0, 1.0
            for d in range(3):
                if boxes_b[j, 0, d] - boxes_a[i, 1, d] > gap:
                    gap, axis, sign = boxes_b[j, 0, d] - boxes_a[i, 1, d], d, 1.0
                if boxes_a[i, 0, d] - boxes_b[j, 1, d] > gap:
                    gap, axis, sign = boxes_a[i, 0, d] - boxes_b[j, 1, d], d, -1.0
            if gap > farthest + margin:
                continue  # apart at every frame
            if gap > 0.0:
                direction[:] = 0.0
                direction[axis] = sign
            else:
                for k in range(len(chunk_a)):
                    gathered_a[k] = points_a[chunk_a[k]]
                for k in range(len(chunk_b)):
                    gathered_b[k] = points_b[chunk_b[k]]
                if not gjk_separated(gathered_a, len(chunk_a), gathered_b, len(chunk_b), direction):
                    return np.zeros(len(moved), dtype=np.bool_)
            planes = _planes_part(a, chunk_a, b, chunk_b, direction, margin, parted)
            for f in range(len(moved)):
                parted[f] = parted[f] and (planes[f] or gap - moved[f] > margin)
            if not parted.any():
                return parted
    return parted


def warm_placement_kernels() -> None:
    """Compile (or load from numba's cache) the placement's kernels, and the exact test's, with the types a plot
    passes them."""
    boxes = np.zeros((2, 1, 2, 3))
    _frame_pairs(np.zeros((1, 3)), np.zeros((1, 3)), boxes, np.zeros((1, 2, 3)), np.zeros((1, 2, 2, 3), np.float32),
                 np.zeros(1, dtype=np.int64))
    _move_slot_boxes(boxes, np.zeros(1, dtype=np.int64), np.zeros(1, dtype=np.int64), np.eye(4), np.empty_like(boxes))
    basis = np.zeros((2, 4, 3), dtype=np.float32)[:, 1:]  # a slice of a slot's rows, as the placement passes them
    motion = (basis, np.zeros((2, 2), dtype=np.int64), np.ones((2, 2)), np.eye(4))
    _plane_parts(motion, motion, np.ones(3), 1e-3, np.ones(2, dtype=np.bool_))
    triangle = np.eye(3)
    _chunk_parts(triangle, np.array([[0, 1, 2]]), motion, triangle + 5.0, np.array([[0, 1, 2]]), motion, np.zeros(2),
                 1e-3, CHUNK_FACES, np.ones(2, dtype=np.bool_))
    _face_box_gap(triangle, np.array([[0, 1, 2]]), triangle, np.array([[0, 1, 2]]))
    # the exact test, with the types _exact_hits passes it
    faces = np.array([[0, 1, 2], [3, 4, 5]], dtype=np.int64)
    two = np.concatenate([triangle, triangle + [0.25, 0.25, -0.5]])
    intersecting_groups(two, faces, np.array([0, 1], dtype=np.int64), np.full(2, -1, dtype=np.int64),
                        allowed=np.array([_ANVIL, 0], dtype=np.int64), anvil=_ANVIL,
                        directions=np.full((2, 2, 3), np.nan), enough=WITNESSES)


def _organ_travel(vertices: np.ndarray, vertex_start: np.ndarray) -> np.ndarray:
    """(T, k) float64: how far the vertices of each organ can have moved from the first of the vertex sets
    ``vertices`` (T, n, 3) to each: the sum over the steps of the longest step of one of its vertices."""
    k = len(vertex_start) - 1
    steps = np.zeros((vertices.shape[0], k))
    filled = vertex_start[1:] > vertex_start[:-1]
    if len(vertices) > 1 and filled.any():
        moves = np.sqrt(np.sum(np.diff(vertices.astype(np.float64), axis=0) ** 2, axis=-1))  # (T - 1, n)
        steps[1:, filled] = np.maximum.reduceat(moves, vertex_start[:-1][filled], axis=1)
    return np.cumsum(steps, axis=0)


@numba.njit(cache=True, nogil=True)
def _move_slot_boxes(local, slots, columns, matrix, out):
    """Write into ``out[:, c]`` (F, S, 2, 3) the boxes ``local[:, slots[c]]`` (F, K, 2, 3) moved by the rigid
    ``matrix`` (4, 4), for each column c of ``columns``: each box's centre moved, its half sizes by the
    rotation's absolute values, plus :data:`BOX_PAD` (a box holding the moved box whatever the rounding); an
    empty box stays empty."""
    centre = np.empty(3)
    half = np.empty(3)
    for f in range(local.shape[0]):
        for c in columns:
            box = local[f, slots[c]]
            if not (box[0, 0] <= box[1, 0] and box[0, 1] <= box[1, 1] and box[0, 2] <= box[1, 2]):
                out[f, c, 0], out[f, c, 1] = np.inf, -np.inf
                continue
            for d in range(3):
                centre[d] = 0.5 * (box[0, d] + box[1, d])
                half[d] = 0.5 * (box[1, d] - box[0, d])
            for e in range(3):
                middle = matrix[e, 3]
                size = BOX_PAD
                for d in range(3):
                    middle += matrix[e, d] * centre[d]
                    size += abs(matrix[e, d]) * half[d]
                out[f, c, 0, e], out[f, c, 1, e] = middle - size, middle + size


def _vertical_turn(pivot: np.ndarray, degrees: float) -> np.ndarray:
    """(4, 4) the turn of ``degrees`` about the vertical through ``pivot`` (3,)."""
    out = np.eye(4)
    out[:3, :3] = rotation_z(degrees)
    out[:3, 3] = pivot - out[:3, :3] @ pivot
    return out


def _meet(lower_a, upper_a, lower_b, upper_b) -> np.ndarray:
    """Whether closed boxes meet, broadcast over their leading axes (..., 3) -> (...)."""
    return np.all((lower_a <= upper_b) & (lower_b <= upper_a), axis=-1)


@dataclass(frozen=True)
class _Piece:
    """Organs of one culm in a trial pose: its slots (S,), their boxes at every plot frame (F, S, 2, 3) in the
    plot frame, how far their vertices have travelled by each frame (F, S), mm, and the pose (the culm's
    transform, its flag leaf's turn, its culm organs' turns)."""

    culm: int
    slots: np.ndarray
    boxes: np.ndarray
    travel: np.ndarray
    transform: np.ndarray
    leaf_turn: float
    organ_turn: np.ndarray


class _PlacedIndex:
    """The culms placed so far, by organ: each culm's slots (its ear's organs, then its culm shape's) with
    their boxes at every plot frame, for the exact test of a trial piece against them.

    Mutable, and private to :func:`place_culms`: it holds the poses found so far (``transform``,
    ``leaf_turn``, ``organ_turn``, what is kept), which become the :class:`Placement`.
    """

    def __init__(self, run: PlotRun):
        self.run = run
        n_culms, n_frames = run.n_culms, run.n_frames
        self.ear_layout = [_organ_starts(ear.vertex_organ, ear.faces, ear.n_organs) for ear in run.ears]
        self.ear_boxes = [_organ_boxes(ear.vertices, layout[0]) for ear, layout in zip(run.ears, self.ear_layout)]
        self.ear_travel = [_organ_travel(ear.vertices, layout[0]) for ear, layout in zip(run.ears, self.ear_layout)]
        self.ear_leaf = [int(np.flatnonzero(ear.organ_type == "leaf")[0]) if np.any(ear.organ_type == "leaf") else None
                         for ear in run.ears]  # each distinct ear's flag leaf organ
        self._weights: dict = {}  # culm: the vertex sets and weights of its ear and its organs (:meth:`_slot_motion`)
        self.mesh_layout = [_organ_starts(mesh.vertex_organ, mesh.faces, mesh.n_organs) for mesh in run.culm_meshes]
        self.transform = np.array(run.culm_transform)
        self.leaf_turn = np.zeros(n_culms)
        self.leaf_kept = np.zeros(n_culms, dtype=bool)
        self.culm_kept = np.ones(n_culms, dtype=bool)
        self.organ_turn = np.zeros(run.organ_kept.shape)
        self.organ_kept = np.zeros(run.organ_kept.shape, dtype=bool)  # culm organs placed so far
        self.organ_shed = np.full(run.organ_kept.shape, n_frames, dtype=np.int64)  # the frame each is gone from
        # every culm's slots, culm after culm, in flat arrays: a slot's box over all frames (NaN until placed), its
        # boxes at each frame (float32 rounded outward, empty until placed) and how far it travels by each frame
        sizes = [self._n_ear(c) + self._mesh(c).n_organs for c in range(n_culms)]
        self.slot_start = np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64)
        self.slot_culm = np.repeat(np.arange(n_culms), sizes)
        self.slot_union = np.full((self.slot_start[-1], 2, 3), np.nan)
        self.slot_boxes = np.empty((self.slot_start[-1], n_frames, 2, 3), dtype=np.float32)
        self.slot_boxes[:, :, 0], self.slot_boxes[:, :, 1] = np.inf, -np.inf
        self.slot_travel = np.zeros((self.slot_start[-1], n_frames))
        self.union = np.full((n_culms, 2, 3), np.nan)  # each placed culm's box over all frames
        # placed slots' meshes at a frame, kept in a ring of CACHED_MESHES (_placed_meshes)
        self._mesh_at = np.full((self.slot_start[-1], n_frames), -1, dtype=np.int32)
        self._pool: list = [None] * CACHED_MESHES
        self._pool_key = np.full(CACHED_MESHES, -1, dtype=np.int64)
        self._pool_next = 0
        self.tests = 0
        self.proven = 0  # (frame, pair) settled by a gap found at another frame, without their exact test
        self._local: dict = {}
        self.n_frames = n_frames
        self._local_culm = -1
        self._witnesses: list = []  # (slot, their row, frame) of the latest hits of the culm being placed
        self._trial_points: dict = {}  # its slots' vertices in its own frame (:meth:`slot_meshes`' ``kept``)

    # the slots of a culm
    def _n_ear(self, culm: int) -> int:
        return self.run.ears[self.run.culm_ear[culm]].n_organs

    def _mesh(self, culm: int):
        return self.run.culm_meshes[self.run.culm_shape[culm]]

    def leaf_slot(self, culm: int) -> int | None:
        return self.ear_leaf[self.run.culm_ear[culm]]

    def stem_slots(self, culm: int, with_leaf: bool) -> np.ndarray:
        """(S,) the slots placed in pass 1: the ear's organs (its flag leaf if ``with_leaf``) and the culm's kept
        organs but its blades."""
        ear = self.run.ears[self.run.culm_ear[culm]]
        mesh = self._mesh(culm)
        ear_slots = np.flatnonzero((ear.organ_type != "leaf") | with_leaf)
        culm_slots = np.flatnonzero(self.run.organ_kept[culm, :mesh.n_organs] & (mesh.organ_type != "blade"))
        return np.concatenate([ear_slots, culm_slots + ear.n_organs])

    def blade_slots(self, culm: int) -> list[int]:
        """The culm's kept blades as slots, from the flag leaf down (F-1, F-2, ...)."""
        mesh = self._mesh(culm)
        n_ear = self._n_ear(culm)
        return [n_ear + int(j) for j in np.argsort(mesh.organ_rank, kind="stable")
                if mesh.organ_type[j] == "blade" and self.run.organ_kept[culm, j]]

    def slot_name(self, culm: int, slot: int) -> str:
        ear = self.run.ears[self.run.culm_ear[culm]]
        if slot < ear.n_organs:
            return str(ear.organ_name[slot])
        return str(self._mesh(culm).organ_name[slot - ear.n_organs])

    def _local_boxes(self, culm: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The culm's slot boxes before its pose: its ear's organs in the ear frame (F, E, 2, 3), empty where
        absent, and its culm organs unturned in the culm frame (F, K, 2, 3); and how far each slot's vertices
        have travelled by each plot frame (F, E + K), mm (a bound: the sum of their largest steps)."""
        if culm not in self._local:
            run = self.run
            ear = run.ears[run.culm_ear[culm]]
            frames = run.ear_frame[:, culm]
            ear_boxes = self.ear_boxes[run.culm_ear[culm]][frames].copy()
            absent = ~ear.present[frames]
            ear_boxes[absent, 0], ear_boxes[absent, 1] = np.inf, -np.inf
            mesh = self._mesh(culm)
            vertex_start = self.mesh_layout[run.culm_shape[culm]][0]
            greens, inverse = np.unique(run.green[:, culm], axis=0, return_inverse=True)
            unturned = np.stack([mesh.vertices_at(g[mesh.organ_rank]) for g in greens])[inverse.reshape(-1)]
            culm_boxes = _organ_boxes(unturned, vertex_start)
            travel = np.concatenate([self.ear_travel[run.culm_ear[culm]][frames],
                                     _organ_travel(unturned, vertex_start)], axis=1)
            # only the culm being placed is kept
            self._local = {culm: (ear_boxes, culm_boxes, travel)}
        return self._local[culm]

    def piece(self, culm: int, slots: np.ndarray, transform: np.ndarray, *, leaf_turn: float | None = None,
              blade_turn: float | None = None) -> _Piece:
        """The culm's ``slots`` in the pose ``transform``, its flag leaf turned ``leaf_turn`` or one blade (the
        single slot) turned ``blade_turn`` about its collar; the other turns as placed so far."""
        ear_boxes, culm_boxes, travel = self._local_boxes(culm)
        n_ear = ear_boxes.shape[1]
        mount = self.run.ear_mount[culm]
        leaf_turn = float(self.leaf_turn[culm] if leaf_turn is None else leaf_turn)
        organ_turn = self.organ_turn[culm, :culm_boxes.shape[1]].copy()
        slots = np.asarray(slots, dtype=np.int64)
        boxes = np.empty((self.n_frames, len(slots), 2, 3))
        ear_part = slots < n_ear
        columns = np.flatnonzero(ear_part)
        leaf = self.leaf_slot(culm)
        if len(columns):
            _move_slot_boxes(ear_boxes, slots, columns, transform @ mount, boxes)
            if leaf_turn and leaf in slots:
                turn = _vertical_turn(self.run.leaf_pivot(culm), leaf_turn)
                _move_slot_boxes(ear_boxes, slots, np.flatnonzero(slots == leaf), transform @ turn @ mount, boxes)
        if not ear_part.all():
            if blade_turn is not None:
                organ_turn[slots[~ear_part] - n_ear] = blade_turn
            organs = slots - n_ear  # by column; the ear's columns are not read
            turned = ~ear_part & (organ_turn[np.maximum(organs, 0)] != 0.0)
            _move_slot_boxes(culm_boxes, organs, np.flatnonzero(~ear_part & ~turned), transform, boxes)
            for column in np.flatnonzero(turned).tolist():
                organ = int(organs[column])
                matrix = transform @ _vertical_turn(self._mesh(culm).organ_pivot[organ], organ_turn[organ])
                _move_slot_boxes(culm_boxes, organs, np.array([column]), matrix, boxes)
        return _Piece(culm, slots, boxes, travel[:, slots], transform, leaf_turn, organ_turn)

    def slot_meshes(self, culm: int, slots, frame: int, transform: np.ndarray, leaf_turn: float,
                    organ_turn: np.ndarray, kept: dict | None = None) -> list[tuple[np.ndarray, np.ndarray]]:
        """Slots of a culm at ``frame`` in a pose: for each, its vertices (n, 3) float64, plot frame mm, bit for
        bit as :meth:`PlotRun.culm_geometry` gives them in that pose, and its faces (m, 3) into them.

        ``kept``: a dict that keeps each slot's vertices in the culm's own frame (the same in every pose), by
        (culm, slot, frame, its turn), for the culm's next trials."""
        run = self.run
        n_ear = self._n_ear(culm)
        leaf = self.leaf_slot(culm)
        local, faces = [], []
        for slot in np.asarray(slots, dtype=np.int64).tolist():
            if slot < n_ear:
                vertex_start, face_start, organ_faces = self.ear_layout[run.culm_ear[culm]]
                organ, turn = slot, float(leaf_turn) if slot == leaf else 0.0
            else:
                vertex_start, face_start, organ_faces = self.mesh_layout[run.culm_shape[culm]]
                organ = slot - n_ear
                turn = float(organ_turn[organ])
            key = (culm, slot, frame, turn)
            points = None if kept is None else kept.get(key)
            if points is None:
                rows = slice(vertex_start[organ], vertex_start[organ + 1])
                points = (run.ear_points_in_culm(culm, frame, rows, leaf_turn=leaf_turn) if slot < n_ear else
                          run.culm_organ_points_in_culm(culm, frame, rows, organ_turn=organ_turn))
                if kept is not None:
                    kept[key] = points
            local.append(points)
            faces.append(organ_faces[face_start[organ]:face_start[organ + 1]])
        # one move of them all (each point moved alone, so bit for bit as one slot at a time)
        moved = transform_points(np.concatenate(local), transform) if local else np.zeros((0, 3))
        ends = np.cumsum([len(points) for points in local]).tolist()
        return [(moved[end - len(points):end], organ_faces) for end, points, organ_faces in zip(ends, local, faces)]

    def place(self, culm: int, slots: np.ndarray, transform: np.ndarray, *, leaf_turn: float | None = None,
              blade_turn: float | None = None, until: int | None = None) -> None:
        """Keep ``slots`` of the culm in that pose (pass 1: its stem; pass 2: one leaf), at the frames before
        ``until`` (all frames without it: a blade shed at ``until`` meets nothing from then on)."""
        piece = self.piece(culm, slots, transform, leaf_turn=leaf_turn, blade_turn=blade_turn)
        n_ear = self._n_ear(culm)
        rows = self.slot_start[culm] + piece.slots
        lower = np.nextafter(piece.boxes[..., 0, :].astype(np.float32), np.float32(-np.inf))  # rounded outward
        upper = np.nextafter(piece.boxes[..., 1, :].astype(np.float32), np.float32(np.inf))
        if until is not None:  # gone from then on: empty boxes, which meet nothing
            lower[until:], upper[until:] = np.inf, -np.inf
        self.slot_boxes[rows, :, 0], self.slot_boxes[rows, :, 1] = lower.swapaxes(0, 1), upper.swapaxes(0, 1)
        self.slot_union[rows, 0] = lower.min(axis=0)
        self.slot_union[rows, 1] = upper.max(axis=0)
        self.slot_travel[rows] = piece.travel.T
        self.transform[culm] = transform
        if leaf_turn is not None:
            self.leaf_turn[culm] = leaf_turn
        leaf = self.leaf_slot(culm)
        if leaf is not None and leaf in piece.slots:
            self.leaf_kept[culm] = True
        organs = piece.slots[piece.slots >= n_ear] - n_ear
        self.organ_kept[culm, organs] = True
        if until is not None:
            self.organ_shed[culm, organs] = until
        if blade_turn is not None:
            self.organ_turn[culm, organs] = blade_turn
        own = self.slot_union[self.slot_start[culm]:self.slot_start[culm + 1]]
        filled = np.all(own[:, 0] <= own[:, 1], axis=1)
        self.union[culm] = own[filled, 0].min(axis=0), own[filled, 1].max(axis=0)

    def crowd_out(self, culm: int) -> None:
        self.culm_kept[culm] = False

    def state(self, culm: int) -> tuple:
        """Copies of what :meth:`place` and :meth:`crowd_out` change of the culm, for :meth:`restore`."""
        rows = slice(self.slot_start[culm], self.slot_start[culm + 1])
        return (self.slot_boxes[rows].copy(), self.slot_union[rows].copy(), self.slot_travel[rows].copy(),
                self.transform[culm].copy(), float(self.leaf_turn[culm]), bool(self.leaf_kept[culm]),
                bool(self.culm_kept[culm]), self.organ_turn[culm].copy(), self.organ_kept[culm].copy(),
                self.organ_shed[culm].copy(), self.union[culm].copy())

    def restore(self, culm: int, state: tuple) -> None:
        """The culm as it was when ``state`` was taken; its placed organs' meshes forgotten (they were in the
        pose it leaves)."""
        rows = slice(self.slot_start[culm], self.slot_start[culm + 1])
        (self.slot_boxes[rows], self.slot_union[rows], self.slot_travel[rows], self.transform[culm],
         self.leaf_turn[culm], self.leaf_kept[culm], self.culm_kept[culm], self.organ_turn[culm],
         self.organ_kept[culm], self.organ_shed[culm], self.union[culm]) = state
        self._forget_meshes(culm)
        self._local_culm = -1  # its witnesses too

    def meets(self, piece: _Piece, *, which: bool = False, earliest: bool = False, only: np.ndarray | None = None):
        """Whether an organ of ``piece`` meets an organ of another placed culm at some frame. With ``which``:
        (frame, [(slot, culm, its slot), ...]) of the first frame found with a hit, (-1, []) if none; with
        ``earliest`` too, that frame is the earliest with a hit (the frames are settled in order, without
        witnesses or probes). ``only`` (n_rows,) bool: the placed slots to test against (all without it).

        Organ pairs whose boxes meet at a frame are tested exactly there, unless a plane proven to part
        them at another frame parts them still: it does while the gap it leaves exceeds how far the two
        organs' vertices can have moved since (their travel, :meth:`_local_boxes`), as a culm's pose is
        the same at every frame and only its organs' growth moves them.

        The pairs that met in this culm's latest trials (its witnesses, :data:`WITNESSES`) are tested first, at
        the frames they met, those of a frame in one exact test: a culm turned a little further often still meets
        where it met.
        """
        if self._local_culm != piece.culm:
            self._witnesses, self._local_culm, self._trial_points = [], piece.culm, {}
        witnesses = [] if earliest else [w for w in self._witnesses if only is None or only[w[1]]]
        for frame in dict.fromkeys(frame for _, _, frame in witnesses):  # the latest first
            found = [(np.flatnonzero(piece.slots == slot), row) for slot, row, at in witnesses if at == frame]
            found = [(int(column[0]), row) for column, row in found if len(column) and bool(_meet(
                piece.boxes[frame, column[0], 0], piece.boxes[frame, column[0], 1], self.slot_boxes[row, frame, 0],
                self.slot_boxes[row, frame, 1]))]
            if found:
                met, _ = self._exact_hits(piece, frame, np.array([c for c, _ in found]), np.array([r for _, r in found]))
                if met:
                    self._remember(frame, met)
                    return (frame, met) if which else True
        own_lower = piece.boxes[..., 0, :].min(axis=0)  # (S, 3) over all frames, by column of piece.slots
        own_upper = piece.boxes[..., 1, :].max(axis=0)
        lower, upper = own_lower.min(axis=0), own_upper.max(axis=0)
        placed = _meet(self.union[:, 0], self.union[:, 1], lower, upper)  # NaN (not placed) never meets
        placed[piece.culm] = False
        if only is not None:
            placed &= np.bincount(self.slot_culm[only], minlength=len(placed)) > 0
        if not placed.any():
            return (-1, []) if which else False
        near = np.flatnonzero(placed)
        counts = self.slot_start[near + 1] - self.slot_start[near]
        rows = np.repeat(self.slot_start[near] - np.cumsum(np.r_[0, counts[:-1]]), counts) + np.arange(counts.sum())
        if only is not None:
            rows = rows[only[rows]]
        if witnesses:  # at the frame of the latest hit, the pairs whose boxes meet deepest there, first
            frame = witnesses[0][2]
            at = piece.boxes[frame]  # (S, 2, 3)
            their_boxes = self.slot_boxes[rows, frame]  # (M, 2, 3) float32
            columns, theirs, _ = _frame_pairs(at[:, 0], at[:, 1], at[None], their_boxes.astype(np.float64),
                                              their_boxes[:, None], np.arange(len(rows)))
            if len(columns):
                deepest = self._deepest(piece, frame, columns, rows[theirs], PROBES)
                met, _ = self._exact_hits(piece, frame, columns[deepest], rows[theirs][deepest])
                if met:
                    self._remember(frame, met)
                    return (frame, met) if which else True
        columns, theirs, pending = _frame_pairs(own_lower, own_upper, piece.boxes, self.slot_union, self.slot_boxes,
                                                rows)
        if not len(columns):
            return (-1, []) if which else False
        own_travel = piece.travel[:, columns]  # (F, P)
        their_travel = self.slot_travel[theirs].T
        first = True
        while pending.any():
            # the frame with the most pairs to settle first (the earliest first, for the earliest hit)
            frame = int(np.argmax(pending.any(axis=1) if earliest else pending.sum(axis=1)))
            rows = np.flatnonzero(pending[frame])
            runs = [rows]
            if len(rows) > 2 * PROBES:  # the deepest alone, then the rest (the first frame: runs DEEPER times longer)
                order = rows[self._deepest(piece, frame, columns[rows], theirs[rows], len(rows))]
                ends = [PROBES]
                while first and DEEPER * ends[-1] < len(rows):
                    ends.append(DEEPER * ends[-1])
                runs = [order[a:b] for a, b in zip([0] + ends, ends + [len(rows)])]
            first = False
            tested = []
            for rows in runs:
                met, found = self._exact_hits(piece, frame, columns[rows], theirs[rows])
                if met:
                    self._remember(frame, met)
                    return (frame, met) if which else True
                tested.append((rows, found))
            for rows, found in tested:  # the frame has no hit: what parted its pairs here, carried to other frames
                moved = (np.abs(own_travel[:, rows] - own_travel[frame, rows]) +
                         np.abs(their_travel[:, rows] - their_travel[frame, rows]))
                wanted = pending[:, rows].copy()
                wanted[frame] = False
                parted = self._parted(piece, found, moved, wanted)
                pending[frame, rows] = False
                self.proven += int(np.count_nonzero(pending[:, rows] & parted))
                pending[:, rows] &= ~parted
        return (-1, []) if which else False

    def _deepest(self, piece: _Piece, frame: int, columns: np.ndarray, theirs: np.ndarray, n: int) -> np.ndarray:
        """(min(n, P),) of the pairs (the piece's slot at ``columns``, the placed slot of flat row ``theirs``), (P,)
        each, the ``n`` whose boxes at ``frame`` meet deepest (the least of their overlaps along the three axes),
        the deepest first: the likeliest to intersect."""
        depth = (np.minimum(piece.boxes[frame, columns, 1], self.slot_boxes[theirs, frame, 1]) -
                 np.maximum(piece.boxes[frame, columns, 0], self.slot_boxes[theirs, frame, 0]))
        return np.argsort(-depth.min(axis=1), kind="stable")[:n]

    def _remember(self, frame: int, met: list) -> None:
        """Keep the pairs ``met`` at ``frame`` (slot, culm, its slot) as the first witnesses of the next trials."""
        found = [(slot, int(self.slot_start[culm]) + their, frame) for slot, culm, their in met[:WITNESSES]]
        self._witnesses = (found + [w for w in self._witnesses if w not in found])[:WITNESSES]

    def _placed_meshes(self, rows: np.ndarray, frame: int) -> list[tuple[np.ndarray, np.ndarray]]:
        """Placed slots (flat rows, (P,) distinct) at ``frame`` (:meth:`slot_meshes`), kept for the next trials near
        them: the latest :data:`CACHED_MESHES` made, in a ring (each (row, frame)'s place in it in ``_mesh_at``)."""
        at = self._mesh_at[rows, frame]
        found = [self._pool[p] if p >= 0 else None for p in at.tolist()]
        missing = np.flatnonzero(at < 0)
        if len(missing):
            culms = self.slot_culm[rows[missing]]
            for culm in np.unique(culms).tolist():
                columns = missing[culms == culm]
                meshes = self.slot_meshes(culm, rows[columns] - self.slot_start[culm], frame, self.transform[culm],
                                          self.leaf_turn[culm], self.organ_turn[culm, :self._mesh(culm).n_organs])
                for column, row, mesh in zip(columns.tolist(), rows[columns].tolist(), meshes):
                    found[column] = mesh
                    place = self._pool_next
                    self._pool_next = (place + 1) % len(self._pool)
                    if self._pool_key[place] >= 0:  # the oldest forgotten
                        self._mesh_at.flat[self._pool_key[place]] = -1
                    self._pool[place], self._pool_key[place] = mesh, row * self.n_frames + frame
                    self._mesh_at[row, frame] = place
        return found

    def _forget_meshes(self, culm: int) -> None:
        """Forget the kept meshes of the culm's slots (it leaves the pose they were made in)."""
        rows = slice(self.slot_start[culm], self.slot_start[culm + 1])
        at = self._mesh_at[rows]
        for place in at[at >= 0].tolist():
            self._pool[place], self._pool_key[place] = None, -1
        self._mesh_at[rows] = -1

    def _slot_motion(self, culm: int, slot: int, transform: np.ndarray, leaf_turn: float, organ_turn: np.ndarray):
        """A slot's vertices over the plot frames, in a pose, as :func:`_projected_range` reads them: (Q, n, 3)
        float32 vertex sets, and at each plot frame two of them (F, 2) int64 and their weights (F, 2) float64 (the
        ear's frame, alone; a culm organ's two key poses either side of its green fraction), and the (4, 4)
        matrix to the plot frame: the same motions as :meth:`slot_meshes`."""
        run = self.run
        n_ear = self._n_ear(culm)
        if culm not in self._weights:
            frames = np.repeat(run.ear_frame[:, culm, None].astype(np.int64), 2, axis=1)
            alone = np.repeat([[1.0, 0.0]], self.n_frames, axis=0)
            mesh = self._mesh(culm)
            poses = mesh.pose_weights(run.green[:, culm][:, mesh.organ_rank])  # (F, k, P), two poses at most nonzero
            poses = np.concatenate([poses, np.zeros(poses.shape[:-1] + (1,))], axis=-1) if poses.shape[-1] == 1 else poses
            pair = np.argsort(-poses, axis=-1, kind="stable")[..., :2]
            self._weights[culm] = (frames, alone), (pair, np.take_along_axis(poses, pair, axis=-1))
        if slot < n_ear:
            start = self.ear_layout[run.culm_ear[culm]][0]
            matrix = transform @ run.ear_mount[culm]
            if leaf_turn and slot == self.leaf_slot(culm):
                matrix = transform @ _vertical_turn(run.leaf_pivot(culm), leaf_turn) @ run.ear_mount[culm]
            return (run.ears[run.culm_ear[culm]].vertices[:, start[slot]:start[slot + 1]], *self._weights[culm][0],
                    matrix)
        organ = slot - n_ear
        mesh = self._mesh(culm)
        start = self.mesh_layout[run.culm_shape[culm]][0]
        if organ_turn[organ]:
            transform = transform @ _vertical_turn(mesh.organ_pivot[organ], organ_turn[organ])
        pair, weights = self._weights[culm][1]
        return (mesh.pose_vertices[:, start[organ]:start[organ + 1]], np.ascontiguousarray(pair[:, organ]),
                np.ascontiguousarray(weights[:, organ]), transform)

    def _exact_hits(self, piece: _Piece, frame: int, columns: np.ndarray, theirs: np.ndarray):
        """The exact test at ``frame`` of the organ pairs (the piece's slot at ``columns``, the placed slot of flat
        row ``theirs``), (P,) each: every own slot named against every other organ named (the predicate of
        :func:`spica.ccd.intersecting_groups`).

        Returns the pairs (slot, culm, its slot) that intersect, the first :data:`WITNESSES` of them in the
        test's order (it stops there: all a trial keeps), and what :meth:`_parted` reads of the test when none
        does (None when some do).
        """
        self.tests += 1
        own, own_group = np.unique(columns, return_inverse=True)
        their_rows, their_group = np.unique(theirs, return_inverse=True)
        their_culms = self.slot_culm[their_rows]
        theirs = np.stack([their_culms, their_rows - self.slot_start[their_culms]], axis=1)
        own_group, their_group = own_group.reshape(-1), their_group.reshape(-1) + len(own)
        meshes = self.slot_meshes(piece.culm, piece.slots[own], frame, piece.transform, piece.leaf_turn,
                                  piece.organ_turn, kept=self._trial_points)
        meshes += self._placed_meshes(their_rows, frame)
        counts = np.array([len(points) for points, _ in meshes])
        offsets = np.concatenate([[0], np.cumsum(counts)])
        points = np.concatenate([points for points, _ in meshes])
        faces = np.concatenate([faces + offsets[g] for g, (_, faces) in enumerate(meshes)])
        groups = np.repeat(np.arange(len(meshes)), [len(faces) for _, faces in meshes])
        labels = np.arange(-len(own), len(theirs), dtype=np.int64)
        labels[:len(own)] = _ANVIL  # own organs pair with every other organ, the others' not with each other
        directions = np.full((len(meshes), len(meshes), 3), np.nan)
        hits = intersecting_groups(points, faces, groups, np.full(len(meshes), -1, dtype=np.int64), allowed=labels,
                                   anvil=_ANVIL, directions=directions, enough=WITNESSES)
        if len(hits):
            return [(int(piece.slots[own[g]]), *map(int, theirs[h - len(own)])) for g, h in hits.tolist()], None
        return [], (own, theirs, own_group, their_group, meshes, points, counts, offsets, directions)

    def _parted(self, piece: _Piece, tested: tuple, moved: np.ndarray, wanted: np.ndarray) -> np.ndarray:
        """(F, P) bool the frames, of those ``wanted`` (F, P), at which what parts each pair of an exact test
        without hits (``tested``, from :meth:`_exact_hits`) still parts it: the plane that proved it apart (or
        the one across the line between the centres) on its vertices there, else its runs of faces pair by pair
        (:func:`_chunk_parts`), else the least gap between their faces' boxes with ``moved`` (F, P), how far the
        two organs' vertices can have travelled from the test's frame to each, together."""
        own, theirs, own_group, their_group, meshes, points, counts, offsets, directions = tested
        centres = np.add.reduceat(points, offsets[:-1]) / counts[:, None]
        direction = directions[own_group, their_group]
        fallback = ~np.all(np.isfinite(direction), axis=1)
        direction[fallback] = centres[their_group[fallback]] - centres[own_group[fallback]]
        parted = np.zeros(moved.shape, dtype=bool)
        motions: dict = {}  # each group's motion, read once
        for p, (g, h) in enumerate(zip(own_group.tolist(), their_group.tolist())):
            if not wanted[:, p].any():
                continue  # nothing asked of this pair
            n = direction[p]
            a = points[offsets[g]:offsets[g + 1]] @ n
            b = points[offsets[h]:offsets[h + 1]] @ n
            if g not in motions:
                motions[g] = self._slot_motion(piece.culm, int(piece.slots[own[g]]), piece.transform,
                                               piece.leaf_turn, piece.organ_turn)
            if h not in motions:
                culm, slot = map(int, theirs[h - len(own)])
                motions[h] = self._slot_motion(culm, slot, self.transform[culm], self.leaf_turn[culm],
                                               self.organ_turn[culm, :self._mesh(culm).n_organs])
            own_motion, their_motion = motions[g], motions[h]
            margin = TRAVEL_MARGIN * float(np.sqrt(n @ n))
            if b.min() - a.max() > margin or a.min() - b.max() > margin:  # a plane parts them here: try it at every frame
                parted[:, p] = _plane_parts(own_motion, their_motion, n, TRAVEL_MARGIN, wanted[:, p])
            else:  # no plane parts the whole slots: runs of their faces, pair by pair
                parted[:, p] = _chunk_parts(points[offsets[g]:offsets[g + 1]], meshes[g][1], own_motion,
                                            points[offsets[h]:offsets[h + 1]], meshes[h][1], their_motion,
                                            moved[:, p], TRAVEL_MARGIN, CHUNK_FACES, wanted[:, p])
            if not parted[:, p].any():  # the faces' boxes may still stand apart
                gap = _face_box_gap(points[offsets[g]:offsets[g + 1]], meshes[g][1],
                                    points[offsets[h]:offsets[h + 1]], meshes[h][1])
                parted[:, p] = wanted[:, p] & (moved[:, p] + TRAVEL_MARGIN < gap)
        return parted
