"""The leaf blades of a culm, rank by rank: Bezier surfaces from published dimensions, and their senescence.

A blade of rank F, F-1, F-2, ... (``rank`` 0, 1, 2, ...: counted down from the flag leaf) is one
Bezier patch of 4 x ``n_columns`` control points, built the way the flag leaf is: a control net in
a template frame, re-polygonized once (:func:`blade_mesh`) into a fixed-topology mesh whose
``(patch, uv)`` stay fixed while the net moves. Rows of the net run across the blade (u, margin
to margin), columns from the ligule to the tip (v).

Template frame: origin at the ligule (the midrib's base), +z up the culm, the blade opening
toward +y, x across the blade. The midrib is a plane curve in the y-z plane whose angle from
vertical is ``start + turn (1 - (1 - s)^3)`` at the relative distance s from the ligule: it bends
most at the ligule, where a cantilever bears the most moment, and runs straight at the tip. Start
and turn are solved (:func:`midrib_turn`) so that the chord over the first 10 % of the midrib
leaves at ``base_angle`` from vertical (how the published base angles are measured) and the tip
stands ``tip_height`` blade lengths above the ligule (below it for negative values: a pendulous
leaf). The cross-section is a shallow V (the margins raised toward the adaxial side by
``fold`` half-widths over the midrib), turned about the midrib by ``twist`` degrees in all from
ligule to tip. The width along the midrib follows ``profile_r`` at relative distances
``profile_s`` from the ligule (a monotone cubic through them, normalized to a maximum of 1), so
the blade's developed width (margin to margin along the section) is ``max_width * r(s)``.

A drying blade rolls: ``roll`` degrees bend the section into a circular arc of that angle (margins
toward the adaxial side, as wheat leaves roll), the same developed width on a narrower chord, drawn
by one cubic across (its end tangents those of the arc); 0 is the flat V.

The net is a least-squares fit of that surface at ``v = s`` (relative arc length), then rescaled
so that its midrib length and its widest developed section are exactly the asked ones; the form
factor (area / (length * max width)) follows from the profile (0.778 for the default).

Senescence poses (:func:`senescence_shapes`): a blade is drawn at three key poses, green (its
published shape), yellowing (half its area senescent) and dead, each a net of the same layout, with
:data:`BLADE_COLOURS`: the dying blade rolls across its width, droops below its ligule and twists,
and turns from green through yellow to a brown straw. Its length and developed width stay (a
rolling section keeps its arc), so the measured length, width and form factor hold at every pose.

Senescence (:func:`green_fraction`): the green leaf number of a main stem falls from its value at
flag-leaf ligulation to zero ``dead_at`` Cd later as ``n0 (1 - (t / dead_at)^p)``, and leaves die
from the bottom up: rank k is green over ``clip(g(t) - k, 0, 1)`` of its area, so the flag leaf
dies last and the green fractions of all ranks sum to g(t).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields

import numpy as np
from numpy.typing import ArrayLike, NDArray

from spica.errors import InputError
from spica.meshing.presets import surface_density
from spica.meshing.repolygonization import SHEET, ParameterMesh, repolygonize
from spica.surfaces.bezier import basis_matrix, bernstein, bernstein_derivative

__all__ = ["BladeShape", "DEFAULT_BLADES", "default_blade", "blade_net", "blade_mesh", "midrib_turn",
           "profile_curve", "form_factor", "Senescence", "green_leaf_number", "green_fraction",
           "senescence_shapes", "SENESCENCE_POSES", "BLADE_COLOURS", "PROFILE_S", "PROFILE_R"]

#: relative distance from the ligule of the published width profile (Mercia upper leaves)
PROFILE_S = (0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0)
#: relative width there (ADEL-Wheat srdb_GrignonMercia2010, upper-leaf class)
PROFILE_R = (0.70, 0.93, 0.97, 0.99, 0.98, 0.94, 0.86, 0.72, 0.55, 0.33, 0.05)
_NODES, _WEIGHTS = np.polynomial.legendre.leggauss(64)
#: Gauss-Legendre nodes and weights on [0, 1] for the integrals along and across the blade
_GAUSS = (0.5 * (_NODES + 1.0), 0.5 * _WEIGHTS)
#: control-point offsets of the section across the blade (in half widths) and their lift toward the
#: adaxial side (in folds): margins up, the inner points down, so that u = 1/2 lies on the midrib
_ACROSS = np.array([-1.0, -1.0 / 3.0, 1.0 / 3.0, 1.0])
_LIFT = np.array([0.75, -0.25, -0.25, 0.75])
#: weights of the four rows at u = 1/2: the midrib is their sum
_MIDRIB_WEIGHTS = np.array([1.0, 3.0, 3.0, 1.0]) / 8.0
#: the most a section rolls, degrees: one cubic across draws the arc (its chord within 2 % of the circle's up
#: to 150 degrees, closing 8 % tighter at 250)
MAX_ROLL = 300.0


@dataclass(frozen=True)
class BladeShape:
    """A blade's dimensions and shape at full size.

    Parameters
    ----------
    rank : int
        0 for the flag leaf (F), 1 for F-1, ...
    length : float
        Length along the midrib, mm.
    max_width : float
        Widest developed width (margin to margin across the section), mm.
    base_angle : float
        Midrib angle from vertical at the ligule, degrees.
    tip_height : float
        Height of the tip above the ligule in blade lengths (negative: below it).
    twist : float
        Turn of the section about the midrib from ligule to tip, degrees.
    fold : float
        Lift of the margins over the midrib (the V of the section), in half widths.
    roll : float
        Angle of the circular arc the section is rolled into (margins toward the adaxial side),
        degrees, 0 (flat) to 300; a drying blade rolls.
    profile_s, profile_r : tuple of float
        Width profile: relative widths ``profile_r`` at relative distances ``profile_s`` from the
        ligule (0 and 1 included, increasing); normalized to a maximum of 1.
    """

    rank: int
    length: float
    max_width: float
    base_angle: float = 18.0
    tip_height: float = 0.9
    twist: float = 20.0
    fold: float = 0.15
    roll: float = 0.0
    profile_s: tuple[float, ...] = PROFILE_S
    profile_r: tuple[float, ...] = PROFILE_R

    def __post_init__(self) -> None:
        def fail(name: str, message: str):
            raise InputError(message, parameter=f"blade.{name}")

        if isinstance(self.rank, bool) or not isinstance(self.rank, int) or self.rank < 0:
            fail("rank", f"expected a whole number >= 0 (0 for the flag leaf), got {self.rank!r}")
        for name in ("length", "max_width", "base_angle", "tip_height", "twist", "fold", "roll"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                fail(name, f"expected a number, got {value!r}")
        for name in ("length", "max_width"):
            if not getattr(self, name) > 0:
                fail(name, f"expected a positive length in mm, got {getattr(self, name)!r}")
        if not 0 <= self.base_angle < 90:
            fail("base_angle", f"expected 0 to 90 degrees from vertical, got {self.base_angle!r}")
        highest = math.cos(math.radians(self.base_angle))
        if not -0.6 <= self.tip_height < highest:
            fail("tip_height", f"expected -0.6 to {highest:.3f} blade lengths (below a straight blade at "
                               f"{self.base_angle:g} degrees), got {self.tip_height!r}")
        if not abs(self.twist) <= 360:
            fail("twist", f"expected -360 to 360 degrees, got {self.twist!r}")
        if not 0 <= self.fold <= 1:
            fail("fold", f"expected 0 to 1 half widths, got {self.fold!r}")
        if not 0 <= self.roll <= MAX_ROLL:
            fail("roll", f"expected 0 to {MAX_ROLL:g} degrees, got {self.roll!r}")
        s, r = np.asarray(self.profile_s, dtype=float), np.asarray(self.profile_r, dtype=float)
        if s.shape != r.shape or len(s) < 3 or s[0] != 0 or s[-1] != 1 or np.any(np.diff(s) <= 0):
            fail("profile_s", "expected at least 3 increasing positions from 0 to 1, one per profile_r value")
        if not np.all(np.isfinite(r)) or np.any(r <= 0):
            fail("profile_r", "expected positive relative widths")
        object.__setattr__(self, "profile_s", tuple(float(x) for x in s))
        object.__setattr__(self, "profile_r", tuple(float(x) for x in r))

    @property
    def name(self) -> str:
        """``F``, ``F-1``, ``F-2``, ..."""
        return "F" if self.rank == 0 else f"F-{self.rank}"

    def as_dict(self) -> dict:
        return {f.name: list(v) if isinstance(v := getattr(self, f.name), tuple) else v for f in fields(self)}


def profile_curve(shape: BladeShape):
    """The width profile r(s) (a vectorised callable, maximum 1): a monotone cubic (PCHIP) through the
    published points, which never overshoots them."""
    from scipy.interpolate import PchipInterpolator

    r = np.asarray(shape.profile_r)
    return PchipInterpolator(np.asarray(shape.profile_s), r / r.max())


def form_factor(shape: BladeShape) -> float:
    """The asked form factor: area / (length * max width) of a blade with this profile, ``integral r(s) ds``."""
    return float(profile_curve(shape).integrate(0.0, 1.0))


#: DEFAULT_BLADES[rank]: F, F-1, F-2, F-3 of the modern bread-wheat default (docs/plots.md), mm
DEFAULT_BLADES = (
    BladeShape(0, 150.0, 18.0),
    BladeShape(1, 220.0, 17.0),
    BladeShape(2, 220.0, 15.0),
    BladeShape(3, 180.0, 13.0),
)


def default_blade(rank: int) -> BladeShape:
    """The default blade of a rank (0 = F .. 3 = F-3); lower blades have no published default."""
    if not 0 <= rank < len(DEFAULT_BLADES):
        raise InputError(f"expected a rank from 0 (F) to {len(DEFAULT_BLADES) - 1} (F-{len(DEFAULT_BLADES) - 1}); "
                         "give a BladeShape for lower blades", parameter="blade.rank")
    return DEFAULT_BLADES[rank]


def _midrib_angle(s: NDArray[np.float64], start: float, turn: float) -> NDArray[np.float64]:
    """Midrib angle from vertical (radians) at relative distances s: ``start + turn (1 - (1 - s)^3)``,
    bending most at the ligule (where a cantilever bears the most moment), straight at the tip."""
    return start + turn * (1.0 - (1.0 - s) ** 3)


def _midrib_height(start: float, turn: float) -> float:
    """Tip height / length of the midrib, by quadrature."""
    nodes, weights = _GAUSS
    return float(np.sum(weights * np.cos(_midrib_angle(nodes, start, turn))))


def _base_chord_angle(start: float, turn: float) -> float:
    """Angle from vertical of the chord over the first 10 % of the midrib (how the base angle is measured)."""
    nodes, weights = _GAUSS
    angle = _midrib_angle(0.1 * nodes, start, turn)
    return math.atan2(float(np.sum(weights * np.sin(angle))), float(np.sum(weights * np.cos(angle))))


def _bisect(function, low: float, high: float) -> float:
    """The root of a decreasing function on [low, high] (function(low) >= 0 >= function(high))."""
    for _ in range(60):
        middle = 0.5 * (low + high)
        low, high = (middle, high) if function(middle) > 0 else (low, middle)
    return 0.5 * (low + high)


def midrib_turn(base_angle: float, tip_height: float) -> tuple[float, float]:
    """The midrib's angle at the ligule and its total turn (radians) that give the asked base angle (the
    chord over the first 10 % of the midrib, degrees from vertical) and tip height (blade lengths).

    For a start angle the tip height falls with the turn (up to a tip pointing straight down), and
    the base chord's angle grows with the start angle: two nested bisections. A base angle too
    small for the droop asked starts the midrib vertical.
    """
    def reachable(start: float) -> bool:
        return _midrib_height(start, math.pi - start) <= tip_height

    def turn_for(start: float) -> float:
        return _bisect(lambda turn: _midrib_height(start, turn) - tip_height, 0.0, math.pi - start)

    target = math.radians(base_angle)
    starts = [start for start in np.linspace(0.0, target, 65) if reachable(start)]
    if not starts:
        raise InputError(f"no blade leaving at {base_angle:g} degrees droops to {tip_height:g} blade lengths "
                         "(its tip pointing straight down at most)", parameter="blade.tip_height")
    low = float(starts[0])
    if _base_chord_angle(low, turn_for(low)) >= target:
        return low, turn_for(low)
    start = _bisect(lambda start: target - _base_chord_angle(start, turn_for(start)), low, target)
    return start, turn_for(start)


def _frames(shape: BladeShape, s: NDArray[np.float64]):
    """Midrib points (k, 3), in mm, and the section's across (k, 3) and lift (k, 3) directions at s."""
    start, turn = midrib_turn(shape.base_angle, shape.tip_height)
    angle = _midrib_angle(s, start, turn)
    # positions by cumulative quadrature of the unit tangent on a fine grid, then interpolated
    fine = np.linspace(0.0, 1.0, 4001)
    fine_angle = _midrib_angle(fine, start, turn)
    tangent = np.stack([np.zeros_like(fine), np.sin(fine_angle), np.cos(fine_angle)], 1)
    steps = 0.5 * (tangent[1:] + tangent[:-1]) * np.diff(fine)[:, None]
    path = np.concatenate([np.zeros((1, 3)), np.cumsum(steps, axis=0)]) * shape.length
    midrib = np.stack([np.interp(s, fine, path[:, i]) for i in range(3)], 1)
    # the in-plane normal toward the adaxial side (up for an erect blade), and across (x)
    normal = np.stack([np.zeros_like(s), np.cos(angle), -np.sin(angle)], 1)
    normal = -normal  # adaxial: the side facing the culm and the sky, away from the outer (abaxial) side
    across = np.tile([1.0, 0.0, 0.0], (len(s), 1))
    twist = np.radians(shape.twist) * s
    cos, sin = np.cos(twist)[:, None], np.sin(twist)[:, None]
    return midrib, cos * across + sin * normal, -sin * across + cos * normal


