"""The rasterizer of spica.images.labels against analytic truth and trimesh's ray caster."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from spica.images.camera import Camera, look_at
from spica.images.labels import (SEMANTIC_CLASSES, Scene, ear_hierarchy, ear_scene, face_normals_in_camera, label_maps,
                                 rasterize)
from benchmarks.scenes import ellipsoid_mesh


def _camera(position, target, size=(160, 120), focal=150.0, up=(0.0, 0.0, 1.0)):
    width, height = size
    K = np.array([[focal, 0.0, (width - 1) / 2 + 3.25], [0.0, focal * 1.1, (height - 1) / 2 - 2.5], [0, 0, 1]])
    return Camera(K, look_at(position, target, up), width, height)


def _pixel_rays(camera):
    """Origins and unit directions (world) of the rays through every pixel centre, row-major."""
    v, u = np.mgrid[0:camera.height, 0:camera.width]
    pixels = np.stack([u.ravel(), v.ravel(), np.ones(u.size)], axis=1).astype(np.float64)
    directions_camera = pixels @ np.linalg.inv(camera.K).T
    rotation = camera.world_to_camera[:3, :3]
    directions = directions_camera @ rotation  # R^T d for every row
    directions /= np.linalg.norm(directions, axis=1, keepdims=True)
    return np.broadcast_to(camera.position, directions.shape).copy(), directions, directions_camera


def test_depth_on_a_tilted_plane_is_the_camera_z_of_the_ray_hit():
    # the plane z = 0.3 x + 0.1, seen obliquely from 2 m
    corners = np.array([[-20, -20, 0], [20, -20, 0], [20, 20, 0], [-20, 20, 0]], float)
    corners[:, 2] = 0.3 * corners[:, 0] + 0.1
    faces = np.array([[0, 1, 2], [0, 2, 3]])
    camera = _camera([0.4, -1.5, 1.6], [0.0, 0.2, 0.1])
    raster = rasterize(corners, faces, camera)
    assert raster.hit.all()
    origins, directions, directions_camera = _pixel_rays(camera)
    normal = np.array([-0.3, 0.0, 1.0])
    distance = (0.1 - origins @ normal) / (directions @ normal)  # along the unit ray
    expected_z = distance * (directions_camera[:, 2] / np.linalg.norm(directions_camera, axis=1))
    np.testing.assert_allclose(raster.depth.ravel(), expected_z, rtol=1e-9)


def test_depth_of_a_nadir_view_of_the_ground_is_the_height():
    scene = ear_scene(np.zeros((1, 3)), np.zeros((0, 3), int), np.zeros(1, int), np.ones(1, bool), ground=0.0)
    camera = _camera([0.0, 0.0, 2.0], [0.0, 0.0, 0.0], up=(0.0, 1.0, 0.0))
    raster = rasterize(scene.vertices, scene.faces, camera)
    hierarchy = ear_hierarchy(np.array(["peduncle"]), np.array([-1]))
    maps = label_maps(raster, scene, hierarchy, camera)
    np.testing.assert_allclose(maps.depth, 2.0, rtol=1e-6)
    assert (maps.semantic == SEMANTIC_CLASSES.index("soil")).all()
    assert (maps.organ == 0).all()
    np.testing.assert_allclose(maps.normals, np.broadcast_to([0.0, 0.0, -1.0], maps.normals.shape), atol=1e-6)


def _blobs(seed=3, n=7):
    """Overlapping ellipsoids, one organ each: (vertices m, faces, vertex_organ)."""
    rng = np.random.default_rng(seed)
    unit_vertices, unit_faces = ellipsoid_mesh(16, 10)
    vertices, faces, organ = [], [], []
    for i in range(n):
        radii = rng.uniform(0.01, 0.04, 3)
        centre = rng.uniform(-0.05, 0.05, 3)
        vertices.append(unit_vertices * radii + centre)
        faces.append(unit_faces + i * len(unit_vertices))
        organ.append(np.full(len(unit_vertices), i))
    return np.vstack(vertices), np.vstack(faces), np.concatenate(organ)


@pytest.mark.parametrize("position", [[0.05, -0.4, 0.12], [0.0, 0.0, 0.5], [-0.3, 0.2, -0.1]])
def test_every_organ_mask_and_depth_match_a_ray_cast(position, ray_cast):
    vertices, faces, vertex_organ = _blobs()
    camera = _camera(position, [0.0, 0.0, 0.0], size=(100, 80), focal=100.0,
                     up=(0.0, 1.0, 0.0) if position[2] == 0.5 else (0.0, 0.0, 1.0))
    raster = rasterize(vertices, faces, camera)
    origins, directions, directions_camera = _pixel_rays(camera)
    nearest, nearest_face = ray_cast(origins, directions, vertices[faces])
    expected = np.where(nearest_face >= 0, vertex_organ[faces[np.maximum(nearest_face, 0), 0]], -1)
    got = np.where(raster.face >= 0, vertex_organ[faces[np.maximum(raster.face, 0), 0]], -1).ravel()
    organs_seen = 0
    for organ in range(vertex_organ.max() + 1):
        a, b = expected == organ, got == organ
        if a.sum() + b.sum() < 20:
            continue
        organs_seen += 1
        assert (a & b).sum() / (a | b).sum() >= 0.99, organ
    assert organs_seen >= 4
    both = (nearest_face >= 0) & (raster.face.ravel() >= 0)
    cos = directions_camera[both, 2] / np.linalg.norm(directions_camera[both], axis=1)
    np.testing.assert_allclose(raster.depth.ravel()[both], nearest[both] * cos, rtol=1e-6, atol=1e-9)


def test_an_unoccluded_organ_covers_exactly_the_projection_of_its_own_triangles():
    vertices, faces, vertex_organ = _blobs(seed=5, n=4)
    camera = _camera([0.0, -0.5, 0.0], [0.0, 0.0, 0.0])
    full = rasterize(vertices, faces, camera)
    face_organ = vertex_organ[faces[:, 0]]
    for organ in range(4):
        alone = rasterize(vertices, faces[face_organ == organ], camera).hit
        in_scene = full.hit & (face_organ[np.maximum(full.face, 0)] == organ)
        if (alone & ~in_scene).sum() == 0:  # nothing in front of it
            assert np.array_equal(alone, in_scene)
        else:
            assert (in_scene & ~alone).sum() == 0  # occluded organs only lose pixels


def test_normals_face_the_camera_and_are_unit():
    vertices, faces, vertex_organ = _blobs()
    scene = Scene(vertices, faces, vertex_organ[faces[:, 0]])
    camera = _camera([0.05, -0.4, 0.12], [0.0, 0.0, 0.0])
    normals = face_normals_in_camera(scene, camera)
    points = camera.to_camera(vertices)[faces[:, 0]]
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0, rtol=1e-9)
    assert (np.einsum("ij,ij->i", normals, points) <= 1e-12).all()


def test_ear_hierarchy_groups_spikelets_by_their_node_and_awns_by_their_floret():
    types = np.array(["peduncle", "leaf", "glume", "floret", "awn", "rachis", "glume", "floret", "floret", "awn"])
    parent = np.array([-1, 0, 0, 0, 3, 0, 5, 5, 5, 8])
    hierarchy = ear_hierarchy(types, parent)
    np.testing.assert_array_equal(hierarchy.spikelet, [0, 0, 1, 1, 1, 0, 2, 2, 2, 2])
    np.testing.assert_array_equal(hierarchy.floret, [0, 0, 0, 1, 1, 0, 0, 2, 3, 3])
    np.testing.assert_array_equal(hierarchy.awn, [0, 0, 0, 0, 1, 0, 0, 0, 0, 2])
    np.testing.assert_array_equal(hierarchy.ear, [0, 0, 1, 1, 1, 1, 1, 1, 1, 1])
    assert [SEMANTIC_CLASSES[s] for s in hierarchy.semantic[:5]] == ["stem", "leaf", "ear", "ear", "awn"]
    assert hierarchy.n_spikelets == 2


@settings(max_examples=60, deadline=None)
@given(st.integers(1, 9), st.integers(1, 9), st.integers(0, 2 ** 32 - 1), st.data())
@pytest.mark.filterwarnings("ignore:__array__ implementation doesn't accept a copy keyword")
def test_rle_of_a_box_is_pycocotools_rle_of_the_whole_mask(height, width, seed, data):
    """The RLE of a mask given as its part in a box (an instance's crop) is the COCO API's RLE of the whole
    image's mask, boxes as tall or as wide as the image and masks touching every edge included."""
    from pycocotools import mask as coco_mask

    from spica.images.annotations import rle_encode

    rng = np.random.default_rng(seed)
    top, left = data.draw(st.integers(0, height - 1)), data.draw(st.integers(0, width - 1))
    rows, columns = data.draw(st.integers(1, height - top)), data.draw(st.integers(1, width - left))
    crop = rng.random((rows, columns)) < data.draw(st.sampled_from([0.2, 0.7, 1.0]))
    whole = np.zeros((height, width), bool)
    whole[top:top + rows, left:left + columns] = crop
    theirs = coco_mask.encode(np.asfortranarray(whole.astype(np.uint8)))
    ours = rle_encode(crop, origin=(top, left), shape=(height, width))
    assert ours["counts"] == theirs["counts"].decode() and ours["size"] == [height, width]
    assert rle_encode(whole)["counts"] == theirs["counts"].decode()


@settings(max_examples=40, deadline=None)
@given(st.integers(1, 12), st.integers(1, 12), st.integers(0, 2 ** 32 - 1))
def test_rle_decode_inverts_rle_encode(height, width, seed):
    from spica.images.annotations import rle_decode, rle_encode

    mask = np.random.default_rng(seed).random((height, width)) < 0.4
    assert np.array_equal(rle_decode(rle_encode(mask)), mask)
