"""Photoreal pictures: the labels' own triangles and camera, path-traced by Mitsuba 3 on the CPU.

:func:`render_photoreal` takes a generic :class:`~spica.images.labels.Scene` (triangles in metres,
the organ of every face, :data:`~spica.images.labels.SOIL` for the ground), the material of every
organ (:class:`SceneMaterials`: a kind of :data:`MATERIALS` and a linear RGB colour), a
:class:`~spica.images.camera.Camera` and a :class:`~spica.images.shading.Lighting`, and returns
linear, premultiplied RGBA. The camera is the labels' camera (:func:`sensor_dict`: OpenCV's
``K`` and ``world_to_camera`` as Mitsuba's perspective sensor), the triangles are the labels'
triangles, so a mask of :func:`~spica.images.labels.label_maps` is the pixels its instance
covers in the picture (up to the anti-aliased edge: the picture averages each pixel, the labels
read its centre). An ear and a plot hand their organs through :func:`ear_materials` (a plot's
are every culm's: ears, leaves and stems).

Mitsuba is optional (``pip install 'spica[render]'``): :func:`load_mitsuba` imports it and sets
its variant, or raises :class:`~spica.errors.MissingDependencyError` naming what to install.
Every value of the materials and the light, and its source, is in ``docs/guide/photoreal.md``.
"""

from __future__ import annotations

import functools
import subprocess
import sys
from dataclasses import dataclass
from typing import Any

import numpy as np

from spica.errors import InputError, MissingDependencyError
from spica.images.camera import Camera
from spica.images.labels import NEAR, SOIL, Scene
from spica.images.shading import SOIL_REFLECTANCE, Lighting, mottle

__all__ = ["INSTALL", "VARIANTS", "ANTHER_COLOUR", "ANTHER_COVER", "Material", "MATERIALS", "KIND_OF_TYPE",
           "WET_SOIL_REFLECTANCE", "SceneMaterials",
           "Quality", "DRAFT", "load_mitsuba", "choose_variant", "sensor_dict", "ear_materials", "soil_texture",
           "sky_radiance", "render_photoreal"]

#: what to install for the photoreal engine
INSTALL = "pip install 'spica[render]' (Mitsuba 3, PyPI mitsuba>=3.5)"
#: Mitsuba variants the engine runs on: the CPU's scalar one always, the LLVM one where it works
VARIANTS = ("scalar_rgb", "llvm_ad_rgb")

#: PROSAIL default wet-soil reflectance at 670, 550 and 450 nm (Jacquemoud et al. 2009; the
#: soil spectrum of the prosail package), the other end of :data:`SOIL_REFLECTANCE`
WET_SOIL_REFLECTANCE = (0.039, 0.029, 0.025)
#: linear RGB of a wheat anther, pale yellow (a setting of this project: anthers are yellow in the
#: floras; no measured colour was at hand)
ANTHER_COLOUR = (0.80, 0.66, 0.20)
#: the part of a flowering floret's face its three hanging anthers cover: 2.5-4 mm anthers beside
#: a 9.5-12 mm lemma (Flora of New Zealand; docs/reference-data.md, Glumes, lemma and palea), about a third
ANTHER_COVER = 0.3


@dataclass(frozen=True)
class Material:
    """How one kind of organ reflects and transmits light (Mitsuba's ``principledthin`` BSDF).

    Attributes
    ----------
    roughness : float
        GGX roughness of the specular lobe (0 mirror, 1 matte).
    sheen : float
        Grazing-angle sheen, the faint shine of glumes and lemmas.
    diffuse_transmission : float
        Mitsuba's ``diff_trans`` in [0, 2]: 0 reflects all diffuse light, 2 transmits all;
        ``2 t / (r + t)`` of a leaf's reflectance r and transmittance t.
    eta : float
        Refractive index of the surface (the cuticle's wax).
    """

    roughness: float
    sheen: float
    diffuse_transmission: float
    eta: float = 1.45


