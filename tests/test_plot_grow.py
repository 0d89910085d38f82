"""spica.plot and spica plot: counts, nothing through anything (ipctk), one culm is spica grow's ear, the files.

The grown plots are small (draft, 4 frames) and share one LocalCluster of one worker; growing them is
the slow part, so every test that grows is marked slow.
"""

from __future__ import annotations

import json
import shutil
import subprocess
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from spica.canopy import build_stand, load_plot_config
from spica.cli import main
from spica.plots.placement import culm_transform, turn_candidates

TOOLS = Path(__file__).resolve().parents[1] / "tools"
#: a small plot: two rows 15 cm apart, 10 cm long, tillers and all
SMALL = ["plot.width=0.3", "plot.length=0.1", "plot.rows=2", "culms.distinct_ears=2"]
#: one plant with one culm, no noise, no lean
SINGLE = ["plot.width=0.05", "plot.length=0.05", "plot.rows=1", "plants.density=400", "tillers.ears_density=0",
          "tillers.mean=0", "plants.noise_along=0", "plants.noise_across=0", "culms.lean_main=0",
          "culms.lean_main_sd=0", "culms.distinct_ears=1"]
FRAMES = 4


@pytest.fixture(scope="module")
def small_plot(one_worker_client):
    import spica

    return spica.plot(load_plot_config(None, SMALL), seed=1, frames=FRAMES, quality="draft", client=one_worker_client)


@pytest.fixture(scope="module")
def single_plot(one_worker_client):
    import spica

    return spica.plot(load_plot_config(None, SINGLE), seed=3, frames=FRAMES, quality="draft", client=one_worker_client)


def test_turn_candidates_start_with_no_turn_and_grow():
    candidates = turn_candidates()
    assert candidates[0].tolist() == [0.0, 0.0]
    cost = np.abs(candidates[:, 0]) / 20.0 + np.abs(candidates[:, 1]) / 4.0
    assert np.all(np.diff(cost) >= 0)
    assert len({tuple(row) for row in candidates.tolist()}) == len(candidates)


def test_culm_transform_is_a_rigid_turn_about_the_base():
    transform = culm_transform(np.array([100.0, -50.0]), 30.0, 10.0)
    rotation = transform[:3, :3]
    assert np.allclose(rotation @ rotation.T, np.eye(3)) and np.isclose(np.linalg.det(rotation), 1.0)
    assert np.allclose(transform[:3, 3], [100.0, -50.0, 0.0])
    top = rotation @ [0.0, 0.0, 1.0]  # leans 10 degrees toward azimuth 30
    assert np.isclose(np.degrees(np.arccos(top[2])), 10.0)
    assert np.isclose(np.degrees(np.arctan2(top[1], top[0])), 30.0)