def _section(fold: float, roll: float) -> NDArray[np.float64]:
    """(4, 2) control points of the unit section (about half width 1), across and lift, u = 1/2 at the origin.

    Flat (``roll`` 0): the V of ``_ACROSS`` and ``fold * _LIFT``. Rolled: the cubic of an arc of ``roll``
    degrees and length 2 (end points on the arc, handles along its end tangents, of length
    ``4/3 tan(roll / 4)`` radii), lowered so that its middle is the midrib, plus the fold's V; as the
    roll goes to 0 its control points go to the flat ones.
    """
    if roll == 0:
        return np.stack([_ACROSS, fold * _LIFT], 1)
    angle = math.radians(roll)
    radius = 2.0 / angle
    half = 0.5 * angle
    end = np.array([radius * math.sin(half), radius * (1.0 - math.cos(half))])
    handle = 4.0 / 3.0 * math.tan(0.25 * angle) * radius
    inner = end - handle * np.array([math.cos(half), math.sin(half)])
    points = np.array([[-end[0], end[1]], [-inner[0], inner[1]], [inner[0], inner[1]], end])
    points[:, 1] += fold * _LIFT - _MIDRIB_WEIGHTS @ points[:, 1]
    return points


def _section_arc(fold: float, roll: float = 0.0) -> float:
    """Developed width of the unit section (half width about 1) of the given fold and roll, by quadrature."""
    nodes, weights = _GAUSS
    derivative = bernstein_derivative(3, nodes) @ _section(fold, roll)
    return float(np.sum(weights * np.linalg.norm(derivative, axis=1)))


