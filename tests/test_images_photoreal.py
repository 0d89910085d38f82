"""The photoreal engine (Mitsuba 3): registration with the labels, light, colour by stage, determinism,
the renderer missing.

Small images and few samples per pixel; the tests on a grown ear are marked slow.
"""

import contextlib
import dataclasses
import io
import sys

import mitsuba  # noqa: F401 - installed by make (the render extra): missing, these tests error, not skip
import numpy as np
import pytest
import trimesh
from PIL import Image

import spica.images.photoreal as photoreal
from spica.cli import main
from spica.images.camera import Camera, look_at
from spica.images.labels import Scene, ear_hierarchy, ear_scene, label_maps, rasterize
from spica.images.shading import Lighting


GREY = photoreal.SceneMaterials(kind=np.array(["chaff", "stem"]), colour=np.array([[0.5, 0.5, 0.5], [0.4, 0.3, 0.2]]),
                                texture=0.0)


def _quality(samples=16, seed=0):
    return photoreal.Quality(samples=samples, seed=seed, variant="scalar_rgb")


def _iou(a, b):
    return (a & b).sum() / (a | b).sum()


def _sphere_and_plate():
    """A sphere (organ 0) in front of a tilted plate (organ 1), metres."""
    sphere = trimesh.creation.icosphere(subdivisions=3, radius=0.02)
    vertices = [sphere.vertices + [0.01, 0.0, 0.005]]
    plate = np.array([[-0.05, 0.03, -0.03], [0.04, 0.05, -0.035], [0.045, 0.04, 0.03], [-0.04, 0.035, 0.04]])
    vertices.append(plate)
    faces = np.vstack([sphere.faces, np.array([[0, 1, 2], [0, 2, 3]]) + len(sphere.vertices)])
    organ = np.r_[np.zeros(len(sphere.faces), int), [1, 1]]
    return Scene(vertices=np.vstack(vertices), faces=faces, face_organ=organ)


def _camera(width=72, height=48, cx=None, cy=None, focal=90.0):
    cx = (width - 1) / 2 if cx is None else cx
    cy = (height - 1) / 2 if cy is None else cy
    K = np.array([[focal, 0.0, cx], [0.0, focal, cy], [0.0, 0.0, 1.0]])
    return Camera(K, look_at([0.0, -0.12, 0.0], [0.0, 0.0, 0.0]), width, height)


@pytest.mark.parametrize("cx, cy", [(None, None), (26.0, 30.5), (44.0, 15.0)])
def test_the_silhouette_is_the_rasterizers_coverage_for_any_principal_point(cx, cy):
    """OpenCV's K and pose as Mitsuba's sensor: the alpha silhouette is the label raster's coverage
    (an off-centre principal point moves both alike; a wrong sign or a flipped axis would not)."""
    scene, camera = _sphere_and_plate(), _camera(cx=cx, cy=cy)
    alpha = photoreal.render_photoreal(scene, GREY, camera, Lighting(), _quality())[..., 3]
    raster = rasterize(scene.vertices, scene.faces, camera, barycentric=False)
    sphere_only = Scene(scene.vertices, scene.faces[scene.face_organ == 0], scene.face_organ[scene.face_organ == 0])
    sphere_alpha = photoreal.render_photoreal(sphere_only, GREY, camera, Lighting(), _quality())[..., 3]
    sphere_hit = rasterize(sphere_only.vertices, sphere_only.faces, camera, barycentric=False).hit
    assert raster.hit.any() and not raster.hit.all()
    assert _iou(alpha > 0.5, raster.hit) >= 0.98
    assert _iou(sphere_alpha > 0.5, sphere_hit) >= 0.98
    # the centre of the sphere's coverage is the centre of the rasterizer's coverage (pixel centres of a
    # camera of four times the resolution, averaged four by four) to a twentieth of a pixel
    coverage = _coverage(sphere_only, camera)
    rows, columns = np.mgrid[:camera.height, :camera.width]
    for grid in (rows, columns):
        assert (grid * sphere_alpha).sum() / sphere_alpha.sum() == pytest.approx(
            (grid * coverage).sum() / coverage.sum(), abs=0.05)
    assert np.abs(sphere_alpha - coverage).mean() < 0.01


def _coverage(scene, camera, factor=4):
    """(H, W) fraction of every pixel the rasterizer's triangles cover: the pixel centres of a camera
    ``factor`` times finer (its pixel k of coarse pixel i at i + (k - (factor - 1) / 2) / factor)."""
    shift = (factor - 1) / 2
    K = camera.K * [[factor], [factor], [1.0]] + [[0.0, 0.0, shift], [0.0, 0.0, shift], [0.0, 0.0, 0.0]]
    fine = Camera(K, camera.world_to_camera, camera.width * factor, camera.height * factor)
    hit = rasterize(scene.vertices, scene.faces, fine, barycentric=False).hit
    return hit.reshape(camera.height, factor, camera.width, factor).mean(axis=(1, 3))


