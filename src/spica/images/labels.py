"""Exact labels: a z-buffered rasterizer of spica's own and the maps it gives.

:func:`rasterize` projects a triangle mesh with a :class:`~spica.images.camera.Camera` and keeps,
at the centre of every pixel, the nearest triangle that covers it (camera-space depth,
perspective-correct barycentric coordinates). Everything else is read from that one buffer:
the organ instance map, its ear, spikelet, floret and awn ids (:class:`EarHierarchy`), the
semantic map, depth and normals, and (in :mod:`spica.images.shading`) the picture's colour. So
the picture and its labels share every pixel's geometry exactly, and a mask is the set of pixel
centres inside the projection of the instance's own visible triangles.

No anti-aliasing: a pixel shows one surface. Triangles are clipped at the camera's near distance
(:data:`NEAR`).
"""

from __future__ import annotations

from dataclasses import dataclass

import numba
import numpy as np

from spica.images.camera import Camera

__all__ = ["Raster", "EarHierarchy", "Scene", "SEMANTIC_CLASSES", "SEMANTIC_OF_TYPE", "NEAR", "SOIL",
           "rasterize", "clip_near", "ear_hierarchy", "ear_scene", "LabelMaps", "label_maps", "instance_masks"]

#: semantic class names, in id order (0: nothing hit, sky or the backdrop of a close-up)
SEMANTIC_CLASSES = ("sky", "soil", "ear", "awn", "leaf", "stem")
#: semantic class of every organ type of ``ear_frames.npz`` and of a plot's culms: the spike's florets,
#: glumes and rachis make the ear; leaves are the flag leaf and the culm's blades; the peduncle, the
#: internodes and the leaf sheaths wrapped round them are the stem
SEMANTIC_OF_TYPE = {"floret": 2, "glume": 2, "rachis": 2, "awn": 3, "leaf": 4, "blade": 4, "peduncle": 5,
                    "internode": 5, "sheath": 5}
#: the face organ of the ground plane
SOIL = -1
#: nearest camera-space depth (m) a triangle may reach
NEAR = 1e-4


@dataclass(frozen=True, eq=False)
class Raster:
    """What the camera sees at the centre of every pixel.

    Attributes
    ----------
    face : (H, W) int32
        Index of the nearest triangle, -1 where none covers the pixel.
    depth : (H, W) float64
        Camera-space z (m) of the surface hit; ``inf`` where none.
    barycentric : (H, W, 3) float64
        Barycentric coordinates of the point hit in its triangle (0 where none).
    """

    face: np.ndarray
    depth: np.ndarray
    barycentric: np.ndarray

    @property
    def hit(self) -> np.ndarray:
        """(H, W) bool: a surface covers the pixel."""
        return self.face >= 0


@numba.njit(cache=True, nogil=True)
def _rasterize_kernel(triangles, source, K, width, height, face_out, depth_out):  # pragma: no cover - numba
    fx, skew, cx, fy, cy = K[0, 0], K[0, 1], K[0, 2], K[1, 1], K[1, 2]
    u = np.empty(3)
    v = np.empty(3)
    inverse_z = np.empty(3)
    for f in range(triangles.shape[0]):
        for i in range(3):
            x, y, z = triangles[f, i, 0], triangles[f, i, 1], triangles[f, i, 2]
            inverse_z[i] = 1.0 / z
            u[i] = (fx * x + skew * y) * inverse_z[i] + cx
            v[i] = fy * y * inverse_z[i] + cy
        area = (u[1] - u[0]) * (v[2] - v[0]) - (u[2] - u[0]) * (v[1] - v[0])
        if area == 0.0:
            continue
        x0 = max(int(np.ceil(min(u[0], u[1], u[2]))), 0)
        x1 = min(int(np.floor(max(u[0], u[1], u[2]))), width - 1)
        y0 = max(int(np.ceil(min(v[0], v[1], v[2]))), 0)
        y1 = min(int(np.floor(max(v[0], v[1], v[2]))), height - 1)
        for y in range(y0, y1 + 1):
            for x in range(x0, x1 + 1):
                # screen-space barycentric coordinates of the pixel centre (x, y)
                wa = ((u[1] - x) * (v[2] - y) - (u[2] - x) * (v[1] - y)) / area
                wb = ((u[2] - x) * (v[0] - y) - (u[0] - x) * (v[2] - y)) / area
                wc = 1.0 - wa - wb
                if wa < 0.0 or wb < 0.0 or wc < 0.0:
                    continue
                # 1/z is linear in screen space
                depth = 1.0 / (wa * inverse_z[0] + wb * inverse_z[1] + wc * inverse_z[2])
                if depth < depth_out[y, x]:
                    depth_out[y, x] = depth
                    face_out[y, x] = source[f]