#: the kinds of organ and their optics (sources in docs/guide/photoreal.md)
MATERIALS = {
    # glumes, lemmas, paleas: papery bracts, a waxy sheen, some light through
    "chaff": Material(roughness=0.45, sheen=0.35, diffuse_transmission=0.25),
    # awns: thin, translucent against the sky
    "awn": Material(roughness=0.35, sheen=0.2, diffuse_transmission=0.9),
    # leaves: glossy (a large specular part, Vanderbilt 1985), r 0.09, t 0.04 (ADEL par.opt)
    "leaf": Material(roughness=0.3, sheen=0.0, diffuse_transmission=2 * 0.04 / (0.09 + 0.04)),
    # stems and the rachis: opaque, waxy
    "stem": Material(roughness=0.4, sheen=0.1, diffuse_transmission=0.0),
}
#: material kind of every organ type of ``ear_frames.npz`` and of a plot's culms (their blades are
#: leaves; internodes and sheaths the stem)
KIND_OF_TYPE = {"floret": "chaff", "glume": "chaff", "awn": "awn", "leaf": "leaf", "blade": "leaf", "rachis": "stem",
                "peduncle": "stem", "internode": "stem", "sheath": "stem"}


@dataclass(frozen=True, eq=False)
class SceneMaterials:
    """The material of every organ a :class:`~spica.images.labels.Scene` points into.

    Attributes
    ----------
    kind : (k,) str
        A key of :data:`MATERIALS` per organ.
    colour : (k, 3) float64
        Linear RGB base colour per organ.
    texture : float
        Amplitude of the fine colour texture along each organ (veins and mottle), a fraction.
    soil_moisture : float
        0 dry soil to 1 wet soil (:func:`soil_texture`).
    seed : int
        Seeds the soil's texture.
    soil : (3,) tuple of float
        Linear RGB of the dry soil (default :data:`SOIL_REFLECTANCE`; the preview's ``soil``).
    """

    kind: np.ndarray
    colour: np.ndarray
    texture: float = 0.08
    soil_moisture: float = 0.2
    seed: int = 0
    soil: tuple[float, float, float] = SOIL_REFLECTANCE


@dataclass(frozen=True)
class Quality:
    """How long the path tracer works on an image.

    Attributes
    ----------
    samples : int
        Samples per pixel.
    max_depth : int
        Longest light path (bounces + 1): light crosses several thin organs.
    seed : int
        The sampler's seed.
    variant : str
        A Mitsuba variant of :data:`VARIANTS`, or ``"auto"`` (:func:`choose_variant`).
    """

    samples: int = 64
    max_depth: int = 8
    seed: int = 0
    variant: str = "scalar_rgb"


#: ``--draft``: few samples (and, in the command, a small image)
DRAFT = Quality(samples=8, max_depth=6)


@functools.cache
def _llvm_works() -> bool:
    """Whether the LLVM variant renders here: tried in a child process, since an LLVM library
    too old for Dr.Jit aborts the process instead of raising."""
    probe = ("import mitsuba as mi; mi.set_variant('llvm_ad_rgb'); s = mi.load_dict({'type': 'scene', "
             "'i': {'type': 'path'}, 'e': {'type': 'constant'}, 'b': {'type': 'sphere', 'bsdf': "
             "{'type': 'principledthin'}}, 's': {'type': 'perspective', 'film': {'type': 'hdrfilm', "
             "'width': 4, 'height': 4}}}); mi.render(s, spp=4)")
    try:
        return subprocess.run([sys.executable, "-c", probe], capture_output=True, timeout=120).returncode == 0
    except (OSError, subprocess.SubprocessError):
        return False


def choose_variant(requested: str = "auto") -> str:
    """The Mitsuba variant to use: ``requested``, or for ``"auto"`` the LLVM one where it works
    (:func:`_llvm_works`) and the scalar one otherwise.

    Raises
    ------
    InputError
        An unknown variant, or the LLVM one asked for where it does not run.
    """
    if requested == "auto":
        return "llvm_ad_rgb" if _llvm_works() else "scalar_rgb"
    if requested not in VARIANTS:
        raise InputError(f"expected auto, {', '.join(VARIANTS)}, got {requested!r}", parameter="--variant")
    if requested == "llvm_ad_rgb" and not _llvm_works():
        raise InputError("Mitsuba's llvm_ad_rgb does not run here (it needs an LLVM library Dr.Jit accepts; "
                         "set DRJIT_LIBLLVM_PATH), use scalar_rgb", parameter="--variant")
    return requested


