"""The main job: grow an ear from heading to maturity, in memory (SPEC section 2).

Stages, each timed in ``metadata["timings"]``:

1. ``phenology``    thermal time of every frame, Zadoks stages (:mod:`spica.phenology`);
2. ``architecture`` L-system derivation and turtle interpretation -> organ instances;
3. ``templates``    organ templates, their key poses and re-polygonization, once per template;
4. ``growth``       per organ and frame: key-pose interpolation at the organ's own clock,
                    evaluation at the fixed (u, v) vertices, placement on the ear;
5. ``collisions``   continuous collision detection between frames and rigid resolution; then the
                    ear nods at the peduncle top from soft dough to maturity (a rigid turn of the
                    whole ear, so it changes no contact inside it);
6. ``traits``       the trait table from geometry and development.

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

import hashlib
import time
from dataclasses import dataclass
from importlib import resources
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from spica._version import __version__
from spica.config import Config
from spica.errors import InputError, SpicaError, did_you_mean
from spica.growth.keyposes import KeyPoses, builtin_key_poses, key_poses_from_surface_files
from spica.meshing.presets import cylinder_resolution, mesh_surface_template
from spica.meshing.repolygonization import ParameterMesh
from spica.phenology.frames import FrameSchedule, frame_schedule, organ_development
from spica.phenology.thermal_time import constant_temperature_clock, read_weather, weather_clock
from spica.resolution import ORGAN_STIFFNESS, OrganRig, ResolutionSettings, resolve_growth, separate_start
from spica.run import EarRun, stage_frames_of
from spica.surfaces.gencyl import circle_contour, cylinder_faces, hermite_axis, rotation_minimizing_frames, sweep
from spica.surfaces.lstudio import Surface
from spica.surfaces.templates import surface_template

__all__ = ["grow", "default_lsystem_path", "SURFACE_ORGANS", "CYLINDER_ORGANS"]

SURFACE_ORGANS = ("floret", "glume", "leaf")
CYLINDER_ORGANS = ("awn", "rachis", "peduncle")
#: cylinders that carry the ear keep their mature length (see the module notes)
_FIXED_LENGTH = ("rachis", "peduncle")


def default_lsystem_path() -> Path:
    """The built-in default ear model (an L-system file shipped with the package)."""
    return Path(str(resources.files("spica.data.models").joinpath("default_ear.lsys")))


@dataclass(frozen=True, eq=False)
class _SurfaceTemplate:
    mesh: ParameterMesh
    key_poses: KeyPoses
    mature_extent: NDArray[np.float64]  # (3,) width, depth, length: largest extent over the poses, mm
    tip: int  # vertex at the organ's tip (largest local z at maturity)


def _clock(config: Config):
    base = config.development.base_temperature
    if config["weather.file"]:
        path = config.resolve_path(config["weather.file"])
        return weather_clock(read_weather(path), base, method=config["weather.method"])
    return constant_temperature_clock(config["weather.temperature"], base)


def _architecture(config: Config, seed: int):
    from spica.lsystem import LSystem

    path = config.resolve_path(config["lsystem.file"]) if config["lsystem.file"] else default_lsystem_path()
    try:
        data = path.read_bytes()
    except OSError as error:
        raise InputError(f"cannot read L-system file ({error.strerror})", path=path, parameter="lsystem") from None
    model = LSystem.from_file(path, parameters=dict(config.lsystem_parameters))
    architecture = model.architecture(seed=seed)
    return architecture, hashlib.sha256(data).hexdigest(), str(path)


def _surface_template(organ_type: str, quality: str, user=None) -> _SurfaceTemplate:
    if user is None:
        surface: Surface = surface_template(organ_type)
        key_poses = builtin_key_poses(organ_type)
        mesh = mesh_surface_template(surface.local_patches(), organ_type, quality)
    else:
        # the user's own surfaces: re-polygonize their mature pose with a density measured on it
        key_poses = key_poses_from_surface_files(organ_type, user.files, user.times, unit=user.unit)
        mesh = mesh_surface_template(key_poses.nets[-1], None, quality)
    # full size along each axis over the poses: a pose that bends or droops is not shorter
    extent = np.max([np.ptp(mesh.evaluate(net), axis=0) for net in key_poses.nets], axis=0)
    mature = mesh.evaluate(key_poses.nets[-1])
    return _SurfaceTemplate(mesh, key_poses, extent, int(np.argmax(mature[:, 2])))


def _organ_scale(requested: NDArray[np.float64], extent: NDArray[np.float64]) -> NDArray[np.float64]:
    """Per-axis factor from the turtle's scale to the template's mature extent (see module notes)."""
    if np.allclose(requested, requested[0]):
        return np.full(3, requested[0] / extent[2])
    return requested / extent


def _basis(organ) -> NDArray[np.float64]:
    return np.stack([organ.left, organ.up, organ.heading])


def _cylinder_geometry(organ, rings: int, sides: int, length_ratio: NDArray[np.float64],
                       radius_ratio: NDArray[np.float64]) -> NDArray[np.float64]:
    """(T, rings * sides + 2, 3) vertices of a cylinder organ growing from its base."""
    headings = organ.frames[:, 0] if organ.frames is not None else None
    positions, tangents, parameter = hermite_axis(organ.axis, rings, headings=headings)
    normals = rotation_minimizing_frames(positions, tangents, organ.left)
    radii = np.interp(parameter, np.arange(len(organ.radii)), organ.radii)
    base = positions[:1]
    grown = base[None] + length_ratio[:, None, None] * (positions - base)[None]
    return sweep(grown, np.broadcast_to(tangents, grown.shape), np.broadcast_to(normals, grown.shape),
                 radius_ratio[:, None] * radii[None], circle_contour(sides))


def _ratios(key_poses: KeyPoses, pose_time: NDArray[np.float64]) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """Length and mean-radius ratio of a cylinder's pose at the given times against its last pose."""
    def length(net):
        axis = net.reshape(-1, 3)
        return np.linalg.norm(np.diff(axis, axis=0), axis=1).sum()

    mature = length(key_poses.nets[-1])
    nets = key_poses.at(pose_time)
    lengths = np.array([length(net) for net in nets]) / mature
    radii = key_poses.radii_at(pose_time).mean(axis=-1) / key_poses.radii[-1].mean()
    return lengths, radii


