"""Key-pose interpolation: exactness, linear lengths, rotation-minimizing frames, rigidity, refusals."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial.transform import Rotation

from spica.errors import InputError
from spica.growth import (BUILTIN_ORGANS, KeyPoses, builtin_key_poses, interpolate_control_net, interpolate_patches,
                          patch_tree)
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


# ---------------------------------------------------------------- a net moves as one body


def pairwise_distances(net):
    points = net.reshape(-1, 3)
    return np.linalg.norm(points[:, None] - points[None], axis=-1)


def relative_distance_error(a, nets):
    """Largest change of any distance between control points of a, over nets (T, ...), relative to a's size."""
    reference = pairwise_distances(a)
    return max(np.max(np.abs(pairwise_distances(net) - reference)) for net in nets) / reference.max()


def base_centroid(net):
    return net.reshape(-1, net.shape[-2], 3)[:, 0].mean(axis=0)


def rigid_path(a, b, rotation, s):
    """Oracle of the documented motion: c(s) + exp(s log R) (a - c_a), c the centroid of the base points."""
    centre = (1 - s) * base_centroid(a) + s * base_centroid(b)
    turn = Rotation.from_rotvec(s * rotation.as_rotvec())
    return centre + turn.apply((a - base_centroid(a)).reshape(-1, 3)).reshape(a.shape)


def shortest_arc(a, b):
    """The rotation of smallest angle taking unit vector a to unit vector b (axis a x b)."""
    axis = np.cross(a, b)
    return Rotation.from_rotvec(unit(axis) * np.arctan2(np.linalg.norm(axis), a @ b))


def is_collinear(net):
    """Every control point on one line (independent of spica: singular values of the centred points)."""
    points = net.reshape(-1, 3)
    singular = np.linalg.svd(points - points.mean(axis=0), compute_uv=False)
    return singular[1] <= 1e-10 * singular[0]


def line_direction(net):
    first = net.reshape(-1, net.shape[-2], 3)[0]
    return unit(first[-1] - first[0])


def near_line_net(rng, p, q, spread):
    """p polylines of q points climbing one random line, each point off it by up to ``spread`` sideways.

    The base points share one height, so the spokes from their centroid are sideways; segments are
    0.5-2 long and, for spread <= 0.3, within 60 degrees of the line (no hairpins).
    """
    axis = unit(rng.normal(size=3))
    across = np.linalg.svd(axis[None])[2][1:]                      # (2, 3) orthonormal, perpendicular
    heights = np.concatenate([np.zeros((p, 1)), np.cumsum(rng.uniform(0.5, 2.0, size=(p, q - 1)), axis=1)], axis=1)
    offsets = rng.uniform(-1.0, 1.0, size=(p, q, 2)) * spread
    return rng.normal(size=3) * 3 + heights[..., None] * axis + offsets @ across


def test_the_issue_example_four_straight_polylines_from_a_ring_turn_as_one_body():
    # point (a, k) = ((1 + 0.3k) cos(30a deg), (1 + 0.3k) sin(30a deg), 2k); before the fix each
    # polyline turned on its own and distances held only to 8e-3 at t = 0.5
    k = np.arange(4.0)
    angle = np.radians(30.0 * np.arange(4))[:, None]
    radius = 1 + 0.3 * k
    a = np.stack([radius * np.cos(angle), radius * np.sin(angle), np.broadcast_to(2.0 * k, (4, 4))], axis=-1)
    rotation = Rotation.from_rotvec(2.5 * unit(np.array([1.0, 2.0, 0.5])))
    b = rotation.apply(a.reshape(-1, 3)).reshape(a.shape) + np.array([3.0, -1.0, 2.0])
    s = np.array([0.0, 0.25, 0.5, 0.75, 1.0])
    out, frames = interpolate_control_net(np.stack([a, b]), [0.0, 1.0], s, return_frames=True)
    assert relative_distance_error(a, out) <= 1e-9
    scale = np.abs(b).max()
    for fraction, net, frame in zip(s, out, frames):
        assert np.max(np.abs(net - rigid_path(a, b, rotation, fraction))) <= 1e-9 * scale
        turn = Rotation.from_rotvec(fraction * rotation.as_rotvec()).as_matrix()
        assert np.allclose(frame, turn @ frames[0], atol=1e-9)
    assert np.max(np.abs(out[[0, -1]] - np.stack([a, b]))) <= 1e-12 * scale


