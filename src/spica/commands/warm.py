"""Compile spica's numba kernels ahead of the first run (``python -m spica.commands.warm``).

Every kernel is ``cache=True``: compiled machine code is stored in numba's cache (next to
the sources, or in ``NUMBA_CACHE_DIR`` when set) and later processes load it instead of
compiling. The install step of the Makefile runs this module once for each cache location
the project uses, so the first ``spica grow`` on a fresh machine does not wait for the
compilation.

It grows a tiny ear (3 draft frames, collisions on, no renders) and checks its frames, with the
production code paths, so exactly the signatures of a real run get compiled; then calls the CCD
entry points on that ear's first two frames with the types their callers pass (float64
positions, int64 topology), and the plot placement's kernels. Last it stores the built-in surface templates of every quality in
spica's template cache, which a run then loads instead of re-polygonizing.
"""

from __future__ import annotations

import tempfile
from pathlib import Path

import numpy as np

from spica.commands.check import check_frames
from spica.commands.grow import grow_command
from spica.outputs.npz import read_ear_frames
from spica.plots.placement import warm_placement_kernels

__all__ = ["warm"]


def _tiny_run(folder: Path) -> Path:
    out = folder / "out"
    grow_command(frames=3, quality="draft", render=False, out=str(out))
    check_frames(out / "ear_frames.npz")
    return out / "ear_frames.npz"


def _ccd_entry_points(npz: Path) -> None:
    from spica.ccd import CollisionDetector, edge_edge_ccd, find_collisions, narrow_phase, vertex_face_ccd

    zero, x, y = np.zeros(3), np.array([1.0, 0, 0]), np.array([0, 1.0, 0])
    vertex_face_ccd(zero, zero, x, y, zero, zero, x, y)
    edge_edge_ccd(zero, x, zero, y, zero, x, zero, y)
    points = np.repeat(np.stack([zero, zero, x, y, zero, zero, x, y])[:, None], 8, axis=1)
    narrow_phase.query_points("vf", points)
    run = read_ear_frames(npz)
    start, end = (np.asarray(run.vertices[t], dtype=np.float64) for t in (0, 1))
    faces = np.asarray(run.faces, dtype=np.int64)
    for groups in (np.asarray(run.vertex_organ, dtype=np.int64), None):
        detector = CollisionDetector(faces, len(start), groups=groups)
        detector.detect(start, end)
        detector.earliest_toi(start, end)
        if groups is not None:
            detector.group_collisions(start, end)
    find_collisions(start, end, faces)


def _store_templates() -> None:
    """Build and store the built-in surface templates at every quality (:mod:`spica.organs.template_cache`)."""
    from spica.meshing.presets import QUALITIES
    from spica.organs.architecture import SURFACE_ORGANS
    from spica.organs.geometry import organ_templates

    for quality in QUALITIES:
        organ_templates(SURFACE_ORGANS, quality)


def warm() -> None:
    """Compile every kernel a run, ``spica check`` and the CCD entry points use, serial and parallel."""
    from spica.ccd.broad_phase import hash_grid  # the thresholds are read in these two modules at each call
    from spica.ccd.narrow_phase import drivers

    thresholds = drivers.PARALLEL_MIN, hash_grid.PARALLEL_GRID_MIN
    with tempfile.TemporaryDirectory() as folder:
        try:
            # first with the parallel kernels for every size (a real run uses both kinds)
            drivers.PARALLEL_MIN, hash_grid.PARALLEL_GRID_MIN = 1, 0
            _ccd_entry_points(_tiny_run(Path(folder)))
        finally:
            drivers.PARALLEL_MIN, hash_grid.PARALLEL_GRID_MIN = thresholds
        _ccd_entry_points(_tiny_run(Path(folder)))
    warm_placement_kernels()
    _store_templates()


if __name__ == "__main__":
    warm()
