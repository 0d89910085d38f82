"""The ear's organs: what the L-system draws and how each organ's mesh is built (pipeline stages 2-4).

- :mod:`spica.organs.architecture` derives the L-system and reads the turtle's organ instances into
  :class:`EarArchitecture` (types, attachments, ranks, fertility);
- :mod:`spica.organs.geometry` builds the organ templates (Bezier surfaces and generalized cylinders,
  re-polygonized once) and places every organ at every frame;
- :mod:`spica.organs.nod` turns the ripening ear at the peduncle top.
"""

from spica.organs.architecture import CYLINDER_ORGANS, SURFACE_ORGANS, EarArchitecture, default_lsystem_path, derive_ear
from spica.organs.geometry import OrganGeometry, OrganTemplates, organ_geometry, organ_templates
from spica.organs.nod import EarNod, ear_nod, nod_angles, nod_ear

__all__ = ["SURFACE_ORGANS", "CYLINDER_ORGANS", "EarArchitecture", "default_lsystem_path", "derive_ear",
           "OrganTemplates", "OrganGeometry", "organ_templates", "organ_geometry", "nod_angles", "nod_ear", "ear_nod", "EarNod"]
