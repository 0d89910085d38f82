"""Pressed contact (spica.collisions.contact): pressed organs are separated, untouched organs stay put.

Oracles: the exact static triangle test of spica.ccd (independent of the pressing), analytic
planes for two spheres, and trimesh for the mesh's own validity.
"""

import numpy as np
import pytest
import trimesh
from hypothesis import given, settings
from hypothesis import strategies as st

from spica.ccd import intersecting_triangle_pairs
from spica.collisions.contact import ANVIL, press_contacts, press_groups

GAP = 0.02


def organs(*meshes):
    """Concatenate meshes: vertices (n, 3), faces (m, 3), vertex_organ (n,)."""
    vertices, faces, owner, offset = [], [], [], 0
    for index, mesh in enumerate(meshes):
        vertices.append(np.asarray(mesh.vertices, dtype=np.float64))
        faces.append(np.asarray(mesh.faces) + offset)
        owner.append(np.full(len(mesh.vertices), index))
        offset += len(mesh.vertices)
    return np.concatenate(vertices), np.concatenate(faces), np.concatenate(owner)


def ellipsoid(centre, radii, axis_angle=0.0, subdivisions=3):
    mesh = trimesh.creation.icosphere(subdivisions=subdivisions)
    mesh.vertices = mesh.vertices * np.asarray(radii)
    cos, sin = np.cos(axis_angle), np.sin(axis_angle)
    turn = np.array([[cos, -sin, 0.0], [sin, cos, 0.0], [0.0, 0.0, 1.0]])
    mesh.vertices = mesh.vertices @ turn.T + np.asarray(centre)
    return mesh


def intersecting_organ_pairs(vertices, faces, owner):
    face_organ = owner[faces[:, 0]]
    pairs = intersecting_triangle_pairs(vertices, faces, face_organ, np.full(owner.max() + 1, -1))
    return {tuple(sorted(p)) for p in face_organ[pairs]} if len(pairs) else set()


def one_group(n):
    return np.zeros(n, dtype=np.int64)


@pytest.mark.parametrize("shape", ["flatten", "plane", "squash"])
def test_two_overlapping_spheres_meet_on_the_midplane(shape):
    # unit spheres 1.5 apart along x: the contact plane is x = 0.75, each kept gap / 2 from it
    vertices, faces, owner = organs(ellipsoid((0, 0, 0), (1, 1, 1)), ellipsoid((1.5, 0, 0), (1, 1, 1)))
    assert intersecting_organ_pairs(vertices, faces, owner) == {(0, 1)}
    pressed, contacts, unresolved = press_contacts(vertices, faces, owner, one_group(2), GAP, shape=shape)
    assert (contacts, unresolved) == (1, 0)
    first, second = pressed[owner == 0], pressed[owner == 1]
    assert first[:, 0].max() == pytest.approx(0.75 - GAP / 2, abs=1e-12)
    assert second[:, 0].min() == pytest.approx(0.75 + GAP / 2, abs=1e-12)
    assert np.array_equal(pressed[:, 1:], vertices[:, 1:])  # both move straight along x
    assert intersecting_organ_pairs(pressed, faces, owner) == set()
    if shape == "plane":  # only the overlapping caps moved, onto the planes
        moved = np.any(pressed != vertices, axis=1)
        assert np.all(vertices[moved & (owner == 0), 0] > 0.75 - GAP / 2)
        np.testing.assert_allclose(pressed[moved & (owner == 0), 0], 0.75 - GAP / 2, atol=1e-12)
        return
    if shape == "flatten":  # the caps past the knee, 0.05 below each plane, compressed into that band
        from spica.collisions.contact import FLATTEN_BANDS

        band = FLATTEN_BANDS[0]
        for organ, side in ((0, 1.0), (1, -1.0)):
            limit = side * (0.75 - side * GAP / 2)
            before, after = side * vertices[owner == organ, 0], side * pressed[owner == organ, 0]
            knee, slope = limit - band, band / (before.max() - (limit - band))
            expected = np.where(before > knee, knee + slope * (before - knee), before)
            np.testing.assert_allclose(after, expected, atol=1e-12)
            assert np.all(after[before > knee] >= knee) and np.array_equal(after[before <= knee], before[before <= knee])
        return
    # each sphere is squashed along x: x' = k x + t with 0 < k < 1, its far side where it was
    for organ, far in ((0, np.min), (1, np.max)):
        before, after = vertices[owner == organ, 0], pressed[owner == organ, 0]
        (slope, shift), *_ = np.linalg.lstsq(np.c_[before, np.ones(len(before))], after, rcond=None)
        np.testing.assert_allclose(after, slope * before + shift, atol=1e-12)
        assert slope == pytest.approx(1 - (1 - (0.75 - GAP / 2)) / 2, abs=1e-12)  # depth 2, excess 0.26
        assert far(after) == pytest.approx(far(before), abs=1e-12)


