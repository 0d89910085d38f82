"""The main job: grow an ear from heading to maturity, in memory.

Stages, each timed in ``metadata["timings"]``:

1. ``phenology``    thermal time of every frame, Zadoks stages, each organ's developmental clock
                    (:mod:`spica.phenology`);
2. ``architecture`` L-system derivation and turtle interpretation -> organ instances
                    (:mod:`spica.organs.architecture`);
3. ``templates``    organ templates, their key poses and re-polygonization, once per template
                    (:mod:`spica.organs.geometry`);
4. ``growth``       per organ and frame: key-pose interpolation at the organ's own clock,
                    evaluation at the fixed (u, v) vertices, placement on the ear;
5. ``collisions``   continuous collision detection between frames and rigid resolution
                    (:mod:`spica.collisions.resolution`); then each frame is pressed (:mod:`spica.collisions.contact`),
                    the ear nods (:mod:`spica.organs.nod`) and the spike is measured
                    (:class:`spica.measure.profile.SpikeMeasurer`);
6. ``traits``       the trait table from geometry and development (:mod:`spica.measure`).

Stages 1-4 are :func:`spica.pipeline.targets.grow_targets` (no numba kernel); :func:`grow` takes them
ready-made too (``targets=``), which ``spica grow`` computes while the kernels load.

What follows the resolution of a frame depends on that frame alone, so it is done by
:data:`BESIDE_THREADS` helper threads (:class:`spica.beside.HelperThreads`) while the next frames are
resolved (their kernels release the GIL), and the frames still waiting when the resolution ends are shared with this thread; the
run is the same to the bit either way. The ``collisions`` stage lasts until every frame is
finished; ``collisions.pressing`` and ``traits.spike_measures`` are the seconds spent pressing and
nodding, and measuring, summed over the threads.

:func:`grow_mature` runs the same stages for the mature ear alone, with a static separation in
place of growth through time: what calibration needs, at a fraction of the cost.
"""

from __future__ import annotations

import time
from contextlib import contextmanager
from dataclasses import dataclass

import numpy as np

from spica._version import __version__
from spica.beside import HelperThreads, helper_threads
from spica.collisions.contact import press_contacts, press_groups
from spica.collisions.resolution import (ORGAN_STIFFNESS, CollisionStats, OrganRig, ResolutionSettings, free_start,
                                         resolve_growth)
from spica.config import Config, resolved_config
from spica.measure.profile import SpikeMeasurer, measure_columns
from spica.measure.traits import ear_traits
from spica.organs import (CYLINDER_ORGANS, SURFACE_ORGANS, EarArchitecture, EarNod, default_lsystem_path, derive_ear,
                          ear_nod, nod_angles, organ_geometry, organ_templates)
from spica.phenology.frames import FrameSchedule, OrganDevelopment, frame_schedule
from spica.pipeline.targets import GrowthTargets, clock_of, development_of, grow_targets
from spica.run import EarRun, stage_frames_of

__all__ = ["grow", "grow_mature", "default_lsystem_path", "SURFACE_ORGANS", "CYLINDER_ORGANS", "BESIDE_THREADS"]

#: threads that press, nod and measure the resolved frames while the next ones are resolved
BESIDE_THREADS = 1


def _settings(config: Config) -> ResolutionSettings:
    return ResolutionSettings(enabled=config["collisions.enabled"], min_distance=config["collisions.min_distance"],
                              max_iterations=config["collisions.max_iterations"],
                              step_angle=config["collisions.step_angle"], awns=config["collisions.awns"],
                              press=config["collisions.press"], press_gap=config["collisions.press_gap"],
                              press_scope=config["collisions.press_scope"],
                              press_shape=config["collisions.press_shape"])


