"""Per-floret anthesis clocks: order across the spike and within spikelets."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from spica.errors import InputError
from spica.phenology import DevelopmentParameters, floret_anthesis, spikelet_position


def test_flowering_starts_at_the_basal_florets_of_central_spikelets():
    n = 20
    position = spikelet_position(np.arange(n), n)
    basal = floret_anthesis(position, np.ones(n))
    first = int(np.argmin(basal))
    assert abs(position[first] - 0.4) <= 0.5 / (n - 1)
    # spreads up and down from there
    assert np.all(np.diff(basal[first:]) > 0)
    assert np.all(np.diff(basal[: first + 1]) < 0)


def test_spread_across_the_spike_and_centre():
    p = DevelopmentParameters()
    ends = floret_anthesis([0.4, 0.0, 1.0], [1, 1, 1], p)
    assert ends.max() - ends.min() == pytest.approx(p.anthesis_spread)
    assert 0.5 * (ends.max() + ends.min()) == pytest.approx(p.anthesis)  # centred on mid-anthesis (Z65)


@given(st.floats(0, 1), st.integers(1, 5))
def test_within_a_spikelet_florets_flower_outwards(position, rank):
    times = floret_anthesis([position] * 2, [rank, rank + 1])
    assert times[1] - times[0] == pytest.approx(DevelopmentParameters().floret_rank_delay)


def test_floret_inputs_are_checked():
    with pytest.raises(InputError):
        floret_anthesis([1.2], [1])
    with pytest.raises(InputError):
        floret_anthesis([0.5], [0])
    with pytest.raises(InputError):
        spikelet_position([20], 20)
