"""The frame schedule of a run and the developmental state of every organ at every frame.

Frames are equally spaced in thermal time from heading (0 Cd) to the end of the run (harvest
ripeness, Z92, by default). With a :class:`~spica.phenology.thermal_time.ThermalClock` each frame
also gets its day since heading.

Every organ has a clock, in Cd after its reference anthesis (see
:data:`~spica.phenology.parameters.ORGAN_CLOCK_REFERENCE`): florets and their awns count from the
floret's own anthesis (:func:`~spica.phenology.florets.floret_anthesis`), glumes from the anthesis of
the basal floret of their spikelet, rachis, peduncle and leaf from the ear's mid-anthesis. From the
clock come:

- ``pose_time``: the time at which to evaluate the organ's key poses
  (:class:`spica.growth.keyposes.KeyPoses`, key times in the same units). Before the organ's
  reference anthesis it runs linearly from ``HEADING_POSE_TIME`` (-100) at heading to 0 at
  anthesis, so every organ shows its heading pose at heading whatever its own flowering date;
  after anthesis it is the clock (Cd aa), except for florets: a fertile floret's hull follows its grain's swelling,
  ``FILLED_POSE_TIME * fill_fraction(clock)`` (so it reaches the filled pose when the grain is
  full), and a sterile floret's hull stays at its anthesis pose.
- ``scale``: anisotropic factors (x across, y up, z along the organ) applied on top of the key
  poses. 1 for every organ except fertile florets, which grow after anthesis from 1 towards
  ``grain_size_factor ** (1/3)`` (the grain's position- and rank-dependent final size).
- ``colour`` (linear RGB) and ``present`` (aborted florets disappear at their anthesis).
- grain traits of fertile florets (length, width, depth, volume, dry mass; NaN for other organs).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from spica.errors import InputError
from spica.phenology.colour import ORGAN_TYPES, organ_colour
from spica.phenology.filling import fill_fraction, grain_dimensions, grain_mass, grain_volume
from spica.phenology.florets import floret_anthesis
from spica.phenology.parameters import DevelopmentParameters
from spica.phenology.stages import stage_name, zadoks
from spica.phenology.thermal_time import ThermalClock

__all__ = ["FILLED_POSE_TIME", "HEADING_POSE_TIME", "FrameSchedule", "OrganDevelopment", "frame_schedule", "grain_size_factor",
           "organ_development"]

#: key time (Cd aa) of a floret's filled key pose; the hull reaches it when its grain is full
FILLED_POSE_TIME = 400.0

#: pose time of every organ at heading; before its reference anthesis an organ's pose time runs
#: linearly from here (at heading) to 0 (at its anthesis)
HEADING_POSE_TIME = -100.0


@dataclass(frozen=True, eq=False)
class FrameSchedule:
    """Thermal time and stage of every frame.

    Parameters
    ----------
    thermal_time : (T,) float64
        Cd since heading, equally spaced from 0 to the run length.
    zadoks : (T,) float64
        Zadoks code of the ear.
    stage : (T,) str
        Latest named stage reached ('heading', 'anthesis', 'milk', 'dough', 'maturity').
    day : (T,) float64 or None
        Days since heading (only with a thermal clock).
    parameters : DevelopmentParameters
    """

    thermal_time: NDArray[np.float64]
    zadoks: NDArray[np.float64]
    stage: NDArray[np.str_]
    day: NDArray[np.float64] | None
    parameters: DevelopmentParameters

    @property
    def n_frames(self) -> int:
        return len(self.thermal_time)

    def subset(self, frames) -> "FrameSchedule":
        """The schedule of some of its frames only (a sequence of frame indices)."""
        frames = np.asarray(frames, dtype=np.int64)
        return FrameSchedule(self.thermal_time[frames], self.zadoks[frames], self.stage[frames],
                             None if self.day is None else self.day[frames], self.parameters)


def frame_schedule(n_frames: int = 100, parameters: DevelopmentParameters | None = None, *,
                   run_length: float | None = None, clock: ThermalClock | None = None) -> FrameSchedule:
    """Frames from heading to the end of the run.

    Parameters
    ----------
    n_frames : int
        At least 2 (the first frame is heading, the last the end of the run).
    run_length : float, optional
        Cd since heading of the last frame; default harvest ripeness (``parameters.maturity``).
    clock : ThermalClock, optional
        Weather or constant-temperature clock for the day of every frame.

    Raises
    ------
    InputError
        Fewer than 2 frames, a non-positive run length, or a weather record that ends too early.
    """
    p = parameters or DevelopmentParameters()
    if isinstance(n_frames, bool) or not isinstance(n_frames, (int, np.integer)) or n_frames < 2:
        raise InputError(f"must be a whole number of at least 2, got {n_frames!r}", parameter="frames")
    length = p.maturity if run_length is None else float(run_length)
    if not (np.isfinite(length) and length > 0):
        raise InputError(f"must be a positive number of degree-days, got {run_length!r}", parameter="run_length")
    thermal_time = np.linspace(0.0, length, int(n_frames))
    day = None if clock is None else clock.days_at(thermal_time)
    return FrameSchedule(thermal_time, zadoks(thermal_time, p), stage_name(thermal_time, p), day, p)


def grain_size_factor(position: ArrayLike, rank: ArrayLike,
                      parameters: DevelopmentParameters | None = None) -> NDArray[np.float64]:
    """Final grain mass relative to the basal floret of a central spikelet (rank sink x spike bell)."""
    p = parameters or DevelopmentParameters()
    position = np.asarray(position, dtype=np.float64)
    rank = np.asarray(rank, dtype=np.int64)
    sink = np.array(p.floret_rank_sink)[np.clip(rank - 1, 0, len(p.floret_rank_sink) - 1)]
    return sink * (1.0 - p.grain_position_amplitude * (2.0 * position - 1.0) ** 2)


@dataclass(frozen=True, eq=False)
class OrganDevelopment:
    """The developmental state of k organs at T frames.

    Parameters
    ----------
    clock : (T, k) float64
        Cd after each organ's reference anthesis.
    pose_time : (T, k) float64
        Time at which to evaluate the organ's key poses.
    scale : (T, k, 3) float64
        Anisotropic growth factors (x, y, z of the organ frame) on top of the key poses.
    colour : (T, k, 3) float64
        Linear RGB in [0, 1].
    present : (T, k) bool
    grain_length, grain_width, grain_depth : (T, k) float64
        mm; NaN where the organ is not a fertile floret.
    grain_volume : (T, k) float64
        mm3; NaN where not a fertile floret.
    grain_mass : (T, k) float64
        Dry mass, mg; NaN where not a fertile floret.
    """

    clock: NDArray[np.float64]
    pose_time: NDArray[np.float64]
    scale: NDArray[np.float64]
    colour: NDArray[np.float64]
    present: NDArray[np.bool_]
    grain_length: NDArray[np.float64]
    grain_width: NDArray[np.float64]
    grain_depth: NDArray[np.float64]
    grain_volume: NDArray[np.float64]
    grain_mass: NDArray[np.float64]


def organ_development(schedule: FrameSchedule, organ_type: ArrayLike, position: ArrayLike, rank: ArrayLike, *,
                      fertile: ArrayLike | None = None, aborted: ArrayLike | None = None) -> OrganDevelopment:
    """Clock, pose time, scale, colour, presence and grain traits of organs at every frame.

    Parameters
    ----------
    schedule : FrameSchedule
    organ_type : (k,) str
        One of ``floret, glume, awn, rachis, peduncle, leaf``.
    position : (k,) float64
        Relative spike position (0 base .. 1 tip) of the organ's spikelet (ignored for rachis,
        peduncle, leaf).
    rank : (k,) int
        Floret rank (1 basal) of a floret or of the floret an awn tips; ignored for other types.
    fertile : (k,) bool, optional
        Florets that set a grain (default: every floret).
    aborted : (k,) bool, optional
        Florets (and their awns) that abort and disappear at their anthesis (default: none).
    """
    p = schedule.parameters
    types = np.asarray(organ_type, dtype=str)
    k = len(types)
    unknown = sorted(set(types.tolist()) - set(ORGAN_TYPES))
    if unknown:
        raise InputError(f"unknown organ type '{unknown[0]}', expected one of {', '.join(ORGAN_TYPES)}",
                         parameter="organ_type")
    position = np.broadcast_to(np.asarray(position, dtype=np.float64), (k,))
    rank = np.broadcast_to(np.asarray(rank), (k,))
    fertile = np.ones(k, bool) if fertile is None else np.broadcast_to(np.asarray(fertile, bool), (k,))
    aborted = np.zeros(k, bool) if aborted is None else np.broadcast_to(np.asarray(aborted, bool), (k,))
    is_floret = types == "floret"
    on_floret = is_floret | (types == "awn")
    is_spikelet = on_floret | (types == "glume")
    safe_position = np.where(is_spikelet, position, 0.5)
    safe_rank = np.where(on_floret, rank, 1)
    reference = np.where(is_spikelet, floret_anthesis(safe_position, safe_rank, p), p.anthesis)
    thermal_time = schedule.thermal_time
    clock = thermal_time[:, None] - reference[None, :]

    grain = is_floret & fertile & ~aborted
    fill = fill_fraction(clock, p)
    after = clock > 0
    progress = np.where(reference > 0, thermal_time[:, None] / np.where(reference > 0, reference, 1.0), 1.0)
    pose_time = np.where(clock < 0, HEADING_POSE_TIME * (1.0 - progress), clock)
    pose_time = np.where(grain[None] & after, FILLED_POSE_TIME * fill, pose_time)
    pose_time = np.where((is_floret & ~grain)[None], np.minimum(pose_time, 0.0), pose_time)

    size = grain_size_factor(safe_position, safe_rank, p)
    linear = np.cbrt(size)
    growth = 1.0 + (linear - 1.0)[None, :] * np.where(after, fill, 0.0)
    scale = np.ones((len(thermal_time), k, 3))
    scale[:, grain, :] = growth[:, grain, None]

    colour = np.empty((len(thermal_time), k, 3))
    for name in ORGAN_TYPES:
        chosen = types == name
        if np.any(chosen):
            colour[:, chosen] = organ_colour(name, clock[:, chosen], p)
    present = ~(aborted[None, :] & on_floret[None, :] & (clock >= 0))

    nan = np.full(clock.shape, np.nan)
    dimensions = grain_dimensions(clock, p) * linear[None, :, None]
    traits = {
        "grain_length": np.where(grain, dimensions[..., 0], nan),
        "grain_width": np.where(grain, dimensions[..., 1], nan),
        "grain_depth": np.where(grain, dimensions[..., 2], nan),
        "grain_volume": np.where(grain, grain_volume(clock, p) * size, nan),
        "grain_mass": np.where(grain, grain_mass(clock, p) * size, nan),
    }
    return OrganDevelopment(clock, pose_time, scale, colour, present, **traits)
