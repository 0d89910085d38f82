"""``spica synth DESIGN --out DIR``: a labelled image dataset of plots, sampled by a design, on Dask.

The design is ``spica batch``'s (:mod:`spica.batch.design`: a TOML of sobol, lhs or grid ranges and
fixed values, or a CSV of rows). Its columns are, per image:

- any dotted key of the plot configuration (``plants.density``, ``plot.width``; ``spica config --plot``),
  and ``seed``, the plot's seed;
- ``camera.preset`` (``gwhd``, ``uav``, ``oblique``, ``side``, ``closeup``), ``camera.height`` (m above the
  ground, nadir presets), ``camera.tilt`` (degrees from the vertical, ``oblique``);
- ``light.sun_elevation``, ``light.sun_azimuth`` (degrees), ``light.sky`` (the sky's irradiance on a
  surface facing up, :class:`spica.images.shading.Lighting`), ``light.overcast`` (0 or 1);
- ``soil.brightness`` (a factor on the PROSAIL dry soil's colour);
- ``image.frame`` (the plot frame shown; default the last);
- ``image.engine`` (``preview``, the default, or ``photoreal``: Mitsuba 3's path tracer,
  :mod:`spica.images.photoreal`), ``image.samples`` (its samples per pixel, default 64) and
  ``image.draft`` (1: its draft quality, 8 samples per pixel unless ``image.samples`` says).

Every value is checked before anything is grown or rendered (a bad one: one line naming the file, the
line and the column). The samples with the same plot settings share one plot, grown once (its ears on
the cluster) into ``DIR/plots/<key>/``; every image is rendered on a worker into its own folder,
written whole (staged and swapped), its ``sample.json`` last, so a run killed anywhere loses nothing
and the next run renders only what is missing (a finished image is kept when its record matches).
Then the dataset files are gathered:

    DIR/plots/<key>/            spica plot folders (no renders)
    DIR/images/<name>/          spica render folders (one image each, with labels) and sample.json
    DIR/coco.json               every image (its ``split``) and annotation, ids renumbered
    DIR/yolo/                   images/<split>/<name>.png, labels/<split>/<name>.txt, data.yaml
    DIR/gwhd.csv, gwhd_<split>.csv
    DIR/contact_sheet.png       the first images with their heads' masks and boxes drawn
    DIR/dataset.json            per image: design values, seed, split, plot, camera; spica version, options
"""

from __future__ import annotations

import hashlib
import json
import shutil
from dataclasses import dataclass, replace
from os import PathLike
from pathlib import Path
from typing import Any, Callable, Mapping

import numpy as np

from spica.atomic import swap_folder, write_atomic
from spica.errors import InputError, SpicaError, did_you_mean
from spica.outputs.manifest import SYNTH_KIND

__all__ = ["SynthTask", "SynthReport", "synth_command", "IMAGE_KEYS", "SPLITS", "parse_split", "SYNTH_KIND"]

#: the design columns of an image that are not plot keys, with their kind
IMAGE_KEYS = {"camera.preset": str, "camera.height": float, "camera.tilt": float, "light.sun_elevation": float,
              "light.sun_azimuth": float, "light.sky": float, "light.overcast": int, "soil.brightness": float,
              "image.frame": int, "image.engine": str, "image.samples": int, "image.draft": int, "seed": int}
SPLITS = ("train", "val", "test")
#: images shown on the contact sheet
SHEET_IMAGES = 12


def parse_split(text: str) -> tuple[float, float, float]:
    """``"0.8,0.1,0.1"`` -> the train, val and test fractions (they must sum to 1)."""
    try:
        parts = tuple(float(x) for x in text.split(","))
    except ValueError:
        parts = ()
    if len(parts) != 3 or min(parts) < 0 or abs(sum(parts) - 1.0) > 1e-9:
        raise InputError(f"expected three fractions TRAIN,VAL,TEST summing to 1, got '{text}'", parameter="--split")
    return parts


@dataclass(frozen=True)
class SynthTask:
    """One image of the dataset: what a worker needs to render it (picklable)."""

    name: str
    plot: str
    folder: str
    record: Mapping[str, Any]


