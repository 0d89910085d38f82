"""Growth: key poses of organ templates and their rotation-minimizing interpolation."""

from spica.growth.interpolate import (DEFAULT_MAX_TURN_DEGREES, Interpolator, interpolate_control_net,
                                      interpolate_patches)
from spica.growth.keyposes import (BUILTIN_ORGANS, KeyPoses, builtin_key_poses, cylinder_key_poses,
                                   floret_key_poses, glume_key_poses, key_poses_from_surface_files, leaf_key_poses)
from spica.growth.tree import ControlTree, patch_tree, polyline_tree

__all__ = ["interpolate_control_net", "interpolate_patches", "Interpolator", "ControlTree", "polyline_tree",
           "patch_tree", "DEFAULT_MAX_TURN_DEGREES", "KeyPoses", "BUILTIN_ORGANS", "builtin_key_poses",
           "floret_key_poses", "glume_key_poses", "leaf_key_poses", "cylinder_key_poses",
           "key_poses_from_surface_files"]
