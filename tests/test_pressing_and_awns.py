"""Pressing never leaves a pressed organ inside an awn: the awns it pushed into turn free.

The parameters are the WATDE0228 fit's best candidate of 2026-12-22 (a dense ear): before the
awns turned after pressing, its first frames had 10 to 22 awn-glume intersections each.
"""

import numpy as np
import pytest

import spica.pipeline as pipeline
from spica.ccd import intersecting_groups
from spica.config import Config
from spica.resolution import free_after_pressing

DENSE_EAR = {"SPIKELETS": 22.0, "RUDIMENTARY": 2.0, "INTERNODE_MEAN": 4.025, "INTERNODE_BELL": 0.189,
             "INTERNODE_PEAK": -0.182, "FLORET_LENGTH": 8.016, "FLORET_WIDTH": 4.33, "FLORET_DEPTH": 5.65,
             "GLUME_LENGTH": 10.458, "SPIKELET_ANGLE": 9.043, "FLORET_ANGLE": 19.406, "FLORET_ANGLE_INNER": 20.049,
             "SPIKELET_SIZE_RUDIMENTARY": 0.874}


def intersecting_pairs(run, frame):
    face_organ = run.vertex_organ[run.faces[:, 0]]
    keep = run.present[frame][face_organ]
    return intersecting_groups(run.vertices[frame].astype(np.float64), run.faces[keep], face_organ[keep],
                               run.organ_parent)


@pytest.fixture(scope="module")
def dense(grow_captured):
    """The dense ear (draft, 6 frames) and each frame as the resolution left it, before pressing."""
    return grow_captured(Config().with_lsystem_parameters(DENSE_EAR), frames=6, quality="draft")


def test_no_two_unattached_organs_of_a_dense_ear_intersect_at_any_frame(dense):
    run, _ = dense
    for frame in range(run.n_frames):
        pairs = intersecting_pairs(run, frame)
        assert len(pairs) == 0, [(run.organ_name[a], run.organ_name[b]) for a, b in pairs]
    assert run.metadata["collisions"]["turned_after_pressing"] > 0  # the case this test is about happened


def test_only_the_awns_turn_and_a_frame_without_contact_is_returned_as_it_is(dense):
    run, captured = dense
    rig, faces, settings = captured["rig"], captured["faces"], captured["settings"]
    resolved = captured["resolved"][1].astype(np.float64)
    present = captured["present"][1]
    # pressing nothing moves nothing: the same array back
    same, turned = free_after_pressing(resolved, resolved, faces, rig, present, settings)
    assert same is resolved and turned == 0
    pressed, _, _, _ = pipeline._press_frame(captured["resolved"][1], rig, faces, present, settings)
    from spica.contact import press_contacts

    squeezed, _, _ = press_contacts(captured["resolved"][1], faces, rig.vertex_organ, rig.press_group,
                                    settings.press_gap, parent=rig.parent, present=present)
    freed, turned = free_after_pressing(squeezed, resolved, faces, rig, present, settings)
    assert turned > 0 and np.array_equal(freed, pressed)
    changed = np.unique(rig.vertex_organ[np.any(freed != squeezed, axis=1)])
    assert set(run.organ_type[changed]) == {"awn"}  # pressed organs keep their pressed shape
