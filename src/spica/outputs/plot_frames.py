"""``plot_frames.npz``: the grown plot's geometry, every frame, so that it can be drawn again exactly.

``plot.glb`` holds the distinct ears at a few keyframes (an instance between two is a blend of them) and
``stages/*.obj`` the whole plot at five stages, as text; neither gives a culm's organs at every frame
exactly. ``plot_frames.npz`` holds what :class:`spica.run.PlotRun` needs for that, and no more: the
distinct ears (each the arrays of its ``ear_frames.npz``, prefixed ``ear.<d>.``, and its seed and
configuration as JSON), the distinct culm shapes (the fields of :class:`~spica.run.CulmMesh`, prefixed
``culm.<s>.``) and every culm as an instance of one of each (its transforms, the frame of its ear it shows
at every plot frame, its green fractions, turns and what it keeps). The stand itself is ``plot.json``.

Written by :func:`spica.outputs.npz.write_arrays` (fixed member order and time stamps: the same plot,
the same bytes); :func:`read_plot_frames` gives a :class:`~spica.run.PlotRun` back (no stand), checked.
"""

from __future__ import annotations

import json
from os import PathLike
from pathlib import Path

import numpy as np

from spica.errors import InputError
from spica.outputs.npz import ear_run_from_arrays, read_arrays, write_arrays
from spica.run import CulmMesh, EarRun, PlotRun

__all__ = ["plot_frames_arrays", "write_plot_frames", "read_plot_frames", "is_plot_folder", "read_plot_folder",
           "PLOT_FRAMES_FORMAT", "CULM_FIELDS",
           "INSTANCE_FIELDS"]

#: the ``format`` member of the file
PLOT_FRAMES_FORMAT = "spica-plot-frames-3"
#: earlier formats still read: a ``-2`` file has no ``organ_shed`` (no organ is shed)
_READ_FORMATS = (PLOT_FRAMES_FORMAT, "spica-plot-frames-2")
#: the fields of a distinct culm shape, in file order
CULM_FIELDS = ("pose_vertices", "faces", "vertex_organ", "organ_type", "organ_name", "organ_rank", "pose_colour",
               "organ_pivot", "pose_green")
#: the per-culm (and per-frame) fields of the plot, in file order
INSTANCE_FIELDS = ("ear_mount", "culm_ear", "culm_shape", "culm_transform", "ear_frame", "green", "organ_turn",
                   "organ_kept", "leaf_turn", "leaf_kept", "culm_kept", "thermal_time", "zadoks", "plant_ids",
                   "culm_ids", "culm_plant", "turn", "organ_shed")


def _ear_record(ear: EarRun) -> str:
    """The seed and configuration of a distinct ear (what its florets' timing is derived from again)."""
    metadata = ear.metadata or {}
    return json.dumps({"seed": metadata.get("seed"), "config": metadata.get("config", {})}, sort_keys=True,
                      default=str)


def plot_frames_arrays(run: PlotRun) -> dict[str, np.ndarray]:
    """The named arrays of ``plot_frames.npz``, in file order (see the module notes)."""
    arrays: dict[str, np.ndarray] = {"format": np.array(PLOT_FRAMES_FORMAT),
                                     "n_ears": np.array(len(run.ears), dtype=np.int64),
                                     "n_culm_shapes": np.array(len(run.culm_meshes), dtype=np.int64)}
    for d, ear in enumerate(run.ears):
        arrays.update({f"ear.{d}.{name}": array for name, array in ear.npz_arrays().items()})
        arrays[f"ear.{d}.run"] = np.array(_ear_record(ear))
    for s, mesh in enumerate(run.culm_meshes):
        arrays.update({f"culm.{s}.{name}": getattr(mesh, name) for name in CULM_FIELDS})
    for name in INSTANCE_FIELDS:
        value = getattr(run, name)
        arrays[name] = np.array(value, dtype=str) if name in ("plant_ids", "culm_ids") else value
    return arrays


def write_plot_frames(run: PlotRun, path: str | PathLike) -> Path:
    """Write :func:`plot_frames_arrays` of ``run`` to ``path`` (overwritten); returns the path."""
    path = Path(path)
    write_arrays(plot_frames_arrays(run), path)
    return path


