"""Re-polygonization (paper section 2.3) and mesh quality."""

from spica.meshing.quality import MeshQuality, boundary_loops, mesh_quality
from spica.meshing.repolygonization import ParameterMesh, repolygonize, row_positions

__all__ = ["ParameterMesh", "repolygonize", "row_positions", "MeshQuality", "mesh_quality", "boundary_loops"]
