"""No organ crosses itself and no two unattached organs intersect, at any frame (issue 24, "Must hold").

Checked with IPC Toolkit, independently of spica's own predicates (:mod:`spica.ccd.intersections`):

- itself: every present organ alone is one ``ipctk.CollisionMesh``, and ``ipctk.has_intersections``
  tests its edges against its triangles (edge-triangle pairs that share a vertex are not tested by
  ipctk: a fold shows as an edge through a triangle it does not touch);
- pairs: the triangles of all present organs form one mesh whose collision filter blocks the pairs
  that ``spica check`` skips (the same organ, an organ and its parent: the filter of
  ``test_between_frames``), so that ``has_intersections`` answers for the other pairs.

Pressing with the default ``collisions.press_shape = "flatten"`` compresses a pressed organ's cap
into a band below its contact plane, by a map that is affine on either side of its knee, slides the
vertices of ill-shaped triangles along the plane, and tests exactly the triangles the knee cut or a
slide moved: no organ crosses itself. The seeds and presets also keep every floret and glume
triangle's angles at maturity above half the smallest of the organ's template. The tests here grow with the default:
a draft ear of 12 frames (every frame, and ``spica check`` on its ``ear_frames.npz``), and seeds
0-9 (``spica check`` on every frame, ipctk on every frame of seeds 0-1 and every fourth of the
others), the awnless preset, the lax and dense examples and a fitted ear of the benchmark
(``tests/data/fitted-WATDE0020.toml``, whose florets splay to 47 degrees) (every frame) (the mechanism itself, a band
too narrow folding organs that the next band mends, is in ``test_contact.py``). ``"squash"`` (an affine map) is tested the same way on seed 0. ``"plane"`` snaps the
vertices past the plane onto it and folds 12-30 of the 90 florets of the default run in every
frame: one more test documents that, ``spica check`` naming them.
"""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import ipctk
import numpy as np
import pytest
import trimesh

from spica.cli import main
from spica.commands.mesh import template_mesh
from spica.meshing.quality import mesh_quality
from spica.config import Config, load_config
from spica.lsystem import AWNLESS_PRESET
from spica.outputs import write_ear_frames
from spica.pipeline.ear import grow

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
DATA = Path(__file__).resolve().parent / "data"


def _between_frames():
    """test_between_frames, for its ipctk filter of the skipped organ pairs (tests import by path)."""
    spec = importlib.util.spec_from_file_location("between_frames", Path(__file__).with_name("test_between_frames.py"))
    module = importlib.util.module_from_spec(spec)
    sys.modules.setdefault(spec.name, module)  # its dataclasses look their module up
    spec.loader.exec_module(module)
    return module


_BETWEEN_FRAMES = _between_frames()
_link_colours, _skip_filter = _BETWEEN_FRAMES._link_colours, _BETWEEN_FRAMES._skip_filter


def _organ_mesh(vertices, faces):
    used = np.unique(faces)
    remap = np.full(len(vertices), -1, dtype=np.int64)
    remap[used] = np.arange(len(used))
    own = np.asfortranarray(remap[faces], dtype=np.int32)
    points = np.asfortranarray(vertices[used], dtype=np.float64)
    return ipctk.CollisionMesh(points, np.asfortranarray(ipctk.edges(own), dtype=np.int32), own), points


def self_crossing_organs(vertices, faces, vertex_organ, present) -> list[int]:
    """Organs of one frame ((n, 3) vertices) whose own triangles intersect, by ipctk."""
    face_organ = vertex_organ[faces[:, 0]]
    crossing = []
    for organ in np.flatnonzero(present):
        mesh, points = _organ_mesh(vertices, faces[face_organ == organ])
        if ipctk.has_intersections(mesh, points):
            crossing.append(int(organ))
    return crossing


def organs_intersect(vertices, faces, vertex_organ, organ_parent, present, colours) -> bool:
    """Whether two organs of one frame that are not attached intersect, by ipctk."""
    keep = faces[present[vertex_organ[faces[:, 0]]]]
    used = np.unique(keep)
    mesh, points = _organ_mesh(vertices, keep)
    mesh.can_collide = _skip_filter(vertex_organ[used], organ_parent, colours)
    return bool(ipctk.has_intersections(mesh, points))


def assert_no_organ_crosses_itself(run, frames=None):
    """No present organ of any frame of ``run`` (or of ``frames``) crosses itself (ipctk)."""
    vertices = np.asarray(run.vertices, dtype=np.float64)
    for frame in range(len(vertices)) if frames is None else frames:
        crossing = self_crossing_organs(vertices[frame], run.faces, run.vertex_organ, run.present[frame])
        assert crossing == [], f"frame {frame}: {', '.join(run.organ_name[crossing])} cross themselves"


