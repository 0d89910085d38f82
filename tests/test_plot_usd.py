"""plot.usdc read back with pxr: stage metadata, instanceable prims sharing prototypes, one instance per
culm part and one organ per plot.json organ, geometry and colours against the stage OBJ.

The plot is conftest's small_plot_folder (spica plot through its CLI, 4 frames, draft); the oracle for the
geometry is ``stages/<stage>.obj``, written by another path (PlotRun.culm_parts) than plot.usdc.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

pxr = pytest.importorskip("pxr", reason="usd-core is an optional extra")
from pxr import Usd, UsdGeom, UsdValidation  # noqa: E402

from hypothesis import given  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from spica.outputs.plot_usd import culm_time_shift, write_plot_usd  # noqa: E402

# the tests on the plot are slow: it is grown once per session, in minutes on a busy machine


@pytest.fixture(scope="module")
def plot(small_plot_folder):
    document = json.loads((small_plot_folder / "plot.json").read_text())
    stage = Usd.Stage.Open(str(small_plot_folder / "plot.usdc"))
    return {"folder": small_plot_folder, "json": document, "stage": stage,
            "culms": [c for c in document["culms"] if not c["crowded_out"]]}


def _culm_prim(stage, culm_id):
    plant, own = culm_id.split(".")
    return stage.GetPrimAtPath(f"/Plot/{plant}/{own}")


def _organ_meshes(culm_prim):
    """{plot name: mesh prim} of the culm's organs, through its instances (instance proxies)."""
    culm_name = culm_prim.GetAttribute("spica:name").Get()
    meshes = {}
    for prim in Usd.PrimRange(culm_prim, Usd.TraverseInstanceProxies()):
        if prim.IsA(UsdGeom.Mesh):
            meshes[f"{culm_name}.{prim.GetAttribute('spica:name').Get()}"] = prim
    return meshes


def _world_points(prim, frame):
    points = np.asarray(UsdGeom.Mesh(prim).GetPointsAttr().Get(Usd.TimeCode(frame)), dtype=np.float64)
    matrix = np.asarray(UsdGeom.Xformable(prim).ComputeLocalToWorldTransform(Usd.TimeCode(frame)), dtype=np.float64)
    return points @ matrix[:3, :3] + matrix[3, :3]  # USD's row vectors


def _obj_groups(path):
    """{group: (vertices (n, 3) m, colour (3,))} of a stage OBJ read line by line (``o``, ``v``, ``usemtl``; the
    ``.mtl``'s ``Kd``): the file as any mesh tool sees it, not spica's arrays."""
    colours, material = {}, None
    for line in path.with_suffix(".mtl").read_text().splitlines():
        if line.startswith("newmtl "):
            material = line.split()[1]
        elif line.startswith("Kd "):
            colours[material] = np.array(line.split()[1:], dtype=np.float64)
    groups: dict = {}
    name = None
    for line in path.read_text().splitlines():
        if line.startswith("o "):
            name = line[2:]
            groups[name] = ([], None)
        elif line.startswith("v "):
            groups[name][0].append(line[2:])
        elif line.startswith("usemtl "):
            groups[name] = (groups[name][0], colours[line.split()[1]])
    return {name: (np.array([v.split() for v in vertices], dtype=np.float64), colour)
            for name, (vertices, colour) in groups.items()}


@pytest.mark.slow
def test_the_stage_opens_in_metres_z_up_over_the_plots_frames(plot):
    stage = plot["stage"]
    assert UsdGeom.GetStageUpAxis(stage) == UsdGeom.Tokens.z
    assert UsdGeom.GetStageMetersPerUnit(stage) == 1.0
    frames = len(plot["json"]["frames"]["thermal_time"])
    assert stage.GetStartTimeCode() == 0 and stage.GetEndTimeCode() == frames - 1
    assert stage.GetDefaultPrim().GetPath() == "/Plot"
    errors = UsdValidation.ValidationContext(
        UsdValidation.ValidationRegistry().GetOrLoadAllValidators()).Validate(stage)
    assert not errors, [error.GetMessage() for error in errors]


@pytest.mark.slow
def test_every_culm_is_a_prim_of_instances_and_its_organs_are_plot_jsons(plot):
    stage = plot["stage"]
    placed = [p for p in stage.Traverse() if p.GetAttribute("spica:plant").IsValid()]
    assert sorted(p.GetAttribute("spica:name").Get() for p in placed) == sorted(c["id"] for c in plot["culms"])
    for culm in plot["culms"]:
        prim = _culm_prim(stage, culm["id"])
        assert prim.GetAttribute("spica:name").Get() == culm["id"] and prim.GetAttribute("spica:ear").Get() == culm["ear"]
        parts = prim.GetChildren()
        assert parts and all(part.IsInstance() for part in parts)
        # the prim names are valid USD names; the spica name rides along
        assert all(part.GetAttribute("spica:name").Get() == f"{culm['id']}.{part.GetName()}".replace("_", ".")
                   for part in parts if part.GetName() not in ("ear", "leaf"))
        assert sorted(_organ_meshes(prim)) == sorted(culm["organs"]), culm["id"]
    # nothing drawn outside the culms: the prototypes' sources are abstract
    assert stage.GetPrimAtPath("/Prototypes").IsAbstract()
    assert not [p for p in stage.Traverse() if p.IsA(UsdGeom.Mesh)]


