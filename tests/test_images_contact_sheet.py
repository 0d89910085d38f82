"""The contact sheet of spica synth (spica.images.contact_sheet): an image of any size, smaller or larger
than the tile, square or not, fills its tile with its aspect kept; the tile matches the image resampled
by an independent exact area average; a head's box is drawn where its coordinates scaled to the tile say
and its mask is tinted inside it."""

import numpy as np
import pytest

from spica.images.annotations import rle_encode
from spica.images.contact_sheet import TILE, TINT, _colour, contact_sheet
from spica.images.files import write_png

#: (height, width) of the images: smaller than the tile, larger, square and not, wide and tall
SIZES = [(64, 64), (128, 128), (300, 300), (100, 200), (300, 90)]


def _area_weights(source: int, target: int) -> np.ndarray:
    """(target, source): the share of each target pixel's span that each source pixel covers.

    Target pixel ``o`` spans ``[o, o + 1] * source / target`` in source pixels; its weights are the
    lengths of its overlap with each source pixel ``[i, i + 1]``, divided by its span (rows sum to 1).
    """
    span = source / target
    starts = np.arange(target)[:, None] * span
    edges = np.arange(source)[None, :]
    overlap = np.clip(np.minimum(starts + span, edges + 1) - np.maximum(starts, edges), 0.0, None)
    return overlap / span


def _area_mean(image: np.ndarray, rows: int, columns: int) -> np.ndarray:
    """(rows, columns, 3) exact area average of the piecewise-constant ``image`` (H, W, 3)."""
    height, width = image.shape[:2]
    return np.einsum("ri,ijc,sj->rsc", _area_weights(height, rows), image, _area_weights(width, columns), optimize=True)


def _painted(tile: np.ndarray) -> tuple[slice, slice]:
    """Rows and columns of the smallest rectangle holding every non-black pixel of ``tile``."""
    rows, columns = np.nonzero(tile.any(axis=2))
    return slice(rows.min(), rows.max() + 1), slice(columns.min(), columns.max() + 1)


def _expected_area(height: int, width: int) -> tuple[float, float]:
    """(rows, columns) of the image scaled to fit the tile, its aspect kept (not rounded)."""
    scale = TILE / max(height, width)
    return height * scale, width * scale


def _gradient(height: int, width: int) -> np.ndarray:
    """(H, W, 3) uint8: red grows to the right, green downwards, blue along the diagonal; never black."""
    y, x = np.mgrid[0:height, 0:width]
    u, v = (x + 0.5) / width, (y + 0.5) / height
    rgb = np.stack([0.15 + 0.8 * u, 0.2 + 0.7 * v, 0.1 + 0.4 * (u + v)], axis=-1)
    return np.round(255.0 * rgb).astype(np.uint8)


def _sheet_of(tmp_path, image: np.ndarray, annotations=()) -> np.ndarray:
    path = write_png(image, tmp_path / "rgb.png")
    return contact_sheet([(path, list(annotations))])


@pytest.mark.parametrize("height, width", SIZES)
def test_the_image_fills_its_tile_centred_with_its_aspect_and_nothing_else_is_painted(tmp_path, height, width):
    sheet = _sheet_of(tmp_path, _gradient(height, width))
    assert sheet.shape == (TILE, 4 * TILE, 3)
    assert not sheet[:, TILE:].any()  # the empty tiles stay black
    tile = sheet[:, :TILE]
    rows, columns = _painted(tile)
    expected_rows, expected_columns = _expected_area(height, width)
    assert abs((rows.stop - rows.start) - expected_rows) <= 1.0
    assert abs((columns.stop - columns.start) - expected_columns) <= 1.0
    # centred: the margins either side differ by a pixel at most
    assert abs(rows.start - (TILE - rows.stop)) <= 1 and abs(columns.start - (TILE - columns.stop)) <= 1
    # the gradient is never black: no pixel of the image's area is left at the background colour
    assert tile[rows, columns].any(axis=2).all()


@pytest.mark.parametrize("height, width", SIZES)
def test_the_tile_matches_an_exact_area_average_of_the_image(tmp_path, height, width):
    image = _gradient(height, width)
    tile = _sheet_of(tmp_path, image)[:, :TILE]
    rows, columns = _painted(tile)
    shown = tile[rows, columns].astype(np.float64) / 255.0
    oracle = _area_mean(image.astype(np.float64) / 255.0, *shown.shape[:2])
    # the box filter takes whole source pixels where the exact average takes fractions of them: they
    # differ by at most the gradient's step over one source pixel (plus rounding to 8 bits)
    values = image.astype(np.float64) / 255.0
    step = max(np.abs(np.diff(values, axis=0)).max(), np.abs(np.diff(values, axis=1)).max())
    assert np.abs(shown - oracle).max() <= step + 1.5 / 255.0
    # and on the whole they agree much closer than that
    assert np.abs(shown - oracle).mean() <= step / 2 + 1.0 / 255.0


