"""Pinhole cameras for synthetic images, in the OpenCV convention and in metres.

A :class:`Camera` is an intrinsic matrix ``K`` (3 x 3, pixels), a pose ``world_to_camera``
(4 x 4, rigid, metres) and an image size. The camera frame is OpenCV's: x to the right of the
image, y down, z forward (out of the lens); a point ``X`` of the world projects to pixel
``(u, v)`` by ``[u v 1]^T ~ K (R X + t)``. Pixel ``(i, j)`` (column, row) has its centre at
``u = i, v = j``, so ``cx = (width - 1) / 2`` centres the principal point.

The world is spica's own frame in metres: the coordinates of ``ear_frames.npz`` times 0.001,
+z up. Presets frame a scene described by its bounds (:class:`SceneBounds`); a plot will pass
its own bounds, an ear the bounds of its frame.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from os import PathLike
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np

from spica.atomic import write_atomic
from spica.errors import InputError, did_you_mean

__all__ = ["Camera", "SceneBounds", "PRESETS", "GWHD_SUBDATASETS", "GWHD_HEIGHT", "GWHD_GSD", "GWHD_SIZE", "UAV_HEIGHT",
           "UAV_GSD", "OBLIQUE_TILT", "OBLIQUE_DISTANCE", "SIDE_DISTANCE", "CLOSEUP_FILL", "look_at", "preset_camera",
           "camera_from_mapping", "load_camera", "cameras_document", "write_cameras_json", "EAR_WORLD", "PLOT_WORLD"]

#: names of the camera presets
PRESETS = ("gwhd", "uav", "oblique", "side", "closeup")

#: GWHD 2020 sub-datasets (David et al. 2020, Plant Phenomics 2020:3521852, Table 2):
#: name, camera-to-ground distance range (m), ground sampling distance range (mm/pixel)
GWHD_SUBDATASETS = (
    ("UTokyo_1", (1.8, 1.8), (0.43, 0.43)),
    ("UTokyo_2", (1.7, 1.7), (0.6, 0.6)),
    ("Arvalis_1", (2.9, 2.9), (0.10, 0.16)),
    ("Arvalis_2", (1.8, 1.8), (0.56, 0.56)),
    ("USask_1", (2.0, 2.0), (0.45, 0.45)),
    ("RRes_1", (3.0, 3.5), (0.33, 0.385)),
    ("ETHZ_1", (3.0, 3.0), (0.55, 0.55)),
    ("NAU_1", (2.0, 2.0), (0.21, 0.21)),
    ("UQ_1", (2.0, 2.0), (0.2, 0.2)),
)
#: the nominal GWHD camera: USask_1's 2 m above the ground (m) ...
GWHD_HEIGHT = 2.0
#: ... and 0.45 mm/pixel (in m/pixel) ...
GWHD_GSD = 0.45e-3
#: ... on the 1024 x 1024 tiles of the dataset (width, height)
GWHD_SIZE = (1024, 1024)
#: UAV camera height (m): a setting of this project (no published altitude of the UAV wheat-head
#: datasets was retrieved); an ear covers a few dozen pixels
UAV_HEIGHT = 10.0
#: UAV ground sampling distance (m/pixel), a setting of this project
UAV_GSD = 2.0e-3
#: tilt of the oblique view from the vertical (degrees)
OBLIQUE_TILT = 45.0
#: distance of the oblique camera to the target (m)
OBLIQUE_DISTANCE = 1.5
#: side view: horizontal, from this distance (m), lens as the GWHD camera's
SIDE_DISTANCE = 1.0
#: close-up: the spike fills this fraction of the image's width or height
CLOSEUP_FILL = 0.9

@dataclass(frozen=True, eq=False)
class Camera:
    """A pinhole camera.

    Attributes
    ----------
    K : (3, 3) float64
        Intrinsics in pixels: ``[[fx, 0, cx], [0, fy, cy], [0, 0, 1]]``.
    world_to_camera : (4, 4) float64
        Rigid transform from the world (metres, +z up) to the camera frame (x right, y down,
        z forward).
    width, height : int
        Image size in pixels.
    name : str
        Preset name or file the camera came from.
    """

    K: np.ndarray
    world_to_camera: np.ndarray
    width: int
    height: int
    name: str = "camera"

    def __post_init__(self) -> None:
        K = np.array(self.K, dtype=np.float64)
        pose = np.array(self.world_to_camera, dtype=np.float64)
        if K.shape != (3, 3) or pose.shape != (4, 4):
            raise ValueError(f"expected K (3, 3) and world_to_camera (4, 4), got {K.shape} and {pose.shape}")
        K.flags.writeable = False
        pose.flags.writeable = False
        object.__setattr__(self, "K", K)
        object.__setattr__(self, "world_to_camera", pose)

    @property
    def size(self) -> tuple[int, int]:
        """(width, height) in pixels."""
        return self.width, self.height

    @property
    def position(self) -> np.ndarray:
        """(3,) float64: the centre of projection in the world."""
        rotation, translation = self.world_to_camera[:3, :3], self.world_to_camera[:3, 3]
        return -rotation.T @ translation

    def to_camera(self, points: np.ndarray) -> np.ndarray:
        """(n, 3) world points (m) -> (n, 3) camera-frame points (m)."""
        points = np.asarray(points, dtype=np.float64)
        return points @ self.world_to_camera[:3, :3].T + self.world_to_camera[:3, 3]

    def project(self, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Pixel coordinates and depth of world points.

        Parameters
        ----------
        points : (n, 3) float
            World points in metres.

        Returns
        -------
        pixels : (n, 2) float64
            ``(u, v)``: column and row, pixel centres at integers.
        depth : (n,) float64
            Camera-frame z in metres (positive in front of the camera).
        """
        camera = self.to_camera(points)
        depth = camera[:, 2]
        with np.errstate(divide="ignore", invalid="ignore"):
            homogeneous = camera @ self.K.T
            pixels = homogeneous[:, :2] / depth[:, None]
        return pixels, depth

    def may_see(self, lower: Sequence[float], upper: Sequence[float]) -> bool:
        """Whether a point of the world box ``lower``, ``upper`` (3,) (m) can show at a pixel centre.

        False only when the box lies wholly behind the camera or wholly beyond one side of the
        image, with a pixel to spare: the box then holds nothing any rasterizer of this camera draws.
        Each of those regions is a half-space of the camera frame (for z > 0, ``u >= -1`` is
        ``K[0] . p + z >= 0``), so the box is beyond one when its eight corners are.
        """
        corners = np.array([[(lower, upper)[i >> k & 1][k] for k in range(3)] for i in range(8)], dtype=np.float64)
        points = self.to_camera(corners)  # (8, 3)
        u, v, z = points @ self.K[0], points @ self.K[1], points[:, 2]
        beyond = (z < 0.0, u + z < 0.0, self.width * z - u < 0.0, v + z < 0.0, self.height * z - v < 0.0)
        return not any(side.all() for side in beyond)

    def as_dict(self) -> dict[str, Any]:
        """JSON-able description (the ``cameras.json`` entry)."""
        return {"name": self.name, "width": self.width, "height": self.height,
                "K": self.K.tolist(), "world_to_camera": self.world_to_camera.tolist()}


