"""intersecting_groups (spica.ccd): which groups (organs) intersect, without listing face pairs.

Oracles: the face-pair path (``intersecting_triangle_pairs`` mapped to group pairs, then filtered
by the same rule), and for near-degenerate and small-integer cases the exact rational
separating-axis test of :mod:`spica.ccd.exact` over every face pair.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from spica.ccd import intersecting_groups
from spica.ccd.exact import triangles_intersect
from spica.ccd.intersections import intersecting_triangle_pairs, triangle_pairs_intersect
from spica.collisions.contact import ANVIL, press_groups, presses


def old_path(vertices, faces, face_groups, group_parent, allowed=None):
    """Group pairs through the face pairs: what spica.collisions.contact._intersecting_pressing computes."""
    pairs = intersecting_triangle_pairs(vertices, faces, face_groups, group_parent)
    groups = np.sort(face_groups[pairs], axis=1) if len(pairs) else np.zeros((0, 2), dtype=np.int64)
    groups = groups[groups[:, 0] >= 0]
    if allowed is not None and allowed.ndim == 1:
        groups = groups[presses(allowed, groups[:, 0], groups[:, 1])]
    elif allowed is not None:
        groups = groups[allowed[groups[:, 0], groups[:, 1]] | allowed[groups[:, 1], groups[:, 0]]]
    return np.unique(groups, axis=0) if len(groups) else np.zeros((0, 2), dtype=np.int64)


def exact_oracle(vertices, faces, face_groups, group_parent):
    """Every face pair of different, non-attached groups (no shared vertex) in rational arithmetic."""
    found = set()
    for f in range(len(faces)):
        for g in range(f + 1, len(faces)):
            a, b = sorted((int(face_groups[f]), int(face_groups[g])))
            if a < 0 or a == b or group_parent[a] == b or group_parent[b] == a or (a, b) in found:
                continue
            if set(faces[f].tolist()) & set(faces[g].tolist()):
                continue
            first = [[Fraction(float(x)) for x in vertices[v]] for v in faces[f]]
            second = [[Fraction(float(x)) for x in vertices[v]] for v in faces[g]]
            if triangles_intersect(first, second):
                found.add((a, b))
    return sorted(found)


def random_scene(seed, n_groups=10, per_group=30, spread=0.35, shared=True):
    """Clusters of random triangles, a few sharing vertices inside a group and across two groups,
    a few faces with group -1; a parent-child pair."""
    rng = np.random.default_rng(seed)
    vertices, faces, groups = [], [], []
    centres = rng.uniform(0.0, 2.5, (n_groups, 3))
    for g in range(n_groups):
        for t in range(per_group):
            base = len(vertices)
            vertices.extend(centres[g] + rng.normal(0.0, spread, (3, 3)))
            if shared and t > 0 and t % 5 == 0:
                faces.append([base - 1, base, base + 1])  # shares a vertex with the previous face
            else:
                faces.append([base, base + 1, base + 2])
            groups.append(g if t % 11 else -1)
    faces = np.array(faces, dtype=np.int64)
    groups = np.array(groups, dtype=np.int64)
    if shared:  # a face of group 1 on a vertex of group 0: shared-vertex pairs are skipped, not counted
        faces[np.flatnonzero(groups == 1)[0], 0] = faces[np.flatnonzero(groups == 0)[0], 0]
    parent = np.full(n_groups, -1, dtype=np.int64)
    parent[3] = 2
    return np.array(vertices), faces, groups, parent


@pytest.mark.parametrize("seed", range(6))
@pytest.mark.parametrize("certify", [True, False])
def test_equals_the_face_pair_path_on_random_meshes(seed, certify):
    vertices, faces, groups, parent = random_scene(seed)
    want = old_path(vertices, faces, groups, parent)
    got, stats = intersecting_groups(vertices, faces, groups, parent, certify=certify, return_stats=True)
    assert got.dtype == np.int64 and got.shape[1] == 2
    assert np.array_equal(got, want)
    assert len(want) > 5 and stats["hits"] == len(want)  # the scenes do intersect
    labels = np.random.default_rng(seed).integers(-2, 3, len(parent))
    got = intersecting_groups(vertices, faces, groups, parent, allowed=labels, certify=certify)
    assert np.array_equal(got, old_path(vertices, faces, groups, parent, labels))
    matrix = np.random.default_rng(seed + 100).random((len(parent), len(parent))) < 0.3
    got = intersecting_groups(vertices, faces, groups, parent, allowed=matrix, certify=certify)
    assert np.array_equal(got, old_path(vertices, faces, groups, parent, matrix))


def test_separated_clusters_are_settled_by_a_plane():
    vertices, faces, groups, parent = random_scene(0, spread=0.1)
    got, stats = intersecting_groups(vertices, faces, groups, parent, return_stats=True)
    assert np.array_equal(got, old_path(vertices, faces, groups, parent))
    assert stats["separated"] > 0
    assert stats["group_pairs"] == stats["no_faces"] + stats["separated"] + stats["swept"]


def test_allowed_labels_follow_the_press_rule():
    """allowed=labels pairs exactly what spica.collisions.contact.presses presses (equal non-negative, or the anvil)."""
    k = 7
    labels = np.array([ANVIL, 0, 0, 1, -1, 1, ANVIL])
    # one triangle per group in a vertical plane through the z axis, all crossing it on [-1/2, 1/2]
    angles = np.linspace(0.0, np.pi, k, endpoint=False)
    vertices = np.concatenate([[[np.cos(a), np.sin(a), -1.0], [np.cos(a), np.sin(a), 1.0],
                                [-np.cos(a), -np.sin(a), 0.0]] for a in angles])
    faces = np.arange(3 * k).reshape(k, 3)
    groups = np.arange(k)
    parent = np.full(k, -1)
    every = intersecting_groups(vertices, faces, groups, parent)
    assert len(every) == k * (k - 1) // 2
    got = intersecting_groups(vertices, faces, groups, parent, allowed=labels)
    a, b = np.triu_indices(k, 1)
    want = np.stack([a, b], axis=1)[presses(labels, a, b)]
    assert np.array_equal(got, want)
    assert [0, 6] not in got.tolist()  # two anvils never press
    parent[2] = 1
    got = intersecting_groups(vertices, faces, groups, parent, allowed=labels)
    assert [1, 2] not in got.tolist()


def test_bad_arguments():
    vertices, faces, groups, parent = random_scene(1, n_groups=4, per_group=5)
    with pytest.raises(ValueError):
        intersecting_groups(vertices, faces, groups, parent, allowed=np.zeros(3, dtype=np.int64))
    with pytest.raises(ValueError):
        intersecting_groups(vertices, faces, groups, parent[:2])
    assert intersecting_groups(vertices, faces[:0], groups[:0], parent).shape == (0, 2)


# ---------------------------------------------------------------------------------------------
# near-degenerate cases, against the exact oracle
# ---------------------------------------------------------------------------------------------

def _scene_with(first, second, clutter=True):
    """Groups 0 and 1 made of one critical triangle each, plus (clutter) a few triangles of each
    group away from the contact, so the group boxes are large and the early exit has work."""
    vertices = [np.asarray(first, dtype=np.float64), np.asarray(second, dtype=np.float64)]
    groups = [0, 1]
    if clutter:
        rng = np.random.default_rng(3)
        for g, offset in ((0, -3.0), (1, 3.0)):
            for _ in range(6):
                vertices.append(rng.normal(0.0, 0.2, (3, 3)) + [offset, 0.0, 0.0])
                groups.append(g)
    vertices = np.concatenate(vertices)
    faces = np.arange(len(vertices)).reshape(-1, 3)
    return vertices, faces, np.array(groups), np.full(2, -1, dtype=np.int64)


TRIANGLE = [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]]
CASES = {
    "vertex on the face": [[0.25, 0.25, 0.0], [0.3, 0.2, 1.0], [0.1, 0.4, 0.7]],
    "vertex on a vertex": [[1.0, 0.0, 0.0], [2.0, 0.5, 0.3], [2.0, -0.5, 0.4]],
    "vertex on an edge": [[0.5, 0.5, 0.0], [1.0, 1.0, 0.5], [1.2, 0.9, -0.5]],
    "edge crossing an edge": [[0.5, -0.5, 0.0], [0.5, 0.5, 0.0], [0.5, 0.0, 1.0]],
    "coplanar overlapping": [[0.2, 0.2, 0.0], [1.2, 0.2, 0.0], [0.2, 1.2, 0.0]],
    "coplanar sharing an edge segment": [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [1.0, 1.0, 0.0]],
    "coplanar apart": [[0.6, 0.6, 0.0], [1.6, 0.6, 0.0], [0.6, 1.6, 0.0]],
    "gap 1e-12 above": [[0.25, 0.25, 1e-12], [0.3, 0.2, 1.0], [0.1, 0.4, 0.7]],
    "gap 1e-12 beside": [[1e-12 + 0.5, 0.5 + 1e-12, 0.0], [1.5, 1.5, 0.3], [1.5, 1.2, -0.3]],
    "through by 1e-12": [[0.25, 0.25, -1e-12], [0.3, 0.2, 1.0], [0.1, 0.4, 0.7]],
    "parallel 1e-12 apart": [[0.0, 0.0, 1e-12], [1.0, 0.0, 1e-12], [0.0, 1.0, 1e-12]],
    "tenth-scaled touching": [[0.1, 0.2, 0.0], [0.3, 0.1, 0.7], [0.2, 0.3, 0.9]],
}


@pytest.mark.parametrize("name", sorted(CASES))
@pytest.mark.parametrize("clutter", [False, True])
@pytest.mark.parametrize("certify", [True, False])
def test_near_degenerate_contacts_agree_with_the_exact_oracle(name, clutter, certify):
    vertices, faces, groups, parent = _scene_with(TRIANGLE, CASES[name], clutter)
    want = exact_oracle(vertices, faces, groups, parent)
    got = intersecting_groups(vertices, faces, groups, parent, certify=certify)
    assert got.tolist() == [list(p) for p in want], name
    assert np.array_equal(got, old_path(vertices, faces, groups, parent)), name


def test_expected_answers_of_the_near_degenerate_cases():
    """The oracle itself on the cases (so the cases test what their names say)."""
    apart = {"coplanar apart", "gap 1e-12 above", "gap 1e-12 beside", "parallel 1e-12 apart"}
    for name, second in CASES.items():
        vertices, faces, groups, parent = _scene_with(TRIANGLE, second, clutter=False)
        assert (exact_oracle(vertices, faces, groups, parent) == []) == (name in apart), name


def test_an_uncertain_touch_after_sure_misses_is_decided_exactly():
    """The only contact of the two groups is a touch the float filter cannot decide (coordinates that
    round); many face pairs of the same group pair are sure misses; the exact fallback must find it."""
    plane = np.array([[0.0, 0.0, 0.0], [6.0, 0.0, 2.0], [0.0, 6.0, 2.0]]) * 0.1  # z = (x + y) / 3
    touching = np.array([[3.0, 1.0, 4.0 / 3.0], [3.0, 1.0, 8.0], [1.0, 2.0, 7.0]]) * 0.1
    fan = []
    for i in range(20):  # thin triangles of group 1 0.05 above the plane: close, surely apart
        x, y = 0.02 + 0.02 * i, 0.05
        z = (x + y) / 3.0 + 0.05
        fan.append([[x, y, z], [x + 0.03, y, z + 0.01], [x, y + 0.04, z + 0.3]])
    vertices = np.concatenate([plane, np.concatenate(fan), touching])
    faces = np.arange(len(vertices)).reshape(-1, 3)
    groups = np.array([0] + [1] * len(fan) + [1])
    parent = np.full(2, -1, dtype=np.int64)
    _, uncertain = triangle_pairs_intersect(vertices, faces, [[0, len(faces) - 1]], return_uncertain=True)
    assert uncertain[0]
    assert exact_oracle(vertices, faces, groups, parent) == [(0, 1)]
    for certify in (True, False):
        got, stats = intersecting_groups(vertices, faces, groups, parent, certify=certify, return_stats=True)
        assert got.tolist() == [[0, 1]]
        assert stats["exact"] == 1 and stats["swept"] == 1
    vertices[-3:, 2] += 1e-12  # lift the touching triangle: now apart
    assert exact_oracle(vertices, faces, groups, parent) == []
    for certify in (True, False):
        assert intersecting_groups(vertices, faces, groups, parent, certify=certify).shape == (0, 2)


coordinate = st.integers(-3, 3)
point = st.tuples(coordinate, coordinate, coordinate)
triangle = st.tuples(point, point, point).filter(
    lambda t: any(np.cross(np.subtract(t[1], t[0]), np.subtract(t[2], t[0]))))  # non-degenerate


@settings(max_examples=60)
@given(triangles=st.lists(st.tuples(triangle, st.integers(0, 3)), min_size=2, max_size=7),
       scale=st.sampled_from([1.0, 0.1, 1.0 / 3.0]), certify=st.booleans())
def test_small_integer_meshes_match_the_exact_oracle(triangles, scale, certify):
    """Small-integer triangles touch, share edges and lie coplanar all the time; scaled by 0.1 or 1/3 the
    coordinates round, so the float filter meets uncertain cases."""
    vertices = np.array([p for t, _ in triangles for p in t], dtype=np.float64) * scale
    faces = np.arange(len(vertices)).reshape(-1, 3)
    groups = np.array([g for _, g in triangles], dtype=np.int64)
    parent = np.array([-1, 0, -1, -1], dtype=np.int64)
    got = intersecting_groups(vertices, faces, groups, parent, certify=certify)
    assert got.tolist() == [list(p) for p in exact_oracle(vertices, faces, groups, parent)]
    assert np.array_equal(got, old_path(vertices, faces, groups, parent))


# ---------------------------------------------------------------------------------------------
# the ear
# ---------------------------------------------------------------------------------------------

@pytest.fixture(scope="module")
def ear():
    from spica.pipeline.ear import grow

    return grow(frames=6, quality="draft")


def _pressing_faces(run, frame):
    """Faces, face organs and press groups as spica.collisions.contact.press_contacts selects them."""
    spikelets = np.array([e.get("spikelet", -1) for e in run.organ_extras], dtype=np.int64)
    labels = press_groups(run.organ_type, spikelets)
    faces = np.asarray(run.faces, dtype=np.int64)
    face_organ = np.asarray(run.vertex_organ, dtype=np.int64)[faces[:, 0]]
    chosen = ((labels >= 0) | (labels == ANVIL))[face_organ] & run.present[frame][face_organ]
    return faces[chosen], face_organ[chosen], labels


@pytest.mark.parametrize("frame", [0, 3, 5])
def test_equals_the_face_pair_path_on_ear_frames(ear, frame):
    parent = np.asarray(ear.organ_parent, dtype=np.int64)
    faces, face_organ, labels = _pressing_faces(ear, frame)
    vertices = np.asarray(ear.vertices[frame], dtype=np.float64)
    organ = np.asarray(ear.vertex_organ)
    # as grown (pressed: no pressing pair left), and with every organ inflated by 6 % about its
    # centroid (many pairs pressing into each other, as the pressing stage meets them)
    centroids = np.array([vertices[organ == o].mean(axis=0) if np.any(organ == o) else np.zeros(3)
                          for o in range(len(parent))])
    inflated = centroids[organ] + 1.06 * (vertices - centroids[organ])
    for points in (vertices, inflated):
        for allowed in (None, labels):
            want = old_path(points, faces, face_organ, parent, allowed)
            got = intersecting_groups(points, faces, face_organ, parent, allowed=allowed)
            assert np.array_equal(got, want)
    assert len(intersecting_groups(vertices, faces, face_organ, parent, allowed=labels)) == 0
    assert len(intersecting_groups(inflated, faces, face_organ, parent, allowed=labels)) > 10
    # all faces (awns, leaf, peduncle too), every pair
    faces_all = np.asarray(ear.faces, dtype=np.int64)
    present = ear.present[frame][organ[faces_all[:, 0]]]
    faces_all = faces_all[present]
    groups_all = organ[faces_all[:, 0]].astype(np.int64)
    assert np.array_equal(intersecting_groups(inflated, faces_all, groups_all, parent),
                          old_path(inflated, faces_all, groups_all, parent))


def test_deterministic(ear):
    faces, face_organ, labels = _pressing_faces(ear, 5)
    parent = np.asarray(ear.organ_parent, dtype=np.int64)
    points = np.asarray(ear.vertices[5], dtype=np.float64) * 1.0001
    first = intersecting_groups(points, faces, face_organ, parent, allowed=labels)
    second = intersecting_groups(points.copy(), faces.copy(), face_organ.copy(), parent, allowed=labels)
    assert first.tobytes() == second.tobytes()


# ---------------------------------------------------------------------------------------------
# hints and witnesses
# ---------------------------------------------------------------------------------------------

@pytest.mark.parametrize("seed", range(6))
def test_enough_gives_the_first_intersecting_pairs_and_stops_there(seed):
    """``enough=n``: the first n (or more) of the full answer, in its order, with their witnesses; fewer pairs
    examined; nothing when nothing meets (the scene's groups drawn apart)."""
    vertices, faces, groups, parent = random_scene(seed)
    want, stats_all = intersecting_groups(vertices, faces, groups, parent, return_stats=True)
    for enough in (1, 3):
        got, witnesses, stats = intersecting_groups(vertices, faces, groups, parent, enough=enough,
                                                    return_witnesses=True, return_stats=True)
        assert enough <= len(got) < len(want) and np.array_equal(got, want[:len(got)])
        _assert_witnesses(vertices, faces, groups, got, witnesses)
        assert stats["swept"] + stats["separated"] + stats["no_faces"] < stats_all["swept"] + stats_all["separated"] \
            + stats_all["no_faces"]
    vertices, faces, groups, parent = random_scene(seed, shared=False)  # every face its own three vertices
    shifted = vertices.copy()
    for f, g in zip(faces.tolist(), groups.tolist()):
        shifted[f] = vertices[f] + 100.0 * (g + 1)  # every group (and the faces of none) far from every other
    assert len(intersecting_groups(vertices, faces, groups, parent, enough=1)) >= 1
    assert len(intersecting_groups(shifted, faces, groups, parent, enough=1)) == 0


def _assert_witnesses(vertices, faces, groups, pairs, witnesses):
    """Each witness is a face of g and a face of h that intersect (exact oracle)."""
    assert witnesses.dtype == np.int64 and witnesses.shape == pairs.shape
    for (g, h), (f, e) in zip(pairs.tolist(), witnesses.tolist()):
        assert groups[f] == g and groups[e] == h
        first = [[Fraction(float(x)) for x in vertices[v]] for v in faces[f]]
        second = [[Fraction(float(x)) for x in vertices[v]] for v in faces[e]]
        assert triangles_intersect(first, second)


@pytest.mark.parametrize("seed", range(6))
def test_hints_change_nothing_but_the_work(seed):
    """Any hints (the witnesses themselves, random face pairs, pairs of one group, reversed pairs)
    give the same pairs; the witnesses returned prove each pair; a hint that intersects settles its pair."""
    vertices, faces, groups, parent = random_scene(seed)
    want, witnesses, stats_plain = intersecting_groups(vertices, faces, groups, parent, return_witnesses=True,
                                                       return_stats=True)
    assert stats_plain["hinted"] == 0 and np.array_equal(want, old_path(vertices, faces, groups, parent))
    _assert_witnesses(vertices, faces, groups, want, witnesses)
    rng = np.random.default_rng(seed)
    for hints in (witnesses, witnesses[:, ::-1], rng.integers(0, len(faces), (200, 2)),
                  np.concatenate([rng.integers(0, len(faces), (50, 2)), witnesses[::2]]),
                  np.zeros((0, 2), dtype=np.int64)):
        got, found, stats = intersecting_groups(vertices, faces, groups, parent, hints=hints,
                                                return_witnesses=True, return_stats=True)
        assert np.array_equal(got, want)
        _assert_witnesses(vertices, faces, groups, got, found)
        for certify in (True, False):
            assert np.array_equal(intersecting_groups(vertices, faces, groups, parent, hints=hints,
                                                      certify=certify), want)
    plain = stats_plain
    got, found, stats = intersecting_groups(vertices, faces, groups, parent, hints=witnesses, return_witnesses=True,
                                            return_stats=True)
    # every intersecting pair settled by its own witness, none of them swept (a hit is always swept without)
    assert stats["hinted"] == stats["hits"] == len(want) and stats["swept"] == plain["swept"] - len(want)
    assert np.array_equal(found, witnesses)


def test_hints_out_of_range_are_refused():
    vertices, faces, groups, parent = random_scene(0)
    with pytest.raises(ValueError, match="hints"):
        intersecting_groups(vertices, faces, groups, parent, hints=[[0, len(faces)]])
    with pytest.raises(ValueError, match="hints"):
        intersecting_groups(vertices, faces, groups, parent, hints=[[-1, 0]])


def _separates_exactly(direction, vertices, faces, face_groups, g, h):
    """Whether direction . a < direction . b for every vertex a of g's faces and b of h's that meet the
    intersection of the two groups' boxes (only they can meet), in rational arithmetic."""
    corners = vertices[faces]  # (m, 3, 3)
    lower, upper = corners.min(axis=1), corners.max(axis=1)
    meet_lower = np.maximum(lower[face_groups == g].min(axis=0), lower[face_groups == h].min(axis=0))
    meet_upper = np.minimum(upper[face_groups == g].max(axis=0), upper[face_groups == h].max(axis=0))
    meets = np.all((lower <= meet_upper) & (upper >= meet_lower), axis=1)
    exact = [Fraction(float(x)) for x in direction]

    def values(group):
        points = np.unique(faces[(face_groups == group) & meets].ravel())
        return [sum(d * Fraction(float(x)) for d, x in zip(exact, vertices[v])) for v in points]

    first, second = values(g), values(h)
    return not first or not second or max(first) < min(second)


@pytest.mark.parametrize("seed", range(6))
def test_separating_directions_change_nothing_but_the_work(seed):
    """Whatever the directions array holds (nothing, garbage, zeros, infinities, its own last
    answers, another scene's) the pairs and witnesses are the same; each direction kept proves its
    pair apart, exactly."""
    vertices, faces, groups, parent = random_scene(seed)
    k = len(parent)
    want, witnesses = intersecting_groups(vertices, faces, groups, parent, return_witnesses=True)
    rng = np.random.default_rng(seed)
    directions = np.full((k, k, 3), np.nan)
    starts = {"nothing": None, "garbage": rng.normal(size=(k, k, 3)), "zeros": np.zeros((k, k, 3)),
              "infinities": np.full((k, k, 3), np.inf), "kept": None, "other scene": None}
    for start, values in starts.items():
        if values is not None:
            directions[:] = values
        elif start == "other scene":
            intersecting_groups(*random_scene(seed + 100), directions=directions)
        got, found, stats = intersecting_groups(vertices, faces, groups, parent, directions=directions,
                                                return_witnesses=True, return_stats=True)
        assert np.array_equal(got, want) and np.array_equal(found, witnesses)
        if start == "nothing":
            kept = np.argwhere(np.isfinite(directions).all(axis=2))
            assert len(kept) == stats["separated"] > 0 and (kept[:, 0] < kept[:, 1]).all()
            apart = {tuple(p) for p in want.tolist()}
            for g, h in kept:
                assert (g, h) not in apart
                assert _separates_exactly(directions[g, h], vertices, faces, groups, g, h), (g, h)


def test_directions_of_the_wrong_shape_or_type_are_refused():
    vertices, faces, groups, parent = random_scene(0)
    k = len(parent)
    for bad in (np.zeros((k, k, 2)), np.zeros((k, k, 3), dtype=np.float32), np.zeros((k + 1, k + 1, 3)),
                np.zeros((k, k, 3))[:, :, ::-1], [[[0.0] * 3] * k] * k):
        with pytest.raises(ValueError, match="directions"):
            intersecting_groups(vertices, faces, groups, parent, directions=bad)
        with pytest.raises(ValueError, match="directions"):  # with no pair to examine too
            intersecting_groups(vertices, faces, np.zeros(len(faces), dtype=np.int64), parent, directions=bad)


def test_pressing_with_the_last_frames_witnesses_is_pressing_without(ear):
    """press_contacts with hints from another frame gives the same frame; its witnesses intersect."""
    from spica.collisions.contact import press_contacts

    spikelets = np.array([e.get("spikelet", -1) for e in ear.organ_extras], dtype=np.int64)
    labels = press_groups(ear.organ_type, spikelets)
    parent = np.asarray(ear.organ_parent, dtype=np.int64)
    organ = np.asarray(ear.vertex_organ, dtype=np.int64)
    faces = np.asarray(ear.faces, dtype=np.int64)

    def inflated(frame):  # pressing pairs pushed into each other, as the pressing stage meets them
        vertices = np.asarray(ear.vertices[frame], dtype=np.float64)
        centroids = np.array([vertices[organ == o].mean(axis=0) if np.any(organ == o) else np.zeros(3)
                              for o in range(len(parent))])
        return centroids[organ] + 1.06 * (vertices - centroids[organ])

    _, _, _, witnesses = press_contacts(inflated(4), faces, organ, labels, 0.02, parent=parent,
                                        present=ear.present[4], return_witnesses=True)
    assert len(witnesses) > 10
    plain = press_contacts(inflated(5), faces, organ, labels, 0.02, parent=parent, present=ear.present[5])
    hinted = press_contacts(inflated(5), faces, organ, labels, 0.02, parent=parent, present=ear.present[5],
                            hints=witnesses, return_witnesses=True)
    assert hinted[0].tobytes() == plain[0].tobytes() and hinted[1:3] == plain[1:3]
    own = hinted[3]
    face_organ = organ[faces[:, 0]]
    pairs = np.sort(face_organ[own], axis=1)
    assert len(np.unique(pairs, axis=0)) == len(own) and presses(labels, pairs[:, 0], pairs[:, 1]).all()