@pytest.mark.parametrize("height, width", SIZES)
def test_a_checkerboard_keeps_its_squares_exactly_where_a_tile_pixel_lies_inside_one(tmp_path, height, width):
    """Squares of 8 × 8 image pixels in four known colours: a tile pixel whose span lies wholly inside one
    square is that square's colour, whatever the resampling; one on a seam is between its neighbours."""
    palette = np.array([[200, 40, 30], [30, 180, 60], [40, 60, 210], [230, 220, 40]], dtype=np.uint8)
    y, x = np.mgrid[0:height, 0:width]
    index = (y // 8 % 2) * 2 + (x // 8 % 2)
    image = palette[index]
    tile = _sheet_of(tmp_path, image)[:, :TILE]
    rows, columns = _painted(tile)
    shown = tile[rows, columns].astype(np.int64)
    n_rows, n_columns = shown.shape[:2]
    # each tile pixel's span in image pixels, and the square(s) that span touches
    top, bottom = np.arange(n_rows) * height / n_rows, (np.arange(n_rows) + 1) * height / n_rows
    left, right = np.arange(n_columns) * width / n_columns, (np.arange(n_columns) + 1) * width / n_columns
    inside_row = np.floor(top / 8) == np.floor(np.nextafter(bottom, 0) / 8)
    inside_column = np.floor(left / 8) == np.floor(np.nextafter(right, 0) / 8)
    inside = inside_row[:, None] & inside_column[None, :]
    assert inside.mean() > 0.5
    square = ((np.floor(top / 8) % 2)[:, None] * 2 + (np.floor(left / 8) % 2)[None, :]).astype(int)
    np.testing.assert_array_equal(shown[inside], palette[square[inside]].astype(np.int64))
    # every pixel lies within the range of the palette's colours: nothing black, nothing made up
    assert (shown >= palette.min(axis=0)).all() and (shown <= palette.max(axis=0)).all()


@pytest.mark.parametrize("height, width", SIZES)
def test_a_head_box_is_outlined_where_its_scaled_coordinates_say_and_its_mask_is_tinted(tmp_path, height, width):
    grey = np.full((height, width, 3), 128, dtype=np.uint8)
    x, y = int(0.2 * width), int(0.3 * height)
    w, h = max(4, int(0.45 * width)), max(4, int(0.5 * height))
    mask = np.zeros((height, width), dtype=bool)
    mask[y:y + h, x:x + w] = True
    head = {"category_id": 1, "bbox": [x, y, w, h], "segmentation": rle_encode(mask)}
    spikelet = {"category_id": 2, "bbox": [0, 0, width, height], "segmentation": rle_encode(~mask)}
    tile = _sheet_of(tmp_path, grey, [head, spikelet])[:, :TILE]
    rows, columns = _painted(tile)
    scale_y = (rows.stop - rows.start) / height
    scale_x = (columns.stop - columns.start) / width
    colour = np.round(255.0 * _colour(0)).astype(np.int64)
    outline = (tile.astype(np.int64) == colour).all(axis=2)
    found_rows, found_columns = np.nonzero(outline)
    # the outline's edges lie where the box's edges scaled to the tile say, within a pixel
    assert abs(found_columns.min() - (columns.start + x * scale_x)) <= 1.0
    assert abs(found_columns.max() + 1 - (columns.start + (x + w) * scale_x)) <= 1.0
    assert abs(found_rows.min() - (rows.start + y * scale_y)) <= 1.0
    assert abs(found_rows.max() + 1 - (rows.start + (y + h) * scale_y)) <= 1.0
    # it is a closed rectangle one pixel wide: all four sides drawn, nothing inside it
    r0, r1, c0, c1 = found_rows.min(), found_rows.max(), found_columns.min(), found_columns.max()
    assert outline[r0, c0:c1 + 1].all() and outline[r1, c0:c1 + 1].all()
    assert outline[r0:r1 + 1, c0].all() and outline[r0:r1 + 1, c1].all()
    assert not outline[r0 + 1:r1, c0 + 1:c1].any()
    # inside the outline the mask tints the grey; outside it the grey is untouched (the spikelet,
    # category 2, is not drawn)
    tinted = np.round(255.0 * ((1 - TINT) * 128 / 255.0 + TINT * _colour(0))).astype(np.int64)
    assert (np.abs(tile[r0 + 1:r1, c0 + 1:c1].astype(np.int64) - tinted) <= 1).all()
    away = np.ones(tile.shape[:2], dtype=bool)
    away[r0:r1 + 1, c0:c1 + 1] = False
    painted = np.zeros_like(away)
    painted[rows, columns] = True
    assert (tile[away & painted] == 128).all()


def test_tiles_go_left_to_right_then_down_and_the_same_images_give_the_same_sheet(tmp_path):
    images = []
    for number, (height, width) in enumerate(SIZES):
        image = np.full((height, width, 3), 40 + 40 * number, dtype=np.uint8)
        images.append((write_png(image, tmp_path / f"{number}.png"), []))
    sheet = contact_sheet(images)
    assert sheet.shape == (2 * TILE, 4 * TILE, 3)
    for number in range(len(SIZES)):
        row, column = divmod(number, 4)
        tile = sheet[row * TILE:(row + 1) * TILE, column * TILE:(column + 1) * TILE]
        rows, columns = _painted(tile)
        assert (tile[rows, columns] == 40 + 40 * number).all()
        assert tile.astype(bool).any(axis=2).sum() == (rows.stop - rows.start) * (columns.stop - columns.start)
    assert not sheet[TILE:, TILE:].any()
    np.testing.assert_array_equal(contact_sheet(images), sheet)