def grow(config: Config | None = None, *, seed: int | None = None, frames: int | None = None,
         quality: str | None = None, collisions: bool | None = None, progress=None) -> EarRun:
    """Grow the ear and return the run in memory (the data of ``ear_frames.npz`` and more).

    Parameters
    ----------
    config : Config, optional
        Resolved configuration (:func:`spica.config.load_config`); defaults built in.
    seed, frames, quality, collisions : optional
        Override the configuration's ``run.seed``, ``run.frames``, ``run.quality`` and
        ``collisions.enabled``.
    progress : callable (stage, fraction) -> None, optional
        Called as the work advances; library code never prints.

    Returns
    -------
    EarRun
    """
    config = config or Config()
    overrides = {"run__seed": seed, "run__frames": frames, "run__quality": quality, "collisions__enabled": collisions}
    config = config.with_values(**{k: v for k, v in overrides.items() if v is not None})
    seed, n_frames, quality = config["run.seed"], config["run.frames"], config["run.quality"]
    report = progress or (lambda stage, fraction: None)
    timings: dict[str, float] = {}

    def timed(stage):
        class _Timer:
            def __enter__(self):
                report(stage, 0.0)
                self.start = time.perf_counter()

            def __exit__(self, kind, *rest):
                timings[stage] = time.perf_counter() - self.start
                if kind is None:
                    report(stage, 1.0)
        return _Timer()

    with timed("phenology"):
        schedule = frame_schedule(n_frames, config.development, clock=_clock(config))
    with timed("architecture"):
        architecture, lsystem_sha256, lsystem_path = _architecture(config, seed)
        known = SURFACE_ORGANS + CYLINDER_ORGANS
        unknown = sorted({o.organ_type for o in architecture.organs} - set(known))
        if unknown:
            raise InputError(f"draws organs of unknown type {', '.join(repr(u) for u in unknown)}"
                             f"{did_you_mean(unknown[0], known)} (spica grows "
                             f"{', '.join('~' + t for t in SURFACE_ORGANS)} and "
                             f"{', '.join('@Gs_' + t for t in CYLINDER_ORGANS)})", path=lsystem_path,
                             parameter="lsystem")
        organs = list(architecture.organs)
        if not organs:
            raise InputError("the L-system draws no organ (expected ~floret, ~glume, ~leaf or "
                             "@Gs_awn / @Gs_rachis / @Gs_peduncle)", path=lsystem_path, parameter="lsystem")
        index_of = {o.organ_id: i for i, o in enumerate(organs)}
        types = np.array([o.organ_type for o in organs])
        k = len(organs)
        spikelets = np.array([o.spikelet for o in organs])
        n_spikelets = max(int(spikelets.max()) + 1, 1)
        position = np.where(spikelets >= 0, spikelets / max(n_spikelets - 1, 1), 0.5)
        parent = np.array([index_of.get(o.parent, -1) for o in organs])
        # an awn belongs to the floret it tips: the nearest floret among its ancestors
        carrier = np.full(k, -1)
        for i, organ in enumerate(organs):
            if organ.organ_type == "awn":
                j = parent[i]
                while j >= 0 and types[j] != "floret":
                    j = parent[j]
                carrier[i] = j
        rank = np.array([int(o.attributes.get("rank", o.floret + 1 if o.floret >= 0 else 1)) for o in organs])
        rank = np.where(carrier >= 0, rank[np.maximum(carrier, 0)], rank)
        grain = np.array([bool(o.attributes.get("grain", 1.0)) for o in organs])
        flowers = np.array([bool(o.attributes.get("fertile", 1.0)) for o in organs])
        owner = np.where(carrier >= 0, carrier, np.arange(k))
        development = organ_development(schedule, types, position, rank, fertile=grain[owner] & flowers[owner],
                                        aborted=~flowers[owner] & np.isin(types[owner], ["floret"]))

    with timed("templates"):
        templates = {name: _surface_template(name, quality, config.key_poses.get(name))
                     for name in SURFACE_ORGANS if name in types}
        cylinder_poses = {name: builtin_key_poses(name) for name in CYLINDER_ORGANS if name in types}
        resolution = {name: cylinder_resolution(name, quality) for name in CYLINDER_ORGANS if name in types}

    with timed("growth"):
        blocks: list[NDArray[np.float64] | None] = [None] * k
        faces_of: list[NDArray[np.int64] | None] = [None] * k
        for name, template in templates.items():
            chosen = np.flatnonzero(types == name)
            times = development.pose_time[:, chosen]  # (T, c)
            nets = template.key_poses.at(times.reshape(-1))  # (T c, P, p, q, 3)
            local = template.mesh.evaluate(nets).reshape(n_frames, len(chosen), template.mesh.n_vertices, 3)
            for column, i in enumerate(chosen):
                organ = organs[i]
                factor = _organ_scale(organ.scale, template.mature_extent)
                blocks[i] = (local[:, column] * factor) @ _basis(organ) + organ.position
                faces_of[i] = template.mesh.faces
        for name, key_poses in cylinder_poses.items():
            rings, sides = resolution[name]
            chosen = np.flatnonzero(types == name)
            for i in chosen:
                organ = organs[i]
                if organ.axis is None or len(organ.axis) < 2:
                    raise InputError(f"{name} cylinder {organ.organ_id} has fewer than 2 axis points",
                                     path=lsystem_path, parameter="lsystem")
                lengths, radii = _ratios(key_poses, development.pose_time[:, i])
                if name in _FIXED_LENGTH:
                    lengths = np.ones_like(lengths)
                blocks[i] = _cylinder_geometry(organ, rings, sides, lengths, radii)
                faces_of[i] = cylinder_faces(rings, sides)
        # awns ride on their floret's tip as it lengthens
        for i in np.flatnonzero(carrier >= 0):
            floret = carrier[i]
            tip = blocks[floret][:, templates["floret"].tip]
            blocks[i] = blocks[i] + (tip - tip[-1])[:, None, :]
        counts = np.array([len(b[0]) for b in blocks])
        offsets = np.concatenate([[0], np.cumsum(counts)])
        targets = np.concatenate(blocks, axis=1)
        faces = np.concatenate([f + offsets[i] for i, f in enumerate(faces_of)])
        vertex_organ = np.repeat(np.arange(k), counts)

    with timed("collisions"):
        settings = ResolutionSettings(enabled=config["collisions.enabled"],
                                      min_distance=config["collisions.min_distance"],
                                      max_iterations=config["collisions.max_iterations"],
                                      step_angle=config["collisions.step_angle"], awns=config["collisions.awns"])
        rig = OrganRig(
            vertex_organ=vertex_organ,
            pivot=np.array([o.axis[0] if o.axis is not None else o.position for o in organs]),
            parent=parent, carrier=carrier,
            stiffness=np.array([ORGAN_STIFFNESS[t] for t in types]),
            clock=-development.clock[0],  # larger: flowers later
            participates=(types != "awn") | settings.awns,
        )
        corrections, separated = None, 0
        if settings.enabled:
            first = np.asarray(targets[0], dtype=np.float64)
            corrections, _, separated = separate_start(
                first, rig, development.present[0], settings,
                lambda moved: _intersecting_organs(moved, faces, rig, development.present[0]))
            _check_heading(corrections.apply(first), faces, rig, development.present[0], organs)
        vertices, stats = resolve_growth(targets, faces, rig, development.present, settings, corrections=corrections,
                                         progress=lambda fraction: report("collisions", fraction))
        stats.separated = separated

        nod = _nod_angles(schedule)
        vertices, ear_axis = _nod(vertices, vertex_organ, types, organs, nod, schedule.parameters.ear_bend_zone)

    with timed("traits"):
        stage_frames = stage_frames_of(schedule.zadoks)
        traits = _traits(vertices, vertex_organ, types, spikelets, development, schedule, stats, ear_axis)

    names = np.array([f"{o.organ_type}.{o.organ_id}" for o in organs])
    extras = tuple(
        {"organ_id": o.organ_id, "spikelet": o.spikelet, "floret": o.floret,
         **{key: float(value) for key, value in sorted(o.attributes.items())}}
        for o in organs)
    by_type = {name: int(np.sum(types == name)) for name in SURFACE_ORGANS + CYLINDER_ORGANS if np.any(types == name)}
    metadata = {
        "version": __version__, "seed": seed, "config": config.as_dict(), "lsystem": lsystem_path,
        "lsystem_sha256": lsystem_sha256, "frames": n_frames, "n_vertices": int(vertices.shape[1]),
        "n_faces": int(len(faces)), "organs_by_type": by_type, "collisions": stats.as_dict(),
        "timings": timings, "stage_frames": stage_frames,
    }
    return EarRun(vertices=vertices, faces=faces, vertex_organ=vertex_organ, organ_type=types, organ_name=names,
                  organ_parent=parent, thermal_time=schedule.thermal_time, zadoks=schedule.zadoks,
                  present=development.present, organ_colour=development.colour, organ_extras=extras,
                  traits=traits, metadata=metadata)


