"""The built-in wheat ear model (``spica/data/models/default_ear.lsys``).

The model file documents its geometry and every parameter; all of them can be overridden.
This module gives the pipeline a clean hook::

    lsystem = default_ear_model(parameters={"SPIKELETS": 22})
    architecture = lsystem.architecture(seed=seed)      # organs: florets, glumes, awns, ...
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path
from typing import Callable, Mapping

from spica.lsystem.engine import LSystem

__all__ = ["default_ear_path", "default_ear_model", "AWNLESS_PRESET"]

#: parameters of the awnless preset: awnlets on the top spikelets only
AWNLESS_PRESET: Mapping[str, float] = {"AWNED": 0}


def default_ear_path() -> Path:
    """Path of the default ear model file shipped with the package."""
    return Path(str(resources.files("spica.data.models").joinpath("default_ear.lsys")))


def default_ear_model(parameters: Mapping[str, float] | None = None, *, awnless: bool = False,
                      functions: Mapping[str, Callable[[float], float]] | None = None) -> LSystem:
    """Load the default ear model.

    Parameters
    ----------
    parameters : Mapping[str, float], optional
        Overrides of the model's ``extern`` parameters (names as in the file, e.g.
        ``SPIKELETS``, ``AWNED``, ``PEDUNCLE``, ``FLAG_LEAF``); unknown names are refused.
    awnless : bool
        Apply :data:`AWNLESS_PRESET` first (explicit ``parameters`` still win).
    functions : Mapping[str, callable], optional
        Graphically defined functions for ``func(NAME, x)``.

    Returns
    -------
    LSystem
    """
    merged = dict(AWNLESS_PRESET) if awnless else {}
    merged.update(parameters or {})
    return LSystem.from_file(default_ear_path(), parameters=merged, functions=functions)