@settings(max_examples=120)
@given(st.integers(0, 2**32 - 1), st.integers(1, 4), st.integers(2, 6),
       st.one_of(st.just(0.0), st.floats(-5.0, np.log10(0.3)).map(lambda x: 10.0**x)),
       st.floats(0.05, 2.9), st.lists(st.floats(0.0, 1.0), min_size=1, max_size=4))
def test_rigid_pairs_of_random_nets_move_rigidly_along_the_interpolated_rotation(seed, p, q, spread, angle,
                                                                                 fractions):
    rng = np.random.default_rng(seed)
    a = near_line_net(rng, p, q, spread)
    rotation = Rotation.from_rotvec(angle * unit(rng.normal(size=3)))
    b = rotation.apply(a.reshape(-1, 3)).reshape(a.shape) + rng.normal(size=3) * 5
    s = np.array([0.0, 1.0, *fractions])
    out, frames = interpolate_control_net(np.stack([a, b]), [0.0, 1.0], s, return_frames=True)
    scale = max(np.abs(a).max(), np.abs(b).max())
    assert relative_distance_error(a, out) <= 1e-9
    assert np.max(np.abs(out[:2] - np.stack([a, b]))) <= 1e-12 * scale     # key poses exactly
    # a collinear net (spread 0, or a single segment) is fixed by its poses only up to a spin about
    # its line: it takes the twist-free swing of the line instead of the rotation that made it
    motion = shortest_arc(line_direction(a), line_direction(b)) if is_collinear(a) else rotation
    for fraction, net, frame in zip(s, out, frames):
        assert np.max(np.abs(net - rigid_path(a, b, motion, fraction))) <= 1e-9 * scale
        turn = Rotation.from_rotvec(fraction * motion.as_rotvec()).as_matrix()
        assert np.allclose(frame, turn @ frames[0], atol=1e-8)


def test_a_collinear_net_keeps_its_distances_and_takes_the_twist_free_swing():
    # three polylines on one line (the base points coincide): every point lies on the axis
    axis = unit(np.array([0.3, -0.2, 1.0]))
    heights = np.array([[0.0, 1.0, 2.5, 4.0], [0.0, 0.5, 1.5, 3.0], [0.0, 2.0, 3.0, 3.5]])
    a = np.array([1.0, 2.0, 3.0]) + heights[..., None] * axis
    swing = Rotation.from_rotvec([0.4, 0.9, -0.3])
    spin = Rotation.from_rotvec(1.2 * axis)                            # about the net's own line
    shift = np.array([-2.0, 0.5, 1.0])
    centred = (a - a[0, 0]).reshape(-1, 3)
    b = a[0, 0] + swing.apply(centred).reshape(a.shape) + shift
    b_spun = a[0, 0] + (swing * spin).apply(centred).reshape(a.shape) + shift
    # not determined: the spin moves no point, so both rotations give the same key poses
    assert np.max(np.abs(b - b_spun)) <= 1e-13
    s = np.linspace(0.0, 1.0, 9)
    out, frames = interpolate_control_net(np.stack([a, b_spun]), [0.0, 1.0], s, return_frames=True)
    # determined: the key poses, every distance, the base centroid moving linearly
    assert np.max(np.abs(out[[0, -1]] - np.stack([a, b_spun]))) <= 1e-12 * np.abs(b).max()
    assert relative_distance_error(a, out) <= 1e-12
    assert np.allclose(out[:, 0, 0], (1 - s)[:, None] * a[0, 0] + s[:, None] * b[0, 0], atol=1e-12)
    # chosen: the line turns along the great circle (the shortest arc, whatever spin made b) ...
    chosen = shortest_arc(axis, line_direction(b))
    paths = np.stack([rigid_path(a, b, chosen, fraction) for fraction in s])
    assert np.max(np.abs(out - paths)) <= 1e-12 * np.abs(b).max()
    # ... which differs from the path of the rotation that made b: the data cannot tell them apart
    assert np.max(np.abs(out[4] - rigid_path(a, b, swing * spin, 0.5))) > 0.1
    # and the frames carry no spin about the line: they turn by the swing only
    for fraction, frame in zip(s, frames):
        turn = Rotation.from_rotvec(fraction * chosen.as_rotvec()).as_matrix()
        assert np.allclose(frame, turn @ frames[0], atol=1e-12)
        assert np.allclose(frame[..., :, 2], turn @ axis, atol=1e-12)


