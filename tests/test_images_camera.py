"""Cameras of spica.images: projection conventions, presets, user files, cameras.json."""

import json

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from spica.errors import InputError
from spica.images.camera import (GWHD_SUBDATASETS, PRESETS, Camera, SceneBounds, camera_from_mapping, load_camera,
                                 look_at, preset_camera, write_cameras_json)

BOUNDS = SceneBounds((-0.01, -0.01, 0.05), (0.01, 0.01, 0.15), ground=0.0, front=(0.0, 1.0, 0.0))


def test_look_at_puts_the_target_on_the_optical_axis_with_opencv_axes():
    pose = look_at([0.0, -1.0, 0.0], [0.0, 0.0, 0.0])  # looking along +y, z up
    rotation = pose[:3, :3]
    np.testing.assert_allclose(rotation @ rotation.T, np.eye(3), atol=1e-12)
    assert np.isclose(np.linalg.det(rotation), 1.0)
    camera = Camera(np.array([[100.0, 0, 49.5], [0, 100.0, 29.5], [0, 0, 1]]), pose, 100, 60)
    pixels, depth = camera.project(np.array([[0.0, 0.0, 0.0], [0.1, 0.0, 0.0], [0.0, 0.0, 0.1]]))
    np.testing.assert_allclose(depth, 1.0)
    np.testing.assert_allclose(pixels[0], [49.5, 29.5])
    np.testing.assert_allclose(pixels[1], [59.5, 29.5])  # world +x is image right
    np.testing.assert_allclose(pixels[2], [49.5, 19.5])  # world up is image up (smaller v)
    np.testing.assert_allclose(camera.position, [0.0, -1.0, 0.0], atol=1e-12)


@given(st.lists(st.floats(-5, 5), min_size=3, max_size=3), st.lists(st.floats(-5, 5), min_size=3, max_size=3))
def test_look_at_is_rigid_and_the_target_lies_ahead(position, target):
    position, target = np.array(position), np.array(target)
    distance = np.linalg.norm(target - position)
    forward = (target - position) / max(distance, 1e-300)
    if distance < 1e-3 or abs(forward[2]) > 0.999:
        return
    pose = look_at(position, target)
    np.testing.assert_allclose(pose[:3, :3] @ pose[:3, :3].T, np.eye(3), atol=1e-9)
    ahead = pose[:3, :3] @ target + pose[:3, 3]
    np.testing.assert_allclose(ahead, [0.0, 0.0, distance], atol=1e-9)


_coordinate = st.floats(-2, 2, allow_nan=False)


@given(st.lists(_coordinate, min_size=3, max_size=3), st.lists(st.floats(0.0, 2.0), min_size=3, max_size=3),
       st.integers(0, 2 ** 32 - 1))
def test_a_box_the_camera_cannot_see_projects_no_point_onto_the_image(low, size, seed):
    """Camera.may_see is False only for boxes none of whose points (its corners and 400 random ones) lands in
    front of the camera inside the image, each point projected here by K."""
    camera = Camera(np.array([[300.0, 0.0, 79.5], [0.0, 280.0, 59.5], [0.0, 0.0, 1.0]]),
                    look_at([0.0, 0.0, 1.5], [0.3, -0.2, 0.0]), 160, 120)
    lower = np.array(low)
    upper = lower + np.array(size) + 1e-6
    rng = np.random.default_rng(seed)
    points = np.concatenate([lower + rng.random((400, 3)) * (upper - lower),
                             [[(lower, upper)[i >> k & 1][k] for k in range(3)] for i in range(8)]])
    seen = points @ camera.world_to_camera[:3, :3].T + camera.world_to_camera[:3, 3]
    in_front = seen[:, 2] > 1e-9
    u = seen[in_front] @ camera.K[0] / seen[in_front, 2]
    v = seen[in_front] @ camera.K[1] / seen[in_front, 2]
    lands = np.any((u >= 0) & (u <= camera.width - 1) & (v >= 0) & (v <= camera.height - 1))
    if lands:
        assert camera.may_see(lower, upper)


