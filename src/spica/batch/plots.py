"""Plot sweeps: a design whose runs are plots (``spica plot``), checked before any run, and the task a worker runs.

A design names a plot configuration with the column :data:`PLOT_CONFIG_COLUMN` (``plot_config``): in a
CSV a column (each run may name its own file), in a TOML design a ``[fixed]`` value::

    [sample]
    method = "grid"
    n = 2

    [sample.parameters]
    plants.density = [200, 400]

    [fixed]
    plot_config = "small-plot.toml"   # relative to the design's folder; "" is the default square metre

Why a column rather than a new top-level key: a design is a table of columns and nothing else (the
CSV has no other place, ``[fixed]`` is how a TOML design gives every run one value), so the plot
file is recorded, typed and reported like every other design value (``summary.csv``,
``batch.json``), and a CSV can compare plots of different files. It is named ``plot_config``, not
``plot``, because ``plot.width`` and the other keys of the plot's ``[plot]`` section are columns too.

The other columns of a plot design: ``name``, ``seed`` (the stand's seed, as ``spica plot --seed``; it
wins over ``plot.seed``), ``outputs.render`` (true: write the plot's renders; plots are costly, so a
plot design writes none unless it asks) and any dotted key of the plot configuration as ``spica plot
--set`` takes it (``plants.density``, ``plot.row_spacing``, ``culms.ear_spread.SPIKELETS``,
``genotypes.<name>.config``, whose file is relative to the design's folder). :func:`plan_plot_runs`
checks every run's configuration whole (``spica.canopy.config``), each genotype's ear configuration
and the ``culms.ear_spread`` names against its model, before any run starts.

How a plot batch uses the cluster: each plot is one task, grown whole in one worker, its distinct
ears one after another there (:func:`spica.plots.grow_plot` with ``in_process=True``). The placement
of a plot's culms is most of its cost and runs in one process, so the parallelism that pays in a
sweep is across plots; a worker holds one plot at a time (its memory is one plot's); no task waits
on tasks queued behind other plots; and a worker that dies loses one plot, which the scheduler
gives to another worker. A sweep of fewer plots than workers leaves workers idle while the ears
grow: grow a single plot with ``spica plot``, which spreads its ears over the cluster.

:func:`run_plot_task` writes what ``spica plot`` writes into ``DIR/runs/<name>/`` (the folder swapped
into place whole), with the run's ``batch`` record in its ``run.json`` (:func:`is_plot_complete`);
:func:`plot_figures` reads a run folder's per-run figures for ``summary.csv``.
"""

from __future__ import annotations

import copy
import json
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Mapping

from spica.batch.design import Design, DesignRun
from spica.errors import InputError, did_you_mean

__all__ = ["PLOT_CONFIG_COLUMN", "PLOT_COLUMNS", "PlotTask", "PlotResult", "is_plot_design", "plan_plot_runs",
           "run_plot_task", "is_plot_complete", "plot_figures"]

#: the design column naming a plot configuration file: its presence makes every run a plot
PLOT_CONFIG_COLUMN = "plot_config"
#: plot design columns that are no plot configuration key
_RUN_COLUMNS = (PLOT_CONFIG_COLUMN, "seed", "outputs.render")
#: grower stages timed in a plot's run.json, then the writing
_TIMED = ("stand", "ears", "culms", "timing", "placement")
#: per-run figures of a plot in summary.csv (after the design columns, status, error, seconds, resumed)
PLOT_COLUMNS = ("plants", "culms", "ears", "culms_sown", "tillers_crowded_out", "main_stems_crowded_out",
                "distinct_ears", "culm_shapes",
                "area_m2", "plants_per_m2", "ears_per_m2", "placement_tests", "culms_turned", "blades_turned",
                "blades_shed", "blades_dropped", "flag_leaves_dropped", *(f"seconds_{stage}" for stage in _TIMED),
                "seconds_writing")


@dataclass(frozen=True)
class PlotTask:
    """What one worker needs for one plot (picklable).

    Attributes
    ----------
    name : str
    config : PlotConfig
        The run's plot configuration, checked.
    seed : int or None
        Seed of the stand (None: ``plot.seed``).
    frames : int
    quality : str
    render : bool
        Write the plot's renders.
    folder : str
        Absolute run folder ``DIR/runs/<name>``.
    record : dict
        The ``batch`` entry of the run's ``run.json``: name, values, plot file, resolved configuration,
        seed, frames, quality, render.
    """

    name: str
    config: Any
    seed: int | None
    frames: int
    quality: str
    render: bool
    folder: str
    record: Mapping[str, Any]


@dataclass(frozen=True)
class PlotResult:
    """What a worker sends back: the run's files and its :data:`PLOT_COLUMNS` figures."""

    name: str
    files: tuple[str, ...]
    figures: Mapping[str, Any]


def is_plot_design(design: Design) -> bool:
    """Whether the runs of ``design`` are plots (it has a :data:`PLOT_CONFIG_COLUMN` column)."""
    return PLOT_CONFIG_COLUMN in design.columns