def read_plot_frames(path: str | PathLike) -> PlotRun:
    """Load and check a ``plot_frames.npz``.

    Returns
    -------
    PlotRun
        Without a stand; every distinct ear's ``metadata`` is its seed and configuration.

    Raises
    ------
    InputError
        The file is missing or unreadable, of another format, or an array is missing or of the wrong
        kind, shape or range; the message names the file and the array.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError("no such file (expected the plot_frames.npz of spica plot)", path=path)
    arrays = read_arrays(path)

    def fail(name: str, message: str) -> InputError:
        return InputError(message, path=path, parameter=name)

    def take(name: str) -> np.ndarray:
        if name not in arrays:
            raise fail(name, "array missing")
        return arrays[name]

    def scalar(name: str):  # the writer stores a scalar as one element (np.ascontiguousarray is 1-d at least)
        array = take(name)
        if array.size != 1:
            raise fail(name, f"expected one value, got shape {array.shape}")
        return array.reshape(-1)[0]

    version = str(scalar("format"))
    if version not in _READ_FORMATS:
        raise fail("format", f"expected {PLOT_FRAMES_FORMAT!r}, got {version!r}")
    ears = []
    for d in range(int(scalar("n_ears"))):
        if f"ear.{d}.vertices" not in arrays:
            raise fail(f"ear.{d}.vertices", "array missing")
        ear = ear_run_from_arrays(arrays, path=path, prefix=f"ear.{d}.")
        try:
            record = json.loads(str(scalar(f"ear.{d}.run")))
        except json.JSONDecodeError as error:
            raise fail(f"ear.{d}.run", f"expected JSON, {error.msg}") from None
        ears.append(EarRun(**ear.npz_arrays(), organ_extras=ear.organ_extras, metadata=record))
    meshes = []
    for s in range(int(scalar("n_culm_shapes"))):
        try:
            meshes.append(CulmMesh(**{name: take(f"culm.{s}.{name}") for name in CULM_FIELDS}))
        except ValueError as error:
            raise fail(f"culm.{s}", str(error)) from None
    fields = {name: take(name) for name in INSTANCE_FIELDS if name != "organ_shed" or version == PLOT_FRAMES_FORMAT}
    fields["plant_ids"] = tuple(str(i) for i in fields["plant_ids"])
    fields["culm_ids"] = tuple(str(i) for i in fields["culm_ids"])
    try:
        run = PlotRun(ears=tuple(ears), culm_meshes=tuple(meshes), **fields)
    except ValueError as error:
        raise fail("culm_ear", str(error)) from None
    for name, count in (("culm_ear", len(ears)), ("culm_shape", len(meshes))):
        values = getattr(run, name)
        if values.size and (values.min() < 0 or values.max() >= count):
            raise fail(name, f"expected indices in [0, {count})")
    for c in range(run.n_culms):
        if not 0 <= run.ear_frame[:, c].min() <= run.ear_frame[:, c].max() < run.ears[run.culm_ear[c]].n_frames:
            raise fail("ear_frame", f"culm {c}: a frame outside its ear's {run.ears[run.culm_ear[c]].n_frames}")
    return run


def is_plot_folder(path: str | PathLike) -> bool:
    """Whether ``path`` is a ``spica plot`` folder (it holds a ``plot.json``)."""
    return Path(path).is_dir() and (Path(path) / "plot.json").is_file()


def read_plot_folder(path: str | PathLike) -> tuple[PlotRun, dict]:
    """The grown plot of a ``spica plot`` folder (its ``plot_frames.npz``) and its ``plot.json``.

    Raises
    ------
    InputError
        No ``plot.json`` or ``plot_frames.npz`` there (a plot written before spica stored its frames
        has to be grown again), or a bad one.
    """
    folder = Path(path)
    try:
        document = json.loads((folder / "plot.json").read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError) as error:
        raise InputError(f"cannot read plot.json ({getattr(error, 'strerror', None) or error})", path=folder,
                         parameter="INPUT") from None
    except json.JSONDecodeError as error:
        raise InputError(f"malformed JSON: {error.msg}", path=folder / "plot.json", line=error.lineno) from None
    if not isinstance(document, dict) or not isinstance(document.get("config"), dict):
        raise InputError("expected the plot.json of spica plot (an object with its config)",
                         path=folder / "plot.json")
    if not (folder / "plot_frames.npz").is_file():
        raise InputError("no plot_frames.npz in this plot folder (written by spica plot since it stores the "
                         "frames render needs; grow the plot again)", path=folder, parameter="INPUT")
    return read_plot_frames(folder / "plot_frames.npz"), document
