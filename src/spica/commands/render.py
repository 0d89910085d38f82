"""``spica render``: pictures and exact labels of a grown ear or a plot, frame by frame.

:func:`render_command` reads a ``spica grow`` folder (its ``ear_frames.npz`` through
:func:`spica.outputs.npz.read_ear_frames`), checks every input before it draws anything, then
for every frame shown writes ``DIR/<image>/rgb.png`` and, with labels, the id maps, the semantic
map, depth and normals and ``labels.json`` (what each id is), then ``DIR/cameras.json`` and the
annotation files of :mod:`spica.images.annotations`.

The scene of an ear is its organs present at the frame; under every preset but ``closeup`` a
soil plane lies at the lowest point of the frame (the cut end of the culm: the ear's base on the
ground). A ``spica plot`` folder (it holds ``plot.json``) is read through
:func:`spica.outputs.plot_frames.read_plot_folder`; its scene is every culm at the frame on soil
(:func:`spica.images.plot_scene.plot_scene`), its id maps add leaves and stems and are numbered
per image (:func:`write_plot_labels`). Either engine draws either input: the photoreal engine
path-traces the same scene with the same camera (:func:`photoreal_frame`, :func:`photoreal_plot_frame`).
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, replace
from functools import lru_cache
from os import PathLike
from pathlib import Path
from typing import Callable

import numpy as np

from spica.atomic import write_atomic
from spica.errors import InputError, MissingDependencyError
from spica.images.camera import PRESETS, Camera, SceneBounds, load_camera, preset_camera, write_cameras_json
from spica.images.files import write_npz, write_png
from spica.images.labels import (SEMANTIC_CLASSES, EarHierarchy, LabelMaps, Raster, Scene, ear_hierarchy, ear_scene,
                                 label_maps, rasterize)
from spica.images.shading import CLOSEUP_LIGHTING, DEFAULT_LIGHTING, OVERCAST_LIGHTING, Lighting, shade, to_srgb8
from spica.run import EarRun

__all__ = ["RenderedImage", "RenderReport", "parse_size", "read_grown_ear", "ear_bounds", "grain_florets",
           "flowering_florets", "surface_coordinates", "ANTHERS_SHOWN", "render_frame", "photoreal_frame", "image_lighting", "write_labels",
           "render_command", "LABEL_FILES", "SPIKE_TYPES", "ENGINES", "DRAFT_SIZE", "PHOTO_BACKDROP",
           "PHOTO_CLOSEUP_FILL", "PLOT_LABEL_FILES", "compact_ids", "write_plot_labels", "render_plot_frame",
           "plot_camera", "plot_ear_grains", "plot_ear_flowering", "photoreal_plot_frame", "render_plot_folder"]

#: organ types a preset frames (the spike; awns, peduncle and leaf may leave the picture)
SPIKE_TYPES = ("floret", "glume", "rachis")
#: the label files of every image: id maps (16-bit PNG), the semantic map (8-bit PNG), geometry
LABEL_FILES = ("organ.png", "ear.png", "spikelet.png", "floret.png", "awn.png", "semantic.png", "geometry.npz",
               "labels.json")
#: the picture's engines: the rasterizer's own shading, or Mitsuba's path tracer
ENGINES = ("preview", "photoreal")
#: image size of ``--draft`` when no ``--size`` is given
DRAFT_SIZE = (256, 256)
#: the photoreal close-up's backdrop: a neutral grey card of 18 % reflectance (linear RGB)
PHOTO_BACKDROP = (0.18, 0.18, 0.18)
#: the photoreal close-up's sky (its fill light) over the preview's: the path tracer's sky is
#: hidden in part by the spike's own organs (the preview's is not), and twice the fill gives the
#: ear about the preview's exposure
PHOTO_CLOSEUP_FILL = 2.0


@dataclass(frozen=True, eq=False)
class RenderedImage:
    """One image of a frame: its camera, raster and maps (kept for the annotation writers).

    Attributes
    ----------
    name : str
        Folder name of the image in the output (``frame_011``).
    frame : int
    camera : Camera
    scene : Scene
    raster : Raster
    maps : LabelMaps
    """

    name: str
    frame: int
    camera: Camera
    scene: Scene
    raster: Raster
    maps: LabelMaps


@dataclass(frozen=True)
class RenderReport:
    """What :func:`render_command` wrote."""

    out: Path
    images: tuple[str, ...]
    labels: bool
    engine: str = "preview"
    seconds: tuple[float, ...] = ()
    variant: str | None = None


def parse_size(text: str | None) -> tuple[int, int] | None:
    """``"WxH"`` -> (width, height); None stays None.

    Raises
    ------
    InputError
        Not two positive whole numbers joined by ``x``.
    """
    if text is None:
        return None
    width, sep, height = text.lower().partition("x")
    try:
        if not sep:
            raise ValueError
        size = int(width), int(height)
    except ValueError:
        raise InputError(f"expected WIDTHxHEIGHT in pixels, e.g. 1024x1024, got '{text}'", parameter="--size") from None
    if min(size) < 1 or max(size) > 16384:
        raise InputError(f"expected sides of 1 to 16384 pixels, got '{text}'", parameter="--size")
    return size


def read_grown_ear(path: str | PathLike) -> tuple[Path, EarRun]:
    """The folder and the run of a ``spica grow`` output (a folder, or its ``ear_frames.npz``).

    Raises
    ------
    InputError
        No ``ear_frames.npz`` there, or a bad one.
    """
    from spica.outputs.npz import read_ear_frames

    path = Path(path)
    npz = path / "ear_frames.npz" if path.is_dir() else path
    if path.is_dir() and not npz.is_file():
        raise InputError("no ear_frames.npz in this folder (expected the output of spica grow)", path=path,
                         parameter="INPUT")
    return npz.parent, read_ear_frames(npz)


def ear_bounds(run: EarRun, frame: int) -> SceneBounds:
    """What the presets frame for one frame of an ear.

    The target is the box of the spike (florets, glumes, rachis present at ``frame``), the
    ground the lowest present vertex, and ``front`` the horizontal direction the paper's front
    view looks along (:func:`spica.outputs.renders.view_directions`: the spikelets alternate
    left and right).
    """
    from spica.outputs.renders import view_directions

    present = run.present[frame][run.vertex_organ]
    points = run.vertices[frame].astype(np.float64) * 1e-3
    spike = present & np.isin(run.organ_type, SPIKE_TYPES)[run.vertex_organ]
    framed = points[spike] if spike.any() else points[present] if present.any() else points
    direction = np.array(view_directions(run, frame)["front"][0], dtype=np.float64)
    direction[2] = 0.0
    norm = np.linalg.norm(direction)
    front = direction / norm if norm > 1e-9 else np.array([0.0, 1.0, 0.0])
    ground = float(points[present][:, 2].min()) if present.any() else float(points[:, 2].min())
    return SceneBounds(tuple(framed.min(axis=0)), tuple(framed.max(axis=0)), ground=ground, front=tuple(front))


def _floret_anthesis(folder: Path, run: EarRun):
    """The florets' anthesis as the pipeline times it: ``(setting, fertile, anthesis)``, (k,) each
    (grain-setting florets, fertile florets, Cd after heading; 0.5-position dummies elsewhere), or
    None when the folder has no spica ``run.json`` or its L-system draws other organs."""
    try:
        manifest = json.loads((folder / "run.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    return _anthesis_of(manifest, run)


def _anthesis_of(manifest, run: EarRun):
    """:func:`_floret_anthesis` of a run's seed and configuration (``{"seed", "config"}``)."""
    try:
        derived = _derived_florets(json.dumps(manifest["config"], sort_keys=True), int(manifest["seed"]))
    except (ValueError, KeyError, TypeError):
        return None
    if not np.array_equal(derived[0], run.organ_name):
        return None
    return derived[1:]