def blade_net(shape: BladeShape, n_columns: int = 12) -> NDArray[np.float64]:
    """The blade's control net at full size, template frame (see the module notes).

    Parameters
    ----------
    shape : BladeShape
    n_columns : int
        Control points from ligule to tip (degree ``n_columns - 1`` along the blade); 12 keeps the
        fitted profile within 0.4 % of the asked one.

    Returns
    -------
    (1, 4, n_columns, 3) float64
        One patch; ``[0, i, j]`` is row i (across, u) and column j (ligule to tip, v).
    """
    if n_columns < 4:
        raise InputError(f"expected at least 4 columns, got {n_columns}", parameter="n_columns")
    s = np.linspace(0.0, 1.0, 801)
    midrib, across, lift = _frames(shape, s)
    section = _section(shape.fold, shape.roll)
    half = 0.5 * shape.max_width * profile_curve(shape)(s) / (0.5 * _section_arc(shape.fold, shape.roll))
    targets = (midrib[None] + half[None, :, None] * (section[:, 0, None, None] * across[None]
                                                     + section[:, 1, None, None] * lift[None]))  # (4, k, 3)
    # least squares at v = s with the end columns on the targets (a Bezier curve passes through its
    # end points), so the ligule stays at the origin
    basis = bernstein(n_columns - 1, s)
    net = np.empty((4, n_columns, 3))
    net[:, 0], net[:, -1] = targets[:, 0], targets[:, -1]
    for i, row in enumerate(targets):
        rest = row - basis[:, :1] @ row[:1] - basis[:, -1:] @ row[-1:]
        net[i, 1:-1] = np.linalg.lstsq(basis[:, 1:-1], rest, rcond=None)[0]
    # the fit stays within a fraction of a percent; make the midrib length and the widest section
    # exact: the midrib (the rows' u = 1/2 sum) scales about the ligule, the section about the midrib
    midrib_net = np.einsum("i,ijk->jk", _MIDRIB_WEIGHTS, net)
    length, width = _measure(net[None])
    net = midrib_net[None] * (shape.length / length) + (net - midrib_net[None]) * (shape.max_width / width)
    return net[None]