def test_may_see_tells_a_box_in_view_from_boxes_beside_and_behind_the_camera():
    camera = Camera(np.array([[100.0, 0, 49.5], [0, 100.0, 29.5], [0, 0, 1]]), look_at([0.0, -1.0, 0.0], [0.0, 0.0, 0.0]),
                    100, 60)
    assert camera.may_see([-0.01, -0.01, -0.01], [0.01, 0.01, 0.01])  # at the target
    assert not camera.may_see([-0.1, -2.0, -0.1], [0.1, -1.5, 0.1])  # behind the lens
    assert not camera.may_see([1.8, -0.5, -0.1], [2.0, 0.5, 0.1])  # right of the image (u >= 169.5)
    assert not camera.may_see([-0.1, -0.5, 0.9], [0.1, 0.5, 1.0])  # above it (v <= -30.5)
    assert camera.may_see([0.45, 0.0, -0.01], [0.55, 0.01, 0.01])  # across the right edge, u = 94.5 .. 104.5


def test_gwhd_is_nadir_two_metres_up_at_045_mm_per_pixel():
    camera = preset_camera("gwhd", BOUNDS)
    assert camera.size == (1024, 1024)
    np.testing.assert_allclose(camera.position, [0.0, 0.0, 2.0], atol=1e-12)
    # a 45 mm segment on the ground spans 100 pixels; the camera looks straight down
    pixels, depth = camera.project(np.array([[0.0, 0.0, 0.0], [0.045, 0.0, 0.0], [0.0, 0.045, 0.0]]))
    np.testing.assert_allclose(depth, 2.0)
    np.testing.assert_allclose(np.linalg.norm(pixels[1] - pixels[0]), 100.0, rtol=1e-9)
    np.testing.assert_allclose(np.linalg.norm(pixels[2] - pixels[0]), 100.0, rtol=1e-9)
    np.testing.assert_allclose(pixels[0], [511.5, 511.5])


def test_gwhd_randomisation_is_seeded_and_stays_in_the_published_ranges():
    heights = [h for _, hs, _ in GWHD_SUBDATASETS for h in hs]
    gsds = [g for _, _, gs in GWHD_SUBDATASETS for g in gs]
    seen = set()
    for seed in range(40):
        camera = preset_camera("gwhd", BOUNDS, rng=np.random.default_rng(seed))
        again = preset_camera("gwhd", BOUNDS, rng=np.random.default_rng(seed))
        assert np.array_equal(camera.K, again.K) and np.array_equal(camera.world_to_camera, again.world_to_camera)
        height = camera.position[2]
        gsd_mm = 1e3 * height / camera.K[0, 0]
        assert min(heights) - 1e-9 <= height <= max(heights) + 1e-9
        assert min(gsds) - 1e-9 <= gsd_mm <= max(gsds) + 1e-9
        assert np.allclose(camera.world_to_camera[2, :3], [0.0, 0.0, -1.0])  # still nadir
        seen.add(round(height, 6))
    assert len(seen) > 3


@pytest.mark.parametrize("name", PRESETS)
def test_every_preset_sees_the_target_centre_in_the_image(name):
    for size in [(1024, 1024), (640, 480)]:
        camera = preset_camera(name, BOUNDS, size=size)
        pixels, depth = camera.project(BOUNDS.centre[None])
        assert depth[0] > 0
        assert 0 <= pixels[0, 0] <= size[0] - 1 and 0 <= pixels[0, 1] <= size[1] - 1


def test_closeup_frames_the_target():
    camera = preset_camera("closeup", BOUNDS)
    corners = np.array(np.meshgrid(*zip(BOUNDS.target_low, BOUNDS.target_high))).reshape(3, -1).T
    pixels, _ = camera.project(corners)
    span = np.ptp(pixels, axis=0)
    assert pixels.min() >= 0 and pixels.max() <= 1023
    assert span.max() > 0.8 * 1024  # the spike fills the frame


def test_unknown_preset_names_the_closest():
    with pytest.raises(InputError, match="did you mean 'gwhd'"):
        preset_camera("gwdh", BOUNDS)


