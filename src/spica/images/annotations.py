"""Annotations in the formats detectors load: COCO JSON, YOLO text files, the GWHD 2021 CSV.

Instances come from the label maps of :mod:`spica.images.labels`, so every mask is exactly the
pixels of its instance in the picture:

- ``wheat head``: the spike of an ear (florets, glumes and rachis; not its awns), with the
  spikelet and grain counts of the whole ear;
- ``spikelet``: the glumes and florets of one spikelet;
- ``grain``: a floret that carries a grain at the frame shown (its hull is what a camera sees
  of the grain).

The visible fraction of an instance is its visible pixels over the pixels its own triangles
cover alone (no occluder); a head's in-image fraction is the part of that unoccluded projection
that falls inside the image, which the GWHD border rule keeps or drops (David et al. 2020,
Plant Phenomics 2020:3521852: heads cut by the border with less than 30 % visible are not
labelled; a setting here).

COCO masks are compressed RLE (Lin et al. 2014, the encoding of the ``pycocotools`` API),
boxes ``[x, y, width, height]`` in pixel-edge coordinates (the tight box of the mask: a mask on
columns 3 to 5 has x = 3 and width = 3). YOLO lines are ``class x_centre y_centre width height``
as fractions of the image, and for segmentation ``class x1 y1 x2 y2 ...`` (Ultralytics' formats). The GWHD 2021 CSV has ``image_name,
BoxesString, domain`` with ``x_min y_min x_max y_max`` boxes joined by ``;`` or ``no_box``, as
the WILDS loader of GWHD 2021 reads it (Koh et al. 2021, ``globalwheat_dataset.py``).
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Sequence

import numpy as np

from spica.atomic import write_atomic
from spica.images.camera import Camera
from spica.images.labels import EarHierarchy, rasterize
from spica.run import STAGES, EarRun

__all__ = ["CATEGORIES", "Instance", "SceneOrgans", "rle_encode", "rle_decode", "mask_box", "scene_instances", "ear_organs",
           "image_instances", "image_record", "coco_document", "yolo_lines", "yolo_polygon_lines", "mask_polygon",
           "gwhd_boxes_string", "write_annotations", "stage_at"]

#: COCO categories: (id, name); YOLO classes are id - 1
CATEGORIES = ((1, "wheat head"), (2, "spikelet"), (3, "grain"))
#: the unoccluded projection of an instance cut by the border is rasterized on a canvas at most
#: this many times the image's side
_CANVAS_LIMIT = 4


@dataclass(frozen=True, eq=False)
class Instance:
    """One labelled instance of one image.

    Attributes
    ----------
    category : int
        Id in :data:`CATEGORIES`.
    organs : tuple of str
        Its organ names, exactly as ``organ_name`` of ``ear_frames.npz`` (``<plant>.<culm>.<organ>``
        in a plot).
    mask : (h, w) bool
        Its visible pixels within its tight box (the box's rows and columns, from ``origin``).
    origin : (int, int)
        Row and column of the box's top-left pixel in the image.
    image_size : (int, int)
        The image's (height, width).
    visible_fraction : float
        Visible pixels over the pixels it would cover with nothing in front of it.
    in_image_fraction : float
        Part of its unoccluded projection inside the image (1 unless the border cuts it).
    spikelets, grains : int or None
        Counts of the instance (a head: its ear's; a spikelet: 1 and its grains; a grain: 1);
        grains None when the run's florets cannot be told (no ``run.json``).
    """

    category: int
    organs: tuple[str, ...]
    mask: np.ndarray
    origin: tuple[int, int]
    image_size: tuple[int, int]
    visible_fraction: float
    in_image_fraction: float
    spikelets: int
    grains: int | None

    @property
    def area(self) -> int:
        return int(self.mask.sum())

    @property
    def box(self) -> tuple[int, int, int, int]:
        """Tight box ``(x, y, width, height)`` in pixel-edge coordinates (as :func:`mask_box`)."""
        x, y, w, h = mask_box(self.mask)
        return x + self.origin[1], y + self.origin[0], w, h

    def full_mask(self) -> np.ndarray:
        """(H, W) bool: the mask in the whole image."""
        out = np.zeros(self.image_size, dtype=bool)
        (row, column), (h, w) = self.origin, self.mask.shape
        out[row:row + h, column:column + w] = self.mask
        return out

    def rle(self) -> dict:
        """COCO compressed RLE of the mask in the whole image (:func:`rle_encode`)."""
        return rle_encode(self.mask, origin=self.origin, shape=self.image_size)


@dataclass(frozen=True, eq=False)
class SceneOrgans:
    """The organs a scene's ``face_organ`` points into: what the instances are made of.

    Attributes
    ----------
    names : (k,) str
        ``organ_name`` of an ear, ``<plant>.<culm>.<organ>`` in a plot.
    types : (k,) str
    present : (k,) bool
        Shown at the frame.
    hierarchy : EarHierarchy
        Head (``ear``), spikelet, floret and awn ids of every organ.
    grain : (k,) bool or None
        Florets that carry a grain at the frame; None when they cannot be told.
    """

    names: np.ndarray
    types: np.ndarray
    present: np.ndarray
    hierarchy: EarHierarchy
    grain: np.ndarray | None


def stage_at(zadoks: float) -> str:
    """The named stage (:data:`spica.run.STAGES`) a Zadoks code has reached."""
    reached = [name for name, code in STAGES.items() if zadoks >= code - 1e-9]
    return reached[-1] if reached else "before heading"


def rle_encode(mask: np.ndarray, *, origin: tuple[int, int] = (0, 0), shape: tuple[int, int] | None = None) -> dict:
    """COCO compressed run-length encoding of a mask.

    Parameters
    ----------
    mask : (H, W) bool
        The mask, or with ``shape`` the part of it in a box whose top-left pixel is ``origin``
        (row, column); the image outside the box is empty.
    origin : (int, int), default: (0, 0)
    shape : (int, int), optional
        The image's (height, width); default the mask's.

    Returns
    -------
    dict
        ``{"size": [H, W], "counts": str}``: runs of the column-major pixels, zeros first,
        each run as a difference to the run two before (after the third) in 5-bit groups of
        characters from 48 on (the scheme of the COCO API's ``rleToString``).
    """
    mask = np.asarray(mask, dtype=bool)
    height, width = mask.shape if shape is None else shape
    rows, columns = mask.shape
    # a row of zeros above and below the box: no run of the box joins the next column's
    padded = np.zeros((rows + 2, columns), dtype=bool)
    padded[1:-1] = mask
    flat = padded.ravel(order="F")
    changes = np.flatnonzero(flat[1:] != flat[:-1]) + 1
    column, row = np.divmod(changes, rows + 2)
    positions = (column + origin[1]) * height + row - 1 + origin[0]
    # a box as tall as the image: a run ending at the foot of a column and one starting at the head of
    # the next are one run of the image (an end and a start at the same pixel cancel)
    same = np.flatnonzero(positions[1:] == positions[:-1])
    positions = np.delete(positions, np.concatenate([same, same + 1]))
    positions = positions[positions < height * width]
    edges = np.concatenate([[0], positions, [height * width]])
    counts = np.diff(edges).tolist()
    characters = []
    for i, count in enumerate(counts):
        x = count - counts[i - 2] if i > 2 else count
        more = True
        while more:
            c = x & 0x1F
            x >>= 5
            more = (x != -1) if c & 0x10 else (x != 0)
            if more:
                c |= 0x20
            characters.append(chr(c + 48))
    return {"size": [int(height), int(width)], "counts": "".join(characters)}


def rle_decode(rle: dict) -> np.ndarray:
    """(H, W) bool mask of a compressed RLE (the inverse of :func:`rle_encode`)."""
    height, width = rle["size"]
    counts: list[int] = []
    text = rle["counts"]
    position = 0
    while position < len(text):
        x, shift, more = 0, 0, True
        while more:
            c = ord(text[position]) - 48
            x |= (c & 0x1F) << (5 * shift)
            more = bool(c & 0x20)
            position += 1
            shift += 1
            if not more and c & 0x10:
                x |= -1 << (5 * shift)
        if len(counts) > 2:
            x += counts[-2]
        counts.append(x)
    flat = np.zeros(height * width, dtype=bool)
    edges = np.cumsum([0] + counts)
    for start, stop in zip(edges[1::2], edges[2::2]):
        flat[start:stop] = True
    return flat.reshape((width, height)).T


def mask_box(mask: np.ndarray) -> tuple[int, int, int, int]:
    """Tight box ``(x, y, width, height)`` of a non-empty mask in pixel-edge coordinates."""
    columns = np.flatnonzero(mask.any(axis=0))
    rows = np.flatnonzero(mask.any(axis=1))
    return int(columns[0]), int(rows[0]), int(columns[-1] - columns[0] + 1), int(rows[-1] - rows[0] + 1)


class _OwnCoverage:
    """What a set of organs' own triangles cover with nothing in front: pixels inside the image, and
    the part of their whole projection (beyond the border too, on a canvas of at most
    :data:`_CANVAS_LIMIT` image sides) inside it.

    Each set is rasterized alone on a canvas of its own box, so the cost follows the set's size, not
    the image's or the scene's."""

    def __init__(self, scene, camera: Camera) -> None:
        self.scene, self.camera = scene, camera
        self.order = np.argsort(scene.face_organ, kind="stable")
        self.sorted = scene.face_organ[self.order]

    def __call__(self, organs: np.ndarray) -> tuple[int, float]:
        camera = self.camera
        starts = np.searchsorted(self.sorted, organs, side="left")
        stops = np.searchsorted(self.sorted, organs, side="right")
        chosen = self.scene.faces[np.concatenate([self.order[a:b] for a, b in zip(starts, stops)])]
        if not len(chosen):
            return 0, 1.0
        used, local = np.unique(chosen, return_inverse=True)
        points = self.scene.vertices[used]
        pixels, depth = camera.project(points)
        pixels = pixels[depth > 0]
        if not len(pixels):
            return 0, 1.0
        size = np.array([camera.width, camera.height])
        reach = (_CANVAS_LIMIT - 1) * size // 2
        low = np.maximum(np.floor(pixels.min(axis=0)).astype(int), -reach)
        high = np.minimum(np.ceil(pixels.max(axis=0)).astype(int), size - 1 + reach)
        if (high < low).any():
            return 0, 1.0
        K = camera.K.copy()
        K[0, 2] -= low[0]
        K[1, 2] -= low[1]
        canvas = Camera(K, camera.world_to_camera, int(high[0] - low[0] + 1), int(high[1] - low[1] + 1))
        hit = rasterize(points, local.reshape(-1, 3), canvas, barycentric=False).hit
        first = np.maximum(-low, 0)
        last = np.minimum(size - low, high - low + 1)
        inside = int(hit[first[1]:last[1], first[0]:last[0]].sum()) if (last > first).all() else 0
        total = int(hit.sum())
        return inside, (inside / total if total else 1.0)


def _grouped(ids: np.ndarray, chosen: np.ndarray) -> dict[int, np.ndarray]:
    """The organs (indices) of every non-zero id among the ``chosen`` organs, in id order."""
    organs = np.flatnonzero(chosen & (ids > 0))
    values = ids[organs]
    order = np.argsort(values, kind="stable")
    unique, first = np.unique(values[order], return_index=True)
    return {int(i): organs[order[a:b]] for i, a, b in zip(unique, first, np.append(first[1:], len(order)))}


def scene_instances(image, organs: SceneOrgans) -> list[Instance]:
    """The instances of one rendered image, heads first, then spikelets, then grains.

    Parameters
    ----------
    image : RenderedImage
        Of :mod:`spica.commands.render` (its camera, scene and label maps).
    organs : SceneOrgans
        The organs ``image.scene.face_organ`` points into.

    Instances with no visible pixel are left out (COCO has no empty masks).
    """
    from scipy import ndimage

    maps, camera = image.maps, image.camera
    hierarchy, present, names = organs.hierarchy, organs.present, organs.names
    not_awn = hierarchy.awn == 0
    coverage = _OwnCoverage(image.scene, camera)
    image_size = (camera.height, camera.width)
    instances = []

    def grain_count(members):
        return None if organs.grain is None else int(organs.grain[members].sum())

    def add(category, ids, boxes, number, members, spikelets, grains, border=False):
        box = boxes[number - 1] if number - 1 < len(boxes) else None
        if box is None:
            return
        mask = ids[box] == number
        inside, in_image = coverage(members)
        instances.append(Instance(category=category, organs=tuple(str(n) for n in names[members]), mask=mask,
                                  origin=(box[0].start, box[1].start), image_size=image_size,
                                  visible_fraction=float(mask.sum()) / max(inside, 1),
                                  in_image_fraction=in_image if border else 1.0, spikelets=spikelets,
                                  grains=grains))

    boxes = ndimage.find_objects(maps.ear)
    for head, members in _grouped(hierarchy.ear, present & not_awn).items():
        spikelets = len(np.unique(hierarchy.spikelet[members][hierarchy.spikelet[members] > 0]))
        add(1, maps.ear, boxes, head, members, spikelets, grain_count(members), border=True)
    boxes = ndimage.find_objects(maps.spikelet)
    for spikelet, members in _grouped(hierarchy.spikelet, present & not_awn).items():
        add(2, maps.spikelet, boxes, spikelet, members, 1, grain_count(members))
    if organs.grain is not None:
        boxes = ndimage.find_objects(maps.floret)
        for organ in np.flatnonzero(organs.grain & present & (organs.types == "floret")):
            add(3, maps.floret, boxes, int(hierarchy.floret[organ]), np.array([organ]), 0, 1)
    return instances


def ear_organs(run: EarRun, frame: int, hierarchy: EarHierarchy, grains: np.ndarray | None) -> SceneOrgans:
    """The :class:`SceneOrgans` of one frame of an ear (``grains``: (T, k) bool or None)."""
    return SceneOrgans(names=run.organ_name, types=run.organ_type, present=run.present[frame], hierarchy=hierarchy,
                       grain=None if grains is None else grains[frame])


def image_instances(image, run: EarRun, hierarchy: EarHierarchy, grains: np.ndarray | None) -> list[Instance]:
    """:func:`scene_instances` of an image of an ear.

    Parameters
    ----------
    image : RenderedImage
        Of :mod:`spica.commands.render`.
    run : EarRun
    hierarchy : EarHierarchy
    grains : (T, k) bool or None
        Florets with a grain at every frame (:func:`spica.commands.render.grain_florets`).
    """
    return scene_instances(image, ear_organs(run, image.frame, hierarchy, grains))


def image_record(frame: int, thermal_time: float, zadoks: float) -> dict:
    """What the COCO entry of an image says of the moment it shows."""
    return {"frame": int(frame), "thermal_time": float(thermal_time), "zadoks": float(zadoks),
            "stage": stage_at(float(zadoks))}


def coco_document(images: Sequence, instances: Sequence[Sequence[Instance]], records: Sequence[dict]) -> dict:
    """The COCO document of rendered images and their instances.

    Every image records its frame, thermal time, Zadoks code and stage (``records``, of
    :func:`image_record`, one per image); every annotation its
    RLE mask, box, area, ``organs``, ``stage``, ``spikelets``, ``grains``,
    ``visible_fraction`` and ``in_image_fraction``.
    """
    coco_images, annotations = [], []
    for number, (image, found, record) in enumerate(zip(images, instances, records), start=1):
        coco_images.append({"id": number, "file_name": f"{image.name}/rgb.png", "width": image.camera.width,
                            "height": image.camera.height, **record})
        for instance in found:
            annotations.append({
                "id": len(annotations) + 1, "image_id": number, "category_id": instance.category,
                "segmentation": instance.rle(), "area": instance.area,
                "bbox": list(instance.box), "iscrowd": 0, "organs": list(instance.organs),
                "stage": record["stage"], "spikelets": instance.spikelets, "grains": instance.grains,
                "visible_fraction": round(instance.visible_fraction, 6),
                "in_image_fraction": round(instance.in_image_fraction, 6)})
    return {"info": {"description": "spica synthetic images", "version": "1.0"},
            "images": coco_images, "annotations": annotations,
            "categories": [{"id": i, "name": name, "supercategory": "wheat"} for i, name in CATEGORIES]}


def _kept(instance: Instance, border_rule: float) -> bool:
    return instance.category != 1 or instance.in_image_fraction >= border_rule


def yolo_lines(instances: Sequence[Instance], width: int, height: int, border_rule: float) -> list[str]:
    """YOLO box lines ``class xc yc w h`` (fractions of the image) of the kept instances."""
    lines = []
    for instance in instances:
        if not _kept(instance, border_rule):
            continue
        x, y, w, h = instance.box
        lines.append(f"{instance.category - 1} {(x + w / 2) / width:.6f} {(y + h / 2) / height:.6f} "
                     f"{w / width:.6f} {h / height:.6f}")
    return lines


def mask_polygon(mask: np.ndarray) -> np.ndarray:
    """Outline of the largest connected piece of a mask, in pixel-edge coordinates.

    The contour at level 1/2 of the mask sampled at pixel centres (contourpy, matplotlib's
    contouring library), so it runs half-way between a mask pixel and its outside neighbour.

    Parameters
    ----------
    mask : (H, W) bool, not empty

    Returns
    -------
    (n, 2) float64
        ``(x, y)`` vertices, ``x`` from the image's left edge, ``y`` from its top edge.
    """
    import contourpy

    padded = np.pad(np.asarray(mask, dtype=np.float64), 1)
    lines = contourpy.contour_generator(z=padded, name="serial", corner_mask=False).lines(0.5)

    def area(line: np.ndarray) -> float:
        x, y = line[:, 0], line[:, 1]
        return 0.5 * abs(float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1))))

    outline = max(lines, key=area)
    # padded index i is pixel centre i - 1, whose pixel-edge coordinate is i - 1 + 0.5
    return outline - 0.5


def yolo_polygon_lines(instances: Sequence[Instance], width: int, height: int, border_rule: float) -> list[str]:
    """YOLO segmentation lines ``class x1 y1 x2 y2 ...`` (fractions of the image) of the kept instances:
    the outline of each mask's largest piece (:func:`mask_polygon`)."""
    lines = []
    for instance in instances:
        if not _kept(instance, border_rule):
            continue
        outline = mask_polygon(instance.mask) + [instance.origin[1], instance.origin[0]]
        if outline[0].tolist() == outline[-1].tolist():
            outline = outline[:-1]
        scaled = np.clip(outline / [width, height], 0.0, 1.0)
        lines.append(f"{instance.category - 1} " + " ".join(f"{x:.6f} {y:.6f}" for x, y in scaled))
    return lines


def gwhd_boxes_string(instances: Sequence[Instance], border_rule: float) -> str:
    """The GWHD 2021 ``BoxesString`` of the heads kept by the border rule, or ``no_box``."""
    boxes = []
    for instance in instances:
        if instance.category == 1 and _kept(instance, border_rule):
            x, y, w, h = instance.box
            boxes.append(f"{x} {y} {x + w} {y + h}")
    return ";".join(boxes) if boxes else "no_box"


def write_annotations(images: Sequence, instances: Sequence[Sequence[Instance]], records: Sequence[dict],
                      out: Path, *, border_rule: float = 0.3) -> None:
    """Write ``coco.json``, ``yolo/`` (boxes) and ``yolo-seg/`` (polygons), each with ``images/``,
    ``labels/`` and ``data.yaml``, and ``gwhd.csv`` into ``out``.

    ``instances`` and ``records`` are each image's (:func:`scene_instances`, :func:`image_record`).
    YOLO finds an image's labels by the path (``images`` -> ``labels``), so each YOLO folder's
    ``images`` holds a copy of every ``rgb.png``.
    """
    text = json.dumps(coco_document(images, instances, records), separators=(",", ":")) + "\n"
    write_atomic(out / "coco.json", text.encode("utf-8"))
    names = "".join(f"  {i - 1}: {name}\n" for i, name in CATEGORIES)
    for folder, lines_of in (("yolo", yolo_lines), ("yolo-seg", yolo_polygon_lines)):
        yolo = out / folder
        (yolo / "images").mkdir(parents=True, exist_ok=True)
        (yolo / "labels").mkdir(exist_ok=True)
        for image, found in zip(images, instances):
            lines = lines_of(found, image.camera.width, image.camera.height, border_rule)
            write_atomic(yolo / "labels" / f"{image.name}.txt", "".join(line + "\n" for line in lines).encode())
            write_atomic(yolo / "images" / f"{image.name}.png", (out / image.name / "rgb.png").read_bytes())
        write_atomic(yolo / "data.yaml",
                     f"# paths relative to this file's folder\ntrain: images\nval: images\nnames:\n{names}".encode())
    rows = ["image_name,BoxesString,domain"]
    for image, found in zip(images, instances):
        rows.append(f"{image.name}/rgb.png,{gwhd_boxes_string(found, border_rule)},spica_{image.camera.name}")
    write_atomic(out / "gwhd.csv", ("\n".join(rows) + "\n").encode())
