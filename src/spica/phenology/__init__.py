"""Phenology: thermal time, Zadoks stages, per-floret clocks, grain filling, colour and the frame schedule."""

from spica.phenology.colour import organ_colour, senescence
from spica.phenology.filling import (beta_mass, beta_max_rate, beta_rate, grain_dimension, grain_dimensions,
                                     grain_mass, grain_volume)
from spica.phenology.florets import floret_anthesis, spikelet_position
from spica.phenology.frames import (FILLED_POSE_TIME, HEADING_POSE_TIME, FrameSchedule, OrganDevelopment, frame_schedule,
                                    grain_size_factor, organ_development)
from spica.phenology.parameters import DevelopmentParameters
from spica.phenology.stages import STAGE_CODES, milestones, stage_name, thermal_time_of_stage, zadoks
from spica.phenology.thermal_time import (ThermalClock, Weather, constant_temperature_clock, daily_thermal_time,
                                          parse_weather, read_weather, weather_clock)

__all__ = ["DevelopmentParameters", "Weather", "ThermalClock", "read_weather", "parse_weather",
           "daily_thermal_time", "weather_clock", "constant_temperature_clock", "STAGE_CODES", "milestones",
           "zadoks", "thermal_time_of_stage", "stage_name", "floret_anthesis", "spikelet_position", "beta_mass",
           "beta_rate", "beta_max_rate", "grain_mass", "grain_dimension", "grain_dimensions", "grain_volume",
           "senescence", "organ_colour", "FILLED_POSE_TIME", "HEADING_POSE_TIME", "FrameSchedule", "OrganDevelopment",
           "frame_schedule", "grain_size_factor", "organ_development"]
