"""``plot.usdc``: the plot as USD with native instancing (optional, needs ``usd-core``).

Units and axes: metres (``metersPerUnit`` 1) and +z up (``upAxis`` Z), the plot frame of ``plot.json``
and ``stages/*.obj`` (and the ear's ``ear.usdc``, which is in millimetres): a point of the stage is the
plot's point times 0.001, with no axis swap. glTF mandates +Y; USD lets a stage declare its axis, and
readers that work in +Y (Houdini, usdview's camera) turn it. Time code f is plot frame f, at 24 codes
per second.

Prototypes, each distinct organ-shape mesh once, under the abstract ``class`` prim ``/Prototypes`` (not
drawn): ``ear_<d>`` (every organ of distinct ear d but its flag leaf, one ``Mesh`` each), ``ear_<d>_leaf``
(its flag leaf, which a culm may turn) and ``culm_<s>_<organ>`` (one organ of distinct culm shape s:
``internode_<r>``, ``sheath_<r>``, ``blade_<r>``). An ear prototype's points, extent, colour and visibility
are sampled at every frame of its ear (time code = ear frame, as in ``ear.usdc``); a blade's points at every
plot frame of a culm heading at the plot's reference (its green fraction); internodes and sheaths do
not move.

Instances: ``/Plot/<plant>/<culm>`` (an ``Xform``: the culm's place, azimuth, lean and turn) holds one
instanceable prim per part it keeps: ``ear``, ``leaf`` (turned about its ligule) and one per organ of its
culm shape (a blade turned about its collar), each referencing its prototype. A culm's development is a
whole number of frames behind or ahead of the reference (``spica:time_shift``): the references of its
ear, leaf and blades carry that layer offset, so every culm with the same ear and shift shares one USD
prototype. Its stem and blade colours are exact per culm: a constant ``primvars:displayColor`` sampled on
the instance, which the prototype's mesh (that authors none) inherits.

Names: USD names cannot hold dots, so a prim is named by its spica name with ``_`` for ``.``, and every
mesh keeps the organ's name in ``spica:name`` (``floret.16000``), every culm its id (``p012.c1``): an
organ's plot name (``p012.c1.floret.16000``, as in ``plot.json`` and the stage OBJ) is its culm's
``spica:name``, a dot, its mesh's. A culm's ``spica:ear_frames`` lists the frame of its ear it shows at
each plot frame.

What is exact: at every plot frame, an ear and flag leaf whose frames are a whole-frame shift of the plot's
(always, when its ear has the plot's schedule) and every colour of the stem and blades. A blade's droop is
that of its shift's frame: the culm's heading offset rounded to whole frames, as its ear's frame is.
"""

from __future__ import annotations

import tempfile
from os import PathLike
from pathlib import Path

import numpy as np

from spica.atomic import write_atomic
from spica.outputs.gltf import FRAMES_PER_SECOND
from spica.outputs.usd import define_sampled_mesh, prim_name, pxr_modules
from spica.run import PlotRun

__all__ = ["write_plot_usd", "plot_usd_bytes", "culm_time_shift"]

_METRES_PER_MM = 0.001


def culm_time_shift(ear_frame: np.ndarray, n_ear_frames: int) -> int:
    """The whole-frame shift n for which ``clip(f - n, 0, E - 1)`` best matches a culm's ear frames.

    Parameters
    ----------
    ear_frame : (F,) int
        The frame of its ear a culm shows at each plot frame (``PlotRun.ear_frame[:, c]``).
    n_ear_frames : int
        E, its ear's number of frames.

    Returns
    -------
    int
        The shift matching the most frames; of equals, the smallest in magnitude.
    """
    ear_frame = np.asarray(ear_frame, dtype=np.int64)
    frames = np.arange(len(ear_frame))
    candidates = sorted(set((frames - ear_frame).tolist()) | {0}, key=lambda n: (abs(n), n))
    misses = [int(np.count_nonzero(np.clip(frames - n, 0, n_ear_frames - 1) != ear_frame)) for n in candidates]
    return int(candidates[int(np.argmin(misses))])


def _metres(transform: np.ndarray) -> np.ndarray:
    """A (4, 4) transform in millimetres as the same transform in metres."""
    out = np.array(transform, dtype=np.float64)
    out[:3, 3] *= _METRES_PER_MM
    return out


def _set_transform(xformable, transform: np.ndarray) -> None:
    """A single matrix op (USD's row-vector convention: the transpose of spica's); none for the identity."""
    from pxr import Gf

    if np.array_equal(transform, np.eye(4)):
        return
    xformable.AddTransformOp().Set(Gf.Matrix4d(np.asarray(transform, dtype=np.float64).T.tolist()))