def test_an_organ_pressed_on_the_rachis_gives_alone():
    vertices, faces, owner = organs(ellipsoid((0, 0, 0), (1, 1, 1)), ellipsoid((1.5, 0, 0), (0.8, 0.8, 3)))
    groups = np.array([0, ANVIL])
    pressed, contacts, unresolved = press_contacts(vertices, faces, owner, groups, GAP)
    assert (contacts, unresolved) == (1, 0)
    assert np.array_equal(pressed[owner == 1], vertices[owner == 1])
    assert pressed[owner == 0, 0].max() == pytest.approx(vertices[owner == 1, 0].min() - GAP, abs=1e-12)
    # attached to it, it is left as it is
    pressed, contacts, _ = press_contacts(vertices, faces, owner, groups, GAP, parent=np.array([1, -1]))
    assert contacts == 0 and np.array_equal(pressed, vertices)


def test_organs_apart_and_organs_of_other_groups_are_untouched():
    meshes = organs(ellipsoid((0, 0, 0), (1, 1, 1)), ellipsoid((2.5, 0, 0), (1, 1, 1)),
                    ellipsoid((0.5, 0, 0), (1, 1, 1)))
    vertices, faces, owner = meshes
    groups = np.array([0, 0, 1])  # the third overlaps the first but is of another group
    pressed, contacts, _ = press_contacts(vertices, faces, owner, groups, GAP)
    assert contacts == 0
    assert np.array_equal(pressed, vertices)


def overhang_under_a_press():
    """Organ 0, 1 mm wide at its base and 3 mm at its top, pressed from above by organ 1; organ 2 stands
    under the overhang, clear of both, where pressing moves organ 0's rim."""
    box = trimesh.creation.box(extents=(1.0, 1.0, 2.0))
    v, f = box.vertices, box.faces
    for _ in range(3):
        v, f = trimesh.remesh.subdivide(v, f)
    v = np.array(v)
    v[:, :2] *= 2.0 + v[:, 2:3]  # z from -1 to 1
    top = trimesh.creation.box(extents=(2, 2, 1), transform=trimesh.transformations.translation_matrix((0, 0, 0.8)))
    under = trimesh.creation.box(extents=(0.1, 0.1, 0.07),
                                 transform=trimesh.transformations.translation_matrix((1.4, 0, 0.585)))
    return organs(trimesh.Trimesh(v, f, process=False), top, under)


@pytest.mark.parametrize("shape", ["flatten", "plane", "squash"])
def test_a_pressed_organ_that_reaches_an_organ_outside_its_group_presses_on_it(shape):
    vertices, faces, owner = overhang_under_a_press()
    assert intersecting_organ_pairs(vertices, faces, owner) == {(0, 1)}
    # pressing only organ 0 and 1, as their group asks, moves 0 into 2
    pressed, contacts, _ = press_contacts(vertices, faces, owner, np.array([0, 0, -1]), GAP, shape=shape)
    assert contacts == 1 and intersecting_organ_pairs(pressed, faces, owner) == {(0, 2)}
    # 2 of another group: 0 and 2 press on each other as well, both giving
    pressed, contacts, unresolved = press_contacts(vertices, faces, owner, np.array([0, 0, 1]), GAP, shape=shape)
    assert (contacts, unresolved) == (2, 0)
    assert intersecting_organ_pairs(pressed, faces, owner) == set()
    assert not np.array_equal(pressed[owner == 2], vertices[owner == 2])
    # 2 of no group but fixed (an awn): 0 gives alone
    pressed, contacts, unresolved = press_contacts(vertices, faces, owner, np.array([0, 0, -1]), GAP, shape=shape,
                                                   fixed=np.array([False, False, True]))
    assert (contacts, unresolved) == (2, 0)
    assert intersecting_organ_pairs(pressed, faces, owner) == set()
    assert np.array_equal(pressed[owner == 2], vertices[owner == 2])