def clip_near(triangles: np.ndarray, near: float = NEAR) -> tuple[np.ndarray, np.ndarray]:
    """Clip camera-space triangles to the half-space ``z >= near``.

    Parameters
    ----------
    triangles : (m, 3, 3) float64
        Vertices in the camera frame.
    near : float

    Returns
    -------
    clipped : (m', 3, 3) float64
        Triangles wholly in front: the ones given, a cut corner (one vertex in front) or the two
        halves of a cut quadrilateral (two in front).
    source : (m',) int64
        Index into ``triangles`` of every clipped triangle.
    """
    inside = triangles[:, :, 2] >= near
    if inside.all():  # nothing to cut (nearly always)
        return triangles, np.arange(len(triangles), dtype=np.int64)
    count = inside.sum(axis=1)
    pieces, sources = [triangles[count == 3]], [np.flatnonzero(count == 3)]
    for kept in (1, 2):
        chosen = np.flatnonzero(count == kept)
        if not chosen.size:
            continue
        tri, mask = triangles[chosen], inside[chosen]
        # roll every triangle so that its odd vertex (alone on its side) comes first
        odd = np.argmax(mask if kept == 1 else ~mask, axis=1)
        order = (odd[:, None] + np.arange(3)[None]) % 3
        tri = np.take_along_axis(tri, order[:, :, None], axis=1)
        a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]

        def cut(p, q):  # the point of segment p-q on the plane z = near
            t = (near - p[:, 2]) / (q[:, 2] - p[:, 2])
            return p + t[:, None] * (q - p)

        ab, ac = cut(a, b), cut(a, c)
        if kept == 1:
            pieces.append(np.stack([a, ab, ac], axis=1))
            sources.append(chosen)
        else:
            pieces += [np.stack([b, c, ac], axis=1), np.stack([b, ac, ab], axis=1)]
            sources += [chosen, chosen]
    return np.concatenate(pieces), np.concatenate(sources).astype(np.int64)


def rasterize(vertices: np.ndarray, faces: np.ndarray, camera: Camera, *, barycentric: bool = True) -> Raster:
    """Z-buffered rasterization of a triangle mesh at the pixel centres of ``camera``.

    Triangles are clipped at the camera's near distance :data:`NEAR`, so a ground plane that
    runs behind the camera still shows in front of it.

    Parameters
    ----------
    vertices : (n, 3) float
        World positions in metres.
    faces : (m, 3) int
        Triangles (either orientation: organs are two-sided surfaces).
    camera : Camera
    barycentric : bool, default: True
        Compute the barycentric coordinates of the hits (the shading needs them, coverage
        does not; zeros when False).

    Returns
    -------
    Raster
        The nearest triangle at every pixel; among triangles at exactly the same depth the
        first one in ``faces`` wins, so the result is a function of the inputs alone.
    """
    points = camera.to_camera(np.asarray(vertices, dtype=np.float64).reshape(-1, 3))
    faces = np.asarray(faces, dtype=np.int64).reshape(-1, 3)
    width, height = camera.width, camera.height
    face = np.full((height, width), -1, dtype=np.int32)
    depth = np.full((height, width), np.inf)
    if len(faces):
        triangles, source = clip_near(points[faces])
        _rasterize_kernel(np.ascontiguousarray(triangles), source, np.ascontiguousarray(camera.K), width, height,
                          face, depth)
    weights = (_barycentric(face, depth, points, faces, camera) if barycentric
               else np.broadcast_to(np.zeros(3), face.shape + (3,)))  # read-only zeros, nothing allocated
    return Raster(face=face, depth=depth, barycentric=weights)


def _barycentric(face: np.ndarray, depth: np.ndarray, points: np.ndarray, faces: np.ndarray,
                 camera: Camera) -> np.ndarray:
    """(H, W, 3) barycentric coordinates, in its own triangle, of the surface point hit at every pixel."""
    out = np.zeros(face.shape + (3,))
    rows, columns = np.nonzero(face >= 0)
    if not rows.size:
        return out
    pixel = np.stack([columns, rows, np.ones_like(rows)], axis=1).astype(np.float64)
    hit = (pixel @ np.linalg.inv(camera.K).T) * depth[rows, columns][:, None]
    a, b, c = (points[faces[face[rows, columns], i]] for i in range(3))
    normal = np.cross(b - a, c - a)
    area = np.einsum("ij,ij->i", normal, normal)
    wb = np.einsum("ij,ij->i", np.cross(hit - a, c - a), normal) / area
    wc = np.einsum("ij,ij->i", np.cross(b - a, hit - a), normal) / area
    out[rows, columns] = np.stack([1.0 - wb - wc, wb, wc], axis=1)
    return out


