"""Whole plants and plots: the stand (where every plant and culm is) and the culm's organs below the ear.

- :mod:`spica.canopy.config` the plot configuration (TOML, ``spica config --plot``);
- :mod:`spica.canopy.stand` the stand: plant positions and every culm's rank, lean, azimuth,
  heading offset, genotype and ear seed, written as ``plot.json``;
- :mod:`spica.canopy.blades` the leaf blades of every rank as Bezier surfaces, their senescence;
- :mod:`spica.canopy.culm` the culm's internodes, sheaths and peduncle per rank;
- :mod:`spica.canopy.culm_model` the culm as the ear's L-system model describes it (its culm modules).
"""

from spica.canopy.blades import DEFAULT_BLADES, BladeShape, Senescence, blade_mesh, blade_net, green_fraction
from spica.canopy.config import (Genotype, PlotConfig, default_plot_config_text, load_plot_config,
                                 plot_config_from_mapping)
from spica.canopy.culm import DEFAULT_CULM, CulmDimensions, culm_cylinders
from spica.canopy.culm_model import DEFAULT_MODEL_CULM, ModelCulm, read_culm
from spica.canopy.stand import Stand, build_stand, stand_json, write_stand

__all__ = ["BladeShape", "DEFAULT_BLADES", "Senescence", "blade_net", "blade_mesh", "green_fraction",
           "CulmDimensions", "DEFAULT_CULM", "culm_cylinders", "ModelCulm", "DEFAULT_MODEL_CULM", "read_culm", "Genotype", "PlotConfig", "default_plot_config_text",
           "load_plot_config", "plot_config_from_mapping", "Stand", "build_stand", "stand_json", "write_stand"]
