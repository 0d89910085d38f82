import numpy as np

from spica.pipeline import grow
from spica.run import STAGES, stage_frames_of


def test_a_stage_is_the_first_frame_that_reaches_its_code():
    zadoks = np.array([55.0, 60.0, 65.0, 70.0, 74.99, 75.0, 80.0, 85.0, 90.0])
    assert stage_frames_of(zadoks) == {"heading": 0, "anthesis": 2, "milk": 5, "dough": 7}  # Z92 never reached


def test_the_pipeline_and_the_writers_use_the_same_stage_frames():
    run = grow(frames=7, collisions=False)
    assert run.metadata["stage_frames"] == stage_frames_of(run.zadoks)
    assert list(run.metadata["stage_frames"]) == list(STAGES)
    assert run.metadata["stage_frames"]["maturity"] == 6 and run.metadata["stage_frames"]["heading"] == 0
