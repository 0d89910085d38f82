"""The scene of a plot at one frame: every culm's organs in the plot's frame, metres, and a soil plane.

:func:`plot_scene` gathers every culm of a :class:`spica.run.PlotRun` kept in the plot
(:meth:`~spica.run.PlotRun.culm_geometry`: its ear, flag leaf, stem and blades at the frame) into one
:class:`~spica.images.labels.Scene`, and the :class:`~spica.images.annotations.SceneOrgans` its faces
point into: every organ named ``<plant>.<culm>.<organ>`` (as ``plot.json`` and ``stages/*.obj`` name
them) with the ids of :class:`~spica.images.labels.EarHierarchy` numbered across the plot: a head per
culm (id = culm index + 1), its spikelets, florets and awns counted on from the culms before it, every
leaf (the flag leaf and each blade) its own id, and a stem per culm (its peduncle, internodes and
sheaths). :func:`plot_bounds` is what the camera presets frame.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from spica.images.annotations import SceneOrgans
from spica.images.camera import Camera, SceneBounds
from spica.images.labels import SEMANTIC_OF_TYPE, SOIL, EarHierarchy, Scene, ear_hierarchy
from spica.run import PlotRun

__all__ = ["PlotScene", "plot_scene", "plot_bounds", "central_culm", "culm_head_bounds", "HEAD_TYPES", "SOIL_HALF_SIZE"]

#: organ types of a head (the wheat head of GWHD: the spike without its awns)
HEAD_TYPES = ("floret", "glume", "rachis")
#: half the side of the soil square under a plot (m), centred on the plot
SOIL_HALF_SIZE = 5.0


@dataclass(frozen=True, eq=False)
class PlotScene:
    """One frame of a plot ready to rasterize.

    Attributes
    ----------
    scene : Scene
        Every kept culm's present organs (metres, the plot's frame) and the soil.
    organs : SceneOrgans
        The organs of ``scene.face_organ``: culm after culm, each its ear's organs then its culm's.
    colour : (k, 3) float32
        Linear RGB of every organ at the frame.
    culm : (k,) int64
        Culm index of every organ.
    """

    scene: Scene
    organs: SceneOrgans
    colour: np.ndarray
    culm: np.ndarray


def plot_scene(run: PlotRun, frame: int, *, grains: Sequence[np.ndarray | None] | None = None,
               culms: Sequence[int] | None = None, ground: bool = True,
               ground_half_size: float = SOIL_HALF_SIZE, camera: Camera | None = None) -> PlotScene:
    """The scene of plot frame ``frame``.

    Parameters
    ----------
    run : PlotRun
    frame : int
    grains : sequence of (T_d, k_d) bool or None, optional
        Per distinct ear, its florets with a grain at every frame of its own; None (or a None entry)
        when they cannot be told.
    culms : sequence of int, optional
        The culms drawn (default every culm kept in the plot).
    ground : bool, default: True
        A horizontal square of soil at z = 0 under the plot.
    ground_half_size : float
        Half its side (m).
    camera : Camera, optional
        Leave out the triangles of the culms this camera cannot see (:meth:`Camera.may_see` of their
        box): what a rasterizer of it draws is the same, and faster. Their organs stay, with the
        same ids, so every map and annotation is the same as with every culm's triangles. A path
        tracer wants them all (their shadows and the light they scatter reach the image).
    """
    chosen = np.flatnonzero(run.culm_kept) if culms is None else np.asarray(culms, dtype=np.int64)
    hierarchies = [ear_hierarchy(ear.organ_type, ear.organ_parent) for ear in run.ears]
    vertices, faces, face_organ = [], [], []
    names, types, present, colour, culm_of = [], [], [], [], []
    ear_id, spikelet, floret, awn, leaf, stem, semantic, grain = [], [], [], [], [], [], [], []
    known_grains = grains is not None and all(g is not None for g in grains)
    n_vertices = n_organs = n_spikelets = n_florets = n_awns = n_leaves = 0
    for c in chosen.tolist():
        d, shape = int(run.culm_ear[c]), int(run.culm_shape[c])
        ear, mesh, hierarchy = run.ears[d], run.culm_meshes[shape], hierarchies[d]
        points, culm_faces, organ = run.culm_geometry(c, frame, with_organs=True)
        points = points * 1e-3
        if camera is None or (len(points) and camera.may_see(points.min(axis=0), points.max(axis=0))):
            vertices.append(points)
            faces.append(culm_faces + n_vertices)
            face_organ.append(organ + n_organs)
            n_vertices += len(points)
        k_ear, k_culm = ear.n_organs, mesh.n_organs
        prefix = f"{run.culm_ids[c]}."
        names.append(np.char.add(prefix, np.concatenate([ear.organ_name, mesh.organ_name])))
        types.append(np.concatenate([ear.organ_type, mesh.organ_type]))
        present.append(np.concatenate([run.ear_kept(c, frame), run.culm_organs_kept(c, frame)]))
        ear_frame = int(run.ear_frame[frame, c])
        organ_green = run.green[frame, c][mesh.organ_rank]
        colour.append(np.concatenate([ear.organ_colour[ear_frame], mesh.colours_at(organ_green)]))
        culm_of.append(np.full(k_ear + k_culm, c, dtype=np.int64))
        none = np.zeros(k_culm, np.int64)

        def numbered(ids: np.ndarray, offset: int) -> np.ndarray:
            return np.concatenate([np.where(ids > 0, ids.astype(np.int64) + offset, 0), none])

        ear_id.append(np.concatenate([hierarchy.ear.astype(np.int64) * (c + 1), none]))
        spikelet.append(numbered(hierarchy.spikelet, n_spikelets))
        floret.append(numbered(hierarchy.floret, n_florets))
        awn.append(numbered(hierarchy.awn, n_awns))
        n_spikelets += int(hierarchy.spikelet.max(initial=0))
        n_florets += int(hierarchy.floret.max(initial=0))
        n_awns += int(hierarchy.awn.max(initial=0))
        all_types = types[-1]
        is_leaf = np.isin(all_types, ("leaf", "blade"))
        leaf.append(np.where(is_leaf, np.cumsum(is_leaf) + n_leaves, 0))
        n_leaves += int(is_leaf.sum())
        stem.append(np.where(np.isin(all_types, ("peduncle", "internode", "sheath")), c + 1, 0))
        semantic.append(np.array([SEMANTIC_OF_TYPE[t] for t in all_types], dtype=np.uint8))
        if known_grains:
            grain.append(np.concatenate([grains[d][ear_frame], np.zeros(k_culm, bool)]))
        n_organs += k_ear + k_culm
    vertices = np.concatenate(vertices) if vertices else np.zeros((0, 3))
    faces = np.concatenate(faces) if faces else np.zeros((0, 3), np.int64)
    face_organ = np.concatenate(face_organ) if face_organ else np.zeros(0, np.int64)
    if ground:
        h = ground_half_size
        square = np.array([[-h, -h, 0.0], [h, -h, 0.0], [h, h, 0.0], [-h, h, 0.0]])
        n = len(vertices)
        faces = np.vstack([faces, [[n, n + 1, n + 2], [n, n + 2, n + 3]]])
        face_organ = np.append(face_organ, [SOIL, SOIL])
        vertices = np.vstack([vertices, square])

    def joined(parts, dtype):
        return np.concatenate(parts).astype(dtype) if parts else np.zeros(0, dtype)

    hierarchy = EarHierarchy(ear=joined(ear_id, np.int64), spikelet=joined(spikelet, np.int64),
                             floret=joined(floret, np.int64), awn=joined(awn, np.int64),
                             semantic=joined(semantic, np.uint8), leaf=joined(leaf, np.int64),
                             stem=joined(stem, np.int64))
    organs = SceneOrgans(names=joined(names, str), types=joined(types, str), present=joined(present, bool),
                         hierarchy=hierarchy, grain=joined(grain, bool) if known_grains else None)
    return PlotScene(scene=Scene(vertices=vertices, faces=faces.astype(np.int64), face_organ=face_organ),
                     organs=organs, colour=np.concatenate(colour).astype(np.float32) if colour
                     else np.zeros((0, 3), np.float32), culm=joined(culm_of, np.int64))


def _head_points(run: PlotRun, culm: int, frame: int) -> np.ndarray:
    """(n, 3) float64 metres: the vertices of a culm's head (present florets, glumes, rachis)."""
    ear = run.ears[run.culm_ear[culm]]
    head = (run.ear_kept(culm, frame) & np.isin(ear.organ_type, HEAD_TYPES))[ear.vertex_organ]
    return run.ear_points(culm, frame)[head] * 1e-3


