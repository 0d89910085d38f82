"""``ear_frames.npz``: the per-frame arrays of a run, written byte-reproducibly.

:func:`write_ear_frames` writes the arrays of :meth:`spica.run.EarRun.npz_arrays` into a zip
whose member order, timestamps and permissions are fixed, so the same run gives the same
bytes (``numpy.savez`` stamps members with the current time). :func:`read_ear_frames` loads
such a file, from spica or anyone else, and checks it against the contract; every problem
is an :class:`~spica.errors.InputError` naming the file and the array.
"""

from __future__ import annotations

import zipfile
import zlib
from os import PathLike
from pathlib import Path
from typing import BinaryIO, Mapping

import numpy as np

from spica.errors import InputError
from spica.run import ORGAN_TYPES, EarRun

__all__ = ["write_ear_frames", "write_arrays", "read_ear_frames", "read_arrays", "ear_run_from_arrays",
           "REQUIRED_ARRAYS", "DEFAULT_COLOUR"]

#: arrays every ``ear_frames.npz`` must hold; ``organ_colour`` is optional
REQUIRED_ARRAYS = ("vertices", "faces", "vertex_organ", "organ_type", "organ_name",
                   "organ_parent", "thermal_time", "zadoks", "present")

#: linear RGB given to organs of a file without ``organ_colour``
DEFAULT_COLOUR = (0.5, 0.5, 0.5)

# the zip format cannot store times before 1980; any fixed time gives reproducible bytes
_ZIP_TIME = (1980, 1, 1, 0, 0, 0)


def write_ear_frames(run: EarRun, path: str | PathLike, *, compress: bool = True) -> Path:
    """Write the arrays of ``run`` to ``path`` as a reproducible ``.npz``.

    Parameters
    ----------
    run : EarRun
        The grown ear; its ``npz_arrays()`` are written in that order.
    path : str or PathLike
        Destination file (overwritten).
    compress : bool, default: True
        Deflate the members (level 1: most of the gain at a fraction of the time) that
        deflate well: a member whose first 256 KiB shrink by less than 1/8 is stored as is
        (the float32 vertex coordinates shrink by about 10 %, and deflating them took most
        of the writing time).

    Returns
    -------
    Path
        ``path``.
    """
    path = Path(path)
    write_arrays(run.npz_arrays(), path, compress=compress)
    return path


def write_arrays(arrays: Mapping[str, np.ndarray], target: str | PathLike | BinaryIO, *,
                 compress: bool = True) -> None:
    """Write named arrays as a ``.npz`` whose bytes depend on the arrays alone.

    Members come in ``arrays`` order with a fixed time stamp and permissions; a member is
    deflated (level 1) when ``compress`` and its first bytes deflate (see
    :func:`write_ear_frames`).

    Parameters
    ----------
    arrays : mapping of str -> ndarray
        No object arrays (a data file must load without pickle).
    target : str, PathLike or binary file
        Destination (overwritten) or an open binary file.
    """
    method = zipfile.ZIP_DEFLATED if compress else zipfile.ZIP_STORED
    with zipfile.ZipFile(target, "w", compression=method, compresslevel=1 if compress else None,
                         allowZip64=True) as archive:
        for name, array in arrays.items():
            array = np.ascontiguousarray(array)
            info = zipfile.ZipInfo(f"{name}.npy", date_time=_ZIP_TIME)
            info.compress_type = method if compress and _deflates(array) else zipfile.ZIP_STORED
            info.external_attr = 0o644 << 16
            with archive.open(info, "w", force_zip64=True) as member:
                np.lib.format.write_array(member, array, allow_pickle=False)


_SAMPLE = 256 * 1024


def _deflates(array: np.ndarray) -> bool:
    """True when the array's first bytes deflate (level 1) by at least 1/8: a function of the
    data alone, so the same run still gives the same bytes."""
    sample = array.reshape(-1).view(np.uint8)[:_SAMPLE].tobytes() if array.size else b""
    return len(sample) < 64 or len(zlib.compress(sample, 1)) <= 0.875 * len(sample)


def read_ear_frames(path: str | PathLike) -> EarRun:
    """Load and check an ``ear_frames.npz``.

    Parameters
    ----------
    path : str or PathLike
        A file with the arrays of :data:`REQUIRED_ARRAYS` (``organ_colour`` (T, k, 3) is optional).

    Returns
    -------
    EarRun
        With empty ``traits`` and ``metadata``; ``organ_colour`` is :data:`DEFAULT_COLOUR`
        where the file has none.

    Raises
    ------
    InputError
        The file is missing or not an npz, or an array is missing, of the wrong kind or shape,
        or out of range; the message names the file and the array.
    """
    path = Path(path)
    if not path.is_file():
        raise InputError("no such file (expected an ear_frames.npz)", path=path)
    return ear_run_from_arrays(read_arrays(path), path=path)


def read_arrays(path: str | PathLike) -> dict[str, np.ndarray]:
    """Every array of an ``.npz`` (without pickle), by name.

    Raises
    ------
    InputError
        Not a readable ``.npz``, or an object array.
    """
    path = Path(path)
    try:
        # an open handle of our own: np.load leaks its handle when the zip is corrupt
        with open(path, "rb") as handle, np.load(handle, allow_pickle=False) as archive:
            return {name: archive[name] for name in archive.files}
    except ValueError as error:  # object arrays need pickle, which a data file must not use
        raise InputError(f"unreadable array ({error})", path=path) from None
    except (OSError, zipfile.BadZipFile, EOFError) as error:
        raise InputError(f"not a readable .npz file ({error})", path=path) from None