def _plot_keys() -> list[str]:
    from spica.canopy.config import SETTINGS_BY_KEY

    return [f"{section}.{key}" for section, key in SETTINGS_BY_KEY]


def _is_plot_key(column: str, known: list[str]) -> bool:
    parts = column.split(".")
    if column in known:
        return True
    if len(parts) == 3 and parts[:2] == ["culms", "ear_spread"] and parts[2]:
        return True
    return len(parts) == 3 and parts[0] == "genotypes" and parts[1] != "" and parts[2] in ("config", "share")


def _set(data: dict, column: str, value: Any) -> None:
    parts = column.split(".")
    table = data
    for part in parts[:-1]:
        table = table.setdefault(part, {})
    table[parts[-1]] = value


def plan_plot_runs(design: Design, out: str | Path, *, frames: int | None = None, quality: str | None = None,
                   render: bool = True) -> list[PlotTask]:
    """Check every plot run of ``design`` and make its task; nothing runs.

    Parameters
    ----------
    design : Design
        A plot design (:func:`is_plot_design`).
    out : str or Path
        The batch folder; run ``name`` writes ``out/runs/name``.
    frames, quality : optional
        Frames (default 100) and quality (default normal) of every plot, as ``spica plot`` takes them.
    render : bool, default: True
        False: no renders even where the design asks for them (``--no-render``).

    Raises
    ------
    InputError
        Naming the design file, line and column: a column that is no plot key (with a did-you-mean),
        a value the plot configuration refuses, a plot or genotype file that cannot be read; or
        naming the plot file, line and key of a bad plot file.
    """
    from spica.canopy.config import load_plot_config, plot_config_from_mapping
    from spica.config import parse_toml
    from spica.meshing.presets import QUALITIES
    from spica.plots.grower import ear_settings

    out = Path(out).expanduser().resolve()
    folder = Path(design.path).resolve().parent if design.path else Path.cwd()
    frames = 100 if frames is None else frames
    quality = quality or "normal"
    if isinstance(frames, bool) or not isinstance(frames, int) or not 2 <= frames <= 2000:
        raise InputError(f"expected a whole number of frames from 2 to 2000, got {frames!r}", parameter="--frames")
    if quality not in QUALITIES:
        raise InputError(f"expected one of {', '.join(QUALITIES)}, got {quality!r}", parameter="--quality")
    known = _plot_keys()

    def fail(message: str, run: DesignRun | None, column: str | None) -> InputError:
        return InputError(message, path=design.path, line=design.line_of(run, column), parameter=column)

    for column in design.columns:
        if column not in _RUN_COLUMNS and not _is_plot_key(column, known):
            raise fail(f"unknown plot configuration key{did_you_mean(column, [*_RUN_COLUMNS, *known])} (a plot "
                       f"design sets the keys of `spica config --plot`; an ear's parameters come from its genotype's "
                       f"configuration file or culms.ear_spread)", None, column)

    files: dict[str, tuple[dict, Any]] = {}  # plot file -> (its parsed mapping, its checked configuration)

    def plot_file(value: Any, run: DesignRun) -> str:
        if not isinstance(value, str):
            raise fail(f"expected a plot configuration file name (\"\" for the default plot), got {value!r}", run,
                       PLOT_CONFIG_COLUMN)
        if not value:
            return ""
        path = Path(value).expanduser()
        path = (path if path.is_absolute() else folder / path).resolve()
        if not path.is_file():
            raise fail(f"no such plot configuration file: {path}", run, PLOT_CONFIG_COLUMN)
        return str(path)

    checked_genotypes: set[str] = set()
    tasks: list[PlotTask] = []
    for run in design.runs:
        values = dict(run.values)
        path = plot_file(values.get(PLOT_CONFIG_COLUMN, ""), run)
        if path not in files:
            if path:
                # the file on its own first: a bad file is named with its own line and key
                checked = load_plot_config(path)
                files[path] = (parse_toml(Path(path).read_text(encoding="utf-8"), path), checked)
            else:
                files[path] = ({}, load_plot_config(None))
        data = copy.deepcopy(files[path][0])
        seed = values.get("seed")
        if seed is not None and (isinstance(seed, bool) or not isinstance(seed, int) or seed < 0):
            raise fail(f"expected a whole number >= 0, got {seed!r}", run, "seed")
        run_render = values.get("outputs.render", False)
        if not isinstance(run_render, bool):
            raise fail(f"expected true or false, got {run_render!r}", run, "outputs.render")
        for column, value in values.items():
            if column in _RUN_COLUMNS:
                continue
            if column.startswith("genotypes.") and column.endswith(".config") and isinstance(value, str) and value:
                genotype = Path(value).expanduser()
                genotype = (genotype if genotype.is_absolute() else folder / genotype).resolve()
                if not genotype.is_file():
                    raise fail(f"no such ear configuration file: {genotype}", run, column)
                value = str(genotype)
            try:
                _set(data, column, value)
            except (AttributeError, TypeError):  # a key below a value, e.g. plot.width.x
                raise fail("expected a key of the plot configuration (its table holds a value)", run, column) from None
        try:
            config = plot_config_from_mapping(data, path=path or None)
        except InputError as error:
            parameter = error.parameter or ""
            if parameter in values:
                raise fail(error.message, run, parameter) from None
            # a contradiction with a key the design does not set: the run's line, the key named
            raise InputError(f"{error.message} (with the values of run {run.name})", path=design.path,
                             line=run.line, parameter=parameter or None) from None
        # each genotype's ear configuration, and the ear_spread names against its model
        record_config = config.as_dict()
        key = json.dumps([path, record_config], sort_keys=True)
        if key not in checked_genotypes:
            checked_genotypes.add(key)
            for g in range(len(config.genotypes)):
                try:
                    ear_settings(config, g, 0, 2, "draft", {name: 1.0 for name in config.ear_spread})
                except InputError as error:
                    own = f"genotypes.{config.genotypes[g].name}.config"
                    column = next((c for c in (error.parameter, own) if c in values), None)
                    if column is None:  # from the plot file itself
                        raise InputError(error.message, path=error.path or path or design.path, line=error.line,
                                         parameter=error.parameter) from None
                    where = ""
                    if error.path and column != error.parameter:  # in the genotype's file
                        where = f" ({Path(error.path).name}" + (f", line {error.line})" if error.line else ")")
                    raise fail(f"{error.message}{where}", run, column) from None
        record = {"name": run.name, "values": dict(run.values), "plot_config": path, "config": record_config,
                  "seed": seed, "frames": frames, "quality": quality, "render": bool(render and run_render)}
        tasks.append(PlotTask(run.name, config, seed, frames, quality, bool(render and run_render),
                              str(out / "runs" / run.name), record))
    return tasks


