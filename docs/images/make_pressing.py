"""Render docs/images/pressing.png: sections of the default ear at maturity pressed three ways.

    PYTHONPATH=src python docs/images/make_pressing.py [--frames 100] [--out docs/images/pressing.png]

The default ear (seed 0, collisions on) is grown with each ``collisions.press_shape``: ``"plane"``
(what the ear was pressed with before 0.2), ``"flatten"`` (the default) and ``"squash"``. Each row
cuts its mature spike across at three heights (0.3, 0.5 and 0.7 of the spike, along its axis) and
draws the section curves of florets, glumes and rachis; florets that cross themselves (spica's
exact self-test) are drawn in red. What to look for: snapped onto the plane, florets fold (red,
with section curves that cross or double back); flattened, the same florets lie flush where they
press, as snapped, with no fold; squashed, whole florets shrink and touch at points, leaving
separate islands (the section, and so the ear's measured volume, falls by about 40 %).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import LineCollection  # noqa: E402

from spica.ccd.intersections import self_intersecting_faces  # noqa: E402
from spica.config import Config  # noqa: E402
from spica.measure.profile import spike_axis  # noqa: E402
from spica.measure.sections import section_segments  # noqa: E402
from spica.pipeline.ear import grow  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
SHAPES = (("plane", "snapped onto the plane (before 0.2)"), ("flatten", "flattened (the default)"),
          ("squash", "squashed"))
HEIGHTS = (0.3, 0.5, 0.7)
COLOURS = {"floret": "#3b6fb6", "glume": "#c98a2b", "rachis": "#222222"}


def _basis(axis: np.ndarray) -> np.ndarray:
    """(3, 3) rows x', y', z' = axis, x' the file's x made perpendicular to the axis."""
    across = np.array([1.0, 0.0, 0.0]) - axis[0] * axis
    across /= np.linalg.norm(across)
    return np.stack([across, np.cross(axis, across), axis])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--frames", type=int, default=100)
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "images" / "pressing.png")
    args = parser.parse_args()
    figure, axes = plt.subplots(len(SHAPES), len(HEIGHTS), figsize=(3.2 * len(HEIGHTS), 3.0 * len(SHAPES)))
    for row, (shape, title) in enumerate(SHAPES):
        run = grow(Config().with_values(collisions__press_shape=shape), seed=0, frames=args.frames)
        last = run.n_frames - 1
        vertices = np.asarray(run.vertices[last], dtype=np.float64)
        faces = np.asarray(run.faces, dtype=np.int64)
        face_organ = np.asarray(run.vertex_organ)[faces[:, 0]]
        kind = run.organ_type[face_organ]
        spike = np.isin(kind, tuple(COLOURS)) & run.present[last][face_organ]
        crossing = self_intersecting_faces(vertices, faces[spike], face_organ[spike], len(run.organ_type),
                                           first_only=True)
        folded = set(crossing[:, 0].tolist())
        axis = spike_axis(vertices, faces, run.vertex_organ, run.organ_type, run.present[last])
        used = np.unique(faces[spike])
        aligned = (vertices - vertices[used].mean(axis=0)) @ _basis(axis).T
        low, high = aligned[used, 2].min(), aligned[used, 2].max()
        for column, height in enumerate(HEIGHTS):
            ax = axes[row, column]
            plane = np.array([low + height * (high - low)])
            for organ in np.unique(face_organ[spike]):
                own = faces[spike & (face_organ == organ)]
                _, segments = section_segments(aligned, own, plane)
                if len(segments) == 0:
                    continue
                colour = "#d62728" if organ in folded else COLOURS[run.organ_type[organ]]
                ax.add_collection(LineCollection(segments.reshape(-1, 2, 2), colors=colour,
                                                 linewidths=1.4 if organ in folded else 0.8))
            ax.set_xlim(-13, 13)
            ax.set_ylim(-12, 12)
            ax.set_aspect("equal")
            ax.set_xticks([])
            ax.set_yticks([])
            if row == 0:
                ax.set_title(f"{height:.1f} of the spike", fontsize=10)
            if column == 0:
                ax.set_ylabel(f"{title}\n{len(folded)} florets folded", fontsize=9)
        ax.plot([6, 11], [-11, -11], color="k", lw=2)
        ax.text(8.5, -10.2, "5 mm", ha="center", fontsize=8)
    figure.tight_layout()
    figure.savefig(args.out, dpi=110)


if __name__ == "__main__":
    main()