def _measure(net: NDArray[np.float64]) -> tuple[float, float]:
    """Midrib length and widest developed section of a (1, 4, q, 3) net (construction side)."""
    nodes, weights = _GAUSS
    v = np.linspace(0.0, 1.0, 801)
    shape = net.shape[1:3]
    flat = net[0].reshape(-1, 3)
    midrib_uv = np.stack([np.full_like(nodes, 0.5), nodes], 1)
    length = float(np.sum(weights * np.linalg.norm(basis_matrix(midrib_uv, shape, "v") @ flat, axis=1)))
    grid = np.stack(np.meshgrid(nodes, v, indexing="ij"), -1).reshape(-1, 2)
    speed = np.linalg.norm(basis_matrix(grid, shape, "u") @ flat, axis=1).reshape(len(nodes), len(v))
    return length, float((weights[:, None] * speed).sum(axis=0).max())


#: vertices across the widest row at least: the margins, the midrib and one between each margin and the midrib
_MIN_ACROSS = 5
#: the most arc of a rolled section one edge across spans, degrees: its chord is within 1 % of the arc
_ROLL_PER_EDGE = 25.0


def blade_mesh(shape: BladeShape, quality: str = "normal", net: NDArray[np.float64] | None = None,
               roll: float | None = None) -> ParameterMesh:
    """Re-polygonize a blade once: the sheet chart (rows across the blade), the rows spaced by the
    quality's preset for surfaces, and per row the measured row length's share of vertices, but
    at least ``1 + 4 r(s)`` (five across the widest row, so the fold and the midrib are drawn) and,
    for a rolled section, an edge per :data:`_ROLL_PER_EDGE` degrees of its arc in every row.

    Parameters
    ----------
    shape : BladeShape
    quality : {"draft", "normal", "fine"}
    net : (1, 4, q, 3) float64, optional
        The pose to mesh (:func:`blade_net` of ``shape`` when omitted).
    roll : float, optional
        The most the section rolls in any pose the mesh serves, degrees (``shape.roll`` when omitted).
    """
    net = blade_net(shape) if net is None else net
    density = surface_density(None, quality, local_patches=net)
    profile = profile_curve(shape)
    roll = shape.roll if roll is None else roll
    rolled = 1.0 + math.ceil(roll / _ROLL_PER_EDGE)  # the arc's angle is the same in every row, however narrow

    def count(s):
        across = np.maximum(1.0 + (_MIN_ACROSS - 1) * profile(np.asarray(s, dtype=np.float64)), rolled)
        return np.maximum(density.count(s), across)

    return repolygonize(net, density.spacing, count, charts=[(SHEET, None)])


