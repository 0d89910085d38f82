"""``run.json``: the reproducibility record of a run.

Keys come in a fixed order: ``generator``, ``version``, ``seed``, ``config`` (as resolved by
the pipeline), ``lsystem_sha256``, ``frames``, ``n_vertices``, ``n_faces``, ``organs``
(count per organ type, in :data:`spica.run.ORGAN_TYPES` order), ``collisions``
(``candidates``, ``contacts``, ``resolved``, ``held``), ``timings`` (seconds per pipeline
stage, in pipeline order), then ``stage_frames``, ``files`` and any further metadata keys,
sorted. The ``generator`` key marks a folder as spica output, so the writer may replace it.
"""

from __future__ import annotations

import json
import math
from os import PathLike
from pathlib import Path
from typing import Any, Mapping

import numpy as np

from spica._version import __version__
from spica.run import ORGAN_TYPES, EarRun

__all__ = ["build_manifest", "write_manifest", "GENERATOR", "SYNTH_KIND", "REQUIRED_METADATA", "COLLISION_COUNTS"]

GENERATOR = "spica"
#: ``kind`` of the ``dataset.json`` of a ``spica synth`` dataset
SYNTH_KIND = "synth"
#: metadata keys the pipeline must supply
REQUIRED_METADATA = ("seed", "config", "lsystem_sha256", "collisions", "timings")
COLLISION_COUNTS = ("candidates", "contacts", "resolved", "held")


def _plain(value: Any) -> Any:
    """JSON-able copy: numpy scalars and arrays to Python, NaN and inf to None, paths to str."""
    kind = type(value)  # the plain types first: a check against typing's Mapping is slow
    if kind is float:
        return value if math.isfinite(value) else None
    if kind is int or kind is str or kind is bool or value is None:
        return value
    if kind is dict or isinstance(value, Mapping):
        return {str(key): _plain(item) for key, item in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(item) for item in value]
    if isinstance(value, np.ndarray):
        return _plain(value.tolist())
    if isinstance(value, np.generic):
        return _plain(value.item())
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, PathLike):
        return str(value)
    if value is None or isinstance(value, (bool, int, str)):
        return value
    raise TypeError(f"run metadata holds a {type(value).__name__}, which JSON cannot store")


def build_manifest(run: EarRun, *, files: list[str] | None = None,
                   extra_timings: Mapping[str, float] | None = None) -> dict[str, Any]:
    """The content of ``run.json``.

    Parameters
    ----------
    run : EarRun
        Its ``metadata`` must hold :data:`REQUIRED_METADATA`; ``collisions`` must hold
        :data:`COLLISION_COUNTS`.
    files : list of str, optional
        Output files, relative to the output folder.
    extra_timings : mapping of str -> float, optional
        Further stages (the writers) appended to ``timings``.

    Returns
    -------
    dict
        Ordered as the module docstring says; only JSON types.

    Raises
    ------
    ValueError
        Metadata keys or collision counts are missing.
    """
    metadata = dict(run.metadata)
    missing = [key for key in REQUIRED_METADATA if key not in metadata]
    if missing:
        raise ValueError(f"run metadata lacks {', '.join(missing)} (needed for run.json)")
    collisions = dict(metadata.pop("collisions"))
    missing = [key for key in COLLISION_COUNTS if key not in collisions]
    if missing:
        raise ValueError(f"run metadata 'collisions' lacks {', '.join(missing)}")
    types = run.organ_type.tolist()
    timings = {str(stage): float(seconds) for stage, seconds in metadata.pop("timings").items()}
    timings.update({str(stage): float(seconds) for stage, seconds in (extra_timings or {}).items()})
    manifest: dict[str, Any] = {
        "generator": GENERATOR,
        "version": str(metadata.pop("version", __version__)),
        "seed": metadata.pop("seed"),
        "config": metadata.pop("config"),
        "lsystem_sha256": metadata.pop("lsystem_sha256"),
        "frames": run.n_frames,
        "n_vertices": int(run.vertices.shape[1]),
        "n_faces": int(run.faces.shape[0]),
        "organs": {organ_type: types.count(organ_type) for organ_type in ORGAN_TYPES},
        "collisions": {key: int(collisions.pop(key)) for key in COLLISION_COUNTS} | {
            key: collisions[key] for key in sorted(collisions)},
        "timings": {stage: round(seconds, 6) for stage, seconds in timings.items()},
    }
    if "stage_frames" in metadata:
        manifest["stage_frames"] = {str(stage): int(frame)
                                    for stage, frame in metadata.pop("stage_frames").items()}
    if files is not None:
        manifest["files"] = sorted(files)
    for key in sorted(metadata):
        manifest[str(key)] = metadata[key]
    return _plain(manifest)


def write_manifest(run: EarRun, path: str | PathLike, **options) -> Path:
    """Write ``run.json`` (:func:`build_manifest` with ``options``); returns ``path``."""
    path = Path(path)
    text = json.dumps(build_manifest(run, **options), indent=2, ensure_ascii=False, allow_nan=False)
    path.write_bytes((text + "\n").encode("utf-8"))
    return path
