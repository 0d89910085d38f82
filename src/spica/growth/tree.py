"""Control trees: which control point hangs from which during key-pose interpolation.

The paper interpolates every open control polyline of a net from base to tip (Xue et al. 2018,
section 2.4): segment lengths linearly, segment directions spherically relative to a
rotation-minimizing frame carried along the polyline. A :class:`ControlTree` generalises the
polyline to a tree over the *unique* control points of a net, so that points shared by several
patches (the welded seams of the Table 1 grain hull) are interpolated once and stay identical.

Every tree has a virtual root, node 0: the centroid of its ``base_nodes`` (the contact region,
e.g. the open base ring of the hull or the base points of the polylines). The base nodes hang from
the root by "spokes"; every other node hangs from one parent. Edges run from base to tip. One root
per net makes the net one body: its rotation between key poses is fitted once, over all edges,
so the polylines of a net (or the patches of a surface) turn together.

Two layouts are built in:

- :func:`polyline_tree` for a net ``(p, q)``: polyline ``a`` is the chain
  root -> (a, 0) -> (a, 1) -> ... -> (a, q-1); the base points (a, 0) are the base nodes.
- :func:`patch_tree` for a multi-patch surface ``(P, p, q)``: control points that coincide exactly
  in every key pose are welded into one node; patch sides not shared with another patch form the
  open boundary, whose nodes are the base nodes. When every patch has exactly one corner off the
  open boundary (its tip corner, as in Table 1: three corners on the base ring, one at the tip),
  every other point hangs from its diagonal neighbour one step away from the tip corner, i.e. the
  edges run along the patch diagonals from the base ring up to the tip ("meridians"); a point on
  a seam takes its parent from the first patch (in patch order) that contains it. Other layouts
  fall back to a breadth-first tree over the control grid, grown from the open boundary.
  A single patch is a polyline net (its rows are the polylines, columns run base -> tip).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np
from numpy.typing import ArrayLike, NDArray

from spica.errors import TopologyError

__all__ = ["ControlTree", "polyline_tree", "patch_tree"]


@dataclass(frozen=True, eq=False)
class ControlTree:
    """A tree over the unique control points of a net layout.

    Parameters
    ----------
    node_of : (*layout) int64
        The node (1 .. n_nodes - 1) of every control point of the layout, e.g. ``(P, p, q)``.
    parents : (n_nodes,) int64
        Parent of every node; ``parents[0] == -1`` (the virtual root), ``parents[i] < i``.
    base_nodes : (B,) int64
        Nodes whose centroid is the virtual root; each has the root as parent.
    """

    node_of: NDArray[np.int64]
    parents: NDArray[np.int64]
    base_nodes: NDArray[np.int64]

    def __post_init__(self) -> None:
        node_of = np.array(self.node_of, dtype=np.int64)
        parents = np.array(self.parents, dtype=np.int64).reshape(-1)
        base = np.array(self.base_nodes, dtype=np.int64).reshape(-1)
        n = len(parents)
        if n < 2 or parents[0] != -1 or np.any(parents[1:] < 0) or np.any(parents[1:] >= np.arange(1, n)):
            raise TopologyError("parents must start with -1 and point to earlier nodes", parameter="parents")
        if node_of.size == 0 or node_of.min() < 1 or node_of.max() >= n or len(np.unique(node_of)) != n - 1:
            raise TopologyError("node_of must use every node 1 .. n_nodes - 1", parameter="node_of")
        if len(base) == 0 or np.any(parents[base] != 0) or set(base.tolist()) != set(np.flatnonzero(parents == 0)):
            raise TopologyError("base_nodes must be exactly the children of the root", parameter="base_nodes")
        for name, value in (("node_of", node_of), ("parents", parents), ("base_nodes", base)):
            value.flags.writeable = False
            object.__setattr__(self, name, value)

    @property
    def n_nodes(self) -> int:
        """Number of nodes including the virtual root."""
        return len(self.parents)

    @property
    def layout(self) -> tuple[int, ...]:
        """Shape of the control-point layout, e.g. ``(P, p, q)``."""
        return self.node_of.shape

    @cached_property
    def depth(self) -> NDArray[np.int64]:
        """(n_nodes,) number of edges from the root."""
        depth = np.zeros(self.n_nodes, dtype=np.int64)
        for node in range(1, self.n_nodes):
            depth[node] = depth[self.parents[node]] + 1
        return depth

    @cached_property
    def levels(self) -> tuple[NDArray[np.int64], ...]:
        """Nodes grouped by depth 1, 2, ...: every level depends only on earlier ones."""
        return tuple(np.flatnonzero(self.depth == d) for d in range(1, int(self.depth.max()) + 1))

    @cached_property
    def representative(self) -> NDArray[np.int64]:
        """(n_nodes,) flat layout index of the first control point of each node (-1 for the root)."""
        flat = self.node_of.reshape(-1)
        first = np.full(self.n_nodes, -1, dtype=np.int64)
        order = np.arange(len(flat))[::-1]
        first[flat[order]] = order
        return first

    def describe(self, node: int) -> str:
        """Human-readable place of a node, e.g. 'patch 0, row 3, column 0' or 'the base centre'."""
        if node == 0:
            return "the base centre"
        index = np.unravel_index(int(self.representative[node]), self.layout)
        names = ("patch", "row", "column") if len(index) == 3 else ("polyline", "point")
        return ", ".join(f"{name} {int(i)}" for name, i in zip(names[-len(index):], index))

    def gather(self, nets: ArrayLike) -> NDArray[np.float64]:
        """Node positions of key poses: the root is the centroid of the base nodes.

        Parameters
        ----------
        nets : (K, *layout, 3) float64

        Returns
        -------
        (K, n_nodes, 3) float64

        Raises
        ------
        TopologyError
            If two control points welded into one node differ in some pose.
        """
        nets = np.asarray(nets, dtype=np.float64)
        flat = nets.reshape(nets.shape[0], -1, 3)
        points = np.empty((nets.shape[0], self.n_nodes, 3))
        points[:, 1:] = flat[:, self.representative[1:]]
        mismatch = np.any(flat != points[:, self.node_of.reshape(-1)], axis=-1)
        if np.any(mismatch):
            pose, index = (int(v[0]) for v in np.nonzero(mismatch))
            node = int(self.node_of.reshape(-1)[index])
            where = np.unravel_index(index, self.layout)
            raise TopologyError(
                f"control point {tuple(int(i) for i in where)} is welded to {self.describe(node)} "
                f"but differs from it in key pose {pose}", parameter="nets")
        points[:, 0] = points[:, self.base_nodes].mean(axis=1)
        return points

    def scatter(self, points: NDArray[np.float64]) -> NDArray[np.float64]:
        """Control nets ``(..., *layout, 3)`` from node positions ``(..., n_nodes, 3)``."""
        return points[..., self.node_of, :]


def _renumbered(node_of: NDArray[np.int64], parents: NDArray[np.int64], base: set[int]) -> ControlTree:
    """A ControlTree from arbitrary node labels 1..n-1 with parents (0 = root), ordered by depth."""
    n = len(parents)
    depth = np.full(n, -1, dtype=np.int64)
    depth[0] = 0
    for start in range(1, n):
        chain, node = [], start
        while depth[node] < 0:
            chain.append(node)
            node = parents[node]
            if len(chain) > n:
                raise TopologyError("the parent links form a cycle", parameter="parents")
        for offset, member in enumerate(reversed(chain), start=1):
            depth[member] = depth[node] + offset
    order = np.lexsort((np.arange(n), depth))  # root first, then by depth, stable
    new_label = np.empty(n, dtype=np.int64)
    new_label[order] = np.arange(n)
    new_parents = np.full(n, -1, dtype=np.int64)
    new_parents[new_label[1:]] = new_label[parents[1:]]
    return ControlTree(new_label[node_of], new_parents, np.sort(new_label[sorted(base)]))


def polyline_tree(n_polylines: int, n_points: int) -> ControlTree:
    """The tree of a net of ``n_polylines`` open polylines of ``n_points`` points each.

    Returns
    -------
    ControlTree
        Layout ``(n_polylines, n_points)``; polyline a is root -> (a, 0) -> ... -> (a, n_points-1).
    """
    if n_polylines < 1 or n_points < 2:
        raise TopologyError(f"needs at least 1 polyline of 2 points, got ({n_polylines}, {n_points})",
                            parameter="nets")
    node_of = 1 + np.arange(n_polylines * n_points, dtype=np.int64).reshape(n_polylines, n_points)
    parents = np.zeros(1 + node_of.size, dtype=np.int64)
    parents[0] = -1
    parents[node_of[:, 1:]] = node_of[:, :-1]
    return ControlTree(node_of, parents, node_of[:, 0])


def _sides(p: int, q: int) -> tuple[tuple[tuple[int, int], ...], ...]:
    return (tuple((0, j) for j in range(q)), tuple((p - 1, j) for j in range(q)),
            tuple((i, 0) for i in range(p)), tuple((i, q - 1) for i in range(p)))


def _diagonal_parents(node_of: NDArray[np.int64], base: set[int], parents: NDArray[np.int64]):
    """Parents along the patch diagonals away from each patch's single tip corner, or None."""
    n_patches, p, q = node_of.shape
    corners = ((0, 0), (0, q - 1), (p - 1, 0), (p - 1, q - 1))
    for k in range(n_patches):
        tips = [c for c in corners if int(node_of[k][c]) not in base]
        if len(tips) != 1:
            return None
        step_i = 1 if tips[0][0] == p - 1 else -1
        step_j = 1 if tips[0][1] == q - 1 else -1
        for i in range(p):
            for j in range(q):
                node = int(node_of[k, i, j])
                if parents[node] != -2:
                    continue
                parent_i, parent_j = i - step_i, j - step_j
                if not (0 <= parent_i < p and 0 <= parent_j < q):
                    return None
                parents[node] = node_of[k, parent_i, parent_j]
    return parents