#: the key poses of a senescing blade: (green fraction, base angle deg, tip height in blade lengths, twist
#: added deg, roll deg). Chosen (no measurement of the droop, roll and twist of dying leaves was found):
#: a yellowing blade opens and bends a little and starts to roll; a dead one hangs below its ligule
#: (toward the pendulous end of the published range, -0.56), rolled to a narrow ribbon, twisted half a turn
SENESCENCE_POSES = (
    (1.0, None, None, 0.0, 0.0),
    (0.5, 26.0, 0.55, 50.0, 110.0),
    (0.0, 36.0, -0.3, 170.0, 250.0),
)
#: linear RGB of a blade at those poses: green (the ear's green), yellow, brown straw. Chosen: no spectra of
#: senescent leaves were found; the green / red ratio falls through them
#: (1.15, 0.91, 0.71), as a canopy's G/R falls during senescence (Adamsen et al. 1999)
BLADE_COLOURS = ((0.27, 0.31, 0.13), (0.55, 0.50, 0.12), (0.42, 0.30, 0.14))


def senescence_shapes(shape: BladeShape) -> tuple[tuple[float, BladeShape], ...]:
    """The blade's key poses from green to dead: ``(green fraction, shape)``, the green fraction falling
    from 1 (``shape`` itself) to 0 (:data:`SENESCENCE_POSES`); the same length, width and profile."""
    from dataclasses import replace

    out = []
    for green, base_angle, tip_height, twist, roll in SENESCENCE_POSES:
        if base_angle is None:
            out.append((green, shape))
            continue
        out.append((green, replace(shape, base_angle=max(base_angle, shape.base_angle),
                                   tip_height=min(tip_height, shape.tip_height), twist=shape.twist + twist,
                                   roll=max(roll, shape.roll))))
    return tuple(out)


