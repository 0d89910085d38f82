"""``spica check``: intersecting organ pairs, and organs that cross themselves, in every frame of an
``ear_frames.npz`` (the test itself is :func:`spica.ccd.check.check_arrays`)."""

from __future__ import annotations

from os import PathLike

from spica.ccd.check import CheckReport, check_arrays
from spica.outputs.npz import read_ear_frames

__all__ = ["check_frames"]


def check_frames(path: str | PathLike, *, self_test: bool = True) -> CheckReport:
    """Report intersecting organ pairs and self-crossing organs per frame of an ``ear_frames.npz``.

    Parameters
    ----------
    path : str or PathLike
        An ``ear_frames.npz`` (read and checked by :func:`spica.outputs.npz.read_ear_frames`).
    self_test : bool, default True
        Also test each organ's triangles against each other (``spica check``; ``--no-self`` skips it).

    Returns
    -------
    CheckReport
        ``report.ok`` is True when clean; ``report.format()`` lists frame and organ names.

    Raises
    ------
    spica.errors.InputError
        The file is missing, unreadable, or an array is missing or malformed (named).
    """
    run = read_ear_frames(path)
    return check_arrays(run.vertices, run.faces, run.vertex_organ, run.organ_name, run.organ_parent, run.present,
                        path=str(path), self_test=self_test)
