"""The frame schedule and every organ's developmental state per frame."""

import numpy as np
import pytest

from spica.errors import InputError
from spica.growth import builtin_key_poses
from spica.phenology import (FILLED_POSE_TIME, HEADING_POSE_TIME, DevelopmentParameters, floret_anthesis,
                             frame_schedule, grain_size_factor, organ_development)

TYPES = ["floret", "floret", "floret", "awn", "glume", "rachis", "peduncle", "leaf"]
POSITION = [0.4, 1.0, 0.1, 0.1, 0.4, 0.0, 0.0, 0.0]
RANK = [1, 3, 2, 2, 1, 1, 1, 1]


def test_schedule_runs_from_heading_to_maturity():
    p = DevelopmentParameters()
    schedule = frame_schedule(100, p)
    assert schedule.n_frames == 100
    assert schedule.thermal_time[0] == 0.0 and schedule.thermal_time[-1] == p.maturity
    assert np.allclose(np.diff(schedule.thermal_time), p.maturity / 99)
    assert schedule.zadoks[0] == 55.0 and schedule.zadoks[-1] == 92.0
    assert schedule.stage[0] == "heading" and schedule.stage[-1] == "maturity"
    assert schedule.day is None
    assert frame_schedule(3, run_length=500.0).thermal_time.tolist() == [0.0, 250.0, 500.0]
    for bad in (1, 2.5, True):
        with pytest.raises(InputError):
            frame_schedule(bad)
    with pytest.raises(InputError):
        frame_schedule(10, run_length=-5.0)


def test_every_organ_starts_at_its_heading_pose_and_reaches_its_last():
    schedule = frame_schedule(200)
    state = organ_development(schedule, TYPES, POSITION, RANK, fertile=[True, False, True, True, True, True, True, True])
    assert state.pose_time.shape == (200, len(TYPES))
    assert np.all(state.pose_time[0] == HEADING_POSE_TIME)
    # pose time never decreases, and is 0 exactly at the organ's own anthesis
    assert np.all(np.diff(state.pose_time, axis=0) >= -1e-9)
    anthesis = floret_anthesis(POSITION[:3], RANK[:3])
    for i in range(3):
        before = schedule.thermal_time < anthesis[i]
        assert np.all(state.pose_time[before, i] < 0) and np.all(state.pose_time[~before, i] >= 0)
        # before anthesis the pose time runs linearly from heading to anthesis
        assert np.allclose(state.pose_time[before, i],
                           HEADING_POSE_TIME * (1 - schedule.thermal_time[before] / anthesis[i]), rtol=1e-12)
    # a fertile floret ends at its filled pose, a sterile one keeps its anthesis pose
    assert state.pose_time[-1, 0] == pytest.approx(FILLED_POSE_TIME, rel=1e-6)
    assert state.pose_time[-1, 1] == 0.0
    # every built-in organ reaches its last key pose by maturity
    for i, organ in enumerate(TYPES):
        if organ == "floret" and i == 1:
            continue
        # (the fill logistic is within 1e-6 of full by then)
        assert state.pose_time[-1, i] >= builtin_key_poses(organ).key_times[-1] * (1 - 1e-6) - 1e-9, organ


def test_colours_presence_scale_and_grain_traits():
    p = DevelopmentParameters()
    schedule = frame_schedule(50, p)
    aborted = [False, False, True, True, False, False, False, False]
    state = organ_development(schedule, TYPES, POSITION, RANK, aborted=aborted)
    assert np.allclose(state.colour[0], p.green_colour, atol=1e-4)
    assert np.allclose(state.colour[-1], p.ripe_colour, atol=1e-3)
    # the aborted floret and its awn disappear at their anthesis
    assert state.present[0].all()
    clock = state.clock[:, 2]
    assert np.array_equal(state.present[:, 2], clock < 0) and np.array_equal(state.present[:, 3], clock < 0)
    assert state.present[:, [0, 1, 4, 5, 6, 7]].all()
    # scale is 1 at heading, and grows towards the grain's size factor
    assert np.all(state.scale[0] == 1.0)
    factor = np.cbrt(grain_size_factor(POSITION[1], RANK[1], p))
    assert np.allclose(state.scale[-1, 1], factor, rtol=1e-6)
    assert np.all(state.scale[:, 4:] == 1.0)
    # grain traits only where a grain grows
    assert np.all(np.isnan(state.grain_mass[:, 2:]))
    assert state.grain_mass[-1, 0] == pytest.approx(p.grain_final_mass * grain_size_factor(0.4, 1, p), rel=1e-9)
    assert np.all(np.diff(state.grain_mass[:, 0]) >= 0)
    assert np.all(state.grain_length[:, 0] <= p.grain_length_final)