@dataclass(frozen=True)
class SceneBounds:
    """What a preset frames, in world metres.

    Attributes
    ----------
    target_low, target_high : (3,) tuple of float
        Box of the subject (the spike of an ear; the plot's heads in a plot).
    ground : float
        Height of the ground plane (z, m).
    front : (3,) tuple of float
        Unit horizontal direction the close-up and side views look along (the spike's flat face
        for an ear, across the rows in a plot).
    """

    target_low: tuple[float, float, float]
    target_high: tuple[float, float, float]
    ground: float
    front: tuple[float, float, float] = (0.0, 1.0, 0.0)

    @property
    def centre(self) -> np.ndarray:
        return 0.5 * (np.asarray(self.target_low) + np.asarray(self.target_high))


def look_at(position: Sequence[float], target: Sequence[float], up: Sequence[float] = (0.0, 0.0, 1.0)) -> np.ndarray:
    """World-to-camera transform (4, 4) of a camera at ``position`` looking at ``target``.

    The image's up is the projection of ``up`` (its y axis points away from it).

    Raises
    ------
    ValueError
        ``position`` equals ``target`` or the view is along ``up``.
    """
    position = np.asarray(position, dtype=np.float64)
    forward = np.asarray(target, dtype=np.float64) - position
    if np.linalg.norm(forward) == 0:
        raise ValueError("the camera position equals its look-at point")
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, np.asarray(up, dtype=np.float64))
    if np.linalg.norm(right) < 1e-9:
        raise ValueError("the up vector is parallel to the viewing direction")
    right /= np.linalg.norm(right)
    down = np.cross(forward, right)
    rotation = np.stack([right, down, forward])
    pose = np.eye(4)
    pose[:3, :3] = rotation
    pose[:3, 3] = -rotation @ position
    return pose


