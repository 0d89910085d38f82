"""Leaf blades by rank: dimensions of the built surface and its mesh, shape, mesh validity, senescence.

The surface is measured with our own de Casteljau evaluation on dense polylines (not spica's
Bernstein matrices nor the construction's quadrature); the mesh by trimesh.
"""

import math
from dataclasses import replace

import numpy as np
import pytest
import trimesh
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import quad
from scipy.interpolate import PchipInterpolator

from spica.errors import InputError
from spica.meshing.quality import boundary_loops
from spica.canopy.blades import (DEFAULT_BLADES, PROFILE_R, PROFILE_S, BladeShape, Senescence, blade_mesh, blade_net,
                               default_blade, form_factor, green_fraction, green_leaf_number)


def _de_casteljau(points: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Points of Bezier curves: points (n, ..., 3) control points along axis 0, t (k,) -> (k, ..., 3)."""
    work = np.broadcast_to(points, (len(t),) + points.shape).copy()
    t = t.reshape((-1,) + (1,) * points.ndim)
    for _ in range(points.shape[0] - 1):
        work = (1 - t[:, :1]) * work[:, :-1] + t[:, :1] * work[:, 1:]
    return work[:, 0]


def _surface(net: np.ndarray, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """(len(u), len(v), 3) points of a (4, q, 3) patch on a parameter grid."""
    columns = _de_casteljau(net, u)  # (ku, q, 3): curves along v at each u
    return np.stack([_de_casteljau(column, v) for column in columns])


def _polyline_length(points: np.ndarray) -> np.ndarray:
    return np.linalg.norm(np.diff(points, axis=-2), axis=-1).sum(axis=-1)


#: grid rows from a margin to the midrib
_HALF = 50


def _measured(shape: BladeShape):
    """Midrib length, widest developed section, area, tip and the surface grid of the built blade."""
    net = blade_net(shape)[0]
    u, v = np.linspace(0.0, 1.0, 2 * _HALF + 1), np.linspace(0.0, 1.0, 1201)
    grid = _surface(net, u, v)  # (101, 1201, 3)
    length = _polyline_length(grid[_HALF])  # u = 1/2
    widths = _polyline_length(np.swapaxes(grid, 0, 1))  # (1201,) section lengths
    a, b, c = grid[:-1, :-1], grid[1:, :-1], grid[1:, 1:]
    d = grid[:-1, 1:]
    area = 0.5 * (np.linalg.norm(np.cross(b - a, c - a), axis=-1) + np.linalg.norm(np.cross(c - a, d - a), axis=-1)).sum()
    return length, widths.max(), area, grid


def _published_form_factor() -> float:
    r = np.array(PROFILE_R)
    curve = PchipInterpolator(PROFILE_S, r / r.max())
    return float(quad(curve, 0.0, 1.0, points=PROFILE_S[1:-1], epsabs=1e-13)[0])


def test_default_blades_are_the_published_ranks():
    assert [(b.name, b.length, b.max_width) for b in DEFAULT_BLADES] == [
        ("F", 150.0, 18.0), ("F-1", 220.0, 17.0), ("F-2", 220.0, 15.0), ("F-3", 180.0, 13.0)]
    assert default_blade(2) is DEFAULT_BLADES[2]
    with pytest.raises(InputError, match="blade.rank"):
        default_blade(4)


def test_asked_form_factor_is_the_published_profile_integral():
    # the monotone cubic through the published points; Simpson's rule on them gives 0.770 / 0.99
    assert form_factor(DEFAULT_BLADES[0]) == pytest.approx(_published_form_factor(), abs=1e-9)
    r = np.array(PROFILE_R)
    simpson = 0.1 / 3 * (r[0] + 4 * r[1:-1:2].sum() + 2 * r[2:-1:2].sum() + r[-1]) / r.max()
    assert form_factor(DEFAULT_BLADES[0]) == pytest.approx(simpson, rel=0.01)
    assert 0.7 <= form_factor(DEFAULT_BLADES[0]) <= 0.8


@pytest.mark.parametrize("shape", DEFAULT_BLADES, ids=lambda b: b.name)
def test_built_blade_has_the_asked_length_width_and_form_factor(shape):
    length, width, area, _ = _measured(shape)
    assert length == pytest.approx(shape.length, rel=1e-3)
    assert width == pytest.approx(shape.max_width, rel=1e-3)
    assert area / (length * width) == pytest.approx(form_factor(shape), rel=0.02)


@pytest.mark.parametrize("quality", ["draft", "normal", "fine"])
@pytest.mark.parametrize("shape", DEFAULT_BLADES, ids=lambda b: b.name)
def test_blade_mesh_keeps_the_form_factor_and_is_valid(shape, quality):
    net = blade_net(shape)
    mesh = blade_mesh(shape, quality, net)
    vertices = mesh.evaluate(net)
    _check_mesh(vertices, mesh.faces, net[0], mesh.uv)
    area = trimesh.Trimesh(vertices, mesh.faces, process=False).area
    assert area / (shape.length * shape.max_width) == pytest.approx(form_factor(shape), rel=0.02)


def _check_mesh(vertices, faces, net, uv):
    """No degenerate triangle, one consistent orientation, every triangle facing the surface's own side."""
    tri = vertices[faces]
    cross = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
    areas = 0.5 * np.linalg.norm(cross, axis=1)
    assert areas.min() > 1e-4 * np.median(areas)
    # every edge used at most once in each direction, interior edges once each way: one orientation
    directed = np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]])
    assert len(np.unique(directed, axis=0)) == len(directed)
    undirected, counts = np.unique(np.sort(directed, axis=1), axis=0, return_counts=True)
    assert counts.max() <= 2
    assert len(boundary_loops(faces)) == 1
    assert len(np.unique(faces)) == len(vertices)  # no vertex left out
    # the surface normal S_u x S_v at each triangle's centroid (u, v), by finite differences of our evaluator
    centre = uv[faces].mean(axis=1)
    h = 1e-5
    normals = []
    for (u, v) in centre:
        du = (_surface(net, np.array([min(u + h, 1.0)]), np.array([v]))
              - _surface(net, np.array([max(u - h, 0.0)]), np.array([v])))[0, 0]
        dv = (_surface(net, np.array([u]), np.array([min(v + h, 1.0)]))
              - _surface(net, np.array([u]), np.array([max(v - h, 0.0)])))[0, 0]
        normals.append(np.cross(du, dv))
    facing = np.einsum("ij,ij->i", cross, np.array(normals))
    assert np.all(facing > 0) or np.all(facing < 0)


