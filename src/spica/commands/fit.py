"""``spica fit``: read the target, fit on Dask (:mod:`spica.fit`), and write the files of
``spica fit --out DIR``, all at once or not at all.

- ``fitted.toml``: a configuration for ``spica grow --config`` (``run.seed``, ``collisions.awns``
  on, and the fitted ``[lsystem.parameters]``);
- ``fit.json``: the target, the objective, the free parameters with their bounds, start and
  best values, the check of the full run against the target and of what the target does not pin
  (:mod:`spica.fit.plausibility`), and every evaluation;
- ``fit.png``: measured against fitted profile, the two ears side by side, loss over evaluations;
- ``fitted-run/``: one full ``spica grow`` of the best parameters
  (:func:`spica.commands.grow.grow_command`), checked for intersections with
  :func:`spica.commands.check.check_frames`; if it has some, the next best candidate is grown instead
  (up to :data:`MAX_FULL_RUNS`), and ``fitted.toml`` holds the one that is intersection-free.

Everything is written into a hidden folder beside ``DIR`` and renamed into place at the end.
An existing ``DIR`` is replaced only when it is empty or an earlier fit (its ``fit.json`` says
``"generator": "spica"``).
"""

from __future__ import annotations

import csv
import json
import math
import shutil
import tempfile
from dataclasses import dataclass
from os import PathLike
from pathlib import Path
from typing import Any, Callable

import numpy as np

from spica._version import __version__
from spica.atomic import swap_folder
from spica.errors import InputError, SpicaError
from spica.fit.objective import SCALES, EarMeasurement, loss, loss_terms, measure_mesh, profile_correlation
from spica.fit.parameters import DECIMALS, free_parameters, model_defaults, parse_parameter_list
from spica.fit.plausibility import MorphologyCheck, morphology_checks
from spica.fit.search import DEFAULT_BUDGET, Evaluation, FitResult, fit_parameters
from spica.fit.target import FitTarget, read_target, reference_target
from spica.outputs.folders import is_replaceable_folder, staging_folder
from spica.outputs.manifest import GENERATOR

__all__ = ["FitReport", "fit_command", "fit_output_folder", "write_fit_outputs", "fitted_toml", "RunCheck", "TOLERANCES", "GENERATOR",
           "MAX_FULL_RUNS", "FULL_RUN_SECONDS"]

#: acceptance of a fitted ear against its target: relative tolerances and the least correlation
TOLERANCES = {"length": 0.05, "max_section": 0.10, "volume": 0.15, "correlation": 0.95}
#: full runs tried, best candidates first, until one is intersection-free
MAX_FULL_RUNS = 4
#: a full run still growing after this long gives way to the next candidate. The evaluations see
#: only the mature ear; an ear whose organs stay in contact through growth makes the collision
#: response work every frame, many times longer than most candidates, and every grow of it would
#: be as slow
FULL_RUN_SECONDS = 180.0


@dataclass(frozen=True)
class RunCheck:
    """The full fitted run measured like the target, whether it is intersection-free, and the measured
    relations of its organs that the target does not pin (:mod:`spica.fit.plausibility`)."""

    measurement: EarMeasurement
    loss: float
    terms: dict[str, float]
    correlation: float
    intersection_free: bool
    intersections: str
    morphology: tuple[MorphologyCheck, ...] = ()

    def errors(self, target: FitTarget) -> dict[str, float]:
        """Relative errors of length, largest section and volume (signed)."""
        m = self.measurement
        return {"length": m.length_mm / target.length_mm - 1, "max_section": m.max_section_mm2 / target.max_section_mm2 - 1,
                "volume": m.volume_mm3 / target.volume_mm3 - 1}

    def within(self, target: FitTarget) -> dict[str, bool]:
        """Each acceptance criterion of :data:`TOLERANCES`: met or not."""
        out = {name: abs(error) <= TOLERANCES[name] for name, error in self.errors(target).items()}
        out["correlation"] = self.correlation >= TOLERANCES["correlation"]
        return out


