"""The picture: shading of the rasterized scene with a sun and a sky.

:func:`shade` colours every pixel from the same :class:`~spica.images.labels.Raster` the labels
come from, so the picture and its labels agree on every pixel (issue 28 trains on both). An
organ's colour is its stage colour of ``ear_frames.npz`` (linear RGB), lit by a sun (Lambert)
and a uniform sky (the cosine-weighted sky a surface sees, ``(1 + n_z) / 2``), with smooth
normals (interpolated vertex normals, turned to the camera: organs are thin two-sided
surfaces). Soil is the PROSAIL default dry soil with a fine, position-seeded mottle; pixels
that hit nothing show the sky, or the dark backdrop of a close-up. No cast shadows yet.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from spica.images.camera import Camera
from spica.images.labels import SOIL, Raster, Scene
from spica.outputs.gltf import vertex_normals
from spica.outputs.renders import linear_to_srgb

__all__ = ["Lighting", "DEFAULT_LIGHTING", "CLOSEUP_LIGHTING", "OVERCAST_LIGHTING", "SOIL_REFLECTANCE", "mottle", "shade",
           "to_srgb8"]

#: linear RGB of dry soil: the PROSAIL default dry-soil reflectance at 670, 550 and 450 nm
#: (Jacquemoud et al. 2009, Remote Sens. Environ. 113:S56; the soil spectrum of the prosail package)
SOIL_REFLECTANCE = (0.32, 0.26, 0.22)


@dataclass(frozen=True)
class Lighting:
    """A sun and a sky.

    Attributes
    ----------
    sun_elevation, sun_azimuth : float
        Degrees; azimuth counter-clockwise from world +x.
    sun, sky : float
        Irradiance of the sun on a surface facing it and of the whole sky on a surface facing
        up, in units of the organ colour (1: a white surface facing the sun shows white).
    background : (3,) tuple of float
        Linear RGB of pixels that hit nothing.
    overcast : bool
        The sky's radiance follows the CIE standard overcast sky (three times brighter at the
        zenith than at the horizon; Moon & Spencer 1942) instead of a uniform sky; the photoreal
        engine draws it, the preview's sky term is the same irradiance on a surface facing up.
    """

    sun_elevation: float = 55.0
    sun_azimuth: float = 135.0
    sun: float = 0.9
    sky: float = 0.45
    background: tuple[float, float, float] = (0.50, 0.65, 0.90)
    overcast: bool = False

    @property
    def sun_direction(self) -> np.ndarray:
        """(3,) unit vector towards the sun."""
        elevation, azimuth = np.radians(self.sun_elevation), np.radians(self.sun_azimuth)
        return np.array([np.cos(elevation) * np.cos(azimuth), np.cos(elevation) * np.sin(azimuth), np.sin(elevation)])


#: daylight over a field
DEFAULT_LIGHTING = Lighting()
#: a lab close-up: a high light, little ambient, a black cloth behind the spike
CLOSEUP_LIGHTING = Lighting(sun_elevation=60.0, sun_azimuth=-60.0, sun=0.9, sky=0.35, background=(0.005, 0.005, 0.005))
#: an overcast day: no direct sun, the sky bringing what sun and sky bring on a horizontal surface
#: under :data:`DEFAULT_LIGHTING` (0.9 sin 55 deg + 0.45), a grey sky behind
OVERCAST_LIGHTING = Lighting(sun=0.0, sky=1.19, background=(0.55, 0.57, 0.60), overcast=True)


def _cell_noise(cells: np.ndarray) -> np.ndarray:
    """(n,) values in [0, 1]: a hash of integer cells (n, 2)."""
    key = (cells[:, 0] * 73856093) ^ (cells[:, 1] * 19349663)
    key = (key ^ (key >> 13)) * 1274126177
    return ((key >> 7) & 1023) / 1023.0


def mottle(points: np.ndarray, cells: tuple[float, ...] = (0.012, 0.003)) -> np.ndarray:
    """(n,) factors in [0.8, 1.2]: smooth value noise of world x, y (bilinear between hashed cell
    corners), a coarse and a fine scale of ``cells`` metres averaged; a function of the position
    alone, so every camera sees the same soil."""
    total = np.zeros(len(points))
    for cell in cells:
        scaled = points[:, :2] / cell
        corner = np.floor(scaled).astype(np.int64)
        fx, fy = (scaled - corner).T
        fx, fy = fx * fx * (3 - 2 * fx), fy * fy * (3 - 2 * fy)  # smoothstep: no creases at the cell edges
        value = ((1 - fx) * (1 - fy) * _cell_noise(corner) + fx * (1 - fy) * _cell_noise(corner + [1, 0])
                 + (1 - fx) * fy * _cell_noise(corner + [0, 1]) + fx * fy * _cell_noise(corner + [1, 1]))
        total += value / len(cells)
    return 0.8 + 0.4 * total


def shade(raster: Raster, scene: Scene, organ_colour: np.ndarray, camera: Camera,
          lighting: Lighting = DEFAULT_LIGHTING, *, soil: tuple[float, float, float] = SOIL_REFLECTANCE) -> np.ndarray:
    """Linear RGB of every pixel.

    Parameters
    ----------
    raster : Raster
        :func:`~spica.images.labels.rasterize` of ``scene`` with ``camera``.
    scene : Scene
    organ_colour : (k, 3) float
        Linear RGB of every organ at the frame shown.
    camera : Camera
    lighting : Lighting
    soil : (3,) float, default: :data:`SOIL_REFLECTANCE`
        Linear RGB of the soil (before its mottle).

    Returns
    -------
    (H, W, 3) float64
        Linear RGB, not clipped.
    """
    height, width = raster.face.shape
    image = np.empty((height, width, 3))
    image[:] = lighting.background
    rows, columns = np.nonzero(raster.hit)
    if not rows.size:
        return image
    face = raster.face[rows, columns]
    corners = scene.faces[face]
    weights = raster.barycentric[rows, columns]
    points = np.einsum("nk,nkd->nd", weights, scene.vertices[corners])
    normals = vertex_normals(scene.vertices, scene.faces).astype(np.float64)
    normal = np.einsum("nk,nkd->nd", weights, normals[corners])
    normal /= np.maximum(np.linalg.norm(normal, axis=1, keepdims=True), 1e-12)
    towards_camera = camera.position - points
    normal *= np.where(np.einsum("nd,nd->n", normal, towards_camera) < 0, -1.0, 1.0)[:, None]
    irradiance = (lighting.sun * np.clip(normal @ lighting.sun_direction, 0.0, None)
                  + lighting.sky * 0.5 * (1.0 + normal[:, 2]))
    organ = scene.face_organ[face]
    colour = np.where((organ == SOIL)[:, None], np.asarray(soil, dtype=np.float64) * mottle(points)[:, None],
                      np.asarray(organ_colour, dtype=np.float64)[np.maximum(organ, 0)])
    image[rows, columns] = colour * irradiance[:, None]
    return image


def to_srgb8(linear: np.ndarray) -> np.ndarray:
    """(H, W, 3) uint8 sRGB of linear RGB (clipped to [0, 1])."""
    return np.round(255.0 * linear_to_srgb(linear)).astype(np.uint8)
