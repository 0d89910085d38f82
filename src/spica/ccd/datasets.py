"""Readers for the external CCD ground-truth sets (``shared/ccd-queries``), for tests and benchmarks,
and a synthetic ear-like scene (:func:`packed_organs`).

Query files hold 8 rows per query of rational coordinates ``xn, xd, yn, yd, zn, zd`` (and a
7th truth column in the handcrafted set); every rational there is exactly a float64.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from spica.ccd.detection import mesh_edges
from spica.errors import InputError

__all__ = ["QuerySet", "read_queries", "read_ply_vertices_faces", "belgrod_scenes", "packed_organs"]


@dataclass(frozen=True)
class QuerySet:
    """One file of CCD queries.

    Attributes
    ----------
    kind : {"vf", "ee"}
    points : (8, N, 3) float64
        Row order ``p, a, b, c`` at t0 then t1 (vertex-face) or ``a0, a1, b0, b1`` at t0
        then t1 (edge-edge).
    truth : (N,) bool
        The exact answer.
    numerators, denominators : (8, N, 3) object (Python int)
        The exact rationals (for exact oracles).
    """

    kind: str
    points: np.ndarray
    truth: np.ndarray
    numerators: np.ndarray
    denominators: np.ndarray

    def arguments(self) -> tuple[np.ndarray, ...]:
        """The 8 arrays in the order of the narrow-phase functions."""
        return tuple(self.points[k] for k in range(8))


def read_queries(path, truth_path=None) -> QuerySet:
    """Read a query CSV (7 columns with truth, or 6 columns plus a ``mma_bool`` JSON).

    Parameters
    ----------
    path : str or Path
    truth_path : str or Path, optional
        JSON list of booleans, one a query, for 6-column files.
    """
    path = Path(path)
    try:
        table = [[int(x) for x in line.split(",")] for line in path.read_text().split()]
    except ValueError as error:
        raise InputError(f"expected integers: {error}", path=path) from None
    width = len(table[0]) if table else 0
    if width not in (6, 7) or len(table) % 8 or any(len(row) != width for row in table):
        raise InputError("expected 6 or 7 integer columns and 8 rows a query", path=path)
    n = len(table) // 8
    rows = np.array(table, dtype=object).reshape(n, 8, width).transpose(1, 0, 2)
    numerators = np.ascontiguousarray(rows[..., 0:6:2])
    denominators = np.ascontiguousarray(rows[..., 1:6:2])
    # true division of Python ints is correctly rounded, and these rationals are floats
    points = np.array([a / b for a, b in zip(numerators.ravel(), denominators.ravel())],
                      dtype=np.float64).reshape(8, n, 3)
    if width == 7:
        truth = rows[0, :, 6].astype(bool)
    else:
        if truth_path is None:
            raise InputError("6-column query file needs its truth file", path=path)
        truth = np.array(json.loads(Path(truth_path).read_text()), dtype=bool)
        if truth.shape != (n,):
            raise InputError(f"expected {n} booleans, got {truth.shape}", path=truth_path)
    kind = "vf" if ("vertex-face" in str(path) or path.stem.endswith("vf")) else "ee"
    return QuerySet(kind, np.ascontiguousarray(points), truth, numerators, denominators)


def read_ply_vertices_faces(path) -> tuple[np.ndarray, np.ndarray]:
    """Vertices (n, 3) float64 and triangles (m, 3) int64 of a binary little-endian PLY."""
    import trimesh

    mesh = trimesh.load(Path(path), process=False, maintain_order=True)
    return np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.int64)


def belgrod_scenes(root) -> list[dict]:
    """The Belgrod 2023 scenes under ``root``: frames, edges and the ground-truth pairs.

    Returns
    -------
    list of dict
        Keys ``name``, ``vertices_t0``, ``vertices_t1`` (n, 3) float64, ``faces`` (m, 3) int64,
        ``edges`` (e, 2) int64, ``vf`` (K, 2) int64 (vertex, face) rows and ``vf_truth``
        (K,) bool, ``ee`` (L, 2) int64 (edge, edge) rows and ``ee_truth`` (L,) bool, and the
        query sets ``vf_queries`` and ``ee_queries``.
    """
    root = Path(root)
    scenes = []
    for scene in sorted(p for p in root.iterdir() if (p / "frames").is_dir()):
        frames = sorted((scene / "frames").glob("*.ply"), key=lambda p: int(p.stem))
        v0, faces = read_ply_vertices_faces(frames[0])
        v1, faces1 = read_ply_vertices_faces(frames[1])
        if not np.array_equal(faces, faces1):
            raise InputError("frames do not share connectivity", path=frames[1])
        edges = mesh_edges(faces)  # the order the Belgrod edge ids follow (igl::edges)
        step = frames[0].stem
        n_vertices, n_edges = len(v0), len(edges)
        record = {"name": scene.name, "vertices_t0": v0, "vertices_t1": v1, "faces": faces, "edges": edges}
        for kind in ("vf", "ee"):
            boxes = np.array(json.loads((scene / "boxes" / f"{step}{kind}.json").read_text()), dtype=np.int64)
            truth = np.array(json.loads((scene / "mma_bool" / f"{step}{kind}_mma_bool.json").read_text()), dtype=bool)
            if kind == "vf":
                pairs = np.stack([boxes[:, 0], boxes[:, 1] - n_vertices - n_edges], axis=1)
            else:
                pairs = boxes - n_vertices
            record[kind] = pairs
            record[f"{kind}_truth"] = truth
            record[f"{kind}_queries"] = read_queries(scene / "queries" / f"{step}{kind}.csv",
                                                     scene / "mma_bool" / f"{step}{kind}_mma_bool.json")
        scenes.append(record)
    return scenes


def packed_organs(n_organs=200, rings=10, segments=12, n_frames=5, *, growth=0.004, seed=0):
    """Closely packed, slowly growing ellipsoid organs: a stand-in for the ear's CCD workload.

    Organs sit on a two-row spiral around a vertical axis (like florets on a rachis), each
    an ellipsoid mesh of ``rings x segments`` vertices (poles repeated, degenerate
    triangles dropped), slightly uneven; every frame each organ swells by ``growth`` of
    its size, so neighbours, a few tenths of a unit apart at first, drift together (and
    eventually touch, for large ``growth`` or many frames).

    Parameters
    ----------
    n_organs, rings, segments, n_frames : int
    growth : float
        Relative growth per frame.
    seed : int

    Returns
    -------
    vertices : (n_frames, n, 3) float64
        ``n = n_organs * rings * segments``; consecutive frames are one CCD step.
    faces : (m, 3) int64
    groups : (n,) int64
        Organ of each vertex.
    """
    rng = np.random.default_rng(seed)
    theta, phi = np.meshgrid(np.linspace(0, np.pi, rings), np.linspace(0, 2 * np.pi, segments, endpoint=False),
                             indexing="ij")
    unit = np.stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)], -1).reshape(-1, 3)
    index = np.arange(rings * segments).reshape(rings, segments)
    quads = np.stack([index[:-1], np.roll(index[:-1], -1, 1), np.roll(index[1:], -1, 1), index[1:]],
                     -1).reshape(-1, 4)
    one = np.concatenate([quads[:, [0, 1, 2]], quads[:, [0, 2, 3]]])
    # poles: rings 0 and rings - 1 collapse to one point each; drop triangles with a repeated position
    remap = np.arange(rings * segments)
    remap[index[0]] = index[0, 0]
    remap[index[-1]] = index[-1, 0]
    one = remap[one]
    one = one[(one[:, 0] != one[:, 1]) & (one[:, 1] != one[:, 2]) & (one[:, 0] != one[:, 2])]
    angle = np.arange(n_organs) * np.pi + 0.35 * np.arange(n_organs)  # two rows, slowly twisting
    height = np.arange(n_organs) * 0.4
    radius = 1.05
    centres = np.stack([radius * np.cos(angle), radius * np.sin(angle), height], -1)
    semi = np.array([0.55, 0.42, 0.95]) * (1 + 0.03 * rng.standard_normal((n_organs, 3)))
    bumps = 1 + 0.01 * rng.standard_normal((n_organs, len(unit), 1))
    cos, sin = np.cos(angle), np.sin(angle)
    rotation = np.zeros((n_organs, 3, 3))
    rotation[:, 0, 0], rotation[:, 0, 1], rotation[:, 1, 0], rotation[:, 1, 1] = cos, -sin, sin, cos
    rotation[:, 2, 2] = 1.0
    tilt = np.radians(35.0)
    lean = np.array([[1, 0, 0], [0, np.cos(tilt), -np.sin(tilt)], [0, np.sin(tilt), np.cos(tilt)]])
    frames = []
    for t in range(n_frames):
        local = unit[None] * semi[:, None, :] * bumps * (1 + growth * t)
        shape = np.einsum("oij,jk,onk->oni", rotation, lean, local)
        frames.append((centres[:, None, :] + shape).reshape(-1, 3))
    faces = np.concatenate([one + i * len(unit) for i in range(n_organs)]).astype(np.int64)
    groups = np.repeat(np.arange(n_organs, dtype=np.int64), len(unit))
    return np.stack(frames), faces, groups
