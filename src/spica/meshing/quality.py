"""Mesh quality report: counts, 3D triangle angles, edge-length spread, boundary loops."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

__all__ = ["MeshQuality", "mesh_quality", "triangle_angles", "unique_edges", "boundary_loops"]


def triangle_angles(vertices: NDArray[np.float64], faces: NDArray[np.int64]) -> NDArray[np.float64]:
    """Interior angles in degrees, (m, 3): angle at each corner of each triangle."""
    tri = np.asarray(vertices, dtype=np.float64)[faces]
    angles = np.zeros((len(faces), 3))
    for corner in range(3):
        a = tri[:, (corner + 1) % 3] - tri[:, corner]
        b = tri[:, (corner + 2) % 3] - tri[:, corner]
        # atan2 of |a x b| and a . b is accurate for tiny and near-180 degree angles alike
        angles[:, corner] = np.degrees(np.arctan2(np.linalg.norm(np.cross(a, b), axis=1), np.einsum("ij,ij->i", a, b)))
    return angles


def unique_edges(faces: NDArray[np.int64]) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """Undirected edges (e, 2) sorted (min, max), and how many faces use each, (e,)."""
    edges = np.sort(np.concatenate([faces[:, [0, 1]], faces[:, [1, 2]], faces[:, [2, 0]]]), axis=1)
    unique, counts = np.unique(edges, axis=0, return_counts=True)
    return unique, counts


def boundary_loops(faces: NDArray[np.int64]) -> list[NDArray[np.int64]]:
    """Closed chains of boundary edges (edges used by one face), each as vertex indices in order."""
    faces = np.asarray(faces, dtype=np.int64)
    edges, counts = unique_edges(faces)
    boundary = edges[counts == 1]
    neighbours: dict[int, list[int]] = {}
    for a, b in boundary:
        neighbours.setdefault(int(a), []).append(int(b))
        neighbours.setdefault(int(b), []).append(int(a))
    loops, visited = [], set()
    for start in sorted(neighbours):
        if start in visited:
            continue
        loop, previous, current = [start], None, start
        visited.add(start)
        while True:
            candidates = [v for v in neighbours[current] if v != previous and v not in visited]
            if not candidates:
                break
            previous, current = current, candidates[0]
            visited.add(current)
            loop.append(current)
        loops.append(np.array(loop, dtype=np.int64))
    return loops


@dataclass(frozen=True)
class MeshQuality:
    """Quality figures of a triangle mesh (angles in degrees, lengths in mesh units)."""

    n_vertices: int
    n_triangles: int
    min_angle: float
    median_min_angle: float
    max_angle: float
    edge_length_min: float
    edge_length_median: float
    edge_length_max: float
    boundary_loops: int
    nonmanifold_edges: int
    degenerate_triangles: int

    @property
    def edge_length_ratio(self) -> float:
        """Longest over shortest edge."""
        return self.edge_length_max / self.edge_length_min if self.edge_length_min > 0 else float("inf")

    def format(self) -> str:
        """A short human-readable report."""
        return "\n".join([
            f"vertices           {self.n_vertices}",
            f"triangles          {self.n_triangles}",
            f"min angle          {self.min_angle:.2f} deg",
            f"median min angle   {self.median_min_angle:.2f} deg",
            f"max angle          {self.max_angle:.2f} deg",
            f"edge length        min {self.edge_length_min:.4g}  median {self.edge_length_median:.4g}  "
            f"max {self.edge_length_max:.4g}  (max/min {self.edge_length_ratio:.2f})",
            f"boundary loops     {self.boundary_loops}",
            f"non-manifold edges {self.nonmanifold_edges}",
            f"degenerate tris    {self.degenerate_triangles}",
        ])


def mesh_quality(vertices: NDArray[np.float64], faces: NDArray[np.int64]) -> MeshQuality:
    """Measure a mesh.

    Parameters
    ----------
    vertices : (n, 3) float64
    faces : (m, 3) int64
    """
    vertices = np.asarray(vertices, dtype=np.float64)
    faces = np.asarray(faces, dtype=np.int64)
    angles = triangle_angles(vertices, faces)
    edges, counts = unique_edges(faces)
    lengths = np.linalg.norm(vertices[edges[:, 0]] - vertices[edges[:, 1]], axis=1)
    tri = vertices[faces]
    areas = 0.5 * np.linalg.norm(np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]), axis=1)
    scale = np.median(lengths) ** 2 if len(lengths) else 1.0
    return MeshQuality(
        n_vertices=int(len(np.unique(faces))),
        n_triangles=int(len(faces)),
        min_angle=float(angles.min()),
        median_min_angle=float(np.median(angles.min(axis=1))),
        max_angle=float(angles.max()),
        edge_length_min=float(lengths.min()),
        edge_length_median=float(np.median(lengths)),
        edge_length_max=float(lengths.max()),
        boundary_loops=len(boundary_loops(faces)),
        nonmanifold_edges=int(np.sum(counts > 2)),
        degenerate_triangles=int(np.sum(areas <= 1e-12 * scale)),
    )
