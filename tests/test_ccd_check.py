"""Static triangle intersection (against an exact rational SAT test), organs that cross themselves, and
`spica check` reports."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from spica.ccd.check import check_arrays
from spica.commands.check import check_frames
from spica.ccd.exact import triangles_intersect
from spica.ccd.intersections import intersecting_triangle_pairs, self_intersecting_faces, triangle_pairs_intersect
from spica.errors import InputError


def _area_is_zero(t):
    a, b, c = (np.array(p, dtype=object) for p in t)
    n = np.cross(b - a, c - a)
    return not any(n)


def _exact(t1, t2):
    return triangles_intersect([[Fraction(int(x)) for x in p] for p in t1], [[Fraction(int(x)) for x in p] for p in t2])


@settings(max_examples=400)
@given(st.lists(st.integers(-3, 3), min_size=18, max_size=18), st.integers(0, 3))
def test_static_test_equals_exact_on_small_integers(values, flatten):
    points = np.array(values, dtype=np.float64).reshape(6, 3)
    if flatten:  # coplanar and touching cases: put both triangles (or one) in a coordinate plane
        points[: 3 if flatten == 1 else 6, flatten - 1] = 0.0
    t1, t2 = points[:3], points[3:]
    if _area_is_zero(t1.astype(int)) or _area_is_zero(t2.astype(int)):
        return
    hit = triangle_pairs_intersect(points, np.array([[0, 1, 2], [3, 4, 5]]), np.array([[0, 1]]))
    assert hit[0] == _exact(t1, t2)


def test_float_filter_decides_generic_cases_without_the_exact_path():
    rng = np.random.default_rng(2)
    vertices = rng.uniform(-1, 1, size=(600, 3))
    faces = np.arange(600).reshape(-1, 3)
    pairs = np.stack(np.triu_indices(200, 1), axis=1)[::7]
    hit, uncertain = triangle_pairs_intersect(vertices, faces, pairs, return_uncertain=True)
    assert uncertain.sum() == 0 and 0 < hit.sum() < len(pairs)
    for k in range(0, len(pairs), 25):
        first = [[Fraction(float(x)) for x in vertices[v]] for v in faces[pairs[k, 0]]]
        second = [[Fraction(float(x)) for x in vertices[v]] for v in faces[pairs[k, 1]]]
        assert hit[k] == triangles_intersect(first, second)


def test_touching_cases():
    faces = np.array([[0, 1, 2], [3, 4, 5]])
    base = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0.0]])
    cases = {
        "vertex on face": (np.array([[0.25, 0.25, 0], [1, 1, 1], [0, 1, 1.0]]), True),
        "edge on edge, coplanar": (np.array([[1, 0, 0], [0, 1, 0], [1, 1, 0.0]]), True),
        "coplanar apart": (np.array([[1, 1, 0], [2, 1, 0], [1, 2, 0.0]]), False),
        "coplanar inside": (np.array([[0.1, 0.1, 0], [0.3, 0.1, 0], [0.1, 0.3, 0.0]]), True),
        "above": (np.array([[0, 0, 0.01], [1, 0, 0.01], [0, 1, 0.01]]), False),
        "crossing": (np.array([[0.2, 0.2, -1], [0.2, 0.2, 1], [2, 2, 0.5]]), True),
    }
    for name, (other, expected) in cases.items():
        vertices = np.concatenate([base, other])
        assert triangle_pairs_intersect(vertices, faces, [[0, 1]])[0] == expected, name


def _tetrahedron(centre, size=1.0):
    corners = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1.0]]) * size / 2 + centre
    faces = np.array([[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]])
    return corners, faces


def _scene(offsets, parent, present):
    """Tetrahedra organs; offsets (T, k, 3) move them per frame."""
    k = offsets.shape[1]
    vertices, faces, organ = [], [], []
    for i in range(k):
        corners, f = _tetrahedron(np.zeros(3))
        faces.append(f + 4 * i)
        vertices.append(corners)
        organ += [i] * 4
    base = np.concatenate(vertices)
    frames = np.stack([base + np.repeat(offsets[t], 4, axis=0) for t in range(len(offsets))]).astype(np.float32)
    return dict(vertices=frames, faces=np.concatenate(faces).astype(np.int32), vertex_organ=np.array(organ, np.int32),
                organ_name=np.array([f"floret.{i}" for i in range(k)]), organ_parent=np.array(parent, np.int32),
                present=np.array(present, bool), organ_type=np.array(["floret"] * k), **_clock(len(offsets)))


def _clock(n_frames):
    """The per-frame arrays an ``ear_frames.npz`` holds besides the geometry."""
    return dict(thermal_time=np.arange(n_frames, dtype=np.float64) * 10.0,
                zadoks=np.linspace(59.0, 92.0, n_frames))


def test_check_reports_intersecting_organs_per_frame(tmp_path):
    # frame 0 apart; frame 1: 0 and 1 overlap; 2 overlaps its parent 3 (skipped) all along;
    # frame 2: 0 overlaps 4, but 4 is absent then
    offsets = np.zeros((3, 5, 3))
    offsets[:, 0] = [0, 0, 0]
    offsets[:, 1] = [[3, 0, 0], [0.5, 0, 0], [3, 0, 0]]
    offsets[:, 2] = [0, 6, 0]
    offsets[:, 3] = [0.3, 6, 0]
    offsets[:, 4] = [[0, -6, 0], [0, -6, 0], [0.2, 0.1, 0]]
    present = np.ones((3, 5), bool)
    present[2, 4] = False
    data = _scene(offsets, [-1, -1, 3, -1, -1], present)
    path = tmp_path / "ear_frames.npz"
    np.savez(path, **data)
    report = check_frames(path)
    assert not report.ok
    assert [f.frame for f in report.frames] == [1]
    assert report.frames[0].organ_pairs.tolist() == [[0, 1]]
    text = report.format()
    assert "frame 1: floret.0 intersects floret.1" in text and "floret.2" not in text
    # the same organ 4, present in frame 2, is reported
    present[2, 4] = True
    arrays = _scene(offsets, [-1, -1, 3, -1, -1], present)
    report = check_arrays(**{k: arrays[k] for k in ("vertices", "faces", "vertex_organ", "organ_name", "organ_parent", "present")})
    assert [(f.frame, f.organ_pairs.tolist()) for f in report.frames] == [(1, [[0, 1]]), (2, [[0, 4]])]


def test_check_clean_file(tmp_path):
    offsets = np.zeros((2, 3, 3))
    offsets[:, 1] = [3, 0, 0]
    offsets[:, 2] = [[0, 3, 0], [0, 1.2, 0]]  # close (0.2 apart), not touching
    path = tmp_path / "ear_frames.npz"
    np.savez(path, **_scene(offsets, [-1, -1, -1], np.ones((2, 3), bool)))
    report = check_frames(path, self_test=False)
    assert report.ok and report.format().endswith("no intersecting organs in 2 frames")
    report = check_frames(path)
    assert report.ok and report.format().endswith("no intersecting organs in 2 frames, none crosses itself")


def test_intersecting_pairs_equal_exhaustive_search():
    rng = np.random.default_rng(4)
    centres = rng.uniform(-2, 2, size=(300, 1, 3))
    vertices = (centres + 0.3 * rng.standard_normal((300, 3, 3))).reshape(-1, 3)
    faces = np.arange(900).reshape(-1, 3)
    groups = np.arange(300) // 3
    parent = np.where(np.arange(100) % 2 == 1, np.arange(100) - 1, -1)
    got = intersecting_triangle_pairs(vertices, faces, groups, parent)
    pairs = np.stack(np.triu_indices(300, 1), axis=1)
    related = (groups[pairs[:, 0]] == groups[pairs[:, 1]]) | (parent[groups[pairs[:, 0]]] == groups[pairs[:, 1]]) \
        | (parent[groups[pairs[:, 1]]] == groups[pairs[:, 0]])
    pairs = pairs[~related]
    want = pairs[triangle_pairs_intersect(vertices, faces, pairs)]
    assert got.tolist() == want.tolist() and len(want) > 10


@pytest.mark.parametrize("drop, bad, message", [
    ("present", None, "present"),
    (None, ("faces", np.zeros((2, 4), np.int32)), "faces"),
    (None, ("vertices", np.zeros((2, 3), np.float32)), "vertices"),
    (None, ("vertex_organ", np.full(12, 9, np.int32)), "vertex_organ"),
    (None, ("organ_parent", np.array([5, -1, -1], np.int32)), "organ_parent"),
])
def test_bad_files_raise_input_error(tmp_path, drop, bad, message):
    offsets = np.zeros((2, 3, 3))
    data = _scene(offsets, [-1, -1, -1], np.ones((2, 3), bool))
    if drop:
        del data[drop]
    if bad:
        data[bad[0]] = bad[1]
    path = tmp_path / "ear_frames.npz"
    np.savez(path, **data)
    with pytest.raises(InputError, match=message) as error:
        check_frames(path)
    assert str(path) in str(error.value)


def test_missing_and_unreadable_files(tmp_path):
    with pytest.raises(InputError, match="no such file"):
        check_frames(tmp_path / "nope.npz")
    junk = tmp_path / "junk.npz"
    junk.write_text("not a zip")
    with pytest.raises(InputError, match="junk.npz"):
        check_frames(junk)


# ---------------------------------------------------------------------------------------------
# Organs that cross themselves
# ---------------------------------------------------------------------------------------------

def _self_pairs(vertices, faces):
    """Crossing face pairs of one organ made of ``faces`` (spica's exact self-test)."""
    faces = np.asarray(faces, dtype=np.int64)
    rows = self_intersecting_faces(np.asarray(vertices, dtype=np.float64), faces, np.zeros(len(faces), np.int64), 1)
    return rows[:, 1:].tolist()


def _ipctk_folds(vertices, faces):
    import ipctk

    faces = np.asfortranarray(faces, dtype=np.int32)
    points = np.asfortranarray(vertices, dtype=np.float64)
    mesh = ipctk.CollisionMesh(points, np.asfortranarray(ipctk.edges(faces), dtype=np.int32), faces)
    return bool(ipctk.has_intersections(mesh, points))


def test_triangles_on_one_edge_cross_only_when_folded_flat_onto_each_other():
    u, w = [0, 0, 0], [1, 0, 0]
    cases = {  # the fourth corner y of (u, w, y) beside (u, w, x = (0.5, 1, 0))
        "flat, across the edge": ([0.5, -1, 0], False),
        "bent 90 degrees": ([0.5, 0, 1], False),
        "nearly folded, not flat": ([0.5, 1, 1e-9], False),
        "folded flat onto it": ([0.3, 0.5, 0], True),
        "folded flat, reaching past it": ([0.5, 2, 0], True),
    }
    for name, (y, expected) in cases.items():
        vertices = np.array([u, w, [0.5, 1, 0], y], dtype=np.float64)
        assert bool(_self_pairs(vertices, [[0, 1, 2], [0, 1, 3]])) == expected, name


def test_triangles_on_one_vertex_cross_when_they_meet_beyond_it():
    v = [0, 0, 0]
    first = [[2, -1, 0], [2, 1, 0]]
    cases = {  # the other two corners of the second triangle on v, whether they cross, whether ipctk sees it
        "through each other": ([[2, 0, -1], [2, 0, 1]], True),
        "touching at the vertex only": ([[-2, 0, -1], [-2, 0, 1]], False),
        "beside it in its plane": ([[2, 1.5, 0], [1, 3, 0]], False),
        "overlapping in its plane": ([[2, 0.5, 0], [1, 3, 0]], True),
        "shorter, inside it": ([[1, -0.2, 0], [1, 0.2, 0]], True),
    }
    for name, (others, expected) in cases.items():
        vertices = np.array([v, *first, *others], dtype=np.float64)
        faces = [[0, 1, 2], [0, 3, 4]]
        assert bool(_self_pairs(vertices, faces)) == expected, name
        if name in ("through each other", "touching at the vertex only"):  # not coplanar: ipctk agrees
            assert _ipctk_folds(vertices, faces) == expected, name


@settings(max_examples=300)
@given(st.lists(st.integers(-2, 2), min_size=18, max_size=18), st.lists(st.integers(0, 5), min_size=12, max_size=12))
def test_self_test_float_filter_equals_exact_on_small_integers(values, corners):
    """Triangles over six integer points (shared corners, coplanar and degenerate cases galore): the
    float filter with its exact fallback equals the exact rational answer for every pair."""
    from spica.ccd.intersections import _self_pair_exact

    vertices = np.array(values, dtype=np.float64).reshape(6, 3)
    faces = np.array(corners, dtype=np.int64).reshape(4, 3)
    faces = faces[[len(set(f)) == 3 and not _area_is_zero(vertices[f]) for f in faces.tolist()]]
    got = _self_pairs(vertices, faces)
    want = [[a, b] for a in range(len(faces)) for b in range(a + 1, len(faces))
            if _self_pair_exact(vertices, faces, a, b)]
    assert got == want


def _folding_scene():
    """Two icosphere organs (floret.0, floret.1) 3 apart over 3 frames; at frame 1 a vertex of
    floret.1 is pushed through to the far side of it: it folds through itself, alone."""
    import trimesh

    sphere = trimesh.creation.icosphere(subdivisions=2)
    base = np.asarray(sphere.vertices)
    n = len(base)
    frames = np.stack([np.concatenate([base, base + [3.0, 0, 0]])] * 3)
    frames[1, n] = [3.0, 0, 0] - 1.5 * base[0]
    faces = np.concatenate([sphere.faces, sphere.faces + n]).astype(np.int32)
    return dict(vertices=frames.astype(np.float32), faces=faces, vertex_organ=np.repeat([0, 1], n).astype(np.int32),
                organ_name=np.array(["floret.0", "floret.1"]), organ_parent=np.array([-1, -1], np.int32),
                present=np.ones((3, 2), bool), organ_type=np.array(["floret", "floret"]), **_clock(3))


def test_check_self_names_an_organ_that_folds_through_itself(tmp_path, capsys):
    """``spica check`` (``--self`` is the default) names the folded organ and its frame and exits 1;
    ``spica check --no-self`` tests pairs only, and the pair is apart."""
    from spica.cli import main

    data = _folding_scene()
    assert _ipctk_folds(data["vertices"][1][data["vertex_organ"] == 1], data["faces"][len(data["faces"]) // 2:] -
                        len(data["vertices"][1]) // 2)
    path = tmp_path / "ear_frames.npz"
    np.savez(path, **data)
    assert check_frames(path, self_test=False).ok
    assert main(["check", "--no-self", str(path)]) == 0
    report = check_frames(path)
    assert not report.ok
    assert [(f.frame, f.self_crossing.tolist(), f.organ_pairs.tolist()) for f in report.frames] == [(1, [1], [])]
    assert report.frames[0].self_triangle_pairs[0] > 0
    assert "frame 1: floret.1 crosses itself" in report.format() and "floret.0" not in report.format()
    for flags in ([], ["--self"]):
        capsys.readouterr()
        assert main(["check", *flags, str(path)]) == 1
    out = capsys.readouterr().out
    assert "frame 1: floret.1 crosses itself" in out and "1 self-crossing organ(s) in 1 of 3 frames" in out
    # unfolded, the same file is clean
    data["vertices"][1] = data["vertices"][0]
    np.savez(path, **data)
    assert main(["check", str(path)]) == 0


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 2**32 - 1), st.floats(0.0, 0.6), st.floats(0.0, 1.0), st.integers(1, 3))
def test_self_test_of_moved_faces_is_the_full_test_restricted_to_them(seed, crumple, share, organs):
    """``moved`` (the pressing's check: only pairs with a face that moved) finds exactly the crossing
    pairs of the full test that have a moved face, whichever faces moved; on crumpled spheres (many
    crossings) of one to three organs, some sharing no box at all, some overlapping."""
    import trimesh

    rng = np.random.default_rng(seed)
    sphere = trimesh.creation.icosphere(subdivisions=2)
    vertices, faces, groups = [], [], []
    for organ in range(organs):
        points = np.asarray(sphere.vertices) * (1 + crumple * rng.standard_normal((len(sphere.vertices), 1)))
        vertices.append(points + [1.5 * organ, 0, 0])
        faces.append(np.asarray(sphere.faces) + organ * len(sphere.vertices))
        groups.append(np.full(len(sphere.faces), organ))
    vertices, faces, groups = np.concatenate(vertices), np.concatenate(faces), np.concatenate(groups)
    moved = rng.random(len(faces)) < share
    full = self_intersecting_faces(vertices, faces, groups, organs)
    keep = moved[full[:, 1]] | moved[full[:, 2]]
    assert self_intersecting_faces(vertices, faces, groups, organs, moved=moved).tolist() == full[keep].tolist()
    first = self_intersecting_faces(vertices, faces, groups, organs, moved=moved, first_only=True)
    assert sorted(set(first[:, 0].tolist())) == sorted(set(full[keep][:, 0].tolist()))
