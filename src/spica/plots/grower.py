"""Grow a plot: the stand, its distinct ears on Dask, the distinct culm shapes, every culm an instance.

Steps (each timed in ``metadata["timings"]``):

1. ``stand``      plant positions and every culm (:func:`spica.canopy.stand.build_stand`);
2. ``ears``       the distinct ears, grown once each like ``spica batch`` runs, on Dask: for each genotype
                  ``culms.distinct_ears`` of them (fewer if it has fewer culms), the d-th with the ear seed
                  and the ear parameter factors (``[culms.ear_spread]``) of the genotype's d-th culm; the
                  n-th culm of a genotype shows ear ``n mod D``;
3. ``culms``      the distinct culm shapes (:mod:`spica.plots.culms`): for every distinct culm the ears' models
                  describe (:func:`ear_culm`, read before any ear grows; one for a genotype whose culm
                  parameters do not vary), main stems and tillers, in :data:`SHAPE_VARIANTS` variants each
                  (their blades' azimuth jitter), culm c of a kind taking variant ``c mod SHAPE_VARIANTS``
                  (counted among the culms of its distinct culm and kind);
4. ``timing``     which frame of its ear each culm shows at each plot frame, and its blades' green fraction;
5. ``placement``  every culm turned clear of the others (:mod:`spica.plots.placement`).

Time: the plot's frames are its first genotype's ear frames, from the plot's reference heading (heading
offset 0) to that ear's maturity. A culm heading ``h`` Cd after the reference shows, at plot thermal time
t, the frame of its ear nearest to ``t - h`` (its heading frame before it heads, its last frame after it
matures). Its blades' green fractions are :func:`spica.canopy.blades.green_fraction` at ``t - h``: flag-leaf
ligulation is taken at heading (the days between are neglected).
"""

from __future__ import annotations

import time
from os import PathLike
from typing import Any, Mapping

import numpy as np

from spica._version import __version__
from spica.canopy.blades import green_fraction
from spica.canopy.config import PlotConfig, load_plot_config
from spica.canopy.culm_model import ModelCulm, read_culm
from spica.canopy.stand import Stand, build_stand
from spica.errors import InputError, SpicaError, did_you_mean
from spica.plots.culms import CROWN_RADIUS, CulmKind, build_culm_mesh, ear_mount
from spica.plots.placement import place_culms
from spica.run import EarRun, PlotRun

__all__ = ["grow_plot", "ear_settings", "ear_culm", "culm_shapes", "SHAPE_VARIANTS", "CULM_LENGTHS"]

#: distinct culm shapes per kind (main stem, tiller)
SHAPE_VARIANTS = 2
#: the ``[culms.ear_spread]`` name of one factor for all a culm's lengths, every extern of its model whose name
#: starts with one of :data:`CULM_LENGTH_EXTERNS`: culms taller or shorter as a whole (ECHAP: flag-collar
#: height CV 8-10 % within a plot)
CULM_LENGTHS = "CULM_LENGTHS"
CULM_LENGTH_EXTERNS = ("CULM_INTERNODE_F", "SHEATH_LENGTH_F")