@dataclass(frozen=True)
class SynthReport:
    """What :func:`synth_command` did."""

    out: Path
    images: int
    rendered: int
    resumed: int
    plots_grown: int
    failed: tuple[str, ...]
    seconds: tuple[float, ...] = ()


def _check_values(design, path) -> list[tuple[dict, dict]]:
    """Per run: (plot settings as KEY=VALUE-able dict, image settings), every value checked."""
    from spica.canopy.config import load_plot_config
    from spica.commands.render import ENGINES
    from spica.images.camera import PRESETS

    checked = []
    mitsuba_checked = False
    for run in design.runs:
        plot, image = {}, {}
        for column, value in run.values.items():
            line = design.line_of(run, column)
            where = dict(path=path, line=line, parameter=column)
            if column in IMAGE_KEYS:
                kind = IMAGE_KEYS[column]
                if kind is str:
                    if column == "camera.preset" and value not in PRESETS:
                        raise InputError(f"expected one of {', '.join(PRESETS)}, got {value!r}", **where)
                    if column == "image.engine" and value not in ENGINES:
                        raise InputError(f"expected one of {', '.join(ENGINES)}, got {value!r}", **where)
                    if column == "image.engine" and value == "photoreal" and not mitsuba_checked:
                        from spica.errors import MissingDependencyError
                        from spica.images.photoreal import load_mitsuba

                        try:
                            load_mitsuba("scalar_rgb")
                        except MissingDependencyError as error:
                            raise InputError(str(error), **where) from None
                        mitsuba_checked = True
                elif isinstance(value, str) or isinstance(value, bool):
                    raise InputError(f"expected a number, got {value!r}", **where)
                elif kind is int and float(value) != int(value):
                    raise InputError(f"expected a whole number, got {value!r}", **where)
                image[column] = kind(value)
            elif column.startswith(("camera.", "light.", "soil.", "image.")):
                known = [k for k in IMAGE_KEYS if "." in k]
                raise InputError(f"unknown image key{did_you_mean(column, known)} (expected {', '.join(known)} or a "
                                 f"plot key)", **where)
            else:
                plot[column] = value
        elevation = image.get("light.sun_elevation")
        if elevation is not None and not 0.0 < elevation <= 90.0:
            raise InputError(f"expected degrees in (0, 90], got {elevation}", path=path,
                             line=design.line_of(run, "light.sun_elevation"), parameter="light.sun_elevation")
        if image.get("image.draft", 0) not in (0, 1):
            raise InputError(f"expected 0 or 1, got {image['image.draft']}", path=path,
                             line=design.line_of(run, "image.draft"), parameter="image.draft")
        for column in ("camera.height", "light.sky", "soil.brightness", "image.samples"):
            if column in image and image[column] <= 0:
                raise InputError(f"expected a positive number, got {image[column]}", path=path,
                                 line=design.line_of(run, column), parameter=column)
        try:
            load_plot_config(None, [f"{key}={json.dumps(value) if isinstance(value, str) else value}"
                                    for key, value in plot.items()])
        except InputError as error:
            column = error.parameter if error.parameter in plot else next(iter(plot), None)
            raise InputError(error.message, path=path, line=design.line_of(run, column), parameter=error.parameter) \
                from None
        checked.append((plot, image))
    return checked


def _plot_key(plot: Mapping[str, Any], seed: int, frames: int, quality: str) -> str:
    text = json.dumps({"plot": dict(plot), "seed": seed, "frames": frames, "quality": quality}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:12]


def _record_matches(path: Path, record: Mapping[str, Any]) -> bool:
    try:
        return json.loads(path.read_text(encoding="utf-8")) == json.loads(json.dumps(dict(record)))
    except (OSError, ValueError):
        return False


def _settings_text(plot: Mapping[str, Any]) -> list[str]:
    return [f"{key}={json.dumps(value) if isinstance(value, str) else value}" for key, value in plot.items()]