def test_a_slight_bend_that_changes_side_is_a_half_turn_of_the_whole_organ():
    # one nearly straight polyline bent 1 degree towards +x, then towards -x: as one body this is a
    # spin by 180 degrees about its axis, which cannot be interpolated; a straight middle pose can
    def bent(degrees):
        turns = np.radians(degrees) * np.arange(4)
        steps = np.stack([np.sin(turns), np.zeros(4), np.cos(turns)], axis=1)
        return np.concatenate([[[0.0, 0, 0]], np.cumsum(steps, axis=0)])[None]

    with pytest.raises(InputError, match="as a whole turns by 180.0 degrees"):
        interpolate_control_net(np.stack([bent(1.0), bent(-1.0)]), [0.0, 1.0], 0.5)
    out = interpolate_control_net(np.stack([bent(1.0), bent(0.0), bent(-1.0)]), [0.0, 1.0, 2.0],
                                  np.linspace(0.0, 2.0, 9))
    assert np.max(np.abs(out[..., 1])) < 1e-14          # the bend changes side within its plane


@pytest.mark.parametrize("organ", BUILTIN_ORGANS)
def test_builtin_poses_moved_rigidly_interpolate_rigidly(organ):
    # before the fix the nearly straight awn and peduncle drifted by up to 2e-4 of their size
    poses = builtin_key_poses(organ)
    rng = np.random.default_rng(sum(map(ord, organ)))
    s = np.linspace(0.0, 1.0, 7)
    for pose in np.array(poses.nets):   # writeable copies for scipy
        rotation = Rotation.from_rotvec(2.0 * unit(rng.normal(size=3)))
        moved = rotation.apply(pose.reshape(-1, 3)).reshape(pose.shape) + rng.normal(size=3) * 20
        pair = KeyPoses(organ, [0.0, 1.0], np.stack([pose, moved]))    # the pipeline's welded tree
        out = pair.at(s)
        scale = np.abs(moved).max()
        assert relative_distance_error(pose, out) <= 1e-9
        assert np.max(np.abs(out[[0, -1]] - np.stack([pose, moved]))) <= 1e-12 * scale
        motion = shortest_arc(line_direction(pose), line_direction(moved)) if is_collinear(pose) else rotation
        centred = (pose - pose.reshape(-1, 3).mean(axis=0)).reshape(-1, 3)
        for fraction, net in zip(s, out):
            # the turn about the mean of the points (the tree's root of a welded surface is its base ring)
            turned = Rotation.from_rotvec(fraction * motion.as_rotvec()).apply(centred)
            assert np.max(np.abs(net.reshape(-1, 3) - net.reshape(-1, 3).mean(axis=0) - turned)) <= 1e-9 * scale


def test_builtin_organs_keep_their_plane_and_symmetry():
    # the built-in axes bend within the x-z plane and the glume is mirror-symmetric about x = 0
    # (rows reversed): a spurious twist about the organ's axis would break either
    for organ in ("awn", "rachis", "peduncle"):
        poses = builtin_key_poses(organ)
        out = poses.at(np.linspace(poses.key_times[0], poses.key_times[-1], 41))
        assert np.max(np.abs(out[..., 1])) <= 1e-12 * np.abs(out).max()
    poses = builtin_key_poses("glume")
    out = poses.at(np.linspace(poses.key_times[0], poses.key_times[-1], 41))
    mirrored = out[:, :, ::-1] * np.array([-1.0, 1.0, 1.0])
    assert np.max(np.abs(mirrored - out)) <= 1e-12 * np.abs(out).max()
