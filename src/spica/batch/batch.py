"""Run a design on Dask and gather it: ``DIR/runs/<name>/``, ``traits.parquet``, ``summary.csv``, ``batch.json``.

:func:`run_design` checks the whole design first (:func:`spica.batch.runs.plan_runs`), skips the
runs whose folder is already complete (resume), sends the rest to the cluster
(:func:`spica.batch.cluster.map_completed`), and writes the batch tables atomically at the end
(``batch.json`` also while it runs). One batch at a time per folder: at its start and end a
batch removes the hidden ``.<name>.partial-*`` folders a killed worker may have left.

Folder layout::

    DIR/runs/<name>/      the files of ``spica grow`` (or the --outputs subset), run.json last
    DIR/traits.parquet    one row per run and frame: name, design columns, traits.csv columns
    DIR/summary.csv       one row per run: name, design columns, status, error, seconds,
                          resumed, the mature (last-frame) traits, then the mature ear's
                          profile figures (length, largest section, volume, peak position,
                          the 20-bin profile p00..p19: what ``spica profile`` measures)
    DIR/batch.json        design, options, versions, cluster, each run's status/error/time

A plot design (:mod:`spica.batch.plots`: it names a ``plot_config``) runs plots instead of ears::

    DIR/runs/<name>/      the files of ``spica plot`` (no renders unless the design asks), run.json last
    DIR/traits.parquet    one row per run, culm and frame: name, design columns, plot_traits.parquet columns
    DIR/summary.csv       one row per run: name, design columns, status, error, seconds, resumed, then
                          the plot's figures (:data:`spica.batch.plots.PLOT_COLUMNS`: plants, culms,
                          ears, tillers crowded out, per m2, placement tests and turns, stage seconds)
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import math
import platform
import re
import shutil
import time
from dataclasses import dataclass
from datetime import datetime, timezone
from os import PathLike
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

from spica.atomic import write_atomic
from spica.batch.cluster import cluster_description, map_completed, open_client
from spica.batch.design import Design, read_design
from spica.batch.plots import (PLOT_COLUMNS, PlotResult, is_plot_complete, is_plot_design, plan_plot_runs,
                               plot_figures, run_plot_task)
from spica.batch.runs import (PROFILE_COLUMNS, RunResult, RunTask, is_complete, mature_profile, parse_outputs,
                              plan_runs, run_task)
from spica.errors import InputError, SpicaError

__all__ = ["run_design", "BatchProgress", "batch_folder", "BATCH_KIND", "SUMMARY_FIXED_COLUMNS"]

BATCH_KIND = "batch"
#: summary.csv columns between the design columns and the mature traits
SUMMARY_FIXED_COLUMNS = ("status", "error", "seconds", "resumed")
_INTEGER = re.compile(r"[+-]?\d+")


@dataclass(frozen=True)
class BatchProgress:
    """The state of a batch, given to the ``progress`` callback after every change.

    Attributes
    ----------
    total : int
        Runs in the design.
    done, failed : int
        Runs finished well (resumed ones included) and runs that failed.
    resumed : int
        Runs found complete from an earlier batch (counted in ``done``).
    running : int
        Runs being computed now (at most the cluster's threads).
    cluster : dict or None
        :func:`spica.batch.cluster.cluster_description` once the cluster is up.
    last : str or None
        Name of the run that just finished.
    """

    total: int
    done: int
    failed: int
    resumed: int
    running: int
    cluster: Mapping[str, Any] | None = None
    last: str | None = None


def batch_folder(out: str | PathLike) -> Path:
    """The absolute batch folder, checked: new, empty, or an earlier spica batch.

    Raises
    ------
    InputError
        ``out`` is a file, the current folder, or a folder with other content.
    """
    target = Path(out).expanduser().resolve()
    here = Path.cwd().resolve()
    if target == here or target in here.parents:
        raise InputError("is the current folder or contains it; choose a folder inside it", path=target,
                         parameter="--out")
    if target.exists():
        if not target.is_dir():
            raise InputError("exists and is not a folder", path=target, parameter="--out")
        if any(target.iterdir()):
            try:
                record = json.loads((target / "batch.json").read_text(encoding="utf-8"))
                ours = record.get("generator") == "spica" and record.get("kind") == BATCH_KIND
            except (OSError, ValueError, AttributeError):
                ours = False
            if not ours:
                raise InputError("exists and is not a spica batch folder (no spica batch.json); choose "
                                 "another or empty it", path=target, parameter="--out")
    return target


def _remove_partials(runs: Path) -> None:
    """Remove what an interrupted writer left: hidden ``.<name>.partial-*`` / ``.previous-*`` folders."""
    for entry in runs.glob(".*"):
        if re.search(r"\.(partial|previous)-[0-9a-f]{8}$", entry.name) and entry.is_dir():
            shutil.rmtree(entry, ignore_errors=True)


def _versions() -> dict[str, str]:
    from importlib.metadata import PackageNotFoundError, version

    from spica._version import __version__

    out = {"spica": __version__, "python": platform.python_version()}
    for package in ("numpy", "scipy", "numba", "dask", "distributed", "pyarrow"):
        try:
            out[package] = version(package)
        except PackageNotFoundError:
            pass
    return out


def _parse_traits(text: str) -> tuple[list[str], list[list[str]]]:
    rows = list(csv.reader(io.StringIO(text, newline="")))
    return rows[0], [row for row in rows[1:] if row]


def _design_cell(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def _design_array(values: Sequence[Any]):
    """A typed pyarrow column of design values: int64, float64 or string (None: null)."""
    import pyarrow as pa

    present = [v for v in values if v is not None]
    if present and all(isinstance(v, bool) for v in present):
        return pa.array(values, type=pa.bool_())
    if present and all(isinstance(v, int) and not isinstance(v, bool) for v in present):
        return pa.array(values, type=pa.int64())
    if present and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in present):
        return pa.array([None if v is None else float(v) for v in values], type=pa.float64())
    return pa.array([None if v is None else _design_cell(v) for v in values], type=pa.string())


def _cell_array(cells: Sequence[str | None]):
    """A typed pyarrow column from CSV cells: int64 if all whole, float64 if all numbers, else string."""
    import pyarrow as pa

    present = [c for c in cells if c not in (None, "")]
    values = [None if c in (None, "") else c for c in cells]
    if present and all(_INTEGER.fullmatch(c) for c in present):
        return pa.array([None if v is None else int(v) for v in values], type=pa.int64())
    try:
        numbers = [None if v is None else float(v) for v in values]
    except ValueError:
        return pa.array(values, type=pa.string())
    return pa.array(numbers, type=pa.float64())


def _profile_from_folder(folder: Path) -> dict[str, float] | None:
    """Profile figures of a complete run folder whose batch record is lost (None without its npz)."""
    from spica.outputs.npz import read_ear_frames

    path = folder / "ear_frames.npz"
    if not path.is_file():
        return None
    run = read_ear_frames(path)
    return mature_profile(run.vertices, run.faces, run.vertex_organ, run.organ_type, run.present)


class _Batch:
    """The bookkeeping of one batch: statuses, traits texts, the three tables."""

    def __init__(self, design: Design, folder: Path, tasks: list, options: dict[str, Any], plots: bool = False):
        self.design, self.folder, self.tasks, self.options, self.plots = design, folder, tasks, options, plots
        figures = "figures" if plots else "profile"  # a plot's PLOT_COLUMNS, an ear's profile
        self.records: dict[str, dict[str, Any]] = {
            task.name: {"name": task.name, "values": dict(run.values), "status": "pending", "error": None,
                        "seconds": None, "worker": None, "resumed": False, figures: None}
            for task, run in zip(tasks, design.runs)}
        self.traits: dict[str, str] = {}
        self.cluster: dict[str, Any] | None = None
        self.started = datetime.now(timezone.utc)
        self.clock = time.perf_counter()
        self.last_written = 0.0

    def previous_records(self) -> dict[str, dict[str, Any]]:
        try:
            record = json.loads((self.folder / "batch.json").read_text(encoding="utf-8"))
            return {run["name"]: run for run in record.get("runs", []) if isinstance(run, dict) and "name" in run}
        except (OSError, ValueError, TypeError, KeyError):
            return {}

    def counts(self) -> dict[str, int]:
        statuses = [r["status"] for r in self.records.values()]
        return {"ok": statuses.count("ok"), "failed": statuses.count("failed"),
                "pending": statuses.count("pending"),
                "resumed": sum(r["resumed"] for r in self.records.values())}

    # ---------------------------------------------------------------- tables

    def _design_columns(self) -> list[str]:
        return list(self.design.columns)

    def traits_table(self):
        import pyarrow as pa

        if self.plots:
            return self._plot_traits_table()
        columns = self._design_columns()
        header: list[str] = []
        rows: list[tuple[str, list[str], list[str]]] = []
        for task in self.tasks:
            text = self.traits.get(task.name)
            if text is None or self.records[task.name]["status"] != "ok":
                continue
            names, cells = _parse_traits(text)
            header.extend(n for n in names if n not in header)
            rows.extend((task.name, names, row) for row in cells)
        values = {run.name: run.values for run in self.design.runs}
        data = {"name": pa.array([name for name, _, _ in rows], type=pa.string())}
        for column in columns:
            data[column] = _design_array([values[name].get(column) for name, _, _ in rows])
        for trait in header:
            if trait in data:
                continue
            data[trait] = _cell_array([dict(zip(names, row)).get(trait) for _, names, row in rows])
        return pa.table(data)

    def _plot_traits_table(self):
        """Every ok plot's ``plot_traits.parquet`` (read from its folder), after its name and design values."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        columns = self._design_columns()
        tables, names = [], []
        for task in self.tasks:
            if self.records[task.name]["status"] == "ok":
                tables.append(pq.read_table(Path(task.folder) / "plot_traits.parquet"))
                names += [task.name] * tables[-1].num_rows
        values = {run.name: run.values for run in self.design.runs}
        data = {"name": pa.array(names, type=pa.string())}
        for column in columns:
            data[column] = _design_array([values[name].get(column) for name in names])
        if tables:
            traits = pa.concat_tables(tables)
            data.update({trait: traits.column(trait) for trait in traits.column_names if trait not in data})
        return pa.table(data)

    def summary_rows(self) -> tuple[list[str], list[dict[str, Any]]]:
        """Header and rows (design values typed; traits as their CSV text) of summary.csv."""
        columns = self._design_columns()
        if self.plots:
            rows = []
            for task in self.tasks:
                record = self.records[task.name]
                figures = (record["figures"] if record["status"] == "ok" else None) or {}
                rows.append({"name": task.name, **{c: record["values"].get(c) for c in columns},
                             "status": record["status"], "error": record["error"], "seconds": record["seconds"],
                             "resumed": record["resumed"], **{name: figures.get(name) for name in PLOT_COLUMNS}})
            return ["name", *columns, *SUMMARY_FIXED_COLUMNS, *PLOT_COLUMNS], rows
        mature_header: list[str] = []
        mature: dict[str, dict[str, str]] = {}
        for task in self.tasks:
            text = self.traits.get(task.name)
            if text is None or self.records[task.name]["status"] != "ok":
                continue
            names, cells = _parse_traits(text)
            if cells:
                mature[task.name] = dict(zip(names, cells[-1]))
                mature_header.extend(n for n in names if n not in mature_header and n != "frame")
        header = ["name", *columns, *SUMMARY_FIXED_COLUMNS,
                  *[t for t in mature_header if t not in columns and t != "name"], *PROFILE_COLUMNS]
        rows = []
        for task in self.tasks:
            record = self.records[task.name]
            row: dict[str, Any] = {"name": task.name}
            row.update({c: record["values"].get(c) for c in columns})
            row.update(status=record["status"], error=record["error"], seconds=record["seconds"],
                       resumed=record["resumed"])
            for trait in header[len(columns) + 1 + len(SUMMARY_FIXED_COLUMNS):-len(PROFILE_COLUMNS)]:
                row[trait] = mature.get(task.name, {}).get(trait)
            profile = record["profile"] if record["status"] == "ok" else None
            row.update({name: (profile or {}).get(name) for name in PROFILE_COLUMNS})
            rows.append(row)
        return header, rows

    def summary_csv(self) -> str:
        header, rows = self.summary_rows()
        buffer = io.StringIO()
        writer = csv.writer(buffer, lineterminator="\n")
        writer.writerow(header)
        for row in rows:
            cells = []
            for column in header:
                value = row[column]
                if column == "seconds":
                    cells.append("" if value is None else f"{value:.3f}")
                elif column in PROFILE_COLUMNS and not self.plots:
                    cells.append("" if value is None else f"{value:.4f}")
                elif column == "resumed":
                    cells.append("true" if value else "false")
                else:
                    cells.append(_design_cell(value))
            writer.writerow(cells)
        return buffer.getvalue()

    def summary_table(self):
        import pyarrow as pa

        header, rows = self.summary_rows()
        columns = set(self._design_columns())
        data = {}
        for column in header:
            values = [row[column] for row in rows]
            if column in columns:
                data[column] = _design_array(values)
            elif column in ("name", "status", "error"):
                data[column] = pa.array(values, type=pa.string())
            elif column == "seconds":
                data[column] = pa.array(values, type=pa.float64())
            elif column == "resumed":
                data[column] = pa.array(values, type=pa.bool_())
            elif column in PROFILE_COLUMNS and not self.plots:
                data[column] = pa.array(values, type=pa.float64())
            elif column in PLOT_COLUMNS and self.plots:
                data[column] = (pa.array(values, type=pa.float64()) if column.startswith("seconds_")
                                or column.endswith("_m2") else pa.array(values, type=pa.int64()))
            else:
                data[column] = _cell_array(values)
        return pa.table(data)

    def manifest(self, finished: bool) -> dict[str, Any]:
        from spica.outputs.manifest import GENERATOR

        design = self.design
        return {
            "generator": GENERATOR, "kind": BATCH_KIND, "runs_of": "plot" if self.plots else "ear",
            "versions": _versions(),
            "design": {"path": design.path, "kind": design.kind, "columns": list(design.columns),
                       "runs": len(design.runs), "sample": design.sample},
            "options": self.options, "cluster": self.cluster,
            "started": self.started.isoformat(timespec="seconds"),
            "finished": datetime.now(timezone.utc).isoformat(timespec="seconds") if finished else None,
            "seconds": round(time.perf_counter() - self.clock, 3),
            "counts": self.counts(),
            "runs": [self.records[task.name] for task in self.tasks],
        }

    def write_manifest(self, finished: bool = False) -> None:
        text = json.dumps(self.manifest(finished), indent=2, allow_nan=False) + "\n"
        write_atomic(self.folder / "batch.json", text.encode())
        self.last_written = time.perf_counter()

    def write_tables(self) -> None:
        import pyarrow.parquet as pq

        sink = io.BytesIO()
        pq.write_table(self.traits_table(), sink)
        write_atomic(self.folder / "traits.parquet", sink.getvalue())
        write_atomic(self.folder / "summary.csv", self.summary_csv().encode())


def run_design(design: str | PathLike | Design | Sequence[Mapping[str, Any]], out: str | PathLike, *,
               client: Any = None, scheduler: str | None = None, workers: int | None = None,
               frames: int | None = None, quality: str | None = None, render: bool = True,
               outputs: str | Sequence[str] | None = None, retries: int = 1,
               progress: Callable[[BatchProgress], None] | None = None):
    """Run every run of a design (resuming an earlier batch in ``out``) and return the summary table.

    Parameters
    ----------
    design : path, Design or sequence of mappings
        A ``.csv`` or ``.toml`` design (:mod:`spica.batch.design`), or rows such as
        ``[{"name": "a", "seed": 1, "SPIKELETS": 18}, ...]``. A design with a ``plot_config``
        column runs plots (:mod:`spica.batch.plots`), one task each.
    out : str or PathLike
        The batch folder (new, empty, or an earlier batch to resume).
    client : distributed.Client, optional
        Your own client; otherwise one is opened with ``scheduler`` and ``workers``
        (:func:`spica.batch.cluster.open_client`) when some run needs computing.
    scheduler : str, optional
        Address of a running Dask scheduler (without ``client``).
    workers : int, optional
        Worker processes of the local cluster (default: the machine's cores), or the workers
        to wait for on ``scheduler``.
    frames, quality : optional
        ``run.frames`` / ``run.quality`` of every run (a design column wins; plots: every plot's).
    render : bool, default: True
        False: no PNG renders (a plot renders only where its design sets ``outputs.render = true``).
    outputs : str or sequence of str, optional
        Subset of ``npz, traits, glb, stages, growth, renders, usd`` (``traits`` is always
        written); default: everything ``spica grow`` writes. Not for a plot design (it writes
        what ``spica plot`` writes).
    retries : int, default: 1
        Extra attempts of a run that raised an exception that is not a spica error.
    progress : callable, optional
        Called with a :class:`BatchProgress` after every change; library code never prints.

    Returns
    -------
    pyarrow.Table
        The summary, one row per run (the columns of ``summary.csv``, typed); ``.to_pandas()``
        for a DataFrame.

    Raises
    ------
    InputError
        The design cannot run, or ``out`` is not a batch folder; raised before any run.
    """
    design = read_design(design)
    plots = is_plot_design(design)
    if plots and outputs is not None:
        raise InputError("a plot design writes the files of spica plot (renders where the design sets "
                         "outputs.render = true); expected no --outputs", parameter="--outputs")
    steps = parse_outputs(outputs) if isinstance(outputs, str) or outputs is None else parse_outputs(list(outputs))
    folder = batch_folder(out)
    if plots:
        tasks = plan_plot_runs(design, folder, frames=frames, quality=quality, render=render)
        work, complete = run_plot_task, is_plot_complete
    else:
        tasks = plan_runs(design, folder, frames=frames, quality=quality, render=render, outputs=steps)
        work, complete = run_task, is_complete
    options = {"frames": frames, "quality": quality, "render": render,
               "outputs": list(steps) if steps is not None else None, "retries": retries}
    batch = _Batch(design, folder, tasks, options, plots)
    runs = folder / "runs"
    try:
        runs.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        raise InputError(f"cannot create the batch folder ({error.strerror})", path=folder, parameter="--out") from None
    _remove_partials(runs)

    previous = batch.previous_records()
    todo: list[RunTask] = []
    for task in tasks:
        if complete(task):
            record = batch.records[task.name]
            earlier = previous.get(task.name, {})
            record.update(status="ok", resumed=True, seconds=earlier.get("seconds"), worker=earlier.get("worker"))
            if plots:
                record["figures"] = earlier.get("figures") or plot_figures(task.folder)
            else:
                record["profile"] = earlier.get("profile") or _profile_from_folder(Path(task.folder))
                batch.traits[task.name] = (Path(task.folder) / "traits.csv").read_text(encoding="utf-8")
        else:
            todo.append(task)

    def report(running: int, last: str | None = None) -> None:
        if progress is not None:
            counts = batch.counts()
            progress(BatchProgress(len(tasks), counts["ok"], counts["failed"], counts["resumed"], running,
                                   batch.cluster, last))

    report(0)
    try:
        if todo:
            opened = open_client(scheduler, workers) if client is None else contextlib.nullcontext(client)
            with opened as active:
                # local: the client started its own cluster in this process (LocalCluster)
                batch.cluster = cluster_description(active) | {"local": getattr(active, "cluster", None) is not None}
                batch.write_manifest()
                threads = batch.cluster["threads"]
                report(min(len(todo), threads))
                remaining = len(todo)
                for done in map_completed(active, work, todo, retries=retries, name="spica-batch"):
                    task = todo[done.index]
                    record = batch.records[task.name]
                    remaining -= 1
                    if done.ok and plots:
                        plotted: PlotResult = done.value
                        record.update(status="ok", error=None, seconds=round(done.seconds, 3), worker=done.worker,
                                      figures=dict(plotted.figures))
                    elif done.ok:
                        result: RunResult = done.value
                        batch.traits[task.name] = result.traits_csv
                        record.update(status="ok", error=None, seconds=round(done.seconds, 3), worker=done.worker,
                                      profile=result.profile)
                    else:
                        record.update(status="failed", error=done.error, seconds=None, worker=done.worker)
                    if time.perf_counter() - batch.last_written > 2.0:
                        batch.write_manifest()
                    with contextlib.suppress(Exception):
                        threads = sum(active.nthreads().values())
                    report(min(remaining, threads), task.name)
    finally:
        _remove_partials(runs)
        batch.write_manifest(finished=True)
        batch.write_tables()
    return batch.summary_table()