def test_a_camera_mitsuba_cannot_represent_is_refused():
    camera = _camera()
    skewed = Camera(camera.K + [[0.0, 2.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]], camera.world_to_camera, 72, 48)
    squeezed = Camera(camera.K * [[1.0], [1.1], [1.0]], camera.world_to_camera, 72, 48)
    for bad in (skewed, squeezed):
        with pytest.raises(photoreal.InputError, match="square pixels"):
            photoreal.sensor_dict(bad, samples=1, seed=0)


@pytest.mark.parametrize("azimuth, brighter", [(180.0, "left"), (0.0, "right")])
def test_a_sun_from_one_side_lights_that_half(azimuth, brighter):
    """The camera looks along +y with +x to the image's right: a low sun at azimuth 180 deg stands to
    the left; the lit half of a grey sphere is the brighter, by far."""
    sphere = trimesh.creation.icosphere(subdivisions=3, radius=0.02)
    scene = Scene(sphere.vertices, sphere.faces, np.zeros(len(sphere.faces), int))
    camera = _camera(width=64, height=64)
    lighting = Lighting(sun_elevation=10.0, sun_azimuth=azimuth, sun=1.0, sky=0.1)
    image = photoreal.render_photoreal(scene, GREY, camera, lighting, _quality())
    luminance = image[..., :3].mean(axis=2)
    covered = image[..., 3] > 0.99
    middle = np.flatnonzero(covered.any(axis=0)).mean()
    columns = np.arange(camera.width)[None, :].repeat(camera.height, axis=0)
    left = luminance[covered & (columns < middle)].mean()
    right = luminance[covered & (columns > middle)].mean()
    lit, dark = (left, right) if brighter == "left" else (right, left)
    assert lit > 2.0 * dark


def test_same_scene_seed_and_samples_give_the_same_image_and_another_seed_another():
    """Mitsuba's scalar variant seeds every image block from the sampler's seed: the same inputs give
    the same floats on any number of threads; the LLVM variant is not tested (it does not run here)."""
    scene, camera = _sphere_and_plate(), _camera()
    first = photoreal.render_photoreal(scene, GREY, camera, Lighting(), _quality(samples=4, seed=3))
    again = photoreal.render_photoreal(scene, GREY, camera, Lighting(), _quality(samples=4, seed=3))
    other = photoreal.render_photoreal(scene, GREY, camera, Lighting(), _quality(samples=4, seed=4))
    assert np.array_equal(first, again)
    assert not np.array_equal(first, other)


