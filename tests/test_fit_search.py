"""spica fit end to end: parameter recovery, a small Watkins fit on Dask, the same seed gives the same fit.

Lean on purpose (a few dozen mature-ear evaluations in all): the default-budget fits of every
Watkins accession are in ``python -m benchmarks fit``.
"""

from __future__ import annotations

import json
import tomllib

import numpy as np
import pytest

from spica.config import Config, load_config
from spica.commands.fit import fit_command
from spica.commands.fit import fitted_toml
from spica.fit.parameters import free_parameters, model_defaults
from spica.fit.search import fit_parameters
from spica.data import reference_table_path
from spica.fit.target import read_profile_table, target_from_profile
from spica.outputs.profile import profile_of_file
from spica.pipeline.ear import grow_mature

# fits on a LocalCluster and their full runs: the slow part of `make test`
pytestmark = pytest.mark.slow


def test_parameters_that_made_a_target_are_recovered():
    """A target grown by spica from a known internode length is fitted back from the default."""
    default = model_defaults()["INTERNODE_MEAN"]
    truth = round(default + 0.8, 3)
    run = grow_mature(Config().with_lsystem_parameters({"INTERNODE_MEAN": truth}), quality="draft")
    from spica.measure.profile import enclosed_profile, spike_axis, spike_mesh

    arrays = (run.vertices[0], run.faces, run.vertex_organ, run.organ_type, run.present[0])
    target = target_from_profile(enclosed_profile(*spike_mesh(*arrays), axis=spike_axis(*arrays)), "known")
    free = free_parameters({"INTERNODE_MEAN": (default - 1.5, default + 1.5)})
    result = fit_parameters(target, free, budget=13, population=4, seed=0)
    assert result.start.values == {"INTERNODE_MEAN": default}
    best = result.best.measurement
    figures = np.array([best.length_mm / target.length_mm, best.max_section_mm2 / target.max_section_mm2,
                        best.volume_mm3 / target.volume_mm3]) - 1
    recovered = abs(result.best.values["INTERNODE_MEAN"] - truth) <= 0.02 * truth
    profile_within = np.abs(figures).max() <= 0.02 and np.abs(best.bins - target.bins).max() <= 0.02
    assert recovered or profile_within, (result.best.values, figures)
    assert result.best.loss < result.start.loss


@pytest.fixture(scope="module")
def small_fit(tmp_path_factory):
    """WATDE0323 (short and dense) of the reference spikes shipped with spica (``--reference watkins``), two
    free parameters, 13 evaluations on a 2-worker LocalCluster."""
    out = tmp_path_factory.mktemp("fit") / "dense"
    table = reference_table_path("watkins")
    report = fit_command(None, reference="watkins", out=str(out), genotype="WATDE0323", budget=13, workers=2,
                         parameters="SPIKELETS,INTERNODE_MEAN", seed=0, run_frames=10, run_quality="draft")
    return table, out, report


def test_small_watkins_fit_improves_on_the_default_start(small_fit):
    table, out, report = small_fit
    result = report.result
    defaults = model_defaults()
    assert result.start.values == {"SPIKELETS": defaults["SPIKELETS"], "INTERNODE_MEAN": defaults["INTERNODE_MEAN"]}
    assert len(result.evaluations) == 13
    assert result.best.loss < result.start.loss
    record = json.loads((out / "fit.json").read_text())
    assert record["best"]["loss"] == result.best.loss and len(record["evaluations"]) == 13
    assert [p["name"] for p in record["parameters"]] == ["SPIKELETS", "INTERNODE_MEAN"]
    for p in record["parameters"]:
        assert p["low"] <= p["default"] <= p["high"] and p["low"] <= p["best"] <= p["high"]
    assert (out / "fit.png").stat().st_size > 10_000


def test_fitted_run_is_checked_against_the_same_measurement(small_fit):
    """fitted.toml grows the best values; the full run is intersection-free and measured like the target."""
    from spica.commands.check import check_frames

    table, out, report = small_fit
    best = report.fitted  # the best candidate whose full run is intersection-free
    config = load_config(out / "fitted.toml")
    assert {k: config.lsystem_parameters[k] for k in best.values} == best.values
    manifest = json.loads((out / "fitted-run" / "run.json").read_text())
    assert {k: manifest["config"]["lsystem"]["parameters"][k] for k in best.values} == best.values
    assert check_frames(out / "fitted-run" / "ear_frames.npz").ok
    # the same measurement as the CT table: spica profile of the run, against the table's mean
    profile = profile_of_file(out / "fitted-run" / "ear_frames.npz")
    record = json.loads((out / "fit.json").read_text())["fitted_run"]
    assert record["intersection_free"] is True
    # the full runs tried: best candidates first, all but the last with intersections
    attempts = record["attempts"]
    assert attempts[-1]["intersection_free"] and not any(a["intersection_free"] for a in attempts[:-1])
    assert [a["search_loss"] for a in attempts] == sorted(a["search_loss"] for a in attempts)
    assert attempts[0]["search_loss"] == report.result.best.loss and record["evaluation"] == best.index
    assert record["measurement"]["length_mm"] == pytest.approx(profile.length_mm, rel=1e-12)
    assert record["measurement"]["max_section_mm2"] == pytest.approx(profile.max_section_mm2, rel=1e-12)
    target = read_profile_table(table, "WATDE0323")
    assert record["relative_errors"]["length"] == pytest.approx(profile.length_mm / target.length_mm - 1)
    assert record["correlation"] == pytest.approx(np.corrcoef(profile.bins / profile.bins.max(), target.bins)[0, 1])
    # the full run follows the evaluation path: same spike within a few percent
    assert profile.length_mm == pytest.approx(best.measurement.length_mm, rel=0.05)
    # what the target does not pin, on the ear grown: its glume to lemma, its awns at heading
    grown = {**model_defaults(), **config.lsystem_parameters}
    morphology = {c["name"]: c for c in record["morphology"]}
    assert morphology["glume_to_lemma"]["value"] == pytest.approx(grown["GLUME_LENGTH"] / grown["FLORET_LENGTH"])
    frames = np.load(out / "fitted-run" / "ear_frames.npz")
    awns = np.flatnonzero((frames["organ_type"] == "awn") & frames["present"][0])
    chords = np.array([np.diff(frames["vertices"][0][frames["vertex_organ"] == a][-2:].astype(float), axis=0)[0]
                       for a in awns])
    assert morphology["awn_angle_edge_view_deg"]["value"] == pytest.approx(
        np.median(np.degrees(np.arctan2(np.abs(chords[:, 1]), chords[:, 2]))))
    for check in morphology.values():
        assert check["within"] == (check["low"] <= check["value"] <= check["high"])