@dataclass(frozen=True, eq=False)
class EarHierarchy:
    """Which ear, spikelet, floret and awn every organ of an ear belongs to.

    Read from ``organ_type`` and ``organ_parent`` of ``ear_frames.npz``: the glumes and
    florets of a spikelet hang from one node (a rachis segment, or the peduncle for the basal
    spikelet), and an awn hangs from the floret it tips. Ids count from 1 in organ order
    (basal spikelet first); 0 means "not part of one".

    Attributes
    ----------
    ear : (k,) int32
        1 for the organs of the spike (florets, glumes, rachis, awns), 0 for leaf and stem.
    spikelet : (k,) int32
        Spikelet id of glumes, florets and awns.
    floret : (k,) int32
        Floret id of a floret (and of the awn it carries).
    awn : (k,) int32
        Awn id of an awn.
    semantic : (k,) uint8
        Class of :data:`SEMANTIC_CLASSES`.
    leaf, stem : (k,) int64, optional
        Leaf id of a leaf (each blade its own) and stem id of a stem organ (a culm's peduncle,
        internodes and sheaths one stem): given for a plot's culms, None for one ear.
    """

    ear: np.ndarray
    spikelet: np.ndarray
    floret: np.ndarray
    awn: np.ndarray
    semantic: np.ndarray
    leaf: np.ndarray | None = None
    stem: np.ndarray | None = None

    @property
    def n_spikelets(self) -> int:
        return int(self.spikelet.max(initial=0))


def ear_hierarchy(organ_type: np.ndarray, organ_parent: np.ndarray) -> EarHierarchy:
    """:class:`EarHierarchy` of one ear's organs.

    Parameters
    ----------
    organ_type : (k,) str
    organ_parent : (k,) int
        Index of each organ's parent, -1 for the root.
    """
    types = np.asarray(organ_type, dtype=str)
    parent = np.asarray(organ_parent, dtype=np.int64)
    k = len(types)
    floret = np.zeros(k, np.int32)
    is_floret = types == "floret"
    floret[is_floret] = np.arange(1, is_floret.sum() + 1)
    carrier = np.arange(k)
    for i in np.flatnonzero(types == "awn"):
        j = parent[i]
        while j >= 0 and types[j] != "floret":
            j = parent[j]
        carrier[i] = j if j >= 0 else i
    floret = floret[carrier].astype(np.int32)
    node = np.where(np.isin(types, ("glume", "floret")), parent, -1)
    node = np.where(types == "awn", node[carrier], node)
    spikelet = np.zeros(k, np.int32)
    nodes = node[node >= 0]
    if nodes.size:
        # spikelets numbered by their first organ: the L-system draws them base to tip
        _, first = np.unique(nodes, return_index=True)
        order = np.unique(nodes)[np.argsort(first)]
        number = {int(n): i + 1 for i, n in enumerate(order)}
        spikelet = np.array([number.get(int(n), 0) for n in node], dtype=np.int32)
    awn = np.zeros(k, np.int32)
    is_awn = types == "awn"
    awn[is_awn] = np.arange(1, is_awn.sum() + 1)
    ear = np.isin(types, ("floret", "glume", "rachis", "awn")).astype(np.int32)
    semantic = np.array([SEMANTIC_OF_TYPE[t] for t in types], dtype=np.uint8)
    return EarHierarchy(ear=ear, spikelet=spikelet, floret=floret, awn=awn, semantic=semantic)


@dataclass(frozen=True, eq=False)
class Scene:
    """Triangles in the world (metres) and the organ each belongs to.

    Attributes
    ----------
    vertices : (n, 3) float64
        World positions, metres.
    faces : (m, 3) int64
    face_organ : (m,) int64
        Organ index of every face, :data:`SOIL` for the ground plane.
    """

    vertices: np.ndarray
    faces: np.ndarray
    face_organ: np.ndarray


def ear_scene(vertices_mm: np.ndarray, faces: np.ndarray, vertex_organ: np.ndarray, present: np.ndarray, *,
              ground: float | None = None, ground_half_size: float = 5.0) -> Scene:
    """The scene of one frame of an ear: its present organs, and a ground plane.

    Parameters
    ----------
    vertices_mm : (n, 3) float
        One frame of ``ear_frames.npz`` (mm).
    faces : (m, 3) int
    vertex_organ : (n,) int
    present : (k,) bool
        Organs shown at this frame.
    ground : float, optional
        Height (m) of a horizontal square of soil under the ear; none when not given.
    ground_half_size : float, default: 5.0
        Half the side of that square (m), centred under the ear.
    """
    vertices = np.asarray(vertices_mm, dtype=np.float64) * 1e-3
    faces = np.asarray(faces, dtype=np.int64)
    face_organ = np.asarray(vertex_organ, dtype=np.int64)[faces[:, 0]]
    keep = np.asarray(present, bool)[face_organ]
    faces, face_organ = faces[keep], face_organ[keep]
    if ground is not None:
        cx, cy = vertices[:, :2].mean(axis=0) if len(vertices) else (0.0, 0.0)
        h = ground_half_size
        square = np.array([[cx - h, cy - h, ground], [cx + h, cy - h, ground], [cx + h, cy + h, ground],
                           [cx - h, cy + h, ground]])
        n = len(vertices)
        faces = np.vstack([faces, [[n, n + 1, n + 2], [n, n + 2, n + 3]]])
        face_organ = np.append(face_organ, [SOIL, SOIL])
        vertices = np.vstack([vertices, square])
    return Scene(vertices=vertices, faces=faces, face_organ=face_organ)