def _intersecting_organs(vertices, faces, rig: OrganRig, present) -> NDArray[np.int64]:
    """(P, 2) organ pairs, not attached, whose meshes intersect (static test, independent of the CCD)."""
    from spica.ccd import intersecting_triangle_pairs

    face_organ = rig.vertex_organ[faces[:, 0]]
    tested = rig.participates[face_organ] & present[face_organ]
    chosen = faces[tested]
    pairs = intersecting_triangle_pairs(vertices, chosen, face_organ[tested], rig.parent)
    if len(pairs) == 0:
        return np.zeros((0, 2), dtype=np.int64)
    organs = np.sort(face_organ[tested][pairs], axis=1)
    a, b = organs[:, 0], organs[:, 1]
    carried = (rig.carrier[a] == b) | (rig.carrier[b] == a)
    return np.unique(organs[~carried], axis=0)


def _check_heading(vertices, faces, rig: OrganRig, present, organs) -> None:
    """Refuse an arrangement that already intersects at heading (resolution assumes it is free)."""
    pairs = _intersecting_organs(np.asarray(vertices, dtype=np.float64), faces, rig, present)
    if len(pairs):
        first = ", ".join(f"{organs[a].organ_type}.{organs[a].organ_id} and {organs[b].organ_type}."
                          f"{organs[b].organ_id}" for a, b in pairs[:3])
        raise SpicaError(f"the ear intersects itself at heading ({len(pairs)} organ pairs: {first}"
                         f"{', ...' if len(pairs) > 3 else ''}); collision resolution needs a free start: "
                         f"give the organs more room in the L-system")


