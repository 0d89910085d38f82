"""The placement's parts: slice-exact transforms, boxes and travel that hold what they bound, planes tested at
every frame on the vertices the exact test reads, and the organ-by-organ test with its proofs against a
brute-force test of whole culms."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from hypothesis.extra.numpy import arrays

from spica.canopy.config import load_plot_config
from spica.ccd import intersecting_groups
from spica.plots.culms import rotation_y, rotation_z
from spica.beside import _decide_shared, can_fork, decide_in_order
from spica.plots.placement import (TRAVEL_MARGIN, _chunk_parts, _face_box_gap, _frame_pairs, _move_slot_boxes,
                                   _organ_boxes, _organ_travel, _PlacedIndex, _Placer, _plane_parts, culm_transform,
                                   halves_apart, place_culms, placing_order)
from spica.run import transform_points, turned_about_vertical

coordinates = st.floats(-2000.0, 2000.0, allow_nan=False, width=32)


def _rigid(spin: float, lean: float, shift) -> np.ndarray:
    out = np.eye(4)
    out[:3, :3] = rotation_z(spin) @ rotation_y(lean)
    out[:3, 3] = shift
    return out


@settings(max_examples=60)
@given(arrays(np.float64, (17, 3), elements=coordinates), st.floats(-180, 180), st.floats(-40, 40),
       arrays(np.float64, 3, elements=coordinates), st.integers(0, 16), st.integers(1, 17))
def test_transform_points_gives_a_slice_the_numbers_of_the_whole_array(points, spin, lean, shift, start, size):
    matrix = _rigid(spin, lean, shift)
    whole = transform_points(points, matrix)
    rows = slice(start, start + size)
    assert np.array_equal(transform_points(points[rows], matrix), whole[rows])
    index = np.arange(17)[::-3]
    assert np.array_equal(transform_points(points[index], matrix), whole[index])
    np.testing.assert_allclose(whole, points @ matrix[:3, :3].T + matrix[:3, 3], rtol=0, atol=1e-9)
    turned = turned_about_vertical(points, shift, spin)
    assert np.array_equal(turned_about_vertical(points[rows], shift, spin), turned[rows])
    np.testing.assert_allclose(turned[:, 2], points[:, 2])
    np.testing.assert_allclose(np.hypot(*(turned - shift)[:, :2].T), np.hypot(*(points - shift)[:, :2].T), atol=1e-9)


@settings(max_examples=60)
@given(st.integers(0, 2 ** 32 - 1), st.integers(1, 40), st.integers(0, 120), st.integers(1, 4),
       st.floats(0.5, 400.0))
def test_frame_pairs_finds_every_pair_of_boxes_that_meet_and_the_frames_they_meet_at(seed, n_own, n_theirs, frames,
                                                                                    size):
    """Against a brute-force check of every own slot against every other slot at every frame: boxes of all sizes
    (a floret's to a blade's), some empty (not placed, absent), touching faces included."""
    rng = np.random.default_rng(seed)

    def boxes(n):
        low = np.round(rng.uniform(0.0, 300.0, (frames, n, 3)))  # integers: boxes that touch exactly
        high = low + np.round(rng.uniform(0.0, 1.0, (frames, n, 3)) * rng.uniform(0.0, size, (1, n, 1)))
        out = np.stack([low, high], axis=2)  # (F, n, 2, 3)
        empty = rng.random(n) < 0.1
        out[:, empty, 0], out[:, empty, 1] = np.inf, -np.inf
        return out

    own = boxes(n_own)
    theirs = boxes(n_theirs + 3)
    slot_boxes = theirs.swapaxes(0, 1).astype(np.float32)  # (N, F, 2, 3): integers, exact in float32
    slot_union = np.stack([slot_boxes[:, :, 0].min(axis=1), slot_boxes[:, :, 1].max(axis=1)], axis=1).astype(float)
    slot_union[n_theirs:] = np.nan  # not placed
    rows = np.arange(n_theirs + 3)
    columns, found, at = _frame_pairs(own[:, :, 0].min(axis=0), own[:, :, 1].max(axis=0), own, slot_union,
                                      slot_boxes, rows)
    want_pairs, want_frames = [], []
    for a in range(n_own):
        for r in range(n_theirs):
            meets = [bool(np.all(own[f, a, 0] <= slot_boxes[r, f, 1]) and np.all(slot_boxes[r, f, 0] <= own[f, a, 1]))
                     for f in range(frames)]
            if any(meets):
                want_pairs.append((a, r))
                want_frames.append(meets)
    assert list(zip(columns.tolist(), found.tolist())) == want_pairs  # each once, by own column then their row
    np.testing.assert_array_equal(at, np.array(want_frames, dtype=bool).reshape(-1, frames).T)


@settings(max_examples=60)
@given(arrays(np.float32, (3, 12, 3), elements=coordinates), st.floats(-180, 180), st.floats(-60, 60),
       arrays(np.float64, 3, elements=coordinates))
def test_moved_boxes_hold_the_moved_points(vertices, spin, lean, shift):
    starts = np.array([0, 5, 5, 12])  # three organs, the second without vertices
    boxes = _organ_boxes(vertices, starts)
    assert np.all(np.isinf(boxes[:, 1])) and np.all(boxes[:, 1, 0] > boxes[:, 1, 1])  # empty stays empty
    matrix = _rigid(spin, lean, shift)
    moved = np.empty_like(boxes)
    _move_slot_boxes(boxes, np.arange(3), np.arange(3), matrix, moved)
    assert np.all(moved[:, 1, 0] > moved[:, 1, 1])
    for frame in range(3):
        for organ, rows in ((0, slice(0, 5)), (2, slice(5, 12))):
            points = transform_points(vertices[frame, rows], matrix)
            assert np.all(points >= moved[frame, organ, 0]) and np.all(points <= moved[frame, organ, 1])


@settings(max_examples=60)
@given(arrays(np.float32, (6, 9, 3), elements=st.floats(-50, 50, width=32)))
def test_organ_travel_bounds_how_far_every_vertex_moves_between_any_two_frames(vertices):
    starts = np.array([0, 4, 9])
    travel = _organ_travel(vertices, starts)
    assert travel.shape == (6, 2) and np.all(travel[0] == 0) and np.all(np.diff(travel, axis=0) >= 0)
    for first in range(6):
        for last in range(6):
            moved = np.linalg.norm(vertices[last].astype(np.float64) - vertices[first], axis=1)
            assert moved[:4].max() <= abs(travel[last, 0] - travel[first, 0]) + 1e-9
            assert moved[4:].max() <= abs(travel[last, 1] - travel[first, 1]) + 1e-9


def test_face_box_gap_is_the_least_gap_between_face_boxes():
    square = np.array([[0.0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]])
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    assert _face_box_gap(square, faces, square + [0, 0, 2.5], faces) == pytest.approx(2.5)
    assert _face_box_gap(square, faces, square + [3, 0.5, 0.2], faces) == pytest.approx(2.0)
    assert _face_box_gap(square, faces, square + [0.5, 0.5, 0], faces) <= 0.0
    assert _face_box_gap(square, faces, square, faces[:0]) == np.inf


@settings(max_examples=80)
@given(arrays(np.float32, (3, 7, 3), elements=st.floats(-50, 50, width=32)),
       arrays(np.float32, (2, 5, 3), elements=st.floats(-50, 50, width=32)),
       arrays(np.int64, (4, 2), elements=st.integers(0, 2)), arrays(np.float64, (4, 2), elements=st.floats(0, 1)),
       arrays(np.int64, (4, 2), elements=st.integers(0, 1)), arrays(np.float64, (4, 2), elements=st.floats(0, 1)),
       st.floats(-180, 180), st.floats(-40, 40), arrays(np.float64, 3, elements=st.floats(-60, 60)),
       arrays(np.float64, 3, elements=st.floats(-1, 1)))
def test_plane_parts_says_where_the_plane_parts_the_blended_moved_vertices(basis_a, basis_b, sets_a, weights_a, sets_b,
                                                                           weights_b, spin, lean, shift, direction):
    weights_a[1] = (1.0, 0.0)  # a frame that shows one vertex set alone
    matrix_a, matrix_b = _rigid(spin, lean, shift), _rigid(-spin, 0.0, -shift)
    a, b = (basis_a[:, 1:], sets_a, weights_a, matrix_a), (basis_b[:, 1:], sets_b, weights_b, matrix_b)
    parted = _plane_parts(a, b, direction, TRAVEL_MARGIN, np.array([True, True, False, True]))
    assert parted.shape == (4,)
    length = np.sqrt(direction @ direction)
    for frame in range(4):
        points = [transform_points(sum(w * basis[q].astype(np.float64) for q, w in zip(sets[frame], weights[frame])),
                                   matrix) for basis, sets, weights, matrix in (a, b)]
        if length == 0.0 or frame == 2:  # no plane, or a frame not asked for
            assert not parted[frame]
            continue
        low_a, low_b = (p @ direction / length for p in points)
        gap = max(low_b.min() - low_a.max(), low_a.min() - low_b.max())  # the plane's gap between the sets, either way
        assert parted[frame] == (gap > TRAVEL_MARGIN) or abs(gap - TRAVEL_MARGIN) < 1e-9


@settings(max_examples=40)
@given(arrays(np.float64, (30, 3), elements=st.floats(-20, 20)), arrays(np.float64, 3, elements=st.floats(-30, 30)),
       st.floats(0, 5), st.integers(1, 9))
def test_chunk_parts_never_parts_faces_that_meet(points, shift, moved, size):
    """Runs of faces proven apart at a frame: the two slots' triangles never meet there (brute force)."""
    faces = np.arange(30).reshape(10, 3)
    motion_a = (points[None].astype(np.float32), np.zeros((3, 2), dtype=np.int64), np.array([[1.0, 0]] * 3), np.eye(4))
    other = points + shift
    motion_b = (other[None].astype(np.float32), np.zeros((3, 2), dtype=np.int64), np.array([[1.0, 0]] * 3), np.eye(4))
    a32, b32 = points.astype(np.float32).astype(np.float64), other.astype(np.float32).astype(np.float64)
    parted = _chunk_parts(a32, faces, motion_a, b32, faces, motion_b, np.full(3, moved), TRAVEL_MARGIN, size,
                          np.ones(3, dtype=bool))
    if parted.any():  # every frame shows the same vertices: the test's own pairwise check decides
        vertices = np.concatenate([a32, b32])
        groups = np.repeat([0, 1], 10)
        assert not len(intersecting_groups(vertices, np.concatenate([faces, faces + 30]), groups, np.full(2, -1)))


