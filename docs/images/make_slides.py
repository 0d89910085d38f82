"""Render docs/images/slides.png: a pressed floret's triangles flattened, and flattened then slid.

    PYTHONPATH=src python docs/images/make_slides.py [--frames 100] [--out docs/images/slides.png]

The default ear (seed 0, collisions on) is grown; its last frame is pressed again as the run pressed
it, once with the slides of flattened vertices (``collisions.press_shape = "flatten"``, the default)
and once without them. The floret with the worst triangle of the flattening alone is drawn both ways,
seen along the normal of its deepest contact (so its flat contact face is seen whole), each triangle
coloured by its smallest angle. What to look for: flattened alone, a ring of slivers (red) where the
steep side of the pressed cap was compressed into the 0.05 mm band; slid, the same face with every
triangle's smallest angle over 16 degrees (half the template's 32) and the outline of the organ as it
was.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

import spica.collisions.contact as contact  # noqa: E402
import spica.pipeline.ear as ear  # noqa: E402
from spica.meshing.quality import triangle_angles  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]


def smallest_angles(vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """(m,) smallest corner angle of each triangle, degrees."""
    return triangle_angles(vertices, faces).min(axis=1)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=100)
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "images" / "slides.png")
    args = parser.parse_args()
    captured = []
    press = ear.press_contacts

    def keep_last(vertices, faces, vertex_organ, groups, gap, **options):
        captured[:] = [(np.array(vertices), faces, vertex_organ, groups, gap, options)]
        return press(vertices, faces, vertex_organ, groups, gap, **options)

    ear.press_contacts = keep_last
    run = ear.grow(seed=0, frames=args.frames)
    ear.press_contacts = press
    vertices, faces, vertex_organ, groups, gap, options = captured[0]
    options = {key: options[key] for key in ("shape", "parent", "present")}
    slid = press(vertices, faces, vertex_organ, groups, gap, **options)[0]
    relax, contact._relax = contact._relax, lambda *arguments: None
    flat = press(vertices, faces, vertex_organ, groups, gap, **options)[0]
    contact._relax = relax
    face_organ = vertex_organ[faces[:, 0]]
    florets = np.flatnonzero(run.organ_type[face_organ] == "floret")
    organ = face_organ[florets[np.argmin(smallest_angles(flat, faces[florets]))]]
    own = faces[face_organ == organ]
    shift = flat - vertices
    deepest = np.argmax(np.where(vertex_organ == organ, np.linalg.norm(shift, axis=1), -1.0))
    normal = shift[deepest] / np.linalg.norm(shift[deepest])
    across = np.cross(normal, [0.0, 0.0, 1.0] if abs(normal[2]) < 0.9 else [1.0, 0.0, 0.0])
    across /= np.linalg.norm(across)
    basis = np.stack([across, np.cross(normal, across)])
    figure, axes = plt.subplots(1, 2, figsize=(9.0, 4.8))
    for ax, points, title in ((axes[0], flat, "flattened alone"), (axes[1], slid, "flattened, then slid (default)")):
        angles = smallest_angles(points, own)
        # the side facing the contact only (the flattening moved the cap away from it, along normal)
        normals = np.cross(points[own[:, 1]] - points[own[:, 0]], points[own[:, 2]] - points[own[:, 0]])
        facing = normals @ normal < 0
        flat_2d = (points[own[facing]] - points[deepest]) @ basis.T
        collection = PolyCollection(flat_2d, array=angles[facing], cmap="RdYlGn", clim=(0, 40), edgecolors="k",
                                    linewidths=0.3)
        ax.add_collection(collection)
        ax.autoscale_view()
        ax.set_aspect("equal")
        ax.set_xticks([])
        ax.set_yticks([])
        ax.set_title(f"{title}\nworst angle {angles.min():.1f} deg", fontsize=10)
    figure.colorbar(collection, ax=axes, shrink=0.8, label="smallest angle of the triangle, degrees")
    figure.suptitle(f"{run.organ_name[organ]} at maturity, seen along its deepest contact's normal", fontsize=10)
    figure.savefig(args.out, dpi=110)


if __name__ == "__main__":
    main()