def fit_output_folder(out_dir: str | PathLike) -> Path:
    """The absolute ``--out`` folder, checked before any work.

    Raises
    ------
    InputError
        It is a file, the current folder, or a folder that is neither empty nor an earlier fit.
    """
    out = Path(out_dir).expanduser()
    target = out.resolve() if out.name in ("", ".", "..") else out.parent.resolve() / out.name
    here = Path.cwd().resolve()
    if target == here or target in here.parents:
        raise InputError("is the current folder or contains it; choose a folder inside it", path=target,
                         parameter="--out")
    if target.exists() or target.is_symlink():
        if not target.is_dir():
            raise InputError("exists and is not a folder; choose another output folder", path=target,
                             parameter="--out")
        if not is_replaceable_folder(target, "fit.json"):
            raise InputError("exists and is not an earlier spica fit (no fit.json of spica); refusing to "
                             "replace it: choose another or empty it", path=target, parameter="--out")
    if not target.parent.is_dir():
        raise InputError("folder does not exist", path=target.parent, parameter="--out")
    return target


def _value_text(value: float, integer: bool) -> str:
    return str(int(round(value))) if integer else repr(round(float(value), DECIMALS))


def fitted_toml(result: FitResult, fitted: Evaluation | None = None) -> str:
    """The text of ``fitted.toml``: comments, ``[run] seed`` and the ``[lsystem.parameters]`` of ``fitted``.

    ``fitted`` is the evaluation whose values are written (default: the best of the search).
    """
    target, best = result.target, fitted or result.best
    what = f"genotype {target.genotype}, mean of {target.n_ears} ears" if target.genotype else \
        f"{target.n_ears} spike{'s' if target.n_ears != 1 else ''}"
    integer = {p.name: p.integer for p in result.free.items}
    parameters = {**result.config.lsystem_parameters, **best.values}
    lines = [f"# spica fit: fitted to {Path(target.source).name} ({what})",
             f"# loss {best.loss:.4g} (start {result.start.loss:.4g}) after {len(result.evaluations)} evaluations, "
             f"seed {result.settings['seed']}",
             "# grow it with: spica grow --config fitted.toml", "",
             "[run]", f"seed = {result.config['run.seed']}", "",
             "[collisions]",
             "# awns take part in the collision response: without it a packed ear's awns cross glumes",
             "awns = true", "",
             "[lsystem.parameters]"]
    for name in sorted(parameters):
        bounds = next((p for p in result.free.items if p.name == name), None)
        note = f"  # fitted in [{bounds.low:g}, {bounds.high:g}], default {bounds.default:g}" if bounds else ""
        lines.append(f"{name} = {_value_text(parameters[name], integer.get(name, False))}{note}")
    return "\n".join(lines) + "\n"


def _json_safe(value: Any) -> Any:
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: _json_safe(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_json_safe(v) for v in value]
    if isinstance(value, np.generic):
        return value.item()
    return value


def _fit_record(result: FitResult, fitted: Evaluation, check: RunCheck, attempts: list[dict],
                timing: dict[str, float]) -> dict[str, Any]:
    target, best, start = result.target, result.best, result.start
    return _json_safe({
        "generator": GENERATOR, "version": __version__,
        "target": target.as_dict(),
        "objective": {"loss": "sum over terms of (error / scale)^2", "scales": dict(SCALES),
                      "weights": {k: 1.0 / s ** 2 for k, s in SCALES.items()},
                      "terms": sorted(best.terms)},
        "parameters": [{**p.as_dict(), "best": best.values[p.name], "fitted": fitted.values[p.name]}
                       for p in result.free.items],
        "settings": dict(result.settings), "stop": result.stop,
        "start": {"loss": start.loss, "values": dict(start.values), "terms": dict(start.terms),
                  "measurement": None if start.measurement is None else start.measurement.as_dict()},
        "best": {"index": best.index, "loss": best.loss, "values": dict(best.values), "terms": dict(best.terms),
                 "correlation": profile_correlation(best.measurement, target),
                 "measurement": best.measurement.as_dict(slices=True)},
        "fitted_run": {"folder": "fitted-run", "evaluation": fitted.index, "values": dict(fitted.values),
                       "search_loss": fitted.loss, "attempts": attempts, "loss": check.loss, "terms": check.terms,
                       "correlation": check.correlation, "relative_errors": check.errors(target),
                       "tolerances": TOLERANCES, "within": check.within(target),
                       "intersection_free": check.intersection_free, "intersections": check.intersections,
                       "morphology": [c.as_dict() for c in check.morphology],
                       "measurement": check.measurement.as_dict(slices=True)},
        "evaluations": [e.as_dict() for e in result.evaluations],
        # wall times vary between runs; everything above this key is the same for the same seed
        "timing": timing,
    })


