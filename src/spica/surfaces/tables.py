"""The control points of the paper's Table 1 (grain hull) and Table 2 (leaf), as printed."""

from __future__ import annotations

from importlib import resources

import numpy as np

__all__ = ["table1_grain_hull", "table2_leaf"]


def _read_table(name: str, n_patches: int) -> np.ndarray:
    text = resources.files("spica.data.tables").joinpath(name).read_text()
    rows = [line for line in text.splitlines() if line.strip()]
    points = np.array([[float(x) for x in cell.split()] for row in rows for cell in row.split("\t")])
    return points.reshape(n_patches, 4, 4, 3)


def table1_grain_hull() -> np.ndarray:
    """Table 1: the grain hull (lemma and palea as one), paper units.

    Returns
    -------
    (4, 4, 4, 3) float64
        4 bicubic patches; ``[patch, i, j]`` is line i, column j of the table, i.e. row i
        (parameter u) and column j (parameter v) of the patch.
    """
    return _read_table("table1_grain_control_points.txt", 4)


def table2_leaf() -> np.ndarray:
    """Table 2: the wheat leaf, paper units.

    Returns
    -------
    (1, 4, 4, 3) float64
        One bicubic patch, laid out as in :func:`table1_grain_hull`.
    """
    return _read_table("table2_leaf_control_points.txt", 1)
