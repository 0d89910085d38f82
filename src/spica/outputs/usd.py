"""``ear.usdc``: the run as USD with time-sampled points (optional, needs ``usd-core``).

One ``UsdGeom.Mesh`` per organ under ``/Ear``; prim names are the organ names with ``.``
replaced by ``_`` (USD names cannot hold dots) and the organ name, type and parent are kept
as ``spica:*`` attributes. ``points``, ``extent`` and the constant ``displayColor`` (linear
RGB, as USD expects) are sampled at every frame; ``visibility`` is ``invisible`` before an
organ emerges. Time code f is frame f, at 24 codes per second; the stage is in millimetres
(``metersPerUnit`` 0.001) with +z up.
"""

from __future__ import annotations

from os import PathLike
from pathlib import Path

import numpy as np

from spica.errors import MissingDependencyError
from spica.outputs.gltf import FRAMES_PER_SECOND, organ_layout
from spica.run import EarRun

__all__ = ["write_usd", "usd_available"]


def usd_available() -> bool:
    """Whether ``pxr`` (the ``usd-core`` package) can be imported."""
    try:
        import pxr  # noqa: F401
    except ImportError:
        return False
    return True


def write_usd(run: EarRun, path: str | PathLike) -> Path:
    """Write the run to ``path`` (``.usdc`` binary, or ``.usda`` text by the suffix).

    Raises
    ------
    MissingDependencyError
        ``usd-core`` is not installed (``pip install 'spica[usd]'``).
    """
    try:
        from pxr import Usd, UsdGeom
    except ImportError:
        raise MissingDependencyError("USD output needs usd-core: pip install 'spica[usd]'") from None
    path = Path(path)
    stage = Usd.Stage.CreateNew(str(path))
    stage.SetStartTimeCode(0)
    stage.SetEndTimeCode(run.n_frames - 1)
    stage.SetTimeCodesPerSecond(FRAMES_PER_SECOND)
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.z)
    UsdGeom.SetStageMetersPerUnit(stage, 0.001)
    root = UsdGeom.Xform.Define(stage, "/Ear")
    stage.SetDefaultPrim(root.GetPrim())
    order, vertex_start, faces, face_start = organ_layout(run)
    vertices = run.vertices[:, order]
    _define_organs(run, stage, vertices, vertex_start, faces, face_start)
    stage.GetRootLayer().Save()
    return path


def _define_organs(run, stage, vertices, vertex_start, faces, face_start) -> None:
    from pxr import Gf, Sdf, Usd, UsdGeom, Vt

    for organ in range(run.n_organs):
        start, stop = int(vertex_start[organ]), int(vertex_start[organ + 1])
        organ_faces = faces[face_start[organ]:face_start[organ + 1]] - start
        if stop == start or organ_faces.size == 0:
            continue
        name = str(run.organ_name[organ])
        mesh = UsdGeom.Mesh.Define(stage, f"/Ear/{name.replace('.', '_')}")
        prim = mesh.GetPrim()
        prim.CreateAttribute("spica:name", Sdf.ValueTypeNames.String).Set(name)
        prim.CreateAttribute("spica:organ_type", Sdf.ValueTypeNames.String).Set(str(run.organ_type[organ]))
        parent = int(run.organ_parent[organ])
        prim.CreateAttribute("spica:parent", Sdf.ValueTypeNames.String).Set(
            str(run.organ_name[parent]) if parent >= 0 else "")
        mesh.CreateSubdivisionSchemeAttr().Set(UsdGeom.Tokens.none)
        mesh.CreateFaceVertexCountsAttr().Set(Vt.IntArray.FromNumpy(np.full(len(organ_faces), 3, np.int32)))
        mesh.CreateFaceVertexIndicesAttr().Set(Vt.IntArray.FromNumpy(organ_faces.astype(np.int32).ravel()))
        points, extent = mesh.CreatePointsAttr(), mesh.CreateExtentAttr()
        colour = mesh.CreateDisplayColorPrimvar(UsdGeom.Tokens.constant)
        visibility = mesh.CreateVisibilityAttr()
        organ_points = vertices[:, start:stop]
        low, high = organ_points.min(axis=1), organ_points.max(axis=1)
        previous_visible = None
        for frame in range(run.n_frames):
            time = Usd.TimeCode(frame)
            points.Set(Vt.Vec3fArray.FromNumpy(np.ascontiguousarray(organ_points[frame])), time)
            extent.Set(Vt.Vec3fArray([Gf.Vec3f(*low[frame].tolist()), Gf.Vec3f(*high[frame].tolist())]), time)
            colour.Set(Vt.Vec3fArray([Gf.Vec3f(*run.organ_colour[frame, organ].tolist())]), time)
            visible = bool(run.present[frame, organ])
            if visible != previous_visible:  # visibility is held between samples
                visibility.Set(UsdGeom.Tokens.inherited if visible else UsdGeom.Tokens.invisible, time)
                previous_visible = visible
