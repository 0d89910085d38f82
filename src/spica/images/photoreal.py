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
are every culm's: ears, leaves and stems). Florets and glumes draw their veins and keels
(:data:`VEINS`) from each vertex's place on its own organ (:attr:`SceneMaterials.surface`), so the
lines follow the organ, not the world.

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
from spica.phenology.parameters import DevelopmentParameters

__all__ = ["INSTALL", "VARIANTS", "ANTHER_COLOUR", "ANTHER_COVER", "Material", "MATERIALS", "KIND_OF_TYPE",
           "WET_SOIL_REFLECTANCE", "Vein", "VEINS", "VEIN_GREEN", "VEIN_PALE", "VEIN_STRAW", "VEIN_TEXELS", "SceneMaterials",
           "vein_profile", "ripeness", "vertex_colours",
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
class Vein:
    """One longitudinal line of a glume or a floret: a vein (nerve) or a keel, base to tip.

    Attributes
    ----------
    across : float
        Where it runs, in the organ's across-coordinate
        (:mod:`spica.organs.surface_coordinates`: a glume's u, a floret's azimuth from its midrib).
    half_width : float
        Half its width, in the same coordinate.
    strength : float
        How much of the vein's colour it shows at its centre (0 none, 1 all).
    """

    across: float
    half_width: float
    strength: float


def _symmetric(centre: float, step: float, count: int, half_width: float, strength: float) -> tuple[Vein, ...]:
    """``count`` veins either side of ``centre``, ``step`` apart."""
    return tuple(Vein(centre + side * k * step, half_width, strength) for k in range(1, count + 1) for side in (-1, 1))


#: the veins and keels of each veined organ type (sources in docs/guide/photoreal.md): a glume's
#: keel on its midline and three veins either side (7: glumes are 5-9-veined, GrassBase); a
#: floret's lemma midrib (its keel above) and three nerves either side (7-nerved, Flora of New
#: Zealand; 5-9, GrassBase), on the folded azimuth, and the palea's two keels (GrassBase)
VEINS = {
    "glume": (Vein(0.5, 0.025, 1.0), *_symmetric(0.5, 0.11, 3, 0.016, 0.7)),
    "floret": (Vein(0.0, 0.02, 1.0), *(Vein(a, 0.014, 0.65) for a in (0.12, 0.24, 0.36)), Vein(0.72, 0.015, 0.7)),
}
#: a vein's colour over its organ's when green: darker, and greener (red and blue fall more)
VEIN_GREEN = (0.66, 0.78, 0.62)
#: a ripe organ's veins and keels: this part of the way to pale straw (``VEIN_STRAW``), lighter
VEIN_PALE = 0.6
VEIN_STRAW = (0.92, 0.86, 0.66)
#: texels of the vein profile texture over the across-coordinate's [0, 1]
VEIN_TEXELS = 2048


def vein_profile(across: np.ndarray, organ_type: str) -> np.ndarray:
    """How much of the vein colour shows at ``across`` (any shape), in [0, 1]: the strongest of
    the organ type's :data:`VEINS` there, each a smooth bump ``strength (1 - (d / half_width)^2)^2``."""
    across = np.asarray(across, dtype=np.float64)
    weight = np.zeros_like(across)
    for vein in VEINS[organ_type]:
        d = (across - vein.across) / vein.half_width
        weight = np.maximum(weight, vein.strength * np.clip(1.0 - d * d, 0.0, None) ** 2)
    return weight


def ripeness(colour: np.ndarray) -> np.ndarray:
    """(k,) in [0, 1]: how far each (k, 3) linear RGB colour has gone from the green ear's to the ripe
    ear's (:class:`~spica.phenology.parameters.DevelopmentParameters` defaults), by projection."""
    defaults = DevelopmentParameters()
    green, ripe = np.asarray(defaults.green_colour), np.asarray(defaults.ripe_colour)
    way = ripe - green
    return np.clip((np.asarray(colour, dtype=np.float64).reshape(-1, 3) - green) @ way / (way @ way), 0.0, 1.0)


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
        Amplitude of the fine colour texture of each organ (a mottle), a fraction.
    soil_moisture : float
        0 dry soil to 1 wet soil (:func:`soil_texture`).
    seed : int
        Seeds the soil's texture.
    soil : (3,) tuple of float
        Linear RGB of the dry soil (default :data:`SOIL_REFLECTANCE`; the preview's ``soil``).
    organ_type : (k,) str, optional
        Every organ's type: florets and glumes with ``surface`` coordinates take :data:`VEINS`.
    ripeness : (k,) float, optional
        0 green to 1 ripe per organ (:func:`ripeness`), the colour of the veins; default 0.
    surface : (n, 2) float, optional
        ``(along, across)`` of the scene's vertices on their own organ
        (:func:`spica.organs.surface_coordinates.organ_surface_coordinates`), NaN off florets and
        glumes; vertices past its end (the ground) have none. Without it no veins are drawn and
        every organ's texture is a mottle of the world position.
    veins : float
        Contrast of the veins, a factor of :data:`VEINS`' strengths (0: none).
    """

    kind: np.ndarray
    colour: np.ndarray
    texture: float = 0.08
    soil_moisture: float = 0.2
    seed: int = 0
    soil: tuple[float, float, float] = SOIL_REFLECTANCE
    organ_type: np.ndarray | None = None
    ripeness: np.ndarray | None = None
    surface: np.ndarray | None = None
    veins: float = 1.0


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
                  anthers: np.ndarray | None = None, surface: np.ndarray | None = None) -> SceneMaterials:
    """The materials of one ear's organs at one frame, or of a plot's (every culm's organs in a row).

    Each organ takes the material kind of its type (:data:`KIND_OF_TYPE`) and its stage colour,
    varied a little: a brightness and a red-green balance drawn per organ (normal, ``variation``
    standard deviation; a Generator of ``seed``), and the spike's tip ``along`` paler and riper
    than its base (glume tips and awns lead the bases in senescence: an assumption, see docs/guide/photoreal.md). A
    flowering floret (``anthers``) shows its anthers: :data:`ANTHER_COVER` of its colour is
    :data:`ANTHER_COLOUR` (the organs carry no anther geometry). Florets and glumes take their
    :data:`VEINS` where ``surface`` gives their vertices' place on the organ, coloured by the
    ripeness of their stage colour (:func:`ripeness`).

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
    surface : (n, 2) float, optional
        :attr:`SceneMaterials.surface` of the scene drawn.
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
    return SceneMaterials(kind=kind, colour=np.clip(varied, 0.0, 0.95), seed=seed, organ_type=types,
                          ripeness=ripeness(colour), surface=surface)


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


def vertex_colours(scene: Scene, materials: SceneMaterials) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The base colour of every vertex of a scene, the colour of its veins, and its across-coordinate.

    A vertex takes the organ of the last face that uses it, and that organ's colour times a fine
    texture of amplitude ``materials.texture``: on a floret or a glume with surface coordinates a
    value noise of its place on the organ (``along``, ``across`` over some 10 and 6 mm, each organ
    its own), so its colours move with the organ whatever its pose; elsewhere a value noise of the
    world position (streaks along upright organs and a mottle). Its veins' colour is that colour
    darker and greener (:data:`VEIN_GREEN`) for a green organ, paler, towards straw
    (:data:`VEIN_STRAW`, :data:`VEIN_PALE`), for a ripe one, mixed by the organ's ripeness; the
    picture shows it where :func:`vein_profile` of the across-coordinate says, times ``materials.veins``.

    Returns
    -------
    colour, vein_colour : (n, 3) float64
        Linear RGB, clipped to [0, 0.95].
    across : (n,) float64
        The across-coordinate of the vertices of veined organs, NaN elsewhere.
    """
    vertices = np.asarray(scene.vertices, dtype=np.float64)
    faces = np.asarray(scene.faces, dtype=np.int64)
    organ = np.asarray(scene.face_organ, dtype=np.int64)
    n = len(vertices)
    on_organ = organ >= 0
    vertex_organ = np.full(n, -1, dtype=np.int64)
    vertex_organ[faces[on_organ].ravel()] = np.repeat(organ[on_organ], 3)
    has_organ = vertex_organ >= 0
    surface = np.full((n, 2), np.nan)
    if materials.surface is not None:
        given = np.asarray(materials.surface, dtype=np.float64).reshape(-1, 2)[:n]
        surface[:len(given)] = given
    types = (np.asarray(materials.organ_type, dtype=str) if materials.organ_type is not None
             else np.full(len(materials.kind), ""))
    veined_type = np.append(np.isin(types, list(VEINS)), False)  # index -1 (no organ): not veined
    veined = np.isfinite(surface).all(axis=1) & veined_type[vertex_organ]
    cells = (0.0021, 0.0007)
    noise = mottle(vertices, cells=cells)
    # on the organ: across over some 6 mm, along over 10, every organ 50 mm from the next
    place = np.stack([surface[veined, 1] * 0.006 + vertex_organ[veined] * 0.05, surface[veined, 0] * 0.010], axis=1)
    noise[veined] = mottle(place, cells=cells)
    texture = 1.0 + materials.texture * 2.5 * (noise - 1.0)
    organ_colour = np.asarray(materials.colour, dtype=np.float64).reshape(-1, 3)
    colour = np.zeros((n, 3))
    colour[has_organ] = organ_colour[vertex_organ[has_organ]] * texture[has_organ, None]
    ripe = np.zeros(len(organ_colour)) if materials.ripeness is None else np.asarray(materials.ripeness, np.float64)
    r = np.append(ripe, 0.0)[vertex_organ][:, None]
    green_vein = colour * np.asarray(VEIN_GREEN)
    pale_vein = colour + VEIN_PALE * (np.asarray(VEIN_STRAW) - colour)
    vein = colour + materials.veins * ((1.0 - r) * green_vein + r * pale_vein - colour)
    across = np.where(veined, surface[:, 1], np.nan)
    return np.clip(colour, 0.0, 0.95), np.clip(vein, 0.0, 0.95), across


def _mesh(mi: Any, name: str, vertices: np.ndarray, faces: np.ndarray, bsdf: Any, *,
          colour: np.ndarray | None = None, uv: np.ndarray | None = None,
          vein_colour: np.ndarray | None = None) -> Any:
    """A Mitsuba mesh of the used vertices of ``faces``, smooth normals, optional vertex colours
    (``vertex_color``, ``vertex_vein``) or uv."""
    used, inverse = np.unique(faces, return_inverse=True)
    props = mi.Properties()
    props["bsdf"] = bsdf
    mesh = mi.Mesh(name, len(used), len(faces), props, has_vertex_normals=True, has_vertex_texcoords=uv is not None)
    if colour is not None:
        mesh.add_attribute("vertex_color", 3, np.ascontiguousarray(colour[used], dtype=np.float32).ravel())
    if vein_colour is not None:
        mesh.add_attribute("vertex_vein", 3, np.ascontiguousarray(vein_colour[used], dtype=np.float32).ravel())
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
    on_organ = organ >= 0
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
    colour, vein_colour, across = vertex_colours(scene, materials)
    organ_type = (np.asarray(materials.organ_type, dtype=str) if materials.organ_type is not None
                  else np.full(len(materials.kind), ""))
    face_kind = np.full(len(faces), "", dtype=object)
    face_kind[on_organ] = np.asarray(materials.kind, dtype=str)[organ[on_organ]]
    face_veins = np.full(len(faces), "", dtype=object)
    veined = on_organ & np.isfinite(across[faces]).all(axis=1)
    face_veins[veined] = organ_type[organ[veined]]
    for kind, material in MATERIALS.items():
        for veins in ("", *VEINS):
            chosen = (face_kind == kind) & (face_veins == veins)
            if not chosen.any():
                continue
            optics = {"roughness": material.roughness, "sheen": material.sheen,
                      "diff_trans": material.diffuse_transmission, "eta": material.eta}
            plain = {"type": "principledthin", "base_color": {"type": "mesh_attribute", "name": "vertex_color"}, **optics}
            if not veins:
                name = kind
                mesh = _mesh(mi, name, vertices, faces[chosen], mi.load_dict(plain), colour=colour)
            else:
                # the organ's colour and its veins' blended by the vein profile of the across-coordinate
                name = f"{kind}_{veins}"
                profile = vein_profile((np.arange(VEIN_TEXELS) + 0.5) / VEIN_TEXELS, veins)
                weight = {"type": "bitmap", "bitmap": mi.Bitmap(profile.reshape(1, -1, 1).astype(np.float32)),
                          "raw": True, "wrap_mode": "clamp", "filter_type": "bilinear"}
                vein = {"type": "principledthin", "base_color": {"type": "mesh_attribute", "name": "vertex_vein"},
                        **optics}
                bsdf = mi.load_dict({"type": "blendbsdf", "weight": weight, "a": plain, "b": vein})
                uv = np.stack([np.nan_to_num(across), np.full(len(across), 0.5)], axis=1)
                mesh = _mesh(mi, name, vertices, faces[chosen], bsdf, colour=colour, uv=uv, vein_colour=vein_colour)
            document[name] = mesh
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
