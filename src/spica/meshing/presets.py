"""Quality presets for re-polygonization: lambda/eta for Bezier templates, rings/sides for cylinders.

The presets live in package data (``spica/data/meshing/presets.toml`` and one ``.fset`` per
template with its LAMBDA and ETA graph functions), so a modeller can read and copy them.
"""

from __future__ import annotations

import tomllib
from dataclasses import dataclass
from importlib import resources
from typing import Callable

import numpy as np
from numpy.typing import NDArray

from spica.errors import InputError
from spica.meshing.repolygonization import ParameterMesh, _chart_rows, _developed_layout, detect_charts, repolygonize
from spica.surfaces.functions import GraphFunction, read_functions

__all__ = ["QUALITIES", "SurfaceDensity", "surface_density", "cylinder_resolution", "mesh_surface_template"]

QUALITIES = ("draft", "normal", "fine")


def _presets() -> dict:
    return tomllib.loads(resources.files("spica.data.meshing").joinpath("presets.toml").read_text())


def _check_quality(quality: str) -> None:
    if quality not in QUALITIES:
        raise InputError(f"expected one of {', '.join(QUALITIES)}, got '{quality}'", parameter="quality")


@dataclass(frozen=True)
class SurfaceDensity:
    """Row spacing ``lambda(s)`` and vertices per row ``eta(s)``, vectorised callables on s in [0, 1]."""

    spacing: Callable[[NDArray[np.float64]], NDArray[np.float64]]
    count: Callable[[NDArray[np.float64]], NDArray[np.float64]]


def _scaled(function: GraphFunction, scale: float, offset: float = 0.0):
    return lambda s: offset + scale * np.asarray(function(np.asarray(s, dtype=np.float64)), dtype=np.float64)


def _measured_widths(local_patches: NDArray[np.float64]) -> tuple[NDArray[np.float64], float, float]:
    """Row-length profile (11,) normalized to 1, widest row length, and base-to-tip 3D height."""
    charts = detect_charts(local_patches)
    grid = np.linspace(0.0, 1.0, 11)
    widths = np.zeros_like(grid)
    height = 0.0
    for net, (kind, corner) in zip(local_patches, charts):
        rows = _chart_rows(net, kind, corner, grid, np.full(len(grid), 5))
        widths = np.maximum(widths, [length for _, length in rows])
        height = max(height, float(_developed_layout(net, rows)[:, 1].max()))
    widest = float(widths.max())
    if not widest > 0 or not height > 0:
        raise InputError("surface has no extent along its rows or its heading", parameter="patches")
    return widths / widest, widest, height


def surface_density(template: str | None, quality: str = "normal", *,
                    local_patches: NDArray[np.float64] | None = None) -> SurfaceDensity:
    """The preset lambda and eta of a built-in template, or measured ones for any surface.

    Parameters
    ----------
    template : str or None
        ``floret``, ``leaf``, ``glume``; None for a user's surface (then ``local_patches`` is
        required and ETA follows that surface's own row lengths).
    quality : {"draft", "normal", "fine"}
    local_patches : (P, 4, 4, 3) float64, optional
        The surface in its template frame.
    """
    _check_quality(quality)
    presets = _presets()
    if template in presets and "functions" in presets[template]:
        entry = presets[template]
        functions = read_functions(resources.files("spica.data.meshing").joinpath(entry["functions"]))
        numbers = entry[quality]
        return SurfaceDensity(_scaled(functions["LAMBDA"], numbers["lambda_scale"]),
                              _scaled(functions["ETA"], numbers["eta_scale"], 1.0))
    if local_patches is None:
        raise InputError(f"no meshing preset for '{template}'", parameter="template")
    lambda_scale = presets["surface"][quality]["lambda_scale"]
    profile, widest, height = _measured_widths(np.asarray(local_patches, dtype=np.float64))
    grid = np.linspace(0.0, 1.0, len(profile))
    eta_scale = widest / (lambda_scale * height)
    return SurfaceDensity(lambda s: np.full_like(np.asarray(s, dtype=np.float64), lambda_scale),
                          lambda s: 1.0 + eta_scale * np.interp(s, grid, profile))


def cylinder_resolution(template: str, quality: str = "normal") -> tuple[int, int]:
    """(rings, sides) of a generalized-cylinder template at a quality."""
    _check_quality(quality)
    presets = _presets()
    if template not in presets or "rings" not in presets[template].get(quality, {}):
        raise InputError(f"no cylinder preset for '{template}'", parameter="template")
    entry = presets[template][quality]
    return int(entry["rings"]), int(entry["sides"])


def mesh_surface_template(local_patches: NDArray[np.float64], template: str | None, quality: str = "normal", *,
                          spacing=None, count=None) -> ParameterMesh:
    """Re-polygonize a surface with a preset (or explicit lambda/eta callables)."""
    density = surface_density(template, quality, local_patches=local_patches)
    return repolygonize(local_patches, spacing or density.spacing, count or density.count)
