import numpy as np

from spica.phenology.frames import frame_schedule
from spica.run import STAGES, stage_frames_of


def test_a_stage_is_the_first_frame_that_reaches_its_code():
    zadoks = np.array([55.0, 60.0, 65.0, 70.0, 74.99, 75.0, 80.0, 85.0, 90.0])
    assert stage_frames_of(zadoks) == {"heading": 0, "anthesis": 2, "milk": 5, "dough": 7}  # Z92 never reached


def test_every_stage_has_a_frame_even_in_a_short_run():
    # the pipeline's stage frames are stage_frames_of(frame_schedule(n).zadoks); that the written
    # files follow them is tested on the default run (test_grow_end_to_end)
    stages = stage_frames_of(frame_schedule(7).zadoks)
    assert list(stages) == list(STAGES)
    assert stages["maturity"] == 6 and stages["heading"] == 0
