"""Stage meshes ``stages/<stage>.obj`` + ``.mtl``: the ear at one frame, one group per organ.

Every organ present at the frame is an object and group named ``<type>.<id>`` with its own
vertices, area-weighted vertex normals and faces, and uses the material of its colour at
that frame (organs of one colour share a material). ``Kd`` is the pipeline's linear RGB, as
Blender's importer reads it. Coordinates are millimetres with 6 decimals, finer than float32 at ear sizes.
"""

from __future__ import annotations

from os import PathLike
from pathlib import Path

import numpy as np

from spica._version import __version__
from spica.outputs.gltf import organ_layout, vertex_normals
from spica.outputs.stages import stage_frames
from spica.run import EarRun

__all__ = ["write_stage_obj", "write_stage_meshes"]


def _lines(prefix: str, rows: np.ndarray, number: str) -> str:
    if rows.size == 0:
        return ""
    template = f"{prefix} {number} {number} {number}\n" * rows.shape[0]
    return template % tuple(rows.ravel().tolist())


def write_stage_obj(run: EarRun, frame: int, path: str | PathLike, *, stage: str | None = None) -> Path:
    """Write the ear at ``frame`` to ``path`` (``.obj``) and its materials beside it (``.mtl``).

    Parameters
    ----------
    run : EarRun
        The grown ear.
    frame : int
        Frame index in ``[0, T)``.
    path : str or PathLike
        The ``.obj`` file; the ``.mtl`` gets the same stem.
    stage : str, optional
        Stage name for the header comment.

    Returns
    -------
    Path
        ``path``.
    """
    path = Path(path)
    if not 0 <= frame < run.n_frames:
        raise ValueError(f"frame {frame} outside the run's {run.n_frames} frames")
    order, vertex_start, faces, face_start = organ_layout(run)
    positions = run.vertices[frame, order]
    normals = vertex_normals(positions, faces)
    colours = np.clip(run.organ_colour[frame], 0.0, 1.0)
    material_names: dict[str, str] = {}
    obj = [f"# spica {__version__}: wheat ear at {stage or 'frame ' + str(frame)}\n",
           f"# frame {frame}, thermal time {run.thermal_time[frame]:.3f} degree-days, "
           f"Zadoks {run.zadoks[frame]:.2f}; units mm, +z up the culm\n",
           f"mtllib {path.stem}.mtl\n"]
    written = 0  # OBJ indices are 1-based and global over the file
    for organ in np.flatnonzero(run.present[frame]):
        start, stop = int(vertex_start[organ]), int(vertex_start[organ + 1])
        organ_faces = faces[face_start[organ]:face_start[organ + 1]]
        if stop == start or organ_faces.size == 0:
            continue
        colour = "%.4f %.4f %.4f" % tuple(colours[organ].tolist())
        material = material_names.setdefault(colour, f"colour.{len(material_names)}")
        name = run.organ_name[organ]
        indices = organ_faces - start + written + 1
        obj.append(f"o {name}\ng {name}\nusemtl {material}\n")
        obj.append(_lines("v", positions[start:stop], "%.6f"))
        obj.append(_lines("vn", normals[start:stop], "%.5f"))
        obj.append(_lines("f", np.repeat(indices, 2, axis=1), "%d//%d"))
        written += stop - start
    mtl = [f"# spica {__version__}: materials of {path.name} (Kd in linear RGB)\n"]
    for colour, material in material_names.items():
        mtl.append(f"\nnewmtl {material}\nKa 0.0000 0.0000 0.0000\nKd {colour}\n"
                   "Ks 0.0400 0.0400 0.0400\nNs 20\nd 1\nillum 2\n")
    path.write_text("".join(obj), encoding="utf-8")
    path.with_suffix(".mtl").write_text("".join(mtl), encoding="utf-8")
    return path


def write_stage_meshes(run: EarRun, folder: str | PathLike) -> list[Path]:
    """Write ``<stage>.obj`` + ``.mtl`` into ``folder`` for every stage the run reaches.

    Returns
    -------
    list of Path
        The ``.obj`` files, in stage order.
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    return [write_stage_obj(run, frame, folder / f"{stage}.obj", stage=stage)
            for stage, frame in stage_frames(run).items()]
