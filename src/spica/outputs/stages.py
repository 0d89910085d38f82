"""Which frame of a run shows each named stage (heading, anthesis, milk, dough, maturity)."""

from __future__ import annotations

from spica.run import STAGES, EarRun, stage_frames_of

__all__ = ["stage_frames"]


def stage_frames(run: EarRun) -> dict[str, int]:
    """Frame index of every stage the run reaches, in :data:`spica.run.STAGES` order.

    The pipeline's ``metadata["stage_frames"]`` wins; without it a stage is the first frame
    whose Zadoks code reaches the stage's code. Stages the run never reaches are left out.

    Returns
    -------
    dict of str -> int
        Frame indices in ``[0, T)``.

    Raises
    ------
    ValueError
        ``metadata["stage_frames"]`` names an unknown stage or a frame outside the run.
    """
    given = run.metadata.get("stage_frames")
    if given is not None:
        unknown = sorted(set(given) - set(STAGES))
        if unknown:
            raise ValueError(f"stage_frames names unknown stages {unknown} (known: {', '.join(STAGES)})")
        frames = {stage: int(given[stage]) for stage in STAGES if stage in given}
        outside = {stage: frame for stage, frame in frames.items() if not 0 <= frame < run.n_frames}
        if outside:
            raise ValueError(f"stage_frames outside the run's {run.n_frames} frames: {outside}")
        return frames
    return stage_frames_of(run.zadoks)