def render_sample(task: SynthTask) -> str:
    """Render one image of the dataset into its folder, whole (runs on a Dask worker)."""
    from spica.atomic import fresh_folder
    from spica.commands.render import image_lighting, render_plot_folder
    from spica.images.shading import SOIL_REFLECTANCE

    record = task.record
    image = record["image"]
    target = Path(task.folder)
    target.parent.mkdir(parents=True, exist_ok=True)
    staging = fresh_folder(target.parent, f".{target.name}.partial-")
    try:
        def lighting_of(closeup: bool):
            lighting = image_lighting(closeup, sun_elevation=image.get("light.sun_elevation"),
                                      sun_azimuth=image.get("light.sun_azimuth"),
                                      overcast=bool(image.get("light.overcast", 0)))
            return replace(lighting, sky=image["light.sky"]) if "light.sky" in image else lighting

        soil = tuple(float(c) * image.get("soil.brightness", 1.0) for c in SOIL_REFLECTANCE)
        engine, quality = image.get("image.engine", "preview"), None
        if engine == "photoreal":
            from spica.images.photoreal import DRAFT, Quality

            # the sampler seeded by the image, the organs' colours by the plot: one plot looks alike in all its images
            base = DRAFT if image.get("image.draft", 0) else Quality()
            quality = replace(base, samples=image.get("image.samples", base.samples), seed=record["camera_seed"],
                              variant=record["variant"])
        render_plot_folder(Path(task.plot), staging, camera=image.get("camera.preset", "gwhd"), user_camera=None,
                           frame=image.get("image.frame"), stages=False, size=tuple(record["size"]), labels=True,
                           seed=record["camera_seed"], border_rule=record["border_rule"], lighting_of=lighting_of,
                           soil=soil, height=image.get("camera.height"), tilt=image.get("camera.tilt"),
                           engine=engine, quality=quality, material_seed=record["seed"])
        write_atomic(staging / "sample.json", (json.dumps(dict(record), indent=1, sort_keys=True) + "\n").encode())
        swap_folder(staging, target)
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    return task.name


def _dataset_folder(out: str | PathLike) -> Path:
    target = Path(out).expanduser().resolve()
    if target.exists():
        if not target.is_dir():
            raise InputError("exists and is not a folder", path=target, parameter="--out")
        # a dataset, or one stopped before its first image (plots only)
        if any(target.iterdir()) and not ((target / "dataset.json").is_file() or (target / "images").is_dir()
                                          or (target / "plots").is_dir()):
            raise InputError("exists and is not a spica synth folder (no dataset.json); choose another or empty it",
                             path=target, parameter="--out")
    return target


