"""Which runs a folder holds: one ``spica grow`` or ``spica plot`` output, a ``spica synth`` dataset, or a
``spica batch`` output (``runs/*/``)."""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from os import PathLike
from pathlib import Path

from spica.errors import InputError
from spica.outputs.manifest import GENERATOR, SYNTH_KIND

__all__ = ["RunEntry", "RunFolder", "find_runs", "is_run", "is_plot", "is_dataset", "RUN_NAME"]

#: names a run may have in a URL (a batch run's folder name); others are not served
RUN_NAME = re.compile(r"[A-Za-z0-9_][A-Za-z0-9_.+-]*")


@dataclass(frozen=True)
class RunEntry:
    """One run the page can show: its URL name, its folder (resolved, absolute) and its kind.

    ``kind`` is ``"ear"`` (``spica grow``: ``ear.glb``), ``"plot"`` (``spica plot``: ``plot.glb``) or
    ``"dataset"`` (``spica synth``: ``dataset.json``, ``coco.json`` and the images).
    """

    name: str
    folder: Path
    kind: str = "ear"


@dataclass(frozen=True)
class RunFolder:
    """What ``spica view`` was given: ``kind`` is ``"run"``, ``"plot"``, ``"dataset"`` or ``"batch"``; runs sorted
    by name."""

    kind: str
    folder: Path
    runs: tuple[RunEntry, ...]

    def run(self, name: str) -> RunEntry | None:
        """The run called ``name``, or None."""
        return next((entry for entry in self.runs if entry.name == name), None)


def _manifest(folder: Path) -> dict | None:
    """``folder/run.json`` when spica wrote it, else None."""
    try:
        manifest = json.loads((folder / "run.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None
    return manifest if isinstance(manifest, dict) and manifest.get("generator") == GENERATOR else None


def is_run(folder: Path) -> bool:
    """True when ``folder`` holds a ``spica grow`` output (a spica ``run.json`` and ``ear.glb``)."""
    manifest = _manifest(folder)
    return manifest is not None and manifest.get("kind") != "plot" and (folder / "ear.glb").is_file()


def is_plot(folder: Path) -> bool:
    """True when ``folder`` holds a ``spica plot`` output (a spica ``run.json`` of kind plot and ``plot.glb``)."""
    manifest = _manifest(folder)
    return manifest is not None and manifest.get("kind") == "plot" and (folder / "plot.glb").is_file()


def _dataset_manifest(folder: Path) -> dict | None:
    """``folder/dataset.json`` when it is present and names itself spica's, else None.

    Raises
    ------
    InputError
        ``dataset.json`` is there but cannot be read as JSON.
    """
    path = folder / "dataset.json"
    if not path.is_file():
        return None
    try:
        manifest = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as error:
        raise InputError(f"cannot be read: {error}", path=path) from None
    except ValueError as error:
        raise InputError(f"is not JSON ({error}); expected the dataset.json `spica synth` writes", path=path) from None
    generated = isinstance(manifest, dict) and manifest.get("generator") == GENERATOR
    return manifest if generated and manifest.get("kind") == SYNTH_KIND else None


def is_dataset(folder: Path) -> bool:
    """True when ``folder`` holds a ``spica synth`` dataset (a spica ``dataset.json`` of kind synth).

    Raises
    ------
    InputError
        Its ``dataset.json`` is not JSON, or lists no images, or its ``coco.json`` is missing.
    """
    manifest = _dataset_manifest(folder)
    if manifest is None:
        return False
    if not isinstance(manifest.get("images"), list) or not manifest["images"]:
        raise InputError("lists no images (expected `images`: one entry per image); was `spica synth` stopped "
                         "before any image was rendered?", path=folder / "dataset.json", parameter="images")
    if not (folder / "coco.json").is_file():
        raise InputError("is missing: a `spica synth` dataset has its labels there (run `spica synth` again to "
                         "gather them)", path=folder / "coco.json")
    return True


def _url_name(name: str) -> str:
    cleaned = re.sub(r"[^A-Za-z0-9_.+-]", "_", name).lstrip(".-+") or "run"
    return cleaned


def find_runs(folder: str | PathLike) -> RunFolder:
    """The runs under ``folder``: itself if it is a run, a plot or a dataset, else every run or plot in
    ``folder/runs/*/``.

    Raises
    ------
    InputError
        ``folder`` does not exist, is not a folder, or holds no spica run; a dataset's ``dataset.json`` is
        not JSON or lists no images, or its ``coco.json`` is missing.
    """
    path = Path(folder).expanduser()
    if not path.is_dir():
        what = "does not exist" if not path.exists() else "is not a folder"
        raise InputError(f"{what}; give a folder written by `spica grow`, `spica plot`, `spica synth` or `spica batch`",
                         path=path,
                         parameter="RUN_DIR")
    path = path.resolve()
    if is_run(path):
        return RunFolder("run", path, (RunEntry(_url_name(path.name), path),))
    if is_plot(path):
        return RunFolder("plot", path, (RunEntry(_url_name(path.name), path, "plot"),))
    if is_dataset(path):
        return RunFolder("dataset", path, (RunEntry(_url_name(path.name), path, "dataset"),))
    runs = []
    batch_runs = path / "runs"
    if batch_runs.is_dir():
        for child in sorted(batch_runs.iterdir()):
            if child.is_dir() and RUN_NAME.fullmatch(child.name) and (is_run(child) or is_plot(child)):
                runs.append(RunEntry(child.name, child.resolve(), "plot" if is_plot(child) else "ear"))
    if not runs:
        raise InputError("is not spica output: no run.json and ear.glb from `spica grow` (or plot.glb from "
                         "`spica plot`), no dataset.json from `spica synth`, and no runs/<name>/ of `spica batch`",
                         path=path, parameter="RUN_DIR")
    return RunFolder("batch", path, tuple(runs))