#: a small plot, with frames enough that organs grow and blades droop between the tests
SMALL = ["plot.width=0.3", "plot.length=0.1", "plot.rows=2", "culms.distinct_ears=2"]


@pytest.fixture(scope="module")
def grown(one_worker_client):
    """A small plot's culms before placement, and the placement found for them."""
    import spica.plots.grower as grower

    captured = {}
    real = grower.place_culms

    def capture(run, azimuth, lean, first_spin, main_stem, progress=None, **options):
        captured["inputs"] = (run, azimuth, lean, first_spin, main_stem)
        captured["placement"] = real(run, azimuth, lean, first_spin, main_stem, progress, **options)
        return captured["placement"]

    grower.place_culms = capture
    try:
        grower.grow_plot(load_plot_config(None, SMALL), seed=1, frames=10, quality="draft", client=one_worker_client)
    finally:
        grower.place_culms = real
    return captured


def test_a_slots_motion_gives_at_every_frame_the_vertices_its_exact_test_reads(grown):
    run = grown["inputs"][0]
    placement = grown["placement"]
    index = _PlacedIndex(run)
    rng = np.random.default_rng(3)
    for culm in rng.permutation(run.n_culms)[:4].tolist():
        n_ear, mesh = index._n_ear(culm), index._mesh(culm)
        leaf = index.leaf_slot(culm)
        organ_turn = rng.uniform(-90, 90, mesh.n_organs)  # every culm organ turned, and its flag leaf
        transform, leaf_turn = placement.transform[culm], 35.0
        slots = [leaf, *rng.choice(n_ear, 6, replace=False).tolist(), *(n_ear + np.arange(mesh.n_organs)).tolist()]
        for frame in range(run.n_frames):
            meshes = index.slot_meshes(culm, slots, frame, transform, leaf_turn, organ_turn)
            for slot, (points, _) in zip(slots, meshes):
                basis, sets, weights, matrix = index._slot_motion(culm, slot, transform, leaf_turn, organ_turn)
                blended = sum(w * basis[q].astype(np.float64) for q, w in zip(sets[frame], weights[frame]))
                np.testing.assert_allclose(transform_points(blended, matrix), points, rtol=0, atol=1e-6)