def load_mitsuba(variant: str = "scalar_rgb") -> Any:
    """The ``mitsuba`` module with ``variant`` set.

    Raises
    ------
    MissingDependencyError
        Mitsuba is not installed or does not load (the message names what to install).
    """
    try:
        import mitsuba
        mitsuba.set_variant(variant)
    except (ImportError, AttributeError, RuntimeError, OSError) as error:
        reason = str(error).splitlines()[0] if str(error) else type(error).__name__
        raise MissingDependencyError(f"the photoreal engine needs Mitsuba 3 ({reason}): {INSTALL}") from None
    return mitsuba


def sensor_dict(camera: Camera, *, samples: int, seed: int) -> dict[str, Any]:
    """Mitsuba's perspective sensor of an OpenCV camera, as a plugin dictionary.

    OpenCV's camera frame is x right, y down, z forward; Mitsuba's is x left, y up, z forward
    (its ``look_at``), a half turn about z: ``to_world = inverse(world_to_camera) diag(-1, -1, 1, 1)``.
    The horizontal field of view is ``2 atan(W / (2 fx))``; Mitsuba's pixel ``i`` spans
    ``[i, i + 1)`` where spica's has its centre at ``u = i``, so the principal point sits
    ``(cx + 0.5 - W / 2) / W`` of the width from the film's centre (and likewise in y, of the
    height); Mitsuba's ``principal_point_offset`` is minus that (it moves the image, tested
    against the rasterizer with off-centre principal points). The near
    clip is the rasterizer's :data:`~spica.images.labels.NEAR`. A box filter: each pixel averages
    what it covers, as a camera's sensor pixel does.

    Raises
    ------
    InputError
        A camera with skew or non-square pixels (``fx != fy``): Mitsuba's pinhole has neither.
    """
    K = camera.K
    if K[0, 1] != 0.0 or not np.isclose(K[0, 0], K[1, 1], rtol=1e-9):
        raise InputError("the photoreal engine needs square pixels and no skew (fx = fy, K[0][1] = 0)",
                         parameter="--camera")
    width, height = camera.width, camera.height
    to_world = np.linalg.inv(camera.world_to_camera) @ np.diag([-1.0, -1.0, 1.0, 1.0])
    return {"type": "perspective", "fov_axis": "x", "fov": float(np.degrees(2.0 * np.arctan(width / (2.0 * K[0, 0])))),
            "principal_point_offset_x": float((width / 2 - 0.5 - K[0, 2]) / width),
            "principal_point_offset_y": float((height / 2 - 0.5 - K[1, 2]) / height),
            "near_clip": NEAR, "far_clip": 1e4, "to_world": to_world.tolist(),
            "film": {"type": "hdrfilm", "width": width, "height": height, "pixel_format": "rgba",
                     "rfilter": {"type": "box"}},
            "sampler": {"type": "independent", "sample_count": int(samples), "seed": int(seed)}}