@lru_cache(maxsize=32)
def _derived_florets(config_text: str, seed: int):
    """(organ names, grain-setting, fertile, anthesis Cd) of the ear the L-system derives from a configuration
    (JSON text) and seed, read-only, kept: every image of a plot asks it of the same few distinct ears."""
    from spica.config import config_from_mapping
    from spica.organs import derive_ear
    from spica.phenology.florets import floret_anthesis

    config = config_from_mapping(json.loads(config_text))
    ear = derive_ear(config, seed)
    fertile = (ear.types == "floret") & ear.fertile
    setting = fertile & ear.grain
    anthesis = floret_anthesis(np.where(fertile, ear.position, 0.5), np.where(fertile, ear.rank, 1),
                               config.development)
    out = (np.asarray(ear.names), setting, fertile, np.asarray(anthesis))
    for array in out:
        array.flags.writeable = False
    return out


def grain_florets(folder: Path, run: EarRun) -> np.ndarray | None:
    """(T, k) bool: the florets that carry a grain at every frame, as the pipeline counts them.

    A floret carries a grain once past its anthesis when the L-system made it fertile and
    grain-setting (the ``n_grains`` of ``traits.csv``). That needs the run's configuration and
    seed: the L-system is derived again from ``run.json`` (no growth). None when the folder has
    no spica ``run.json``, or its L-system cannot be derived again, or it draws other organs.
    """
    return _grains_of(_floret_anthesis(folder, run), run)


def _grains_of(florets, run: EarRun) -> np.ndarray | None:
    if florets is None:
        return None
    setting, _, anthesis = florets
    after = run.thermal_time[:, None] - anthesis[None, :] > 0
    return setting[None, :] & after & run.present


def plot_ear_grains(run) -> list[np.ndarray | None]:
    """Per distinct ear of a :class:`~spica.run.PlotRun`, :func:`grain_florets` of it, (T_d, k_d) bool,
    from the seed and configuration it was grown with (its ``metadata``); None where they cannot be told."""
    return [_grains_of(_anthesis_of(ear.metadata, ear), ear) for ear in run.ears]


#: how long a floret's anthers hang out after its anthesis (Cd): about five days of pollen
#: shed and drying anthers at some 15 C a day (a setting of this project)
ANTHERS_SHOWN = 75.0


def flowering_florets(folder: Path, run: EarRun) -> np.ndarray | None:
    """(T, k) bool: the fertile florets whose anthers hang out at every frame (from their
    anthesis for :data:`ANTHERS_SHOWN` Cd), or None without a spica ``run.json``
    (see :func:`grain_florets`)."""
    return _flowering_of(_floret_anthesis(folder, run), run)