def test_absent_organs_never_press():
    vertices, faces, owner = organs(ellipsoid((0, 0, 0), (1, 1, 1)), ellipsoid((1.5, 0, 0), (1, 1, 1)))
    pressed, contacts, _ = press_contacts(vertices, faces, owner, one_group(2), GAP, present=np.array([True, False]))
    assert contacts == 0 and np.array_equal(pressed, vertices)


def test_an_organ_squeezed_from_both_sides_satisfies_both_planes():
    vertices, faces, owner = organs(ellipsoid((-1.6, 0, 0), (1, 1, 1)), ellipsoid((0, 0, 0), (1, 1, 1)),
                                    ellipsoid((1.6, 0.3, 0), (1, 1, 1)))
    pressed, contacts, unresolved = press_contacts(vertices, faces, owner, one_group(3), GAP, shape="squash")
    assert contacts == 2 and unresolved == 0
    assert intersecting_organ_pairs(pressed, faces, owner) == set()
    middle = pressed[owner == 1]
    assert middle[:, 0].min() > -0.8 and middle[:, 0].max() < 0.8 + 0.3


def test_pressing_keeps_faces_and_leaves_a_valid_mesh():
    vertices, faces, owner = organs(ellipsoid((0, 0, 0), (1, 2, 1)), ellipsoid((1.7, 0.2, 0), (1, 2, 1)))
    pressed, _, _ = press_contacts(vertices, faces, owner, one_group(2), GAP)
    for organ in (0, 1):
        keep = owner[faces[:, 0]] == organ
        mesh = trimesh.Trimesh(pressed, faces[keep], process=False)
        mesh.remove_unreferenced_vertices()
        assert mesh.is_watertight and mesh.is_winding_consistent
        assert mesh.volume > 0


def test_press_groups_are_the_florets_and_glumes_of_one_side_or_one_spikelet():
    types = np.array(["rachis", "glume", "floret", "awn", "floret", "glume", "floret", "floret", "leaf"])
    spikelets = np.array([-1, 0, 0, 0, 1, 2, 2, 3, -1])  # spikelet 3 is the terminal one (the highest)
    assert press_groups(types, spikelets, "spikelet").tolist() == [ANVIL, 0, 0, -1, 1, 2, 2, 3, -1]
    # nodes 0 and 2 are on one side, 1 on the other, the terminal spikelet alone
    assert press_groups(types, spikelets, "side").tolist() == [ANVIL, 0, 0, -1, 1, 0, 0, 2, -1]
    assert press_groups(types, spikelets).tolist() == press_groups(types, spikelets, "side").tolist()
    with pytest.raises(ValueError):
        press_groups(types, spikelets, "ear")


@settings(max_examples=25, deadline=None)
@given(st.lists(st.tuples(st.floats(-1.2, 1.2), st.floats(-1.2, 1.2), st.floats(-0.6, 0.6),
                          st.floats(0.6, 1.4), st.floats(0.6, 1.4), st.floats(0, np.pi)),
                min_size=2, max_size=4), st.sampled_from(["flatten", "plane", "squash"]))
@pytest.mark.slow
def test_pressed_organs_never_intersect(shapes, shape):
    meshes = [ellipsoid((x, y, z), (a, b, 0.8), angle, subdivisions=1) for x, y, z, a, b, angle in shapes]
    vertices, faces, owner = organs(*meshes)
    drawn = intersecting_organ_pairs(vertices, faces, owner)
    pressed, contacts, unresolved = press_contacts(vertices, faces, owner, one_group(len(meshes)), GAP, shape=shape)
    # pressing never gives up on these: every pair that intersected is pressed and none is left
    # (the exact test, independent of the pressing, and the count press_contacts reports)
    assert intersecting_organ_pairs(pressed, faces, owner) == set()
    assert unresolved == 0 and contacts >= len(drawn)
    again, _, _ = press_contacts(vertices, faces, owner, one_group(len(meshes)), GAP, shape=shape)
    assert np.array_equal(again, pressed)


