"""Intersecting organ pairs, and organs that cross themselves, in every frame of a run's arrays
(the test of ``spica check``, :mod:`spica.commands.check`, which reads them from an ``ear_frames.npz``).

Per frame, the triangles of the organs present in that frame are paired by their boxes and
tested with the exact static triangle-triangle test of :mod:`spica.ccd.intersections`
(independent of the continuous collision code). Triangles of an organ and its parent
(``organ_parent``) are never compared: attached organs touch by construction. With
``self_test`` (``spica check --self``) the triangles of one organ are tested against each other
too (:func:`spica.ccd.intersections.self_intersecting_faces`, the same predicates): two that
share no corner cross when they share a point; two that share a vertex or an edge cross only
where they meet beyond it (an edge opposite the shared vertex meeting the other triangle; two
triangles on one edge folded flat onto each other). Every pair whose boxes overlap is tested:
the answer is exact, not a sampling. ``spica check`` runs the self-test by default
(``--no-self`` skips it); the library's ``check_arrays`` runs it when asked.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from spica.ccd.broad_phase import HashGrid
from spica.ccd.intersections import intersecting_triangle_pairs, self_intersecting_faces
from spica.errors import InputError

__all__ = ["FrameIntersections", "CheckReport", "check_arrays"]


def _none() -> np.ndarray:
    return np.zeros(0, dtype=np.int64)


@dataclass(frozen=True)
class FrameIntersections:
    """Intersecting organ pairs and self-crossing organs of one frame.

    Attributes
    ----------
    frame : int
    organ_pairs : (P, 2) int64
        Organ indices ``(i, j)``, ``i < j``, sorted.
    triangle_pairs : (P,) int64
        Number of intersecting triangle pairs behind each organ pair.
    self_crossing : (S,) int64
        Organs that cross themselves, sorted (empty unless the organs were tested against themselves).
    self_triangle_pairs : (S,) int64
        Number of crossing triangle pairs of each.
    """

    frame: int
    organ_pairs: np.ndarray
    triangle_pairs: np.ndarray
    self_crossing: np.ndarray = field(default_factory=_none)
    self_triangle_pairs: np.ndarray = field(default_factory=_none)


@dataclass(frozen=True)
class CheckReport:
    """Result of :func:`check_arrays`.

    Attributes
    ----------
    path : str
    organ_name : (k,) str
    n_frames : int
    frames : tuple of FrameIntersections
        Only the frames with intersections.
    self_tested : bool
        Whether each organ was tested against itself too.
    """

    path: str
    organ_name: np.ndarray
    n_frames: int
    frames: tuple
    self_tested: bool = False

    @property
    def ok(self) -> bool:
        """True when no frame has intersecting or self-crossing organs."""
        return not self.frames

    def format(self) -> str:
        """Readable listing: one line per frame and organ pair or self-crossing organ, then a summary line."""
        def triangles(count):
            return f"({count} triangle pair{'s' if count != 1 else ''})"

        lines = []
        for frame in self.frames:
            for (i, j), count in zip(frame.organ_pairs.tolist(), frame.triangle_pairs.tolist()):
                lines.append(f"frame {frame.frame}: {self.organ_name[i]} intersects {self.organ_name[j]} "
                             f"{triangles(count)}")
            for organ, count in zip(frame.self_crossing.tolist(), frame.self_triangle_pairs.tolist()):
                lines.append(f"frame {frame.frame}: {self.organ_name[organ]} crosses itself {triangles(count)}")
        n_pairs = sum(len(f.organ_pairs) for f in self.frames)
        n_self = sum(len(f.self_crossing) for f in self.frames)
        if self.ok:
            lines.append(f"{self.path}: no intersecting organs in {self.n_frames} frames"
                         + (", none crosses itself" if self.self_tested else ""))
        else:
            crossing = f" and {n_self} self-crossing organ(s)" if self.self_tested else ""
            lines.append(f"{self.path}: {n_pairs} intersecting organ pair(s){crossing} "
                         f"in {len(self.frames)} of {self.n_frames} frames")
        return "\n".join(lines)


def _validate(arrays: dict, path) -> dict:
    def bad(name, message):
        return InputError(message, path=path, parameter=name)

    vertices = arrays["vertices"]
    if vertices.ndim != 3 or vertices.shape[2] != 3 or not np.issubdtype(vertices.dtype, np.floating):
        raise bad("vertices", f"expected (T, n, 3) floats, got {vertices.shape} {vertices.dtype}")
    if not np.isfinite(vertices).all():
        raise bad("vertices", "coordinates must be finite")
    n_frames, n_vertices = vertices.shape[:2]
    faces = arrays["faces"]
    if faces.ndim != 2 or faces.shape[1] != 3 or not np.issubdtype(faces.dtype, np.integer):
        raise bad("faces", f"expected (m, 3) integers, got {faces.shape} {faces.dtype}")
    if len(faces) and (faces.min() < 0 or faces.max() >= n_vertices):
        raise bad("faces", f"vertex indices must lie in [0, {n_vertices})")
    organ_name = arrays["organ_name"]
    if organ_name.ndim != 1 or organ_name.dtype.kind not in "US":
        raise bad("organ_name", f"expected (k,) strings, got {organ_name.shape} {organ_name.dtype}")
    k = len(organ_name)
    vertex_organ = arrays["vertex_organ"]
    if vertex_organ.shape != (n_vertices,) or not np.issubdtype(vertex_organ.dtype, np.integer):
        raise bad("vertex_organ", f"expected ({n_vertices},) integers, got {vertex_organ.shape} {vertex_organ.dtype}")
    if n_vertices and (vertex_organ.min() < 0 or vertex_organ.max() >= k):
        raise bad("vertex_organ", f"organ indices must lie in [0, {k})")
    organ_parent = arrays["organ_parent"]
    if organ_parent.shape != (k,) or not np.issubdtype(organ_parent.dtype, np.integer):
        raise bad("organ_parent", f"expected ({k},) integers, got {organ_parent.shape} {organ_parent.dtype}")
    if k and (organ_parent.min() < -1 or organ_parent.max() >= k):
        raise bad("organ_parent", f"parent indices must be -1 or lie in [0, {k})")
    present = arrays["present"]
    if present.shape != (n_frames, k) or present.dtype != np.bool_:
        raise bad("present", f"expected ({n_frames}, {k}) booleans, got {present.shape} {present.dtype}")
    return {
        "vertices": vertices, "faces": faces.astype(np.int64), "vertex_organ": vertex_organ.astype(np.int64),
        "organ_name": organ_name.astype(str), "organ_parent": organ_parent.astype(np.int64), "present": present,
    }


def check_arrays(vertices, faces, vertex_organ, organ_name, organ_parent, present, *, path="<arrays>",
                 self_test: bool = False) -> CheckReport:
    """Intersecting organ pairs (and, with ``self_test``, self-crossing organs) in every frame of
    arrays laid out as in ``ear_frames.npz``.

    Parameters
    ----------
    vertices : (T, n, 3) float
    faces : (m, 3) int
    vertex_organ : (n,) int
    organ_name : (k,) str
    organ_parent : (k,) int
    present : (T, k) bool
    path : str
        Name used in messages.
    self_test : bool, default False
        Also test each organ's triangles against each other.
    """
    arrays = _validate({"vertices": np.asarray(vertices), "faces": np.asarray(faces),
                        "vertex_organ": np.asarray(vertex_organ), "organ_name": np.asarray(organ_name),
                        "organ_parent": np.asarray(organ_parent), "present": np.asarray(present)}, path)
    return _check(arrays, str(path), self_test)


def _check(arrays: dict, path: str, self_test: bool) -> CheckReport:
    faces = arrays["faces"]
    organ_of_face = arrays["vertex_organ"][faces]
    # a face whose corners lie in several organs belongs to none (never skipped)
    face_organ = np.where(np.all(organ_of_face == organ_of_face[:, :1], axis=1), organ_of_face[:, 0], -1)
    grid = HashGrid()
    frames = []
    for t in range(arrays["vertices"].shape[0]):
        present = arrays["present"][t]
        keep = np.nonzero((face_organ < 0) | present[np.maximum(face_organ, 0)])[0]
        vertices = np.asarray(arrays["vertices"][t], dtype=np.float64)
        hits = intersecting_triangle_pairs(vertices, faces[keep], face_organ[keep], arrays["organ_parent"], grid=grid)
        crossing = (self_intersecting_faces(vertices, faces[keep], face_organ[keep], len(present)) if self_test
                    else np.zeros((0, 3), dtype=np.int64))
        if len(hits) == 0 and len(crossing) == 0:
            continue
        organs = arrays["vertex_organ"][faces[keep[hits], 0]].reshape(-1, 2)
        organ_pairs = np.sort(organs, axis=1)
        unique, counts = np.unique(organ_pairs, axis=0, return_counts=True)
        folded, folds = np.unique(crossing[:, 0], return_counts=True)
        frames.append(FrameIntersections(t, unique.astype(np.int64).reshape(-1, 2), counts.astype(np.int64),
                                         folded.astype(np.int64), folds.astype(np.int64)))
    return CheckReport(path, arrays["organ_name"], int(arrays["vertices"].shape[0]), tuple(frames), self_test)
