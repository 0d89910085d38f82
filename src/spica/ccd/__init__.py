"""Continuous collision detection: conservative narrow phase, hashed-grid broad phase, checks."""

from spica.ccd.narrow_phase import edge_edge_ccd, vertex_face_ccd

__all__ = ["vertex_face_ccd", "edge_edge_ccd"]
