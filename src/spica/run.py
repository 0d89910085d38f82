"""The grown ear in memory: the data of ``ear_frames.npz`` plus what the other outputs need.

:class:`EarRun` is the hand-off between the pipeline (``spica.pipeline.ear.grow``) and the
writers (``spica.outputs``). Its array fields are exactly the arrays of
``ear_frames.npz``; the remaining fields feed glTF colours, traits and the manifest.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Mapping

import numpy as np

__all__ = ["EarRun", "CulmMesh", "PlotRun", "pose_weights", "ORGAN_TYPES", "STAGES", "TRAIT_COLUMNS", "stage_frames_of",
           "transform_points", "turned_about_vertical", "organ_runs"]

#: organ types, in a fixed order
ORGAN_TYPES = ("floret", "glume", "awn", "rachis", "peduncle", "leaf")

#: named stages and the Zadoks code each one is reached at
STAGES = {"heading": 55.0, "anthesis": 65.0, "milk": 75.0, "dough": 85.0, "maturity": 92.0}



def transform_points(points: np.ndarray, matrix: np.ndarray) -> np.ndarray:
    """(n, 3) float64: ``points`` (n, 3) moved by the rigid (4, 4) ``matrix``, ``R p + t``.

    Element by element, each coordinate from its own point in a fixed order, so that the points of
    a slice come out bit for bit as they do in the whole array: a plot's placement tests one
    organ's points and the outputs write the whole culm's, and they must be the same numbers.
    """
    p = np.asarray(points, dtype=np.float64)
    matrix = np.asarray(matrix, dtype=np.float64)
    out = np.empty((len(p), 3))
    for i in range(3):  # ((x r0 + y r1) + z r2) + t
        column = out[:, i]
        np.multiply(p[:, 0], matrix[i, 0], out=column)
        column += p[:, 1] * matrix[i, 1]
        column += p[:, 2] * matrix[i, 2]
        column += matrix[i, 3]
    return out


def turned_about_vertical(points: np.ndarray, pivot: np.ndarray, degrees) -> np.ndarray:
    """(n, 3) float64: ``points`` (n, 3) turned ``degrees`` (scalar or (n,)) about the vertical through
    ``pivot`` ((3,) or (n, 3)), counter-clockwise seen from above; element by element, as
    :func:`transform_points`."""
    p = np.asarray(points, dtype=np.float64)
    pivot = np.asarray(pivot, dtype=np.float64)
    angle = np.radians(np.asarray(degrees, dtype=np.float64))
    cos, sin = np.cos(angle), np.sin(angle)
    x, y = p[:, 0] - pivot[..., 0], p[:, 1] - pivot[..., 1]
    return np.stack([pivot[..., 0] + cos * x - sin * y, pivot[..., 1] + sin * x + cos * y, p[:, 2]], axis=1)


def stage_frames_of(zadoks: np.ndarray) -> dict[str, int]:
    """The frame that shows each named stage: the first whose Zadoks code reaches the stage's code.

    Parameters
    ----------
    zadoks : (T,) float64
        Zadoks code of every frame, non-decreasing.

    Returns
    -------
    dict of str -> int
        In :data:`STAGES` order; stages the run never reaches are left out.
    """
    zadoks = np.asarray(zadoks, dtype=np.float64)
    frames = {}
    for stage, code in STAGES.items():
        reached = np.flatnonzero(zadoks >= code - 1e-9)
        if reached.size:
            frames[stage] = int(reached[0])
    return frames


#: columns of traits.csv, in order
TRAIT_COLUMNS = (
    "frame", "thermal_time", "zadoks", "stage", "spike_length_mm", "n_spikelets", "n_florets",
    "n_grains", "grain_length_mm", "grain_width_mm", "grain_volume_mm3", "collisions_resolved",
    "spike_width_mm", "spike_thickness_mm", "max_section_mm2", "spike_volume_mm3",
)


@dataclass(frozen=True, eq=False)
class EarRun:
    """One growth run with fixed topology.

    Parameters
    ----------
    vertices : (T, n, 3) float32
        Vertex positions in mm at every frame.
    faces : (m, 3) int32
        Triangles shared by all frames, indices into ``vertices[t]``.
    vertex_organ : (n,) int32
        Organ index of every vertex (into the ``organ_*`` arrays).
    organ_type : (k,) str
        One of :data:`ORGAN_TYPES`.
    organ_name : (k,) str
        ``"<type>.<id>"``, unique.
    organ_parent : (k,) int32
        Index of the organ this one is attached to, -1 for none.
    thermal_time : (T,) float64
        Degree-days since heading, increasing.
    zadoks : (T,) float64
        Zadoks decimal code of the ear at every frame (55 at heading .. 92).
    present : (T, k) bool
        Whether an organ exists (has emerged) at a frame.
    organ_colour : (T, k, 3) float32
        Linear RGB colour in [0, 1] of every organ at every frame.
    organ_extras : tuple of dict, length k
        Per-organ JSON-able attributes (spikelet and floret index, fertility, ...).
    traits : dict of str -> (T,) array
        The columns of ``traits.csv`` (see :data:`TRAIT_COLUMNS`).
    metadata : dict
        Seed, resolved config, L-system sha256, collision counts, timings (``run.json``).
    """

    vertices: np.ndarray
    faces: np.ndarray
    vertex_organ: np.ndarray
    organ_type: np.ndarray
    organ_name: np.ndarray
    organ_parent: np.ndarray
    thermal_time: np.ndarray
    zadoks: np.ndarray
    present: np.ndarray
    organ_colour: np.ndarray
    organ_extras: tuple = ()
    traits: Mapping[str, np.ndarray] = field(default_factory=dict)
    metadata: Mapping[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        set_(self, "vertices", np.ascontiguousarray(self.vertices, dtype=np.float32))
        set_(self, "faces", np.ascontiguousarray(self.faces, dtype=np.int32))
        set_(self, "vertex_organ", np.ascontiguousarray(self.vertex_organ, dtype=np.int32))
        set_(self, "organ_type", np.asarray(self.organ_type, dtype=str))
        set_(self, "organ_name", np.asarray(self.organ_name, dtype=str))
        set_(self, "organ_parent", np.ascontiguousarray(self.organ_parent, dtype=np.int32))
        set_(self, "thermal_time", np.ascontiguousarray(self.thermal_time, dtype=np.float64))
        set_(self, "zadoks", np.ascontiguousarray(self.zadoks, dtype=np.float64))
        set_(self, "present", np.ascontiguousarray(self.present, dtype=bool))
        set_(self, "organ_colour", np.ascontiguousarray(self.organ_colour, dtype=np.float32))
        T, n, _ = self.vertices.shape
        k = len(self.organ_type)
        checks = {
            "faces": self.faces.ndim == 2 and self.faces.shape[1] == 3
            and (self.faces.size == 0 or (self.faces.min() >= 0 and self.faces.max() < n)),
            "vertex_organ": self.vertex_organ.shape == (n,),
            "organ_name": self.organ_name.shape == (k,),
            "organ_parent": self.organ_parent.shape == (k,),
            "thermal_time": self.thermal_time.shape == (T,),
            "zadoks": self.zadoks.shape == (T,),
            "present": self.present.shape == (T, k),
            "organ_colour": self.organ_colour.shape == (T, k, 3),
        }
        bad = [name for name, ok in checks.items() if not ok]
        if bad:
            raise ValueError(f"EarRun fields with inconsistent shapes: {', '.join(bad)}")
        for array in (self.vertices, self.faces, self.vertex_organ, self.organ_parent,
                      self.thermal_time, self.zadoks, self.present, self.organ_colour):
            array.flags.writeable = False

    @property
    def n_frames(self) -> int:
        return self.vertices.shape[0]

    @property
    def n_organs(self) -> int:
        return len(self.organ_type)

    def organ_faces(self, organ: int) -> np.ndarray:
        """Faces (j, 3) of one organ, indices into the whole vertex array."""
        return self.faces[self.vertex_organ[self.faces[:, 0]] == organ]

    def npz_arrays(self) -> dict[str, np.ndarray]:
        """The arrays of ``ear_frames.npz``, plus ``organ_colour``."""
        return {
            "vertices": self.vertices, "faces": self.faces, "vertex_organ": self.vertex_organ,
            "organ_type": self.organ_type, "organ_name": self.organ_name,
            "organ_parent": self.organ_parent, "thermal_time": self.thermal_time,
            "zadoks": self.zadoks, "present": self.present, "organ_colour": self.organ_colour,
        }


@dataclass(frozen=True, eq=False)
class CulmMesh:
    """The organs of one distinct culm shape below its ear (internodes, sheaths, leaf blades), fixed topology.

    In the culm's frame: millimetres, origin at the culm's base, +z up, a tiller's base lean toward +x.
    Every organ has the same key poses, at the green fractions ``pose_green`` (falling from 1, green,
    to 0, dead): a blade's are its senescence poses (yellowing, rolled, drooping), a stem's are all
    alike but for their colour. At green fraction ``g`` an organ is the blend of its two poses
    either side of ``g`` (:func:`pose_weights`), vertices and colour alike, so that any pose is a
    blend of the key poses (morph targets).

    Parameters
    ----------
    pose_vertices : (P, n, 3) float32
        Every vertex at each key pose.
    faces : (m, 3) int32
    vertex_organ : (n,) int32
    organ_type : (k,) str
        ``internode``, ``sheath`` or ``blade``.
    organ_name : (k,) str
        ``internode.<rank>``, ``sheath.<rank>``, ``blade.<rank>`` (rank 0 is the flag leaf's, which is the ear's).
    organ_rank : (k,) int32
        The rank whose green fraction colours (and, for a blade, poses) the organ.
    pose_colour : (P, k, 3) float32
        Linear RGB of each organ at each key pose.
    organ_pivot : (k, 3) float64
        The point on the culm's axis an organ turns about (a blade's collar), culm frame.
    pose_green : (P,) float64
        Green fraction of each key pose, from 1 down to 0.
    """

    pose_vertices: np.ndarray
    faces: np.ndarray
    vertex_organ: np.ndarray
    organ_type: np.ndarray
    organ_name: np.ndarray
    organ_rank: np.ndarray
    pose_colour: np.ndarray
    organ_pivot: np.ndarray
    pose_green: np.ndarray = (1.0, 0.0)

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        for name, dtype in (("organ_pivot", np.float64), ("pose_vertices", np.float32), ("faces", np.int32),
                            ("vertex_organ", np.int32), ("organ_rank", np.int32), ("pose_colour", np.float32),
                            ("pose_green", np.float64)):
            set_(self, name, np.ascontiguousarray(getattr(self, name), dtype=dtype))
            getattr(self, name).flags.writeable = False
        set_(self, "organ_type", np.asarray(self.organ_type, dtype=str))
        set_(self, "organ_name", np.asarray(self.organ_name, dtype=str))
        n, k, poses = self.pose_vertices.shape[1], len(self.organ_type), len(self.pose_green)
        if (self.pose_vertices.shape != (poses, n, 3) or self.vertex_organ.shape != (n,) or self.organ_name.shape != (k,)
                or self.organ_rank.shape != (k,) or self.pose_colour.shape != (poses, k, 3)
                or self.organ_pivot.shape != (k, 3) or poses < 2 or self.pose_green[0] != 1 or self.pose_green[-1] != 0
                or np.any(np.diff(self.pose_green) >= 0)):
            raise ValueError("CulmMesh fields with inconsistent shapes")

    @property
    def n_organs(self) -> int:
        return len(self.organ_type)

    @property
    def green_vertices(self) -> np.ndarray:
        """(n, 3) float32 the green pose."""
        return self.pose_vertices[0]

    @property
    def dead_vertices(self) -> np.ndarray:
        """(n, 3) float32 the dead pose (green fraction 0, as at maturity)."""
        return self.pose_vertices[-1]

    @property
    def green_colour(self) -> np.ndarray:
        return self.pose_colour[0]

    @property
    def dead_colour(self) -> np.ndarray:
        return self.pose_colour[-1]

    def pose_weights(self, green: np.ndarray) -> np.ndarray:
        """(..., P) float64 weights of the key poses at green fractions (...,): the two poses either side
        of each fraction share it linearly, the others weigh 0 (weights sum to 1)."""
        return pose_weights(green, self.pose_green)

    def vertices_at(self, organ_green: np.ndarray, organ_turn: np.ndarray | None = None,
                    rows: slice = slice(None)) -> np.ndarray:
        """(n, 3) float64 vertices at the green fraction ``organ_green`` (k,) of every organ, each organ turned
        ``organ_turn`` (k,) degrees about the vertical through its pivot; ``rows``: only those vertices
        (the same numbers as in the whole array: an organ's points depend on its own green fraction and
        turn alone)."""
        organ = self.vertex_organ[rows]
        weights = self.pose_weights(np.asarray(organ_green, dtype=np.float64))[organ]  # (n, P)
        points = self.pose_vertices[0][rows].astype(np.float64) * weights[:, :1]
        for p in range(1, len(self.pose_green)):
            points += self.pose_vertices[p][rows] * weights[:, p:p + 1]
        if organ_turn is not None:
            turn = np.asarray(organ_turn, dtype=np.float64)[organ]
            turned = turn != 0.0
            if turned.any():
                points[turned] = turned_about_vertical(points[turned], self.organ_pivot[organ[turned]], turn[turned])
        return points

    def colours_at(self, organ_green: np.ndarray) -> np.ndarray:
        """(k, 3) float32 colours at the green fraction (k,) of every organ."""
        weights = self.pose_weights(np.asarray(organ_green, dtype=np.float64))  # (k, P)
        return np.einsum("kp,pkc->kc", weights, self.pose_colour).astype(np.float32)


def pose_weights(green: np.ndarray, pose_green: np.ndarray) -> np.ndarray:
    """(..., P) weights of key poses at the green fractions ``pose_green`` (P,) (falling from 1 to 0) for
    green fractions (...,) in [0, 1]: piecewise linear (hat functions), summing to 1."""
    green = np.clip(np.asarray(green, dtype=np.float64), 0.0, 1.0)
    knots = np.asarray(pose_green, dtype=np.float64)[::-1]  # rising
    eye = np.eye(len(knots))
    return np.stack([np.interp(green, knots, eye[p][::-1]) for p in range(len(knots))], -1)


@dataclass(frozen=True, eq=False)
class PlotRun:
    """A grown plot in memory: distinct ears and culm shapes, and every culm as an instance of one of each.

    Frames: the plot's frames are those of its ears' schedule (``thermal_time`` after the plot's
    reference heading, the mean main stem's); at plot frame f culm c shows frame ``ear_frame[f, c]``
    of its distinct ear and its culm organs at the green fractions ``green[f, c]``. Plot frame: millimetres
    (as ``ear_frames.npz``), origin at the plot's centre on the ground, +z up; ``plot.json`` gives
    positions in metres.

    Parameters
    ----------
    ears : tuple of EarRun, length D
        The distinct ears, each grown once (its peduncle and flag leaf included).
    culm_meshes : tuple of CulmMesh, length S
        The distinct culm shapes below the ear.
    ear_mount : (C, 4, 4) float64
        Ear frame (mm, the ear's base at the origin) to culm frame of each culm (its shape's flag
        collar, where its ear's peduncle foot stands).
    culm_ear : (C,) int64
        Distinct ear of each culm.
    culm_shape : (C,) int64
        Distinct culm shape of each culm.
    culm_transform : (C, 4, 4) float64
        Culm frame to plot frame (mm) of each culm: its position, azimuth, lean and the turn that
        keeps it clear of the others.
    ear_frame : (F, C) int64
        Frame of its distinct ear each culm shows at each plot frame.
    green : (F, C, R) float32
        Green fraction of each culm's rank-r organs at each plot frame.
    organ_turn : (C, K) float64
        Turn of each organ of its culm shape about the vertical through the organ's pivot, degrees (a
        blade turned clear of the others).
    leaf_turn : (C,) float64
        Turn of each culm's flag leaf (the ear run's ``leaf`` organ) about the vertical through its ligule,
        degrees.
    leaf_kept : (C,) bool
        Whether a culm keeps its flag leaf.
    culm_kept : (C,) bool
        Whether a culm is in the plot: a tiller that no turn frees from the others is crowded out (it dies,
        as most tillers of a dense crop do) and has no organ.
    organ_kept : (C, K) bool
        Which organs of its culm shape each culm keeps (K the most organs of any shape; a blade can
        be dropped where nothing else frees the culm).
    organ_shed : (C, K) int64
        The plot frame from which each kept organ is gone (F: never): a blade kept until it would
        meet another culm is shed there. Default: never.
    thermal_time : (F,) float64
        Degree-days after the plot's reference heading.
    zadoks : (F,) float64
        Zadoks code of a culm heading at the reference.
    plant_ids, culm_ids : tuple of str
        ``p000``... and ``p000.c0``...
    culm_plant : (C,) int64
    turn : (C, 2) float64
        The turn of each culm that keeps it clear of the others: about the vertical through its base
        and in lean, degrees.
    stand : object
        The :class:`spica.canopy.stand.Stand` it was sown from.
    metadata : dict
        Seeds, counts, collision resolution, timings (``run.json``).
    """

    ears: tuple
    culm_meshes: tuple
    ear_mount: np.ndarray
    culm_ear: np.ndarray
    culm_shape: np.ndarray
    culm_transform: np.ndarray
    ear_frame: np.ndarray
    green: np.ndarray
    organ_turn: np.ndarray
    organ_kept: np.ndarray
    thermal_time: np.ndarray
    zadoks: np.ndarray
    plant_ids: tuple
    culm_ids: tuple
    culm_plant: np.ndarray
    turn: np.ndarray
    stand: Any = None
    metadata: Mapping[str, Any] = field(default_factory=dict)
    leaf_turn: np.ndarray = None
    leaf_kept: np.ndarray = None
    culm_kept: np.ndarray = None
    organ_shed: np.ndarray = None

    def __post_init__(self) -> None:
        set_ = object.__setattr__
        C = len(self.culm_ear)
        if self.leaf_turn is None:
            set_(self, "leaf_turn", np.zeros(C))
        if self.leaf_kept is None:
            set_(self, "leaf_kept", np.ones(C, dtype=bool))
        if self.culm_kept is None:
            set_(self, "culm_kept", np.ones(C, dtype=bool))
        if self.organ_shed is None:
            set_(self, "organ_shed", np.full(np.shape(self.organ_kept), len(self.thermal_time), dtype=np.int64))
        for name, dtype in (("leaf_turn", np.float64), ("leaf_kept", bool), ("culm_kept", bool), ("ear_mount", np.float64), ("culm_ear", np.int64), ("culm_shape", np.int64),
                            ("culm_transform", np.float64), ("ear_frame", np.int64), ("green", np.float32),
                            ("organ_turn", np.float64), ("organ_kept", bool), ("thermal_time", np.float64), ("zadoks", np.float64),
                            ("culm_plant", np.int64), ("turn", np.float64), ("organ_shed", np.int64)):
            set_(self, name, np.ascontiguousarray(getattr(self, name), dtype=dtype))
            getattr(self, name).flags.writeable = False
        C, F = len(self.culm_ear), len(self.thermal_time)
        checks = {"culm_shape": self.culm_shape.shape == (C,), "culm_transform": self.culm_transform.shape == (C, 4, 4),
                  "ear_frame": self.ear_frame.shape == (F, C), "green": self.green.ndim == 3 and self.green.shape[:2] == (F, C),
                  "ear_mount": self.ear_mount.shape == (C, 4, 4),
                  "organ_kept": self.organ_kept.ndim == 2 and self.organ_kept.shape[0] == C,
                  "organ_turn": self.organ_turn.shape == self.organ_kept.shape,
                  "organ_shed": self.organ_shed.shape == self.organ_kept.shape,
                  "zadoks": self.zadoks.shape == (F,), "culm_ids": len(self.culm_ids) == C,
                  "culm_plant": self.culm_plant.shape == (C,), "turn": self.turn.shape == (C, 2),
                  "leaf_turn": self.leaf_turn.shape == (C,), "leaf_kept": self.leaf_kept.shape == (C,),
                  "culm_kept": self.culm_kept.shape == (C,)}
        bad = [name for name, ok in checks.items() if not ok]
        if bad:
            raise ValueError(f"PlotRun fields with inconsistent shapes: {', '.join(bad)}")

    @property
    def n_frames(self) -> int:
        return len(self.thermal_time)

    @property
    def n_culms(self) -> int:
        return len(self.culm_ear)

    @property
    def n_plants(self) -> int:
        return len(self.plant_ids)

    def ear_points(self, culm: int, frame: int, rows: slice = slice(None), *, transform: np.ndarray | None = None,
                   leaf_turn: float | None = None) -> np.ndarray:
        """(n, 3) float64 vertices of the culm's ear at plot frame ``frame``, plot frame mm, its flag leaf
        turned; ``rows``: only those vertices (the same numbers as in the whole array). ``transform`` and
        ``leaf_turn`` stand for the culm's own (placement tries turns with them)."""
        return transform_points(self.ear_points_in_culm(culm, frame, rows, leaf_turn=leaf_turn),
                                self.culm_transform[culm] if transform is None else transform)

    def ear_points_in_culm(self, culm: int, frame: int, rows: slice = slice(None), *,
                           leaf_turn: float | None = None) -> np.ndarray:
        """(n, 3) float64 :meth:`ear_points` in the culm's own frame, before its ``culm_transform``: the same
        at every pose of the culm."""
        ear = self.ears[self.culm_ear[culm]]
        leaf_turn = self.leaf_turn[culm] if leaf_turn is None else leaf_turn
        points = transform_points(ear.vertices[int(self.ear_frame[frame, culm]), rows], self.ear_mount[culm])
        if leaf_turn:
            leaf = np.isin(ear.vertex_organ[rows], np.flatnonzero(ear.organ_type == "leaf"))
            points[leaf] = turned_about_vertical(points[leaf], self.leaf_pivot(culm), leaf_turn)
        return points

    def culm_organ_points(self, culm: int, frame: int, rows: slice = slice(None), *,
                          transform: np.ndarray | None = None, organ_turn: np.ndarray | None = None) -> np.ndarray:
        """(n, 3) float64 vertices of the culm's organs below its ear (its culm shape's) at plot frame
        ``frame``, plot frame mm; ``rows``, ``transform`` and ``organ_turn`` (k,) as in :meth:`ear_points`."""
        return transform_points(self.culm_organ_points_in_culm(culm, frame, rows, organ_turn=organ_turn),
                                self.culm_transform[culm] if transform is None else transform)

    def culm_organ_points_in_culm(self, culm: int, frame: int, rows: slice = slice(None), *,
                                  organ_turn: np.ndarray | None = None) -> np.ndarray:
        """(n, 3) float64 :meth:`culm_organ_points` in the culm's own frame, before its ``culm_transform``."""
        mesh = self.culm_meshes[int(self.culm_shape[culm])]
        turn = self.organ_turn[culm, :mesh.n_organs] if organ_turn is None else organ_turn
        return mesh.vertices_at(self.green[frame, culm][mesh.organ_rank], turn, rows)

    def leaf_pivot(self, culm: int) -> np.ndarray:
        """(3,) the flag leaf's ligule on the culm's axis, culm frame mm: the point its turn is about."""
        mount = self.ear_mount[culm]
        return mount[:3, 3] + mount[:3, :3] @ [0.0, 0.0, self.leaf_foot(culm)]

    def leaf_foot(self, culm: int) -> float:
        """Height (ear frame, mm) of the flag leaf's ligule: the lowest point of its ear's peduncle at heading."""
        ear = self.ears[self.culm_ear[culm]]
        peduncle = np.isin(ear.vertex_organ, np.flatnonzero(ear.organ_type == "peduncle"))
        return float(ear.vertices[0, peduncle, 2].min()) if peduncle.any() else 0.0

    def leaf_pivot_transform(self, culm: int) -> np.ndarray:
        """(4, 4) the flag leaf's turn in the culm frame: about the vertical through its ligule."""
        pivot = self.leaf_pivot(culm)
        angle = np.radians(self.leaf_turn[culm])
        out = np.eye(4)
        out[:2, :2] = [[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]]
        out[:3, 3] = pivot - out[:3, :3] @ pivot
        return out

    def ear_kept(self, culm: int, frame: int) -> np.ndarray:
        """(k,) bool: the organs of the culm's ear present at plot frame ``frame`` and kept (its flag leaf)."""
        ear = self.ears[self.culm_ear[culm]]
        kept = ear.present[int(self.ear_frame[frame, culm])] & self.culm_kept[culm]
        if not self.leaf_kept[culm]:
            kept &= ear.organ_type != "leaf"
        return kept

    def culm_organs_kept(self, culm: int, frame: int) -> np.ndarray:
        """(k,) bool the organs of the culm's shape that it shows at plot frame ``frame``: kept, not shed by
        then, the culm not crowded out."""
        k = self.culm_meshes[int(self.culm_shape[culm])].n_organs
        return self.organ_kept[culm, :k] & (frame < self.organ_shed[culm, :k]) & self.culm_kept[culm]

    def culm_geometry(self, culm: int, frame: int, with_organs: bool = False) -> tuple:
        """Culm ``culm`` at plot frame ``frame`` as one mesh: vertices (n, 3) float64 in the plot frame (mm),
        the ear's then its culm organs', and the faces (m, 3) int64 of the present, kept organs; with
        ``with_organs`` also the organ of every face (m,) int64, the ear's organs first, then the culm's."""
        ear = self.ears[self.culm_ear[culm]]
        shape = int(self.culm_shape[culm])
        mesh = self.culm_meshes[shape]
        points = np.concatenate([self.ear_points(culm, frame), self.culm_organ_points(culm, frame)])
        ear_faces = ear.faces[self.ear_kept(culm, frame)[ear.vertex_organ[ear.faces[:, 0]]]]
        culm_faces = mesh.faces[self.culm_organs_kept(culm, frame)[mesh.vertex_organ[mesh.faces[:, 0]]]]
        faces = np.concatenate([ear_faces, culm_faces + len(ear.vertex_organ)]).astype(np.int64)
        if not with_organs:
            return points, faces
        vertex_organ = np.concatenate([ear.vertex_organ, mesh.vertex_organ + ear.n_organs])
        return points, faces, vertex_organ[faces[:, 0]].astype(np.int64)

    def culm_organs(self, culm: int, frame: int) -> tuple[np.ndarray, np.ndarray]:
        """Names (G,) str and linear RGB colours (G, 3) float32 of the culm's organs at plot frame ``frame``,
        numbered as :meth:`culm_geometry`'s face organs: the ear's (``floret.16000``), then its culm shape's
        (``blade.1``)."""
        ear = self.ears[self.culm_ear[culm]]
        mesh = self.culm_meshes[int(self.culm_shape[culm])]
        green = self.green[frame, culm][mesh.organ_rank]
        names = np.concatenate([ear.organ_name, mesh.organ_name])
        colours = np.concatenate([ear.organ_colour[int(self.ear_frame[frame, culm])], mesh.colours_at(green)])
        return names, colours.astype(np.float32)

    def culm_parts(self, culm: int, frame: int) -> list[tuple[str, np.ndarray, np.ndarray, np.ndarray]]:
        """Culm ``culm`` at plot frame ``frame``, organ by organ: ``(name, vertices (n, 3) float64 plot frame
        mm, faces (m, 3) int64 into those vertices, colour (3,) float32)``, the ear's present organs first
        (names as in the ear, ``floret.16000``), then the culm's kept organs (``blade.1``)."""
        points, faces, face_organ = self.culm_geometry(culm, frame, with_organs=True)
        names, colours = self.culm_organs(culm, frame)
        parts = []
        for organ, own in organ_runs(face_organ):
            used, local = np.unique(faces[own], return_inverse=True)
            parts.append((str(names[organ]), points[used], local.reshape(-1, 3).astype(np.int64), colours[organ]))
        return parts


def organ_runs(face_organ: np.ndarray) -> list[tuple[int, slice]]:
    """(organ, rows) of each run of equal values in a sorted (m,) ``face_organ``."""
    if not len(face_organ):
        return []
    starts = np.flatnonzero(np.r_[True, face_organ[1:] != face_organ[:-1]])
    ends = np.r_[starts[1:], len(face_organ)]
    return [(int(face_organ[a]), slice(int(a), int(b))) for a, b in zip(starts, ends)]