@given(st.lists(st.integers(1, 30), min_size=1, max_size=6), st.integers(0, 2**32 - 1))
def test_organ_moments_in_one_kernel_equal_numpys_per_organ(sizes, seed):
    """The kernel behind every contact plane: centroid, scatter and box of each asked organ."""
    from spica.collisions.contact import _moments

    rng = np.random.default_rng(seed)
    organ = rng.permutation(np.repeat(np.arange(len(sizes)), sizes))  # vertices of an organ are not contiguous
    points = rng.normal(size=(len(organ), 3)) * rng.uniform(0.1, 10, 3)
    order = np.argsort(organ, kind="stable")
    start = np.r_[0, np.cumsum(sizes)].astype(np.int64)
    asked = rng.permutation(len(sizes))[: max(1, len(sizes) - 1)]
    centroid, scatter, low, high = _moments(points, start, order, asked)
    for j, o in enumerate(asked):
        own = points[organ == o]
        centred = own - own.mean(axis=0)
        np.testing.assert_allclose(centroid[j], own.mean(axis=0), rtol=1e-12, atol=1e-12)
        np.testing.assert_allclose(scatter[j], centred.T @ centred, rtol=1e-10, atol=1e-10)
        assert np.array_equal(low[j], own.min(axis=0)) and np.array_equal(high[j], own.max(axis=0))


def ridged(centre, length=4.0, outer=1.0, inner=0.6, ridges=6, rings=9, turn=0.0):
    """A closed spindle with a ridged (star-shaped, non-convex) section along z, like a floret's
    hull: ``rings`` sections of 2 * ridges corners between two apexes, turned by ``turn`` about y."""
    corners = 2 * ridges
    angles = np.arange(corners) * 2 * np.pi / corners
    radius = np.where(np.arange(corners) % 2 == 0, outer, inner)
    heights = np.linspace(-length / 2, length / 2, rings + 2)[1:-1]
    taper = np.sqrt(1 - (2 * heights / length) ** 2)
    points = [[0, 0, -length / 2]]
    for z, scale in zip(heights, taper):
        points += [[r * scale * np.cos(a), r * scale * np.sin(a), z] for r, a in zip(radius, angles)]
    points.append([0, 0, length / 2])
    points = np.array(points)
    faces = [[0, 1 + (i + 1) % corners, 1 + i] for i in range(corners)]
    for ring in range(rings - 1):
        low, high = 1 + ring * corners, 1 + (ring + 1) * corners
        for i in range(corners):
            j = (i + 1) % corners
            faces += [[low + i, low + j, high + j], [low + i, high + j, high + i]]
    top, last = len(points) - 1, 1 + (rings - 1) * corners
    faces += [[last + i, last + (i + 1) % corners, top] for i in range(corners)]
    cos, sin = np.cos(turn), np.sin(turn)
    points = points @ np.array([[cos, 0, sin], [0, 1, 0], [-sin, 0, cos]]).T + np.asarray(centre)
    return trimesh.Trimesh(points, np.array(faces), process=False)


def ipctk_folds(vertices, faces):
    """Whether the triangles of one organ cross each other (ipctk, independent of spica's predicates)."""
    import ipctk

    used = np.unique(faces)
    remap = np.full(len(vertices), -1)
    remap[used] = np.arange(len(used))
    own = np.asfortranarray(remap[faces], dtype=np.int32)
    points = np.asfortranarray(vertices[used], dtype=np.float64)
    mesh = ipctk.CollisionMesh(points, np.asfortranarray(ipctk.edges(own), dtype=np.int32), own)
    return bool(ipctk.has_intersections(mesh, points))


def affine_fit(before, after):
    """(4, 3) least-squares affine map of ``before`` (p, 3) onto ``after`` and its largest residual."""
    lifted = np.c_[before, np.ones(len(before))]
    transform = np.linalg.lstsq(lifted, after, rcond=None)[0]
    return transform, np.abs(lifted @ transform - after).max()