def _last_counts(traits_csv: Path) -> tuple[int, int]:
    with traits_csv.open(newline="") as handle:
        rows = list(csv.DictReader(handle))
    last = rows[-1]
    return int(float(last["n_spikelets"] or 0)), int(float(last["n_grains"] or 0))


def _candidates(result: FitResult) -> list[Evaluation]:
    """Grown evaluations with distinct values, lowest loss first (the earliest of equal losses)."""
    ranked = sorted((e for e in result.evaluations if e.error is None and e.repeat_of is None),
                    key=lambda e: (e.loss, e.index))
    return ranked[:MAX_FULL_RUNS]


def _check_run(run_folder: Path, target: FitTarget, parameters: dict[str, float]) -> RunCheck:
    """The full run in ``run_folder``, grown with the model ``parameters`` (every one, as grown)."""
    from spica.commands.check import check_frames
    from spica.outputs.npz import read_ear_frames
    from spica.outputs.profile import profile_of_file

    npz = run_folder / "ear_frames.npz"
    spikelets, grains = _last_counts(run_folder / "traits.csv")
    measurement = measure_mesh(profile_of_file(npz), spikelets, grains)
    report = check_frames(npz)
    return RunCheck(measurement, loss(measurement, target), loss_terms(measurement, target),
                    profile_correlation(measurement, target), report.ok, "" if report.ok else report.format(),
                    morphology_checks(parameters, read_ear_frames(npz)))


def _mesh_run(path: Path):
    """A scanned mesh as a one-organ :class:`EarRun`, its first principal axis turned to +z (for renders)."""
    import trimesh

    from spica.run import EarRun

    mesh = trimesh.load(path, force="mesh", process=False)
    points = np.asarray(mesh.vertices, dtype=np.float64)
    centred = points - points.mean(axis=0)
    _, vectors = np.linalg.eigh(centred.T @ centred)
    axis = vectors[:, -1] if vectors[2, -1] >= 0 else -vectors[:, -1]
    helper = np.eye(3)[int(np.argmin(np.abs(axis)))]
    first = np.cross(axis, helper)
    first /= np.linalg.norm(first)
    rotation = np.stack([first, np.cross(axis, first), axis])
    vertices = (centred @ rotation.T)[None]
    return EarRun(vertices=vertices, faces=np.asarray(mesh.faces), vertex_organ=np.zeros(len(points), np.int32),
                  organ_type=np.array(["floret"]), organ_name=np.array(["floret.scan"]),
                  organ_parent=np.array([-1]), thermal_time=np.zeros(1), zadoks=np.array([92.0]),
                  present=np.ones((1, 1), bool), organ_colour=np.full((1, 1, 3), 0.45, np.float32))