def ear_settings(config: PlotConfig, genotype: int, seed: int, frames: int, quality: str,
                 factors: Mapping[str, float] | None = None):
    """The ear configuration (:class:`spica.config.Config`) of one distinct ear: the genotype's file (or the
    built-in ear), its seed, the plot's frames and quality, no outputs of its own, and each L-system
    parameter named in ``factors`` (``[culms.ear_spread]``) at its value in the genotype's model times its
    factor (a whole number stays whole: rounded). :data:`CULM_LENGTHS` multiplies every internode and sheath
    length of the culm (its model's ``CULM_INTERNODE_F*`` and ``SHEATH_LENGTH_F*``) by its one factor, after
    their own factors if they have any, unrounded: the culm's collars and ear stand that factor higher.

    Raises
    ------
    InputError
        A name that is no parameter of the genotype's model (or :data:`CULM_LENGTHS` for a model without
        culm lengths), naming ``culms.ear_spread.<name>``.
    """
    from spica.config import Config, load_config

    path = config.genotypes[genotype].config
    settings = load_config(config.resolve_path(path)) if path else Config()
    settings = settings.with_values(run__seed=int(seed), run__frames=int(frames), run__quality=quality,
                                    outputs__render=False)
    if not factors:
        return settings
    values = _model_parameters(settings)
    changed = {}
    for name, factor in sorted(factors.items()):
        if name == CULM_LENGTHS:
            continue
        if name not in values:
            raise InputError(f"expected a parameter of the ear model"
                             f"{did_you_mean(name, sorted(values) + [CULM_LENGTHS])}",
                             parameter=f"culms.ear_spread.{name}")
        value = values[name] * float(factor)
        changed[name] = float(round(value)) if float(values[name]).is_integer() else value
    if CULM_LENGTHS in factors:
        lengths = sorted(name for name in values if name.startswith(CULM_LENGTH_EXTERNS))
        if not lengths:
            raise InputError("expected an ear model with culm lengths (CULM_INTERNODE_F..., SHEATH_LENGTH_F...)",
                             parameter=f"culms.ear_spread.{CULM_LENGTHS}")
        for name in lengths:  # lengths, not counts: unrounded
            changed[name] = changed.get(name, values[name]) * float(factors[CULM_LENGTHS])
    return settings.with_lsystem_parameters(changed)


def _ear_model(settings):
    """The L-system (:class:`spica.lsystem.LSystem`) of an ear configuration, at the configuration's values."""
    from spica.lsystem import LSystem
    from spica.organs.architecture import default_lsystem_path

    path = settings.resolve_path(settings["lsystem.file"]) if settings["lsystem.file"] else default_lsystem_path()
    return LSystem.from_file(path, parameters=dict(settings.lsystem_parameters))


def _model_parameters(settings) -> dict[str, float]:
    """The overridable parameters of an ear configuration's L-system, at the configuration's values."""
    return _ear_model(settings).parameters


def ear_culm(config: PlotConfig, genotype: int, settings) -> ModelCulm:
    """The culm below one distinct ear: its model derived with its seed (as the ear grows) and interpreted,
    its culm modules read (:func:`spica.canopy.culm_model.read_culm`); the default culm for a model without
    them (``source = "default"``, written to ``plot.json``).

    Raises
    ------
    InputError
        A bad culm value, naming the model's parameter (``lsystem.parameters.CULM_INTERNODE_F``), the
        genotype's configuration file and the genotype.
    """
    model = _ear_model(settings)
    seed = int(settings["run.seed"])
    try:
        return read_culm(model.interpret(model.derive(seed=seed), seed=seed), model.parameters)
    except InputError as error:
        entry = config.genotypes[genotype]
        path = config.resolve_path(entry.config) if entry.config else error.path
        raise InputError(f"{error.message} (the culm of genotype {entry.name})", path=path,
                         parameter=error.parameter) from None


def culm_shapes(is_tiller: np.ndarray, culm_group: np.ndarray) -> np.ndarray:
    """(C,) the distinct culm shape of every culm: ``(group * 2 + tiller) * SHAPE_VARIANTS + variant``.

    ``is_tiller`` (C,) bool and ``culm_group`` (C,) int, the distinct culm (:class:`ModelCulm`) of each culm's
    ear; the variant is the culm's order among the culms of its group and kind, modulo
    :data:`SHAPE_VARIANTS`, so neighbours in the stand's order alternate. With one group (every ear of
    the plot with the same culm) these are the shapes of a plot before the culm was read from the model.
    """
    order_in_kind = np.zeros(len(is_tiller), dtype=np.int64)
    for group in np.unique(culm_group):
        for tiller in (False, True):
            members = np.flatnonzero((is_tiller == tiller) & (culm_group == group))
            order_in_kind[members] = np.arange(len(members))
    return (culm_group * 2 + is_tiller) * SHAPE_VARIANTS + order_in_kind % SHAPE_VARIANTS


