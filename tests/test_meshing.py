import numpy as np
import pytest
import trimesh
from hypothesis import given, settings
from hypothesis import strategies as st

from spica.meshing import boundary_loops, mesh_quality, repolygonize, row_positions
from spica.meshing.presets import mesh_surface_template, surface_density
from spica.meshing.quality import unique_edges
from spica.surfaces.bezier import BezierPatch
from spica.surfaces.templates import floret_surface, glume_surface, leaf_surface


@pytest.fixture(scope="module")
def hull():
    surface = floret_surface()
    local = surface.local_patches()
    return local, mesh_surface_template(local, "floret", "normal")


def test_constant_spacing_gives_equal_rows():
    rows = row_positions(lambda s: np.full_like(s, 0.125))
    assert np.allclose(rows, np.linspace(0, 1, 9), atol=1e-12)


@given(st.floats(0.02, 0.5), st.floats(-0.9, 0.9))
def test_rows_solve_the_integral_equation_and_hit_the_boundary(base, slope):
    spacing = lambda s: base * (1 + slope * (2 * s - 1))  # noqa: E731
    rows = row_positions(spacing)
    assert rows[0] == 0.0 and rows[-1] == 1.0 and np.all(np.diff(rows) > 0)
    # integral of 1 / lambda between consecutive rows is the same for every gap, Lambda(1) / M
    fine = np.linspace(0, 1, 200001)
    cumulative = np.concatenate([[0], np.cumsum(0.5 * (1 / spacing(fine[1:]) + 1 / spacing(fine[:-1])) * np.diff(fine))])
    gaps = np.diff(np.interp(rows, fine, cumulative))
    assert np.allclose(gaps, cumulative[-1] / len(gaps), rtol=1e-3)
    assert abs(gaps.mean() - 1) <= 0.5 / len(gaps) + 1e-3  # M = round(Lambda(1))


@settings(max_examples=30)
@given(st.floats(0.03, 0.3), st.floats(-1e-3, 1e-3))
def test_small_changes_of_lambda_move_rows_little(base, change):
    rows = row_positions(lambda s: np.full_like(s, base) + 0.02 * np.sin(5 * s))
    moved = row_positions(lambda s: np.full_like(s, base) + 0.02 * np.sin(5 * s) + change * s)
    if len(rows) == len(moved):  # the row count changes only where Lambda(1) crosses a half-integer
        assert np.abs(rows - moved).max() <= 60 * abs(change) + 1e-12


def test_hull_is_one_welded_mesh_open_only_at_the_base(hull):
    local, mesh = hull
    vertices = mesh.evaluate(local)
    loops = boundary_loops(mesh.faces)
    assert len(loops) == 1
    assert np.all(np.abs(vertices[loops[0], 2]) < 0.01)  # the base ring, z = 0 in the template frame
    edges, counts = unique_edges(mesh.faces)
    assert counts.max() == 2  # manifold
    tip = np.argmax(vertices[:, 2])
    assert np.isclose(vertices[tip, 2], 1.0, atol=1e-3) and np.sum(np.isclose(vertices[:, 2], vertices[tip, 2])) == 1


def test_hull_is_consistently_oriented_outward(hull):
    local, mesh = hull
    vertices = mesh.evaluate(local)
    # cap the base ring with a fan to its centre: a closed surface trimesh can judge independently
    ring = boundary_loops(mesh.faces)[0]
    centre = len(vertices)
    cap = np.stack([np.full(len(ring), centre), np.roll(ring, -1), ring], 1)
    closed = trimesh.Trimesh(np.vstack([vertices, vertices[ring].mean(0)]), np.vstack([mesh.faces, cap]), process=False)
    if not closed.is_winding_consistent:
        cap = cap[:, [0, 2, 1]]
        closed = trimesh.Trimesh(closed.vertices, np.vstack([mesh.faces, cap]), process=False)
    assert closed.is_watertight and closed.is_winding_consistent
    assert closed.volume > 0
    # outward: face normals point away from the axis on average
    centroids = vertices[mesh.faces].mean(1)
    normals = np.cross(vertices[mesh.faces[:, 1]] - vertices[mesh.faces[:, 0]], vertices[mesh.faces[:, 2]] - vertices[mesh.faces[:, 0]])
    radial = centroids - [0, 0, 0.5]
    assert np.mean(np.einsum("ij,ij->i", normals, radial) > 0) > 0.95


def test_hull_quality_at_every_preset():
    local = floret_surface().local_patches()
    for quality in ("draft", "normal", "fine"):
        mesh = mesh_surface_template(local, "floret", quality)
        report = mesh_quality(mesh.evaluate(local), mesh.faces)
        assert report.min_angle >= 5.0, quality
        assert report.median_min_angle >= 30.0, quality
        assert report.degenerate_triangles == 0 and report.boundary_loops == 1 and report.nonmanifold_edges == 0


@pytest.mark.parametrize("surface", [leaf_surface(), glume_surface()], ids=["leaf", "glume"])
def test_sheets_mesh_into_one_disc(surface):
    local = surface.local_patches()
    name = "leaf" if surface.patch_names == ("leaf",) else "glume"
    mesh = mesh_surface_template(local, name, "normal")
    report = mesh_quality(mesh.evaluate(local), mesh.faces)
    assert report.boundary_loops == 1 and report.nonmanifold_edges == 0 and report.degenerate_triangles == 0
    assert report.min_angle >= 5.0
    # Euler characteristic of a disc
    n_edges = len(unique_edges(mesh.faces)[0])
    assert mesh.n_vertices - n_edges + mesh.n_faces == 1


def test_topology_is_fixed_and_vertices_follow_moved_control_points(hull):
    local, mesh = hull
    again = mesh_surface_template(local, "floret", "normal")
    assert np.array_equal(again.uv, mesh.uv) and np.array_equal(again.faces, mesh.faces)
    rng = np.random.default_rng(0)
    moved = local + rng.normal(scale=0.02, size=local.shape)
    positions = mesh.evaluate(moved)
    for patch in range(4):
        on_patch = mesh.patch == patch
        assert np.allclose(positions[on_patch], BezierPatch(moved[patch]).evaluate(mesh.uv[on_patch]), atol=1e-12)
    # scaling the nets scales the mesh and keeps the welds
    assert np.allclose(mesh.evaluate(local * [2, 3, 4]), mesh.evaluate(local) * [2, 3, 4], atol=1e-12)


def test_density_follows_lambda_and_eta():
    local = floret_surface().local_patches()
    coarse = repolygonize(local, lambda s: np.full_like(s, 0.2), lambda s: np.full_like(s, 3.0))
    fine = repolygonize(local, lambda s: np.full_like(s, 0.05), lambda s: np.full_like(s, 3.0))
    assert len(coarse.rows) == 6 and len(fine.rows) == 21
    # 3 vertices per quarter row shared at the meridians: 8 per row around, one at the tip
    assert coarse.n_vertices == 8 * 5 + 1 and fine.n_vertices == 8 * 20 + 1


def test_measured_density_for_any_surface_meets_the_quality_bar():
    local = floret_surface().local_patches()
    density = surface_density(None, "normal", local_patches=local)
    mesh = repolygonize(local, density.spacing, density.count)
    report = mesh_quality(mesh.evaluate(local), mesh.faces)
    assert report.min_angle >= 5.0 and report.median_min_angle >= 30.0 and report.boundary_loops == 1
