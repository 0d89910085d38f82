"""Key-pose interpolation: exactness, linear lengths, rotation-minimizing frames, rigidity, refusals."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from spica.errors import InputError
from spica.growth import interpolate_control_net, interpolate_patches, patch_tree
from spica.surfaces.tables import table1_grain_hull


def smooth_net(rng, p, q, *, bend=0.35, base=None):
    """p polylines of q points heading roughly +z, each segment turning by well under 90 degrees.

    Poses of one organ share their layout: pass the base points of the first pose (they are
    jittered) so that the base region is recognisably the same organ.
    """
    steps = rng.normal(size=(p, q - 1, 3)) * bend
    steps[..., 2] = 0.0
    directions = np.cumsum(steps, axis=1) * 0.6 + np.array([0.0, 0.0, 1.0])
    directions /= np.linalg.norm(directions, axis=-1, keepdims=True)
    lengths = rng.uniform(0.3, 2.0, size=(p, q - 1, 1))
    if base is None:
        base = np.concatenate([rng.normal(size=(p, 1, 2)), np.zeros((p, 1, 1))], axis=-1)
    else:
        base = base + rng.normal(size=base.shape) * 0.15
    return np.concatenate([base, base + np.cumsum(directions * lengths, axis=1)], axis=1)


def organ_poses(rng, k, p, q):
    first = smooth_net(rng, p, q)
    return np.stack([first] + [smooth_net(rng, p, q, base=first[:, :1]) for _ in range(k - 1)])


def segment_lengths(nets):
    return np.linalg.norm(np.diff(nets, axis=-2), axis=-1)


def unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def double_reflection_transport(frame, a, b):
    """Oracle: carry a frame from unit tangent a to b by two Householder reflections.

    The first reflection (normal a - b) swaps a and b; the second (normal perpendicular to b inside
    the plane of a and b) restores b. Both mirror planes contain a x b, so the product is the
    rotation about a x b taking a to b: parallel transport with no twist about the tangent.
    """
    if np.allclose(a, b, atol=1e-15):
        return frame
    n1 = unit(a - b)
    h1 = np.eye(3) - 2 * np.outer(n1, n1)
    n2 = unit(np.cross(b, np.cross(a, b)))
    h2 = np.eye(3) - 2 * np.outer(n2, n2)
    return h2 @ h1 @ frame


nets_and_times = st.tuples(
    st.integers(0, 2**32 - 1), st.integers(1, 4), st.integers(2, 6), st.integers(2, 3),
    st.lists(st.floats(0.1, 50.0), min_size=2, max_size=2))


@settings(max_examples=60)
@given(nets_and_times)
def test_key_poses_are_reproduced_exactly(case):
    seed, p, q, k, gaps = case
    rng = np.random.default_rng(seed)
    nets = organ_poses(rng, k, p, q)
    key_times = np.concatenate([[-3.0], -3.0 + np.cumsum(gaps[: k - 1])])
    out = interpolate_control_net(nets, key_times, key_times)
    scale = np.abs(nets).max()
    assert out.shape == nets.shape
    assert np.max(np.abs(out - nets)) <= 1e-12 * scale


@settings(max_examples=60)
@given(nets_and_times, st.lists(st.floats(0.0, 1.0), min_size=1, max_size=8))
def test_segment_lengths_are_linear_in_the_parameter(case, fractions):
    seed, p, q, _, gaps = case
    rng = np.random.default_rng(seed)
    nets = organ_poses(rng, 2, p, q)
    key_times = np.array([10.0, 10.0 + gaps[0]])
    s = np.array(fractions)
    out = interpolate_control_net(nets, key_times, key_times[0] + s * gaps[0])
    expected = (1 - s)[:, None, None] * segment_lengths(nets[0]) + s[:, None, None] * segment_lengths(nets[1])
    assert np.max(np.abs(segment_lengths(out) - expected)) <= 1e-12 * np.abs(nets).max()


@settings(max_examples=40)
@given(nets_and_times, st.floats(0.0, 1.0))
def test_frames_are_rotation_minimizing_and_directions_slerped(case, s):
    seed, p, q, _, _ = case
    rng = np.random.default_rng(seed)
    nets = organ_poses(rng, 2, p, q)
    out, frames = interpolate_control_net(nets, [0.0, 1.0], s, return_frames=True)
    assert frames.shape == (p, q - 1, 3, 3)
    tangents = unit(np.diff(out, axis=-2))
    # orthonormal, right-handed, third column along the segment
    assert np.allclose(np.swapaxes(frames, -1, -2) @ frames, np.eye(3), atol=1e-12)
    assert np.allclose(np.linalg.det(frames), 1.0, atol=1e-12)
    assert np.allclose(frames[..., :, 2], tangents, atol=1e-10)
    # consecutive frames differ by the twist-free transport (independent double-reflection oracle)
    for a in range(p):
        for j in range(q - 2):
            carried = double_reflection_transport(frames[a, j], tangents[a, j], tangents[a, j + 1])
            assert np.allclose(carried, frames[a, j + 1], atol=1e-9)
    # the direction of each segment relative to the previous frame is the slerp of the key poses'
    _, key_frames = interpolate_control_net(nets, [0.0, 1.0], [0.0, 1.0], return_frames=True)
    key_tangents = unit(np.diff(nets, axis=-2))

    def relative(f, t):
        return np.einsum("apji,apj->api", f[:, :-1], t[:, 1:])

    rel_a, rel_b = relative(key_frames[0], key_tangents[0]), relative(key_frames[1], key_tangents[1])
    theta = np.arccos(np.clip(np.sum(rel_a * rel_b, axis=-1), -1, 1))[..., None]
    with np.errstate(invalid="ignore", divide="ignore"):
        textbook = (np.sin((1 - s) * theta) * rel_a + np.sin(s * theta) * rel_b) / np.sin(theta)
    textbook = np.where(theta < 1e-7, unit((1 - s) * rel_a + s * rel_b), textbook)
    assert np.allclose(relative(frames, tangents), textbook, atol=1e-8)


def test_planar_poses_stay_in_their_plane():
    # an organ that only bends in the x-z plane must never leave it (a twist would)
    angles_a = np.radians([0, 10, 25, 45])
    angles_b = np.radians([5, -20, 30, 80])

    def planar(angles, lengths):
        steps = np.stack([np.sin(angles), np.zeros(4), np.cos(angles)], axis=1) * lengths[:, None]
        return np.concatenate([[[0.0, 0, 0]], np.cumsum(steps, axis=0)])[None]

    nets = np.stack([planar(angles_a, np.array([1.0, 1, 1, 1])), planar(angles_b, np.array([2.0, 1, 3, 0.5]))])
    out = interpolate_control_net(nets, [0.0, 1.0], np.linspace(0, 1, 21))
    assert np.max(np.abs(out[..., 1])) < 1e-14


def test_length_only_change_keeps_every_direction():
    rng = np.random.default_rng(7)
    a = smooth_net(rng, 3, 5)
    directions = unit(np.diff(a, axis=1))
    lengths = rng.uniform(0.5, 3.0, size=(3, 4, 1))
    b = np.concatenate([a[:, :1], a[:, :1] + np.cumsum(directions * lengths, axis=1)], axis=1)
    out = interpolate_control_net(np.stack([a, b]), [0.0, 1.0], np.linspace(0, 1, 9))
    assert np.allclose(unit(np.diff(out, axis=-2)), directions, atol=1e-12)


@settings(max_examples=40)
@given(st.integers(0, 2**32 - 1), st.integers(2, 4), st.integers(2, 5),
       st.floats(0.05, 2.9), st.floats(-5, 5))
def test_rigidly_moved_pose_interpolates_through_rigid_motions(seed, p, q, angle, shift):
    rng = np.random.default_rng(seed)
    a = smooth_net(rng, p, q, bend=0.8)
    axis = unit(rng.normal(size=3))
    rotation = Rotation.from_rotvec(angle * axis)
    b = rotation.apply(a.reshape(-1, 3)).reshape(a.shape) + shift * unit(rng.normal(size=3))
    s = np.linspace(0, 1, 6)
    out = interpolate_control_net(np.stack([a, b]), [0.0, 1.0], s)
    points_a = a.reshape(-1, 3)
    distances = np.linalg.norm(points_a[:, None] - points_a[None], axis=-1)
    scale = np.abs(a).max() + abs(shift)
    for fraction, net in zip(s, out):
        points = net.reshape(-1, 3)
        assert np.allclose(np.linalg.norm(points[:, None] - points[None], axis=-1), distances, atol=1e-11 * scale)
        # the rotation travels along the geodesic: its angle grows linearly with s (scipy as oracle)
        fitted, _ = Rotation.align_vectors(points - points.mean(0), points_a - points_a.mean(0))
        assert fitted.magnitude() == pytest.approx(fraction * angle, abs=1e-9)


def test_clamping_and_shapes():
    rng = np.random.default_rng(3)
    nets = organ_poses(rng, 3, 2, 4)
    key_times = [0.0, 1.0, 4.0]
    assert interpolate_control_net(nets, key_times, 2.0).shape == (2, 4, 3)
    assert interpolate_control_net(nets, key_times, [2.0]).shape == (1, 2, 4, 3)
    out = interpolate_control_net(nets, key_times, [-100.0, -1e-9, 4.0 + 1e-9, 1e9])
    scale = np.abs(nets).max()
    assert np.max(np.abs(out[0] - nets[0])) <= 1e-12 * scale
    assert np.max(np.abs(out[1] - nets[0])) <= 1e-12 * scale
    assert np.max(np.abs(out[2] - nets[2])) <= 1e-12 * scale
    assert np.max(np.abs(out[3] - nets[2])) <= 1e-12 * scale
    # a single key pose is constant in time
    assert np.array_equal(interpolate_control_net(nets[:1], [5.0], [0.0, 9.0]), np.stack([nets[0]] * 2))


def test_interpolation_is_continuous_across_a_middle_key_pose():
    rng = np.random.default_rng(11)
    nets = organ_poses(rng, 3, 3, 4)
    before, at, after = interpolate_control_net(nets, [0.0, 1.0, 2.0], [1.0 - 1e-9, 1.0, 1.0 + 1e-9])
    assert np.max(np.abs(before - at)) < 1e-6 and np.max(np.abs(after - at)) < 1e-6


def test_zero_length_segments_grow_linearly():
    a = np.array([[[0.0, 0, 0], [0, 0, 1], [0, 0, 1], [0, 0, 2]]])   # a collapsed middle segment
    b = np.array([[[0.0, 0, 0], [0, 0, 1], [1, 0, 1], [1, 0, 3]]])
    s = np.linspace(0, 1, 5)
    out = interpolate_control_net(np.stack([a, b]), [0.0, 1.0], s)
    expected = (1 - s)[:, None] * segment_lengths(a[0]) + s[:, None] * segment_lengths(b[0])
    assert np.allclose(segment_lengths(out[:, 0]), expected, atol=1e-14)
    assert np.allclose(out[0], a, atol=1e-14) and np.allclose(out[-1], b, atol=1e-14)


def test_collinear_straight_poses_stay_straight():
    a = np.array([[[0.0, 0, 0], [0, 0, 1], [0, 0, 2], [0, 0, 3]]])
    b = np.array([[[0.0, 0, 0], [0, 0, 2], [0, 0, 5], [0, 0, 6]]])
    out = interpolate_control_net(np.stack([a, b]), [0.0, 1.0], np.linspace(0, 1, 5))
    assert np.max(np.abs(out[..., :2])) < 1e-15


def test_nearly_opposite_directions_are_refused_with_an_explanation():
    # the second segment swings by ~179 degrees while the third keeps pointing to +y
    a = np.array([[[0.0, 0, 0], [0, 0, 2], [1, 0, 2.0], [1, 1, 2]]])
    b = np.array([[[0.0, 0, 0], [0, 0, 2], [-1, 0, 2.01], [-1, 1, 2.01]]])
    with pytest.raises(InputError, match=r"point 1 to polyline 0, point 2 turns by 179\.\d degrees"
                                         r".*intermediate key pose") as info:
        interpolate_control_net(np.stack([a, b]), [0.0, 10.0], 5.0)
    assert info.value.parameter == "nets"
    assert "key pose 0 (t = 0)" in str(info.value) and "key pose 1 (t = 10)" in str(info.value)
    # the same change spread over an intermediate pose is accepted
    middle = np.array([[[0.0, 0, 0], [0, 0, 2], [0, 0, 3.0], [0, 1, 3]]])
    interpolate_control_net(np.stack([a, middle, b]), [0.0, 5.0, 10.0], 2.0)


def test_a_rigid_half_turn_is_refused_as_a_whole():
    # B is A turned by 180 degrees about z: the segments agree, the organ as a whole cannot slerp
    a = np.array([[[0.0, 0, 0], [0, 0, 1], [1, 0, 1.0]]])
    b = np.array([[[0.0, 0, 0], [0, 0, 1], [-1, 0, 1.0]]])
    with pytest.raises(InputError, match="as a whole turns by 180.0 degrees"):
        interpolate_control_net(np.stack([a, b]), [0.0, 10.0], 5.0)


def test_hairpins_and_half_turns_are_refused():
    hairpin = np.array([[[0.0, 0, 0], [0, 0, 1], [0.01, 0, 0.0]]])
    with pytest.raises(InputError, match="folds back"):
        interpolate_control_net(np.stack([hairpin, hairpin]), [0.0, 1.0], 0.5)
    rng = np.random.default_rng(5)
    a = smooth_net(rng, 3, 4, bend=0.8)
    flipped = Rotation.from_rotvec([0, np.radians(179), 0]).apply(a.reshape(-1, 3)).reshape(a.shape)
    with pytest.raises(InputError, match="as a whole turns by 179"):
        interpolate_control_net(np.stack([a, flipped]), [0.0, 1.0], 0.5)


@pytest.mark.parametrize("nets, key_times, t, parameter", [
    (np.zeros((2, 3, 3)), [0, 1], 0.5, "nets"),                       # missing an axis
    (np.zeros((2, 1, 1, 3)), [0, 1], 0.5, "nets"),                    # one point is no polyline
    (np.full((2, 1, 3, 3), np.nan), [0, 1], 0.5, "nets"),
    (np.zeros((2, 1, 3, 3)), [0, 0], 0.5, "key_times"),
    (np.zeros((2, 1, 3, 3)), [1, 0], 0.5, "key_times"),
    (np.zeros((2, 1, 3, 3)), [0, 1, 2], 0.5, "key_times"),
    (np.zeros((2, 1, 3, 3)), [0, 1], [[0.5]], "t"),
    (np.zeros((2, 1, 3, 3)), [0, 1], np.inf, "t"),
])
def test_invalid_input(nets, key_times, t, parameter):
    nets = np.array(nets, dtype=float)
    if nets.shape == (2, 1, 3, 3) and np.all(np.isfinite(nets)):
        nets[:, :, :, 2] = [0, 1, 2]
    with pytest.raises(InputError) as info:
        interpolate_control_net(nets, key_times, t)
    assert info.value.parameter == parameter


# ---------------------------------------------------------------- the welded grain hull


def hull_poses():
    hull = table1_grain_hull()
    fat = hull * np.array([1.3, 1.1, 0.9])
    # bend the upper half sideways and swell it: a non-rigid, non-affine change
    bent = fat.copy()
    height = np.clip((bent[..., 2] + 130.5) / 556.0, 0, 1)
    bent[..., 0] += 60.0 * height**2
    bent[..., :2] *= (1 + 0.2 * np.sin(np.pi * height))[..., None]
    return np.stack([hull, fat, bent])


def test_hull_tree_runs_from_the_base_ring_to_the_tip():
    hull = table1_grain_hull()
    tree = patch_tree(hull)
    points = tree.gather(hull[None])[0]
    assert tree.n_nodes == 1 + 49
    base = points[tree.base_nodes]
    assert len(base) == 24 and np.all(base[:, 2] < -120)
    others = np.setdiff1d(np.arange(1, 50), tree.base_nodes)
    assert np.all(points[others, 2] > 70)
    tip = tree.node_of[0, 3, 0]
    assert tree.node_of[1, 0, 0] == tip == tree.node_of[2, 3, 3] == tree.node_of[3, 0, 3]
    assert tree.depth[tip] == tree.depth.max() == 4  # spoke + three diagonal steps


def test_hull_seams_stay_welded_at_every_time():
    poses = hull_poses()
    out = interpolate_patches(poses, [-100.0, 0.0, 400.0], np.linspace(-150, 450, 41))
    assert out.shape == (41, 4, 4, 4, 3)
    seams = [(out[:, 0, 3, :], out[:, 1, 0, :]), (out[:, 0, :, 0], out[:, 2, :, 3]),
             (out[:, 1, :, 0], out[:, 3, :, 3]), (out[:, 2, 3, :], out[:, 3, 0, :])]
    for first, second in seams:
        assert np.array_equal(first, second)
    tips = np.stack([out[:, 0, 3, 0], out[:, 1, 0, 0], out[:, 2, 3, 3], out[:, 3, 0, 3]])
    assert np.all(tips == tips[0])
    at_keys = interpolate_patches(poses, [-100.0, 0.0, 400.0], [-100.0, 0.0, 400.0])
    assert np.max(np.abs(at_keys - poses)) <= 1e-12 * np.abs(poses).max()


def test_independent_patch_interpolation_would_tear_the_hull():
    # the reason for the welded tree: per-patch polylines pull the seams apart between poses
    poses = hull_poses()[1:]
    middle = np.stack([interpolate_control_net(poses[:, k], [0.0, 1.0], 0.5) for k in range(4)])
    assert np.max(np.abs(middle[0, 3, :] - middle[1, 0, :])) > 1.0