@dataclass(frozen=True, eq=False)
class LabelMaps:
    """The label maps of one image.

    Attributes
    ----------
    organ : (H, W) int64
        Organ index + 1 of the surface hit, 0 for soil and sky.
    ear, spikelet, floret, awn : (H, W) int64
        Ids of :class:`EarHierarchy` (0: none). Awns have their own map and are left out of the
        ear, spikelet and floret maps (as out of the semantic class ``ear``): a head's box frames
        the head, not its awns, and a spikelet's mask is its glumes and florets.
    semantic : (H, W) uint8
        Class of :data:`SEMANTIC_CLASSES`.
    depth : (H, W) float32
        Camera-space z (m) of the surface hit; NaN where nothing is hit.
    normals : (H, W, 3) float32
        Unit normal of the triangle hit, in the camera frame (x right, y down, z forward),
        turned to face the camera (negative z); 0 where nothing is hit.
    leaf, stem : (H, W) int64 or None
        Leaf and stem ids (:class:`EarHierarchy`), when the hierarchy has them.
    """

    organ: np.ndarray
    ear: np.ndarray
    spikelet: np.ndarray
    floret: np.ndarray
    awn: np.ndarray
    semantic: np.ndarray
    depth: np.ndarray
    normals: np.ndarray
    leaf: np.ndarray | None = None
    stem: np.ndarray | None = None


def face_normals_in_camera(scene: Scene, camera: Camera) -> np.ndarray:
    """(m, 3) float64 unit normals of the scene's faces in the camera frame, facing the camera."""
    points = camera.to_camera(scene.vertices)
    a, b, c = (points[scene.faces[:, i]] for i in range(3))
    normal = np.cross(b - a, c - a)
    length = np.linalg.norm(normal, axis=1, keepdims=True)
    normal = np.divide(normal, length, out=np.zeros_like(normal), where=length > 0)
    # the ray from the centre of projection to the face runs along a: the normal faces back
    normal *= np.where(np.einsum("ij,ij->i", normal, a) > 0, -1.0, 1.0)[:, None]
    return normal


def label_maps(raster: Raster, scene: Scene, hierarchy: EarHierarchy, camera: Camera) -> LabelMaps:
    """The label maps of a rasterized scene.

    Parameters
    ----------
    raster : Raster
        :func:`rasterize` of ``scene`` with ``camera``.
    scene : Scene
    hierarchy : EarHierarchy
        Of the organs ``scene.face_organ`` points into.
    camera : Camera
    """
    hit = raster.hit
    organ_of_pixel = np.where(hit, scene.face_organ[np.maximum(raster.face, 0)], SOIL)
    on_organ = organ_of_pixel >= 0
    index = np.maximum(organ_of_pixel, 0)

    not_awn = on_organ & (hierarchy.awn[index] == 0)

    def level(per_organ: np.ndarray, where: np.ndarray) -> np.ndarray:
        return np.where(where, per_organ.astype(np.int64)[index], 0)

    semantic = np.where(on_organ, hierarchy.semantic[index], np.where(hit, 1, 0)).astype(np.uint8)
    normals = face_normals_in_camera(scene, camera)[np.maximum(raster.face, 0)]
    normals = np.where(hit[..., None], normals, 0.0).astype(np.float32)
    depth = np.where(hit, raster.depth, np.nan).astype(np.float32)
    return LabelMaps(organ=np.where(on_organ, index + 1, 0), ear=level(hierarchy.ear, not_awn),
                     spikelet=level(hierarchy.spikelet, not_awn), floret=level(hierarchy.floret, not_awn),
                     awn=level(hierarchy.awn, on_organ),
                     semantic=semantic, depth=depth, normals=normals,
                     leaf=None if hierarchy.leaf is None else level(hierarchy.leaf, on_organ),
                     stem=None if hierarchy.stem is None else level(hierarchy.stem, on_organ))


def instance_masks(ids: np.ndarray) -> dict[int, np.ndarray]:
    """Boolean mask of every non-zero id of an id map.

    Parameters
    ----------
    ids : (H, W) int

    Returns
    -------
    dict of int -> (H, W) bool
        In increasing id order.
    """
    return {int(i): ids == i for i in np.unique(ids) if i != 0}