def _plot(result: FitResult, check: RunCheck, left_png: Path, left_label: str, right_png: Path, path: Path) -> None:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.image import imread

    target = result.target
    figure = Figure(figsize=(15.0, 8.0), dpi=100, layout="constrained")
    FigureCanvasAgg(figure)
    grid = figure.add_gridspec(2, 3, width_ratios=[1.5, 1.0, 1.0])
    profile = figure.add_subplot(grid[0, 0])
    centres = (np.arange(len(target.bins)) + 0.5) / len(target.bins)
    label = f"measured ({target.genotype}, mean of {target.n_ears})" if target.genotype else "measured"
    profile.plot(centres, target.bins * target.bin_max_mm2, "o-", color="#303030", label=label)
    start = result.start.measurement
    if start is not None:
        profile.plot(start.u, start.area_mm2, color="#9a9a9a", lw=1.2, label="start (defaults)")
    fitted = check.measurement
    profile.plot(fitted.u, fitted.area_mm2, color="#4a7a2a", lw=2.0,
                 label=f"fitted (full run): r = {check.correlation:.3f}")
    profile.set_xlabel("relative position along the spike (0 base, 1 tip)")
    profile.set_ylabel("enclosed section (mm\N{SUPERSCRIPT TWO})")
    errors = check.errors(target)
    profile.set_title(f"length {fitted.length_mm:.1f} / {target.length_mm:.1f} mm ({100 * errors['length']:+.1f} %), "
                      f"largest section {fitted.max_section_mm2:.0f} / {target.max_section_mm2:.0f} mm\N{SUPERSCRIPT TWO} "
                      f"({100 * errors['max_section']:+.1f} %),\nvolume {fitted.volume_mm3:.0f} / "
                      f"{target.volume_mm3:.0f} mm\N{SUPERSCRIPT THREE} ({100 * errors['volume']:+.1f} %)", fontsize=10)
    profile.legend(fontsize=9)
    profile.grid(alpha=0.3)
    losses = figure.add_subplot(grid[1, 0])
    values = np.maximum(result.losses, 1e-6)
    failed = np.array([e.error is not None for e in result.evaluations])
    index = np.arange(len(values))
    losses.scatter(index[~failed], values[~failed], s=8, color="#9aa88a", label="evaluation")
    grown = np.where(failed, np.inf, values)
    losses.plot(index, np.minimum.accumulate(grown), color="#4a7a2a", lw=2, label="best so far")
    if failed.any() and (~failed).any():  # drawn at the top edge, not at their penalty loss
        top = 2.0 * values[~failed].max()
        losses.scatter(index[failed], np.full(int(failed.sum()), top), marker="x", s=14, color="#b04030",
                       label=f"cannot be grown ({int(failed.sum())})")
    losses.set_yscale("log")
    losses.set_xlabel("evaluation")
    losses.set_ylabel("loss")
    losses.legend(fontsize=9)
    losses.grid(alpha=0.3, which="both")
    for column, (png, caption) in enumerate(((left_png, left_label), (right_png, "fitted (full run, maturity)")),
                                            start=1):
        axes = figure.add_subplot(grid[:, column])
        axes.imshow(imread(png))
        axes.set_title(caption, fontsize=11)
        axes.axis("off")
    figure.savefig(path)


def _deadline(seconds: float) -> Callable[[str, float], None]:
    """A grow progress callback that stops the grow (:class:`~spica.errors.SpicaError`) after ``seconds``,
    or earlier, once its collision stage has run for a tenth of them, when that stage's pace so far
    puts the whole grow past ``seconds``. Contacts multiply as the grains fill, so the pace of the
    first frames tends to underestimate the rest: the early cut spares the wait for ears that the
    deadline would stop anyway."""
    import time

    start = time.perf_counter()
    stop = start + seconds
    since = done = None  # time and fraction of the collision stage's first report

    def check(stage: str, fraction: float) -> None:
        nonlocal since, done
        now = time.perf_counter()
        if now > stop:
            raise SpicaError(f"the full grow was still at its {stage} stage ({fraction:.0%}) after {seconds:g} s")
        if stage != "collisions":
            return
        if since is None:
            since, done = now, fraction
        spent = now - since
        if spent > seconds / 10 and fraction > done:
            projected = since - start + (1.0 - done) * spent / (fraction - done)
            if projected > seconds:
                raise SpicaError(f"the full grow was set to take about {projected:.0f} s, more than {seconds:g} s "
                                 f"(its collisions stage at {fraction:.0%} after {spent:.0f} s)")

    return check


