"""What the objective does not see: measured relations of the ear's organs that a CT profile does not pin,
checked on the fitted ear and reported (``fit.json``'s ``fitted_run.morphology``, a note line of ``spica fit``).

The profile is the enclosed section along the spike. It cannot tell long glumes from long florets, and it
leaves the awns out, so a fit can reach its target with organs that no wheat has. Two are checked:

- the glume against the lemma (the floret: lemma and palea): the upper glume is 0.5-0.7 times the adjacent
  lemma in bread wheat (GrassBase, *Triticum aestivum*; ``GLUME_LENGTH / FLORET_LENGTH``, 0.625 in the
  default ear);
- the awns at heading (:data:`spica.measure.awns.AWN_ANGLES_AT_HEADING`, the median over the ear's awns, each
  view): a floret that ends among the glumes of the spikelets above sends its awn into them, and the turns
  that keep an awn out of other organs then splay it.

They are reported, not enforced: the fitted values are those the objective finds. A user who wants them held
bounds the parameters that move them (``spica fit --parameters ...,FLORET_LENGTH=11:15,GLUME_LENGTH=6:8``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import numpy as np

from spica.measure.awns import AWN_ANGLES_AT_HEADING, awn_angles

__all__ = ["GLUME_TO_LEMMA", "MorphologyCheck", "morphology_checks"]

#: upper glume / adjacent lemma in bread wheat (GrassBase, *Triticum aestivum*)
GLUME_TO_LEMMA = (0.5, 0.7)


@dataclass(frozen=True)
class MorphologyCheck:
    """One measured relation on the fitted ear: its value and the measured range it should lie in."""

    name: str
    value: float
    low: float
    high: float
    source: str

    @property
    def within(self) -> bool:
        return self.low <= self.value <= self.high

    def as_dict(self) -> dict:
        return {"name": self.name, "value": self.value, "low": self.low, "high": self.high, "within": self.within,
                "source": self.source}

    def describe(self) -> str:
        """One line: the value and the range."""
        return f"{self.name} {self.value:.3g} (measured {self.low:g}-{self.high:g}, {self.source})"


def morphology_checks(parameters: Mapping[str, float], run) -> tuple[MorphologyCheck, ...]:
    """The checks of the module notes on an ear grown with the model ``parameters`` (every ``extern`` of the
    model, as grown) whose first frame is heading: ``run`` an :class:`~spica.run.EarRun`. The glume's check
    only for a model with both lengths, the awns' only when the ear has awns at heading."""
    checks = []
    if "GLUME_LENGTH" in parameters and "FLORET_LENGTH" in parameters:
        checks.append(MorphologyCheck("glume_to_lemma",
                                      float(parameters["GLUME_LENGTH"]) / float(parameters["FLORET_LENGTH"]),
                                      *GLUME_TO_LEMMA, "GrassBase: upper glume 0.5-0.7 x the adjacent lemma"))
    _, edge, face = awn_angles(run, 0)
    if len(edge):
        for view, angles in (("edge", edge), ("face", face)):
            checks.append(MorphologyCheck(f"awn_angle_{view}_view_deg", float(np.median(angles)),
                                          *AWN_ANGLES_AT_HEADING[view],
                                          "3dCAP-Wheat: awn to rachis 9.6 (edge) and 11.7 (face) degrees at heading"))
    return tuple(checks)