def test_a_ridged_organ_pressed_from_two_sides_in_turn_stays_one_surface():
    """A non-convex spindle between two ridged neighbours: the squashes leave each the affine image of
    itself (determinant > 0), so no two of its triangles cross (ipctk and spica's exact self-test),
    and the three are apart."""
    from spica.ccd.intersections import self_intersecting_faces

    meshes = (ridged((-1.5, 0.2, 0), turn=0.3), ridged((0, 0, 0)), ridged((1.45, -0.1, 0.3), turn=-0.4))
    vertices, faces, owner = organs(*meshes)
    face_organ = owner[faces[:, 0]]
    assert not any(ipctk_folds(vertices, faces[face_organ == o]) for o in range(3))
    pressed, contacts, unresolved = press_contacts(vertices, faces, owner, one_group(3), GAP, shape="squash")
    assert contacts == 2 and unresolved == 0
    assert intersecting_organ_pairs(pressed, faces, owner) == set()
    for organ in range(3):
        own = faces[face_organ == organ]
        transform, residual = affine_fit(vertices[owner == organ], pressed[owner == organ])
        assert residual < 1e-12 and np.linalg.det(transform[:3]) > 0
        assert not ipctk_folds(pressed, own)
        assert len(self_intersecting_faces(pressed, own, np.zeros(len(own), np.int64), 1)) == 0


@settings(max_examples=20, deadline=None)
@given(st.lists(st.tuples(st.floats(-1.4, 1.4), st.floats(-0.8, 0.8), st.floats(-0.8, 0.8), st.floats(-0.8, 0.8),
                          st.floats(0.5, 0.9), st.integers(3, 7)), min_size=2, max_size=4))
def test_pressed_ridged_organs_are_affine_images_of_themselves(shapes):
    meshes = [ridged((x, y, z), inner=inner, ridges=ridges, turn=turn) for x, y, z, turn, inner, ridges in shapes]
    vertices, faces, owner = organs(*meshes)
    face_organ = owner[faces[:, 0]]
    pressed, _, unresolved = press_contacts(vertices, faces, owner, one_group(len(meshes)), GAP, shape="squash")
    assert unresolved == len(intersecting_organ_pairs(pressed, faces, owner))
    for organ in range(len(meshes)):
        transform, residual = affine_fit(vertices[owner == organ], pressed[owner == organ])
        assert residual < 1e-10 and np.linalg.det(transform[:3]) > 0
        assert not ipctk_folds(pressed, faces[face_organ == organ])


@settings(max_examples=20, deadline=None)
@given(st.lists(st.tuples(st.floats(-1.4, 1.4), st.floats(-0.8, 0.8), st.floats(-0.8, 0.8), st.floats(-0.8, 0.8),
                          st.floats(0.5, 0.9), st.integers(3, 7)), min_size=2, max_size=4),
       st.sampled_from([(1e-9, np.inf), (0.05, 0.2, 0.8, np.inf), (0.05,)]))
def test_flattened_ridged_organs_stay_one_surface_each(shapes, bands):
    """Ridged organs pressed with the default ``"flatten"`` (and with a band so narrow that it is nearly
    ``"plane"``, and with the first band alone): no organ crosses itself (ipctk, and spica's exact
    self-test over every pair of its faces, not only those a knee cut or a slide moved) unless the
    bands end before the squash, and pressed pairs are apart."""
    from spica.ccd.intersections import self_intersecting_faces

    meshes = [ridged((x, y, z), inner=inner, ridges=ridges, turn=turn) for x, y, z, turn, inner, ridges in shapes]
    vertices, faces, owner = organs(*meshes)
    face_organ = owner[faces[:, 0]]
    pressed, _, unresolved = press_contacts(vertices, faces, owner, one_group(len(meshes)), GAP, bands=np.array(bands))
    assert unresolved == len(intersecting_organ_pairs(pressed, faces, owner))
    folded = {organ for organ in range(len(meshes)) if ipctk_folds(pressed, faces[face_organ == organ])}
    exact = set(self_intersecting_faces(pressed, faces, face_organ, len(meshes))[:, 0].tolist())
    assert folded == exact
    if bands[-1] == np.inf:
        assert folded == set()