def _intrinsics(focal: float, width: int, height: int) -> np.ndarray:
    return np.array([[focal, 0.0, (width - 1) / 2], [0.0, focal, (height - 1) / 2], [0.0, 0.0, 1.0]])


def preset_camera(name: str, bounds: SceneBounds, *, size: tuple[int, int] | None = None,
                  rng: np.random.Generator | None = None) -> Camera:
    """A preset camera framing ``bounds``.

    Parameters
    ----------
    name : str
        One of :data:`PRESETS`:

        - ``gwhd``: nadir, 1024 x 1024, 2 m above the ground, 0.45 mm/pixel on the ground,
          over the target's centre (GWHD's USask_1); with ``rng``, a GWHD 2020 sub-dataset of
          :data:`GWHD_SUBDATASETS` is drawn, then its height and ground sampling distance
          uniformly in their ranges, and the camera turns by a uniform angle about the vertical;
        - ``uav``: nadir from :data:`UAV_HEIGHT` at :data:`UAV_GSD`;
        - ``oblique``: the GWHD lens at :data:`OBLIQUE_DISTANCE` from the target, tilted
          :data:`OBLIQUE_TILT` degrees from the vertical;
        - ``side``: horizontal, looking along ``bounds.front`` at the target's centre from
          :data:`SIDE_DISTANCE`, the GWHD lens;
        - ``closeup``: looking along ``bounds.front``, the target filling
          :data:`CLOSEUP_FILL` of the image (a lab image of one spike).
    bounds : SceneBounds
    size : (int, int), optional
        (width, height) in pixels (default 1024 x 1024); the focal length scales with the
        width, so the field of view stays the preset's.
    rng : numpy.random.Generator, optional
        Randomises ``gwhd`` (the other presets turn about the vertical by a uniform angle).

    Raises
    ------
    InputError
        Unknown preset name.
    """
    if name not in PRESETS:
        raise InputError(f"unknown camera preset {name!r}{did_you_mean(name, PRESETS)} "
                         f"(expected one of {', '.join(PRESETS)}, or a .json or .toml file)", parameter="--camera")
    width, height = size or GWHD_SIZE
    scale = width / GWHD_SIZE[0]  # the presets' fields of view are defined at 1024 pixels wide
    centre = bounds.centre
    front = np.asarray(bounds.front, dtype=np.float64)
    yaw = 0.0 if rng is None else float(rng.uniform(0.0, 2.0 * np.pi))
    if rng is not None and name in ("gwhd", "uav", "oblique"):
        front = np.array([np.cos(yaw) * front[0] - np.sin(yaw) * front[1],
                          np.sin(yaw) * front[0] + np.cos(yaw) * front[1], 0.0])
    if name in ("gwhd", "uav"):
        height_m, gsd = (GWHD_HEIGHT, GWHD_GSD) if name == "gwhd" else (UAV_HEIGHT, UAV_GSD)
        if name == "gwhd" and rng is not None:
            _, heights, gsds = GWHD_SUBDATASETS[int(rng.integers(len(GWHD_SUBDATASETS)))]
            height_m = float(rng.uniform(*heights))
            gsd = 1e-3 * float(rng.uniform(*gsds))
        position = np.array([centre[0], centre[1], bounds.ground + height_m])
        pose = look_at(position, position - [0.0, 0.0, 1.0], up=front)
        return Camera(_intrinsics(height_m / gsd * scale, width, height), pose, width, height, name)
    focal_gwhd = GWHD_HEIGHT / GWHD_GSD * scale
    if name == "oblique":
        tilt = np.radians(OBLIQUE_TILT)
        position = centre - OBLIQUE_DISTANCE * (np.sin(tilt) * front - np.cos(tilt) * np.array([0.0, 0.0, 1.0]))
        return Camera(_intrinsics(focal_gwhd * OBLIQUE_DISTANCE / GWHD_HEIGHT, width, height),
                      look_at(position, centre), width, height, name)
    if name == "side":
        position = centre - SIDE_DISTANCE * front
        return Camera(_intrinsics(focal_gwhd * SIDE_DISTANCE / GWHD_HEIGHT, width, height),
                      look_at(position, centre), width, height, name)
    # closeup: the box seen along front; the distance leaves a near-orthographic view (10 x the box)
    extent = np.asarray(bounds.target_high) - np.asarray(bounds.target_low)
    right = np.cross(front, [0.0, 0.0, 1.0])
    half_right = 0.5 * float(np.abs(extent) @ np.abs(right))
    half_up = 0.5 * float(extent[2])
    half_depth = 0.5 * float(np.abs(extent) @ np.abs(front))
    distance = 10.0 * max(half_right, half_up, 1e-3) + half_depth
    # fit both half extents in the image at the near face of the box
    near = distance - half_depth
    focal = CLOSEUP_FILL * min(width / 2 / max(half_right, 1e-6), height / 2 / max(half_up, 1e-6)) * near
    return Camera(_intrinsics(focal, width, height), look_at(centre - distance * front, centre), width, height, name)