def plot_figures(folder: str | Path) -> dict[str, Any]:
    """The :data:`PLOT_COLUMNS` figures of a plot run folder, from its ``run.json``.

    Counts are whole numbers; ``area_m2`` is the plot's width times its length; ``plants_per_m2``
    and ``ears_per_m2`` are the grown plot's (a grid plot rounds ``plants.density * area`` to whole
    plants); seconds are the grower's stages and the writing, rounded to milliseconds.
    """
    manifest = json.loads((Path(folder) / "run.json").read_text(encoding="utf-8"))
    counts, placement = manifest.get("counts", {}), manifest.get("placement", {})
    plot = manifest.get("config", {}).get("plot", {})
    area = float(plot["width"]) * float(plot["length"])
    timings = manifest.get("timings", {})
    figures: dict[str, Any] = {name: int(counts[name]) for name in
                               ("plants", "culms", "ears", "culms_sown", "distinct_ears", "culm_shapes")}
    for name in ("tillers_crowded_out", "main_stems_crowded_out"):
        figures[name] = int(placement.get(name, 0))
    figures.update(area_m2=round(area, 9), plants_per_m2=round(counts["plants"] / area, 6),
                   ears_per_m2=round(counts["ears"] / area, 6))
    figures["placement_tests"] = int(placement.get("tests", 0))
    for name in ("culms_turned", "blades_turned", "blades_shed", "blades_dropped", "flag_leaves_dropped"):
        figures[name] = int(placement.get(name, 0))
    for stage in _TIMED:
        seconds = timings.get("run", {}).get(stage)
        figures[f"seconds_{stage}"] = None if seconds is None else round(float(seconds), 3)
    figures["seconds_writing"] = round(float(sum(timings.get("writing", {}).values())), 3)
    return {name: figures[name] for name in PLOT_COLUMNS}


def is_plot_complete(task: PlotTask) -> bool:
    """Whether ``task.folder`` holds this very plot, finished: its ``run.json`` has the task's ``batch``
    record and every file and folder it lists exists."""
    folder = Path(task.folder)
    try:
        manifest = json.loads((folder / "run.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return False
    if not isinstance(manifest, dict) or manifest.get("generator") != "spica" or manifest.get("kind") != "plot":
        return False
    if manifest.get("batch") != json.loads(json.dumps(dict(task.record))):
        return False
    return all((folder / name).is_file() or (folder / name).is_dir() for name in manifest.get("files", ()))


def run_plot_task(task: PlotTask) -> PlotResult:
    """Grow one plot in this process and write its folder as ``spica plot`` does (runs in a Dask worker).

    Raises
    ------
    SpicaError
        The plot cannot be grown or written; :func:`spica.batch.cluster.map_completed` turns it into
        the run's one-line error.
    """
    from spica.outputs.plot_files import write_plot_outputs
    from spica.plots.grower import grow_plot

    run = grow_plot(task.config, seed=task.seed, frames=task.frames, quality=task.quality, in_process=True)
    run = replace(run, metadata={**run.metadata, "batch": dict(task.record)})
    folder, files = write_plot_outputs(run, task.folder, render=task.render)
    return PlotResult(task.name, files, plot_figures(folder))