@pytest.mark.slow
def test_a_band_that_folds_organs_of_a_real_frame_is_widened_for_those_alone(monkeypatch):
    """The fallback on a real ear: a draft ear's frames pressed with a band of 1e-9 mm (a snap onto the
    plane, all but) fold florets through themselves (ipctk); with the squash after it, none is
    folded, and the organs that differ between the two are the folded ones and their neighbours: the
    rest of the frame is the same bytes."""
    import spica.pipeline.ear as ear

    captured = []
    press = ear.press_contacts

    def spy(vertices, faces, vertex_organ, groups, gap, **options):
        captured.append((np.array(vertices), faces, vertex_organ, groups, gap, options["parent"], options["present"]))
        return press(vertices, faces, vertex_organ, groups, gap, **options)

    monkeypatch.setattr(ear, "press_contacts", spy)
    ear.grow(seed=0, frames=8, quality="draft")
    folds = 0
    for vertices, faces, vertex_organ, groups, gap, parent, present in captured:
        face_organ = vertex_organ[faces[:, 0]]
        narrow = press(vertices, faces, vertex_organ, groups, gap, parent=parent, present=present,
                       bands=np.array([1e-9]))[0]
        mended = press(vertices, faces, vertex_organ, groups, gap, parent=parent, present=present,
                       bands=np.array([1e-9, np.inf]))[0]
        folded = {o for o in np.flatnonzero(present) if ipctk_folds(narrow, faces[face_organ == o])}
        assert not any(ipctk_folds(mended, faces[face_organ == o]) for o in np.flatnonzero(present))
        changed = set(np.unique(vertex_organ[np.any(narrow != mended, axis=1)]).tolist())
        assert folded <= changed
        assert len(changed) < present.sum()
        folds += len(folded)
    assert folds > 0


def press_without_slides(*args, **options):
    """press_contacts with the slides of flattened vertices (``_relax``) left out."""
    import spica.collisions.contact as contact

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(contact, "_relax", lambda *arguments: None)
        return press_contacts(*args, **options)


def ridged_on_the_rachis(depth, ridges=6, inner=0.6, turn=np.pi / 2):
    """A ridged organ lying along x, reaching ``depth`` into an anvil below it (vertices, faces, owner)."""
    return organs(ridged((0, 0, 0), ridges=ridges, inner=inner, turn=turn), ellipsoid((0, 0, depth - 2.0), (4, 4, 1.0)))


def test_flattened_slivers_slide_along_the_plane_to_better_angles():
    """A ridged organ pressed 0.8 mm into the rachis: the flattening alone compresses the steep
    triangles of its cap into slivers (worst angle under RELAX_BELOW); the slides raise the organ's
    worst angle past RELAX_UNTIL, their aim (the unpressed organ's is above it), moving vertices along
    the contact plane only (their heights are the flattened ones'), and the organ stays one surface
    (ipctk) clear of the rachis."""
    from spica.collisions.contact import RELAX_BELOW, RELAX_UNTIL

    vertices, faces, owner = ridged_on_the_rachis(0.8)
    groups = np.array([0, ANVIL])
    flat = press_without_slides(vertices, faces, owner, groups, GAP)[0]
    slid, contacts, unresolved = press_contacts(vertices, faces, owner, groups, GAP)
    assert (contacts, unresolved) == (1, 0)
    own = faces[owner[faces[:, 0]] == 0]
    worst = {name: np.degrees(smallest_angles(points, own).min()) for name, points in
             (("unpressed", vertices), ("flat", flat), ("slid", slid))}
    assert worst["flat"] < RELAX_BELOW < RELAX_UNTIL < worst["unpressed"]
    assert RELAX_UNTIL <= worst["slid"] <= worst["unpressed"] + 1e-9
    moved = np.abs(slid - flat).max(axis=1) > 0
    assert moved.sum() > 0 and not moved[owner == 1].any()
    normal = (flat - vertices)[np.argmax(np.linalg.norm(flat - vertices, axis=1))]
    normal /= np.linalg.norm(normal)
    np.testing.assert_allclose((slid - flat) @ normal, 0.0, atol=1e-12)
    assert not ipctk_folds(slid, own)
    assert intersecting_organ_pairs(slid, faces, owner) == set()