@dataclass(frozen=True)
class Senescence:
    """Green leaf number of a main stem after flag-leaf ligulation.

    Parameters
    ----------
    green_at_ligulation : float
        Green leaves at flag-leaf ligulation (5.6 Maxwell, 4.9 Tremie).
    dead_at : float
        Thermal time after flag-leaf ligulation when the last leaf dies, Cd (703-731).
    exponent : float
        p of ``g(t) = n0 (1 - (t / dead_at)^p)``: most green area goes in the last 300-400 Cd.
    """

    green_at_ligulation: float = 5.25
    dead_at: float = 715.0
    exponent: float = 2.0

    def __post_init__(self) -> None:
        for name, low in (("green_at_ligulation", 0.0), ("dead_at", 0.0), ("exponent", 0.0)):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > low):
                raise InputError(f"expected a positive number, got {value!r}", parameter=f"senescence.{name}")


def green_leaf_number(thermal_time: ArrayLike, senescence: Senescence = Senescence()) -> NDArray[np.float64]:
    """Green leaves per main stem at thermal times after flag-leaf ligulation (Cd), same shape as given.

    ``n0`` before and at ligulation, 0 from ``dead_at`` on, ``n0 (1 - (t / dead_at)^p)`` between.
    """
    t = np.asarray(thermal_time, dtype=np.float64)
    x = np.clip(t / senescence.dead_at, 0.0, 1.0)
    return senescence.green_at_ligulation * (1.0 - x**senescence.exponent)


def green_fraction(thermal_time: ArrayLike, rank: ArrayLike, senescence: Senescence = Senescence()) -> NDArray[np.float64]:
    """Green fraction of the blade of ``rank`` (0 = flag leaf) at thermal times after flag ligulation.

    Leaves die from the bottom up: ``clip(g(t) - rank, 0, 1)``. ``thermal_time`` and ``rank``
    broadcast together; the senescent fraction is ``1 -`` this.
    """
    rank = np.asarray(rank)
    if np.any(rank < 0):
        raise InputError("expected ranks >= 0 (0 for the flag leaf)", parameter="rank")
    return np.clip(green_leaf_number(thermal_time, senescence) - rank, 0.0, 1.0)
