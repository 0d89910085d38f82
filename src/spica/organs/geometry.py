"""Stages 3 and 4, templates and growth: every organ's mesh at every frame, before collisions.

Placement of a surface organ: the template has width W, depth D and length L (its largest
extent along local x, y, z over its key poses, in mm). The turtle's ``~name(sx, sy, sz)`` asks for an
organ sx wide, sy deep and sz long at maturity, so the pose is scaled by (sx/W, sy/D, sz/L); a
uniform ``~name(s)`` (sx = sy = sz) asks for length s with the template's own proportions.
The local frame maps x, y, z to the turtle's left, up and heading (:func:`place_points`).

Cylinder organs (awn, rachis, peduncle) keep the axis and radii the turtle drew; their key poses
give length and radius ratios against the mature pose. The rachis and peduncle carry the ear, so
they keep their mature length; an awn grows from its base, which follows its floret's tip.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from spica.errors import InputError
from spica.growth.keyposes import KeyPoses, builtin_key_poses, key_poses_from_surface_files
from spica.meshing.presets import cylinder_resolution, mesh_surface_template
from spica.meshing.repolygonization import ParameterMesh
from spica.organs.architecture import CYLINDER_ORGANS, SURFACE_ORGANS, EarArchitecture
from spica.organs.template_cache import load_template, store_template
from spica.surfaces.gencyl import circle_contour, cylinder_faces, hermite_axis, rotation_minimizing_frames, sweep
from spica.surfaces.templates import surface_template

__all__ = ["SurfaceTemplate", "OrganTemplates", "OrganGeometry", "organ_templates", "organ_geometry"]

#: cylinders that carry the ear keep their mature length (see the module notes)
_FIXED_LENGTH = ("rachis", "peduncle")


@dataclass(frozen=True, eq=False)
class SurfaceTemplate:
    """A surface organ's template: its fixed mesh, key poses and mature size."""

    mesh: ParameterMesh
    key_poses: KeyPoses
    mature_extent: NDArray[np.float64]  # (3,) width, depth, length: largest extent over the poses, mm
    tip: int  # vertex at the organ's tip (largest local z at maturity)


@dataclass(frozen=True, eq=False)
class OrganTemplates:
    """The templates of one run, built once: topology and (u, v) never change during growth.

    Attributes
    ----------
    surfaces : dict of str -> SurfaceTemplate
    cylinder_poses : dict of str -> KeyPoses
    cylinder_resolution : dict of str -> (rings, sides)
    """

    surfaces: dict
    cylinder_poses: dict
    cylinder_resolution: dict


@dataclass(frozen=True, eq=False)
class OrganGeometry:
    """Every organ's growth targets, before collision resolution.

    Attributes
    ----------
    targets : (T, n, 3) float64
        Vertex positions in mm at every frame.
    faces : (m, 3) int64
        Triangles over all organs, shared by all frames.
    vertex_organ : (n,) int64
        Organ of every vertex.
    """

    targets: NDArray[np.float64]
    faces: NDArray[np.int64]
    vertex_organ: NDArray[np.int64]


def _template_of(mesh: ParameterMesh, key_poses: KeyPoses) -> SurfaceTemplate:
    # full size along each axis over the poses: a pose that bends or droops is not shorter
    extent = np.max([np.ptp(mesh.evaluate(net), axis=0) for net in key_poses.nets], axis=0)
    extent.flags.writeable = False
    mature = mesh.evaluate(key_poses.nets[-1])
    return SurfaceTemplate(mesh, key_poses, extent, int(np.argmax(mature[:, 2])))