def _string(prim, name: str, value: str) -> None:
    from pxr import Sdf

    prim.CreateAttribute(name, Sdf.ValueTypeNames.String).Set(value)


def _ear_prototypes(stage, run: PlotRun) -> None:
    """``/Prototypes/ear_<d>`` and ``ear_<d>_leaf``: every organ of each distinct ear, sampled at its frames."""
    from pxr import UsdGeom

    for d, ear in enumerate(run.ears):
        is_leaf = ear.organ_type == "leaf"
        face_organ = ear.vertex_organ[ear.faces[:, 0]]
        for part, organs in ((f"ear_{d}", np.flatnonzero(~is_leaf)), (f"ear_{d}_leaf", np.flatnonzero(is_leaf))):
            UsdGeom.Xform.Define(stage, f"/Prototypes/{part}")
            for organ in organs.tolist():
                used = np.flatnonzero(ear.vertex_organ == organ)
                own = ear.faces[face_organ == organ]
                if not len(used) or not len(own):
                    continue
                local = np.searchsorted(used, own)
                parent = int(ear.organ_parent[organ])
                name = str(ear.organ_name[organ])
                define_sampled_mesh(stage, f"/Prototypes/{part}/{prim_name(name)}", local,
                                    ear.vertices[:, used] * _METRES_PER_MM, ear.organ_colour[:, organ],
                                    ear.present[:, organ],
                                    {"spica:name": name, "spica:organ_type": str(ear.organ_type[organ]),
                                     "spica:parent": str(ear.organ_name[parent]) if parent >= 0 else ""})


def _culm_prototypes(stage, run: PlotRun) -> None:
    """``/Prototypes/culm_<s>_<organ>``: each organ of each culm shape; a blade's points at every plot frame."""
    from pxr import UsdGeom

    from spica.canopy.blades import green_fraction

    reference_time = np.clip(run.thermal_time, 0.0, None)  # a culm heading at the plot's reference
    for s, mesh in enumerate(run.culm_meshes):
        face_organ = mesh.vertex_organ[mesh.faces[:, 0]]
        for organ in range(mesh.n_organs):
            name = str(mesh.organ_name[organ])
            used = np.flatnonzero(mesh.vertex_organ == organ)
            own = mesh.faces[face_organ == organ]
            prototype = f"/Prototypes/culm_{s}_{prim_name(name)}"
            UsdGeom.Xform.Define(stage, prototype)
            if mesh.organ_type[organ] == "blade":
                green = green_fraction(reference_time, int(mesh.organ_rank[organ]))
                organ_green = np.zeros((len(green), mesh.n_organs))
                organ_green[:, organ] = green
                points = np.stack([mesh.vertices_at(g)[used] for g in organ_green])
            else:
                points = mesh.green_vertices[used][None].astype(np.float64)
            define_sampled_mesh(stage, f"{prototype}/{prim_name(name)}", np.searchsorted(used, own),
                                points * _METRES_PER_MM, None, None,
                                {"spica:name": name, "spica:organ_type": str(mesh.organ_type[organ]), "spica:parent": ""})


def _instance(stage, path: str, prototype: str, transform: np.ndarray, shift: int, name: str):
    """An instanceable prim at ``path`` referencing ``prototype``, its time ``shift`` frames later."""
    from pxr import Sdf, UsdGeom

    xform = UsdGeom.Xform.Define(stage, path)
    prim = xform.GetPrim()
    prim.GetReferences().AddInternalReference(prototype, Sdf.LayerOffset(offset=float(shift)) if shift
                                              else Sdf.LayerOffset())
    prim.SetInstanceable(True)
    _set_transform(xform, transform)
    _string(prim, "spica:name", name)
    return xform


