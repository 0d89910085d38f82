"""Each floret and glume vertex's place on its own organ, from its template's (patch, u, v)."""

import numpy as np
import pytest

from spica.surfaces.bezier import basis_matrix
from spica.meshing.repolygonization import TIP_CORNER, detect_charts
from spica.organs.geometry import organ_templates
from spica.organs.surface_coordinates import organ_surface_coordinates, template_surface_coordinates
from spica.surfaces.templates import surface_template


def _template(name, quality="draft"):
    template = organ_templates(np.array([name]), quality).surfaces[name]
    local = surface_template(name).local_patches()
    return template, local, template.mesh.evaluate(local)


@pytest.mark.parametrize("quality", ["draft", "normal"])
def test_a_glumes_across_coordinate_is_its_u_and_the_keel_is_its_midline(quality):
    template, local, points = _template("glume", quality)
    coordinates = template_surface_coordinates(template.mesh, local, "glume")
    along, across = coordinates.T
    assert np.array_equal(across, template.mesh.uv[:, 0])
    # the glume's net is symmetric about x = 0: u = 1/2 is its keel, and x keeps the sign of u - 1/2
    midline = np.stack([np.full(1025, 0.5), np.linspace(0.0, 1.0, 1025)], axis=1)
    keel = basis_matrix(midline, (4, 4)) @ local[0].reshape(-1, 3)
    assert np.abs(keel[:, 0]).max() < 1e-12
    assert keel[:, 1].min() <= points[:, 1].min() + 1e-12  # the keel is the deepest line (it bulges to -y)
    side = np.abs(across - 0.5) > 1e-6
    assert (np.sign(points[side, 0]) == np.sign(across[side] - 0.5) * np.sign(local[0, -1, 1, 0])).all()
    assert along.min() == 0.0 and along.max() == 1.0
    assert np.allclose(along, points[:, 2] / points[:, 2].max())


@pytest.mark.parametrize("quality", ["draft", "normal"])
def test_a_florets_across_coordinate_is_its_azimuth_from_the_lemmas_midrib(quality):
    """0 on the up (lemma) side's meridian, 1 on the palea's, 1/2 at the sides; the quarters' meridian
    vertices exactly there, so no triangle but the tip's fan straddles the fold."""
    template, local, points = _template("floret", quality)
    mesh = template.mesh
    along, across = template_surface_coordinates(mesh, local, "floret").T
    tip = int(np.argmax(points[:, 2]))
    radius = np.hypot(points[:, 0], points[:, 1])
    body = radius > 1e-3 * radius.max()
    assert not body[tip]
    unsnapped = np.ones(len(points), bool)
    for patch, (kind, (a, b)) in enumerate(detect_charts(local)):
        assert kind == TIP_CORNER
        unsnapped &= ~((mesh.patch == patch) & ((mesh.uv[:, 0] == a) | (mesh.uv[:, 1] == b)))
    # away from the meridians: the azimuth itself; on them: the nearest quarter turn, to 0.02
    cosine = points[:, 1] / np.where(body, radius, 1.0)
    assert np.allclose(np.cos(np.pi * across[body & unsnapped]), cosine[body & unsnapped], atol=1e-9)
    meridian = body & ~unsnapped
    assert set(np.unique(across[meridian])) == {0.0, 0.5, 1.0}
    assert np.allclose(np.cos(np.pi * across[meridian]), cosine[meridian], atol=0.02)
    assert (points[across == 0.0, 1][body[across == 0.0]] > 0).all()  # the lemma: the floret's up side
    assert (points[across == 1.0, 1] < 0).all()
    span = np.ptp(across[mesh.faces], axis=1)
    fan = (mesh.faces == tip).any(axis=1)
    assert span[~fan].max() <= 0.5 + 1e-12
    assert along[tip] == 1.0 and along.min() == 0.0


def test_an_ears_vertices_take_their_templates_coordinates_organ_by_organ():
    """Organs in any order, each its template's vertices; an organ of another vertex count (another
    template) and a type meshed from the user's own surfaces get NaN, as do the other organs."""
    glume = template_surface_coordinates(_template("glume")[0].mesh, _template("glume")[1], "glume")
    floret = template_surface_coordinates(_template("floret")[0].mesh, _template("floret")[1], "floret")
    types = np.array(["floret", "awn", "glume", "floret", "rachis"])
    counts = [len(floret), 12, len(glume), len(floret) + 1, 8]
    vertex_organ = np.repeat(np.arange(5), counts)
    coordinates = organ_surface_coordinates(types, vertex_organ, "draft")
    assert np.array_equal(coordinates[vertex_organ == 0], floret)
    assert np.array_equal(coordinates[vertex_organ == 2], glume)
    assert np.isnan(coordinates[np.isin(vertex_organ, [1, 3, 4])]).all()
    own = organ_surface_coordinates(types, vertex_organ, "draft", own_templates=("glume",))
    assert np.isnan(own[vertex_organ == 2]).all() and np.array_equal(own[vertex_organ == 0], floret)