def test_bad_plot_config_exits_2_with_one_line_naming_the_key(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text("[plot]\nwidth = 1.0\nrow_spacing = -3\n")
    assert main(["plot", "--config", str(bad), "--out", str(tmp_path / "out")]) == 2
    error = capsys.readouterr().err.strip().splitlines()
    assert len(error) == 1 and "plot.row_spacing" in error[0] and "bad.toml:3" in error[0]
    assert main(["plot", "--set", "plants.densty=3", "--out", str(tmp_path / "out")]) == 2
    error = capsys.readouterr().err.strip().splitlines()
    assert len(error) == 1 and "plants.densty" in error[0]
    assert not (tmp_path / "out").exists()
    # an ear parameter the model does not have, before any ear grows
    assert main(["plot", "--set", "culms.ear_spread.SPIKLETS=0.1", "--out", str(tmp_path / "out")]) == 2
    error = capsys.readouterr().err.strip().splitlines()
    assert len(error) == 1 and "culms.ear_spread.SPIKLETS" in error[0] and "SPIKELETS" in error[0]
    assert not (tmp_path / "out").exists()


def test_each_distinct_ear_grows_with_the_ear_factors_of_the_culm_it_takes_its_seed_from():
    import re

    from spica.canopy.stand import build_stand
    from spica.plots.grower import _culm_assignment, ear_settings

    model = (Path(__file__).resolve().parents[1] / "src/spica/data/models/default_ear.lsys").read_text()
    base = {name: float(re.search(rf"^extern {name} = ([0-9.]+)", model, re.M).group(1))
            for name in ("SPIKELETS", "GLUME_LENGTH")}
    config = load_plot_config(None, SMALL + ["culms.ear_spread.SPIKELETS=0.1", "culms.ear_spread.GLUME_LENGTH=0.05"])
    stand = build_stand(config, 1)
    assert stand.ear_parameters == ("GLUME_LENGTH", "SPIKELETS")
    culm_ear, sources = _culm_assignment(stand, 2)
    values = []
    for d, (genotype, seed, culm) in enumerate(sources):
        assert seed == stand.ear_seed[culm] and culm_ear[culm] == d
        factors = dict(zip(stand.ear_parameters, stand.ear_factors[culm]))
        settings = ear_settings(config, genotype, seed, 4, "draft", factors)
        # a length scaled by its factor; a count (a whole number in the model) scaled and rounded
        assert settings.lsystem_parameters["GLUME_LENGTH"] == pytest.approx(7.5 * factors["GLUME_LENGTH"], rel=1e-12)
        assert settings.lsystem_parameters["SPIKELETS"] == round(base["SPIKELETS"] * factors["SPIKELETS"])
        values.append(settings.lsystem_parameters["GLUME_LENGTH"])
    assert len(set(values)) == len(values) == 2  # the distinct ears differ
    assert ear_settings(config, 0, 5, 4, "draft").lsystem_parameters == {}  # no factors, the genotype's ear


def _frame_mesh(run, frame):
    points, faces, culm = [], [], []
    count = 0
    for c in range(run.n_culms):
        p, f = run.culm_geometry(c, frame)
        used, local = np.unique(f, return_inverse=True)
        points.append(p[used])
        faces.append(local.reshape(-1, 3) + count)
        culm.append(np.full(len(used), c))
        count += len(used)
    return np.concatenate(points), np.concatenate(faces), np.concatenate(culm)


def _ipctk_meets(points, faces, culm) -> bool:
    """Whether triangles of two different culms intersect, by ipctk (its filter: only across culms)."""
    import ipctk

    faces32 = np.asfortranarray(faces, dtype=np.int32)
    vertices = np.asfortranarray(points, dtype=np.float64)
    mesh = ipctk.CollisionMesh(vertices, np.asfortranarray(ipctk.edges(faces32), dtype=np.int32), faces32)
    mesh.can_collide = ipctk.make_vertex_patches_filter(culm.astype(np.int32))
    return bool(ipctk.has_intersections(mesh, vertices))


@pytest.mark.slow
def test_no_organ_of_one_culm_meets_another_culm_at_any_frame_by_ipctk(small_plot):
    run = small_plot
    assert run.n_culms > run.n_plants > 4  # tillers, and several plants per row
    for frame in range(run.n_frames):
        assert not _ipctk_meets(*_frame_mesh(run, frame)), f"frame {frame}: two culms intersect"
    # and the check can fail: the culms in the stand's pose, unturned and with all their blades, do meet
    stand = run.stand
    lean = stand.culm_lean - np.where(stand.culm_rank > 0, stand.config["culms.lean_tiller"], 0.0)
    unturned = replace(run, culm_transform=np.array([culm_transform(run.culm_transform[c, :2, 3], stand.culm_azimuth[c],
                                                                    lean[c]) for c in range(run.n_culms)]),
                       organ_turn=np.zeros_like(run.organ_turn),
                       organ_kept=np.array([np.arange(run.organ_kept.shape[1]) < run.culm_meshes[s].n_organs
                                            for s in run.culm_shape]))
    assert any(_ipctk_meets(*_frame_mesh(unturned, frame)) for frame in range(run.n_frames))


@pytest.mark.slow
def test_a_grid_plot_without_noise_has_exactly_the_asked_plants_culms_and_ears(one_worker_client):
    import spica

    config = load_plot_config(None, SMALL + ["plants.noise_along=0", "plants.noise_across=0", "plants.density=200",
                                             "tillers.distribution=fixed", "tillers.ears_density=400"])
    run = spica.plot(config, seed=5, frames=2, quality="draft", client=one_worker_client)
    # 200 plants/m2 on 0.03 m2, one tiller each (400 ears/m2)
    assert run.n_plants == 6 and run.n_culms == 12 and run.metadata["counts"]["ears"] == 12
    assert run.culm_ids == tuple(run.stand.culm_ids())
    assert np.bincount(run.culm_plant).tolist() == [2] * 6
    # every culm shows one of the distinct ears, every distinct ear is shown
    assert sorted(set(run.culm_ear.tolist())) == [0, 1]


def test_the_plot_has_the_stands_counts_mean_over_seeds():
    # the plot keeps every plant and culm of its stand (the test above): its counts are the stand's
    config = load_plot_config(None, ["plot.width=0.5", "plot.length=0.5", "plants.layout=random"])
    counts = np.array([(s.n_plants, s.n_culms) for s in (build_stand(config, seed) for seed in range(200))])
    plants, ears = 250 * 0.25, 450 * 0.25
    assert abs(counts[:, 0].mean() - plants) < 4 * np.sqrt(plants / 200)
    assert abs(counts[:, 1].mean() - ears) < 4 * counts[:, 1].std() / np.sqrt(200)


@pytest.mark.slow
def test_one_plant_with_one_culm_is_spica_grows_ear_up_to_the_placement(single_plot):
    import spica

    run = single_plot
    assert run.n_plants == 1 and run.n_culms == 1 and len(run.ears) == 1
    seed = int(run.stand.ear_seed[0])
    ear = spica.grow(seed=seed, frames=FRAMES, quality="draft")
    assert np.array_equal(run.ears[0].vertices, ear.vertices) and np.array_equal(run.ears[0].faces, ear.faces)
    placement = run.culm_transform[0] @ run.ear_mount[0]
    rotation = placement[:3, :3]
    assert np.allclose(rotation @ rotation.T, np.eye(3), atol=1e-12)
    n_ear = ear.vertices.shape[1]
    for frame in range(run.n_frames):
        points, _ = run.culm_geometry(0, frame)
        shown = ear.vertices[run.ear_frame[frame, 0]].astype(np.float64)
        assert np.allclose(points[:n_ear], shown @ rotation.T + placement[:3, 3], atol=1e-9)
    # the ear stands on its flag collar: its peduncle's foot at the collar's height
    peduncle = np.isin(ear.vertex_organ, np.flatnonzero(ear.organ_type == "peduncle"))
    foot = run.culm_geometry(0, 0)[0][:n_ear][peduncle, 2].min()
    from spica.canopy.culm import collar_heights

    assert np.isclose(foot, collar_heights()[0], atol=1e-6)
    # its leaves are all dead at maturity (their dead pose), green at heading
    assert np.all(run.green[-1] == 0) and np.all(run.green[0] == 1)


def _validate(path: Path) -> dict:
    node = shutil.which("node")
    if node is None or not (TOOLS / "node_modules" / "gltf-validator").is_dir():
        pytest.fail("glTF validator not installed: run `bash tools/setup-test-tools.sh` (needs node + npm)")
    result = subprocess.run([node, str(TOOLS / "validate_gltf.mjs"), str(path)], capture_output=True, text=True,
                            timeout=300)
    assert result.returncode in (0, 1), result.stderr
    return json.loads(result.stdout)


@pytest.mark.slow
def test_plot_glb_validates_and_stands_along_y_with_the_plot_height_in_metres(small_plot, tmp_path):
    import trimesh

    from spica.outputs.plot_files import build_plot_glb

    path = tmp_path / "plot.glb"
    path.write_bytes(build_plot_glb(small_plot))
    report = _validate(path)
    assert report["issues"]["numErrors"] == 0 and report["issues"]["numWarnings"] == 0, report["issues"]["messages"][:5]
    scene = trimesh.load(path, force="scene")
    # one ear node per culm, one ear mesh per distinct ear
    document = json.loads(path.read_bytes()[20:20 + int.from_bytes(path.read_bytes()[12:16], "little")])
    ear_nodes = [n for n in document["nodes"] if n.get("name", "").endswith(".ear")]
    assert len(ear_nodes) == small_plot.culm_kept.sum() == small_plot.metadata["counts"]["ears"]
    assert len({n["mesh"] for n in ear_nodes}) == len(small_plot.ears)
    # the base pose: every ear at its heading frame, every organ green
    base = replace(small_plot, ear_frame=np.zeros_like(small_plot.ear_frame),
                   green=np.ones_like(small_plot.green))
    points = np.concatenate([p[np.unique(f)] for p, f in (base.culm_geometry(c, 0) for c in range(base.n_culms))
                             if len(f)])  # the vertices of the kept organs
    lower, upper = scene.bounds
    assert np.isclose(upper[1], points[:, 2].max() * 0.001, atol=1e-5)  # +Y up, metres
    assert np.isclose(lower[1], points[:, 2].min() * 0.001, atol=1e-5)
    assert 0.8 < upper[1] < 1.2  # a wheat plot about a metre tall
    assert np.isclose(upper[0], points[:, 0].max() * 0.001, atol=1e-5)
    assert np.isclose(-lower[2], points[:, 1].max() * 0.001, atol=1e-5)  # spica's +y is glTF's -Z


@pytest.mark.slow
def test_spica_plot_writes_every_file_and_the_same_seed_gives_the_same_bytes(tmp_path, capsys, monkeypatch):
    """Also with nothing written beside (SPICA_BESIDE=0: the stage meshes a forked child writes, in line)."""
    import pyarrow.parquet as pq

    from spica.beside import can_fork

    arguments = ["plot", *sum((["--set", s] for s in SINGLE), []), "--frames", str(FRAMES), "--quality", "draft",
                 "--seed", "3", "--workers", "1", "--no-render"]
    assert main(arguments + ["--out", str(tmp_path / "a")]) == 0
    writing = json.loads((tmp_path / "a" / "run.json").read_text())["timings"]["writing"]
    assert ("stages beside" in writing) == can_fork()
    monkeypatch.setenv("SPICA_BESIDE", "0")
    assert main(arguments + ["--out", str(tmp_path / "b")]) == 0
    assert "stages beside" not in json.loads((tmp_path / "b" / "run.json").read_text())["timings"]["writing"]
    assert "1 plants, 1 culms" in capsys.readouterr().out
    files = sorted(p.relative_to(tmp_path / "a") for p in (tmp_path / "a").rglob("*") if p.is_file())
    from spica.outputs.usd import usd_available

    expected = {"plot.json", "plot_traits.parquet", "plot.glb", "run.json"} | ({"plot.usdc"} if usd_available() else set())
    assert expected <= {str(f) for f in files}  # and every one of them the same bytes again
    assert {f"stages/{s}.obj" for s in ("heading", "anthesis", "milk", "dough", "maturity")} <= {str(f) for f in files}
    for name in files:
        if str(name) != "run.json":  # run.json holds timings
            assert (tmp_path / "a" / name).read_bytes() == (tmp_path / "b" / name).read_bytes(), name
    document = json.loads((tmp_path / "a" / "plot.json").read_text())
    culm = document["culms"][0]
    assert culm["id"] == "p000.c0" and culm["ear"] == 0 and culm["organs"][0].startswith("p000.c0.")
    table = pq.read_table(tmp_path / "a" / "plot_traits.parquet")
    assert table.num_rows == FRAMES and {"plant", "culm", "spike_length_mm", "stage"} <= set(table.column_names)
    heading = (tmp_path / "a" / "stages" / "heading.obj").read_text().splitlines()
    groups = [line[2:] for line in heading if line.startswith("g ")]
    assert groups and all(g.startswith("p000.c0.") for g in groups) and "p000.c0.blade.1" in groups
    heights = np.array([float(line.split()[3]) for line in heading if line.startswith("v ")])
    assert 0.8 < heights.max() < 1.2  # metres
    # trimesh, as a mesh tool reads it: one geometry per organ group, every vertex and face
    import trimesh

    path = tmp_path / "a" / "stages" / "heading.obj"
    scene = trimesh.load(path, force="scene", group_material=False, split_object=True, process=False)
    assert len(scene.geometry) == len(groups) == len(set(groups))
    mesh = trimesh.load(path, force="mesh", process=False)
    assert len(mesh.vertices) == len(heights) and len(mesh.faces) == sum(line.startswith("f ") for line in heading)
    assert np.isclose(mesh.vertices[:, 2].max(), heights.max())


@pytest.mark.slow
def test_spica_plot_grows_its_ears_on_a_dask_scheduler_with_two_workers(tmp_path, capsys, dask_processes_type):
    (tmp_path / "dask").mkdir()
    processes = dask_processes_type(tmp_path / "dask")
    try:
        processes.add_worker("w1")
        processes.add_worker("w2")
        arguments = ["plot", *sum((["--set", s] for s in SMALL[:3] + ["culms.distinct_ears=3"]), []), "--frames", "2",
                     "--quality", "draft", "--seed", "2", "--no-render", "--scheduler", processes.address,
                     "--workers", "2", "--out", str(tmp_path / "plot")]
        assert main(arguments) == 0
    finally:
        processes.close()
    record = json.loads((tmp_path / "plot" / "run.json").read_text())
    assert record["cluster"]["scheduler"] == processes.address and record["cluster"]["workers"] == 2
    assert record["counts"]["distinct_ears"] == 3
    assert "3 distinct ears" in capsys.readouterr().out


def _plot_blades():
    """test_plot_blades, for its measure of a built blade on the surface (tests import by path)."""
    import importlib.util
    import sys

    spec = importlib.util.spec_from_file_location("plot_blades", Path(__file__).with_name("test_plot_blades.py"))
    module = importlib.util.module_from_spec(spec)
    sys.modules.setdefault(spec.name, module)
    spec.loader.exec_module(module)
    return module


@pytest.mark.slow
@pytest.mark.parametrize("tiller", [False, True], ids=["main stem", "tiller"])
def test_every_blade_of_a_culm_at_maturity_has_the_asked_length_width_and_form_factor(tiller):
    import trimesh

    from spica.canopy.blades import DEFAULT_BLADES, blade_mesh, blade_net, form_factor, senescence_shapes
    from spica.plots.culms import TILLER_LENGTH, TILLER_WIDTH, CulmKind, build_culm_mesh

    measured = _plot_blades()._measured
    culm = build_culm_mesh(CulmKind(tiller, 60.0 if tiller else 0.0, 0, 7), "draft")
    for j in np.flatnonzero(culm.organ_type == "blade"):
        asked = DEFAULT_BLADES[int(culm.organ_rank[j])]
        if tiller:
            asked = replace(asked, length=asked.length * TILLER_LENGTH, max_width=asked.max_width * TILLER_WIDTH)
        (green, _), (dead_green, dead) = senescence_shapes(asked)[0], senescence_shapes(asked)[-1]
        assert (green, dead_green) == (1.0, 0.0) and dead.roll > 0  # the dead pose: rolled, drooping
        # the dead pose (green fraction 0, as at maturity) is the dead shape's surface, moved rigidly
        template = blade_mesh(asked, "draft", blade_net(asked), roll=dead.roll).evaluate(blade_net(dead))
        own = culm.dead_vertices[culm.vertex_organ == j].astype(np.float64)
        sample = np.linspace(0, len(own) - 1, 60).astype(int)
        distances = np.linalg.norm(own[sample, None] - own[None, sample], axis=-1)
        expected = np.linalg.norm(template[sample, None] - template[None, sample], axis=-1)
        assert np.allclose(distances, expected, atol=1e-3)
        length, width, area, _ = measured(dead)
        assert length == pytest.approx(asked.length, rel=0.02) and width == pytest.approx(asked.max_width, rel=0.02)
        assert area / (length * width) == pytest.approx(form_factor(asked), rel=0.02)
        faces = culm.faces[culm.vertex_organ[culm.faces[:, 0]] == j]
        mesh_area = trimesh.Trimesh(culm.dead_vertices, faces, process=False).area
        assert mesh_area / (asked.length * asked.max_width) == pytest.approx(form_factor(asked), rel=0.02)


def _section_diameters(points, uv):
    """(rows,) the largest distance between two vertices of each row of a blade mesh (vertices of one v)."""
    rows = np.unique(np.round(uv[:, 1], 9), return_inverse=True)[1]
    out = []
    for r in range(rows.max() + 1):
        section = points[rows == r]
        out.append(np.linalg.norm(section[:, None] - section[None], axis=-1).max())
    return np.array(out)


@pytest.mark.parametrize("tiller", [False, True], ids=["main stem", "tiller"])
def test_dead_blades_are_rolled_narrow_hang_below_their_ligule_and_brown(tiller):
    import colorsys

    from spica.canopy.blades import DEFAULT_BLADES, blade_mesh, blade_net, green_fraction, senescence_shapes
    from spica.outputs.renders import linear_to_srgb
    from spica.plots.culms import TILLER_LENGTH, TILLER_WIDTH, CulmKind, build_culm_mesh

    culm = build_culm_mesh(CulmKind(tiller, 60.0 if tiller else 0.0, 0, 7), "draft")
    blades = np.flatnonzero(culm.organ_type == "blade")
    assert len(blades) == 3
    for j in blades:
        asked = DEFAULT_BLADES[int(culm.organ_rank[j])]
        if tiller:
            asked = replace(asked, length=asked.length * TILLER_LENGTH, max_width=asked.max_width * TILLER_WIDTH)
        uv = blade_mesh(asked, "draft", blade_net(asked), roll=max(s.roll for _, s in senescence_shapes(asked))).uv
        own = culm.vertex_organ == j
        green, dead = culm.green_vertices[own].astype(np.float64), culm.dead_vertices[own].astype(np.float64)
        # seen across: the widest section of the green blade is its width; the dead one rolled to under half
        green_width = _section_diameters(green, uv).max()
        assert green_width == pytest.approx(asked.max_width, rel=0.02)
        assert _section_diameters(dead, uv).max() < 0.5 * green_width
        # the tip (v = 1) stands above the ligule when green and hangs below it when dead
        tip = np.argmax(uv[:, 1])
        ligule = culm.organ_pivot[j, 2]
        assert green[tip, 2] > ligule + 0.5 * asked.length and dead[tip, 2] < ligule
        # every pose between is a blend of the key poses: halfway between two, halfway between their vertices
        organ_green = np.ones(culm.n_organs)
        for g in (0.25, 0.75):
            organ_green[j] = g
            low = [p for p in range(len(culm.pose_green) - 1) if culm.pose_green[p] >= g >= culm.pose_green[p + 1]][0]
            high = low + 1
            share = (g - culm.pose_green[high]) / (culm.pose_green[low] - culm.pose_green[high])
            expected = share * culm.pose_vertices[low][own] + (1 - share) * culm.pose_vertices[high][own]
            np.testing.assert_allclose(culm.vertices_at(organ_green)[own], expected, atol=1e-4)
    # colours: from green through yellow to a brown straw, each blade in its turn from the bottom up
    times = np.linspace(0.0, 800.0, 161)
    ratio, hue = [], []
    for j in blades:
        colours = np.array([culm.colours_at(np.where(np.arange(culm.n_organs) == j,
                                                     green_fraction(t, culm.organ_rank[j]), 1.0))[j] for t in times])
        srgb = linear_to_srgb(np.clip(colours, 0, 1))
        hsv = np.array([colorsys.rgb_to_hsv(*c) for c in srgb])
        ratio.append(colours[:, 1] / colours[:, 0])
        hue.append(hsv[:, 0] * 360.0)
        assert np.all(np.diff(ratio[-1]) <= 1e-6) and np.all(np.diff(hue[-1]) <= 1e-6)  # monotone toward brown
        assert ratio[-1][0] > 1.1 and ratio[-1][-1] < 0.8  # green canopies G/R > 1.2 (Adamsen 1999); brown < 1
        assert hue[-1][0] > 65 and hue[-1][-1] < 45  # yellow-green to orange-brown
        yellow = (hue[-1] > 50) & (hue[-1] < 60) & (hsv[:, 1] > 0.45)
        assert yellow.any()  # on the way: a saturated yellow
    ratio = np.array(ratio)  # (blade, time), blades from F-1 down
    assert np.all(ratio[2] <= ratio[1] + 1e-6) and np.all(ratio[1] <= ratio[0] + 1e-6)  # the lowest turns first


#: frames enough for the lower leaves to droop into their neighbours as they die
SHED_FRAMES = 25


@pytest.fixture(scope="module")
def shed_plot(one_worker_client):
    import spica

    return spica.plot(load_plot_config(None, SMALL), seed=1, frames=SHED_FRAMES, quality="draft",
                      client=one_worker_client)


@pytest.mark.slow
def test_a_blade_no_turn_frees_is_kept_until_it_would_meet_another_culm_and_gone_from_then_on(shed_plot, tmp_path):
    """Checked by ipctk: the plot is clear at every frame, and each shed blade, kept one frame longer, would meet
    another culm at its shed frame; every file shows it before that frame and not from it on."""
    from pxr import Usd, UsdGeom

    from spica.outputs.plot_files import write_plot_outputs
    from spica.outputs.plot_frames import read_plot_frames

    run = shed_plot
    shed = np.argwhere(run.organ_kept & (run.organ_shed < run.n_frames))
    assert len(shed) == run.metadata["placement"]["blades_shed"] >= 1
    for frame in range(run.n_frames):
        assert not _ipctk_meets(*_frame_mesh(run, frame)), f"frame {frame}: two culms intersect"
    out, _ = write_plot_outputs(run, tmp_path / "plot", render=False)
    document = json.loads((out / "plot.json").read_text())
    glb = (out / "plot.glb").read_bytes()
    gltf_json = json.loads(glb[20:20 + int.from_bytes(glb[12:16], "little")])
    issues = _validate(out / "plot.glb")["issues"]
    assert issues["numErrors"] == 0 and issues["numWarnings"] == 0, issues["messages"][:5]
    stage = Usd.Stage.Open(str(out / "plot.usdc"))
    again = read_plot_frames(out / "plot_frames.npz")
    assert np.array_equal(again.organ_shed, run.organ_shed)
    stage_frames = run.metadata["stage_frames"]
    for c, j in shed.tolist():
        mesh = run.culm_meshes[run.culm_shape[c]]
        name, until = str(mesh.organ_name[j]), int(run.organ_shed[c, j])
        assert mesh.organ_type[j] == "blade" and run.organ_turn[c, j] == 0.0
        kept_longer = run.organ_shed.copy()
        kept_longer[c, j] = until + 1
        assert _ipctk_meets(*_frame_mesh(replace(run, organ_shed=kept_longer), until)), "shed without a need"
        culm_id = run.culm_ids[c]
        entry = next(e for e in document["culms"] if e["id"] == culm_id)
        assert entry["blades"][name] == {"turn": 0.0, "shed_at_frame": until}
        # glTF: the blade's node is scaled to nothing from its shed frame's time on the keyframes' timeline
        node = next(i for i, n in enumerate(gltf_json["nodes"]) if n.get("name") == f"{culm_id}.{name}")
        channel = next(ch for a in gltf_json["animations"] for ch in a["channels"]
                       if ch["target"] == {"node": node, "path": "scale"})
        sampler = gltf_json["animations"][0]["samplers"][channel["sampler"]]
        assert sampler["interpolation"] == "STEP"
        keys = np.array(gltf_json["nodes"][0]["extras"]["frames"])
        key_times = _accessor(glb, gltf_json, next(s["input"] for s in gltf_json["animations"][0]["samplers"]
                                                   if gltf_json["accessors"][s["input"]]["count"] == len(keys)))
        key_times = key_times.reshape(-1)
        after = int(np.searchsorted(keys, until))  # the keyframe at or after the shed frame
        expected = key_times[after - 1] + (until - keys[after - 1]) / (keys[after] - keys[after - 1]) * (
            key_times[after] - key_times[after - 1])
        times = _accessor(glb, gltf_json, sampler["input"]).reshape(-1)
        scale = _accessor(glb, gltf_json, sampler["output"]).reshape(-1, 3)
        assert times[0] == 0.0 and times[1] == pytest.approx(expected, rel=1e-6) and len(times) == 2
        assert np.all(scale[0] == 1.0) and np.all(scale[1] == 0.0)
        # USD: visible (inherited) before, invisible from it on
        prim = next(p for p in stage.Traverse() if p.GetAttribute("spica:name").Get() == f"{culm_id}.{name}")
        visibility = UsdGeom.Imageable(prim).GetVisibilityAttr()
        assert visibility.Get(Usd.TimeCode(until - 1)) == UsdGeom.Tokens.inherited
        assert visibility.Get(Usd.TimeCode(until)) == UsdGeom.Tokens.invisible
        # the stage OBJs: in those before, not in those from it on
        for stage_name, frame in stage_frames.items():
            groups = (out / "stages" / f"{stage_name}.obj").read_text()
            assert (f"\no {culm_id}.{name}\n" in groups) == (frame < until), (stage_name, frame, until)


def _accessor(glb: bytes, document: dict, index: int) -> np.ndarray:
    """The float32 values of a glTF accessor of the GLB's binary chunk."""
    accessor = document["accessors"][index]
    view = document["bufferViews"][accessor["bufferView"]]
    start = 20 + int.from_bytes(glb[12:16], "little") + 8 + view.get("byteOffset", 0) + accessor.get("byteOffset", 0)
    width = {"SCALAR": 1, "VEC3": 3}[accessor["type"]]
    return np.frombuffer(glb, dtype="<f4", count=accessor["count"] * width, offset=start).copy()