def test_blade_shape_follows_its_angles_and_twist():
    shape = BladeShape(1, 200.0, 16.0, base_angle=20.0, tip_height=0.5, twist=60.0)
    length, _, _, grid = _measured(shape)
    midrib = grid[_HALF]
    assert np.allclose(midrib[0], 0.0, atol=1e-9)  # the ligule at the origin
    assert midrib[-1, 2] / shape.length == pytest.approx(0.5, abs=2e-3)
    assert abs(midrib[-1, 0]) < 1e-9 and midrib[-1, 1] > 0  # in the y-z plane, opening toward +y
    # base angle: the chord over the first 10 % of the midrib's length, from vertical
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(midrib, axis=0), axis=1))])
    tenth = midrib[np.searchsorted(arc, 0.1 * arc[-1])]
    assert math.degrees(math.atan2(tenth[1], tenth[2])) == pytest.approx(20.0, abs=0.3)
    # the section turns about the midrib by the twist, from ligule to tip
    across_base = grid[-1, 0] - grid[0, 0]
    across_tip = grid[-1, -1] - grid[0, -1]
    tangent = midrib[-1] - midrib[-2]
    tangent /= np.linalg.norm(tangent)
    across_tip = across_tip - across_tip @ tangent * tangent
    cos = across_base @ across_tip / np.linalg.norm(across_base) / np.linalg.norm(across_tip)
    assert math.degrees(math.acos(cos)) == pytest.approx(60.0, abs=1.0)


