"""``traits.csv``: one row per frame, the columns of :data:`spica.run.TRAIT_COLUMNS`.

Numbers are written with a fixed number of decimals per column (no exponent notation), so
the same traits give the same bytes; a missing value (NaN, e.g. the grain size before any
grain is set) is an empty field.
"""

from __future__ import annotations

import io
import math
from os import PathLike
from pathlib import Path
from typing import Mapping

import numpy as np

from spica.run import TRAIT_COLUMNS

__all__ = ["write_traits", "format_traits", "COLUMN_FORMATS"]

#: how each column is written: "int", "str" or the number of decimals
COLUMN_FORMATS = {
    "frame": "int", "thermal_time": 3, "zadoks": 3, "stage": "str", "spike_length_mm": 4,
    "n_spikelets": "int", "n_florets": "int", "n_grains": "int", "grain_length_mm": 4,
    "grain_width_mm": 4, "grain_volume_mm3": 4, "collisions_resolved": "int",
    "spike_width_mm": 4, "spike_thickness_mm": 4, "max_section_mm2": 4, "spike_volume_mm3": 3,
}


def format_traits(traits: Mapping[str, np.ndarray]) -> str:
    """The text of ``traits.csv``.

    Parameters
    ----------
    traits : mapping of str -> (T,) array
        Every column of :data:`~spica.run.TRAIT_COLUMNS` (extra keys are ignored).

    Returns
    -------
    str
        A header line and T rows, ``\\n`` line ends.

    Raises
    ------
    ValueError
        A column is missing, has another length, or holds a non-integer in an integer column.
    """
    missing = [name for name in TRAIT_COLUMNS if name not in traits]
    if missing:
        raise ValueError(f"traits lack the columns {', '.join(missing)}")
    columns = {name: np.asarray(traits[name]) for name in TRAIT_COLUMNS}
    lengths = {name: column.shape for name, column in columns.items()}
    if len(set(lengths.values())) != 1 or columns["frame"].ndim != 1:
        raise ValueError(f"trait columns must be 1-d of one length, got {lengths}")
    cells = []
    for name in TRAIT_COLUMNS:
        style, column = COLUMN_FORMATS[name], columns[name]
        if style == "str":
            text = [str(value) for value in column.tolist()]
            if any(("," in value or '"' in value or "\n" in value) for value in text):
                raise ValueError(f"trait column {name} holds a comma, quote or line break")
        elif style == "int":
            values = column.astype(np.float64)
            if not np.array_equal(values, np.round(values)):
                raise ValueError(f"trait column {name} must hold integers")
            text = [str(int(value)) for value in values.tolist()]
        else:
            text = ["" if math.isnan(value) else f"{value:.{style}f}"
                    for value in column.astype(np.float64).tolist()]
            # "-0.0000" and "0.0000" are the same number; write one spelling
            text = [value[1:] if value.startswith("-") and float(value) == 0.0 else value
                    for value in text]
        cells.append(text)
    buffer = io.StringIO()
    buffer.write(",".join(TRAIT_COLUMNS) + "\n")
    for row in zip(*cells):
        buffer.write(",".join(row) + "\n")
    return buffer.getvalue()


def write_traits(traits: Mapping[str, np.ndarray], path: str | PathLike) -> Path:
    """Write ``traits.csv`` (see :func:`format_traits`); returns ``path``."""
    path = Path(path)
    path.write_bytes(format_traits(traits).encode("utf-8"))
    return path
