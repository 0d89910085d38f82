"""The stand: where every plant of a plot stands and what culms it carries.

:func:`build_stand` turns a :class:`~spica.canopy.config.PlotConfig` and a seed into arrays, every
random draw through one ``numpy.random.Generator`` in a fixed order, so the same config and seed
give the same stand (and the same bytes of ``plot.json``, :func:`stand_json`).

Frame: ground coordinates (x, y) in metres, origin at the plot's centre; the rows run along the
direction ``plot.sowing_direction`` (counter-clockwise from +x), the plot's length along them and
its width across. ``R`` rows are centred across the width at ``plot.row_spacing``.

Plants: ``grid`` sows ``round(density * area)`` plants, spread over the rows as evenly as whole
numbers allow and evenly along each row (half a spacing from each end); ``random`` sows a
Poisson(density * area) number, each on a row drawn uniformly and at a uniform place along it.
Each plant is then moved by a point uniform in the ellipse of semi-axes ``noise_along`` and
``noise_across`` (ADEL-Wheat's disc when the two are equal), so a plant is never further than
``noise_across`` from its row's line.

Least distance (``plants.least_distance``): two plants' bases cannot share a place, and a culm
turned about its base cannot part two bases that touch. In the stand's order, a plant closer than
the least distance to one before it is shifted again, a new draw in its noise ellipse (random
sowing: also a new place along its row), until it is clear (:func:`keep_apart`), so every shift
stays in the ellipse. The new draws come from a second generator (seeded ``(seed, 1)``), so the
first generator's draws, and a stand whose plants all stand apart already, are the same as without
a least distance; the plants are then sorted by row and place along it again.

Culms: the main stem (rank 0) and the fertile tillers T1..Tk (ranks 1..k; the earliest tillers
are the ones that survive). A tiller leans toward alternate sides of the plant (180 degrees
apart, as the leaves in whose axils the tillers grow) with a normal azimuth jitter; its heading
lags its main stem by ``lag + lag_step (k - 1)`` plus its own normal spread, on top of its
plant's heading offset.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from spica.atomic import write_atomic
from spica.canopy.config import PlotConfig
from spica.errors import InputError

__all__ = ["Stand", "build_stand", "stand_json", "write_stand", "plants_per_row", "tillers_per_plant", "keep_apart",
           "STAND_FORMAT", "MAX_DRAWS"]

#: the layout of plot.json; bump when it changes
STAND_FORMAT = "spica-plot-1"
#: new draws tried for a plant too close to the ones before it before the stand is refused
MAX_DRAWS = 1000


@dataclass(frozen=True, eq=False)
class Stand:
    """Every plant and culm of a plot (arrays are read-only).

    Attributes
    ----------
    config : PlotConfig
    seed : int
    positions : (P, 2) float64
        Plant positions on the ground, m (see the module notes for the frame).
    row : (P,) int64
        The row each plant was sown on, 0 .. R - 1.
    plant_azimuth : (P,) float64
        Azimuth of each plant (its main stem's), degrees in [0, 360).
    plant_genotype : (P,) int64
        Index into ``config.genotypes``.
    culm_counts : (P,) int64
        Culms (main stem + fertile tillers) of each plant, >= 1.
    culm_plant : (C,) int64
        Plant of each culm; culms are grouped by plant, the main stem first.
    culm_rank : (C,) int64
        0 for a main stem, k for tiller Tk.
    culm_azimuth : (C,) float64
        Direction of the culm's lean, degrees in [0, 360).
    culm_lean : (C,) float64
        Lean of the culm at its base from vertical, degrees in [0, 90].
    heading_offset : (C,) float64
        Heading of the culm after the plot's reference heading, Cd.
    ear_seed : (C,) int64
        Seed of the culm's ear (its L-system and jitter), in [0, 2**63).
    ear_parameters : tuple of str
        Names of the ear parameters that vary among culms (``[culms.ear_spread]``), sorted.
    ear_factors : (C, K) float64
        Factor on each of those parameters per culm: log-normal, mean 1, the asked relative SD.
    """

    config: PlotConfig
    seed: int
    positions: NDArray[np.float64]
    row: NDArray[np.int64]
    plant_azimuth: NDArray[np.float64]
    plant_genotype: NDArray[np.int64]
    culm_counts: NDArray[np.int64]
    culm_plant: NDArray[np.int64]
    culm_rank: NDArray[np.int64]
    culm_azimuth: NDArray[np.float64]
    culm_lean: NDArray[np.float64]
    heading_offset: NDArray[np.float64]
    ear_seed: NDArray[np.int64]
    ear_parameters: tuple[str, ...]
    ear_factors: NDArray[np.float64]

    def __post_init__(self) -> None:
        for name in ("positions", "row", "plant_azimuth", "plant_genotype", "culm_counts", "culm_plant", "culm_rank",
                     "culm_azimuth", "culm_lean", "heading_offset", "ear_seed", "ear_factors"):
            getattr(self, name).flags.writeable = False

    @property
    def n_plants(self) -> int:
        return len(self.positions)

    @property
    def n_culms(self) -> int:
        """Culms of the plot; every culm is fertile, so also its ears."""
        return len(self.culm_plant)

    @property
    def culm_genotype(self) -> NDArray[np.int64]:
        """(C,) genotype of every culm (its plant's)."""
        return self.plant_genotype[self.culm_plant]

    @property
    def culm_position(self) -> NDArray[np.float64]:
        """(C, 2) ground position of every culm's base (its plant's), m."""
        return self.positions[self.culm_plant]

    def plant_ids(self) -> list[str]:
        """``p000``, ``p001``, ... (at least three digits, as many as the plot needs)."""
        digits = max(3, len(str(max(self.n_plants - 1, 0))))
        return [f"p{i:0{digits}d}" for i in range(self.n_plants)]

    def culm_ids(self) -> list[str]:
        """``<plant>.c<rank>``: ``p012.c0`` is plant 12's main stem, ``p012.c1`` its tiller T1."""
        plants = self.plant_ids()
        return [f"{plants[p]}.c{r}" for p, r in zip(self.culm_plant.tolist(), self.culm_rank.tolist())]


def plants_per_row(n_plants: int, n_rows: int) -> NDArray[np.int64]:
    """(R,) whole plants per row summing to ``n_plants``, no two rows differing by more than one."""
    edges = (np.arange(n_rows + 1) * n_plants) // n_rows
    return np.diff(edges).astype(np.int64)


def tillers_per_plant(rng: np.random.Generator, n_plants: int, mean: float, most: int, distribution: str) -> NDArray[np.int64]:
    """(P,) fertile tillers of each plant, mean ``mean``, at most ``most``.

    ``binomial``: ``most`` trials of probability ``mean / most`` (variance ``mean (1 - mean / most)``);
    ``fixed``: ``floor(mean)`` or ``floor(mean) + 1``, the latter with probability ``mean - floor(mean)``,
    the least variance a whole-number count with that mean can have (none for a whole mean).
    """
    if distribution == "binomial":
        return rng.binomial(most, mean / most, size=n_plants).astype(np.int64) if most > 0 else np.zeros(n_plants, np.int64)
    whole = int(np.floor(mean))
    return (whole + (rng.random(n_plants) < mean - whole)).astype(np.int64)


def _plant_rows(rng: np.random.Generator, config: PlotConfig) -> tuple[NDArray[np.int64], NDArray[np.float64]]:
    """(P,) row and (P,) position along it from the row's start, m, sorted by row then along."""
    n_rows, length = config.n_rows, config["plot.length"]
    expected = config["plants.density"] * config.area
    if config["plants.layout"] == "grid":
        counts = plants_per_row(int(round(expected)), n_rows)
        row = np.repeat(np.arange(n_rows), counts)
        start = np.cumsum(counts) - counts
        index = np.arange(len(row)) - np.repeat(start, counts)
        along = (index + 0.5) * length / np.repeat(np.maximum(counts, 1), counts)
        return row.astype(np.int64), along
    n = int(rng.poisson(expected))
    row = rng.integers(0, n_rows, size=n)
    along = rng.uniform(0.0, length, size=n)
    order = np.lexsort((along, row))
    return row[order].astype(np.int64), along[order]


def _ellipse_noise(rng: np.random.Generator, n: int, along: float, across: float) -> NDArray[np.float64]:
    """(n, 2) shifts (along, across) uniform in the ellipse of those semi-axes."""
    radius = np.sqrt(rng.random(n))
    angle = rng.uniform(0.0, 2.0 * np.pi, size=n)
    return np.stack([along * radius * np.cos(angle), across * radius * np.sin(angle)], axis=1)


def keep_apart(points: NDArray[np.float64], least: float, redraw) -> NDArray[np.float64]:
    """Points no two closer than ``least``: each, in order, redrawn until it is clear of the ones before it.

    Parameters
    ----------
    points : (P, 2) float64
        First draws, m.
    least : float
        Least distance, m (0: the points as given).
    redraw : callable (index) -> (2,) float64 or None
        A new draw for point ``index``; None when it cannot move (no noise).

    Returns
    -------
    (P, 2) float64
        A copy, the points too close to one before them replaced by their first clear redraw.

    Raises
    ------
    InputError
        A point still too close after :data:`MAX_DRAWS` redraws (or one that cannot move), naming
        ``plants.least_distance``.
    """
    out = np.array(points, dtype=np.float64, copy=True)
    if not least > 0 or len(out) < 2:
        return out
    cells: dict[tuple[int, int], list[int]] = {}

    def cell(point) -> tuple[int, int]:
        return int(np.floor(point[0] / least)), int(np.floor(point[1] / least))

    def clear(point) -> bool:
        cx, cy = cell(point)
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for j in cells.get((cx + dx, cy + dy), ()):
                    if (out[j, 0] - point[0]) ** 2 + (out[j, 1] - point[1]) ** 2 < least * least:
                        return False
        return True

    for i in range(len(out)):
        draws = 0
        while not clear(out[i]):
            new = redraw(i) if draws < MAX_DRAWS else None
            if new is None:
                raise InputError(f"expected a least distance the stand can keep: plant {i} stays closer than {least:g} m "
                                 f"to a plant sown before it after {draws} new draws in its noise; lower "
                                 "plants.least_distance or plants.density, or widen plants.noise_along / noise_across",
                                 parameter="plants.least_distance")
            out[i] = new
            draws += 1
        cells.setdefault(cell(out[i]), []).append(i)
    return out


def build_stand(config: PlotConfig, seed: int | None = None) -> Stand:
    """Sow the plot: plant positions and every culm's rank, azimuth, lean, heading and ear seed.

    Parameters
    ----------
    config : PlotConfig
    seed : int, optional
        Seed of the one generator every draw comes from; ``plot.seed`` when omitted.

    Returns
    -------
    Stand
    """
    seed = int(config["plot.seed"] if seed is None else seed)
    rng = np.random.default_rng(seed)
    n_rows, spacing = config.n_rows, config["plot.row_spacing"]

    row, along = _plant_rows(rng, config)
    n_plants = len(row)
    noise_along, noise_across = config["plants.noise_along"], config["plants.noise_across"]
    length = config["plot.length"]
    shift = _ellipse_noise(rng, n_plants, noise_along, noise_across)
    line = (row - 0.5 * (n_rows - 1)) * spacing
    # the plot's own frame (along, across the rows): the sowing direction's turn keeps distances
    local = np.stack([along - 0.5 * length + shift[:, 0], line + shift[:, 1]], 1)
    spread = np.random.default_rng([seed, 1])
    random_sowing = config["plants.layout"] == "random"

    def redraw(i: int):
        if not random_sowing and noise_along == 0 and noise_across == 0:
            return None
        place = spread.uniform(0.0, length) if random_sowing else along[i]
        new_shift = _ellipse_noise(spread, 1, noise_along, noise_across)[0]
        along[i] = place
        return np.array([place - 0.5 * length + new_shift[0], line[i] + new_shift[1]])

    local = keep_apart(local, config["plants.least_distance"], redraw)
    if random_sowing:  # new places along the rows: sorted by row and place along it again
        order = np.lexsort((along, row))
        row, local = row[order], local[order]
    along_plot, across_plot = local[:, 0], local[:, 1]
    direction = np.radians(config["plot.sowing_direction"])
    rows_axis = np.array([np.cos(direction), np.sin(direction)])
    across_axis = np.array([-np.sin(direction), np.cos(direction)])
    positions = along_plot[:, None] * rows_axis + across_plot[:, None] * across_axis

    if config["plants.azimuth"] == "uniform":
        plant_azimuth = rng.uniform(0.0, 360.0, size=n_plants)
    else:
        plant_azimuth = np.degrees(rng.vonmises(np.radians(config["plants.azimuth_mean"]),
                                                config["plants.azimuth_kappa"], size=n_plants))
    plant_azimuth = np.mod(plant_azimuth, 360.0)
    shares = np.array([g.share for g in config.genotypes])
    plant_genotype = rng.choice(len(shares), size=n_plants, p=shares / shares.sum()).astype(np.int64)
    plant_heading = rng.normal(0.0, config["culms.heading_sd_plant"], size=n_plants)

    tillers = tillers_per_plant(rng, n_plants, config.tillers_mean, config["tillers.max"],
                                config["tillers.distribution"])
    culm_counts = tillers + 1
    culm_plant = np.repeat(np.arange(n_plants), culm_counts).astype(np.int64)
    first = (np.cumsum(culm_counts) - culm_counts).astype(np.int64)
    culm_rank = (np.arange(len(culm_plant)) - np.repeat(first, culm_counts)).astype(np.int64)
    n_culms = len(culm_plant)
    is_tiller = culm_rank > 0

    jitter = rng.normal(0.0, config["culms.azimuth_jitter"], size=n_culms)
    culm_azimuth = np.mod(plant_azimuth[culm_plant] + 180.0 * culm_rank + np.where(is_tiller, jitter, 0.0), 360.0)
    lean = np.where(is_tiller,
                    rng.normal(config["culms.lean_tiller"], config["culms.lean_tiller_sd"], size=n_culms),
                    rng.normal(config["culms.lean_main"], config["culms.lean_main_sd"], size=n_culms))
    culm_lean = np.clip(np.abs(lean), 0.0, 90.0)  # a lean past vertical is a lean to the other side: keep it on its side
    lag = config["tillers.lag"] + config["tillers.lag_step"] * (culm_rank - 1)
    tiller_spread = rng.normal(0.0, config["culms.heading_sd_tiller"], size=n_culms)
    heading_offset = plant_heading[culm_plant] + np.where(is_tiller, lag + tiller_spread, 0.0)
    ear_seed = rng.integers(0, 2**63 - 1, size=n_culms, dtype=np.int64)

    names = tuple(sorted(config.ear_spread))
    sigma = np.sqrt(np.log1p(np.array([config.ear_spread[n] for n in names]) ** 2))
    normal = rng.standard_normal((n_culms, len(names)))
    ear_factors = np.exp(sigma * normal - 0.5 * sigma**2)

    return Stand(config, seed, positions, row, plant_azimuth, plant_genotype, culm_counts.astype(np.int64),
                 culm_plant, culm_rank, culm_azimuth, culm_lean, heading_offset, ear_seed, names, ear_factors)


def stand_json(stand: Stand) -> bytes:
    """``plot.json``: the configuration, every plant and every culm (UTF-8 JSON, keys sorted).

    A plant: id, position (m), row, azimuth (deg), genotype, culm ids. A culm: id, plant, rank
    (0 main stem, k tiller Tk), azimuth and base lean (deg), heading offset (Cd), genotype, ear
    seed and ear parameter factors.
    """
    plant_ids, culm_ids = stand.plant_ids(), stand.culm_ids()
    genotype_names = [g.name for g in stand.config.genotypes]
    first = (np.cumsum(stand.culm_counts) - stand.culm_counts).tolist()
    plants = [{"id": plant_ids[i],
               "position": stand.positions[i].tolist(),
               "row": int(stand.row[i]),
               "azimuth": float(stand.plant_azimuth[i]),
               "genotype": genotype_names[int(stand.plant_genotype[i])],
               "culms": culm_ids[first[i]:first[i] + int(stand.culm_counts[i])]}
              for i in range(stand.n_plants)]
    culms = [{"id": culm_ids[c],
              "plant": plant_ids[int(stand.culm_plant[c])],
              "rank": int(stand.culm_rank[c]),
              "position": stand.positions[int(stand.culm_plant[c])].tolist(),
              "azimuth": float(stand.culm_azimuth[c]),
              "lean": float(stand.culm_lean[c]),
              "heading_offset": float(stand.heading_offset[c]),
              "genotype": genotype_names[int(stand.plant_genotype[int(stand.culm_plant[c])])],
              "seed": int(stand.ear_seed[c]),
              "ear_factors": dict(zip(stand.ear_parameters, stand.ear_factors[c].tolist()))}
             for c in range(stand.n_culms)]
    document = {"format": STAND_FORMAT, "seed": stand.seed, "config": stand.config.as_dict(),
                "units": {"position": "m", "azimuth": "deg", "lean": "deg", "heading_offset": "Cd"},
                "counts": {"plants": stand.n_plants, "culms": stand.n_culms, "ears": stand.n_culms},
                "plants": plants, "culms": culms}
    return (json.dumps(document, indent=1, sort_keys=True, allow_nan=False) + "\n").encode()


def write_stand(path: str | Path, stand: Stand) -> Path:
    """Write :func:`stand_json` to ``path`` (usually ``<out>/plot.json``) atomically."""
    path = Path(path)
    write_atomic(path, stand_json(stand))
    return path