def write_fit_outputs(result: FitResult, out_dir: str | PathLike, *,
                      progress: Callable[[str], None] | None = None, frames: int | None = None,
                      quality: str | None = None,
                      full_run_seconds: float = FULL_RUN_SECONDS) -> tuple[Path, RunCheck, Evaluation]:
    """Write ``fitted.toml``, the full run, ``fit.json`` and ``fit.png`` into ``out_dir`` atomically.

    The full run grows the best candidate; when it is not intersection-free, cannot be grown at
    all (organs that cannot be freed at heading: the evaluations see only the mature ear) or is
    still growing after ``full_run_seconds`` (or set to take longer, see :func:`_deadline`), the next best (up to :data:`MAX_FULL_RUNS` in all) until one is, and that one is ``fitted.toml``.
    If none is intersection-free, the last one that grew is kept (``fit.json`` says so); if none
    grew, :class:`~spica.errors.SpicaError`.

    Parameters
    ----------
    result : FitResult
    out_dir : path
    progress : callable (step) -> None, optional
    frames, quality : optional
        Of the full run (default: the configuration's, 100 frames at normal quality). Only tests
        make it shorter.
    full_run_seconds : float
        Time a full run may take (:data:`FULL_RUN_SECONDS`).

    Returns
    -------
    folder : Path
    check : RunCheck
        The full run against the target.
    fitted : Evaluation
        The candidate in ``fitted.toml`` and ``fitted-run/``.
    """
    import time

    from spica.commands.grow import grow_command
    from spica.outputs.renders import render_views
    from spica.outputs.npz import read_ear_frames

    report = progress or (lambda step: None)
    target_folder = fit_output_folder(out_dir)
    temporary = staging_folder(target_folder)
    timing: dict[str, float] = {"search": result.seconds, "evaluations": len(result.evaluations),
                                "evaluations_per_second": len(result.evaluations) / max(result.seconds, 1e-9)}
    try:
        # the best candidate whose full run is intersection-free
        attempts: list[dict] = []
        started = time.perf_counter()
        chosen: tuple[Evaluation, RunCheck] | None = None  # the last candidate that grew
        for candidate in _candidates(result):
            report("fitted-run")
            trial, trial_toml = temporary / "candidate-run", temporary / "candidate.toml"
            shutil.rmtree(trial, ignore_errors=True)
            trial_toml.write_text(fitted_toml(result, candidate), encoding="utf-8")
            try:
                grow_command(config=str(trial_toml), out=str(trial), frames=frames, quality=quality,
                             progress=_deadline(full_run_seconds))
            except SpicaError as error:  # organs that cannot be freed at heading, too slow: try the next candidate
                attempts.append({"evaluation": candidate.index, "search_loss": candidate.loss, "loss": None,
                                 "intersection_free": False, "error": str(error).splitlines()[0]})
                continue
            report("check")
            check = _check_run(trial, result.target,
                               {**model_defaults(), **result.config.lsystem_parameters, **candidate.values})
            attempts.append({"evaluation": candidate.index, "search_loss": candidate.loss, "loss": check.loss,
                             "intersection_free": check.intersection_free})
            shutil.rmtree(temporary / "fitted-run", ignore_errors=True)
            trial.rename(temporary / "fitted-run")
            trial_toml.replace(temporary / "fitted.toml")
            chosen = candidate, check
            if check.intersection_free:
                break
        shutil.rmtree(temporary / "candidate-run", ignore_errors=True)  # a last candidate that failed
        (temporary / "candidate.toml").unlink(missing_ok=True)
        if chosen is None:
            raise SpicaError(f"none of the {len(attempts)} best candidates grows in full: {attempts[0]['error']}")
        fitted, check = chosen
        timing["fitted_run"] = time.perf_counter() - started
        report("fit.png")
        started = time.perf_counter()
        pieces = Path(tempfile.mkdtemp(prefix="renders-", dir=temporary))
        if result.target.kind == "mesh" and Path(result.target.source).suffix.lower() != ".npz":
            left_run, left_label = _mesh_run(Path(result.target.source)), "measured (the scanned mesh)"
        elif result.target.kind == "mesh":
            left_run, left_label = read_ear_frames(result.target.source), "measured (the target run)"
        else:
            from spica.pipeline.ear import grow_mature

            left_run = grow_mature(result.config.with_lsystem_parameters(result.start.values))
            left_label = "start: the default ear (a table target has no geometry)"
        fitted_run = read_ear_frames(temporary / "fitted-run" / "ear_frames.npz")
        size = (600, 900)
        render_views(left_run, [(left_run.n_frames - 1, "front", pieces / "left.png", "")], size=size)
        render_views(fitted_run, [(fitted_run.n_frames - 1, "front", pieces / "right.png", "")], size=size)
        _plot(result, check, pieces / "left.png", left_label, pieces / "right.png", temporary / "fit.png")
        shutil.rmtree(pieces)
        timing["plot"] = time.perf_counter() - started
        (temporary / "fit.json").write_text(json.dumps(_fit_record(result, fitted, check, attempts, timing),
                                                       indent=1) + "\n",
                                            encoding="utf-8")
        swap_folder(temporary, target_folder)
    except BaseException:
        shutil.rmtree(temporary, ignore_errors=True)
        raise
    return target_folder, check, fitted


