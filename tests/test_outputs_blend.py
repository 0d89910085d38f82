"""Blender 5.0 (PyPI bpy, in tools/bpy-venv, installed by tools/setup-test-tools.sh) opens the ear.

Imported with Blender's own glTF importer, the stage colours play (materials animated through
KHR_animation_pointer): green at heading, golden at maturity. ``spica export --blend`` also sets
the scene's frame range to the run's, which the importer leaves at 1-250.
"""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from spica.cli import main

BPY_PYTHON = Path(__file__).resolve().parents[1] / "tools" / "bpy-venv" / "bin" / "python"

# runs inside Blender's Python: opens a .blend or imports a .glb, reports range, meshes, colours
INSPECT = r'''
import bpy, json, sys
mode, path = sys.argv[sys.argv.index("--") + 1:]
if mode == "import":
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=path)
else:
    bpy.ops.wm.open_mainfile(filepath=path)
scene = bpy.context.scene
def colour(obj):
    bsdf = next(n for n in obj.active_material.node_tree.nodes if n.bl_idname == "ShaderNodeBsdfPrincipled")
    return list(bsdf.inputs["Base Color"].default_value)[:3]
report = {"range": [scene.frame_start, scene.frame_end], "fps": scene.render.fps / scene.render.fps_base,
          "meshes": sorted(o.name for o in bpy.data.objects if o.type == "MESH"),
          "shape_keys": {o.name: len(o.data.shape_keys.key_blocks) for o in bpy.data.objects
                         if o.type == "MESH" and o.data.shape_keys},
          "frames": int(bpy.data.objects["ear"]["frames"]), "colours": {}}
for frame in (0, report["frames"] - 1):
    scene.frame_set(frame)
    report["colours"][frame] = {o.name: colour(o) for o in bpy.data.objects if o.type == "MESH"}
print("REPORT " + json.dumps(report))
'''


def in_blender(mode: str, path: Path, tmp_path: Path) -> dict:
    if not BPY_PYTHON.exists():
        pytest.fail("bpy not installed: run `bash tools/setup-test-tools.sh`")
    script = tmp_path / "report_scene.py"
    script.write_text(INSPECT)
    result = subprocess.run([str(BPY_PYTHON), str(script), "--", mode, str(path)], capture_output=True,
                            text=True, timeout=600)
    lines = [line for line in result.stdout.splitlines() if line.startswith("REPORT ")]
    assert result.returncode == 0 and lines, result.stderr[-2000:]
    report = json.loads(lines[-1][len("REPORT "):])
    report["colours"] = {int(frame): colours for frame, colours in report["colours"].items()}
    return report


@pytest.fixture(scope="module")
def facts(small_grown_run):
    frames = np.load(small_grown_run / "ear_frames.npz")
    return {"n_frames": len(frames["thermal_time"]), "names": sorted(frames["organ_name"].tolist()),
            "colour": dict(zip(frames["organ_name"].tolist(), frames["organ_colour"].transpose(1, 0, 2))),
            "types": dict(zip(frames["organ_name"].tolist(), frames["organ_type"].tolist()))}


def assert_stage_colours(report, facts):
    last = facts["n_frames"] - 1
    florets = [name for name in report["meshes"] if facts["types"][name] == "floret"]
    assert florets
    for name in report["meshes"]:
        # Blender shows the run's own colour at the first and the last frame (linear RGB)
        for frame in (0, last):
            expected = np.clip(facts["colour"][name][frame], 0, 1)
            assert np.allclose(report["colours"][frame][name], expected, atol=2e-3), (name, frame)
    heading = np.mean([report["colours"][0][name] for name in florets], axis=0)
    mature = np.mean([report["colours"][last][name] for name in florets], axis=0)
    assert heading[1] > heading[0] > heading[2]  # green
    assert mature[0] > mature[1] > mature[2] and mature[0] - mature[2] > 0.25  # golden
    assert mature.sum() > heading.sum() + 0.5


def test_blender_imports_the_glb_with_growing_shapes_and_stage_colours(small_grown_run, facts, tmp_path):
    report = in_blender("import", small_grown_run / "ear.glb", tmp_path)
    assert report["meshes"] == facts["names"]
    assert report["frames"] == facts["n_frames"]
    assert min(report["shape_keys"].values()) >= 2  # basis and the keyframes
    assert_stage_colours(report, facts)


def test_export_blend_sets_the_run_frame_range(small_grown_run, facts, tmp_path, capsys):
    out = tmp_path / "ear.blend"
    assert main(["export", str(small_grown_run), "--blend", str(out), "--blender-python", str(BPY_PYTHON)]) == 0
    assert f"wrote {out}" in capsys.readouterr().out
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]  # no partial file left
    report = in_blender("blend", out, tmp_path)
    assert report["range"] == [0, facts["n_frames"] - 1]
    assert report["fps"] == pytest.approx(24.0)
    assert report["meshes"] == facts["names"]
    assert_stage_colours(report, facts)


def test_export_blend_bad_input_exits_2_in_one_line(small_grown_run, tmp_path):
    for arguments in ([str(tmp_path), "--blend", str(tmp_path / "x.blend")],
                      [str(small_grown_run), "--blend", str(tmp_path / "x.glb")],
                      [str(small_grown_run), "--blend", str(tmp_path / "x.blend"), "--blender-python",
                       str(tmp_path / "no-python")]):
        result = subprocess.run([sys.executable, "-m", "spica", "export", *arguments], capture_output=True,
                                text=True, timeout=60)
        assert result.returncode == 2, arguments
        assert len(result.stderr.strip().splitlines()) == 1 and "Traceback" not in result.stderr