def _grow_ear(settings) -> EarRun:
    """What a Dask worker runs: one distinct ear."""
    from spica.pipeline.ear import grow

    return grow(settings)


def _grow_ears(tasks: list, client, scheduler: str | None, workers: int | None, report,
               in_process: bool = False) -> tuple[list, dict | None]:
    if in_process:  # one after another, here (a plot that is itself one task of a batch)
        ears = []
        for index, settings in enumerate(tasks):
            ears.append(_grow_ear(settings))
            report("ears", (index + 1) / len(tasks))
        return ears, None

    from spica.batch.cluster import cluster_description, map_completed, open_client

    def run(active) -> tuple[list, dict]:
        ears: list = [None] * len(tasks)
        done = 0
        for completed in map_completed(active, _grow_ear, tasks, name="spica-plot-ear"):
            if not completed.ok:
                raise SpicaError(f"distinct ear {completed.index} (seed {tasks[completed.index]['run.seed']}): "
                                 f"{completed.error}")
            ears[completed.index] = completed.value
            done += 1
            report("ears", done / len(tasks))
        return ears, cluster_description(active)

    if client is not None:
        return run(client)
    with open_client(scheduler, workers) as active:
        return run(active)


def _culm_assignment(stand: Stand, distinct: int) -> tuple[np.ndarray, list[tuple[int, int, int]]]:
    """(C,) distinct ear of every culm and, per distinct ear, (genotype, seed, the culm it takes its seed and
    ear factors from)."""
    genotype = stand.culm_genotype
    culm_ear = np.zeros(stand.n_culms, dtype=np.int64)
    sources: list[tuple[int, int]] = []
    for g in range(len(stand.config.genotypes)):
        members = np.flatnonzero(genotype == g)
        if not len(members):
            continue
        count = min(distinct, len(members))
        first = len(sources)
        sources += [(g, int(stand.ear_seed[members[d]]), int(members[d])) for d in range(count)]
        culm_ear[members] = first + np.arange(len(members)) % count
    return culm_ear, sources


