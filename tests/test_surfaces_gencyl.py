import numpy as np
import pytest
import trimesh
from hypothesis import given
from hypothesis import strategies as st

from spica.errors import InputError
from spica.surfaces.gencyl import (GeneralizedCylinder, circle_contour, cylinder_faces, hermite_axis,
                                   rotation_minimizing_frames)
from spica.surfaces.templates import cylinder_template


def test_rmf_on_a_helix_turns_against_the_frenet_frame_at_the_torsion_rate():
    # helix (a cos t, a sin t, b t): torsion b / (a^2 + b^2); the rotation-minimizing normal turns
    # relative to the Frenet normal at exactly that rate per unit arc length (Bishop 1975)
    a, b = 2.0, 0.7
    t = np.linspace(0, 4 * np.pi, 4001)
    speed = np.hypot(a, b)
    positions = np.stack([a * np.cos(t), a * np.sin(t), b * t], 1)
    tangents = np.stack([-a * np.sin(t), a * np.cos(t), np.full_like(t, b)], 1) / speed
    frenet_normal = np.stack([-np.cos(t), -np.sin(t), np.zeros_like(t)], 1)
    frenet_binormal = np.cross(tangents, frenet_normal)
    normals = rotation_minimizing_frames(positions, tangents, frenet_normal[0])
    assert np.allclose(np.einsum("ij,ij->i", normals, tangents), 0, atol=1e-12)
    assert np.allclose(np.linalg.norm(normals, axis=1), 1)
    angle = np.unwrap(np.arctan2(np.einsum("ij,ij->i", normals, frenet_binormal),
                                 np.einsum("ij,ij->i", normals, frenet_normal)))
    arc = t * speed
    slope, intercept = np.polyfit(arc, angle, 1)
    torsion = b / (a**2 + b**2)
    assert abs(abs(slope) - torsion) < 1e-4 * torsion
    assert np.abs(angle - (slope * arc + intercept)).max() < 1e-4


def test_rmf_of_a_planar_curve_keeps_the_plane_normal():
    theta = np.linspace(0, 2.5, 200)
    positions = np.stack([np.cos(theta), np.sin(theta), np.zeros_like(theta)], 1)
    tangents = np.stack([-np.sin(theta), np.cos(theta), np.zeros_like(theta)], 1)
    normals = rotation_minimizing_frames(positions, tangents, [0, 0, 1])
    assert np.allclose(normals, [0, 0, 1], atol=1e-12)


@given(st.integers(2, 40), st.integers(3, 12))
def test_topology_depends_only_on_the_resolution(n_rings, n_sides):
    rng = np.random.default_rng(n_rings * 100 + n_sides)
    faces = None
    for _ in range(2):
        axis = np.cumsum(rng.normal(size=(5, 3)) * 0.3 + [0, 0, 1], axis=0)
        cylinder = GeneralizedCylinder(axis, rng.uniform(0.05, 0.3, 5), n_rings=n_rings,
                                       contour=circle_contour(n_sides))
        assert cylinder.vertices.shape == (n_rings * n_sides + 2, 3)
        if faces is not None:
            assert np.array_equal(cylinder.faces, faces)
        faces = cylinder.faces
    assert np.array_equal(faces, cylinder_faces(n_rings, n_sides))


@pytest.mark.parametrize("n_sides", [3, 6, 16])
def test_straight_cylinder_is_closed_outward_and_has_the_prism_volume(n_sides):
    length, radius = 10.0, 0.5
    axis = np.array([[0, 0, 0], [0, 0, length / 2], [0, 0, length]], dtype=float)
    cylinder = GeneralizedCylinder(axis, np.full(3, radius), n_rings=7, contour=circle_contour(n_sides))
    mesh = trimesh.Trimesh(cylinder.vertices, cylinder.faces, process=False)
    assert mesh.is_watertight and mesh.is_winding_consistent
    polygon_area = 0.5 * n_sides * radius**2 * np.sin(2 * np.pi / n_sides)
    assert mesh.volume == pytest.approx(polygon_area * length, rel=1e-9)


def test_hermite_axis_interpolates_control_points_and_headings():
    points = np.array([[0, 0, 0], [1, 0, 1], [1, 1, 2.0]])
    headings = np.array([[0, 0, 1], [0.6, 0, 0.8], [0, 0.6, 0.8]])
    positions, tangents, parameter = hermite_axis(points, 9, headings=headings)
    assert np.allclose(positions[[0, 4, 8]], points)
    assert np.allclose(tangents[[0, 4, 8]], headings)
    assert np.array_equal(parameter, np.linspace(0, 2, 9))


def test_templates_and_bad_input():
    for name in ("awn", "rachis", "peduncle"):
        cylinder = cylinder_template(name)
        assert trimesh.Trimesh(cylinder.vertices, cylinder.faces, process=False).is_watertight
    with pytest.raises(InputError, match="radius"):
        GeneralizedCylinder(np.array([[0, 0, 0], [0, 0, 1.0]]), np.array([0.1, -1.0]))
    with pytest.raises(InputError, match="axis"):
        GeneralizedCylinder(np.array([[0, 0, 0.0]]), np.array([0.1]))


def test_radius_profile_from_a_graphically_defined_function():
    from spica.surfaces.functions import GraphFunction

    # an awn-like taper: factor 1 at the base falling linearly to 0.25 at the tip (x(s) = s, y linear)
    taper = GraphFunction(np.array([[0, 1.0], [1 / 3, 0.75], [2 / 3, 0.5], [1, 0.25]]))
    axis = np.array([[0, 0, 0], [0, 0, 30.0]])
    n_rings, n_sides = 7, 8
    cylinder = GeneralizedCylinder(axis, np.array([0.2, 0.2]), n_rings=n_rings, contour=circle_contour(n_sides),
                                   radius_profile=taper)
    rings = cylinder.vertices[: n_rings * n_sides].reshape(n_rings, n_sides, 3)
    radius = np.linalg.norm(rings[..., :2], axis=-1)
    s = np.linspace(0, 1, n_rings)
    assert np.allclose(radius, (0.2 * (1 - 0.75 * s))[:, None], atol=1e-9)
    with pytest.raises(InputError, match="radius_profile"):
        GeneralizedCylinder(axis, np.array([0.2, 0.2]), radius_profile=lambda s: s - 0.5).vertices