def synth_command(design: str | PathLike, out: str | PathLike, *, scheduler: str | None = None,
                  workers: int | None = None, frames: int = 20, quality: str = "draft",
                  size: tuple[int, int] = (1024, 1024), split: tuple[float, float, float] = (0.8, 0.1, 0.1),
                  split_seed: int = 0, border_rule: float = 0.3, client: Any = None,
                  progress: Callable[[str, int, int], None] | None = None) -> SynthReport:
    """Build the dataset of ``design`` in ``out`` (see the module notes); everything is checked first.

    Parameters
    ----------
    design : path
        A ``.toml`` or ``.csv`` design of :mod:`spica.batch.design`.
    out : path
        The dataset folder (new, empty, or an earlier dataset to resume).
    scheduler, workers, client : optional
        The Dask cluster (:func:`spica.batch.cluster.open_client`), or your own client.
    frames, quality : optional
        Of every plot grown.
    size : (int, int)
        Image size.
    split : (float, float, float)
        Train, val and test fractions; images are dealt to them in a shuffled order of ``split_seed``.
    border_rule : float
        The GWHD rule for heads cut by the border.
    progress : callable (stage, done, total), optional
    """
    from spica.batch.cluster import map_completed, open_client
    from spica.batch.design import read_design
    from spica.meshing.presets import QUALITIES

    design_path = Path(design)
    parsed = read_design(design_path)
    if quality not in QUALITIES:
        raise InputError(f"expected one of {', '.join(QUALITIES)}, got {quality!r}", parameter="--quality")
    if isinstance(frames, bool) or not isinstance(frames, int) or not 2 <= frames <= 2000:
        raise InputError(f"expected a whole number of frames from 2 to 2000, got {frames!r}", parameter="--frames")
    if not 0.0 <= border_rule <= 1.0:
        raise InputError(f"expected a fraction in [0, 1], got {border_rule}", parameter="--border-rule")
    checked = _check_values(parsed, design_path)
    folder = _dataset_folder(out)
    report = progress or (lambda stage, done, total: None)

    # the distinct plots, and every image's task
    plots: dict[str, tuple[dict, int]] = {}
    tasks = []
    variant = None
    if any(image.get("image.engine") == "photoreal" for _, image in checked):
        from spica.images.photoreal import choose_variant

        variant = choose_variant("auto")  # once, here: every worker renders with the same variant
    for run, (plot, image) in zip(parsed.runs, checked):
        seed = int(image.pop("seed", 0))
        key = _plot_key(plot, seed, frames, quality)
        plots.setdefault(key, (plot, seed))
        # the preset's own randomisation (a GWHD sub-dataset's lens, a turn about the vertical) of every
        # image: a seed of its name, so that images of one plot differ and a rerun draws the same
        camera_seed = int(hashlib.sha256(run.name.encode()).hexdigest()[:8], 16)
        record = {"generator": "spica", "kind": SYNTH_KIND, "name": run.name, "values": dict(run.values),
                  "plot_key": key, "seed": seed, "camera_seed": camera_seed, "image": image, "size": list(size),
                  "border_rule": border_rule, "frames": frames, "quality": quality}
        if image.get("image.engine") == "photoreal":
            record["variant"] = variant
        tasks.append(SynthTask(run.name, str(folder / "plots" / key), str(folder / "images" / run.name), record))
    (folder / "plots").mkdir(parents=True, exist_ok=True)
    (folder / "images").mkdir(exist_ok=True)
    for entry in list((folder / "images").glob(".*.partial-*")) + list((folder / "plots").glob(".*.partial-*")):
        shutil.rmtree(entry, ignore_errors=True)

    def plot_record(key: str) -> dict:
        plot, seed = plots[key]
        return {"plot": plot, "seed": seed, "frames": frames, "quality": quality}

    to_grow = [key for key in plots if not _record_matches(folder / "plots" / f"{key}.json", plot_record(key))
               or not (folder / "plots" / key / "plot_frames.npz").is_file()]
    to_render = [task for task in tasks if not _record_matches(Path(task.folder) / "sample.json", task.record)]
    failed: list[str] = []
    seconds: list[float] = []
    if to_grow or to_render:
        import contextlib

        from spica.canopy.config import load_plot_config
        from spica.outputs.plot_files import write_plot_outputs
        from spica.plots import grow_plot

        opened = open_client(scheduler, workers) if client is None else contextlib.nullcontext(client)
        with opened as active:
            for number, key in enumerate(to_grow):
                report("plots", number, len(to_grow))
                plot, seed = plots[key]
                run = grow_plot(load_plot_config(None, _settings_text(plot)), seed=seed, frames=frames,
                                quality=quality, client=active)
                write_plot_outputs(run, folder / "plots" / key, render=False)
                write_atomic(folder / "plots" / f"{key}.json", (json.dumps(plot_record(key), sort_keys=True)
                                                                 + "\n").encode())
            report("plots", len(to_grow), len(to_grow))
            done = 0
            report("images", done, len(to_render))
            for completed in map_completed(active, render_sample, to_render, name="spica-synth"):
                done += 1
                if not completed.ok:
                    failed.append(f"{to_render[completed.index].name}: {completed.error}")
                else:
                    seconds.append(completed.seconds)
                report("images", done, len(to_render))
    _gather(folder, tasks, split, split_seed, border_rule, parsed)
    return SynthReport(folder, len(tasks), len(to_render) - len(failed), len(tasks) - len(to_render), len(to_grow),
                       tuple(failed), tuple(seconds))


def _splits(n: int, split: tuple[float, float, float], seed: int) -> list[str]:
    order = np.random.default_rng(seed).permutation(n)
    counts = [int(round(split[0] * n)), int(round(split[1] * n))]
    counts.append(n - sum(counts))
    names = [name for name, count in zip(SPLITS, counts) for _ in range(max(count, 0))][:n]
    out = [""] * n
    for position, index in enumerate(order.tolist()):
        out[index] = names[position] if position < len(names) else SPLITS[-1]
    return out