def grow_plot(config: PlotConfig | str | PathLike | None = None, *, seed: int | None = None, frames: int = 100,
              quality: str = "normal", client: Any = None, scheduler: str | None = None, workers: int | None = None,
              progress=None, in_process: bool = False) -> PlotRun:
    """Grow a plot and return it in memory (``spica.plot``).

    Parameters
    ----------
    config : PlotConfig, path or None
        The plot configuration (:func:`spica.canopy.config.load_plot_config` reads a file); the default
        square metre when None.
    seed : int, optional
        Seed of the stand; ``plot.seed`` when omitted.
    frames : int, default 100
        Frames of every distinct ear, heading to maturity; the plot's frames are these.
    quality : {"draft", "normal", "fine"}
    client : distributed.Client, optional
        Where the distinct ears grow; without it a LocalCluster (or ``scheduler``) is opened and closed.
    scheduler, workers : optional
        As :func:`spica.batch.cluster.open_client`, when no client is given.
    progress : callable (stage, fraction) -> None, optional
    in_process : bool, default False
        Grow the distinct ears one after another in this process, without Dask (``client``,
        ``scheduler`` and ``workers`` unused; ``metadata["cluster"]`` is None): what a ``spica batch``
        worker does, whose plot is its one task (:mod:`spica.batch.plots`).

    Returns
    -------
    PlotRun

    Raises
    ------
    InputError
        A bad configuration or argument. SpicaError: an ear that cannot grow, a culm no turn frees.
    """
    from spica.meshing.presets import QUALITIES

    if not isinstance(config, PlotConfig):
        config = load_plot_config(config)
    if quality not in QUALITIES:
        raise InputError(f"expected one of {', '.join(QUALITIES)}, got {quality!r}", parameter="quality")
    if isinstance(frames, bool) or not isinstance(frames, (int, np.integer)) or not 2 <= frames <= 2000:
        raise InputError(f"expected a whole number of frames from 2 to 2000, got {frames!r}", parameter="frames")
    report = progress or (lambda stage, fraction: None)
    timings: dict[str, float] = {}
    clock = time.perf_counter()

    def lap(stage: str) -> None:
        nonlocal clock
        now = time.perf_counter()
        timings[stage] = now - clock
        clock = now

    stand = build_stand(config, seed)
    lap("stand")
    culm_ear, sources = _culm_assignment(stand, int(config["culms.distinct_ears"]))
    tasks = [ear_settings(config, g, s, int(frames), quality, dict(zip(stand.ear_parameters, stand.ear_factors[c])))
             for g, s, c in sources]
    ear_culms = [ear_culm(config, g, settings) for (g, _, _), settings in zip(sources, tasks)]
    ears, cluster = _grow_ears(tasks, client, scheduler, workers, report, in_process)
    lap("ears")

    # culm shapes: per distinct culm of the ears' models (equal dimensions, one), main stems and tillers,
    # SHAPE_VARIANTS each; shape (culm * 2 + tiller) * SHAPE_VARIANTS + variant
    culms = list(dict.fromkeys(ear_culms))
    is_tiller = stand.culm_rank > 0
    shape_lean = np.where(is_tiller, config["culms.lean_tiller"], 0.0)
    culm_shape = culm_shapes(is_tiller, np.array([culms.index(ear_culms[d]) for d in culm_ear], dtype=np.int64))
    kinds = [CulmKind(bool(k // SHAPE_VARIANTS % 2), config["culms.lean_tiller"] if k // SHAPE_VARIANTS % 2 else 0.0,
                      k % SHAPE_VARIANTS, k, culms[k // (2 * SHAPE_VARIANTS)])
             for k in range(2 * SHAPE_VARIANTS * len(culms))]
    meshes = tuple(build_culm_mesh(kind, quality) for kind in kinds)
    lap("culms")

    # time: the first genotype's ear frames
    reference = ears[0]
    thermal_time = reference.thermal_time
    ear_time = np.clip(thermal_time[:, None] - stand.heading_offset[None, :], 0.0, None)  # (F, C)
    ear_frame = np.empty((len(thermal_time), stand.n_culms), dtype=np.int64)
    for d, ear in enumerate(ears):
        members = np.flatnonzero(culm_ear == d)
        if not len(members):
            continue
        target = thermal_time[:, None] - stand.heading_offset[None, members]
        ear_frame[:, members] = np.abs(ear.thermal_time[None, None, :] - target[..., None]).argmin(axis=-1)
    n_ranks = max(int(m.organ_rank.max()) for m in meshes) + 1
    green = green_fraction(ear_time[..., None], np.arange(n_ranks)[None, None, :]).astype(np.float32)
    n_slots = max(m.n_organs for m in meshes)
    organ_kept = np.zeros((stand.n_culms, n_slots), dtype=bool)
    for c in range(stand.n_culms):
        organ_kept[c, :meshes[culm_shape[c]].n_organs] = True
    lap("timing")

    # the ear's peduncle foot (the flag leaf's ligule) on its culm's flag collar
    feet = [float(ear.vertices[0, np.isin(ear.vertex_organ, np.flatnonzero(ear.organ_type == "peduncle")), 2].min())
            for ear in ears]
    mounts = {}
    for c in range(stand.n_culms):
        key = (int(culm_shape[c]), int(culm_ear[c]))
        if key not in mounts:
            mounts[key] = ear_mount(kinds[key[0]], feet[key[1]])
    mount = np.array([mounts[(int(culm_shape[c]), int(culm_ear[c]))] for c in range(stand.n_culms)])
    azimuth = stand.culm_azimuth
    heading = np.radians(azimuth)
    positions = stand.culm_position * 1000.0 + (is_tiller * CROWN_RADIUS)[:, None] * np.stack(
        [np.cos(heading), np.sin(heading)], 1)
    base = np.tile(np.eye(4), (stand.n_culms, 1, 1))
    base[:, :2, 3] = positions
    lean = stand.culm_lean - shape_lean
    run = PlotRun(ears=tuple(ears), culm_meshes=meshes, ear_mount=mount, culm_ear=culm_ear, culm_shape=culm_shape,
                  culm_transform=base, ear_frame=ear_frame, green=green,
                  organ_turn=np.zeros(organ_kept.shape), organ_kept=organ_kept,
                  thermal_time=thermal_time, zadoks=reference.zadoks, plant_ids=tuple(stand.plant_ids()),
                  culm_ids=tuple(stand.culm_ids()), culm_plant=stand.culm_plant, turn=np.zeros((stand.n_culms, 2)),
                  stand=stand)
    # a main stem's leaves tried first across the row (its flag leaf opens toward -y of its culm frame, so
    # toward azimuth - 90 degrees), where its neighbours in the row are not; a tiller keeps its side
    across = config["plot.sowing_direction"] + 90.0
    first_spin = np.array([0.0 if tiller else min((((across - (a - 90.0) + k) + 180.0) % 360.0 - 180.0
                                                    for k in (0.0, 180.0)), key=abs)
                           for a, tiller in zip(azimuth.tolist(), is_tiller.tolist())])
    placement = place_culms(run, azimuth, lean, first_spin, ~is_tiller,
                            progress=lambda fraction: report("placement", fraction))
    lap("placement")

    from spica.run import stage_frames_of

    metadata = {
        "version": __version__, "seed": int(stand.seed), "frames": int(len(thermal_time)), "quality": quality,
        "config": config.as_dict(),
        "counts": {"plants": stand.n_plants, "culms": int(placement.culm_kept.sum()),
                   "ears": int(placement.culm_kept.sum()), "culms_sown": stand.n_culms,
                   "distinct_ears": len(ears), "culm_shapes": len(meshes)},
        "distinct_ears": [{"genotype": config.genotypes[g].name, "seed": s,
                           "ear_parameters": dict(sorted(tasks[d].lsystem_parameters.items())),
                           "culm": ear_culms[d].as_dict()}
                          for d, (g, s, _) in enumerate(sources)],
        "placement": {"tests": placement.tests, "culms_turned": placement.turned,
                      "blades_turned": placement.blades_turned, "blades_shed": placement.blades_shed,
                      "blades_dropped": placement.blades_dropped,
                      "flag_leaves_dropped": placement.flag_leaves_dropped,
                      "tillers_crowded_out": placement.tillers_crowded_out,
                      "main_stems_crowded_out": placement.main_stems_crowded_out},
        "cluster": cluster, "timings": timings, "stage_frames": stage_frames_of(reference.zadoks),
    }
    return PlotRun(ears=run.ears, culm_meshes=run.culm_meshes, ear_mount=run.ear_mount, culm_ear=run.culm_ear,
                   culm_shape=run.culm_shape, culm_transform=placement.transform, ear_frame=ear_frame, green=green,
                   organ_turn=placement.organ_turn, organ_kept=placement.organ_kept, leaf_turn=placement.leaf_turn,
                   leaf_kept=placement.leaf_kept, culm_kept=placement.culm_kept, organ_shed=placement.organ_shed,
                   thermal_time=thermal_time, zadoks=reference.zadoks,
                   plant_ids=run.plant_ids, culm_ids=run.culm_ids, culm_plant=run.culm_plant, turn=placement.turn,
                   stand=stand, metadata=metadata)