@pytest.mark.slow
def test_instances_share_prototypes_each_distinct_shape_once(plot):
    stage = plot["stage"]
    by_source: dict = {}
    for culm in plot["culms"]:
        prim = _culm_prim(stage, culm["id"])
        shift = prim.GetAttribute("spica:time_shift").Get()
        for part in prim.GetChildren():
            reference = part.GetMetadata("references").GetAddedOrExplicitItems()[0]
            key = (str(reference.primPath), reference.layerOffset.offset)
            assert reference.layerOffset.offset in (0, shift)
            by_source.setdefault(key, set()).add(str(part.GetPrototype().GetPath()))
    # one USD prototype per source prim and time shift, and a source prim exists once per distinct shape
    assert all(len(prototypes) == 1 for prototypes in by_source.values())
    sources = {source for source, _ in by_source}
    n_ears = len(plot["json"]["distinct_ears"])
    assert {s for s in sources if s.startswith("/Prototypes/ear_") and not s.endswith("_leaf")} <= {
        f"/Prototypes/ear_{d}" for d in range(n_ears)}
    assert len(stage.GetPrototypes()) == len(by_source) < sum(len(_culm_prim(stage, c["id"]).GetChildren())
                                                              for c in plot["culms"])
    shared = [key for key, prototypes in by_source.items()
              if sum(1 for c in plot["culms"] for part in _culm_prim(stage, c["id"]).GetChildren()
                     if str(part.GetPrototype().GetPath()) in prototypes) > 1]
    assert shared  # a stem organ of one culm shape is the same prototype on every culm of that shape


@pytest.mark.slow
def test_every_organ_at_every_stage_is_the_stage_objs_in_metres(plot):
    stage = plot["stage"]
    stage_frames = plot["json"]["frames"]["stage_frames"]
    organs = {}
    for culm in plot["culms"]:
        organs.update(_organ_meshes(_culm_prim(stage, culm["id"])))
    blades = {}
    for stage_name, frame in stage_frames.items():
        groups = _obj_groups(plot["folder"] / "stages" / f"{stage_name}.obj")
        shown = {name for name, prim in organs.items()
                 if UsdGeom.Imageable(prim).ComputeVisibility(Usd.TimeCode(frame)) != UsdGeom.Tokens.invisible}
        assert shown == set(groups), stage_name
        for name in shown:
            points, colour = _world_points(organs[name], frame), groups[name][1]
            expected = groups[name][0]
            primvar = UsdGeom.PrimvarsAPI(organs[name]).FindPrimvarWithInheritance("displayColor")
            assert np.allclose(np.asarray(primvar.Get(Usd.TimeCode(frame)))[0], colour, atol=1.5 / 255), name
            if ".blade." in name:
                blades.setdefault(name, {})[stage_name] = (points, expected)
                continue
            # the OBJ's 6 decimals (1 um) against float32 metres
            assert points.shape == expected.shape and np.abs(points - expected).max() < 2e-6, (stage_name, name)
    # blades: as the stage OBJ at heading and at maturity; between, a blend of two successive key poses of the
    # blade's culm shape (the blade's pose at the plot's reference green fraction), each pose placed as the
    # culm places the blade (plot_frames.npz)
    assert blades
    from spica.outputs.plot_frames import read_plot_folder
    from spica.run import transform_points

    run, _ = read_plot_folder(plot["folder"])
    exact = {stage_frames["heading"], stage_frames["maturity"]}
    blends = 0
    for name, at in blades.items():
        plant, own, _, rank = name.split(".")
        culm = run.culm_ids.index(f"{plant}.{own}")
        mesh = run.culm_meshes[run.culm_shape[culm]]
        organ = int(np.flatnonzero(mesh.organ_name == f"blade.{rank}")[0])
        used = np.flatnonzero(mesh.vertex_organ == organ)
        poses = []
        for green in mesh.pose_green:
            organ_green = np.ones(mesh.n_organs)
            organ_green[organ] = green
            points = mesh.vertices_at(organ_green, run.organ_turn[culm, :mesh.n_organs])[used]
            poses.append(transform_points(points, run.culm_transform[culm]) * 0.001)
        for stage_name, (points, expected) in at.items():
            if stage_frames[stage_name] in exact:
                assert np.abs(points - expected).max() < 2e-6, (stage_name, name)
                continue
            residuals = []
            for first, second in zip(poses[:-1], poses[1:]):
                span = (first - second).ravel()
                weight = float(np.clip(np.dot((points - second).ravel(), span) / max(np.dot(span, span), 1e-30), 0, 1))
                residuals.append(np.abs(points - (second + weight * (first - second))).max())
            assert min(residuals) < 2e-6, (stage_name, name, residuals)
            blends += 1
    assert blends


@given(st.integers(1, 30), st.integers(-40, 40))
def test_a_whole_frame_shift_is_found_again(n_frames, shift):
    """The shift found reproduces the clamped mapping exactly (several shifts may, when all frames clamp)."""
    ear_frame = np.clip(np.arange(n_frames) - shift, 0, n_frames - 1)
    found = culm_time_shift(ear_frame, n_frames)
    assert np.array_equal(np.clip(np.arange(n_frames) - found, 0, n_frames - 1), ear_frame)
    assert abs(found) <= abs(shift)


def test_a_failed_write_leaves_the_old_file_and_no_temporary(tmp_path, monkeypatch):
    import spica.outputs.plot_usd as plot_usd

    path = tmp_path / "plot.usdc"
    path.write_bytes(b"the previous plot")

    def broken(run, target):
        target.write_bytes(b"half a stage")
        raise OSError("disk full")

    monkeypatch.setattr(plot_usd, "_stage", broken)
    with pytest.raises(OSError, match="disk full"):
        write_plot_usd(None, path)
    assert path.read_bytes() == b"the previous plot" and sorted(tmp_path.iterdir()) == [path]