def _flowering_of(florets, run: EarRun) -> np.ndarray | None:
    if florets is None:
        return None
    _, fertile, anthesis = florets
    since = run.thermal_time[:, None] - anthesis[None, :]
    return fertile[None, :] & (since >= 0) & (since < ANTHERS_SHOWN) & run.present


def surface_coordinates(folder: Path, run: EarRun) -> np.ndarray | None:
    """(n, 2) every vertex's ``(along, across)`` on its own floret or glume
    (:func:`spica.organs.surface_coordinates.organ_surface_coordinates`, NaN elsewhere) at the mesh
    quality of the run's ``run.json``, its own ``.s`` key poses left out; None without a spica
    ``run.json`` (the pictures then draw no veins)."""
    from spica.organs.surface_coordinates import organ_surface_coordinates

    try:
        config = json.loads((folder / "run.json").read_text(encoding="utf-8"))["config"]
        quality = str(config["run"]["quality"])
        own = tuple(str(name) for name in config.get("key_poses", {}))
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return None
    try:
        return organ_surface_coordinates(run.organ_type, run.vertex_organ, quality, own_templates=own)
    except InputError:  # an unknown quality: no veins rather than no picture
        return None


def plot_ear_flowering(run) -> list[np.ndarray | None]:
    """Per distinct ear of a :class:`~spica.run.PlotRun`, :func:`flowering_florets` of it, (T_d, k_d) bool,
    from the seed and configuration it was grown with; None where they cannot be told."""
    return [_flowering_of(_anthesis_of(ear.metadata, ear), ear) for ear in run.ears]


def image_lighting(closeup: bool, *, sun_elevation: float | None = None, sun_azimuth: float | None = None,
                   overcast: bool = False) -> Lighting:
    """The light of an image: the close-up's or the field's (or overcast), the sun moved where given.

    Raises
    ------
    InputError
        A sun elevation outside (0, 90] degrees or a non-finite azimuth.
    """
    lighting = OVERCAST_LIGHTING if overcast else DEFAULT_LIGHTING
    if closeup:
        lighting = replace(lighting, background=CLOSEUP_LIGHTING.background) if overcast else CLOSEUP_LIGHTING
    if sun_elevation is not None:
        if not 0.0 < sun_elevation <= 90.0:
            raise InputError(f"expected degrees in (0, 90], got {sun_elevation}", parameter="--sun-elevation")
        lighting = replace(lighting, sun_elevation=float(sun_elevation))
    if sun_azimuth is not None:
        if not np.isfinite(sun_azimuth):
            raise InputError(f"expected degrees, got {sun_azimuth}", parameter="--sun-azimuth")
        lighting = replace(lighting, sun_azimuth=float(sun_azimuth))
    return lighting


def render_frame(run: EarRun, frame: int, camera: Camera, hierarchy: EarHierarchy, *, ground: float | None,
                 name: str, lighting: Lighting | None = None) -> tuple[RenderedImage, np.ndarray]:
    """Rasterize one frame: the image's maps and its sRGB picture ((H, W, 3) uint8).

    ``lighting`` defaults to :func:`image_lighting` (the close-up's when there is no ground).
    """
    scene = ear_scene(run.vertices[frame], run.faces, run.vertex_organ, run.present[frame], ground=ground)
    raster = rasterize(scene.vertices, scene.faces, camera)
    maps = label_maps(raster, scene, hierarchy, camera)
    lighting = lighting or image_lighting(ground is None)
    rgb = to_srgb8(shade(raster, scene, run.organ_colour[frame], camera, lighting))
    return RenderedImage(name=name, frame=frame, camera=camera, scene=scene, raster=raster, maps=maps), rgb


