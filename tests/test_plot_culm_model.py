"""The culm below the ear as part of the ear's L-system model: its externs, its modules, what spica plot reads.

The default model's culm is the Python default value for value, and its culm shapes are byte for byte
those built before the culm was part of the model; a genotype whose model sets a longer internode has its
collars and ear higher by exactly that much; a blade set through the model is built to its length and
width; a bad value exits 2 naming the parameter; a model without culm modules has the default culm.
"""

from __future__ import annotations

import hashlib
import re
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from spica.canopy import load_plot_config
from spica.canopy.blades import DEFAULT_BLADES, BladeShape, blade_mesh, blade_net, senescence_shapes
from spica.canopy.culm import DEFAULT_CULM, collar_heights
from spica.canopy.culm_model import DEFAULT_MODEL_CULM, read_culm
from spica.cli import main
from spica.errors import InputError
from spica.lsystem import LSystem
from spica.lsystem.modules import Module
from spica.organs.architecture import default_lsystem_path
from spica.plots.culms import CulmKind, build_culm_mesh, ear_mount
from spica.plots.grower import SHAPE_VARIANTS, culm_shapes, ear_culm, ear_settings

TESTS = Path(__file__).resolve().parent
#: sha256 of the default culm shapes at draft quality (main stem and tiller, two variants each: CulmKind(tiller,
#: lean, variant, seed = shape)) as built from spica.canopy.culm.DEFAULT_CULM and blades.DEFAULT_BLADES before the
#: culm was read from the model (commit f61751f), over these CulmMesh fields in this order
SHAPE_FIELDS = ("pose_vertices", "faces", "vertex_organ", "organ_type", "organ_name", "organ_rank", "pose_colour",
                "organ_pivot", "pose_green")
DRAFT_SHAPES = {
    0: "4e4e792171a1cec5a388beefa1d32bfb12ade33f4f1bdd96fc8b26e128838b28",
    1: "58c3fd6811678e990bcee040cd8b558a32943b8b60adb6a8a4480232851abeac",
    2: "ea3ea1c341d58b69cf22a836a2dc73b88fdd1214d71d5fabe4fbaac72cabb0bc",
    3: "55501b83ecc831dce28cd6b39ba29b834ca53b993f7db8215c3d9d8b3a5aa97c",
}


def _culm_of(parameters: dict, seed: int = 3):
    model = LSystem.from_file(default_lsystem_path(), parameters=parameters)
    return read_culm(model.interpret(model.derive(seed=seed), seed=seed), model.parameters)


def _plot_with_genotype(tmp_path: Path, parameters: dict) -> tuple:
    """A plot configuration of one genotype whose ear configuration sets ``parameters``, and that genotype's
    first distinct ear's settings."""
    ear = tmp_path / "ear.toml"
    ear.write_text("[lsystem.parameters]\n" + "".join(f"{k} = {v}\n" for k, v in parameters.items()))
    plot = tmp_path / "plot.toml"
    plot.write_text('[genotypes.tall]\nconfig = "ear.toml"\nshare = 1.0\n')
    config = load_plot_config(plot)
    return config, ear_settings(config, 0, 5, 4, "draft")


def _digest(mesh) -> str:
    h = hashlib.sha256()
    for name in SHAPE_FIELDS:
        h.update(name.encode())
        h.update(np.ascontiguousarray(getattr(mesh, name)).tobytes())
    return h.hexdigest()


def test_the_default_models_culm_is_the_python_default_value_for_value():
    culm = _culm_of({})
    assert culm.source == "model" and DEFAULT_MODEL_CULM.source == "default"
    assert culm.dimensions == DEFAULT_CULM and culm.dimensions.internode_lengths == (197.0, 139.0, 104.0, 40.0, 19.0)
    assert culm.blades == DEFAULT_BLADES[1:] and [b.name for b in culm.blades] == ["F-1", "F-2", "F-3"]
    assert culm == DEFAULT_MODEL_CULM
    # the externs are the model's parameters, one per rank where the data are per rank
    parameters = LSystem.from_file(default_lsystem_path()).parameters
    assert parameters["CULM_INTERNODE_F"] == 197 and parameters["CULM_INTERNODE_F4"] == 19
    assert parameters["SHEATH_LENGTH_F1"] == 138.5 and parameters["SHEATH_DIAMETER"] == 4.5
    assert parameters["BLADE_LENGTH_F3"] == 180 and parameters["BLADE_WIDTH_F2"] == 15
    # the culm does not depend on the derivation's seed
    assert _culm_of({}, seed=11) == culm


