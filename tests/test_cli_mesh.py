import subprocess
import sys

import pytest
import trimesh

from spica._version import __version__
from spica.cli import main
from spica.surfaces.lstudio import write_surface
from spica.surfaces.templates import floret_surface


def test_version_through_the_console_entry_point():
    result = subprocess.run([sys.executable, "-m", "spica", "--version"], capture_output=True, text=True)
    assert result.returncode == 0 and result.stdout.strip() == f"spica {__version__}"


def test_mesh_floret_writes_obj_in_paper_units_with_report(tmp_path, capsys):
    out = tmp_path / "hull.obj"
    assert main(["mesh", "floret", "--quality", "normal", "--out", str(out), "--report"]) == 0
    text = capsys.readouterr().out
    assert "min angle" in text and "boundary loops     1" in text
    mesh = trimesh.load(out, process=False, force="mesh")
    assert mesh.vertices[:, 2].max() == pytest.approx(425.76) and mesh.vertices[:, 2].min() > -132
    assert len(mesh.faces) > 100


@pytest.mark.parametrize("template", ["leaf", "glume", "awn"])
def test_mesh_other_templates_as_ply(tmp_path, template):
    out = tmp_path / f"{template}.ply"
    assert main(["mesh", template, "--out", str(out), "--quality", "draft"]) == 0
    assert len(trimesh.load(out, process=False).faces) > 10


def test_mesh_a_user_s_file_and_scale(tmp_path):
    path = tmp_path / "grain.s"
    write_surface(path, floret_surface())
    out = tmp_path / "grain.obj"
    assert main(["mesh", str(path), "--out", str(out), "--scale", "0.02"]) == 0
    mesh = trimesh.load(out, process=False, force="mesh")
    assert mesh.vertices[:, 2].max() == pytest.approx(425.76 * 0.02)


def test_lambda_and_eta_from_func_files(tmp_path):
    (tmp_path / "l.func").write_text("fver 1 1\nname: L\nsamples: 0\nflip: off\npoints: 4\n0 0.25\n0.3 0.25\n0.6 0.25\n1 0.25\n")
    (tmp_path / "e.func").write_text("fver 1 1\nname: E\nsamples: 0\nflip: off\npoints: 4\n0 3\n0.3 3\n0.6 3\n1 3\n")
    out = tmp_path / "h.obj"
    assert main(["mesh", "floret", "--lambda", str(tmp_path / "l.func"), "--eta", str(tmp_path / "e.func"),
                 "--out", str(out)]) == 0
    assert len(trimesh.load(out, process=False, force="mesh").vertices) == 8 * 4 + 1


@pytest.mark.parametrize("arguments, message", [
    (["mesh", "wheat"], "TEMPLATE: expected a built-in template"),
    (["mesh", "floret", "--out", "/nonexistent-folder/x.obj"], "folder does not exist"),
    (["mesh", "floret", "--out", "x.stl"], "expected a .obj or .ply"),
    (["mesh", "floret", "--scale", "-2"], "--scale: expected a positive number"),
    (["mesh", "floret", "--quality", "ultra"], "invalid choice"),
    (["mesh", "missing.s"], "cannot read surface file"),
])
def test_bad_input_exits_2_with_one_line(tmp_path, monkeypatch, capsys, arguments, message):
    monkeypatch.chdir(tmp_path)
    assert main(arguments) == 2
    error = capsys.readouterr().err
    assert message in error and len(error.strip().splitlines()) == 1 and "Traceback" not in error
    assert not any(tmp_path.iterdir())  # nothing half-written
