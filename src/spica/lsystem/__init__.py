"""Stochastic parametric L-systems, their 3D turtle, and the default ear model.

- :class:`LSystem` parses a model (:meth:`LSystem.from_string`, :meth:`LSystem.from_file`),
  derives strings (:meth:`LSystem.derive`), applies interpretation rules
  (:meth:`LSystem.interpret`) and builds organs (:meth:`LSystem.architecture`).
- :func:`interpret` (in :mod:`spica.lsystem.turtle`) turns a string into an
  :class:`Architecture` of :class:`OrganInstance`.
- :func:`default_ear_model` / :func:`default_ear_path` give the built-in wheat ear.

The model language is described in :mod:`spica.lsystem.parser` and
the comments of ``spica/data/models/default_ear.lsys``; turtle conventions in :mod:`spica.lsystem.turtle`.
"""

from spica.lsystem.engine import LSystem
from spica.lsystem.modules import Module, ModuleString
from spica.lsystem.source import LSystemError
from spica.lsystem.turtle import Architecture, OrganInstance, interpret
from spica.lsystem.ear import AWNLESS_PRESET, default_ear_model, default_ear_path

__all__ = ["LSystem", "LSystemError", "Module", "ModuleString", "Architecture", "OrganInstance",
           "interpret", "default_ear_model", "default_ear_path", "AWNLESS_PRESET"]