def _rig(ear: EarArchitecture, vertex_organ: np.ndarray, development: OrganDevelopment,
         settings: ResolutionSettings) -> OrganRig:
    return OrganRig(
        vertex_organ=vertex_organ,
        pivot=np.array([o.axis[0] if o.axis is not None else o.position for o in ear.organs]),
        parent=ear.parent, carrier=ear.carrier,
        stiffness=np.array([ORGAN_STIFFNESS[t] for t in ear.types]),
        clock=-development.clock[0],  # larger: flowers later
        participates=(ear.types != "awn") | settings.awns,
        press_group=press_groups(ear.types, ear.spikelets, settings.press_scope) if settings.press else None,
    )


def _press_frame(vertices: np.ndarray, rig: OrganRig, faces: np.ndarray, present_row: np.ndarray,
                 settings: ResolutionSettings, hints: list | None = None,
                 directions: np.ndarray | None = None) -> tuple[np.ndarray, int, int]:
    """One frame ((n, 3)) with the organs of each press group of the rig pressed (:mod:`spica.collisions.contact`),
    the pairs pressed and those left unresolved; the frame itself when nothing presses.

    ``hints``: a one-item list holding the intersecting face pairs of the frame pressed last, which
    this frame tries first and replaces with its own; ``directions``: (k, k, 3) separating
    directions of organ pairs, kept from frame to frame (both only faster: frames differ little).
    """
    if not settings.enabled or rig.press_group is None:
        return vertices, 0, 0
    pressed, contacts, unresolved, witnesses = press_contacts(
        vertices, faces, rig.vertex_organ, rig.press_group, settings.press_gap, shape=settings.press_shape,
        parent=rig.parent, present=present_row, hints=hints[0] if hints else None, directions=directions,
        return_witnesses=True, fixed=rig.participates & (rig.press_group == -1))
    if hints is not None:
        hints[0] = witnesses
    return pressed, contacts, unresolved


def _pressed(vertices: np.ndarray, rig: OrganRig, faces: np.ndarray, present: np.ndarray,
             settings: ResolutionSettings, stats: CollisionStats) -> np.ndarray:
    """(T, n, 3): every frame with the organs of each press group of the rig pressed (:mod:`spica.collisions.contact`)."""
    if not settings.enabled or rig.press_group is None:
        return vertices
    out = np.empty_like(vertices)
    for frame in range(len(vertices)):
        out[frame], contacts, unresolved = _press_frame(vertices[frame], rig, faces, present[frame], settings)
        stats.pressed += contacts
        stats.press_unresolved += unresolved
    return out


@dataclass(frozen=True)
class _Finished:
    """One frame after resolution: pressed, nodded and measured (:func:`_finish_frame`)."""

    measures: tuple  # MEASURE_COLUMNS of the frame
    pressed: int
    press_unresolved: int
    press_seconds: float
    measure_seconds: float


def _finish_frame(frame: np.ndarray, present_row: np.ndarray, angle: float, rig: OrganRig, faces: np.ndarray,
                  settings: ResolutionSettings, nod: EarNod, measure: SpikeMeasurer,
                  hints: list | None = None, directions: np.ndarray | None = None) -> _Finished:
    """What follows the resolution of one frame ((n, 3) float32, replaced in place by the finished
    frame): pressing (``hints`` and ``directions`` as for :func:`_press_frame`), the nod, the spike
    measures. It depends on that frame alone, so frames are finished beside the resolution of the
    next ones."""
    start = time.perf_counter()
    pressed, contacts, unresolved = _press_frame(frame, rig, faces, present_row, settings, hints, directions)
    frame[:], _ = nod.frame(pressed, angle)  # nod.frame copies first: pressed may be the frame itself
    middle = time.perf_counter()
    measures = measure(frame, present_row)
    return _Finished(measures, contacts, unresolved, middle - start, time.perf_counter() - middle)