# ---- user cameras -------------------------------------------------------------------------

_KEYS = ("width", "height", "K", "fx", "fy", "cx", "cy", "world_to_camera", "position", "look_at", "up", "name")


def camera_from_mapping(data: Mapping[str, Any], *, path: str | PathLike | None = None,
                        size: tuple[int, int] | None = None) -> Camera:
    """A camera from a parsed JSON or TOML document (optionally under a ``[camera]`` table).

    Keys: ``width``, ``height`` (pixels, unless ``size`` is given); intrinsics as ``K``
    (3 x 3) or ``fx``, ``fy`` and optional ``cx``, ``cy`` (default: the image centre); the pose
    as ``world_to_camera`` (4 x 4, rigid) or ``position`` + ``look_at`` (+ optional ``up``,
    default +z), in metres.

    Raises
    ------
    InputError
        Naming the file and the key: an unknown or missing key, a value of the wrong kind or
        shape, a non-rigid pose or a non-positive focal length.
    """
    def fail(key: str, message: str) -> InputError:
        return InputError(message, path=path, parameter=key)

    if isinstance(data.get("camera"), Mapping):
        data = data["camera"]
    if not isinstance(data, Mapping):
        raise fail("camera", "expected a table of camera keys")
    for key in data:
        if key not in _KEYS:
            raise fail(key, f"unknown key{did_you_mean(key, _KEYS)} (expected {', '.join(_KEYS)})")

    def number(key: str, positive: bool = False) -> float:
        value = data[key]
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not np.isfinite(value):
            raise fail(key, f"expected a number, got {value!r}")
        if positive and value <= 0:
            raise fail(key, f"expected a positive number, got {value!r}")
        return float(value)

    def matrix(key: str, shape: tuple[int, ...]) -> np.ndarray:
        try:
            array = np.array(data[key], dtype=np.float64)
        except (TypeError, ValueError):
            array = None
        if array is None or array.shape != shape or not np.isfinite(array).all():
            raise fail(key, f"expected {' x '.join(map(str, shape))} finite numbers")
        return array

    if size is not None:
        width, height = size
    else:
        for key in ("width", "height"):
            if key not in data:
                raise fail(key, "missing (the image size in pixels)")
            value = data[key]
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise fail(key, f"expected a positive whole number of pixels, got {value!r}")
        width, height = int(data["width"]), int(data["height"])
    if "K" in data:
        if any(key in data for key in ("fx", "fy", "cx", "cy")):
            raise fail("K", "give K or fx, fy, cx, cy, not both")
        K = matrix("K", (3, 3))
        if K[0, 0] <= 0 or K[1, 1] <= 0 or not np.allclose(K[2], [0.0, 0.0, 1.0]) or K[1, 0] != 0:
            raise fail("K", "expected [[fx, s, cx], [0, fy, cy], [0, 0, 1]] with fx, fy > 0")
    else:
        for key in ("fx", "fy"):
            if key not in data:
                raise fail(key, "missing (give K, or fx and fy in pixels)")
        cx = number("cx") if "cx" in data else (width - 1) / 2
        cy = number("cy") if "cy" in data else (height - 1) / 2
        K = np.array([[number("fx", True), 0.0, cx], [0.0, number("fy", True), cy], [0.0, 0.0, 1.0]])
    if "world_to_camera" in data:
        if any(key in data for key in ("position", "look_at", "up")):
            raise fail("world_to_camera", "give world_to_camera or position + look_at, not both")
        pose = matrix("world_to_camera", (4, 4))
        rotation = pose[:3, :3]
        if not (np.allclose(rotation @ rotation.T, np.eye(3), atol=1e-6) and np.isclose(np.linalg.det(rotation), 1.0,
                                                                                          atol=1e-6)
                and np.allclose(pose[3], [0.0, 0.0, 0.0, 1.0])):
            raise fail("world_to_camera", "expected a rigid transform (orthonormal rotation, det +1, last row 0 0 0 1)")
    else:
        for key in ("position", "look_at"):
            if key not in data:
                raise fail(key, "missing (give world_to_camera, or position and look_at in metres)")
        position, target = matrix("position", (3,)), matrix("look_at", (3,))
        up = matrix("up", (3,)) if "up" in data else np.array([0.0, 0.0, 1.0])
        try:
            pose = look_at(position, target, up)
        except ValueError as error:
            raise fail("look_at" if "position" in str(error) else "up", str(error)) from None
    name = str(data.get("name", Path(path).stem if path is not None else "camera"))
    return Camera(K, pose, width, height, name)