@dataclass(frozen=True)
class FitReport:
    """What ``spica fit`` made: the folder, the search and the full run's check."""

    out: Path
    result: FitResult
    check: RunCheck
    cluster: dict
    fitted: Evaluation


def fit_command(target: str | None, *, out: str, reference: str | None = None, genotype: str | None = None,
                budget: int = DEFAULT_BUDGET, workers: int | None = None, scheduler: str | None = None,
                parameters: str | None = None, seed: int = 0, spikelets: int | None = None, grains: int | None = None,
                progress: Callable[[int, int, float], None] | None = None,
                step: Callable[[str], None] | None = None, cluster: Callable[[dict], None] | None = None,
                run_frames: int | None = None, run_quality: str | None = None) -> FitReport:
    """Fit the ear to ``target`` (a file) or to an accession of the ``reference`` spikes, and write ``out``.

    See the module's text for what is written; exactly one of ``target`` and ``reference``
    is given (``genotype`` picks the accession).

    Every input is checked before the cluster starts. ``progress(done, budget, best)`` follows
    the evaluations, ``step(name)`` the final steps, ``cluster(description)`` is called once
    the client is up. ``run_frames``/``run_quality`` shorten the full run (tests only).
    """
    from spica.batch.cluster import cluster_description, open_client

    if isinstance(budget, bool) or not isinstance(budget, int) or budget < 2:
        raise InputError(f"expected a whole number of evaluations of at least 2, got {budget!r}", parameter="--budget")
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise InputError(f"expected a non-negative whole number, got {seed!r}", parameter="--seed")
    if (target is None) == (reference is None):
        raise InputError("expected a TARGET file or --reference NAME" if target is None else
                         "expected a TARGET file or --reference NAME, not both", parameter="TARGET")
    fit_output_folder(out)
    if reference is not None:
        goal = reference_target(reference, genotype, spikelets=spikelets, grains=grains)
    else:
        goal = read_target(target, genotype=genotype, spikelets=spikelets, grains=grains)
    free = free_parameters(parse_parameter_list(parameters) if parameters is not None else None)
    with open_client(scheduler, workers) as client:
        description = cluster_description(client)
        if cluster is not None:
            cluster(description)
        result = fit_parameters(goal, free, budget=budget, seed=seed, client=client, progress=progress)
    folder, check, fitted = write_fit_outputs(result, out, progress=step, frames=run_frames, quality=run_quality)
    return FitReport(folder, result, check, description, fitted)