def test_pendulous_blade_hangs_below_its_ligule():
    shape = BladeShape(0, 228.0, 15.6, base_angle=24.0, tip_height=-0.56)  # Soissons-like, ECHAP xy
    _, _, _, grid = _measured(shape)
    assert grid[_HALF, -1, 2] / shape.length == pytest.approx(-0.56, abs=2e-3)


@pytest.mark.parametrize("roll, tolerance", [(60.0, 0.01), (150.0, 0.02), (250.0, 0.1)])
def test_a_rolled_blade_keeps_its_width_on_the_chord_of_its_arc(roll, tolerance):
    flat = BladeShape(1, 200.0, 16.0, fold=0.0)
    rolled = replace(flat, roll=roll)
    length, width, area, grid = _measured(rolled)
    assert length == pytest.approx(200.0, rel=1e-3) and width == pytest.approx(16.0, rel=1e-3)
    assert area / (length * width) == pytest.approx(form_factor(flat), rel=0.02)
    # the widest section: margin to margin the chord of a circular arc of that angle and length (one cubic
    # across draws the arc: it closes a little tighter than the circle at large angles)
    sections = np.linalg.norm(grid[-1] - grid[0], axis=-1)
    widest = int(np.argmax(np.linalg.norm(np.diff(grid, axis=0), axis=-1).sum(axis=0)))
    theta = math.radians(roll)
    assert sections[widest] == pytest.approx(2.0 * (16.0 / theta) * math.sin(0.5 * theta), rel=tolerance)
    # the margins curl toward the adaxial side: the same side the V of a folded blade lifts them to
    margin = 0.5 * (grid[0, widest] + grid[-1, widest]) - grid[_HALF, widest]
    folded = _measured(replace(flat, fold=0.3))[3]
    lift = 0.5 * (folded[0, widest] + folded[-1, widest]) - folded[_HALF, widest]
    assert margin @ lift > 0
    net = blade_net(rolled)
    mesh = blade_mesh(flat, "draft", blade_net(flat), roll=roll)
    _check_mesh(mesh.evaluate(net), mesh.faces, net[0], mesh.uv)
    rolled_area = trimesh.Trimesh(mesh.evaluate(net), mesh.faces, process=False).area
    assert rolled_area / (length * width) == pytest.approx(form_factor(flat), rel=0.02)


@settings(max_examples=12, deadline=None)
@given(length=st.floats(60.0, 300.0), width=st.floats(5.0, 25.0), base=st.floats(0.0, 40.0),
       tip=st.floats(-0.5, 0.99), twist=st.floats(-90.0, 90.0), fold=st.floats(0.0, 0.4))
@pytest.mark.slow
def test_any_blade_is_built_to_its_dimensions(length, width, base, tip, twist, fold):
    tip = min(tip, math.cos(math.radians(base)) - 0.01)
    shape = BladeShape(0, length, width, base_angle=base, tip_height=tip, twist=twist, fold=fold)
    measured_length, measured_width, area, grid = _measured(shape)
    assert measured_length == pytest.approx(length, rel=2e-3)
    assert measured_width == pytest.approx(width, rel=2e-3)
    assert area / (measured_length * measured_width) == pytest.approx(form_factor(shape), rel=0.02)
    assert grid[_HALF, -1, 2] / length == pytest.approx(tip, abs=3e-3)
    net = blade_net(shape)
    mesh = blade_mesh(shape, "draft", net)
    _check_mesh(mesh.evaluate(net), mesh.faces, net[0], mesh.uv)