def smallest_angles(vertices, faces):
    """(m,) smallest corner angle of each triangle, degrees (trimesh's face angles)."""
    return np.degrees(trimesh.Trimesh(vertices, faces, process=False).face_angles.min(axis=1))


def assert_pressed_triangles_keep_half_the_templates_angles(run):
    """At maturity, no floret or glume triangle has an angle under half the smallest of its template
    (the template's figure is ``spica mesh TEMPLATE --report``'s; issue 24, item 1)."""
    mature = np.asarray(run.vertices[-1], dtype=np.float64)
    face_type = run.organ_type[run.vertex_organ[run.faces[:, 0]]]
    for kind in ("floret", "glume"):
        template = mesh_quality(*template_mesh(kind)).min_angle
        worst = smallest_angles(mature, run.faces[face_type == kind]).min()
        assert worst >= template / 2, f"{kind}: worst angle {worst:.2f} deg, template {template:.2f}"


def intersecting_frames(run) -> list[int]:
    """Frames of ``run`` in which two unattached organs intersect (ipctk)."""
    vertices = np.asarray(run.vertices, dtype=np.float64)
    colours = _link_colours(np.asarray(run.organ_parent, dtype=np.int64))
    return [frame for frame in range(len(vertices))
            if organs_intersect(vertices[frame], run.faces, run.vertex_organ, run.organ_parent, run.present[frame],
                                colours)]


def test_ipctk_sees_a_folded_organ_and_organs_that_meet():
    """The oracle itself: a sphere with one vertex pushed through to the other side crosses itself;
    two spheres that overlap intersect unless one is the other's parent."""
    import trimesh

    sphere = trimesh.creation.icosphere(subdivisions=2)
    vertices = np.array(sphere.vertices)
    faces = np.asarray(sphere.faces, dtype=np.int64)
    organ = np.zeros(len(vertices), dtype=np.int64)
    present = np.array([True])
    assert self_crossing_organs(vertices, faces, organ, present) == []
    folded = vertices.copy()
    folded[0] = -1.5 * folded[0]
    assert self_crossing_organs(folded, faces, organ, present) == [0]
    pair = np.concatenate([vertices, vertices + [1.0, 0, 0]])
    both = np.concatenate([faces, faces + len(vertices)])
    owner = np.repeat([0, 1], len(vertices))
    for parent, meets in (([-1, -1], True), ([-1, 0], False)):
        parent = np.array(parent)
        assert organs_intersect(pair, both, owner, parent, np.array([True, True]), _link_colours(parent)) == meets


def squashing(config: Config | None = None) -> Config:
    """``config`` (the defaults) with ``collisions.press_shape = "squash"``."""
    return (config or Config()).with_values(collisions__press_shape="squash")


def spica_check_self(run, folder: Path, capsys) -> tuple[int, str]:
    """Exit code and output of ``spica check`` (which tests each organ against itself) on the
    ``ear_frames.npz`` of ``run``."""
    path = write_ear_frames(run, folder / "ear_frames.npz")
    capsys.readouterr()
    code = main(["check", str(path)])
    return code, capsys.readouterr().out


@pytest.mark.slow
def test_no_organ_of_a_draft_ear_crosses_itself_nor_meets_another(tmp_path, capsys):
    run = grow(seed=0, frames=12, quality="draft")
    assert_no_organ_crosses_itself(run)
    assert intersecting_frames(run) == []
    code, out = spica_check_self(run, tmp_path, capsys)
    assert code == 0, out
    assert out.splitlines()[-1].endswith("none crosses itself"), out


@pytest.mark.slow
def test_no_organ_of_a_squashed_draft_ear_crosses_itself(tmp_path, capsys):
    run = grow(squashing(), seed=0, frames=12, quality="draft")
    assert_no_organ_crosses_itself(run)
    _, out = spica_check_self(run, tmp_path, capsys)
    summary = out.splitlines()[-1]
    assert " crosses itself (" not in out
    assert summary.endswith("none crosses itself") or " and 0 self-crossing organ(s) in " in summary, summary


@pytest.mark.slow
def test_a_squashed_draft_ear_passes_spica_check_self(tmp_path, capsys):
    """``spica check --self`` exits 0 on a squashed draft ear, and ipctk finds no two unattached organs
    intersecting. Squashing moves all of a floret along its normal, and on this ear into the awns of
    the next spikelet up (frames 4-11, 23 organ pairs, while pressing pressed only pairs of one
    group): a pressed organ that reaches an awn now presses on it."""
    run = grow(squashing(), seed=0, frames=12, quality="draft")
    code, out = spica_check_self(run, tmp_path, capsys)
    assert code == 0, out
    assert intersecting_frames(run) == []