def test_slot_meshes_are_the_runs_own_vertices_bit_for_bit_in_any_pose_and_from_kept_points(grown):
    """What the exact test reads is what the outputs write (PlotRun.ear_points, culm_organ_points), to the bit: in
    poses other than the culm's, and when a trial's slots come from the points kept from an earlier pose."""
    run = grown["inputs"][0]
    index = _PlacedIndex(run)
    rng = np.random.default_rng(5)
    kept: dict = {}
    for culm in rng.permutation(run.n_culms)[:3].tolist():
        n_ear, mesh = index._n_ear(culm), index._mesh(culm)
        ear_start = index.ear_layout[run.culm_ear[culm]][0]
        mesh_start = index.mesh_layout[run.culm_shape[culm]][0]
        organ_turn = rng.uniform(-90, 90, mesh.n_organs)
        slots = [*rng.choice(n_ear, 8, replace=False).tolist(), index.leaf_slot(culm),
                 *(n_ear + np.arange(mesh.n_organs)).tolist()]
        for frame in (0, run.n_frames // 2, run.n_frames - 1):
            for spin, lean, leaf_turn in ((0.0, 3.0, 35.0), (40.0, 11.0, 35.0), (40.0, 11.0, -20.0)):
                # the second pose reads the points the first kept; the third turns the flag leaf otherwise
                transform = culm_transform(run.culm_transform[culm, :2, 3], spin, lean)
                for cache in (None, kept):
                    meshes = index.slot_meshes(culm, slots, frame, transform, leaf_turn, organ_turn, kept=cache)
                    for slot, (points, _) in zip(slots, meshes):
                        if slot < n_ear:
                            want = run.ear_points(culm, frame, slice(ear_start[slot], ear_start[slot + 1]),
                                                  transform=transform, leaf_turn=leaf_turn)
                        else:
                            organ = slot - n_ear
                            want = run.culm_organ_points(culm, frame, slice(mesh_start[organ], mesh_start[organ + 1]),
                                                         transform=transform, organ_turn=organ_turn)
                        np.testing.assert_array_equal(points, want)
    assert kept  # the cache was used


def _brute_meets(run, culm: int, slots: np.ndarray) -> bool:
    """Whether the culm's ``slots`` meet any organ of another culm at any frame: the whole culms, one call."""
    for frame in range(run.n_frames):
        points, faces, groups, owner = [], [], [], []
        count = number = 0
        for other in range(run.n_culms):
            p, f, organ = run.culm_geometry(other, frame, with_organs=True)
            if other == culm:
                keep = np.isin(organ, slots)
                f, organ = f[keep], organ[keep]
            used, local = np.unique(organ, return_inverse=True)
            points.append(p), faces.append(f + count), groups.append(local.reshape(-1) + number)
            owner += [other] * len(used)
            count, number = count + len(p), number + len(used)
        owner = np.array(owner)
        allowed = (owner[:, None] == culm) != (owner[None, :] == culm)  # the culm's organs against the others'
        if len(intersecting_groups(np.concatenate(points), np.concatenate(faces), np.concatenate(groups),
                                   np.full(number, -1), allowed=allowed)):
            return True
    return False


@pytest.mark.slow
def test_the_organ_test_with_travel_proofs_answers_as_a_brute_force_test_of_whole_culms(grown, monkeypatch):
    import spica.plots.placement as placement_module

    monkeypatch.setattr(placement_module, "CACHED_MESHES", 40)  # the placed organs' meshes forgotten all along
    run, azimuth, lean, first_spin, main_stem = grown["inputs"]
    placement = grown["placement"]
    final = replace(run, culm_transform=placement.transform, organ_turn=placement.organ_turn,
                    organ_kept=placement.organ_kept, leaf_turn=placement.leaf_turn, leaf_kept=placement.leaf_kept,
                    culm_kept=placement.culm_kept)
    assert run.n_frames == 10 and run.n_culms > 6
    index = _PlacedIndex(final)
    for culm in range(run.n_culms):  # every culm as placed, with its leaves and blades
        if not placement.culm_kept[culm]:
            continue
        index.place(culm, index.stem_slots(culm, with_leaf=bool(placement.leaf_kept[culm])), placement.transform[culm],
                    leaf_turn=placement.leaf_turn[culm])
        for slot in index.blade_slots(culm):
            if placement.organ_kept[culm, slot - index._n_ear(culm)]:
                index.place(culm, np.array([slot]), placement.transform[culm],
                            blade_turn=placement.organ_turn[culm, slot - index._n_ear(culm)])
    rng = np.random.default_rng(7)
    answers = []
    for culm in rng.permutation(np.flatnonzero(placement.culm_kept))[:8].tolist():
        slots = index.stem_slots(culm, with_leaf=bool(placement.leaf_kept[culm]))
        for spin in (0.0, float(rng.uniform(-60, 60))):  # as placed (clear), and turned (often not)
            transform = placement.transform[culm] if spin == 0.0 else culm_transform(
                run.culm_transform[culm, :2, 3], azimuth[culm] + spin, lean[culm])
            keep = index.union[culm].copy()
            index.union[culm] = np.nan  # the culm itself out of the index while it is tried
            found = index.meets(index.piece(culm, slots, transform, leaf_turn=placement.leaf_turn[culm]))
            index.union[culm] = keep
            trial = replace(final, culm_transform=np.where(np.arange(run.n_culms)[:, None, None] == culm, transform,
                                                           final.culm_transform))
            assert found == _brute_meets(trial, culm, slots), f"culm {culm} turned {spin:.1f}"
            answers.append(found)
    assert any(answers) and not all(answers)  # both answers were asked for
    assert index.proven > 0  # and pairs were settled at frames without their exact test, by a gap and the travel


def test_the_turns_found_do_not_depend_on_witnesses_or_probes(grown, monkeypatch):
    """Witnesses, probes and the first frame's runs of deepest pairs only choose which pairs are tested first:
    without them (every pair at every frame, the frame with the most pairs first) and with them at their most eager
    (runs of 1, 2, 4, ... pairs), the placement is the same."""
    import spica.plots.placement as placement_module

    run, azimuth, lean, first_spin, main_stem = grown["inputs"]
    found = {}
    probed = []
    real_deepest = placement_module._PlacedIndex._deepest

    def deepest(self, *args):
        probed.append(args[1])
        return real_deepest(self, *args)

    monkeypatch.setattr(placement_module._PlacedIndex, "_deepest", deepest)
    for name, witnesses, probes, deeper in (("plain", 0, 10**9, 4), ("eager", 64, 1, 2)):
        monkeypatch.setattr(placement_module, "WITNESSES", witnesses)
        monkeypatch.setattr(placement_module, "PROBES", probes)
        monkeypatch.setattr(placement_module, "DEEPER", deeper)
        probed.clear()
        found[name] = placement_module.place_culms(run, azimuth, lean, first_spin, main_stem)
        found[name + " probed"] = len(probed)
    assert found["plain probed"] == 0 and found["eager probed"] > 0
    for placement in (found["eager"], grown["placement"]):
        for field in ("turn", "transform", "organ_turn", "organ_kept", "leaf_turn", "leaf_kept", "culm_kept"):
            assert np.array_equal(getattr(placement, field), getattr(found["plain"], field)), field
        for field in ("turned", "blades_turned", "blades_dropped", "flag_leaves_dropped", "tillers_crowded_out",
                      "main_stems_crowded_out"):
            assert getattr(placement, field) == getattr(found["plain"], field), field
    assert found["plain"].turned > 0  # culms were turned: trials failed before one was free


_PLACED = ("turn", "transform", "organ_turn", "organ_kept", "leaf_turn", "leaf_kept", "culm_kept", "organ_shed")
_COUNTED = ("turned", "blades_turned", "blades_dropped", "blades_shed", "flag_leaves_dropped", "tillers_crowded_out",
            "main_stems_crowded_out")


@pytest.mark.skipif(not can_fork(), reason="no safe fork here")
def test_two_processes_place_the_plot_as_one_does(grown, monkeypatch):
    import spica.plots.placement as placement_module

    inputs = grown["inputs"]
    assert not halves_apart(inputs[0], placing_order(inputs[4])[1])  # a small plot: placed by one process
    monkeypatch.setattr(placement_module, "APART", 0.0)  # by two here
    alone = place_culms(*inputs, paired=False)
    paired = place_culms(*inputs, paired=True)
    for field in _PLACED:
        assert np.array_equal(getattr(paired, field), getattr(alone, field)), field
    for field in _COUNTED:
        assert getattr(paired, field) == getattr(alone, field), field
    assert alone.turned > 0 and alone.blades_turned > 0


def test_halves_stand_apart_when_the_culms_side_by_side_in_the_order_are_three_blade_reaches_apart(grown):
    run, main_stem = grown["inputs"][0], grown["inputs"][4]
    _, second = placing_order(main_stem)
    reach = max(np.hypot(m.pose_vertices[..., 0], m.pose_vertices[..., 1]).max() for m in run.culm_meshes)
    for shift, apart in ((2.9, False), (3.1, True)):  # every first-half base at 0, every second-half one at +y
        moved = run.culm_transform.copy()
        moved[:, :2, 3] = 0.0
        moved[second, 1, 3] = shift * reach
        assert halves_apart(replace(run, culm_transform=moved), second) == apart


def test_placing_order_halves_the_stands_order_and_alternates_the_halves():
    main_stem = np.random.default_rng(5).random(41) < 0.6
    items, second = placing_order(main_stem)
    assert np.array_equal(second, np.arange(41) >= 21)
    stems, leaves = items[items[:, 1] == 0, 0], items[items[:, 1] == 1, 0]
    assert sorted(stems) == sorted(leaves) == list(range(41))
    assert np.all(main_stem[stems[:main_stem.sum()]])  # the main stems first
    for part in (stems[:main_stem.sum()], stems[main_stem.sum():], leaves):
        for half in (False, True):  # each half in the stand's order
            assert np.all(np.diff(part[second[part] == half]) > 0)
        n = min(np.sum(second[part]), np.sum(~second[part]))
        assert np.all(second[part[:2 * n]] == np.tile([False, True], n))  # alternating


@pytest.mark.parametrize("delay", [2, 7])
@pytest.mark.parametrize("revised", [True, False])
def test_placements_made_ahead_and_told_late_are_the_ones_made_in_order(grown, late_partner, delay, revised):
    """The placement's decisions made ahead of their turn, told the other half's decisions late (a partner in
    this process that knows them all, in order): checked, made again or revised where they do not stand, they
    are the decisions of one process placing in order, and so is the index they leave."""
    run, azimuth, lean, first_spin, main_stem = grown["inputs"]
    items, second = placing_order(main_stem)
    owner = second[items[:, 0]].tolist()
    one = _Placer(run, azimuth, lean, first_spin, main_stem, items)
    alone, _ = decide_in_order(owner, one.decide, one.stands, one.redecide, one.undo, one.take, paired=False)
    ahead = _Placer(run, azimuth, lean, first_spin, main_stem, items)
    again = []
    redecide = ahead.redecide
    ahead.redecide = lambda *args: again.append(args[0]) or redecide(*args)
    decisions, _ = _decide_shared(len(owner), owner, False, late_partner(alone, owner, delay), ahead.decide,
                                  ahead.stands, ahead.redecide, ahead.undo, ahead.take, None,
                                  6, ahead.revise if revised else None)
    assert decisions == alone
    assert again  # some decisions made ahead did not stand
    for name in ("transform", "organ_turn", "organ_kept", "leaf_turn", "leaf_kept", "culm_kept", "organ_shed",
                 "slot_union", "slot_boxes"):
        assert np.array_equal(getattr(ahead.index, name), getattr(one.index, name), equal_nan=True), name


def _two_on_one_spot(grown):
    """The small plot's inputs with its second main stem sown on its first's spot, in its pose: (first, second,
    run, azimuth, lean, first_spin, main_stem)."""
    run, azimuth, lean, first_spin, main_stem = grown["inputs"]
    first, second = np.flatnonzero(main_stem)[:2]
    bases = run.culm_transform.copy()
    bases[second] = bases[first]
    azimuth, lean = azimuth.copy(), lean.copy()
    azimuth[second], lean[second] = azimuth[first], lean[first]
    return first, second, replace(run, culm_transform=bases), azimuth, lean, first_spin, main_stem


def test_a_main_stem_that_no_turn_frees_is_crowded_out_and_counted(grown):
    """Two main stems sown on one spot: every turn of the second about its base meets the first there, so it is
    crowded out as a tiller would be and counted on its own, and the culms kept meet no other culm at any frame
    (every kept culm's mesh, as the outputs write it, against the others', exact)."""
    first, second, moved, azimuth, lean, first_spin, main_stem = _two_on_one_spot(grown)
    placement = place_culms(moved, azimuth, lean, first_spin, main_stem, paired=False)
    assert grown["placement"].main_stems_crowded_out == 0
    assert placement.main_stems_crowded_out == 1 and not placement.culm_kept[second] and placement.culm_kept[first]
    placed = replace(moved, culm_transform=placement.transform, organ_turn=placement.organ_turn,
                     organ_kept=placement.organ_kept, leaf_turn=placement.leaf_turn, leaf_kept=placement.leaf_kept,
                     culm_kept=placement.culm_kept, organ_shed=placement.organ_shed)
    kept = np.flatnonzero(placement.culm_kept)
    for frame in range(placed.n_frames):
        points, faces, owner, count = [], [], [], 0
        for culm in kept:
            p, f = placed.culm_geometry(int(culm), frame)
            points.append(p), faces.append(f + count), owner.append(np.full(len(f), culm))
            count += len(p)
        found = intersecting_groups(np.concatenate(points), np.concatenate(faces), np.concatenate(owner),
                                    np.full(moved.n_culms, -1))
        assert len(found) == 0, (frame, found[:3])


def test_a_candidate_repeating_an_earlier_ones_pose_is_not_tested_again_and_the_placement_is_the_same(
        grown, monkeypatch):
    """The stem candidates repeat poses (leans clamped at upright, the wider set holding the first): each repeat is
    the same piece as its first, so it fails as that one did. On a main stem that no turn frees (two sown on one
    spot) every candidate is reached: skipping the repeats leaves the placement and its counts as testing every
    candidate finds them, with as many fewer trials as the stem has repeats."""
    import spica.plots.placement as placement_module

    first, second, moved, azimuth, lean, first_spin, main_stem = _two_on_one_spot(grown)

    placer = placement_module._Placer(moved, azimuth, lean, first_spin, main_stem,
                                      placement_module.placing_order(main_stem)[0])
    repeats = placer._stem_repeats(int(second))
    assert len(repeats) == placer._n_stem_trials(int(second)) and np.all(repeats <= np.arange(len(repeats)))
    repeated = np.flatnonzero(repeats < np.arange(len(repeats)))
    assert len(repeated) > 0
    for k in repeated[:: max(1, len(repeated) // 25)].tolist():
        a, b = placer._stem_trial(int(second), k), placer._stem_trial(int(second), int(repeats[k]))
        assert np.array_equal(a.transform, b.transform) and np.array_equal(a.slots, b.slots)
        assert np.array_equal(a.boxes, b.boxes)
    distinct = [placer._stem_pose(int(second), int(k)) for k in np.flatnonzero(repeats == np.arange(len(repeats)))]
    assert len(set(distinct)) == len(distinct)  # the firsts are all different poses

    trials = {}
    real_meets = placement_module._PlacedIndex.meets

    def counted(self, piece, **options):
        trials[mode] = trials.get(mode, 0) + (piece.culm == second)
        return real_meets(self, piece, **options)

    monkeypatch.setattr(placement_module._PlacedIndex, "meets", counted)
    found = {}
    for mode in ("skipped", "every"):
        if mode == "every":
            monkeypatch.setattr(placement_module._Placer, "_stem_repeats",
                                lambda self, culm: np.arange(self._n_stem_trials(culm)))
        found[mode] = place_culms(moved, azimuth, lean, first_spin, main_stem, paired=False)
    assert found["every"].main_stems_crowded_out == 1
    for field in _PLACED:
        assert np.array_equal(getattr(found["skipped"], field), getattr(found["every"], field)), field
    for field in _COUNTED:
        assert getattr(found["skipped"], field) == getattr(found["every"], field), field
    assert trials["every"] - trials["skipped"] == len(repeated)
    assert found["skipped"].tests < found["every"].tests