def photoreal_frame(run: EarRun, frame: int, scene: Scene, camera: Camera, lighting: Lighting, quality, *,
                    seed: int = 0, backdrop: tuple[float, float, float] | None = None,
                    anthers: np.ndarray | None = None,
                    surface: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Path-trace one frame of an ear with :func:`spica.images.photoreal.render_photoreal`.

    The organs' materials are :func:`~spica.images.photoreal.ear_materials` of their stage
    colours, seeded by ``seed``, with each organ's place along the spike from the height of its
    centre within the spike's box (:func:`ear_bounds`) and the florets whose anthers hang out
    (``anthers``, (k,) bool, from :func:`flowering_florets`); the florets and glumes draw their veins
    where ``surface`` gives their vertices' place on the organ ((n, 2), :func:`surface_coordinates`).

    Returns
    -------
    rgb : (H, W, 3) uint8
        sRGB, composited over ``backdrop`` (default ``lighting.background``).
    alpha : (H, W) uint8
        The fraction of every pixel the scene covers, times 255.
    """
    from spica.images.photoreal import ear_materials, render_photoreal

    bounds = ear_bounds(run, frame)
    points = run.vertices[frame].astype(np.float64) * 1e-3
    counts = np.bincount(run.vertex_organ, minlength=len(run.organ_type))
    heights = np.bincount(run.vertex_organ, weights=points[:, 2], minlength=len(run.organ_type))
    centre_z = heights / np.maximum(counts, 1)
    low, high = bounds.target_low[2], bounds.target_high[2]
    along = (centre_z - low) / max(high - low, 1e-9)
    materials = ear_materials(run.organ_type, run.organ_colour[frame], along, seed=seed, anthers=anthers,
                              surface=surface)
    image = render_photoreal(scene, materials, camera, lighting, quality)
    return _composited(image, lighting.background if backdrop is None else backdrop)


def _composited(image: np.ndarray, background) -> tuple[np.ndarray, np.ndarray]:
    """sRGB (H, W, 3) uint8 of premultiplied linear RGBA (H, W, 4) over ``background``, and alpha (H, W) uint8."""
    alpha = np.clip(image[..., 3:], 0.0, 1.0)
    rgb = to_srgb8(image[..., :3].astype(np.float64) + (1.0 - alpha) * np.asarray(background, dtype=np.float64))
    return rgb, np.round(255.0 * alpha[..., 0]).astype(np.uint8)


def photoreal_plot_frame(run, frame: int, drawn, camera: Camera, lighting: Lighting, quality, *, seed: int = 0,
                         backdrop: tuple[float, float, float] | None = None,
                         soil: tuple[float, float, float] | None = None,
                         flowering: list[np.ndarray | None] | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Path-trace one frame of a plot: the scene of :func:`render_plot_frame` (``drawn``, a
    :class:`~spica.images.plot_scene.PlotScene`), with the labels' camera.

    Every organ takes :func:`~spica.images.photoreal.ear_materials` of its colour at the frame
    (ears by stage; leaves and stems by their green fraction, so a senescent leaf by its colour),
    seeded by ``seed``; an ear's organs take their place along their own culm's spike (the height
    of their centre within the box of its head), and the florets in flower show their anthers
    (``flowering``: :func:`plot_ear_flowering`). The soil is the photoreal engine's textured soil
    of the dry colour ``soil`` (default the preview's, :data:`~spica.images.shading.SOIL_REFLECTANCE`).

    Returns
    -------
    rgb : (H, W, 3) uint8
        sRGB, composited over ``backdrop`` (default ``lighting.background``, the sky's colour).
    alpha : (H, W) uint8
        The fraction of every pixel the scene (plants and soil) covers, times 255.
    """
    from spica.images.photoreal import ear_materials, render_photoreal
    from spica.images.plot_scene import HEAD_TYPES
    from spica.images.shading import SOIL_REFLECTANCE

    scene, organs = drawn.scene, drawn.organs
    k = len(organs.types)
    on = scene.face_organ >= 0
    organ_of_face = scene.face_organ[on]
    corner_z = scene.vertices[scene.faces[on]][:, :, 2]
    counts = np.bincount(organ_of_face, minlength=k)
    centre_z = np.bincount(organ_of_face, weights=corner_z.mean(axis=1), minlength=k) / np.maximum(counts, 1)
    # the box of every culm's head, in z
    n_culms = int(drawn.culm.max(initial=-1)) + 1
    low, high = np.full(n_culms, np.inf), np.full(n_culms, -np.inf)
    head = np.isin(organs.types, HEAD_TYPES)[organ_of_face]
    np.minimum.at(low, drawn.culm[organ_of_face[head]], corner_z[head].min(axis=1))
    np.maximum.at(high, drawn.culm[organ_of_face[head]], corner_z[head].max(axis=1))
    with np.errstate(invalid="ignore"):
        along = (centre_z - low[drawn.culm]) / np.maximum(high[drawn.culm] - low[drawn.culm], 1e-9)
    along = np.where(np.isfinite(along), along, 0.5)  # a culm without a head in the scene
    anthers = None
    if flowering is not None and all(f is not None for f in flowering):
        anthers = np.zeros(k, dtype=bool)
        for c in np.unique(drawn.culm).tolist():
            d = int(run.culm_ear[c])
            ear_organs = np.flatnonzero(drawn.culm == c)[:run.ears[d].n_organs]  # a culm's ear comes first
            anthers[ear_organs] = flowering[d][int(run.ear_frame[frame, c])]
    materials = replace(ear_materials(organs.types, drawn.colour, along, seed=seed, anthers=anthers),
                        soil=tuple(soil or SOIL_REFLECTANCE))
    image = render_photoreal(scene, materials, camera, lighting, quality)
    return _composited(image, lighting.background if backdrop is None else backdrop)


def _labels_json(run: EarRun, hierarchy: EarHierarchy, frame: int) -> dict:
    present = run.present[frame]
    names = run.organ_name

    def table(ids: np.ndarray) -> dict[str, list[str]]:
        out: dict[str, list[str]] = {}
        for organ in np.flatnonzero(present & (ids > 0)):
            out.setdefault(str(int(ids[organ])), []).append(str(names[organ]))
        return out

    return {"frame": frame, "thermal_time": float(run.thermal_time[frame]), "zadoks": float(run.zadoks[frame]),
            "semantic": list(SEMANTIC_CLASSES),
            "organ": {str(i + 1): str(names[i]) for i in np.flatnonzero(present)},
            "ear": table(hierarchy.ear), "spikelet": table(hierarchy.spikelet),
            "floret": table(hierarchy.floret), "awn": table(hierarchy.awn),
            "nothing": 0, "files": {"ids": "16-bit grey PNG, 0 = none", "semantic": "8-bit grey PNG",
                                    "geometry.npz": "depth (H, W) float32 m, NaN = nothing hit; normals (H, W, 3) "
                                                    "float32, camera frame, facing the camera"}}


def write_labels(image: RenderedImage, folder: Path, run: EarRun, hierarchy: EarHierarchy) -> None:
    """Write the label files (:data:`LABEL_FILES`) of one image into ``folder``."""
    maps = image.maps
    for level in ("organ", "ear", "spikelet", "floret", "awn"):
        ids = getattr(maps, level)
        if ids.max(initial=0) > np.iinfo(np.uint16).max:
            raise InputError(f"more than 65535 {level} ids in one image", parameter=level)
        write_png(ids.astype(np.uint16), folder / f"{level}.png")
    write_png(maps.semantic, folder / "semantic.png")
    write_npz({"depth": maps.depth, "normals": maps.normals}, folder / "geometry.npz")
    text = json.dumps(_labels_json(run, hierarchy, image.frame), indent=1) + "\n"
    write_atomic(folder / "labels.json", text.encode("utf-8"))


def _frames(run: EarRun, frame: int | None, stages: bool) -> list[int]:
    from spica.outputs.stages import stage_frames

    return _frames_of(run.n_frames, stage_frames(run), frame, stages)


def _frames_of(n_frames: int, stage_frames: dict[str, int], frame: int | None, stages: bool) -> list[int]:
    if stages:
        if frame is not None:
            raise InputError("give --frame or --stages, not both", parameter="--stages")
        return sorted(set(stage_frames.values())) or [n_frames - 1]
    if frame is None:
        return [n_frames - 1]
    if not -n_frames <= frame < n_frames:
        raise InputError(f"expected a frame in [{-n_frames}, {n_frames - 1}] (the run has "
                         f"{n_frames} frames), got {frame}", parameter="--frame")
    return [frame % n_frames]


#: the label files of every image of a plot: :data:`LABEL_FILES` and the leaf and stem id maps
PLOT_LABEL_FILES = LABEL_FILES[:5] + ("leaf.png", "stem.png") + LABEL_FILES[5:]
#: the id maps of a plot's images, each with the hierarchy level it numbers
_PLOT_LEVELS = ("organ", "ear", "spikelet", "floret", "awn", "leaf", "stem")


def compact_ids(ids: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Ids of a map renumbered 1..n in the order of the ids shown, 0 kept.

    Parameters
    ----------
    ids : (H, W) int, non-negative

    Returns
    -------
    compact : (H, W) int64
    shown : (n,) int64
        The original id of every new id (``shown[i - 1]`` is new id ``i``'s).
    """
    top = int(ids.max(initial=0))
    seen = np.zeros(top + 1, dtype=bool)
    seen[ids.ravel()] = True
    seen[0] = False
    rank = np.cumsum(seen)
    return np.where(ids > 0, rank[ids], 0), np.flatnonzero(seen)


def _members(per_organ: np.ndarray, chosen: np.ndarray) -> dict[int, np.ndarray]:
    organs = np.flatnonzero(chosen & (per_organ > 0))
    values = per_organ[organs]
    order = np.argsort(values, kind="stable")
    unique, first = np.unique(values[order], return_index=True)
    return {int(i): organs[order[a:b]] for i, a, b in zip(unique, first, np.append(first[1:], len(order)))}


def write_plot_labels(image: RenderedImage, folder: Path, organs, record: dict) -> None:
    """Write the label files of one image of a plot (:data:`PLOT_LABEL_FILES`) into ``folder``.

    The id maps are renumbered per image (:func:`compact_ids`: a plot has more florets than 16 bits
    hold, an image shows far fewer) and ``labels.json`` names what every id of every map is made of.
    """
    maps, hierarchy = image.maps, organs.hierarchy
    document = {**record, "semantic": list(SEMANTIC_CLASSES)}
    not_awn = hierarchy.awn == 0
    for level in _PLOT_LEVELS:
        compact, shown = compact_ids(getattr(maps, level))
        if len(shown) > np.iinfo(np.uint16).max:
            raise InputError(f"more than 65535 {level} ids in one image", parameter=level)
        write_png(compact.astype(np.uint16), folder / f"{level}.png")
        if level == "organ":
            document[level] = {str(i + 1): str(organs.names[s - 1]) for i, s in enumerate(shown.tolist())}
            continue
        chosen = organs.present & (not_awn if level in ("ear", "spikelet", "floret") else True)
        members = _members(getattr(hierarchy, level), chosen)
        document[level] = {str(i + 1): [str(n) for n in organs.names[members[s]]] for i, s in enumerate(shown.tolist())}
    write_png(maps.semantic, folder / "semantic.png")
    write_npz({"depth": maps.depth, "normals": maps.normals}, folder / "geometry.npz")
    document.update({"nothing": 0, "files": {
        "ids": "16-bit grey PNG, 0 = none, numbered per image (what each id is made of: this file)",
        "semantic": "8-bit grey PNG", "geometry.npz": "depth (H, W) float32 m, NaN = nothing hit; normals (H, W, 3) "
                                                     "float32, camera frame, facing the camera"}})
    write_atomic(folder / "labels.json", (json.dumps(document, indent=1) + "\n").encode("utf-8"))


def render_plot_frame(run, frame: int, camera: Camera, *, name: str, lighting: Lighting, grains=None,
                      closeup: bool = False, sowing_direction: float = 0.0,
                      soil: tuple[float, float, float] | None = None,
                      whole: bool = False) -> tuple[RenderedImage, np.ndarray, object]:
    """Rasterize one frame of a plot (:func:`spica.images.plot_scene.plot_scene`): the image's maps, its
    sRGB picture ((H, W, 3) uint8) and the :class:`~spica.images.plot_scene.PlotScene`.

    ``closeup`` draws the head of the culm nearest the plot's centre alone, without soil. The scene
    holds the triangles of the culms the camera may see only, unless ``whole`` (a path tracer's
    scene: the culms out of view cast shadows into it); the maps are the same either way.
    """
    from spica.images.plot_scene import HEAD_TYPES, central_culm, plot_scene
    from spica.images.shading import SOIL_REFLECTANCE

    if closeup:
        culm = central_culm(run, frame)
        drawn = plot_scene(run, frame, grains=grains, culms=[culm] if culm >= 0 else [], ground=False)
        keep = np.isin(drawn.organs.types, HEAD_TYPES + ("awn",))[drawn.scene.face_organ]
        drawn = replace(drawn, scene=Scene(drawn.scene.vertices, drawn.scene.faces[keep],
                                           drawn.scene.face_organ[keep]))
    else:
        drawn = plot_scene(run, frame, grains=grains, camera=None if whole else camera)
    scene = drawn.scene
    raster = rasterize(scene.vertices, scene.faces, camera)
    maps = label_maps(raster, scene, drawn.organs.hierarchy, camera)
    rgb = to_srgb8(shade(raster, scene, drawn.colour, camera, lighting, soil=soil or SOIL_REFLECTANCE))
    image = RenderedImage(name=name, frame=frame, camera=camera, scene=scene, raster=raster, maps=maps)
    return image, rgb, drawn


def plot_camera(run, frame: int, camera: str, *, size, rng, sowing_direction: float = 0.0,
                height: float | None = None, tilt: float | None = None) -> Camera:
    """The preset camera ``camera`` framing plot frame ``frame`` (:func:`spica.images.plot_scene.plot_bounds`;
    the close-up frames the central culm's head). ``height`` (m above the ground) moves a nadir preset up
    or down at the same ground sampling distance per metre of height (the lens kept); ``tilt`` (degrees
    from the vertical) turns the ``oblique`` preset."""
    from spica.images.camera import OBLIQUE_DISTANCE, look_at
    from spica.images.plot_scene import central_culm, culm_head_bounds, plot_bounds

    if camera == "closeup":
        bounds = culm_head_bounds(run, central_culm(run, frame), frame, sowing_direction=sowing_direction)
    else:
        bounds = plot_bounds(run, frame, sowing_direction=sowing_direction)
    chosen = preset_camera(camera, bounds, size=size, rng=rng)
    if height is not None and camera in ("gwhd", "uav"):
        position = chosen.position.copy()
        position[2] = bounds.ground + height
        pose = chosen.world_to_camera.copy()
        pose[:3, 3] = -pose[:3, :3] @ position
        chosen = Camera(chosen.K, pose, chosen.width, chosen.height, chosen.name)
    if tilt is not None and camera == "oblique":
        angle = np.radians(tilt)
        front = np.asarray(bounds.front, dtype=np.float64)
        centre = bounds.centre
        position = centre - OBLIQUE_DISTANCE * (np.sin(angle) * front - np.cos(angle) * np.array([0.0, 0.0, 1.0]))
        up = (0.0, 0.0, 1.0) if tilt > 0.5 else tuple(front)
        chosen = Camera(chosen.K, look_at(position, centre, up=up), chosen.width, chosen.height, chosen.name)
    return chosen


def render_plot_folder(folder: Path, out: Path, *, camera: str, user_camera: Camera | None, frame: int | None,
                       stages: bool, size, labels: bool, seed: int | None, border_rule: float, lighting_of,
                       progress=None, soil=None, height=None, tilt=None, engine: str = "preview", quality=None,
                       material_seed: int = 0) -> RenderReport:
    """:func:`render_command` for a ``spica plot`` folder (see there); ``lighting_of(closeup)`` gives the light,
    ``soil`` the soil colour (linear RGB), ``height`` and ``tilt`` move the preset (:func:`plot_camera`).

    ``engine="photoreal"`` path-traces every image (:func:`photoreal_plot_frame`) at ``quality``
    (a :class:`~spica.images.photoreal.Quality`, its variant chosen already; default ``Quality()``),
    its organs' colours varied by ``material_seed``, and writes ``alpha.png`` beside ``rgb.png``; the
    close-up is lit and backed as an ear's (:data:`PHOTO_CLOSEUP_FILL`, :data:`PHOTO_BACKDROP`)."""
    from spica.images.annotations import image_record, scene_instances, write_annotations
    from spica.images.camera import PLOT_WORLD
    from spica.outputs.plot_frames import read_plot_folder
    from spica.run import stage_frames_of

    run, document = read_plot_folder(folder)
    frames = _frames_of(run.n_frames, stage_frames_of(run.zadoks), frame, stages)
    if out.exists() and not out.is_dir():
        raise InputError("exists and is not a folder", path=out, parameter="--out")
    sowing = float(document["config"].get("plot", {}).get("sowing_direction", 0.0))
    grains = plot_ear_grains(run) if labels else None
    flowering = plot_ear_flowering(run) if engine == "photoreal" else None
    if engine == "photoreal" and quality is None:
        from spica.images.photoreal import Quality

        quality = Quality()
    rng = np.random.default_rng(seed) if seed is not None else None
    out.mkdir(parents=True, exist_ok=True)
    images, entries, seconds, instances, records = [], [], [], [], []
    for number, shown in enumerate(frames):
        closeup = user_camera is None and camera == "closeup"
        camera_of_image = user_camera or plot_camera(run, shown, camera, size=size, rng=rng, sowing_direction=sowing,
                                                      height=height, tilt=tilt)
        name = f"frame_{shown:03d}"
        lighting = lighting_of(closeup)
        started = time.perf_counter()
        image, rgb, drawn = render_plot_frame(run, shown, camera_of_image, name=name, lighting=lighting,
                                              grains=grains, closeup=closeup, sowing_direction=sowing, soil=soil,
                                              whole=engine == "photoreal")
        image_folder = out / name
        image_folder.mkdir(exist_ok=True)
        if engine == "photoreal":
            if closeup and not lighting.overcast:
                lighting = replace(lighting, sky=PHOTO_CLOSEUP_FILL * lighting.sky)
            try:
                rgb, alpha = photoreal_plot_frame(run, shown, drawn, camera_of_image, lighting, quality,
                                                  seed=material_seed, backdrop=PHOTO_BACKDROP if closeup else None,
                                                  soil=soil, flowering=flowering)
            except MissingDependencyError as error:
                raise InputError(str(error), parameter="--engine") from None
            write_png(alpha, image_folder / "alpha.png")
        seconds.append(time.perf_counter() - started)
        write_png(rgb, image_folder / "rgb.png")
        record = image_record(shown, run.thermal_time[shown], run.zadoks[shown])
        if labels:
            write_plot_labels(image, image_folder, drawn.organs, record)
            instances.append(scene_instances(image, drawn.organs))
            records.append(record)
        images.append(replace(image, raster=None, scene=None, maps=None))
        entries.append((camera_of_image, {"image": f"{name}/rgb.png", "frame": shown,
                                          "thermal_time": float(run.thermal_time[shown]), "seed": seed}))
        if progress is not None:
            progress((number + 1) / len(frames))
    write_cameras_json(entries, out / "cameras.json", world=PLOT_WORLD)
    if labels:
        write_annotations(images, instances, records, out, border_rule=border_rule)
    return RenderReport(out=out, images=tuple(image.name for image in images), labels=labels, engine=engine,
                        seconds=tuple(seconds), variant=quality.variant if engine == "photoreal" else None)


def render_command(input: str | PathLike, out: str | PathLike, *, camera: str = "gwhd", frame: int | None = None,
                   stages: bool = False, size: tuple[int, int] | None = None, labels: bool = False,
                   seed: int | None = None, border_rule: float = 0.3, engine: str = "preview",
                   samples: int | None = None, draft: bool = False, sun_elevation: float | None = None,
                   sun_azimuth: float | None = None, overcast: bool = False, variant: str = "auto",
                   progress: Callable[[float], None] | None = None) -> RenderReport:
    """Render the frames of a grown ear or a plot; every input is checked before the first image.

    Parameters
    ----------
    input : str or PathLike
        A ``spica grow`` folder, or its ``ear_frames.npz``, or a ``spica plot`` folder
        (:func:`render_plot_folder`).
    out : str or PathLike
        Output folder (created; files of the same names are replaced).
    camera : str
        A preset of :data:`~spica.images.camera.PRESETS` or a ``.json`` / ``.toml`` camera file.
    frame : int, optional
        The frame shown (negative counts from the end); default the last.
    stages : bool
        Show the first frame of every stage the run reaches instead.
    size : (int, int), optional
        (width, height); default the preset's (1024 x 1024) or the camera file's.
    labels : bool
        Write the label maps and the annotation files too.
    seed : int, optional
        Randomises the preset cameras (one generator, drawn image by image); default: the
        nominal preset.
    border_rule : float, default: 0.3
        The GWHD rule for heads cut by the border: a head is kept when at least this fraction
        of it is inside the image (:mod:`spica.images.annotations`).
    engine : str, default: "preview"
        ``preview`` (the rasterizer's own shading) or ``photoreal`` (Mitsuba 3's path tracer,
        :mod:`spica.images.photoreal`; writes ``alpha.png`` beside ``rgb.png``), for an ear or a
        plot. The labels are the rasterizer's either way, of the same camera and triangles.
    samples : int, optional
        Samples per pixel of the photoreal engine (default 64, 8 with ``draft``).
    draft : bool
        Few samples, and :data:`DRAFT_SIZE` unless ``size`` is given.
    sun_elevation, sun_azimuth : float, optional
        Degrees (azimuth counter-clockwise from world +x); default the preset light's.
    overcast : bool
        An overcast sky and no sun (:data:`~spica.images.shading.OVERCAST_LIGHTING`).
    variant : str, default: "auto"
        Mitsuba variant (:func:`spica.images.photoreal.choose_variant`).
    progress : callable, optional
        Called with the fraction of images done.
    """
    from spica.images.annotations import image_instances, image_record, write_annotations

    if not 0.0 <= border_rule <= 1.0:
        raise InputError(f"expected a fraction in [0, 1], got {border_rule}", parameter="--border-rule")
    if engine not in ENGINES:
        raise InputError(f"expected one of {', '.join(ENGINES)}, got {engine!r}", parameter="--engine")
    if samples is not None and (isinstance(samples, bool) or not isinstance(samples, int) or samples < 1):
        raise InputError(f"expected a positive whole number of samples per pixel, got {samples!r}",
                         parameter="--samples")
    image_lighting(False, sun_elevation=sun_elevation, sun_azimuth=sun_azimuth)  # refuses a bad sun now
    if draft and size is None and not camera.lower().endswith((".json", ".toml")):
        size = DRAFT_SIZE
    user_camera = None
    if camera not in PRESETS:
        if not camera.lower().endswith((".json", ".toml")):
            preset_camera(camera, SceneBounds((0, 0, 0), (1, 1, 1), 0.0))  # raises, naming the presets
        user_camera = load_camera(camera, size=size)
    quality = chosen_variant = None
    if engine == "photoreal":
        from spica.images.photoreal import DRAFT, Quality, choose_variant, load_mitsuba

        try:
            load_mitsuba("scalar_rgb")
        except MissingDependencyError as error:
            raise InputError(str(error), parameter="--engine") from None
        chosen_variant = choose_variant(variant)
        if user_camera is not None:
            from spica.images.photoreal import sensor_dict

            sensor_dict(user_camera, samples=1, seed=0)  # refuses a camera Mitsuba cannot represent
        base = DRAFT if draft else Quality()
        quality = replace(base, samples=samples or base.samples, seed=seed or 0, variant=chosen_variant)
    from spica.outputs.plot_frames import is_plot_folder

    if is_plot_folder(input):
        return render_plot_folder(Path(input), Path(out), camera=camera, user_camera=user_camera, frame=frame,
                                  stages=stages, size=size, labels=labels, seed=seed, border_rule=border_rule,
                                  lighting_of=lambda closeup: image_lighting(closeup, sun_elevation=sun_elevation,
                                                                             sun_azimuth=sun_azimuth,
                                                                             overcast=overcast),
                                  progress=progress, engine=engine, quality=quality, material_seed=seed or 0)
    folder, run = read_grown_ear(input)
    frames = _frames(run, frame, stages)
    out = Path(out)
    if out.exists() and not out.is_dir():
        raise InputError("exists and is not a folder", path=out, parameter="--out")
    grains = grain_florets(folder, run) if labels else None
    flowering = flowering_florets(folder, run) if engine == "photoreal" else None
    surface = surface_coordinates(folder, run) if engine == "photoreal" else None
    hierarchy = ear_hierarchy(run.organ_type, run.organ_parent)
    rng = np.random.default_rng(seed) if seed is not None else None
    out.mkdir(parents=True, exist_ok=True)
    images, entries, seconds = [], [], []
    for number, shown in enumerate(frames):
        bounds = ear_bounds(run, shown)
        camera_of_image = user_camera or preset_camera(camera, bounds, size=size, rng=rng)
        closeup = user_camera is None and camera == "closeup"
        ground = None if closeup else bounds.ground
        lighting = image_lighting(closeup, sun_elevation=sun_elevation, sun_azimuth=sun_azimuth, overcast=overcast)
        name = f"frame_{shown:03d}"
        started = time.perf_counter()
        image, rgb = render_frame(run, shown, camera_of_image, hierarchy, ground=ground, name=name, lighting=lighting)
        image_folder = out / name
        image_folder.mkdir(exist_ok=True)
        if engine == "photoreal":
            if closeup and not overcast:
                lighting = replace(lighting, sky=PHOTO_CLOSEUP_FILL * lighting.sky)
            try:
                rgb, alpha = photoreal_frame(run, shown, image.scene, camera_of_image, lighting, quality,
                                             seed=seed or 0, backdrop=PHOTO_BACKDROP if closeup else None,
                                             anthers=None if flowering is None else flowering[shown],
                                             surface=surface)
            except MissingDependencyError as error:
                raise InputError(str(error), parameter="--engine") from None
            write_png(alpha, image_folder / "alpha.png")
        seconds.append(time.perf_counter() - started)
        write_png(rgb, image_folder / "rgb.png")
        if labels:
            write_labels(image, image_folder, run, hierarchy)
        images.append(image)
        entries.append((camera_of_image, {"image": f"{name}/rgb.png", "frame": shown,
                                          "thermal_time": float(run.thermal_time[shown]),
                                          "seed": seed}))
        if progress is not None:
            progress((number + 1) / len(frames))
    write_cameras_json(entries, out / "cameras.json")
    if labels:
        instances = [image_instances(image, run, hierarchy, grains) for image in images]
        records = [image_record(image.frame, run.thermal_time[image.frame], run.zadoks[image.frame])
                   for image in images]
        write_annotations(images, instances, records, out, border_rule=border_rule)
    return RenderReport(out=out, images=tuple(image.name for image in images), labels=labels, engine=engine,
                        seconds=tuple(seconds), variant=chosen_variant)