@pytest.mark.slow
def test_snapping_onto_the_plane_folds_florets_that_spica_check_names(tmp_path, capsys):
    """Why ``"plane"`` is no longer the default: ``spica check`` on a draft ear pressed so exits 1 and
    names florets that cross themselves (ipctk agrees on the frames it names)."""
    run = grow(Config().with_values(collisions__press_shape="plane"), seed=0, frames=12, quality="draft")
    code, out = spica_check_self(run, tmp_path, capsys)
    assert code == 1
    named = [line.split(": ", 1) for line in out.splitlines() if line.endswith(")") and " crosses itself " in line]
    assert any(what.startswith("floret") for _, what in named), out
    frame, what = named[0]
    frame = int(frame.removeprefix("frame "))
    organ = int(np.flatnonzero(run.organ_name == what.split(" crosses itself")[0])[0])
    crossing = self_crossing_organs(np.asarray(run.vertices[frame], dtype=np.float64), run.faces, run.vertex_organ,
                                    run.present[frame])
    assert organ in crossing


@pytest.mark.slow
@pytest.mark.parametrize("seed", range(10))
def test_no_organ_crosses_itself_nor_meets_another_at_any_frame(seed, tmp_path, capsys):
    """Seeds 0-9: ``spica check`` (exact, every frame) finds no intersecting pair nor self-crossing.
    ipctk, independent of spica's predicates, agrees: on seeds 0 and 1 on every frame, pairs and
    organs alone; on the others on every fourth frame and the last, organs alone (the CI budget)."""
    run = grow(seed=seed)
    assert spica_check_self(run, tmp_path, capsys)[0] == 0
    assert_pressed_triangles_keep_half_the_templates_angles(run)
    if seed < 2:
        assert_no_organ_crosses_itself(run)
        assert intersecting_frames(run) == []
    else:
        assert_no_organ_crosses_itself(run, frames=sorted({*range(0, run.n_frames, 4), run.n_frames - 1}))


@pytest.mark.slow
@pytest.mark.parametrize("config", ["awnless", "lax.toml", "dense.toml"])
def test_no_organ_of_a_preset_crosses_itself_nor_meets_another_at_any_frame(config, tmp_path, capsys):
    config = (Config().with_lsystem_parameters(AWNLESS_PRESET) if config == "awnless"
              else load_config(EXAMPLES / config))
    run = grow(config)
    assert_no_organ_crosses_itself(run)
    assert intersecting_frames(run) == []
    assert spica_check_self(run, tmp_path, capsys)[0] == 0
    assert_pressed_triangles_keep_half_the_templates_angles(run)


@pytest.fixture(scope="module")
def fitted_run():
    """A fitted ear of the benchmark (``tests/data/fitted-WATDE0020.toml``), grown at normal quality."""
    return grow(load_config(DATA / "fitted-WATDE0020.toml"))


@pytest.mark.slow
def test_no_organ_of_a_fitted_ear_crosses_itself_nor_meets_another_at_any_frame(fitted_run, tmp_path, capsys):
    """A fit that splays the florets to 47 degrees: flattening one side's florets moved them into the
    other side's florets and awns (5 organ pairs at heading, 629 over the run, while only the pairs of
    one group pressed), until a pressed organ that reaches an organ of another group pressed on it."""
    assert_no_organ_crosses_itself(fitted_run)
    assert intersecting_frames(fitted_run) == []
    assert spica_check_self(fitted_run, tmp_path, capsys)[0] == 0


@pytest.mark.slow
def test_a_fitted_ears_pressed_triangles_keep_half_the_templates_angles(fitted_run):
    """The fitted ear's florets are pressed far deeper than the default's: at maturity 7 of them fold
    under the flattening's bands of 0.05, 0.2 and 0.8 mm. Squashed (the last band), their triangles
    fell to 7.6-14.6 degrees (template 32.3); the band of 3.2 mm before the squash keeps 18.9."""
    assert_pressed_triangles_keep_half_the_templates_angles(fitted_run)


@pytest.mark.slow
def test_no_squashed_organ_crosses_itself_at_any_frame(tmp_path, capsys):
    run = grow(squashing(), seed=0)
    assert_no_organ_crosses_itself(run)
    assert " crosses itself (" not in spica_check_self(run, tmp_path, capsys)[1]