@pytest.mark.parametrize("overcast", [False, True])
def test_the_sky_brings_its_irradiance_on_a_surface_facing_up(overcast):
    """The cosine-weighted integral of the sky's map over the upper hemisphere is pi sky, uniform or
    CIE overcast (then three times brighter at the zenith than at the horizon)."""
    lighting = Lighting(sky=0.7, overcast=overcast)
    radiance = photoreal.sky_radiance(lighting, rows=256)[..., 0].astype(np.float64)
    rows, columns = radiance.shape
    theta = (np.arange(rows) + 0.5) / rows * np.pi
    solid_angle = np.sin(theta) * (np.pi / rows) * (2 * np.pi / columns)
    upper = theta < np.pi / 2
    irradiance = (radiance[upper] * (np.cos(theta) * solid_angle)[upper, None]).sum()
    assert irradiance == pytest.approx(np.pi * 0.7, rel=2e-3)
    ratio = radiance[0, 0] / radiance[rows // 2 - 1, 0]
    assert ratio == pytest.approx(3.0 if overcast else 1.0, rel=0.02)


def test_white_plane_under_sun_and_sky_shows_sun_cos_plus_sky():
    """A Lambertian plane of reflectance rho (the soil's diffuse BSDF with a flat texture) under a sun
    of elevation e and a uniform sky has radiance rho (sun sin e + sky): the preview's units."""
    plane = Scene(np.array([[-1.0, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]]), np.array([[0, 1, 2], [0, 2, 3]]),
                  np.array([-1, -1]))
    camera = Camera(np.array([[40.0, 0, 7.5], [0, 40.0, 7.5], [0, 0, 1]]),
                    look_at([0.0, 0.0, 0.5], [0.0, 0.0, 0.0], up=[0.0, 1.0, 0.0]), 16, 16)
    lighting = Lighting(sun_elevation=40.0, sun=0.8, sky=0.3)
    flat = photoreal.SceneMaterials(kind=np.array([], dtype=str), colour=np.zeros((0, 3)), soil_moisture=0.0)
    texture = photoreal.soil_texture(seed=0, moisture=0.0)
    image = photoreal.render_photoreal(plane, flat, camera, lighting, _quality(samples=64))
    # the plane is textured: compare with the texture's mean, over the whole image
    expected = texture.reshape(-1, 3).mean(axis=0) * (0.8 * np.sin(np.radians(40.0)) + 0.3)
    assert image[..., :3].reshape(-1, 3).mean(axis=0) == pytest.approx(expected, rel=0.1)


def test_soil_texture_tiles_seamlessly_and_is_seeded():
    tile = photoreal.soil_texture(128, seed=2)
    assert np.array_equal(tile, photoreal.soil_texture(128, seed=2))
    assert not np.array_equal(tile, photoreal.soil_texture(128, seed=3))
    step_inside = np.abs(np.diff(tile, axis=1)).mean()
    step_across = np.abs(tile[:, 0] - tile[:, -1]).mean()  # the seam, where the tile repeats
    assert step_across < 3 * step_inside
    wet = photoreal.soil_texture(128, seed=2, moisture=1.0)
    assert wet.mean() < 0.7 * tile.mean()


def test_ear_materials_vary_by_organ_and_seed_and_show_anthers():
    types = np.array(["floret"] * 6 + ["awn", "leaf", "peduncle", "rachis"])
    colour = np.tile([0.27, 0.31, 0.13], (10, 1))
    along = np.linspace(0.0, 1.0, 10)
    materials = photoreal.ear_materials(types, colour, along, seed=1)
    assert list(materials.kind) == ["chaff"] * 6 + ["awn", "leaf", "stem", "stem"]
    assert np.array_equal(materials.colour, photoreal.ear_materials(types, colour, along, seed=1).colour)
    assert not np.array_equal(materials.colour, photoreal.ear_materials(types, colour, along, seed=2).colour)
    assert np.abs(materials.colour / colour - 1).max() < 0.3
    flowering = np.zeros(10, bool)
    flowering[:3] = True
    with_anthers = photoreal.ear_materials(types, colour, along, seed=1, anthers=flowering)
    ratio = with_anthers.colour[:, 1] / with_anthers.colour[:, 0]
    assert (ratio[:3] < ratio[3:6].min()).all()  # yellow anthers: less green over red
    assert np.array_equal(with_anthers.colour[3:], materials.colour[3:])


@pytest.mark.parametrize("kind", ["ear", "plot"])
def test_mitsuba_missing_exits_2_with_one_line_naming_what_to_install(tmp_path, monkeypatch, capsys, kind):
    """For a grown ear's folder and for a plot's (a folder holding plot.json), before anything is read."""
    folder = tmp_path / kind
    folder.mkdir()
    if kind == "plot":
        (folder / "plot.json").write_text("{}")
    monkeypatch.setitem(sys.modules, "mitsuba", None)  # `import mitsuba` raises ImportError
    code = main(["render", str(folder), "--out", str(tmp_path / "out"), "--engine", "photoreal"])
    error = capsys.readouterr().err
    assert code == 2
    assert len(error.strip().splitlines()) == 1
    assert "pip install 'spica[render]'" in error and "--engine" in error
    assert not (tmp_path / "out").exists()


# ---- veins and keels -----------------------------------------------------------------------------


def _glume_scene(quality="normal"):
    """The glume template's mesh at its mature pose, 9 mm long, at the origin (organ 0), and the
    surface coordinates of its vertices."""
    from spica.organs.geometry import organ_templates
    from spica.organs.surface_coordinates import organ_surface_coordinates

    template = organ_templates(np.array(["glume"]), quality).surfaces["glume"]
    local = template.mesh.evaluate(template.key_poses.nets[-1])
    vertices = local * (9.0 / np.ptp(local[:, 2])) * 1e-3
    surface = organ_surface_coordinates(np.array(["glume"]), np.zeros(len(vertices), int), quality)
    return Scene(vertices, template.mesh.faces, np.zeros(len(template.mesh.faces), int)), surface


def _glume_camera(scene, size):
    """Looking at the glume's keel side (-y) from 20 mm, its 9 mm about 80 % of the image."""
    centre = scene.vertices.mean(axis=0)
    focal = 0.8 * size * 0.020 / 0.009
    K = np.array([[focal, 0.0, (size - 1) / 2], [0.0, focal, (size - 1) / 2], [0.0, 0.0, 1.0]])
    return Camera(K, look_at(centre + [0.0, -0.020, 0.0], centre, up=[0.0, 0.0, 1.0]), size, size)


GREEN = np.array([[0.27, 0.31, 0.13]])
RIPE = np.array([[0.78, 0.64, 0.36]])


def _luminance(rgb):
    return rgb @ np.array([0.2126, 0.7152, 0.0722])


def test_a_glumes_veins_are_darker_lines_where_its_surface_coordinates_put_them():
    """A glume close up under an overcast sky, with its veins and without (``veins=0``, the same
    light and shape): on the pixels the label raster says show the glume, the across-coordinate is
    its triangle's (u, v) interpolated at the pixel's point (the same camera). Every one of the seven
    lines (keel and six veins) is darker at its predicted place by a clear margin, and the glume
    between them is as bright as without veins: a periodic profile across the glume, where the
    template's u puts it, and nowhere else."""
    scene, surface = _glume_scene()
    camera = _glume_camera(scene, 160)
    veined = photoreal.ear_materials(np.array(["glume"]), GREEN, np.zeros(1), surface=surface)
    plain = dataclasses.replace(veined, veins=0.0)
    lighting = Lighting(sun=0.0, sky=1.2, overcast=True)
    images = [photoreal.render_photoreal(scene, m, camera, lighting, _quality(samples=16)) for m in (veined, plain)]
    raster = rasterize(scene.vertices, scene.faces, camera)
    covered = raster.hit & (images[0][..., 3] > 0.999) & (images[1][..., 3] > 0.999)
    corners = scene.faces[raster.face[covered]]
    across = (raster.barycentric[covered] * surface[corners, 1]).sum(axis=1)
    ratio = _luminance(images[0][covered][:, :3]) / _luminance(images[1][covered][:, :3])
    between = photoreal.vein_profile(across, "glume") == 0.0
    assert between.sum() > 1000
    assert ratio[between].mean() == pytest.approx(1.0, abs=0.02)
    veins = photoreal.VEINS["glume"]
    assert len(veins) == 7
    for vein in veins:
        on = np.abs(across - vein.across) < vein.half_width / 3
        assert on.sum() > 25, vein
        # the keel's colour is 0.75 of the glume's luminance, a vein's 1 - 0.7 x 0.25 = 0.83 at its centre
        # (measured about 0.80 and 0.87-0.90 over the middle third of each line: light scatters)
        assert ratio[on].mean() < ratio[between].mean() - (0.15 if vein.strength == 1.0 else 0.07), vein
    # half-way between two veins (where no line runs) the glume is not darker
    for low, high in zip(sorted(v.across for v in veins)[:-1], sorted(v.across for v in veins)[1:]):
        middle = np.abs(across - (low + high) / 2) < 0.01
        assert ratio[middle].mean() > ratio[between].mean() - 0.02


def test_the_colours_follow_the_organ_not_the_world():
    """Turning and moving the scene leaves every glume vertex's colour, vein colour and
    across-coordinate as they were (functions of its place on the organ); a stem beside it, which
    has no surface coordinates, takes a mottle of the world position, which moves."""
    glume, surface = _glume_scene("draft")
    plate = np.array([[0.004, 0.0, 0.0], [0.008, 0.0, 0.0], [0.008, 0.0, 0.009], [0.004, 0.0, 0.009]])
    vertices = np.vstack([glume.vertices, plate])
    n = len(glume.vertices)
    faces = np.vstack([glume.faces, [[n, n + 1, n + 2], [n, n + 2, n + 3]]])
    scene = Scene(vertices, faces, np.r_[glume.face_organ, [1, 1]])
    materials = photoreal.ear_materials(np.array(["glume", "peduncle"]), np.vstack([GREEN, GREEN]), np.zeros(2),
                                        surface=np.vstack([surface, np.full((4, 2), np.nan)]))
    angle = np.radians(37.0)
    turn = np.array([[np.cos(angle), -np.sin(angle), 0.0], [np.sin(angle), np.cos(angle), 0.0], [0.0, 0.0, 1.0]])
    moved = Scene(vertices @ turn.T + [0.013, -0.027, 0.35], faces, scene.face_organ)
    before, after = photoreal.vertex_colours(scene, materials), photoreal.vertex_colours(moved, materials)
    for first, second in zip(before, after):
        assert np.array_equal(first[:n], second[:n], equal_nan=True)
    assert np.isfinite(before[2][:n]).all() and np.isnan(before[2][n:]).all()
    assert not np.allclose(before[0][n:], after[0][n:])
    assert np.ptp(before[0][:n, 1]) > 0  # the glume has its own texture


def test_veins_are_darker_and_greener_when_green_and_paler_when_ripe():
    """A green glume's veins: lower luminance, higher G/R than the glume; a ripe one's: higher
    luminance, and nearer the pale straw's lower saturation (higher B over R)."""
    glume, surface = _glume_scene("draft")
    for colour, ripe in ((GREEN, False), (RIPE, True)):
        materials = photoreal.ear_materials(np.array(["glume"]), colour, np.zeros(1), surface=surface)
        assert materials.ripeness[0] == pytest.approx(1.0 if ripe else 0.0)
        base, vein, _ = photoreal.vertex_colours(glume, materials)
        if ripe:
            assert (_luminance(vein) > 1.05 * _luminance(base)).all()
            assert (vein[:, 2] / vein[:, 0] > base[:, 2] / base[:, 0] + 0.05).all()
        else:
            assert (_luminance(vein) < 0.8 * _luminance(base)).all()
            assert (vein[:, 1] / vein[:, 0] > base[:, 1] / base[:, 0] + 0.05).all()


def test_a_veined_glume_draws_the_same_image_again():
    """The veined materials (a blend of two BSDFs by a texture) keep the scalar variant deterministic."""
    scene, surface = _glume_scene("draft")
    camera = _glume_camera(scene, 48)
    materials = photoreal.ear_materials(np.array(["glume"]), GREEN, np.zeros(1), surface=surface)
    first, again = (photoreal.render_photoreal(scene, materials, camera, Lighting(), _quality(samples=4, seed=5))
                    for _ in range(2))
    assert np.array_equal(first, again)
    plain = photoreal.render_photoreal(scene, dataclasses.replace(materials, veins=0.0), camera, Lighting(),
                                       _quality(samples=4, seed=5))
    assert not np.array_equal(first, plain)


# ---- a grown ear ----------------------------------------------------------------------------------


def _lin(srgb8):
    x = srgb8.astype(np.float64) / 255.0
    return np.where(x <= 0.04045, x / 12.92, ((x + 0.055) / 1.055) ** 2.4)


def _pixels(path):
    with Image.open(path) as image:
        return np.asarray(image)


@pytest.fixture(scope="module")
def photoreal_stages(small_grown_run, tmp_path_factory):
    out = tmp_path_factory.mktemp("photoreal") / "out"
    stdout = io.StringIO()
    with contextlib.redirect_stdout(stdout):
        code = main(["render", str(small_grown_run), "--out", str(out), "--camera", "closeup", "--stages",
                     "--engine", "photoreal", "--samples", "8", "--size", "160x160", "--labels",
                     "--variant", "scalar_rgb"])
    assert code == 0
    return out, stdout.getvalue()


@pytest.mark.slow
def test_the_ears_silhouette_is_its_instance_mask(small_grown_run):
    """The ear (its florets, glumes and rachis: the ear map's organs) path-traced alone: its alpha
    silhouette is its instance mask in spica's own label raster, IoU >= 0.98.

    The awns are left out: a draft ear's awns are narrower than a pixel at this size, so the
    picture's coverage of them stays under one half where the raster's pixel centres hit them. 480
    pixels and 16 samples: at 8 samples the noise of alpha at the edges alone costs about 1 % (the
    raster's mask against its own coverage four times finer agrees to 99.2 %)."""
    from spica.commands.render import ear_bounds, read_grown_ear
    from spica.images.camera import preset_camera

    _, run = read_grown_ear(small_grown_run)
    hierarchy = ear_hierarchy(run.organ_type, run.organ_parent)
    for frame in (0, run.n_frames - 1):
        camera = preset_camera("closeup", ear_bounds(run, frame), size=(480, 480))
        head = run.present[frame] & (hierarchy.ear == 1) & (hierarchy.awn == 0)
        scene = ear_scene(run.vertices[frame], run.faces, run.vertex_organ, head)
        maps = label_maps(rasterize(scene.vertices, scene.faces, camera), scene, hierarchy, camera)
        materials = photoreal.ear_materials(run.organ_type, run.organ_colour[frame], np.zeros(len(run.organ_type)))
        alpha = photoreal.render_photoreal(scene, materials, camera, Lighting(), _quality(samples=16))[..., 3]
        assert maps.ear.any()
        assert _iou(alpha > 0.5, maps.ear == 1) >= 0.98


@pytest.mark.slow
def test_stages_colour_the_ear_green_at_heading_golden_at_maturity(photoreal_stages, small_grown_run):
    """On the ear's pixels (ear.png): greener (G/R, Adamsen et al. 1999) at heading than at anthesis
    (the anthers are out), more golden (R - B over R + G + B, and G/R below 1) at maturity."""
    from spica.commands.render import read_grown_ear
    from spica.outputs.stages import stage_frames

    out, printed = photoreal_stages
    _, run = read_grown_ear(small_grown_run)
    frames = stage_frames(run)
    assert set(frames) == {"heading", "anthesis", "milk", "dough", "maturity"}

    def mean_colour(stage):
        folder = out / f"frame_{frames[stage]:03d}"
        mask = _pixels(folder / "ear.png") > 0
        return _lin(_pixels(folder / "rgb.png"))[mask].mean(axis=0)

    heading, anthesis, maturity = (mean_colour(s) for s in ("heading", "anthesis", "maturity"))
    assert heading[1] / heading[0] > anthesis[1] / anthesis[0] > 1.0 > maturity[1] / maturity[0]
    golden = [(c[0] - c[2]) / c.sum() for c in (anthesis, maturity)]
    assert golden[1] > golden[0] + 0.03
    for name in {f"frame_{f:03d}" for f in frames.values()}:
        assert f"{name}: " in printed and " s\n" in printed  # the time per image
        assert _pixels(out / name / "alpha.png").shape == (160, 160)


@pytest.mark.slow
def test_a_grown_ears_florets_and_glumes_carry_their_surface_coordinates_and_its_labels_are_the_previews(
        photoreal_stages, small_grown_run, tmp_path):
    """Every floret and glume vertex of the run takes its template's coordinates at the run's quality
    (run.json), the other organs none; without run.json none (no veins, the picture still drawn). The
    label files of the veined pictures are the preview engine's, byte for byte."""
    import shutil

    from spica.commands.render import read_grown_ear, surface_coordinates

    folder, run = read_grown_ear(small_grown_run)
    surface = surface_coordinates(folder, run)
    veined = np.isin(run.organ_type, ("floret", "glume"))[run.vertex_organ]
    assert veined.any() and np.isfinite(surface[veined]).all() and np.isnan(surface[~veined]).all()
    alone = tmp_path / "alone"
    alone.mkdir()
    shutil.copy(folder / "ear_frames.npz", alone / "ear_frames.npz")
    assert surface_coordinates(alone, run) is None
    out, _ = photoreal_stages
    with contextlib.redirect_stdout(io.StringIO()):
        assert main(["render", str(small_grown_run), "--out", str(tmp_path / "preview"), "--camera", "closeup",
                     "--stages", "--size", "160x160", "--labels"]) == 0
    for name in sorted(path.name for path in out.glob("frame_*")):
        for label in ("organ.png", "ear.png", "semantic.png", "labels.json"):
            assert (out / name / label).read_bytes() == (tmp_path / "preview" / name / label).read_bytes(), label


@pytest.mark.slow
def test_the_preview_engine_works_without_mitsuba(small_grown_run, tmp_path, monkeypatch):
    monkeypatch.setitem(sys.modules, "mitsuba", None)
    with contextlib.redirect_stdout(io.StringIO()):
        assert main(["render", str(small_grown_run), "--out", str(tmp_path / "out"), "--camera", "closeup",
                     "--size", "64x64"]) == 0
    assert (tmp_path / "out" / f"frame_{11:03d}" / "rgb.png").is_file()


def test_mitsuba_failing_is_one_line_naming_what_to_install(monkeypatch):
    import mitsuba

    def fail(*args, **kwargs):
        raise RuntimeError("[Scene] out of memory\ndetails")

    monkeypatch.setattr(mitsuba, "render", fail)
    scene, camera = _sphere_and_plate(), _camera()
    with pytest.raises(photoreal.MissingDependencyError) as caught:
        photoreal.render_photoreal(scene, GREY, camera, Lighting(), _quality(samples=1))
    assert "\n" not in str(caught.value)
    assert "out of memory" in str(caught.value) and "pip install 'spica[render]'" in str(caught.value)


@pytest.mark.slow
def test_the_whole_pictures_alpha_is_the_rasters_coverage_awns_too(photoreal_stages, small_grown_run):
    """Every pixel's alpha (alpha.png) estimates the fraction of it the frame's triangles cover; the
    rasterizer's coverage of the same camera (cameras.json), four times finer, is that fraction: they
    agree in total to 1 % (the awns' thin lines included) and pixel by pixel up to the sampling noise."""
    import json

    from spica.commands.render import read_grown_ear

    out, _ = photoreal_stages
    _, run = read_grown_ear(small_grown_run)
    for entry in json.loads((out / "cameras.json").read_text())["cameras"]:
        camera = Camera(np.array(entry["K"]), np.array(entry["world_to_camera"]), entry["width"], entry["height"])
        frame = entry["frame"]
        scene = ear_scene(run.vertices[frame], run.faces, run.vertex_organ, run.present[frame])
        coverage = _coverage(scene, camera)
        alpha = _pixels(out / entry["image"].replace("rgb.png", "alpha.png")) / 255.0
        assert alpha.sum() == pytest.approx(coverage.sum(), rel=0.01)
        edge = (coverage > 0) & (coverage < 1)
        difference = np.abs(alpha - coverage)
        # whole pixels in or out: alike but where an awn thinner than the 4 x 4 grid's spacing slips it
        assert (difference[~edge] > 1.5 / 255).mean() < 0.01
        # part-covered pixels: 8 samples estimate a fraction c with a standard deviation of
        # sqrt(c (1 - c) / 8), 0.14 on average over c: a mean absolute error of about 0.11
        assert difference[edge].mean() < 0.15


# ---- a plot -----------------------------------------------------------------------------------------

#: the plot frames shown: anthesis (green leaves and ears) and maturity
PLOT_FRAMES = (1, 3)


def _organ_types(folder):
    """(H, W) str: the organ type at every pixel of a plot image (organ.png and labels.json), '' for none."""
    import json

    names = json.loads((folder / "labels.json").read_text())["organ"]
    types = np.array([""] + [names[str(i)].split(".")[2] for i in range(1, len(names) + 1)])
    return types[_pixels(folder / "organ.png").astype(np.int64)]


@pytest.fixture(scope="module")
def photoreal_plot(small_plot_folder, tmp_path_factory):
    """conftest's small plot (0.3 m x 0.1 m, two rows) from above (gwhd), at anthesis and at maturity,
    path-traced at 128 x 128 and 8 samples with labels; the time per image printed."""
    out = tmp_path_factory.mktemp("photoreal-plot") / "out"
    printed = []
    for frame in PLOT_FRAMES:
        stdout = io.StringIO()
        with contextlib.redirect_stdout(stdout):
            code = main(["render", str(small_plot_folder), "--out", str(out), "--frame", str(frame), "--engine",
                         "photoreal", "--samples", "8", "--size", "128x128", "--labels", "--variant", "scalar_rgb",
                         "--seed", "3"])
        assert code == 0
        printed.append(stdout.getvalue())
    return out, printed


@pytest.mark.slow
def test_a_plots_silhouette_is_the_union_of_its_masks(small_plot_folder):
    """The plot's culms without their soil, path-traced from above with the gwhd preset: alpha > 1/2 is
    the label raster's plant pixels (semantic ear, awn, leaf, stem).

    Where the issue's IoU >= 0.98 means something it holds with room: on the pixels that are whole (the
    raster's coverage four times finer is 0 or 1 there) IoU >= 0.99, a one-pixel shift gives 0.94. Over
    every pixel a plot cannot reach 0.98 at this size, whatever the renderer: a quarter of its plant
    pixels are edges of leaves, stems and awns narrower than a pixel or two, where the labels read the
    pixel's centre and the picture its area; the label mask against the raster's own coverage four times
    finer (the area a perfect picture shows) scores 0.973-0.976 on this plot at 128 x 128, and the noise of
    16 samples on alpha costs about another 0.01 (8 samples cost up to 0.023: 0.950 at frame 3 once the
    placing order changed, 0.968 there with 32). So over every pixel IoU >= 0.95, and the alpha summed over
    the image is the covered area to 1 % (a misplaced or mis-scaled camera would move both)."""
    from spica.commands.render import photoreal_plot_frame, plot_camera
    from spica.images.plot_scene import plot_scene
    from spica.outputs.plot_frames import read_plot_folder

    run, _ = read_plot_folder(small_plot_folder)
    for frame in PLOT_FRAMES:
        drawn = plot_scene(run, frame, ground=False)
        camera = plot_camera(run, frame, "gwhd", size=(128, 128), rng=None)
        maps = label_maps(rasterize(drawn.scene.vertices, drawn.scene.faces, camera), drawn.scene,
                          drawn.organs.hierarchy, camera)
        _, alpha = photoreal_plot_frame(run, frame, drawn, camera, Lighting(), _quality(samples=16))
        plants = maps.semantic >= 2  # not sky (0) nor soil (1)
        covered = alpha > 127
        coverage = _coverage(drawn.scene, camera)
        whole = (coverage == 0) | (coverage == 1)
        assert 0.2 < plants.mean() < 0.8
        assert _iou(covered & whole, plants & whole) >= 0.99
        assert _iou(covered, plants) >= 0.95
        assert alpha.sum() / 255 == pytest.approx(coverage.sum(), rel=0.01)


@pytest.mark.slow
def test_a_plots_image_shows_its_leaves_ears_and_soil_as_a_field(photoreal_plot):
    """From above (gwhd), on the pixels of each kind (organ.png): at anthesis leaves and ears green (G/R
    above 1, Adamsen et al. 1999) and soil between the rows; at maturity the ears straw-gold (G/R below 1,
    R - B over R + G + B up by 0.05) and lighter than at anthesis, the dead blades browner (lower G/R) and
    darker than the ears, as their colours are (blade (0.42, 0.30, 0.14), ripe ear (0.78, 0.64, 0.36)).
    The soil covers every pixel not a plant's (alpha 1 everywhere) and keeps its colour; the time per
    image is printed."""
    out, printed = photoreal_plot

    def colours(frame):
        folder = out / f"frame_{frame:03d}"
        rgb, types = _lin(_pixels(folder / "rgb.png")), _organ_types(folder)
        kinds = {"ear": np.isin(types, ("floret", "glume", "rachis")), "blade": types == "blade",
                 "leaf": np.isin(types, ("blade", "leaf")), "soil": _pixels(folder / "semantic.png") == 1}
        assert (_pixels(folder / "alpha.png") == 255).all()
        return {kind: (rgb[mask].mean(axis=0), mask.mean()) for kind, mask in kinds.items()}

    def green_red(c):
        return c[1] / c[0]

    def golden(c):
        return (c[0] - c[2]) / c.sum()

    def luminance(c):
        return c @ [0.2126, 0.7152, 0.0722]

    anthesis, maturity = colours(PLOT_FRAMES[0]), colours(PLOT_FRAMES[1])
    for kind in ("ear", "leaf"):
        assert green_red(anthesis[kind][0]) > 1.0 > green_red(maturity[kind][0])
    assert anthesis["soil"][1] > 0.2  # the soil shows between the two rows
    assert golden(maturity["ear"][0]) > golden(anthesis["ear"][0]) + 0.05
    assert luminance(maturity["ear"][0]) > 2.0 * luminance(anthesis["ear"][0])
    assert green_red(maturity["blade"][0]) < green_red(maturity["ear"][0])
    assert luminance(maturity["blade"][0]) < 0.8 * luminance(maturity["ear"][0])
    soil = [colours_["soil"][0] for colours_ in (anthesis, maturity)]
    assert np.allclose(soil[0], soil[1], rtol=0.1) and green_red(soil[0]) < 0.9  # the PROSAIL soil's hue
    for frame, text in zip(PLOT_FRAMES, printed):
        assert f"frame_{frame:03d}: " in text and " s\n" in text and "photoreal, Mitsuba scalar_rgb" in text


@pytest.mark.slow
def test_a_plots_labels_are_the_previews_and_its_picture_is_the_same_bytes_again(photoreal_plot, small_plot_folder,
                                                                               tmp_path):
    """The photoreal engine changes the picture only: the label files are the preview engine's, byte for
    byte (same camera, same scene); the same seed draws the same picture and alpha, byte for byte
    (Mitsuba's scalar variant is deterministic; another sampler seed is tested on the sphere above)."""
    out, _ = photoreal_plot
    frame = PLOT_FRAMES[1]
    arguments = ["render", str(small_plot_folder), "--frame", str(frame), "--size", "128x128", "--labels"]
    photo = ["--engine", "photoreal", "--samples", "8", "--variant", "scalar_rgb"]
    with contextlib.redirect_stdout(io.StringIO()):
        assert main([*arguments, "--out", str(tmp_path / "preview"), "--seed", "3"]) == 0
        assert main([*arguments, *photo, "--out", str(tmp_path / "again"), "--seed", "3"]) == 0
    name = f"frame_{frame:03d}"
    for label in ("organ.png", "ear.png", "leaf.png", "stem.png", "semantic.png", "geometry.npz", "labels.json"):
        assert (out / name / label).read_bytes() == (tmp_path / "preview" / name / label).read_bytes(), label
    assert (out / "cameras.json").read_bytes() == (tmp_path / "preview" / "cameras.json").read_bytes()
    for picture in ("rgb.png", "alpha.png"):
        assert (out / name / picture).read_bytes() == (tmp_path / "again" / name / picture).read_bytes()
    assert (out / name / "rgb.png").read_bytes() != (tmp_path / "preview" / name / "rgb.png").read_bytes()
