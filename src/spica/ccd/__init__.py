"""Continuous collision detection: conservative narrow phase, hashed-grid broad phase.

- :func:`vertex_face_ccd`, :func:`edge_edge_ccd`: vectorised conservative narrow phase.
- :func:`find_collisions`: broad + narrow phase over a whole mesh for one step;
  :class:`CollisionDetector` keeps topology and the time-stamped hash table across steps.
- :func:`triangle_pairs_intersect`: static triangle-triangle test (independent of the CCD);
  :func:`intersecting_groups`: which groups (organs) of a mesh intersect, by the same test.
- :mod:`spica.ccd.check`: ``spica check`` on an ``ear_frames.npz``.
"""

from spica.ccd.broad_phase import HashGrid
from spica.ccd.detection import (CollisionDetector, CollisionResult, GroupCollisions, find_collisions,
                                 mesh_edges)
from spica.ccd.intersections import (gjk_separated, intersecting_groups, intersecting_triangle_pairs,
                                     triangle_pairs_intersect)
from spica.ccd.narrow_phase import edge_edge_ccd, vertex_face_ccd

__all__ = ["vertex_face_ccd", "edge_edge_ccd", "find_collisions", "CollisionDetector", "CollisionResult",
           "GroupCollisions", "HashGrid", "mesh_edges", "triangle_pairs_intersect", "intersecting_triangle_pairs",
           "intersecting_groups", "gjk_separated"]