def load_camera(path: str | PathLike, *, size: tuple[int, int] | None = None) -> Camera:
    """Read a user camera from a ``.json`` or ``.toml`` file (see :func:`camera_from_mapping`).

    Raises
    ------
    InputError
        The file is missing, unreadable or malformed, or a key is wrong.
    """
    from spica.config import parse_toml

    path = Path(path)
    if path.suffix.lower() not in (".json", ".toml"):
        raise InputError(f"expected a .json or .toml camera file, got '{path.name}'", path=path, parameter="--camera")
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as error:
        raise InputError(f"cannot read camera file ({getattr(error, 'strerror', None) or error})", path=path) from None
    if path.suffix.lower() == ".toml":
        data = parse_toml(text, path)
    else:
        try:
            data = json.loads(text)
        except json.JSONDecodeError as error:
            raise InputError(f"malformed JSON: {error.msg}", path=path, line=error.lineno, column=error.colno) from None
    if not isinstance(data, dict):
        raise InputError("expected a JSON object of camera keys", path=path)
    return camera_from_mapping(data, path=path, size=size)


#: the world frame of an ear's images ...
EAR_WORLD = "spica's frame in metres: ear_frames.npz coordinates x 0.001, +z up"
#: ... and of a plot's
PLOT_WORLD = "the frame of plot.json in metres: origin at the plot's centre on the ground, +z up"


def cameras_document(entries: Sequence[tuple[Camera, Mapping[str, Any]]], *, world: str = EAR_WORLD) -> dict[str, Any]:
    """The ``cameras.json`` document: every camera with its image and the conventions.

    Parameters
    ----------
    entries : sequence of (Camera, dict)
        Each camera and what to record beside it (image path, frame index, ...).
    world : str
        What the world frame is (:data:`EAR_WORLD` or :data:`PLOT_WORLD`).
    """
    return {
        "units": {"length": "m", "K": "pixels", "pixel_centre": "integer (u, v) = (column, row)"},
        "convention": "OpenCV: camera x right, y down, z forward; [u v 1]^T ~ K (R X + t) with "
                      "[R t] = world_to_camera[:3]",
        "world": world,
        "cameras": [{**dict(extra), **camera.as_dict()} for camera, extra in entries],
    }


def write_cameras_json(entries: Sequence[tuple[Camera, Mapping[str, Any]]], path: str | PathLike, *,
                       world: str = EAR_WORLD) -> Path:
    """Write :func:`cameras_document` to ``path`` atomically; returns the path."""
    path = Path(path)
    text = json.dumps(cameras_document(entries, world=world), indent=2) + "\n"
    write_atomic(path, text.encode("utf-8"))
    return path