def _culms(stage, run: PlotRun) -> None:
    from pxr import Sdf, Usd, UsdGeom, Vt

    plants = set()
    for c in np.flatnonzero(run.culm_kept).tolist():
        culm_id = run.culm_ids[c]
        plant_id, _, own = culm_id.partition(".")
        plant_path = f"/Plot/{prim_name(plant_id)}"
        if plant_id not in plants:
            plants.add(plant_id)
            _string(UsdGeom.Xform.Define(stage, plant_path).GetPrim(), "spica:name", plant_id)
        d, s = int(run.culm_ear[c]), int(run.culm_shape[c])
        ear = run.ears[d]
        shift = culm_time_shift(run.ear_frame[:, c], ear.n_frames)
        culm_path = f"{plant_path}/{prim_name(own)}"
        culm = UsdGeom.Xform.Define(stage, culm_path)
        _set_transform(culm, _metres(run.culm_transform[c]))
        prim = culm.GetPrim()
        _string(prim, "spica:name", culm_id)
        _string(prim, "spica:plant", plant_id)
        prim.CreateAttribute("spica:ear", Sdf.ValueTypeNames.Int).Set(d)
        prim.CreateAttribute("spica:culm_shape", Sdf.ValueTypeNames.Int).Set(s)
        prim.CreateAttribute("spica:time_shift", Sdf.ValueTypeNames.Int).Set(shift)
        prim.CreateAttribute("spica:ear_frames", Sdf.ValueTypeNames.IntArray).Set(
            Vt.IntArray.FromNumpy(run.ear_frame[:, c].astype(np.int32)))
        mount = run.ear_mount[c]
        _instance(stage, f"{culm_path}/ear", f"/Prototypes/ear_{d}", _metres(mount), shift, f"{culm_id}.ear")
        if run.leaf_kept[c] and (ear.organ_type == "leaf").any():
            _instance(stage, f"{culm_path}/leaf", f"/Prototypes/ear_{d}_leaf",
                      _metres(run.leaf_pivot_transform(c) @ mount), shift, f"{culm_id}.leaf")
        mesh = run.culm_meshes[s]
        colours = np.stack([mesh.colours_at(run.green[f, c][mesh.organ_rank]) for f in range(run.n_frames)])
        for organ in np.flatnonzero(run.organ_kept[c, :mesh.n_organs]).tolist():
            name = str(mesh.organ_name[organ])
            turn = np.eye(4)
            is_blade = mesh.organ_type[organ] == "blade"
            if is_blade and run.organ_turn[c, organ]:
                angle = np.radians(run.organ_turn[c, organ])
                pivot = mesh.organ_pivot[organ]
                turn[:2, :2] = [[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]]
                turn[:3, 3] = pivot - turn[:3, :3] @ pivot
            instance = _instance(stage, f"{culm_path}/{prim_name(name)}", f"/Prototypes/culm_{s}_{prim_name(name)}",
                                 _metres(turn), shift if is_blade else 0, f"{culm_id}.{name}")
            shed = int(run.organ_shed[c, organ])
            if shed < run.n_frames:  # gone from that frame on
                visibility = instance.CreateVisibilityAttr()
                visibility.Set(UsdGeom.Tokens.inherited, Usd.TimeCode(0))
                visibility.Set(UsdGeom.Tokens.invisible, Usd.TimeCode(shed))
            primvar = UsdGeom.PrimvarsAPI(instance.GetPrim()).CreatePrimvar(
                "displayColor", Sdf.ValueTypeNames.Color3fArray, UsdGeom.Tokens.constant)
            for f in range(run.n_frames):
                primvar.Set(Vt.Vec3fArray.FromNumpy(colours[f, organ, None]), Usd.TimeCode(f))


def _stage(run: PlotRun, path: Path):
    """The plot's stage, written to ``path`` (a ``.usdc`` or ``.usda`` by its suffix)."""
    Usd, UsdGeom = pxr_modules()
    from spica._version import __version__

    stage = Usd.Stage.CreateNew(str(path))
    stage.SetStartTimeCode(0)
    stage.SetEndTimeCode(run.n_frames - 1)
    stage.SetTimeCodesPerSecond(FRAMES_PER_SECOND)
    UsdGeom.SetStageUpAxis(stage, UsdGeom.Tokens.z)
    UsdGeom.SetStageMetersPerUnit(stage, 1.0)
    stage.GetRootLayer().customLayerData = {
        "spica:generator": f"spica {__version__}",
        "spica:names": "an organ's plot name is its culm's spica:name, '.', its mesh's spica:name"}
    stage.CreateClassPrim("/Prototypes")
    _ear_prototypes(stage, run)
    _culm_prototypes(stage, run)
    root = UsdGeom.Xform.Define(stage, "/Plot")
    stage.SetDefaultPrim(root.GetPrim())
    _culms(stage, run)
    stage.GetRootLayer().Save()
    return stage


def plot_usd_bytes(run: PlotRun, suffix: str = ".usdc") -> bytes:
    """The bytes of ``plot.usdc`` (or, with ``suffix=".usda"``, the same stage as text).

    Raises
    ------
    MissingDependencyError
        ``usd-core`` is not installed (``pip install 'spica[usd]'``).
    """
    pxr_modules()
    with tempfile.TemporaryDirectory(prefix="spica-usd-") as folder:
        path = Path(folder) / f"plot{suffix}"
        _stage(run, path)
        return path.read_bytes()


def write_plot_usd(run: PlotRun, path: str | PathLike) -> Path:
    """Write the plot to ``path`` (``.usdc``, or ``.usda`` by the suffix) atomically; see the module notes."""
    path = Path(path)
    write_atomic(path, plot_usd_bytes(run, path.suffix or ".usdc"))
    return path
