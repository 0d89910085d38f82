"""``profile.csv``: the mature ear's enclosed cross-section profile (:mod:`spica.measure.profile`).

The maturity frame (the last frame when the run never reaches it) is measured as
``spica profile ear_frames.npz --frame K`` measures it, so both give the same bytes.
"""

from __future__ import annotations

from os import PathLike
from pathlib import Path

from spica.measure.profile import PROFILE_COLUMNS, SectionProfile, ear_profile, format_profile_csv
from spica.outputs.stages import stage_frames
from spica.run import EarRun

__all__ = ["maturity_profile", "write_maturity_profile"]


def maturity_profile(run: EarRun) -> SectionProfile | None:
    """The enclosed profile of the maturity frame, or None when no floret, glume or rachis is present."""
    frame = stage_frames(run).get("maturity", run.n_frames - 1)
    try:
        return ear_profile(run.vertices[frame], run.faces, run.vertex_organ, run.organ_type, run.present[frame])
    except ValueError:
        return None


def write_maturity_profile(run: EarRun, path: str | PathLike) -> Path:
    """Write ``profile.csv`` (just the header for an ear without spike organs); returns ``path``."""
    path = Path(path)
    profile = maturity_profile(run)
    text = ",".join(PROFILE_COLUMNS) + "\n" if profile is None else format_profile_csv(profile)
    path.write_bytes(text.encode("utf-8"))
    return path
