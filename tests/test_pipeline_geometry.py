"""The default ear's geometry on the real meshes: free of intersections where the pipeline needs it."""

import numpy as np
import pytest

import spica.pipeline as pipeline
from spica.config import Config
from spica.resolution import ResolutionSettings


def targets_of(parameters, seed, frames=8):
    """The uncorrected growth targets (T, n, 3) and the rig, captured from a run with collisions off."""
    captured = {}
    original = pipeline.resolve_growth

    def capture(targets, faces, rig, present, settings, **options):
        captured.update(targets=targets, faces=faces, rig=rig, present=present)
        return original(targets, faces, rig, present, ResolutionSettings(enabled=False))

    base = Config()
    config = Config(base.values, base.development, parameters).with_values(collisions__enabled=False)
    pipeline.resolve_growth = capture
    try:
        run = pipeline.grow(config, frames=frames, seed=seed)
    finally:
        pipeline.resolve_growth = original
    return run, captured


@pytest.mark.parametrize("parameters, seed", [({}, 0), ({}, 1), ({}, 7), ({"SPIKELETS": 24}, 2),
                                              ({"SPIKELETS": 12}, 3), ({"AWNED": 0}, 4)])
def test_default_ear_is_free_at_heading_before_any_correction(parameters, seed):
    # resolution needs a free start; later frames are its job (see the next test)
    run, captured = targets_of(parameters, seed)
    for frame in (0,):
        pairs = pipeline._intersecting_organs(captured["targets"][frame], captured["faces"], captured["rig"],
                                              captured["present"][frame])
        names = [(run.organ_name[a], run.organ_name[b]) for a, b in pairs[:5]]
        assert len(pairs) == 0, (frame, names)


def test_the_check_would_see_an_intersection():
    # the same test on a deliberately overlapping ear: turn every inner floret onto its basal neighbour
    run, captured = targets_of({"FLORET_ANGLE_INNER": 0, "FLORET_ANGLE": 5}, 0)
    pairs = pipeline._intersecting_organs(captured["targets"][0], captured["faces"], captured["rig"],
                                          captured["present"][0])
    assert len(pairs) > 0
    assert np.all(run.organ_type[pairs[:, 0]] == "floret")


@pytest.mark.parametrize("seed, frames", [(1, 50), (2, 100), (5, 30)])
def test_after_resolution_no_unattached_organs_intersect_at_any_frame(seed, frames):
    from spica.ccd.check import check_arrays

    run = pipeline.grow(seed=seed, frames=frames)
    counts = run.metadata["collisions"]
    assert counts["contacts"] > 0  # growth really brings organs together ...
    report = check_arrays(run.vertices, run.faces, run.vertex_organ, run.organ_name, run.organ_parent, run.present)
    assert report.ok, report.format()  # ... and none passes through another
    assert run.traits["collisions_resolved"].sum() == counts["resolved"]
