"""The distinct culm shapes of a plot: the organs below the ear, built once per shape, fixed topology.

A culm shape (:class:`spica.run.CulmMesh`) holds the elongated internodes and the sheaths of every
rank (:func:`spica.canopy.culm.culm_cylinders`) and the canopy blades below the flag leaf (F-1 to F-3
by default), of the culm its genotype's ear model describes (:class:`spica.canopy.culm_model.ModelCulm`,
read from the model's culm modules; the default culm for a model without them); the flag leaf and the
peduncle above its collar are
the ear's own (the ear run is placed with its peduncle's foot, the flag leaf's ligule, on the flag
collar: :func:`ear_mount`). Every blade has the key poses of
:func:`spica.canopy.blades.senescence_shapes` (green, yellowing, dead: rolled, drooping, twisted)
and their colours (:data:`spica.canopy.blades.BLADE_COLOURS`), meshed once on the green pose and
evaluated on every net, so the poses have the same vertices and faces and a culm blends between
them by its green fraction. Stems (internodes, sheaths) keep one shape and dry from a paler green
through a yellow to straw with their rank's leaf.

Kinds: a main stem stands straight (its small base lean is the instance's rigid turn); a tiller
leans ``lean`` degrees at its base and turns upright above it, its axis's angle from vertical
falling as ``lean exp(-s / BEND_LENGTH)`` with the arc length s: the culm is bent along that
curve (a point at height z of the straight culm goes to the bent axis at arc length z, turned
with it), blades and the ear ride rigidly on the frame of their collar. Tillers are slightly
smaller (ADEL-Wheat shortens regressive tillers' organs by 11.5 % and narrows them by 9.4 %:
:data:`TILLER_LENGTH`, :data:`TILLER_WIDTH`).

Leaves alternate sides (distichous): the ear's flag leaf opens toward -y, F-1 toward +y, F-2
toward -y, F-3 toward +y, each turned by a uniform jitter of +-:data:`BLADE_AZIMUTH_JITTER`
degrees per shape variant (ADEL-Wheat: leaf azimuth 180 +- 30 degrees for the top leaves).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from functools import lru_cache

import numpy as np
from numpy.typing import NDArray

from spica.canopy.blades import BLADE_COLOURS, SENESCENCE_POSES, BladeShape, blade_mesh, blade_net, senescence_shapes
from spica.canopy.culm import CulmDimensions, collar_heights, culm_cylinders
from spica.canopy.culm_model import DEFAULT_MODEL_CULM, ModelCulm
from spica.phenology.parameters import DevelopmentParameters
from spica.run import CulmMesh

__all__ = ["CulmKind", "build_culm_mesh", "ear_mount", "bent_axis", "rotation_z", "rotation_y",
           "BEND_LENGTH", "TILLER_LENGTH", "TILLER_WIDTH", "BLADE_AZIMUTH_JITTER", "CROWN_RADIUS", "CYLINDER_SIDES", "RING_SPACING"]

#: arc length (mm) over which a tiller's base lean falls by e: it turns upright in its lowest internodes
BEND_LENGTH = 40.0
#: ADEL-Wheat's regressive tillers: organ lengths -11.5 %, widths -9.4 %
TILLER_LENGTH = 0.885
TILLER_WIDTH = 0.906
#: uniform jitter of a blade's azimuth about its side, degrees (ADEL-Wheat: 180 +- 30 for the top leaves)
BLADE_AZIMUTH_JITTER = 30.0
#: sides of the internode and sheath cylinders, and their ring spacing (mm), per quality
CYLINDER_SIDES = {"draft": 6, "normal": 8, "fine": 12}
RING_SPACING = {"draft": 12.0, "normal": 8.0, "fine": 4.0}
#: a tiller's base stands this far (mm) from its plant's position toward its lean, beside the main stem in
#: the crown (chosen: a sheath's diameter and a little; tillers grow from the axils of the crown's leaves)
CROWN_RADIUS = 6.0


@dataclass(frozen=True)
class CulmKind:
    """What a distinct culm shape is: a main stem or a tiller, its base lean, its variant's seed, and the culm
    of its genotype's ear model (a tiller's organs scaled from it)."""

    tiller: bool
    lean: float
    variant: int
    seed: int
    culm: ModelCulm = DEFAULT_MODEL_CULM


def rotation_z(degrees: float) -> NDArray[np.float64]:
    """(3, 3) turn about +z."""
    a = math.radians(degrees)
    return np.array([[math.cos(a), -math.sin(a), 0.0], [math.sin(a), math.cos(a), 0.0], [0.0, 0.0, 1.0]])


def rotation_y(degrees: float) -> NDArray[np.float64]:
    """(3, 3) turn about +y: +z leans toward +x."""
    a = math.radians(degrees)
    return np.array([[math.cos(a), 0.0, math.sin(a)], [0.0, 1.0, 0.0], [-math.sin(a), 0.0, math.cos(a)]])


def bent_axis(lean: float, length: float, step: float = 0.5) -> tuple[NDArray[np.float64], NDArray[np.float64]]:
    """The bent axis: arc lengths (s,) on a grid and its points (s, 3) from the base, mm.

    The angle from vertical is ``lean exp(-s / BEND_LENGTH)``, in the x-z plane (toward +x).
    """
    s = np.arange(0.0, length + 2 * step, step)
    angle = np.radians(lean) * np.exp(-s / BEND_LENGTH)
    tangent = np.stack([np.sin(angle), np.zeros_like(s), np.cos(angle)], 1)
    steps = 0.5 * (tangent[1:] + tangent[:-1]) * step
    return s, np.concatenate([np.zeros((1, 3)), np.cumsum(steps, axis=0)])


def _bend(points: NDArray[np.float64], heights: NDArray[np.float64], lean: float, grid) -> NDArray[np.float64]:
    """Points of the straight culm carried to the bent one: each by the frame at its own ``heights``."""
    if lean == 0:
        return points
    s, axis = grid
    centre = np.stack([np.interp(heights, s, axis[:, i]) for i in range(3)], 1)
    angle = np.radians(lean) * np.exp(-heights / BEND_LENGTH)
    x, y = points[:, 0], points[:, 1]
    return centre + np.stack([x * np.cos(angle), y, -x * np.sin(angle)], 1)


def _frame_at(height: float, lean: float, grid) -> NDArray[np.float64]:
    """(4, 4) the bent culm's frame at arc length ``height`` (the straight culm's height)."""
    out = np.eye(4)
    s, axis = grid
    out[:3, :3] = rotation_y(lean * math.exp(-height / BEND_LENGTH))
    out[:3, 3] = [np.interp(height, s, axis[:, i]) for i in range(3)]
    return out


@lru_cache(maxsize=64)
def _net(shape: BladeShape) -> NDArray[np.float64]:
    """:func:`blade_net`, once per shape (read-only)."""
    net = blade_net(shape)
    net.flags.writeable = False
    return net


def _dimensions(kind: CulmKind) -> tuple[CulmDimensions, tuple[BladeShape, ...]]:
    """The culm's dimensions and canopy blades: its model's for a main stem, scaled for a tiller."""
    if not kind.tiller:
        return kind.culm.dimensions, kind.culm.blades
    c = kind.culm.dimensions
    culm = CulmDimensions(tuple(x * TILLER_LENGTH for x in c.internode_lengths), c.internode_diameter * TILLER_WIDTH,
                          c.peduncle_length * TILLER_LENGTH, c.peduncle_diameter * TILLER_WIDTH,
                          tuple(x * TILLER_LENGTH for x in c.sheath_lengths), c.sheath_diameter * TILLER_WIDTH)
    blades = tuple(replace(b, length=b.length * TILLER_LENGTH, max_width=b.max_width * TILLER_WIDTH)
                   for b in kind.culm.blades)
    return culm, blades


def ear_mount(kind: CulmKind, peduncle_foot: float) -> NDArray[np.float64]:
    """(4, 4) ear frame to culm frame: the ear run's peduncle foot (its lowest z, the flag leaf's ligule,
    ``peduncle_foot`` mm, negative) on the flag collar, turned with the culm there."""
    culm, _ = _dimensions(kind)
    collar = float(collar_heights(culm)[0])
    grid = bent_axis(kind.lean, collar + 1.0)
    shift = np.eye(4)
    shift[2, 3] = -peduncle_foot
    return _frame_at(collar, kind.lean, grid) @ shift


def build_culm_mesh(kind: CulmKind, quality: str) -> CulmMesh:
    """The organs of one culm shape below its ear, in the culm frame (see the module notes)."""
    culm, blades = _dimensions(kind)
    collars = collar_heights(culm)
    grid = bent_axis(kind.lean, float(collars.max()) + 1.0)
    development = DevelopmentParameters()
    straw = np.array(development.ripe_colour)
    blade_colours = np.array(BLADE_COLOURS)
    pose_green = np.array([pose[0] for pose in SENESCENCE_POSES])  # every blade's key poses, green to dead
    # stems keep a paler green and dry through a paler yellow to straw as their rank's leaf dies
    stem_colours = np.stack([0.8 * blade_colours[0] + 0.2 * straw, 0.5 * blade_colours[1] + 0.5 * straw, straw])
    rng = np.random.default_rng(kind.seed)
    parts, faces, vertex_organ, colours = [], [], [], []
    types, names, ranks, pivots = [], [], [], []
    count = 0

    def add(poses: list, own_faces: NDArray, kind_name: str, name: str, rank: int, organ_colours: NDArray,
            pivot=(0.0, 0.0, 0.0)) -> None:
        nonlocal count
        parts.append(np.stack(poses))
        faces.append(own_faces + count)
        vertex_organ.append(np.full(len(poses[0]), len(types)))
        colours.append(organ_colours)
        types.append(kind_name)
        names.append(name)
        ranks.append(rank)
        pivots.append(pivot)
        count += len(poses[0])

    cylinders = culm_cylinders(culm, sides=CYLINDER_SIDES[quality], ring_spacing=RING_SPACING[quality])
    for name in sorted(cylinders, key=lambda n: (n.split(".")[0] != "internode", int(n.split(".")[1])
                                                  if "." in n else -1)):
        if name == "peduncle":
            continue  # above the flag collar the ear's own peduncle; below it hidden in the flag sheath
        organ_type, rank = name.split(".")
        cylinder = cylinders[name]
        points = _bend(cylinder.vertices, cylinder.vertices[:, 2], kind.lean, grid)
        add([points] * len(pose_green), cylinder.faces, organ_type, name, int(rank), stem_colours)
    for blade in blades:
        shapes = senescence_shapes(blade)
        nets = [_net(shape) for _, shape in shapes]
        mesh = blade_mesh(blade, quality, nets[0], roll=max(shape.roll for _, shape in shapes))
        side = 0.0 if blade.rank % 2 else 180.0  # F-1 and F-3 toward +y, F-2 toward -y (the flag leaf's side)
        turn = rotation_z(side + rng.uniform(-BLADE_AZIMUTH_JITTER, BLADE_AZIMUTH_JITTER))
        radius = 0.5 * culm.sheath_diameter
        frame = _frame_at(float(collars[blade.rank]), kind.lean, grid)
        poses = []
        for net in nets:
            local = mesh.evaluate(net) + [0.0, radius, 0.0]  # the ligule on the sheath's surface
            poses.append((local @ turn.T) @ frame[:3, :3].T + frame[:3, 3])
        add(poses, np.asarray(mesh.faces), "blade", f"blade.{blade.rank}", blade.rank, blade_colours, frame[:3, 3])
    return CulmMesh(np.concatenate(parts, axis=1), np.concatenate(faces), np.concatenate(vertex_organ), np.array(types),
                    np.array(names), np.array(ranks), np.stack(colours, axis=1),
                    np.array(pivots, dtype=np.float64).reshape(-1, 3), pose_green)
