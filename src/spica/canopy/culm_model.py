"""The culm below the ear as the ear's L-system model describes it: its culm modules, read into dimensions.

The default model (``default_ear.lsys``) interprets the peduncle's foot into one module per organ of the
culm below the ear, ranks counted down from the flag leaf (0 = F: the internode below the flag node and
the flag sheath; k = F-k), from ``extern`` parameters a user can set (``CULM_INTERNODE_F``,
``SHEATH_LENGTH_F1``, ``BLADE_WIDTH_F2``, ...):

- ``CulmInternode(rank, length, diameter)``: the internode below node ``rank``;
- ``CulmSheath(rank, length, diameter)``: the sheath from node ``rank`` up to its collar;
- ``CulmBlade(rank, length, max_width, base_angle, tip_height, twist)``: blade F-``rank`` as a
  :class:`~spica.canopy.blades.BladeShape` (rank >= 1: the flag leaf is the ear's own ``~leaf``).

Lengths and diameters in mm, angles in degrees, tip height in blade lengths. No turtle command draws
them (the turtle ignores modules it does not know), so the ear's own geometry does not see them;
:func:`read_culm` turns them into a :class:`ModelCulm`. A model without any of them (a user's own ear
model, or one written before the culm was part of the model) has the default culm
(:data:`DEFAULT_MODEL_CULM`, ``source = "default"``), which is the default model's, value for value.

spica's culm has one internode diameter and one sheath diameter for all ranks (no per-internode
diameter is measured): modules of different ranks that give different diameters are refused.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Mapping, Sequence

from spica.canopy.blades import DEFAULT_BLADES, BladeShape
from spica.canopy.culm import DEFAULT_CULM, CulmDimensions
from spica.errors import InputError

__all__ = ["ModelCulm", "DEFAULT_MODEL_CULM", "CULM_MODULES", "read_culm"]

#: the culm modules and their parameters, in order
CULM_MODULES = {
    "CulmInternode": ("rank", "length", "diameter"),
    "CulmSheath": ("rank", "length", "diameter"),
    "CulmBlade": ("rank", "length", "max_width", "base_angle", "tip_height", "twist"),
}
#: the default model's extern behind each module parameter ("{f}": F, F1, F2, ... of the module's rank)
_EXTERNS = {
    ("CulmInternode", "length"): "CULM_INTERNODE_{f}", ("CulmInternode", "diameter"): "CULM_INTERNODE_DIAMETER",
    ("CulmSheath", "length"): "SHEATH_LENGTH_{f}", ("CulmSheath", "diameter"): "SHEATH_DIAMETER",
    ("CulmBlade", "length"): "BLADE_LENGTH_{f}", ("CulmBlade", "max_width"): "BLADE_WIDTH_{f}",
    ("CulmBlade", "base_angle"): "BLADE_BASE_ANGLE", ("CulmBlade", "tip_height"): "BLADE_TIP_HEIGHT",
    ("CulmBlade", "twist"): "BLADE_TWIST",
}


@dataclass(frozen=True)
class ModelCulm:
    """One genotype's culm below its ear (a main stem's; tillers scale it): what a culm shape is built from.

    Attributes
    ----------
    dimensions : CulmDimensions
        Internode and sheath lengths per rank and their diameters (the peduncle fields stay the
        default's: the peduncle is the ear's, ``PEDUNCLE_LENGTH``).
    blades : tuple of BladeShape
        The canopy blades below the ear's flag leaf, by rank (F-1, F-2, F-3 by default).
    source : {"model", "default"}
        Read from the model's culm modules, or the default culm of a model without them. Not part of
        equality: two culms of the same dimensions are the same shape whatever their source.
    """

    dimensions: CulmDimensions = DEFAULT_CULM
    blades: tuple[BladeShape, ...] = DEFAULT_BLADES[1:]
    source: str = field(default="default", compare=False)

    def as_dict(self) -> dict:
        """The JSON-able summary written to ``plot.json``: lengths and diameters in mm, blades by name."""
        d = self.dimensions
        return {"source": self.source, "internode_lengths": list(d.internode_lengths),
                "internode_diameter": d.internode_diameter, "sheath_lengths": list(d.sheath_lengths),
                "sheath_diameter": d.sheath_diameter,
                "blades": {b.name: {"length": b.length, "max_width": b.max_width, "base_angle": b.base_angle,
                                    "tip_height": b.tip_height, "twist": b.twist} for b in self.blades}}


#: the culm of a model without culm modules: the default model's, value for value (tests/test_plot_culm_model.py)
DEFAULT_MODEL_CULM = ModelCulm()


def _module_parameter(module: str, rank: int, name: str, value: float | None, parameters: Mapping[str, float]) -> str:
    """How an error names a culm module's parameter: the model's extern it comes from, when the model has the
    default model's extern of that name (and ``value``), ``lsystem.parameters.SHEATH_DIAMETER``; else the
    module itself, ``CulmSheath(2).diameter``."""
    pattern = _EXTERNS.get((module, name))
    if pattern is not None:
        extern = pattern.format(f="F" if rank == 0 else f"F{rank}")
        if extern in parameters and (value is None or float(parameters[extern]) == value):
            return f"lsystem.parameters.{extern}"
    return f"{module}({rank:g}).{name}"


def read_culm(modules: Sequence, parameters: Mapping[str, float] | None = None) -> ModelCulm:
    """The culm the culm modules of an interpreted string describe (see the module notes).

    Parameters
    ----------
    modules : sequence of Module
        The interpreted string (:meth:`spica.lsystem.LSystem.interpret` of a derived one); modules of
        other names are skipped.
    parameters : mapping of str to float, optional
        The model's extern parameters with their values, to name the extern behind a bad value.

    Returns
    -------
    ModelCulm
        ``source = "model"``; :data:`DEFAULT_MODEL_CULM` (``source = "default"``) when the string holds no
        culm module.

    Raises
    ------
    InputError
        A bad value (a negative length, a sheath not wider than its internode, a blade wider than it is
        long, ...), a rank missing, given twice or without its node, naming the parameter.
    """
    parameters = parameters or {}
    found: dict[str, dict[int, dict[str, float]]] = {name: {} for name in CULM_MODULES}
    for module in modules:
        names = CULM_MODULES.get(module.name)
        if names is None:
            continue
        if len(module.params) != len(names):
            raise InputError(f"expected {len(names)} parameters ({', '.join(names)}), got {len(module.params)}",
                             parameter=module.name)
        rank = module.params[0]
        if not (math.isfinite(rank) and rank >= 0 and float(rank).is_integer()):
            raise InputError(f"expected a whole rank >= 0 (0 for the flag leaf), got {rank:g}",
                             parameter=f"{module.name}.rank")
        rank = int(rank)
        if rank in found[module.name]:
            raise InputError(f"rank {rank} given twice", parameter=f"{module.name}({rank})")
        values = dict(zip(names[1:], (float(v) for v in module.params[1:])))
        for name, value in values.items():
            if not math.isfinite(value):
                raise InputError(f"expected a number, got {value:g}",
                                 parameter=_module_parameter(module.name, rank, name, None, parameters))
        found[module.name][rank] = values
    if not any(found.values()):
        return DEFAULT_MODEL_CULM

    def fail(module: str, rank: int, name: str, message: str):
        value = found[module][rank][name]
        raise InputError(f"{message}, got {value:g}", parameter=_module_parameter(module, rank, name, value, parameters))

    internodes, sheaths, blades = found["CulmInternode"], found["CulmSheath"], found["CulmBlade"]
    n = len(internodes)
    if n == 0 or sorted(internodes) != list(range(n)):
        raise InputError(f"expected one CulmInternode per rank from 0 (below the flag node) down, got ranks "
                         f"{sorted(internodes) or 'none'}", parameter="CulmInternode")
    if sorted(sheaths) != list(range(n)):
        raise InputError(f"expected one CulmSheath per node, ranks 0 to {n - 1} as the internodes, got ranks "
                         f"{sorted(sheaths) or 'none'}", parameter="CulmSheath")
    for module, organs in (("CulmInternode", internodes), ("CulmSheath", sheaths)):
        for rank, values in organs.items():
            if values["length"] < 0:
                fail(module, rank, "length", "expected a length >= 0 mm")
            if not values["diameter"] > 0:
                fail(module, rank, "diameter", "expected a positive diameter in mm")
            if values["diameter"] != organs[0]["diameter"]:
                fail(module, rank, "diameter", f"expected the diameter of rank 0 ({organs[0]['diameter']:g} mm): "
                                               "spica's culm has one diameter for every rank")
    if not sheaths[0]["diameter"] > internodes[0]["diameter"]:
        fail("CulmSheath", 0, "diameter", f"expected a sheath wider than its internode "
                                          f"({internodes[0]['diameter']:g} mm)")
    shapes = []
    for rank, values in sorted(blades.items()):
        if rank == 0:
            raise InputError("expected ranks from 1 (F-1): the flag leaf is the ear's own ~leaf (FLAG_LEAF_LENGTH)",
                             parameter="CulmBlade(0)")
        if rank >= n:
            raise InputError(f"expected a rank with a node (0 to {n - 1}: one CulmInternode per node), got {rank}",
                             parameter=f"CulmBlade({rank})")
        for name in ("length", "max_width"):
            if not values[name] > 0:
                fail("CulmBlade", rank, name, "expected a positive length in mm")
        if not values["max_width"] < values["length"]:
            fail("CulmBlade", rank, "max_width", f"expected a blade narrower than it is long ({values['length']:g} mm)")
        try:
            shapes.append(BladeShape(rank, values["length"], values["max_width"], base_angle=values["base_angle"],
                                     tip_height=values["tip_height"], twist=values["twist"]))
        except InputError as error:  # the shape's own checks (base angle, tip height, twist), named as the model's
            name = error.parameter.removeprefix("blade.")
            raise InputError(error.message, parameter=_module_parameter("CulmBlade", rank, name, values.get(name),
                                                                        parameters)) from None
    dimensions = CulmDimensions(tuple(internodes[k]["length"] for k in range(n)), internodes[0]["diameter"],
                                DEFAULT_CULM.peduncle_length, DEFAULT_CULM.peduncle_diameter,
                                tuple(sheaths[k]["length"] for k in range(n)), sheaths[0]["diameter"])
    return ModelCulm(dimensions, tuple(shapes), "model")