def ear_materials(organ_type: np.ndarray, organ_colour: np.ndarray, organ_height: np.ndarray, *,
                  seed: int = 0, variation: float = 0.05, along: float = 0.08,
                  anthers: np.ndarray | None = None) -> SceneMaterials:
    """The materials of one ear's organs at one frame, or of a plot's (every culm's organs in a row).

    Each organ takes the material kind of its type (:data:`KIND_OF_TYPE`) and its stage colour,
    varied a little: a brightness and a red-green balance drawn per organ (normal, ``variation``
    standard deviation; a Generator of ``seed``), and the spike's tip ``along`` paler and riper
    than its base (glume tips and awns lead the bases in senescence: an assumption, see docs/guide/photoreal.md). A
    flowering floret (``anthers``) shows its anthers: :data:`ANTHER_COVER` of its colour is
    :data:`ANTHER_COLOUR` (the organs carry no anther geometry).

    Parameters
    ----------
    organ_type : (k,) str
    organ_colour : (k, 3) float
        Linear RGB of every organ at the frame (``organ_colour[frame]`` of the run).
    organ_height : (k,) float
        Where each organ sits along its spike, 0 at its base and 1 at its tip (clipped; read for
        florets, glumes and awns only).
    seed : int
    variation, along : float
        Fractions.
    anthers : (k,) bool, optional
        Florets whose anthers hang out at this frame.
    """
    types = np.asarray(organ_type, dtype=str)
    colour = np.asarray(organ_colour, dtype=np.float64).reshape(-1, 3)
    rng = np.random.default_rng(seed)
    brightness = 1.0 + variation * rng.standard_normal(len(types))
    balance = 0.5 * variation * rng.standard_normal(len(types))
    position = np.clip(np.asarray(organ_height, dtype=np.float64), 0.0, 1.0)
    spike = np.isin(types, ("floret", "glume", "awn"))
    brightness = brightness * (1.0 + np.where(spike, along * (position - 0.5), 0.0))
    varied = colour * brightness[:, None]
    varied[:, 0] *= 1.0 + balance + np.where(spike, 0.5 * along * (position - 0.5), 0.0)
    varied[:, 1] *= 1.0 - balance
    if anthers is not None:
        flowering = np.asarray(anthers, dtype=bool)
        varied[flowering] = (1.0 - ANTHER_COVER) * varied[flowering] + ANTHER_COVER * np.asarray(ANTHER_COLOUR)
    kind = np.array([KIND_OF_TYPE.get(t, "stem") for t in types])
    return SceneMaterials(kind=kind, colour=np.clip(varied, 0.0, 0.95), seed=seed)


def soil_texture(size: int = 512, *, seed: int = 0, moisture: float = 0.2,
                 dry: tuple[float, float, float] = SOIL_REFLECTANCE) -> np.ndarray:
    """(size, size, 3) float32 linear RGB of a tile of soil that repeats seamlessly.

    Periodic value noise over four octaves (clods of the tile / 4 down to / 32), moisture
    darkening the hollows, and a scatter of small pale stones; the colour runs between the
    PROSAIL dry and wet soils (:data:`SOIL_REFLECTANCE`, :data:`WET_SOIL_REFLECTANCE`). Another
    ``dry`` colour (a brighter or darker soil) scales both ends alike, channel by channel.
    """
    rng = np.random.default_rng(seed)
    grid = np.arange(size) / size
    height = np.zeros((size, size))
    for octave, cells in enumerate((4, 8, 16, 32)):
        lattice = rng.random((cells, cells))
        x = grid * cells
        i = np.floor(x).astype(int)
        f = x - i
        f = f * f * (3 - 2 * f)
        i0, i1 = i % cells, (i + 1) % cells
        rows = lattice[i0][:, i0] * (1 - f)[None, :] + lattice[i0][:, i1] * f[None, :]
        rows1 = lattice[i1][:, i0] * (1 - f)[None, :] + lattice[i1][:, i1] * f[None, :]
        height += (rows * (1 - f)[:, None] + rows1 * f[:, None]) * 0.5 ** octave
    height = (height - height.min()) / max(np.ptp(height), 1e-12)
    wetness = np.clip(moisture + 0.35 * (0.5 - height), 0.0, 1.0)[..., None]
    dry = np.asarray(dry, dtype=np.float64)
    wet = np.asarray(WET_SOIL_REFLECTANCE) * (dry / np.asarray(SOIL_REFLECTANCE))
    # a wet soil is darker but not as dark as the PROSAIL extreme at a moisture of one
    colour = dry * (1 - wetness) + (0.4 * dry + 0.6 * wet) * wetness
    colour = colour * (0.85 + 0.3 * height[..., None])
    stones = rng.random((size, size)) < 0.0008
    for shift in ((0, 1), (1, 0), (1, 1)):
        stones |= np.roll(stones, shift, axis=(0, 1))
    colour[stones] = 1.15 * dry
    return colour.astype(np.float32)


