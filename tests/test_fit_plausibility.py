"""The measured relations a fit reports on its ear (spica.fit.plausibility) and the awn angles they read."""

from types import SimpleNamespace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from spica.fit.parameters import model_defaults
from spica.fit.plausibility import GLUME_TO_LEMMA, MorphologyCheck, morphology_checks
from spica.measure.awns import AWN_ANGLES_AT_HEADING, awn_angles


def _run(chords, types=None, present=None):
    """A one-frame run of organs of 5 vertices each: three on a ring, then the base and the tip centre (the
    generalised cylinder's layout), the tip along ``chords`` (o, 3) from a base at the organ's index on x."""
    chords = np.asarray(chords, dtype=np.float64).reshape(-1, 3)
    points = []
    for organ, chord in enumerate(chords):
        base = np.array([10.0 * organ, 0.0, 0.0])
        ring = base + np.array([[0.3, 0, 0], [-0.15, 0.26, 0], [-0.15, -0.26, 0]])
        points.append(np.vstack([ring, base, base + chord]))
    k = len(chords)
    return SimpleNamespace(vertices=np.vstack(points)[None].astype(np.float32),
                           vertex_organ=np.repeat(np.arange(k), 5),
                           organ_type=np.array(types or ["awn"] * k),
                           present=np.array([present or [True] * k]))


def _towards(edge, face, length=40.0):
    """A chord of ``length`` whose edge-view (y-z) and face-view (x-z) angles off +z are ``edge``, ``face``."""
    y, x = np.tan(np.radians(edge)), np.tan(np.radians(face))
    chord = np.array([x, y, 1.0])
    return length * chord / np.linalg.norm(chord)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(st.floats(0, 80), st.floats(0, 80)), min_size=1, max_size=6))
def test_awn_angles_are_the_chords_angles_in_each_view(angles):
    run = _run([_towards(e, f) for e, f in angles])
    organs, edge, face = awn_angles(run)
    assert list(organs) == list(range(len(angles)))
    # float32 vertices 40 mm out: a few thousandths of a degree
    np.testing.assert_allclose(edge, [e for e, _ in angles], atol=2e-3)
    np.testing.assert_allclose(face, [f for _, f in angles], atol=2e-3)


def test_only_the_awns_present_at_the_frame_are_measured():
    run = _run([_towards(10, 5), _towards(30, 0), _towards(50, 50)], types=["awn", "floret", "awn"],
               present=[True, True, False])
    organs, edge, face = awn_angles(run)
    assert list(organs) == [0]
    assert edge[0] == pytest.approx(10, abs=2e-3) and face[0] == pytest.approx(5, abs=2e-3)


def test_a_downward_awn_reads_past_90_degrees():
    organs, edge, face = awn_angles(_run([[0.0, 1.0, -1.0]]))
    assert edge[0] == pytest.approx(135.0) and face[0] == pytest.approx(180.0)


def test_the_default_ears_proportions_are_within_and_a_glume_as_long_as_its_lemma_is_not():
    defaults = model_defaults()
    awned = _run([_towards(11.0, 11.5), _towards(10.0, 12.0), _towards(12.0, 11.0)])
    checks = {c.name: c for c in morphology_checks(defaults, awned)}
    assert checks["glume_to_lemma"].value == pytest.approx(defaults["GLUME_LENGTH"] / defaults["FLORET_LENGTH"])
    assert (checks["glume_to_lemma"].low, checks["glume_to_lemma"].high) == GLUME_TO_LEMMA
    assert checks["awn_angle_edge_view_deg"].value == pytest.approx(11.0, abs=2e-3)  # the median
    assert checks["awn_angle_face_view_deg"].value == pytest.approx(11.5, abs=2e-3)
    assert all(c.within for c in checks.values())
    # a fit that lengthens the glume to its lemma's length, and whose awns splay (WATDE0253's, 53 degrees)
    splayed = _run([_towards(53.0, 12.0)] * 3)
    checks = {c.name: c for c in morphology_checks({**defaults, "GLUME_LENGTH": 8.0, "FLORET_LENGTH": 8.0}, splayed)}
    assert checks["glume_to_lemma"].value == 1.0 and not checks["glume_to_lemma"].within
    assert not checks["awn_angle_edge_view_deg"].within and checks["awn_angle_face_view_deg"].within
    assert "measured 0.5-0.7" in checks["glume_to_lemma"].describe()


def test_an_awnless_ear_has_no_awn_checks_and_a_model_without_glume_lengths_no_glume_check():
    checks = morphology_checks(model_defaults(), _run([[0, 0, 5.0]], types=["floret"]))
    assert [c.name for c in checks] == ["glume_to_lemma"]
    checks = morphology_checks({"FLORET_LENGTH": 12.0}, _run([_towards(11.0, 11.0)]))
    assert [c.name for c in checks] == ["awn_angle_edge_view_deg", "awn_angle_face_view_deg"]


def test_the_ranges_are_closed():
    low, high = AWN_ANGLES_AT_HEADING["edge"]
    assert MorphologyCheck("x", low, low, high, "").within and MorphologyCheck("x", high, low, high, "").within
    assert not MorphologyCheck("x", np.nextafter(high, np.inf), low, high, "").within


def test_spica_fit_notes_what_lies_outside_its_measured_range(monkeypatch, capsys, tmp_path):
    """The command's report: a line for each relation outside its range, the exit code the intersections' alone."""
    import spica.commands.fit as fit

    outside = MorphologyCheck("glume_to_lemma", 1.0, *GLUME_TO_LEMMA, "GrassBase")
    inside = MorphologyCheck("awn_angle_face_view_deg", 11.0, *AWN_ANGLES_AT_HEADING["face"], "3dCAP-Wheat")
    check = SimpleNamespace(loss=1.0, correlation=0.96, intersection_free=True, morphology=(outside, inside))
    result = SimpleNamespace(start=SimpleNamespace(loss=40.0), evaluations=[None] * 3)
    report = SimpleNamespace(out=tmp_path / "fit", result=result, check=check, fitted=SimpleNamespace(loss=0.9))
    monkeypatch.setattr(fit, "fit_command", lambda *args, **kwargs: report)
    from spica.cli import main

    assert main(["fit", "--reference", "watkins", "--genotype", "WATDE0253", "--out", str(tmp_path / "fit")]) == 0
    printed = capsys.readouterr().out
    assert "note: the fitted ear's glume_to_lemma 1 (measured 0.5-0.7, GrassBase)" in printed
    assert "awn_angle_face_view_deg" not in printed