def _gather(folder: Path, tasks: list, split, split_seed: int, border_rule: float, design) -> None:
    """The dataset files from every finished image folder (see the module notes)."""
    from spica._version import __version__
    from spica.images.annotations import CATEGORIES
    from spica.images.contact_sheet import contact_sheet
    from spica.images.files import write_png

    finished = [task for task in tasks if _record_matches(Path(task.folder) / "sample.json", task.record)]
    splits = dict(zip((t.name for t in finished), _splits(len(finished), split, split_seed)))
    coco = {"info": {"description": "spica synthetic dataset", "version": __version__}, "images": [],
            "annotations": [], "categories": [{"id": i, "name": n, "supercategory": "wheat"} for i, n in CATEGORIES]}
    gwhd = {name: ["image_name,BoxesString,domain"] for name in ("all",) + SPLITS}
    yolo = folder / "yolo"
    entries, sheet = [], []
    for task in finished:
        image_folder = Path(task.folder)
        document = json.loads((image_folder / "coco.json").read_text(encoding="utf-8"))
        cameras = json.loads((image_folder / "cameras.json").read_text(encoding="utf-8"))["cameras"]
        part = splits[task.name]
        for image, camera in zip(document["images"], cameras):
            number = len(coco["images"]) + 1
            path = f"images/{task.name}/{image['file_name']}"
            coco["images"].append({**image, "id": number, "file_name": path, "split": part, "sample": task.name})
            annotations = [a for a in document["annotations"] if a["image_id"] == image["id"]]
            for annotation in annotations:
                coco["annotations"].append({**annotation, "id": len(coco["annotations"]) + 1, "image_id": number})
            if len(sheet) < SHEET_IMAGES:
                sheet.append((image_folder / image["file_name"], annotations))
            entries.append({"name": task.name, "image": path, "split": part, "values": task.record["values"],
                            "seed": task.record["seed"], "camera_seed": task.record["camera_seed"],
                            "plot": f"plots/{task.record['plot_key']}",
                            "camera": camera, "frame": image["frame"], "thermal_time": image["thermal_time"]})
            stem = f"{task.name}"
            (yolo / "images" / part).mkdir(parents=True, exist_ok=True)
            (yolo / "labels" / part).mkdir(parents=True, exist_ok=True)
            frame_name = image["file_name"].split("/")[0]
            write_atomic(yolo / "images" / part / f"{stem}.png", (image_folder / image["file_name"]).read_bytes())
            write_atomic(yolo / "labels" / part / f"{stem}.txt",
                         (image_folder / "yolo" / "labels" / f"{frame_name}.txt").read_bytes())
        for line in (image_folder / "gwhd.csv").read_text(encoding="utf-8").splitlines()[1:]:
            _, boxes, domain = line.split(",")
            row = f"images/{task.name}/{line.split(',')[0]},{boxes},{domain}"
            gwhd["all"].append(row)
            gwhd[part].append(row)
    write_atomic(folder / "coco.json", (json.dumps(coco, separators=(",", ":")) + "\n").encode())
    names = "".join(f"  {i - 1}: {name}\n" for i, name in CATEGORIES)
    yolo.mkdir(exist_ok=True)
    write_atomic(yolo / "data.yaml", ("# paths relative to this file's folder\npath: .\ntrain: images/train\n"
                                      f"val: images/val\ntest: images/test\nnames:\n{names}").encode())
    for name, rows in gwhd.items():
        write_atomic(folder / ("gwhd.csv" if name == "all" else f"gwhd_{name}.csv"), ("\n".join(rows) + "\n").encode())
    if sheet:
        write_png(contact_sheet(sheet), folder / "contact_sheet.png")
    manifest = {"generator": "spica", "kind": SYNTH_KIND, "version": __version__, "design": design.sample or
                {"path": design.path, "kind": design.kind}, "design_file": design.path,
                "options": {"split": list(split), "split_seed": split_seed, "border_rule": border_rule},
                "images": entries, "missing": [t.name for t in tasks if t not in finished],
                "plots": {key.name: json.loads(key.read_text(encoding="utf-8"))
                          for key in sorted((folder / "plots").glob("*.json"))}}
    for key, record in manifest["plots"].items():
        try:
            run_json = json.loads((folder / "plots" / Path(key).stem / "run.json").read_text(encoding="utf-8"))
            record["config"] = run_json.get("config")
        except (OSError, ValueError):
            record["config"] = None
    write_atomic(folder / "dataset.json", (json.dumps(manifest, indent=1, sort_keys=True) + "\n").encode())