def _nod_angles(schedule: FrameSchedule) -> NDArray[np.float64]:
    """(T,) nod of the ear in degrees: erect until soft dough (Z85), smoothly to its maximum at Z92."""
    p = schedule.parameters
    x = np.clip((schedule.thermal_time - p.dough) / (p.maturity - p.dough), 0.0, 1.0)
    return p.ear_bend_at_maturity * x * x * (3.0 - 2.0 * x)


def _nod(vertices: NDArray[np.float32], vertex_organ, types, organs, angles, zone: float):
    """Bend the top ``zone`` mm of the peduncle and nod the ear rigidly with it, after resolution.

    The ear turns as one rigid body, so no contact inside it changes; the peduncle's top bends
    progressively (angle growing linearly over the zone), so the stem stays continuous.

    Returns
    -------
    vertices : (T, n, 3) float32
    ear_axis : (T, 3) float64
        The ear's axis (initially +z) at every frame, for measuring along the ear.
    """
    axis = np.zeros((len(angles), 3))
    axis[:, 2] = 1.0
    if not np.any(angles > 0):
        return vertices, axis
    rachis = [o for o in organs if o.organ_type == "rachis" and o.axis is not None]
    base = rachis[0].axis[0] if rachis else np.zeros(3)
    pivot = base - np.array([0.0, 0.0, zone])
    ear = ~np.isin(types, ["peduncle", "leaf"])[vertex_organ]
    stem = (types == "peduncle")[vertex_organ]
    out = vertices.copy()
    radians = np.radians(angles)
    for frame in np.flatnonzero(angles > 0):
        relative = vertices[frame].astype(np.float64) - pivot
        weight = np.where(ear, 1.0, np.where(stem, np.clip(relative[:, 2] / zone, 0.0, 1.0), 0.0))
        phi = radians[frame] * weight
        cos, sin = np.cos(phi), np.sin(phi)
        y, z = relative[:, 1], relative[:, 2]
        # rotation about the x axis through the pivot: the ear nods towards -y
        out[frame, :, 1] = pivot[1] + y * cos - z * sin
        out[frame, :, 2] = pivot[2] + y * sin + z * cos
        axis[frame] = [0.0, -np.sin(radians[frame]), np.cos(radians[frame])]
    return out, axis