def sky_radiance(lighting: Lighting, *, rows: int = 64) -> np.ndarray:
    """(rows, 2 rows, 3) float32: the sky's radiance as a latitude-longitude map (row 0 the zenith).

    :class:`~spica.images.shading.Lighting` counts light as the preview shades it: a white
    Lambertian surface facing up shows ``sky`` under the sky. Such a surface under irradiance
    ``E`` has radiance ``E / pi``, so the upper hemisphere brings ``E = pi sky``: uniform, the
    radiance ``sky``; overcast, the CIE standard overcast sky ``L(theta) = Lz (1 + 2 cos theta) / 3``
    with ``Lz = 9 sky / 7`` (the integral of ``L cos theta`` over the hemisphere is ``7 pi Lz / 9``).
    Below the horizon a grey ground returns the dry soil's mean reflectance of that light
    (radiance ``0.27 sky``), so a close-up without a ground plane is lit from below as over a field.
    """
    theta = (np.arange(rows) + 0.5) / rows * np.pi
    cosine = np.cos(theta)
    if lighting.overcast:
        upper = 9.0 * lighting.sky / 7.0 * (1.0 + 2.0 * np.clip(cosine, 0.0, None)) / 3.0
    else:
        upper = np.full(rows, float(lighting.sky))
    ground = float(np.mean(SOIL_REFLECTANCE)) * lighting.sky
    radiance = np.where(cosine > 0, upper, ground)
    return np.repeat(np.broadcast_to(radiance[:, None, None], (rows, 2 * rows, 1)), 3, axis=2).astype(np.float32)


def _mesh(mi: Any, name: str, vertices: np.ndarray, faces: np.ndarray, bsdf: Any, *,
          colour: np.ndarray | None = None, uv: np.ndarray | None = None) -> Any:
    """A Mitsuba mesh of the used vertices of ``faces``, smooth normals, optional vertex colour or uv."""
    used, inverse = np.unique(faces, return_inverse=True)
    props = mi.Properties()
    props["bsdf"] = bsdf
    mesh = mi.Mesh(name, len(used), len(faces), props, has_vertex_normals=True, has_vertex_texcoords=uv is not None)
    if colour is not None:
        mesh.add_attribute("vertex_color", 3, np.ascontiguousarray(colour[used], dtype=np.float32).ravel())
    params = mi.traverse(mesh)
    params["vertex_positions"] = np.ascontiguousarray(vertices[used], dtype=np.float32).ravel()
    params["faces"] = np.ascontiguousarray(inverse.reshape(-1, 3), dtype=np.uint32).ravel()
    if uv is not None:
        params["vertex_texcoords"] = np.ascontiguousarray(uv[used], dtype=np.float32).ravel()
    params.update()
    mesh.recompute_vertex_normals()
    return mesh


