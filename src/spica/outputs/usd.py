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

__all__ = ["write_usd", "usd_available", "pxr_modules", "define_sampled_mesh", "prim_name"]


def usd_available() -> bool:
    """Whether ``pxr`` (the ``usd-core`` package) can be imported."""
    try:
        import pxr  # noqa: F401
    except ImportError:
        return False
    return True


def pxr_modules():
    """``(Usd, UsdGeom)`` of ``pxr``.

    Raises
    ------
    MissingDependencyError
        ``usd-core`` is not installed (``pip install 'spica[usd]'``).
    """
    try:
        from pxr import Usd, UsdGeom
    except ImportError:
        raise MissingDependencyError("USD output needs usd-core: pip install 'spica[usd]'") from None
    return Usd, UsdGeom


def write_usd(run: EarRun, path: str | PathLike) -> Path:
    """Write the run to ``path`` (``.usdc`` binary, or ``.usda`` text by the suffix).

    Raises
    ------
    MissingDependencyError
        ``usd-core`` is not installed (``pip install 'spica[usd]'``).
    """
    Usd, UsdGeom = pxr_modules()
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
    for organ in range(run.n_organs):
        start, stop = int(vertex_start[organ]), int(vertex_start[organ + 1])
        organ_faces = faces[face_start[organ]:face_start[organ + 1]] - start
        if stop == start or organ_faces.size == 0:
            continue
        name = str(run.organ_name[organ])
        parent = int(run.organ_parent[organ])
        define_sampled_mesh(stage, f"/Ear/{prim_name(name)}", organ_faces, vertices[:, start:stop],
                            run.organ_colour[:, organ], run.present[:, organ],
                            {"spica:name": name, "spica:organ_type": str(run.organ_type[organ]),
                             "spica:parent": str(run.organ_name[parent]) if parent >= 0 else ""})


def prim_name(name: str) -> str:
    """A spica name as a USD prim name: its dots (which USD names cannot hold) made ``_``."""
    return name.replace(".", "_")


def define_sampled_mesh(stage, path: str, faces: np.ndarray, points: np.ndarray, colour: np.ndarray | None,
                        visible: np.ndarray | None, names: dict[str, str]):
    """A ``UsdGeom.Mesh`` at ``path`` of triangles, sampled at time codes 0, 1, ...

    Parameters
    ----------
    faces : (m, 3) int
        Triangles into ``points``.
    points : (T, n, 3) float
        The vertices at each time code (``points`` and ``extent`` are sampled at every one); with
        T = 1 they are the attributes' default, without time samples (a mesh that does not move).
    colour : (T, 3) float or None
        Constant ``displayColor`` (linear RGB) at each time code; None leaves it unauthored (a reader
        then takes the one an ancestor, such as an instance, gives).
    visible : (T,) bool or None
        ``visibility`` at each time code, authored where it changes (held between samples); None: always.
    names : dict of str -> str
        String attributes to add (``spica:name``, ...).
    """
    from pxr import Sdf, Usd, UsdGeom, Vt

    mesh = UsdGeom.Mesh.Define(stage, path)
    prim = mesh.GetPrim()
    for attribute, value in names.items():
        prim.CreateAttribute(attribute, Sdf.ValueTypeNames.String).Set(value)
    mesh.CreateSubdivisionSchemeAttr().Set(UsdGeom.Tokens.none)
    mesh.CreateFaceVertexCountsAttr().Set(Vt.IntArray.FromNumpy(np.full(len(faces), 3, np.int32)))
    mesh.CreateFaceVertexIndicesAttr().Set(Vt.IntArray.FromNumpy(np.asarray(faces).astype(np.int32).ravel()))
    points_attribute, extent = mesh.CreatePointsAttr(), mesh.CreateExtentAttr()
    colour_primvar = mesh.CreateDisplayColorPrimvar(UsdGeom.Tokens.constant) if colour is not None else None
    visibility = mesh.CreateVisibilityAttr() if visible is not None else None
    points32 = np.ascontiguousarray(points, dtype=np.float32)
    boxes = np.ascontiguousarray(np.stack([points.min(axis=1), points.max(axis=1)], axis=1), dtype=np.float32)
    sampled = len(points) > 1
    previous_visible = None
    for frame in range(len(points)):
        time = Usd.TimeCode(frame) if sampled else Usd.TimeCode.Default()
        points_attribute.Set(Vt.Vec3fArray.FromNumpy(points32[frame]), time)
        extent.Set(Vt.Vec3fArray.FromNumpy(boxes[frame]), time)
    colours = None if colour is None else np.ascontiguousarray(np.asarray(colour)[:, None], dtype=np.float32)
    for frame in range(len(colours) if colours is not None else 0):
        colour_primvar.Set(Vt.Vec3fArray.FromNumpy(colours[frame]), Usd.TimeCode(frame))
    for frame in range(len(visible) if visible is not None else 0):
        shown = bool(visible[frame])
        if shown != previous_visible:  # visibility is held between samples
            visibility.Set(UsdGeom.Tokens.inherited if shown else UsdGeom.Tokens.invisible, Usd.TimeCode(frame))
            previous_visible = shown
    return mesh