@functools.lru_cache(maxsize=None)
def _builtin_surface_template(organ_type: str, quality: str) -> SurfaceTemplate:
    """A built-in template, built once per process (calibration and batch grow many ears of the
    same templates, and a template is immutable: read-only arrays, frozen types) and kept on disk
    between processes (:mod:`spica.organs.template_cache`)."""
    key_poses = builtin_key_poses(organ_type)
    stored = load_template(organ_type, quality)
    if stored is not None:
        mesh, extent, tip = stored
        return SurfaceTemplate(mesh, key_poses, extent, tip)
    template = _template_of(mesh_surface_template(surface_template(organ_type).local_patches(), organ_type, quality),
                            key_poses)
    store_template(organ_type, quality, template.mesh, template.mature_extent, template.tip)
    return template


def _surface_template(organ_type: str, quality: str, user=None) -> SurfaceTemplate:
    if user is None:
        return _builtin_surface_template(organ_type, quality)
    # the user's own surfaces: re-polygonize their mature pose with a density measured on it (read
    # afresh each run: the files may have changed)
    key_poses = key_poses_from_surface_files(organ_type, user.files, user.times, unit=user.unit)
    return _template_of(mesh_surface_template(key_poses.nets[-1], None, quality), key_poses)


def organ_templates(types: NDArray[np.str_], quality: str, user_key_poses=None) -> OrganTemplates:
    """Build the templates of the organ types present, at the mesh ``quality``.

    ``user_key_poses`` maps an organ type to the user's own ``.s`` key poses (config
    ``[key_poses.<organ>]``); the others use the built-in poses.
    """
    user_key_poses = user_key_poses or {}
    present = set(np.asarray(types).tolist())
    return OrganTemplates(
        surfaces={name: _surface_template(name, quality, user_key_poses.get(name))
                  for name in SURFACE_ORGANS if name in present},
        cylinder_poses={name: builtin_key_poses(name) for name in CYLINDER_ORGANS if name in present},
        cylinder_resolution={name: cylinder_resolution(name, quality) for name in CYLINDER_ORGANS
                             if name in present})


def _organ_scale(requested: NDArray[np.float64], extent: NDArray[np.float64]) -> NDArray[np.float64]:
    """Per-axis factor from the turtle's scale to the template's mature extent (see module notes)."""
    if np.allclose(requested, requested[0]):
        return np.full(3, requested[0] / extent[2])
    return requested / extent


def _basis(organ) -> NDArray[np.float64]:
    return np.stack([organ.left, organ.up, organ.heading])


def _cylinder_geometry(organs: list, rings: int, sides: int, length_ratio: NDArray[np.float64],
                       radius_ratio: NDArray[np.float64]) -> NDArray[np.float64]:
    """(c, T, rings * sides + 2, 3) vertices of c cylinder organs growing from their bases.

    ``length_ratio`` and ``radius_ratio`` are (T, c). Every organ is resampled to the same
    rings, so the frames and the sweep run over all of them at once.
    """
    axes = [hermite_axis(organ.axis, rings, headings=organ.frames[:, 0] if organ.frames is not None else None)
            for organ in organs]
    positions = np.stack([axis[0] for axis in axes])  # (c, rings, 3)
    tangents = np.stack([axis[1] for axis in axes])
    normals = rotation_minimizing_frames(positions, tangents, np.stack([organ.left for organ in organs]))
    radii = np.stack([np.interp(parameter, np.arange(len(organ.radii)), organ.radii)
                      for organ, (_, _, parameter) in zip(organs, axes)])  # (c, rings)
    base = positions[:, :1]
    grown = base[:, None] + length_ratio.T[:, :, None, None] * (positions - base)[:, None]  # (c, T, rings, 3)
    return sweep(grown, np.broadcast_to(tangents[:, None], grown.shape), np.broadcast_to(normals[:, None], grown.shape),
                 radius_ratio.T[:, :, None] * radii[:, None], circle_contour(sides))