def test_user_camera_from_toml_and_json_agree(tmp_path):
    toml = tmp_path / "cam.toml"
    toml.write_text("[camera]\nwidth = 320\nheight = 240\nfx = 400.0\nfy = 400.0\n"
                    "position = [0.0, -1.0, 0.1]\nlook_at = [0.0, 0.0, 0.1]\n")
    from_toml = load_camera(toml)
    document = {"width": 320, "height": 240, "K": from_toml.K.tolist(),
                "world_to_camera": from_toml.world_to_camera.tolist()}
    (tmp_path / "cam.json").write_text(json.dumps(document))
    from_json = load_camera(tmp_path / "cam.json")
    np.testing.assert_allclose(from_json.K, [[400, 0, 159.5], [0, 400, 119.5], [0, 0, 1]])
    np.testing.assert_array_equal(from_json.world_to_camera, from_toml.world_to_camera)
    assert from_toml.name == "cam"


@pytest.mark.parametrize("text, key", [
    ('{"height": 10, "fx": 1, "fy": 1, "position": [0,0,1], "look_at": [0,1,1]}', "width"),
    ('{"width": 10, "height": 10, "fy": 1, "position": [0,0,1], "look_at": [0,1,1]}', "fx"),
    ('{"width": 10, "height": 10, "fx": -1, "fy": 1, "position": [0,0,1], "look_at": [0,1,1]}', "fx"),
    ('{"width": 10, "height": 10, "fx": 1, "fy": 1, "position": [0,0], "look_at": [0,1,1]}', "position"),
    ('{"width": 10, "height": 10, "fx": 1, "fy": 1, "position": [0,0,1], "look_at": [0,0,1]}', "look_at"),
    ('{"width": 10, "height": 10, "fx": 1, "fy": 1, "world_to_camera": [[2,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}',
     "world_to_camera"),
    ('{"width": 10, "height": 10, "K": [[1,0,0],[0,1,0]], "position": [0,0,1], "look_at": [0,1,1]}', "K"),
    ('{"width": 10, "height": 10, "fx": 1, "fy": 1, "position": [0,0,1], "look_at": [0,1,1], "lens": 3}', "lens"),
    ('{"width": 10.5, "height": 10, "fx": 1, "fy": 1, "position": [0,0,1], "look_at": [0,1,1]}', "width"),
])
def test_bad_camera_files_name_the_file_and_the_key(tmp_path, text, key):
    path = tmp_path / "bad.json"
    path.write_text(text)
    with pytest.raises(InputError) as error:
        load_camera(path)
    assert error.value.parameter == key
    assert str(error.value).startswith(f"{path}: {key}: ")
    assert "\n" not in str(error.value)


def test_malformed_files_give_the_line(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text("width = 10\nheight = = 3\n")
    with pytest.raises(InputError) as error:
        load_camera(path)
    assert error.value.line == 2
    path = tmp_path / "bad.json"
    path.write_text('{"width": 10,\n "height": }')
    with pytest.raises(InputError) as error:
        load_camera(path)
    assert error.value.line == 2


def test_cameras_json_round_trips_every_number(tmp_path):
    cameras = [preset_camera(name, BOUNDS) for name in PRESETS]
    path = write_cameras_json([(camera, {"image": f"{camera.name}/rgb.png"}) for camera in cameras],
                              tmp_path / "cameras.json")
    document = json.loads(path.read_text())
    assert document["units"]["length"] == "m"
    for camera, entry in zip(cameras, document["cameras"]):
        again = camera_from_mapping({key: entry[key] for key in ("width", "height", "K", "world_to_camera")})
        np.testing.assert_array_equal(again.K, camera.K)
        np.testing.assert_array_equal(again.world_to_camera, camera.world_to_camera)
        assert entry["image"] == f"{camera.name}/rgb.png"


@pytest.mark.parametrize("name", ["gwhd", "uav", "oblique", "side"])
def test_a_preset_sees_the_same_field_at_every_image_width(name):
    """The size changes the pixels, not the view: a world point lands at the same fraction of the image."""
    point = np.asarray(BOUNDS.centre) + [0.05, 0.03, 0.0]
    fractions = []
    for width in (256, 1024):
        camera = preset_camera(name, BOUNDS, size=(width, width))
        pixels, _ = camera.project(point[None])
        fractions.append((pixels[0] + 0.5) / width)
    np.testing.assert_allclose(fractions[0], fractions[1], atol=1e-9)
    nadir = preset_camera("gwhd", BOUNDS, size=(512, 512))
    assert 1e3 * (nadir.position[2] - BOUNDS.ground) / nadir.K[0, 0] == pytest.approx(2 * 0.45)  # mm/pixel
