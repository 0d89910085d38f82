"""Built-in and user key poses of organ templates."""

from math import comb

import numpy as np
import pytest

from spica.errors import InputError, TopologyError
from scipy.spatial import ConvexHull

from spica.growth.keyposes import (BUILTIN_ORGANS, FILLED_ROUNDNESS, KeyPoses, _flare, _hull_extent, _plumped,
                                   _scaled, builtin_key_poses, key_poses_from_surface_files)
from spica.surfaces.templates import floret_surface
from spica.surfaces.lstudio import Surface, write_surface
from spica.surfaces.tables import table1_grain_hull


def evaluate_surface(nets, n=25):
    """Independent Bernstein evaluation of (..., P, 4, 4, 3) patches on an n x n grid -> (..., P * n * n, 3)."""
    g = np.linspace(0, 1, n)
    basis = np.stack([comb(3, i) * g**i * (1 - g) ** (3 - i) for i in range(4)], axis=1)  # (n, 4)
    points = np.einsum("ui,vj,...pijc->...puvc", basis, basis, nets)
    return points.reshape(*nets.shape[:-4], -1, 3)


@pytest.mark.parametrize("organ", BUILTIN_ORGANS)
def test_builtin_poses_are_reproduced_at_their_key_times(organ):
    poses = builtin_key_poses(organ)
    assert 2 <= poses.n_poses <= 3
    assert np.all(np.diff(poses.key_times) > 0)
    out = poses.at(poses.key_times)
    assert np.max(np.abs(out - poses.nets)) <= 1e-12 * np.abs(poses.nets).max()
    # the contact point is at the origin and the organ runs along +z
    z = poses.nets[..., 2].reshape(poses.n_poses, -1)
    assert np.all(z.max(axis=1) > 4.0)
    assert np.all(np.abs(z.min(axis=1)) < 0.05 * z.max(axis=1))
    assert np.all(np.abs(poses.interpolator.key_points[:, 0, 2]) < 0.05 * z.max(axis=1))


def test_floret_hull_sizes_follow_the_cultivar():
    poses = builtin_key_poses("floret")
    surfaces = evaluate_surface(poses.nets)
    extent = np.ptp(surfaces, axis=1)            # (3 poses, xyz)
    young, anthesis, filled = extent
    assert 10.0 <= filled[2] <= 11.0 and 4.0 <= filled[0] <= 5.0 and 4.0 <= filled[1] <= 5.0
    assert young[2] < anthesis[2] <= filled[2]                      # full length at anthesis
    assert anthesis[0] < filled[0] and anthesis[1] < filled[1]     # narrow until filled
    # the grain at maturity (6.5 x 3.4 x 3.0 mm) fits inside the filled hull
    assert filled[2] > 6.5 and filled[0] > 3.4 and filled[1] > 3.0
    # the base ring is centred on the origin
    ring = poses.nets[:, 0, 0, :]   # row 0 of patch 0 lies on the base ring
    assert np.all(np.abs(ring[..., 2]) < 0.05)
    for k in range(3):
        centre = poses.interpolator.key_points[k, 0]
        assert np.linalg.norm(centre[:2]) < 0.05 and abs(centre[2]) < 0.05


def test_floret_hull_stays_welded_and_keeps_table1_layout():
    poses = builtin_key_poses("floret")
    # poses are pointwise images of Table 1 (scaled, flared, rounded): the same control points coincide
    hull = table1_grain_hull().reshape(-1, 3)
    _, inverse_table = np.unique(hull, axis=0, return_inverse=True)
    for net in poses.nets:
        _, inverse = np.unique(net.reshape(-1, 3), axis=0, return_inverse=True)
        assert len(np.unique(inverse)) == 49
        assert np.array_equal(inverse.reshape(-1)[:, None] == inverse.reshape(-1)[None],
                              inverse_table.reshape(-1)[:, None] == inverse_table.reshape(-1)[None])
    out = poses.at(np.linspace(-100, 400, 26))
    assert np.array_equal(out[:, 0, 3, :], out[:, 1, 0, :])
    assert np.array_equal(out[:, 0, :, 0], out[:, 2, :, 3])
    assert np.array_equal(out[:, 1, :, 0], out[:, 3, :, 3])
    assert np.array_equal(out[:, 2, 3, :], out[:, 3, 0, :])


def test_plumping_takes_a_diamond_to_the_ellipse_through_its_ridges():
    rng = np.random.default_rng(5)
    a, b = 2.3, 1.7
    t = rng.uniform(-1, 1, 200)
    signs = rng.choice([-1.0, 1.0], 200)
    u, v = t, signs * (1 - np.abs(t))                          # on the diamond |u| + |v| = 1
    net = np.stack([a * u, b * v, rng.uniform(0, 9, 200)], axis=-1)
    net[0] = [a, 0.0, 1.0]                                      # the ridges set the half-extents
    net[1] = [0.0, -b, 2.0]
    round_ = _plumped(net, 1.0)
    assert np.allclose((round_[:, 0] / a) ** 2 + (round_[:, 1] / b) ** 2, 1.0, atol=1e-12)
    assert np.array_equal(round_[:, 2], net[:, 2])              # heights stay
    assert np.allclose(round_[:2], net[:2])                     # ridge points stay
    assert np.array_equal(_plumped(net, 0.0), net)
    half = _plumped(net, 0.5)                                   # part way: between the two
    r_half = np.hypot(half[:, 0] / a, half[:, 1] / b)
    r_diamond = np.hypot(u, v)
    assert np.all((r_half >= r_diamond - 1e-12) & (r_half <= 1 + 1e-12))