def _ratios(key_poses: KeyPoses, pose_time: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Length and mean-radius ratio of a cylinder's pose at the given times (N,) against its last pose, (N,) each."""
    def lengths(nets):  # (N, ..., 3) -> (N,) polyline length
        axis = nets.reshape(len(nets), -1, 3)
        return np.linalg.norm(np.diff(axis, axis=1), axis=2).sum(axis=1)

    mature = lengths(key_poses.nets[-1:])[0]
    ratio = lengths(key_poses.at(pose_time)) / mature
    radii = key_poses.radii_at(pose_time).mean(axis=-1) / key_poses.radii[-1].mean()
    return ratio, radii


def _distinct_times(key_poses: KeyPoses, times: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.int64]]:
    """The distinct pose times (U,) of ``times`` (N,), clamped to the key range, and (N,) indices into them.

    Organs wait at their first pose before they start and keep their last once grown, so many
    share a time (about half of the florets' and glumes' on the default ear). Clamping first
    gives the same interpolation parameter the interpolator itself would (0 or 1 exactly)."""
    clamped = np.clip(times, key_poses.key_times[0], key_poses.key_times[-1])
    distinct, inverse = np.unique(clamped, return_inverse=True)
    return distinct, inverse.reshape(-1)


def organ_geometry(ear: EarArchitecture, templates: OrganTemplates,
                   pose_time: NDArray[np.float64]) -> OrganGeometry:
    """Place every organ at every frame from its key poses at its own developmental time.

    Parameters
    ----------
    ear : EarArchitecture
    templates : OrganTemplates
    pose_time : (T, k) float64
        Each organ's key-pose time at each frame (:class:`spica.phenology.frames.OrganDevelopment`).

    Returns
    -------
    OrganGeometry
    """
    n_frames, k = pose_time.shape
    organs, types = ear.organs, ear.types
    blocks: list[NDArray[np.float64] | None] = [None] * k
    faces_of: list[NDArray[np.int64] | None] = [None] * k
    for name, template in templates.surfaces.items():
        chosen = np.flatnonzero(types == name)
        times, inverse = _distinct_times(template.key_poses, pose_time[:, chosen].reshape(-1))
        nets = template.key_poses.at(times)  # (U, P, p, q, 3)
        local = template.mesh.evaluate(nets)[inverse].reshape(n_frames, len(chosen), template.mesh.n_vertices, 3)
        for column, i in enumerate(chosen):
            organ = organs[i]
            factor = _organ_scale(organ.scale, template.mature_extent)
            blocks[i] = (local[:, column] * factor) @ _basis(organ) + organ.position
            faces_of[i] = template.mesh.faces
    for name, key_poses in templates.cylinder_poses.items():
        rings, sides = templates.cylinder_resolution[name]
        chosen = np.flatnonzero(types == name)
        # every organ of the type at every frame in one interpolation: (T, c) each
        times, inverse = _distinct_times(key_poses, pose_time[:, chosen].reshape(-1))
        lengths, radii = (r[inverse].reshape(n_frames, len(chosen)) for r in _ratios(key_poses, times))
        if name in _FIXED_LENGTH:
            lengths = np.ones_like(lengths)
        for i in chosen:
            organ = organs[i]
            if organ.axis is None or len(organ.axis) < 2:
                raise InputError(f"{name} cylinder {organ.organ_id} has fewer than 2 axis points",
                                 path=ear.lsystem_path, parameter="lsystem")
        vertices = _cylinder_geometry([organs[i] for i in chosen], rings, sides, lengths, radii)
        faces = cylinder_faces(rings, sides)
        for column, i in enumerate(chosen):
            blocks[i], faces_of[i] = vertices[column], faces
    # awns ride on their floret's tip as it lengthens
    for i in np.flatnonzero(ear.carrier >= 0):
        floret = ear.carrier[i]
        tip = blocks[floret][:, templates.surfaces["floret"].tip]
        blocks[i] = blocks[i] + (tip - tip[-1])[:, None, :]
    counts = np.array([len(b[0]) for b in blocks])
    offsets = np.concatenate([[0], np.cumsum(counts)])
    return OrganGeometry(targets=np.concatenate(blocks, axis=1),
                         faces=np.concatenate([f + offsets[i] for i, f in enumerate(faces_of)]),
                         vertex_organ=np.repeat(np.arange(k), counts))