def _traits(vertices, vertex_organ, types, spikelets, development, schedule: FrameSchedule, stats,
            ear_axis) -> dict:
    """The traits.csv columns: geometry for the spike (measured along the ear's axis), the development
    model for grains."""
    n_frames = len(vertices)
    spike = np.isin(types, ["floret", "glume", "rachis"])
    on_spike = spike[vertex_organ]
    rachis = (types == "rachis")[vertex_organ]
    z = np.einsum("tnk,tk->tn", vertices, ear_axis)
    if rachis.any():
        spike_length = z[:, on_spike].max(axis=1) - z[:, rachis].min(axis=1)
    else:
        spike_length = np.ptp(z[:, on_spike], axis=1) if on_spike.any() else np.zeros(n_frames)
    present = development.present
    florets = types == "floret"
    has_grain = np.isfinite(development.grain_length) & (development.clock > 0) & present
    n_grains = has_grain.sum(axis=1)

    def mean(values):
        with np.errstate(invalid="ignore"):
            total = np.where(has_grain, values, 0.0).sum(axis=1)
            return np.where(n_grains > 0, total / np.maximum(n_grains, 1), np.nan)

    spikelet_present = [len({int(s) for s in spikelets[present[t] & (spikelets >= 0)]}) for t in range(n_frames)]
    return {
        "frame": np.arange(n_frames),
        "thermal_time": schedule.thermal_time,
        "zadoks": schedule.zadoks,
        "stage": np.asarray(schedule.stage, dtype=str),
        "spike_length_mm": spike_length.astype(np.float64),
        "n_spikelets": np.array(spikelet_present),
        "n_florets": (present & florets).sum(axis=1),
        "n_grains": n_grains,
        "grain_length_mm": mean(development.grain_length),
        "grain_width_mm": mean(development.grain_width),
        "grain_volume_mm3": mean(development.grain_volume),
        "collisions_resolved": stats.resolved_per_frame.astype(np.int64),
    }
