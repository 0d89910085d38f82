"""Stage OBJ files: one group per present organ, right counts and area in trimesh, colours per organ."""

import re

import numpy as np
import pytest
import trimesh

from spica.outputs._synthetic import synthetic_ear_run
from spica.outputs.obj import write_stage_meshes, write_stage_obj
from spica.outputs.stages import stage_frames
from spica.run import STAGES


@pytest.fixture(scope="module")
def run():
    return synthetic_ear_run(n_frames=12, n_spikelets=5)


@pytest.fixture(scope="module")
def stage_files(run, tmp_path_factory):
    return write_stage_meshes(run, tmp_path_factory.mktemp("stages"))


def _present_area(run, frame):
    keep = run.present[frame, run.vertex_organ[run.faces[:, 0]]]
    corners = run.vertices[frame].astype(np.float64)[run.faces[keep]]
    return 0.5 * np.linalg.norm(np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]),
                                axis=1).sum()


def test_one_file_per_stage_with_materials(run, stage_files):
    assert [path.stem for path in stage_files] == list(STAGES)
    for path in stage_files:
        assert path.with_suffix(".mtl").is_file()
        assert f"mtllib {path.stem}.mtl" in path.read_text()


@pytest.mark.parametrize("stage", list(STAGES))
def test_groups_counts_and_area(run, stage_files, stage):
    path = next(p for p in stage_files if p.stem == stage)
    frame = stage_frames(run)[stage]
    text = path.read_text()
    present = np.flatnonzero(run.present[frame])
    assert re.findall(r"^g (\S+)$", text, re.M) == run.organ_name[present].tolist()
    assert re.findall(r"^o (\S+)$", text, re.M) == run.organ_name[present].tolist()
    n_vertices = int(np.isin(run.vertex_organ, present).sum())
    n_faces = int(np.isin(run.vertex_organ[run.faces[:, 0]], present).sum())
    mesh = trimesh.load(path, force="mesh", process=False)
    assert len(mesh.vertices) == n_vertices
    assert len(mesh.faces) == n_faces
    assert mesh.area == pytest.approx(_present_area(run, frame), rel=1e-5)
    # the stage geometry is the run's frame (as a set of points: trimesh may regroup by material)
    expected = run.vertices[frame][np.isin(run.vertex_organ, present)]
    assert np.allclose(np.sort(mesh.vertices, axis=0), np.sort(expected, axis=0), rtol=1e-6, atol=6e-7)


def test_late_organs_are_absent_before_they_emerge(run, stage_files):
    heading = stage_files[0].read_text()
    late = run.organ_name[~run.present[0]]
    assert late.size
    for name in late:
        assert f"g {name}\n" not in heading
    assert all(f"g {name}\n" in stage_files[-1].read_text() for name in late)


def test_each_group_uses_its_organ_colour(run, stage_files):
    for path in stage_files:
        frame = stage_frames(run)[path.stem]
        materials = dict(re.findall(r"^newmtl (\S+)\n(?:.*\n)*?Kd (.+)$", path.with_suffix(".mtl").read_text(), re.M))
        groups = re.findall(r"^g (\S+)\nusemtl (\S+)$", path.read_text(), re.M)
        assert groups
        for name, material in groups:
            organ = int(np.flatnonzero(run.organ_name == name)[0])
            kd = np.array(materials[material].split(), dtype=float)
            assert np.allclose(kd, run.organ_colour[frame, organ], atol=5e-5)
        assert len(materials) == len(set(material for _, material in groups))


def test_normals_are_written_per_vertex(run, stage_files):
    text = stage_files[-1].read_text()
    normals = np.array([line.split()[1:] for line in text.splitlines() if line.startswith("vn ")], float)
    vertices = [line for line in text.splitlines() if line.startswith("v ")]
    assert len(normals) == len(vertices)
    assert np.allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-4)


def test_frame_outside_run_is_refused(run, tmp_path):
    with pytest.raises(ValueError, match="outside"):
        write_stage_obj(run, run.n_frames, tmp_path / "x.obj")


def test_stage_frames_from_zadoks_when_metadata_has_none(run):
    bare = type(run)(**{**run.__dict__, "metadata": {}})
    derived = stage_frames(bare)
    for stage, frame in derived.items():
        assert run.zadoks[frame] >= STAGES[stage]
        assert frame == 0 or run.zadoks[frame - 1] < STAGES[stage]


def test_unknown_stage_in_metadata_is_refused(run):
    bad = type(run)(**{**run.__dict__, "metadata": {"stage_frames": {"flowering": 2}}})
    with pytest.raises(ValueError, match="flowering"):
        stage_frames(bad)
