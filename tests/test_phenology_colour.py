"""Organ colours: green at heading, golden at maturity, awns and glume tips first."""

import numpy as np
import pytest

from spica.errors import InputError
from spica.phenology import DevelopmentParameters, organ_colour, senescence
from spica.phenology.colour import ORGAN_TYPES, colour_lead

P = DevelopmentParameters()
GREEN, RIPE = np.array(P.green_colour), np.array(P.ripe_colour)


@pytest.mark.parametrize("organ", ORGAN_TYPES)
def test_green_at_heading_and_golden_at_maturity(organ):
    # clocks at heading span -180 .. -60 Cd aa over the spike; at Z92 about 930 .. 1010
    for clock in (-180.0, -60.0):
        assert np.allclose(organ_colour(organ, clock), GREEN, atol=1e-4)
    for clock in (900.0, 1010.0):
        assert np.allclose(organ_colour(organ, clock), RIPE, atol=1e-3)


def test_senescence_is_logistic_around_its_midpoint():
    midpoint = P.senescence_midpoint * P.grain_filling_duration
    width = P.senescence_width * P.grain_filling_duration
    assert senescence(midpoint) == pytest.approx(0.5, abs=1e-15)
    assert senescence(midpoint + width) == pytest.approx(1 / (1 + np.exp(-1)), rel=1e-14)
    t = np.linspace(-200, 1200, 500)
    assert np.all(np.diff(senescence(t)) >= 0)


def test_awns_and_glume_tips_lead():
    clock = P.senescence_midpoint * P.grain_filling_duration - 25.0
    awn, glume_base, glume_tip = (senescence(clock + colour_lead(o, along=a)) for o, a in
                                  (("awn", 0.5), ("glume", 0.0), ("glume", 1.0)))
    assert awn > glume_base and glume_tip > glume_base
    assert colour_lead("awn") == P.awn_colour_lead
    assert colour_lead("glume", along=1.0) == P.glume_tip_colour_lead and colour_lead("glume", along=0.0) == 0.0
    # a colour is always between green and ripe
    colours = organ_colour("awn", np.linspace(-100, 1100, 50))
    fractions = (colours - GREEN) / (RIPE - GREEN)
    assert np.allclose(fractions, fractions[:, :1]) and np.all((fractions >= 0) & (fractions <= 1))
    with pytest.raises(InputError):
        organ_colour("stem", 0.0)