def _scene_dict(mi: Any, scene: Scene, materials: SceneMaterials, camera: Camera, lighting: Lighting,
                quality: Quality, soil_tile: float) -> dict[str, Any]:
    vertices = np.asarray(scene.vertices, dtype=np.float64)
    faces = np.asarray(scene.faces, dtype=np.int64)
    organ = np.asarray(scene.face_organ, dtype=np.int64)
    sensor = sensor_dict(camera, samples=quality.samples, seed=quality.seed)
    sensor["to_world"] = mi.ScalarTransform4f(sensor["to_world"])
    sky = mi.Bitmap(sky_radiance(lighting))
    document: dict[str, Any] = {
        "type": "scene",
        "integrator": {"type": "path", "max_depth": int(quality.max_depth), "hide_emitters": True},
        "sensor": sensor,
        # Mitsuba's environment maps have +y up; spica's world has +z up
        "sky": {"type": "envmap", "bitmap": sky, "to_world": mi.ScalarTransform4f().rotate([1, 0, 0], 90)},
    }
    if lighting.sun > 0:
        # pi sun: a white Lambertian surface facing the sun shows sun (the preview's units)
        document["sun"] = {"type": "directional", "direction": (-lighting.sun_direction).tolist(),
                           "irradiance": {"type": "rgb", "value": [float(np.pi * lighting.sun)] * 3}}
    # vertex colour: the organ's colour times a fine texture of the position (veins along
    # upright organs, a mottle); a vertex takes the organ of the last face that uses it
    on_organ = organ >= 0
    vertex_organ = np.zeros(len(vertices), dtype=np.int64)
    vertex_organ[faces[on_organ].ravel()] = np.repeat(organ[on_organ], 3)
    texture = 1.0 + materials.texture * 2.5 * (mottle(vertices, cells=(0.0021, 0.0007)) - 1.0)
    organ_colour = np.asarray(materials.colour, dtype=np.float64).reshape(-1, 3)
    colour = (organ_colour[vertex_organ] * texture[:, None] if on_organ.any()
              else np.zeros((len(vertices), 3)))
    face_kind = np.full(len(faces), "", dtype=object)
    face_kind[on_organ] = np.asarray(materials.kind, dtype=str)[organ[on_organ]]
    for kind, material in MATERIALS.items():
        chosen = face_kind == kind
        if not chosen.any():
            continue
        bsdf = mi.load_dict({"type": "principledthin", "base_color": {"type": "mesh_attribute", "name": "vertex_color"},
                             "roughness": material.roughness, "sheen": material.sheen,
                             "diff_trans": material.diffuse_transmission, "eta": material.eta})
        document[kind] = _mesh(mi, kind, vertices, faces[chosen], bsdf, colour=np.clip(colour, 0.0, 0.95))
    ground = organ == SOIL
    if ground.any():
        tile = soil_texture(seed=materials.seed, moisture=materials.soil_moisture, dry=materials.soil)
        bsdf = mi.load_dict({"type": "diffuse", "reflectance": {"type": "bitmap", "bitmap": mi.Bitmap(tile),
                                                                "raw": True, "wrap_mode": "repeat"}})
        document["soil"] = _mesh(mi, "soil", vertices, faces[ground], bsdf, uv=vertices[:, :2] / soil_tile)
    return document


def render_photoreal(scene: Scene, materials: SceneMaterials, camera: Camera, lighting: Lighting,
                     quality: Quality = Quality(), *, soil_tile: float = 0.25) -> np.ndarray:
    """Path-trace a scene with the labels' camera.

    Parameters
    ----------
    scene : Scene
        Triangles (m) and the organ of every face; :data:`~spica.images.labels.SOIL` faces are
        the ground, textured with :func:`soil_texture` repeating every ``soil_tile`` metres.
    materials : SceneMaterials
        Of the organs ``scene.face_organ`` points into.
    camera : Camera
        Square pixels, no skew (:func:`sensor_dict`).
    lighting : Lighting
        Sun (a directional light of irradiance ``pi sun`` from ``sun_direction``) and sky
        (:func:`sky_radiance`), in the units of the preview's shading.
    quality : Quality

    Returns
    -------
    (H, W, 4) float32
        Linear RGB premultiplied by alpha, and alpha: the fraction of the pixel the scene covers
        (0 where the sky or the backdrop shows). Composite ``rgb + (1 - alpha) background``.

    Raises
    ------
    MissingDependencyError
        Mitsuba is missing (:func:`load_mitsuba`) or fails.
    InputError
        A camera Mitsuba cannot represent (:func:`sensor_dict`).
    """
    mi = load_mitsuba(choose_variant(quality.variant))
    sensor_dict(camera, samples=quality.samples, seed=quality.seed)  # refuses an odd camera before loading
    try:
        document = _scene_dict(mi, scene, materials, camera, lighting, quality, soil_tile)
        image = mi.render(mi.load_dict(document), seed=int(quality.seed), spp=int(quality.samples))
    except RuntimeError as error:  # Mitsuba's own failures (a plugin, the JIT, memory)
        reason = str(error).splitlines()[0] if str(error) else type(error).__name__
        raise MissingDependencyError(f"Mitsuba {quality.variant} failed ({reason}): {INSTALL}") from None
    return np.array(image, dtype=np.float32).reshape(camera.height, camera.width, 4)
