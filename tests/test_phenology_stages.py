"""Zadoks stages from thermal time and back."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from spica.errors import InputError
from spica.phenology import DevelopmentParameters, STAGE_CODES, milestones, stage_name, thermal_time_of_stage, zadoks


def test_milestones_follow_the_parameters():
    p = DevelopmentParameters()
    assert milestones(p) == {"heading": 0.0, "anthesis": 100.0, "milk": 380.0, "dough": 820.0, "maturity": 1070.0}
    for name, time in milestones(p).items():
        assert zadoks(time, p) == STAGE_CODES[name]
        assert thermal_time_of_stage(STAGE_CODES[name], p) == pytest.approx(time, abs=1e-12)
    custom = DevelopmentParameters(heading_to_anthesis=130.0, grain_filling_duration=650.0, grain_max_rate_time=340.0)
    assert zadoks(130.0, custom) == 65.0 and zadoks(780.0, custom) == 85.0


@given(st.lists(st.floats(-200, 1500), min_size=2, max_size=30))
def test_zadoks_is_monotone_and_bounded(times):
    times = np.sort(times)
    codes = zadoks(times)
    assert np.all(np.diff(codes) >= 0)
    assert np.all((codes >= 55) & (codes <= 92))


@given(st.floats(55.0, 92.0))
def test_inverse_round_trip(code):
    assert zadoks(thermal_time_of_stage(code)) == pytest.approx(code, abs=1e-9)


def test_stage_between_milestones_is_linear():
    assert zadoks(50.0) == pytest.approx(60.0)
    assert zadoks(240.0) == pytest.approx(70.0)


def test_stage_names_and_refusals():
    assert list(stage_name([0, 99, 100, 500, 820, 1069, 1070, 2000])) == [
        "heading", "heading", "anthesis", "milk", "dough", "dough", "maturity", "maturity"]
    for bad in (54.9, 93.0, np.nan):
        with pytest.raises(InputError) as info:
            thermal_time_of_stage(bad)
        assert info.value.parameter == "zadoks"