@pytest.mark.parametrize("kwargs, key", [
    (dict(length=-1.0), "blade.length"), (dict(max_width=0.0), "blade.max_width"),
    (dict(base_angle=95.0), "blade.base_angle"), (dict(tip_height=0.99), "blade.tip_height"),
    (dict(tip_height=-0.8), "blade.tip_height"), (dict(fold=2.0), "blade.fold"),
    (dict(roll=-10.0), "blade.roll"), (dict(roll=400.0), "blade.roll"),
    (dict(profile_s=(0.0, 0.5, 0.4, 1.0), profile_r=(1.0, 1.0, 1.0, 0.1)), "blade.profile_s"),
    (dict(profile_r=(0.7,) * 10 + (0.0,)), "blade.profile_r"),
])
def test_bad_blade_is_refused_naming_its_field(kwargs, key):
    arguments = dict(rank=0, length=150.0, max_width=18.0) | kwargs
    with pytest.raises(InputError) as error:
        BladeShape(**arguments)
    assert error.value.parameter == key


# --- senescence ---

TIMES = np.linspace(-100.0, 900.0, 1001)


def test_green_leaf_number_falls_from_ligulation_to_nothing():
    g = green_leaf_number(TIMES)
    assert np.all(g[TIMES <= 0] == 5.25) and np.all(g[TIMES >= 715.0] == 0.0)
    assert np.all(np.diff(g) <= 0)


def test_blades_die_bottom_up_the_flag_leaf_last():
    ranks = np.arange(7)
    green = green_fraction(TIMES[:, None], ranks[None, :])  # (T, 7)
    assert np.all((green >= 0) & (green <= 1))
    assert np.all(np.diff(green, axis=0) <= 0)  # none turns green again
    assert np.all(np.diff(green, axis=1) <= 0)  # at every time a lower blade is no greener than the one above
    # the green fractions of all ranks add up to the green leaf number
    np.testing.assert_allclose(green.sum(axis=1), green_leaf_number(TIMES), atol=1e-12)
    # rank k starts dying when g falls below k + 1: the flag leaf only in the last part
    flag_start = TIMES[np.flatnonzero(green[:, 0] < 1)[0]]
    assert flag_start == pytest.approx(715.0 * math.sqrt(1 - 1 / 5.25), abs=1.0)
    assert green[TIMES == 0.0, 5].item() == pytest.approx(0.25)  # F-5 is a quarter green at ligulation
    assert np.all(green[TIMES >= 715.0] == 0)


def test_senescence_curve_follows_the_published_green_leaf_numbers():
    # green leaves per main stem after flag-leaf ligulation (ADEL-Wheat plantgen inputs, ECHAP)
    observed = {"Maxwell": (5.6, 731.0, [(30, 5.6), (125, 5.3), (282, 4.8), (600, 2.5)]),
                "Tremie": (4.9, 703.0, [(37, 4.9), (212, 4.2), (351, 3.4), (458, 2.4), (638, 0.9)])}
    errors = []
    for n0, dead_at, points in observed.values():
        t, g = np.array(points, dtype=float).T
        errors.append(green_leaf_number(t, Senescence(n0, dead_at)) - g)
    errors = np.concatenate(errors)
    assert np.sqrt(np.mean(errors**2)) < 0.35 and np.abs(errors).max() < 0.75


def test_bad_senescence_is_refused():
    with pytest.raises(InputError, match="senescence.dead_at"):
        Senescence(dead_at=0.0)
    with pytest.raises(InputError, match="rank"):
        green_fraction(0.0, -1)


def test_one_mesh_serves_every_pose_of_a_blade():
    # key poses of a blade are nets of one layout: the mesh built once on the green pose stays
    # valid on a drooping one, and the midrib keeps its length
    from dataclasses import replace

    green = DEFAULT_BLADES[1]
    drooping = replace(green, base_angle=30.0, tip_height=-0.3, twist=45.0)
    mesh = blade_mesh(green, "normal")
    net = blade_net(drooping)
    assert net.shape == blade_net(green).shape
    _check_mesh(mesh.evaluate(net), mesh.faces, net[0], mesh.uv)
    length, width, _, _ = _measured(drooping)
    assert length == pytest.approx(green.length, rel=1e-3) and width == pytest.approx(green.max_width, rel=1e-3)