def _run(ear: EarArchitecture, schedule: FrameSchedule, development: OrganDevelopment, vertices, faces,
         vertex_organ, traits: dict, metadata: dict) -> EarRun:
    return EarRun(vertices=vertices, faces=faces, vertex_organ=vertex_organ, organ_type=ear.types,
                  organ_name=ear.names, organ_parent=ear.parent, thermal_time=schedule.thermal_time,
                  zadoks=schedule.zadoks, present=development.present, organ_colour=development.colour,
                  organ_extras=ear.extras, traits=traits, metadata=metadata)


def grow(config: Config | None = None, *, seed: int | None = None, frames: int | None = None,
         quality: str | None = None, collisions: bool | None = None, progress=None,
         targets: GrowthTargets | None = None) -> EarRun:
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
    targets : GrowthTargets, optional
        Stages 1-4 already computed (:func:`spica.pipeline.targets.grow_targets`) for this very
        configuration, overrides applied; computed here when not given.

    Returns
    -------
    EarRun

    Raises
    ------
    ValueError
        ``targets`` were computed for another configuration.
    """
    config = resolved_config(config, seed=seed, frames=frames, quality=quality, collisions=collisions)
    seed, n_frames = config["run.seed"], config["run.frames"]
    report = progress or (lambda stage, fraction: None)
    if targets is None:
        targets = grow_targets(config, report)
    elif targets.config.as_dict() != config.as_dict():
        raise ValueError("targets: computed for another configuration")
    schedule, ear, development, geometry = targets.schedule, targets.ear, targets.development, targets.geometry
    timings: dict[str, float] = dict(targets.timings)

    @contextmanager
    def timed(stage):
        report(stage, 0.0)
        start = time.perf_counter()
        yield
        timings[stage] = time.perf_counter() - start
        report(stage, 1.0)

    with timed("collisions"):
        settings = _settings(config)
        rig = _rig(ear, geometry.vertex_organ, development, settings)
        corrections, separated = None, 0
        if settings.enabled:
            corrections, separated = free_start(np.asarray(geometry.targets[0], dtype=np.float64), geometry.faces,
                                                rig, development.present[0], settings, ear.names)
        angles = nod_angles(schedule)
        nod = ear_nod(geometry.vertex_organ, ear.types, ear.organs, schedule.parameters.ear_bend_zone)
        measure = SpikeMeasurer(geometry.faces, geometry.vertex_organ, ear.types)
        hints = [None]  # the last pressed frame's intersecting faces (whichever thread pressed it)
        directions = np.full((ear.n_organs, ear.n_organs, 3), np.nan)  # organ pairs' last separating directions
        beside = HelperThreads(lambda frame, rows: _finish_frame(rows, development.present[frame], angles[frame], rig,
                                                                 geometry.faces, settings, nod, measure, hints,
                                                                 directions),
                               helper_threads(BESIDE_THREADS), name="spica-frames")
        try:
            # each resolved frame is finished in its own row of the returned array
            vertices, stats = resolve_growth(geometry.targets, geometry.faces, rig, development.present, settings,
                                             corrections=corrections,
                                             on_frame=lambda frame, rows: beside.hand_in(frame, frame, rows),
                                             progress=lambda fraction: report("collisions", fraction))
        except BaseException:
            beside.abandon()
            raise
        finished = beside.results()
        stats.separated = separated
        stats.pressed = sum(f.pressed for f in finished)
        stats.press_unresolved = sum(f.press_unresolved for f in finished)
        timings["collisions.pressing"] = sum(f.press_seconds for f in finished)
        timings["traits.spike_measures"] = sum(f.measure_seconds for f in finished)
    with timed("traits"):
        stage_frames = stage_frames_of(schedule.zadoks)
        traits = ear_traits(vertices, geometry.faces, geometry.vertex_organ, ear.types, ear.spikelets, development,
                            schedule, stats.resolved_per_frame,
                            measures=measure_columns([f.measures for f in finished]))

    metadata = {
        "version": __version__, "seed": seed, "config": config.as_dict(), "lsystem": ear.lsystem_path,
        "lsystem_sha256": ear.lsystem_sha256, "frames": n_frames, "n_vertices": int(vertices.shape[1]),
        "n_faces": int(len(geometry.faces)), "organs_by_type": ear.counts, "collisions": stats.as_dict(),
        "timings": timings, "stage_frames": stage_frames,
    }
    return _run(ear, schedule, development, vertices, geometry.faces, geometry.vertex_organ, traits, metadata)


def grow_mature(config: Config | None = None, *, seed: int | None = None, quality: str | None = None) -> EarRun:
    """The mature ear alone: one frame, organs separated statically, no growth through time.

    The same phenology, architecture, templates and placement as :func:`grow`, evaluated only at
    the last frame of a ``run.frames`` schedule; the organs that intersect there are turned apart
    with the static separation that frees the first frame of a growth run
    (:func:`spica.collisions.resolution.free_start`). No continuous collision detection, no nod. This is the
    evaluation path of calibration: its shape follows the same parameters as a full run's
    maturity, at a fraction of the cost, but it is not bit-identical to it (a full run reaches
    maturity through contacts resolved step by step).

    The heading frame is built and freed too, exactly as a full run's first frame is: an ear that
    cannot start growing fails here as :func:`grow` would (calibration then passes it over).

    Returns
    -------
    EarRun
        One frame; ``metadata["timings"]`` per stage.

    Raises
    ------
    SpicaError
        The organs of the heading frame cannot be freed (:func:`spica.collisions.resolution.free_start`).
    """
    config = resolved_config(config, seed=seed, quality=quality)
    seed, quality = config["run.seed"], config["run.quality"]
    timings: dict[str, float] = {}
    start = time.perf_counter()
    full = frame_schedule(config["run.frames"], config.development, clock=clock_of(config))
    schedule = full.subset([full.n_frames - 1])
    ear = derive_ear(config, seed)
    development = development_of(schedule, ear)
    timings["architecture"] = time.perf_counter() - start
    start = time.perf_counter()
    templates = organ_templates(ear.types, quality, config.key_poses)
    # heading and maturity: an awn's pose at a frame depends on the run's first and last frames, and
    # with both these two frames are exactly a full run's
    ends = development_of(full.subset([0, full.n_frames - 1]), ear)
    geometry = organ_geometry(ear, templates, ends.pose_time)
    timings["growth"] = time.perf_counter() - start
    start = time.perf_counter()
    settings = _settings(config)
    if settings.enabled:  # the first frame of a full run, freed as grow frees it
        free_start(np.asarray(geometry.targets[0], dtype=np.float64), geometry.faces,
                   _rig(ear, geometry.vertex_organ, ends, settings), ends.present[0], settings, ear.names)
    rig = _rig(ear, geometry.vertex_organ, development, settings)
    mature = np.asarray(geometry.targets[-1], dtype=np.float64)
    stats = CollisionStats(resolved_per_frame=np.zeros(1, dtype=np.int64))
    if settings.enabled:
        corrections, stats.separated = free_start(mature, geometry.faces, rig, development.present[0], settings,
                                                  ear.names)
        mature = corrections.apply(mature)
    mature = _pressed(mature[None], rig, geometry.faces, development.present, settings, stats)[0]
    timings["separation"] = time.perf_counter() - start
    vertices = mature[None].astype(np.float32)
    traits = ear_traits(vertices, geometry.faces, geometry.vertex_organ, ear.types, ear.spikelets, development,
                        schedule, stats.resolved_per_frame)
    metadata = {"version": __version__, "seed": seed, "config": config.as_dict(), "lsystem": ear.lsystem_path,
                "lsystem_sha256": ear.lsystem_sha256, "frames": 1, "n_vertices": int(vertices.shape[1]),
                "n_faces": int(len(geometry.faces)), "organs_by_type": ear.counts, "collisions": stats.as_dict(),
                "timings": timings, "stage_frames": {"maturity": 0}}
    return _run(ear, schedule, development, vertices, geometry.faces, geometry.vertex_organ, traits, metadata)