@pytest.mark.parametrize("shape", sorted(DRAFT_SHAPES))
def test_the_default_culm_shapes_are_those_built_before_the_culm_was_in_the_model(shape):
    kind = CulmKind(bool(shape // SHAPE_VARIANTS), 60.0 if shape // SHAPE_VARIANTS else 0.0, shape % SHAPE_VARIANTS,
                    shape, _culm_of({}))
    assert _digest(build_culm_mesh(kind, "draft")) == DRAFT_SHAPES[shape]


def test_the_culm_modules_change_neither_the_ears_organs_nor_its_ids():
    # the same model without its culm (Cu interprets to nothing): the same organs, frames and ids
    text = default_lsystem_path().read_text()
    assert "\nCu --> CulmInternode(" in text
    start = text.index("\nCu --> ")
    end = re.compile(r"\n\S").search(text, start + 1).start()  # the rule's last continuation line
    without = text[:start] + "\nCu --> *" + text[end:]
    assert "CulmInternode(0" not in without and without.count("\n") == text.count("\n") - 7  # the rule's 8 lines, 1
    for seed in (0, 7):
        organs = LSystem.from_file(default_lsystem_path()).architecture(seed=seed).organs
        others = LSystem.from_string(without).architecture(seed=seed).organs
        assert [(o.organ_type, o.organ_id, o.parent) for o in organs] == [(o.organ_type, o.organ_id, o.parent)
                                                                           for o in others]
        for a, b in zip(organs, others):
            assert np.array_equal(a.frame, b.frame) and np.array_equal(a.position, b.position)
    culm = read_culm(LSystem.from_string(without).interpret(LSystem.from_string(without).derive(seed=0)))
    assert culm is DEFAULT_MODEL_CULM  # no culm modules: the default culm


def test_a_longer_internode_lifts_the_collars_above_it_and_the_ear_by_exactly_that_length(tmp_path):
    config, settings = _plot_with_genotype(tmp_path, {"CULM_INTERNODE_F2": 154})
    culm = ear_culm(config, 0, settings)
    assert culm.source == "model" and culm.dimensions.internode_lengths[2] == 154.0
    lift = collar_heights(culm.dimensions) - collar_heights(DEFAULT_CULM)
    np.testing.assert_array_equal(lift, [50.0, 50.0, 50.0, 0.0, 0.0])  # F, F-1, F-2 stand above it
    foot = -155.0
    for tiller, scale in ((False, 1.0), (True, 0.885)):
        lean = 60.0 if tiller else 0.0
        longer = ear_mount(CulmKind(tiller, lean, 0, 0, culm), foot)
        default = ear_mount(CulmKind(tiller, lean, 0, 0), foot)
        if not tiller:  # upright: the ear exactly 50 mm higher
            assert longer[2, 3] - default[2, 3] == pytest.approx(50.0, abs=1e-9)
            np.testing.assert_array_equal(longer[:3, :3], default[:3, :3])
            np.testing.assert_allclose(longer[:2, 3], default[:2, 3], atol=1e-12)
        else:  # a tiller: 50 mm more arc length (scaled) along its upright top
            assert np.linalg.norm(longer[:3, 3] - default[:3, 3]) == pytest.approx(50.0 * scale, rel=1e-3)
    # the blades F-1 and F-2 ride on their collars 50 mm up; F-3 stays
    main_stem = build_culm_mesh(CulmKind(False, 0.0, 0, 0, culm), "draft")
    default_stem = build_culm_mesh(CulmKind(False, 0.0, 0, 0), "draft")
    blades = main_stem.organ_type == "blade"
    np.testing.assert_allclose(main_stem.organ_pivot[blades, 2] - default_stem.organ_pivot[blades, 2], [50.0, 50.0, 0.0],
                               atol=1e-9)


def test_a_blade_set_through_the_model_has_that_length_and_width_at_maturity(tmp_path):
    measured = _plot_blades()._measured
    config, settings = _plot_with_genotype(tmp_path, {"BLADE_LENGTH_F2": 260, "BLADE_WIDTH_F2": 11.5,
                                                      "BLADE_TIP_HEIGHT": 0.7})
    culm = ear_culm(config, 0, settings)
    asked = BladeShape(2, 260.0, 11.5, tip_height=0.7)
    assert culm.blades[1] == asked and culm.blades[0] == replace(DEFAULT_BLADES[1], tip_height=0.7)
    mesh = build_culm_mesh(CulmKind(False, 0.0, 0, 0, culm), "draft")
    j = int(np.flatnonzero(mesh.organ_name == "blade.2")[0])
    own = mesh.vertex_organ == j
    dead = senescence_shapes(asked)[-1][1]
    # at maturity (green fraction 0) the blade is the dead pose of the asked shape, moved rigidly ...
    template = blade_mesh(asked, "draft", blade_net(asked), roll=dead.roll).evaluate(blade_net(dead))
    vertices = mesh.dead_vertices[own].astype(np.float64)
    sample = np.linspace(0, len(vertices) - 1, 60).astype(int)
    np.testing.assert_allclose(np.linalg.norm(vertices[sample, None] - vertices[None, sample], axis=-1),
                               np.linalg.norm(template[sample, None] - template[None, sample], axis=-1), atol=1e-3)
    # ... whose midrib length and widest developed section are the asked ones within 2 %
    length, width, _, _ = measured(dead)
    assert length == pytest.approx(260.0, rel=0.02) and width == pytest.approx(11.5, rel=0.02)
    # and green, seen across its mesh, its widest section is the asked width
    uv = blade_mesh(asked, "draft", blade_net(asked), roll=dead.roll).uv
    rows = np.unique(np.round(uv[:, 1], 9), return_inverse=True)[1]
    green = mesh.green_vertices[own].astype(np.float64)
    widest = max(np.linalg.norm(green[rows == r][:, None] - green[rows == r][None], axis=-1).max()
                 for r in range(rows.max() + 1))
    assert widest == pytest.approx(11.5, rel=0.02)


@pytest.mark.parametrize("parameters, named", [
    ({"CULM_INTERNODE_F1": -10}, "lsystem.parameters.CULM_INTERNODE_F1"),
    ({"SHEATH_LENGTH_F3": -1}, "lsystem.parameters.SHEATH_LENGTH_F3"),
    ({"SHEATH_DIAMETER": 3.5}, "lsystem.parameters.SHEATH_DIAMETER"),
    ({"BLADE_WIDTH_F1": 230}, "lsystem.parameters.BLADE_WIDTH_F1"),
    ({"BLADE_LENGTH_F3": 0}, "lsystem.parameters.BLADE_LENGTH_F3"),
    ({"BLADE_BASE_ANGLE": 95}, "lsystem.parameters.BLADE_BASE_ANGLE"),
])
def test_a_bad_culm_value_exits_2_with_one_line_naming_the_parameter(tmp_path, capsys, parameters, named):
    _plot_with_genotype(tmp_path, parameters)
    out = tmp_path / "out"
    assert main(["plot", "--config", str(tmp_path / "plot.toml"), "--out", str(out)]) == 2
    error = capsys.readouterr().err.strip().splitlines()
    assert len(error) == 1 and named in error[0] and "ear.toml" in error[0] and "genotype tall" in error[0], error
    assert not out.exists()  # refused before any ear grows


def test_read_culm_refuses_a_culm_it_cannot_build():
    def modules(*extra):
        return [Module("CulmInternode", (0.0, 100.0, 4.0)), Module("CulmSheath", (0.0, 90.0, 4.5)), *extra]

    assert read_culm(modules()).dimensions.internode_lengths == (100.0,)
    with pytest.raises(InputError, match=r"CulmSheath: expected one CulmSheath per node"):
        read_culm(modules(Module("CulmInternode", (1.0, 50.0, 4.0))))
    with pytest.raises(InputError, match=r"CulmBlade\(0\): .*flag leaf is the ear's"):
        read_culm(modules(Module("CulmBlade", (0.0, 150.0, 18.0, 18.0, 0.9, 20.0))))
    with pytest.raises(InputError, match=r"CulmBlade\(1\): expected a rank with a node"):
        read_culm(modules(Module("CulmBlade", (1.0, 150.0, 18.0, 18.0, 0.9, 20.0))))
    with pytest.raises(InputError, match=r"CulmInternode\(0\).length: expected a length >= 0 mm, got -1"):
        read_culm([Module("CulmInternode", (0.0, -1.0, 4.0)), Module("CulmSheath", (0.0, 90.0, 4.5))])
    with pytest.raises(InputError, match=r"CulmSheath: expected 3 parameters"):
        read_culm([Module("CulmSheath", (0.0, 90.0))])
    with pytest.raises(InputError, match=r"one diameter for every rank"):
        read_culm(modules(Module("CulmInternode", (1.0, 50.0, 3.0)), Module("CulmSheath", (1.0, 80.0, 4.5))))


def test_spica_config_lists_the_culm_externs_with_their_defaults(capsys):
    assert main(["config"]) == 0
    out = capsys.readouterr().out
    for line in ("# CULM_INTERNODE_F = 197.0", "# CULM_INTERNODE_F4 = 19.0", "# SHEATH_LENGTH_F1 = 138.5",
                 "# SHEATH_DIAMETER = 4.5", "# BLADE_LENGTH_F3 = 180.0", "# BLADE_WIDTH_F1 = 17.0",
                 "# BLADE_TIP_HEIGHT = 0.9"):
        assert line in out.splitlines(), line


def test_a_model_without_culm_modules_grows_on_the_default_culm(tmp_path):
    text = default_lsystem_path().read_text()
    start = text.index("\nCu --> ")
    end = re.compile(r"\n\S").search(text, start + 1).start()
    (tmp_path / "noculm.lsys").write_text(text[:start] + "\nCu --> *" + text[end:])
    (tmp_path / "ear.toml").write_text('[lsystem]\nfile = "noculm.lsys"\n')
    (tmp_path / "plot.toml").write_text('[genotypes.own]\nconfig = "ear.toml"\nshare = 1.0\n')
    config = load_plot_config(tmp_path / "plot.toml")
    culm = ear_culm(config, 0, ear_settings(config, 0, 5, 4, "draft"))
    assert culm.source == "default" and culm == DEFAULT_MODEL_CULM and culm.dimensions is DEFAULT_CULM
    assert culm.as_dict()["source"] == "default" and culm.as_dict()["internode_lengths"][0] == 197.0


def test_culm_externs_spread_among_the_distinct_ears_give_each_its_own_culm(tmp_path):
    from spica.canopy.stand import build_stand
    from spica.plots.grower import _culm_assignment

    config = load_plot_config(None, ["plot.width=0.3", "plot.length=0.1", "plot.rows=2", "culms.distinct_ears=3",
                                     "culms.ear_spread.CULM_INTERNODE_F=0.09"])
    stand = build_stand(config, 1)
    _, sources = _culm_assignment(stand, 3)
    internodes = []
    for g, seed, c in sources:
        factor = dict(zip(stand.ear_parameters, stand.ear_factors[c]))["CULM_INTERNODE_F"]
        culm = ear_culm(config, g, ear_settings(config, g, seed, 4, "draft", {"CULM_INTERNODE_F": factor}))
        assert culm.dimensions.internode_lengths[0] == round(197 * factor)  # a whole number in the model: rounded
        assert culm.dimensions.internode_lengths[1:] == DEFAULT_CULM.internode_lengths[1:]
        internodes.append(culm.dimensions.internode_lengths[0])
    assert len(set(internodes)) == 3


def test_culm_lengths_in_ear_spread_make_whole_culms_taller_or_shorter_with_the_asked_height_cv(tmp_path):
    from spica.canopy.stand import build_stand
    from spica.plots.grower import CULM_LENGTHS, _culm_assignment

    config = load_plot_config(None, ["culms.distinct_ears=4", f"culms.ear_spread.{CULM_LENGTHS}=0.09"])
    stand = build_stand(config, 2)
    assert stand.ear_parameters == (CULM_LENGTHS,)
    _, sources = _culm_assignment(stand, 4)
    default_collars = collar_heights(DEFAULT_CULM)
    for g, seed, c in sources:
        factor = float(stand.ear_factors[c, 0])
        culm = ear_culm(config, g, ear_settings(config, g, seed, 4, "draft", {CULM_LENGTHS: factor}))
        # every internode and sheath by the one factor: every collar (and the ear on the flag collar) with it
        np.testing.assert_allclose(collar_heights(culm.dimensions), default_collars * factor, rtol=1e-12)
        assert culm.dimensions.internode_diameter == DEFAULT_CULM.internode_diameter
        assert culm.blades == DEFAULT_BLADES[1:]
    # over the square metre's culms the flag collar's height varies with the asked CV (ECHAP: 9 %)
    heights = default_collars[0] * stand.ear_factors[:, 0]
    assert len(heights) > 400 and np.std(heights) / np.mean(heights) == pytest.approx(0.09, abs=0.01)
    # combined with a culm extern's own spread: both factors, the extern's first
    both = ear_settings(config, 0, 1, 4, "draft", {CULM_LENGTHS: 1.1, "CULM_INTERNODE_F": 1.2})
    assert both.lsystem_parameters["CULM_INTERNODE_F"] == pytest.approx(round(197 * 1.2) * 1.1, rel=1e-12)
    assert both.lsystem_parameters["SHEATH_LENGTH_F4"] == pytest.approx(109 * 1.1, rel=1e-12)
    # a model without culm lengths refuses it, naming the key
    start = default_lsystem_path().read_text()
    lines = [line for line in start.splitlines() if not line.startswith(("extern CULM_INTERNODE_F", "extern SHEATH_LENGTH_F"))]
    (tmp_path / "plain.lsys").write_text("\n".join(lines).replace("CULM_INTERNODE_F", "19").replace("SHEATH_LENGTH_F", "15") + "\n")
    (tmp_path / "ear.toml").write_text('[lsystem]\nfile = "plain.lsys"\n')
    (tmp_path / "plot.toml").write_text('[genotypes.plain]\nconfig = "ear.toml"\nshare = 1.0\n')
    plain = load_plot_config(tmp_path / "plot.toml")
    with pytest.raises(InputError, match=rf"culms.ear_spread.{CULM_LENGTHS}: expected an ear model with culm lengths"):
        ear_settings(plain, 0, 1, 4, "draft", {CULM_LENGTHS: 1.1})


@pytest.mark.slow
def test_a_plot_of_a_genotype_with_a_longer_internode_stands_its_ear_that_much_higher(tmp_path):
    import spica

    single = ["plot.width=0.05", "plot.length=0.05", "plot.rows=1", "plants.density=400", "tillers.ears_density=0",
              "tillers.mean=0", "plants.noise_along=0", "plants.noise_across=0", "culms.lean_main=0",
              "culms.lean_main_sd=0", "culms.distinct_ears=1"]
    _plot_with_genotype(tmp_path, {"CULM_INTERNODE_F3": 90})
    run = spica.plot(load_plot_config(tmp_path / "plot.toml", single), seed=3, frames=3, quality="draft",
                     in_process=True)
    assert run.n_culms == 1 and run.metadata["distinct_ears"][0]["culm"]["source"] == "model"
    assert run.metadata["distinct_ears"][0]["culm"]["internode_lengths"][3] == 90.0
    ear = run.ears[0]
    peduncle = np.isin(ear.vertex_organ, np.flatnonzero(ear.organ_type == "peduncle"))
    points, _ = run.culm_geometry(0, 0)
    foot = points[:ear.vertices.shape[1]][peduncle, 2].min()
    base = run.culm_transform[0][2, 3]
    # upright (no lean): the peduncle's foot on the flag collar, 50 mm above the default's
    assert foot - base == pytest.approx(collar_heights(DEFAULT_CULM)[0] + 50.0, abs=1e-6)
    # the culm's own organs: the top of its flag sheath at the same collar
    shape = run.culm_meshes[run.culm_shape[0]]
    sheath = shape.vertex_organ == int(np.flatnonzero(shape.organ_name == "sheath.0")[0])
    assert shape.green_vertices[sheath, 2].max() == pytest.approx(collar_heights(DEFAULT_CULM)[0] + 50.0, abs=1e-3)


def test_culm_shapes_of_one_culm_are_the_plots_shapes_and_each_distinct_culm_has_its_own():
    is_tiller = np.array([False, True, False, False, True, True, False])
    one = culm_shapes(is_tiller, np.zeros(7, dtype=np.int64))
    # one culm: a main stem's variant alternates among main stems, a tiller's among tillers (shapes 0-3)
    np.testing.assert_array_equal(one, [0, 2, 1, 0, 3, 2, 1])
    two = culm_shapes(is_tiller, np.array([0, 0, 1, 1, 1, 0, 0]))
    np.testing.assert_array_equal(two, [0, 2, 4, 5, 6, 3, 1])


def _plot_blades():
    """test_plot_blades, for its measure of a built blade on the surface (tests import by path)."""
    import importlib.util
    import sys

    spec = importlib.util.spec_from_file_location("plot_blades", TESTS / "test_plot_blades.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules.setdefault(spec.name, module)
    spec.loader.exec_module(module)
    return module