def ear_run_from_arrays(arrays: Mapping[str, np.ndarray], *, path: str | PathLike | None = None,
                        prefix: str = "") -> EarRun:
    """An :class:`EarRun` of the arrays of an ``ear_frames.npz`` (named ``prefix + name``), checked as
    :func:`read_ear_frames` checks them; errors name ``path`` and the array."""
    arrays = {name[len(prefix):]: array for name, array in arrays.items() if name.startswith(prefix)}

    def fail(name: str, message: str) -> InputError:
        return InputError(message, path=path, parameter=prefix + name)

    missing = [name for name in REQUIRED_ARRAYS if name not in arrays]
    if missing:
        raise fail(missing[0], f"array missing (the file must hold {', '.join(REQUIRED_ARRAYS)})")

    def take(name: str, kind: str, ndim: int, what: str) -> np.ndarray:
        array = arrays[name]
        if array.dtype.kind not in kind or array.ndim != ndim:
            raise fail(name, f"expected {what}, got {array.dtype} array of shape {array.shape}")
        return array

    vertices = take("vertices", "f", 3, "(T, n, 3) float32 vertices in mm")
    T, n, three = vertices.shape
    if three != 3 or T < 1:
        raise fail("vertices", f"expected shape (T, n, 3) with T >= 1, got {vertices.shape}")
    if not np.isfinite(vertices).all():
        raise fail("vertices", "expected finite coordinates, found NaN or inf")
    faces = take("faces", "iu", 2, "(m, 3) int32 faces")
    if faces.shape[1] != 3:
        raise fail("faces", f"expected shape (m, 3), got {faces.shape}")
    if faces.size and (faces.min() < 0 or faces.max() >= n):
        raise fail("faces", f"expected vertex indices in [0, {n}), got [{faces.min()}, {faces.max()}]")
    organ_type = take("organ_type", "U", 1, "(k,) str organ types")
    k = organ_type.shape[0]
    unknown = sorted(set(organ_type.tolist()) - set(ORGAN_TYPES))
    if unknown:
        raise fail("organ_type", f"unknown organ type {unknown[0]!r} (expected one of {', '.join(ORGAN_TYPES)})")
    organ_name = take("organ_name", "U", 1, "(k,) str organ names")
    if organ_name.shape != (k,):
        raise fail("organ_name", f"expected shape ({k},) like organ_type, got {organ_name.shape}")
    if len(set(organ_name.tolist())) != k:
        raise fail("organ_name", "expected unique organ names")
    vertex_organ = take("vertex_organ", "iu", 1, "(n,) int32 organ index per vertex")
    if vertex_organ.shape != (n,):
        raise fail("vertex_organ", f"expected shape ({n},), got {vertex_organ.shape}")
    if n and (vertex_organ.min() < 0 or vertex_organ.max() >= k):
        raise fail("vertex_organ", f"expected organ indices in [0, {k})")
    organ_parent = take("organ_parent", "iu", 1, "(k,) int32 parent organ indices")
    if organ_parent.shape != (k,):
        raise fail("organ_parent", f"expected shape ({k},), got {organ_parent.shape}")
    if k and (organ_parent.min() < -1 or organ_parent.max() >= k):
        raise fail("organ_parent", f"expected -1 or organ indices in [0, {k})")
    thermal_time = take("thermal_time", "f", 1, "(T,) float64 degree-days")
    if thermal_time.shape != (T,):
        raise fail("thermal_time", f"expected shape ({T},), got {thermal_time.shape}")
    if not (np.isfinite(thermal_time).all() and np.all(np.diff(thermal_time) > 0)):
        raise fail("thermal_time", "expected finite, strictly increasing values")
    zadoks = take("zadoks", "f", 1, "(T,) float64 Zadoks codes")
    if zadoks.shape != (T,) or not np.isfinite(zadoks).all():
        raise fail("zadoks", f"expected ({T},) finite values, got shape {zadoks.shape}")
    present = take("present", "b", 2, "(T, k) bool")
    if present.shape != (T, k):
        raise fail("present", f"expected shape ({T}, {k}), got {present.shape}")
    if "organ_colour" in arrays:
        organ_colour = take("organ_colour", "f", 3, "(T, k, 3) float32 linear RGB")
        if organ_colour.shape != (T, k, 3):
            raise fail("organ_colour", f"expected shape ({T}, {k}, 3), got {organ_colour.shape}")
        if not (np.isfinite(organ_colour).all() and organ_colour.min() >= 0 and organ_colour.max() <= 1):
            raise fail("organ_colour", "expected values in [0, 1]")
    else:
        organ_colour = np.broadcast_to(np.asarray(DEFAULT_COLOUR, np.float32), (T, k, 3))
    if faces.size:
        face_organs = vertex_organ[faces]
        if not (face_organs == face_organs[:, :1]).all():
            raise fail("faces", "expected every face to join vertices of one organ")
    return EarRun(vertices=vertices, faces=faces, vertex_organ=vertex_organ, organ_type=organ_type,
                  organ_name=organ_name, organ_parent=organ_parent, thermal_time=thermal_time,
                  zadoks=zadoks, present=present, organ_colour=organ_colour,
                  organ_extras=tuple({} for _ in range(k)))