def test_same_seed_gives_the_same_fit_on_dask_and_in_process(small_fit):
    table, out, report = small_fit
    target = read_profile_table(table, "WATDE0323")
    again = fit_parameters(target, free_parameters(["SPIKELETS", "INTERNODE_MEAN"]), budget=13, seed=0)
    first = report.result
    assert [e.values for e in again.evaluations] == [e.values for e in first.evaluations]
    assert [e.loss for e in again.evaluations] == [e.loss for e in first.evaluations]
    assert fitted_toml(again, again.evaluations[report.fitted.index]) == (out / "fitted.toml").read_text()
    assert tomllib.loads((out / "fitted.toml").read_text())["run"]["seed"] == 0


def test_a_candidate_that_cannot_be_grown_in_full_gives_way_to_the_next(small_fit, tmp_path, monkeypatch):
    """The evaluations see only the mature ear: a best candidate whose heading frame cannot be freed is skipped."""
    import spica.commands.grow
    from spica.errors import SpicaError
    from spica.commands.fit import write_fit_outputs

    table, out, report = small_fit
    real_grow = spica.commands.grow.grow_command
    calls = []

    def grow_failing_first(**kwargs):
        calls.append(kwargs["config"])
        if len(calls) == 1:
            raise SpicaError("the ear intersects itself at heading (1 organ pair: awn.1 and glume.2)")
        return real_grow(**kwargs)

    monkeypatch.setattr(spica.commands.grow, "grow_command", grow_failing_first)
    folder, check, fitted = write_fit_outputs(report.result, tmp_path / "again", frames=10, quality="draft")
    attempts = json.loads((folder / "fit.json").read_text())["fitted_run"]["attempts"]
    assert attempts[0]["error"].startswith("the ear intersects itself at heading")
    assert attempts[0]["evaluation"] == report.result.best.index and not attempts[0]["intersection_free"]
    assert len(attempts) >= 2 and "error" not in attempts[-1]
    assert fitted.index != report.result.best.index and fitted.index == attempts[-1]["evaluation"]
    assert load_config(folder / "fitted.toml").lsystem_parameters["SPIKELETS"] == fitted.values["SPIKELETS"]
    assert sorted(p.name for p in folder.iterdir()) == ["fit.json", "fit.png", "fitted-run", "fitted.toml"]

    monkeypatch.setattr(spica.commands.grow, "grow_command", lambda **kwargs: (_ for _ in ()).throw(SpicaError("no")))
    with pytest.raises(SpicaError, match="none of the .* best candidates grows in full: no"):
        write_fit_outputs(report.result, tmp_path / "never", frames=10, quality="draft")
    assert not (tmp_path / "never").exists()


def test_a_full_run_that_takes_too_long_gives_way(small_fit, tmp_path):
    """A candidate still growing after full_run_seconds is passed over; when every one is, the fit says so."""
    from spica.errors import SpicaError
    from spica.commands.fit import MAX_FULL_RUNS, write_fit_outputs

    table, out, report = small_fit
    with pytest.raises(SpicaError, match=f"none of the {MAX_FULL_RUNS} best candidates grows in full: "
                                         r"the full grow was still at its \w+ stage \(\d+%\) after 0 s"):
        write_fit_outputs(report.result, tmp_path / "slow", frames=10, quality="draft", full_run_seconds=0.0)
    assert not (tmp_path / "slow").exists() and not list(tmp_path.glob(".slow*"))


def test_a_full_run_set_to_take_too_long_gives_way_early():
    """The deadline projects the collision stage's pace: a slow one stops before the deadline, a quick one never."""
    import time

    from spica.errors import SpicaError
    from spica.commands.fit import _deadline

    slow = _deadline(2.0)
    slow("growth", 1.0)
    slow("collisions", 0.01)
    time.sleep(0.25)  # past a tenth of the deadline: 0.25 s for 1 % of the frames is about 25 s in all
    with pytest.raises(SpicaError, match=r"set to take about \d+ s, more than 2 s \(its collisions stage at 2%"):
        slow("collisions", 0.02)
    quick = _deadline(2.0)
    quick("collisions", 0.01)
    time.sleep(0.25)
    quick("collisions", 0.5)  # about 0.5 s in all
    quick("outputs", 0.0)
    time.sleep(1.8)
    with pytest.raises(SpicaError, match=r"still at its outputs stage \(0%\) after 2 s"):
        quick("outputs", 0.0)