def patch_tree(patches: ArrayLike) -> ControlTree:
    """The welded tree of a multi-patch surface (see the module notes for the rule).

    Parameters
    ----------
    patches : (K, P, p, q, 3) or (P, p, q, 3) float64
        The key poses (control points are welded only where they coincide in every pose).

    Returns
    -------
    ControlTree
        Layout ``(P, p, q)``.
    """
    patches = np.asarray(patches, dtype=np.float64)
    if patches.ndim == 4:
        patches = patches[None]
    if (patches.ndim != 5 or patches.shape[-1] != 3 or patches.shape[3] < 2
            or (patches.shape[1] > 1 and patches.shape[2] < 2)):
        raise TopologyError(f"patches must have shape (K, P, p, q, 3) with q >= 2 (and p >= 2 for several "
                            f"patches), got {patches.shape}", parameter="patches")
    n_poses, n_patches, p, q, _ = patches.shape
    if n_patches == 1:
        line = polyline_tree(p, q)
        return ControlTree(line.node_of[None], line.parents, line.base_nodes)

    # weld exactly coincident points (in every pose) into nodes numbered by first occurrence
    rows = np.ascontiguousarray(np.moveaxis(patches, 0, -2).reshape(n_patches * p * q, n_poses * 3))
    _, first, inverse = np.unique(rows, axis=0, return_index=True, return_inverse=True)
    rank = np.empty(len(first), dtype=np.int64)
    rank[np.argsort(first)] = np.arange(len(first))
    node_of = 1 + rank[inverse.reshape(-1)].reshape(n_patches, p, q)
    n = 1 + len(first)

    side_nodes = [[tuple(int(node_of[k][c]) for c in side) for side in _sides(p, q)] for k in range(n_patches)]
    counts: dict[frozenset, int] = {}
    for k in range(n_patches):
        for nodes in side_nodes[k]:
            key = frozenset([nodes, nodes[::-1]])
            counts[key] = counts.get(key, 0) + 1
    base: set[int] = set()
    for k in range(n_patches):
        for nodes in side_nodes[k]:
            if counts[frozenset([nodes, nodes[::-1]])] == 1:
                base.update(nodes)
    if not base:
        # closed surface: grow from the point nearest the contact point (origin)
        base = {int(node_of.reshape(-1)[np.argmin(np.linalg.norm(patches[0].reshape(-1, 3), axis=1))])}

    parents = np.full(n, -2, dtype=np.int64)
    parents[0] = -1
    parents[sorted(base)] = 0
    diagonal_parents = _diagonal_parents(node_of, base, parents.copy())
    if diagonal_parents is not None:
        try:
            return _renumbered(node_of, diagonal_parents, base)
        except TopologyError:
            pass
    # breadth-first fallback over the 4-neighbour control grid
    neighbours: list[set[int]] = [set() for _ in range(n)]
    for k in range(n_patches):
        for i in range(p):
            for j in range(q):
                for di, dj in ((1, 0), (0, 1)):
                    if i + di < p and j + dj < q:
                        a, b = int(node_of[k, i, j]), int(node_of[k, i + di, j + dj])
                        if a != b:
                            neighbours[a].add(b)
                            neighbours[b].add(a)
    parents[:] = -2
    parents[0] = -1
    frontier = sorted(base)
    parents[frontier] = 0
    while frontier:
        following = []
        for node in frontier:
            for other in sorted(neighbours[node]):
                if parents[other] == -2:
                    parents[other] = node
                    following.append(other)
        frontier = following
    if np.any(parents == -2):
        raise TopologyError("the patches do not form one connected surface", parameter="patches")
    return _renumbered(node_of, parents, base)