def plot_bounds(run: PlotRun, frame: int, *, sowing_direction: float = 0.0) -> SceneBounds:
    """What the presets frame in a plot: the box of its heads, centred over the plot's centre.

    The box spans the heads' heights and, about the plot's origin (its centre on the ground), their
    farthest reach in x and in y, so a nadir preset looks straight down on the middle of the plot;
    the ground is z = 0, and ``front`` looks across the rows (``sowing_direction`` + 90 degrees, the
    rows running along the sowing direction).
    """
    points = [_head_points(run, c, frame) for c in np.flatnonzero(run.culm_kept)]
    points = np.concatenate(points) if points else np.zeros((0, 3))
    if not len(points):
        points = np.zeros((1, 3))
    reach = np.abs(points[:, :2]).max(axis=0)
    across = np.radians(sowing_direction + 90.0)
    return SceneBounds((-reach[0], -reach[1], float(points[:, 2].min())),
                       (reach[0], reach[1], float(points[:, 2].max())), ground=0.0,
                       front=(float(np.cos(across)), float(np.sin(across)), 0.0))


def central_culm(run: PlotRun, frame: int) -> int:
    """The kept culm whose head's centre lies nearest the plot's vertical axis (a close-up's subject)."""
    best, distance = -1, np.inf
    for c in np.flatnonzero(run.culm_kept).tolist():
        points = _head_points(run, c, frame)
        if not len(points):
            continue
        centre = 0.5 * (points.min(axis=0) + points.max(axis=0))
        if np.hypot(centre[0], centre[1]) < distance:
            best, distance = c, float(np.hypot(centre[0], centre[1]))
    return best


def culm_head_bounds(run: PlotRun, culm: int, frame: int, *, sowing_direction: float = 0.0) -> SceneBounds:
    """The box of one culm's head (a close-up of it), looking across the rows."""
    points = _head_points(run, culm, frame)
    across = np.radians(sowing_direction + 90.0)
    return SceneBounds(tuple(points.min(axis=0)), tuple(points.max(axis=0)), ground=float(points[:, 2].min()),
                       front=(float(np.cos(across)), float(np.sin(across)), 0.0))