@settings(max_examples=20, deadline=None)
@given(st.floats(0.2, 1.2), st.integers(3, 7), st.floats(0.5, 0.9), st.floats(-0.6, 0.6))
def test_slides_never_worsen_an_organ_pressed_on_the_rachis(depth, ridges, inner, tilt):
    """Any ridged organ pressed into the rachis (one plane): the slides leave every vertex at its
    flattened height over the plane, never lower the organ's worst angle, and leave it one surface
    (ipctk and spica's exact self-test) apart from the rachis."""
    from spica.ccd.intersections import self_intersecting_faces

    vertices, faces, owner = ridged_on_the_rachis(depth, ridges=ridges, inner=inner, turn=np.pi / 2 + tilt)
    groups = np.array([0, ANVIL])
    flat = press_without_slides(vertices, faces, owner, groups, GAP)[0]
    slid, _, unresolved = press_contacts(vertices, faces, owner, groups, GAP)
    own = faces[owner[faces[:, 0]] == 0]
    assert unresolved == 0 and intersecting_organ_pairs(slid, faces, owner) == set()
    assert smallest_angles(slid, own).min() >= smallest_angles(flat, own).min()
    shift = np.linalg.norm(flat - vertices, axis=1)
    if shift.max() > 0:
        normal = (flat - vertices)[np.argmax(shift)] / shift.max()
        np.testing.assert_allclose((slid - flat) @ normal, 0.0, atol=1e-12)
    assert not ipctk_folds(slid, own)
    assert len(self_intersecting_faces(slid, own, np.zeros(len(own), np.int64), 1)) == 0


def smallest_angles(vertices, faces):
    """(m,) smallest corner angle of each triangle, radians."""
    corners = vertices[faces]
    angles = []
    for i in range(3):
        u, w = corners[:, (i + 1) % 3] - corners[:, i], corners[:, (i + 2) % 3] - corners[:, i]
        cosine = np.einsum("ij,ij->i", u, w) / (np.linalg.norm(u, axis=1) * np.linalg.norm(w, axis=1))
        angles.append(np.arccos(np.clip(cosine, -1, 1)))
    return np.min(angles, axis=0)


@settings(max_examples=20, deadline=None)
@given(st.lists(st.tuples(st.floats(-1.4, 1.4), st.floats(-0.8, 0.8), st.floats(-0.8, 0.8), st.floats(-0.8, 0.8),
                          st.floats(0.5, 0.9), st.integers(3, 7)), min_size=2, max_size=4))
def test_squashed_triangles_keep_their_angles_within_the_squash_bound(shapes):
    """A squash never stretches (largest singular value 1) and keeps at least MIN_VOLUME of each
    direction (least singular value, product of the slopes); a linear map whose singular values
    differ by the ratio c turns an angle t into at least 2 atan(tan(t / 2) / c). Every triangle's
    smallest angle is checked against that bound from its own angle before pressing."""
    from spica.collisions.contact import MIN_VOLUME

    meshes = [ridged((x, y, z), inner=inner, ridges=ridges, turn=turn) for x, y, z, turn, inner, ridges in shapes]
    vertices, faces, owner = organs(*meshes)
    face_organ = owner[faces[:, 0]]
    pressed, _, _ = press_contacts(vertices, faces, owner, one_group(len(meshes)), GAP, shape="squash")
    for organ in range(len(meshes)):
        transform, _ = affine_fit(vertices[owner == organ], pressed[owner == organ])
        largest, *_, least = np.linalg.svd(transform[:3], compute_uv=False)
        assert largest <= 1 + 1e-9 and least >= MIN_VOLUME - 1e-9
        own = faces[face_organ == organ]
        before, after = smallest_angles(vertices, own), smallest_angles(pressed, own)
        bound = 2 * np.arctan(np.tan(before / 2) * least / largest)
        assert np.all(after >= bound - 1e-9)
