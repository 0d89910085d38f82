"""A contact sheet: the first images of a dataset side by side, their heads' masks and boxes drawn over them.

Each image is shrunk to a tile (every pixel of the tile the mean of the pixels it covers: the masks
are shrunk the same way), each head's mask tinted in a colour of its own (a fixed sequence of
well-separated hues, so the same dataset gives the same sheet) and its box outlined in that colour.
"""

from __future__ import annotations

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


def _shrink(array: np.ndarray, tile: int) -> np.ndarray:
    """(tile, tile[, c]) mean of ``array`` (H, W[, c]) over the block each tile pixel covers."""
    height, width = array.shape[:2]
    rows = np.minimum((np.arange(height) * tile) // height, tile - 1)
    columns = np.minimum((np.arange(width) * tile) // width, tile - 1)
    flat = array.reshape(height, width, -1).astype(np.float64)
    sums = np.zeros((tile, tile, flat.shape[2]))
    np.add.at(sums, (rows[:, None], columns[None, :]), flat)
    counts = np.zeros((tile, tile))
    np.add.at(counts, (rows[:, None], columns[None, :]), 1.0)
    out = sums / np.maximum(counts, 1.0)[..., None]
    return out if array.ndim == 3 else out[..., 0]


def contact_sheet(images: Sequence[tuple[str | PathLike, Sequence[dict]]], *, tile: int = TILE,
                  columns: int = COLUMNS) -> np.ndarray:
    """The sheet of ``images``: each an ``rgb.png`` path and its COCO annotations (heads, category 1, drawn).

    Returns
    -------
    (rows * tile, columns * tile, 3) uint8
        sRGB; tiles left to right, top to bottom, the rest black.
    """
    from PIL import Image

    from spica.images.annotations import rle_decode

    n_rows = max(1, -(-len(images) // columns))
    sheet = np.zeros((n_rows * tile, columns * tile, 3), dtype=np.uint8)
    for number, (path, annotations) in enumerate(images):
        with Image.open(path) as picture:
            rgb = np.asarray(picture.convert("RGB"), dtype=np.float64) / 255.0
        height, width = rgb.shape[:2]
        small = _shrink(rgb, tile)
        heads = [a for a in annotations if a["category_id"] == 1]
        for i, annotation in enumerate(heads):
            colour = _colour(i)
            mask = _shrink(rle_decode(annotation["segmentation"]).astype(np.float64), tile)
            small = small * (1.0 - TINT * mask[..., None]) + TINT * mask[..., None] * colour
            x, y, w, h = annotation["bbox"]
            left, right = int(x * tile / width), min(int((x + w) * tile / width), tile - 1)
            top, bottom = int(y * tile / height), min(int((y + h) * tile / height), tile - 1)
            small[top, left:right + 1] = small[bottom, left:right + 1] = colour
            small[top:bottom + 1, left] = small[top:bottom + 1, right] = colour
        row, column = divmod(number, columns)
        sheet[row * tile:(row + 1) * tile, column * tile:(column + 1) * tile] = np.round(255.0 * np.clip(small, 0, 1))
    return sheet