def _section_fill(points, height):
    """Convex-hull area of the surface points near a relative height over their bounding box area."""
    z = points[:, 2] / points[:, 2].max()
    band = points[np.abs(z - height) < 0.02, :2]
    return ConvexHull(band).volume / np.ptp(band, axis=0).prod()


def test_filled_floret_hull_is_rounded_out_by_its_grain():
    # Table 1's ridged section fills about half its box (a diamond); the filled hull, which the
    # swollen grain rounds out, fills clearly more, with the extents unchanged
    poses = builtin_key_poses("floret")
    young, anthesis, filled = evaluate_surface(poses.nets, 121)
    assert FILLED_ROUNDNESS > 0
    for height in (0.3, 0.5):
        assert _section_fill(young, height) < 0.56 and _section_fill(anthesis, height) < 0.56
        assert _section_fill(filled, height) > 0.6
    ridged = evaluate_surface(_flare(_scaled(floret_surface().local_patches(), 4.6, 4.2, 10.8, _hull_extent()),
                                     0.10, 0.6, 0.9), 121)
    # (Table 1's ridges lie a little off the axes, so they move a little; the turtle's requested
    # size is the filled pose's extent in any case)
    assert np.ptp(filled, axis=0) == pytest.approx(np.ptp(ridged, axis=0), rel=0.05)


def test_cylinder_radii_are_linear_between_poses():
    poses = builtin_key_poses("awn")
    assert poses.radii.shape == (3, poses.nets.shape[3])
    times = poses.key_times
    middle = 0.5 * (times[1] + times[2])
    assert np.allclose(poses.radii_at(middle), 0.5 * (poses.radii[1] + poses.radii[2]), rtol=1e-14)
    assert np.array_equal(poses.radii_at(times[0] - 50), poses.radii[0])
    assert poses.radii_at([0.0, 1e6]).shape == (2, poses.nets.shape[3])
    with pytest.raises(InputError):
        builtin_key_poses("glume").radii_at(0.0)
    with pytest.raises(InputError, match="no built-in key poses"):
        builtin_key_poses("stem")


def test_awn_elongates_and_curls():
    poses = builtin_key_poses("awn")
    times = np.linspace(-100, 720, 42)
    axis = poses.at(times)[:, 0, 0]
    lengths = np.linalg.norm(np.diff(axis, axis=1), axis=-1).sum(axis=1)
    growing = times <= 0
    assert np.all(np.diff(lengths[growing]) > 0) and lengths[0] < 0.8 * lengths[-1]
    # after anthesis only the curl changes (the chords of a more curved arc are a hair shorter)
    assert np.ptp(lengths[~growing]) < 1e-4 * lengths[-1]
    assert axis[-1, -1, 0] > axis[0, -1, 0]  # the tip swings further out as it dries


def _surface_file(path, patches, neighbours=None):
    kwargs = {} if neighbours is None else {"neighbours": neighbours}
    write_surface(path, Surface(patches, contact_point=np.zeros(3), end_point=np.array([0, 0, 1.0]),
                                heading=np.array([0, 0, 1.0]), up=np.array([0, 1.0, 0]), size=1.0, **kwargs))


def test_user_key_poses_from_s_files(tmp_path):
    hull = table1_grain_hull() / 50.0
    files = [tmp_path / "young.s", tmp_path / "old.s"]
    _surface_file(files[0], hull)
    _surface_file(files[1], hull * np.array([1.4, 1.3, 1.1]))
    poses = key_poses_from_surface_files("floret", files, [-100, 400], unit=2.0)
    assert poses.names == tuple(str(f) for f in files)
    expected = np.stack([hull, hull * np.array([1.4, 1.3, 1.1])]) * 2.0
    assert np.allclose(poses.nets, expected, rtol=1e-15, atol=1e-13)
    middle = poses.at(150.0)
    assert np.array_equal(middle[0, 3, :], middle[1, 0, :])


def test_user_key_poses_with_different_layouts_are_refused(tmp_path):
    hull = table1_grain_hull() / 50.0
    first, fewer, torn = tmp_path / "a.s", tmp_path / "b.s", tmp_path / "c.s"
    _surface_file(first, hull)
    _surface_file(fewer, hull[:3])
    with pytest.raises(TopologyError, match="has 3 patches") as info:
        key_poses_from_surface_files("floret", [first, fewer], [0, 1])
    assert info.value.path == str(fewer)
    broken = hull.copy()
    broken[1, 0, 1] += 0.5          # tears the seam shared with row 3 of patch 0
    _surface_file(torn, broken)
    with pytest.raises(TopologyError, match="welded") as info:
        key_poses_from_surface_files("floret", [first, torn], [0, 1])
    assert info.value.path == str(torn) and str(torn) in str(info.value)


def test_user_key_poses_that_cannot_be_interpolated_name_the_file(tmp_path):
    net = np.zeros((1, 4, 4, 3))
    net[0, :, :, 0] = np.linspace(-1, 1, 4)[:, None]
    net[0, :, :, 2] = np.linspace(0, 3, 4)[None, :]
    folded = net.copy()
    folded[0, :, 3, 2] = 1.0   # the last segment points straight back down in the second pose
    a, b = tmp_path / "straight.s", tmp_path / "folded.s"
    _surface_file(a, net)
    _surface_file(b, folded)
    with pytest.raises(InputError, match="folded.s"):
        key_poses_from_surface_files("leaf", [a, b], [0, 1])


def test_key_poses_validate_shapes():
    with pytest.raises(TopologyError):
        KeyPoses("leaf", [0, 1], np.zeros((2, 4, 4, 3)))
    with pytest.raises(InputError, match="one time per pose"):
        KeyPoses("leaf", [0, 1, 2], np.ones((2, 1, 4, 4, 3)))
