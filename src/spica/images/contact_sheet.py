"""A contact sheet: the first images of a dataset side by side, their heads' masks and boxes drawn over them.

Each image is scaled to fit a square tile, its aspect ratio kept and centred (the rest of the tile
black), by Pillow's box filter: a tile pixel is the mean of the image pixels whose centres it covers
when the image is shrunk, and the image pixel under it when a small image is enlarged (so a tiny
dataset's pixels show as crisp blocks). The masks are scaled the same way, each head's mask tinted in
a colour of its own (a fixed sequence of well-separated hues, so the same dataset gives the same
sheet) and its box outlined in that colour round the tile pixels that the box covers.
"""

from __future__ import annotations

import math
from fractions import Fraction
from os import PathLike
from typing import Sequence

import numpy as np

__all__ = ["contact_sheet", "TILE", "COLUMNS", "TINT"]

#: side of a tile (pixels)
TILE = 256
#: tiles per row
COLUMNS = 4
#: opacity of a mask's tint
TINT = 0.45


def _colour(i: int) -> np.ndarray:
    """(3,) float in [0, 1]: the i-th of a sequence of hues spaced by the golden angle, saturated."""
    hue = (i * 0.618033988749895) % 1.0
    k = (np.array([5.0, 3.0, 1.0]) + hue * 6.0) % 6.0
    return 1.0 - np.clip(np.minimum(k, 4.0 - k), 0.0, 1.0) * 0.85


def _fitted_size(height: int, width: int, tile: int) -> tuple[int, int]:
    """(rows, columns) of an image of ``height`` × ``width`` pixels scaled to fit a ``tile`` square, aspect kept."""
    scale = tile / max(height, width)
    return max(1, min(tile, round(height * scale))), max(1, min(tile, round(width * scale)))


def _resample(array: np.ndarray, size: tuple[int, int]) -> np.ndarray:
    """(rows, columns[, c]) float64: ``array`` (H, W[, c]) resampled to ``size`` by Pillow's box filter.

    Each channel goes through Pillow as a 32-bit float image, so masks keep their fractional coverage
    and colours are rounded once, on the finished sheet.
    """
    from PIL import Image

    rows, columns = size
    planes = array.reshape(array.shape[0], array.shape[1], -1)
    out = np.stack([np.asarray(Image.fromarray(np.ascontiguousarray(planes[..., k], dtype=np.float32))
                               .resize((columns, rows), Image.Resampling.BOX), dtype=np.float64)
                    for k in range(planes.shape[2])], axis=-1)
    return out if array.ndim == 3 else out[..., 0]


def _box_span(start: float, length: float, pixels: int, scaled: int) -> tuple[int, int]:
    """First and last (inclusive) of ``scaled`` pixels covered by ``[start, start + length]`` of ``pixels``.

    Exact rational arithmetic: a box edge that falls on a pixel edge after scaling stays on it.
    """
    first = min(math.floor(Fraction(start) * scaled / pixels), scaled - 1)
    last = min(math.ceil(Fraction(start + length) * scaled / pixels) - 1, scaled - 1)
    return max(first, 0), max(last, first, 0)


def contact_sheet(images: Sequence[tuple[str | PathLike, Sequence[dict]]], *, tile: int = TILE,
                  columns: int = COLUMNS) -> np.ndarray:
    """The sheet of ``images``: each an ``rgb.png`` path and its COCO annotations (heads, category 1, drawn).

    Returns
    -------
    (rows * tile, columns * tile, 3) uint8
        sRGB; tiles left to right, top to bottom, each image centred in its tile (scaled to fit,
        aspect kept), the rest black.
    """
    from PIL import Image

    from spica.images.annotations import rle_decode

    n_rows = max(1, -(-len(images) // columns))
    sheet = np.zeros((n_rows * tile, columns * tile, 3), dtype=np.uint8)
    for number, (path, annotations) in enumerate(images):
        with Image.open(path) as picture:
            rgb = np.asarray(picture.convert("RGB"), dtype=np.float64) / 255.0
        height, width = rgb.shape[:2]
        size = fit_rows, fit_columns = _fitted_size(height, width, tile)
        small = _resample(rgb, size)
        heads = [a for a in annotations if a["category_id"] == 1]
        for i, annotation in enumerate(heads):
            colour = _colour(i)
            mask = _resample(rle_decode(annotation["segmentation"]).astype(np.float64), size)
            small = small * (1.0 - TINT * mask[..., None]) + TINT * mask[..., None] * colour
            x, y, w, h = annotation["bbox"]
            left, right = _box_span(x, w, width, fit_columns)
            top, bottom = _box_span(y, h, height, fit_rows)
            small[top, left:right + 1] = small[bottom, left:right + 1] = colour
            small[top:bottom + 1, left] = small[top:bottom + 1, right] = colour
        row, column = divmod(number, columns)
        top_edge = row * tile + (tile - fit_rows) // 2
        left_edge = column * tile + (tile - fit_columns) // 2
        sheet[top_edge:top_edge + fit_rows, left_edge:left_edge + fit_columns] = np.round(255.0 * np.clip(small, 0, 1))
    return sheet
