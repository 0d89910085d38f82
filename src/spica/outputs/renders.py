"""Preview renders ``renders/<stage>_<view>.png`` with pyvista off-screen (EGL, no display).

Like the paper's Figures 5 to 8: the ear at every stage seen from the front, and the mature
ear from the front, the side and the top. Organs carry their stage colour (the pipeline's
linear RGB, converted to sRGB for the screen), are lit by a soft light kit with a little
ambient light, and stand on a neutral grey background. The camera is orthographic, looks at
the flat (distichous) face of the spike for ``front`` and along the spikelet rows for
``side``; the spike (florets, glumes, awns, rachis) fills the frame, so a long peduncle or a
leaf may run out of it. Every shot is centred on the spike it shows; front views of all stages
share one scale, so growth is visible. The top view leaves out the flag leaf and the peduncle,
which lie below the ear and would hide it.
"""

from __future__ import annotations

import os
from os import PathLike
from pathlib import Path
from typing import Callable, Iterable, Sequence

import numpy as np

from spica.outputs.gltf import vertex_normals
from spica.outputs.stages import stage_frames
from spica.run import EarRun

__all__ = ["render_views", "render_outputs", "view_directions", "linear_to_srgb", "VIEWS",
           "BACKGROUND", "DEFAULT_SIZE"]

VIEWS = ("front", "side", "top")
#: neutral grey, darker at the top: sRGB
BACKGROUND = ("#f2f2ef", "#d9d9d4")
#: (width, height) in pixels
DEFAULT_SIZE = (800, 1000)
#: organs the camera frames; the others may leave the picture
_FRAMED = ("floret", "glume", "awn", "rachis")
#: organs left out of the top view (they lie below the ear and would hide it)
_HIDDEN_FROM_TOP = ("leaf", "peduncle")
_MARGIN = 1.05


def linear_to_srgb(colour: np.ndarray) -> np.ndarray:
    """sRGB transfer function of linear RGB in [0, 1], same shape."""
    colour = np.clip(np.asarray(colour, dtype=np.float64), 0.0, 1.0)
    return np.where(colour <= 0.0031308, 12.92 * colour, 1.055 * colour ** (1 / 2.4) - 0.055)


def view_directions(run: EarRun, frame: int) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Camera (viewing direction, up) of each view, unit vectors.

    ``front`` looks at the spike's flat face: perpendicular to the principal horizontal axis
    of the spike's vertices at ``frame``, which is the line the spikelets alternate along;
    ``side`` looks along that axis and ``top`` down the culm.

    Returns
    -------
    dict of str -> ((3,) float64, (3,) float64)
    """
    points = _framed_points(run, frame)
    horizontal = points[:, :2] - points[:, :2].mean(axis=0)
    if len(horizontal) >= 2 and np.ptp(horizontal, axis=0).max() > 0:
        _, _, axes = np.linalg.svd(horizontal, full_matrices=False)
        spread = np.append(axes[0], 0.0)
    else:
        spread = np.array([1.0, 0.0, 0.0])
    # the sign comes from the data (the heavier side of the spread), not from the solver, so
    # turning the ear about its axis turns the camera with it
    skew = float(np.sum((horizontal @ spread[:2]) ** 3))
    if abs(skew) <= 1e-9 * float(np.sum(np.abs(horizontal @ spread[:2]) ** 3)):
        skew = spread[np.argmax(np.abs(spread))]
    spread *= np.sign(skew)
    up = np.array([0.0, 0.0, 1.0])
    front = np.cross(up, spread)  # looking along -front shows the spread left to right
    return {"front": (-front, up), "side": (-spread, up), "top": (-up, -front)}


def _framed_points(run: EarRun, frame: int) -> np.ndarray:
    present = run.present[frame]
    framed = present & np.isin(run.organ_type, _FRAMED)
    if not framed.any():
        framed = present if present.any() else np.ones_like(present)
    return run.vertices[frame][framed[run.vertex_organ]].astype(np.float64)


def _extent(points: np.ndarray, direction: np.ndarray, up: np.ndarray) -> tuple[np.ndarray, float, float]:
    right = np.cross(direction, up)
    along_right, along_up = points @ right, points @ up
    centre_right = 0.5 * (along_right.min() + along_right.max())
    centre_up = 0.5 * (along_up.min() + along_up.max())
    depth = points @ direction
    centre = (centre_right * right + centre_up * up
              + 0.5 * (depth.min() + depth.max()) * direction)
    return centre, 0.5 * np.ptp(along_right), 0.5 * np.ptp(along_up)


def _scale_bar(plotter, pyvista, centre, direction, up, half_height, aspect, size) -> None:
    """A black bar of a round length in mm at the lower right, with its length written above."""
    half_width = half_height * aspect
    length = max([step for step in (0.5, 1, 2, 5, 10, 20, 50, 100) if step <= 0.3 * half_width],
                 default=0.5)
    right = np.cross(direction, up)
    margin = 0.06 * half_width
    start_right, start_up = half_width - margin - length, -half_height + margin
    start = centre + start_right * right + start_up * up - 0.5 * half_height * direction
    plotter.add_mesh(pyvista.Line(start, start + length * right), color="#202020", line_width=4, render=False)
    width, height = size
    pixel_x = (start_right + half_width) / (2 * half_width) * width
    pixel_y = (start_up + half_height) / (2 * half_height) * height + 8
    plotter.add_text(f"{length:g} mm", position=(pixel_x, pixel_y), font_size=10, color="#202020", render=False)


def render_views(run: EarRun, shots: Sequence[tuple[int, str, Path, str]], *,
                 size: tuple[int, int] = DEFAULT_SIZE, shared_scale: Iterable[int] = (),
                 progress: Callable[[float], None] | None = None) -> list[Path]:
    """Render ``shots`` with one off-screen plotter.

    Parameters
    ----------
    run : EarRun
        The grown ear.
    shots : sequence of (frame, view, path, label)
        What to render: frame index, one of :data:`VIEWS`, the PNG to write, a caption.
    size : (int, int), default: (800, 1000)
        Image width and height in pixels.
    shared_scale : iterable of int
        Frames whose ``front`` shots share one camera scale (fitted to all of them).
    progress : callable, optional
        Called with the fraction of shots done.

    Returns
    -------
    list of Path
        The PNG files, in ``shots`` order.
    """
    os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    import pyvista

    width, height = size
    aspect = width / height
    last = max((frame for frame, *_ in shots), default=0)
    directions = view_directions(run, last)
    shared = sorted(set(shared_scale))
    front = directions["front"]
    # the largest of the stages' own half extents: one scale that fits each of them
    shared_half = np.max([_extent(_framed_points(run, frame), *front)[1:] for frame in shared], axis=0) \
        if shared else None
    written = []
    plotter = pyvista.Plotter(off_screen=True, window_size=[width, height], lighting="light kit")
    try:
        plotter.set_background(BACKGROUND[0], top=BACKGROUND[1])
        plotter.enable_anti_aliasing("ssaa")
        for number, (frame, view, path, label) in enumerate(shots):
            if view not in directions:
                raise ValueError(f"unknown view {view!r} (expected one of {', '.join(VIEWS)})")
            plotter.clear_actors()
            keep = run.present[frame, run.vertex_organ[run.faces[:, 0]]]
            if view == "top":
                # seen from above, the flag leaf below the ear would fill the picture
                keep &= ~np.isin(run.organ_type, _HIDDEN_FROM_TOP)[run.vertex_organ[run.faces[:, 0]]]
            faces = run.faces[keep]
            points = run.vertices[frame].astype(np.float64)
            mesh = pyvista.PolyData(points, np.hstack([np.full((len(faces), 1), 3), faces]).ravel())
            mesh.point_data["colour"] = np.round(
                255 * linear_to_srgb(run.organ_colour[frame, run.vertex_organ])).astype(np.uint8)
            mesh.point_data["normals"] = vertex_normals(points, faces)
            mesh.point_data.active_normals_name = "normals"
            plotter.add_mesh(mesh, scalars="colour", rgb=True, ambient=0.22, diffuse=0.85,
                             specular=0.12, specular_power=18.0, interpolation="gouraud", render=False)
            direction, up = directions[view]
            # every shot is centred on its own ear; front views of the stages share one scale
            centre, half_right, half_up = _extent(_framed_points(run, frame), direction, up)
            if view == "front" and frame in shared:
                half_right, half_up = shared_half
            camera = plotter.camera
            camera.parallel_projection = True
            distance = 4.0 * (half_right + half_up + 1.0)
            camera.focal_point = tuple(centre)
            camera.position = tuple(centre - distance * direction)
            camera.up = tuple(up)
            camera.parallel_scale = _MARGIN * max(half_up, half_right / aspect, 1e-3)
            _scale_bar(plotter, pyvista, centre, direction, up, camera.parallel_scale, aspect, size)
            plotter.reset_camera_clipping_range()
            if label:
                plotter.add_text(label, position="upper_left", font_size=13, color="#303030", render=False)
            path = Path(path)
            plotter.render()
            plotter.screenshot(str(path))
            written.append(path)
            if progress is not None:
                progress((number + 1) / len(shots))
    finally:
        plotter.close()
    return written


def render_outputs(run: EarRun, folder: str | PathLike, *, size: tuple[int, int] = DEFAULT_SIZE,
                   progress: Callable[[float], None] | None = None) -> list[Path]:
    """Write ``<stage>_front.png`` for every stage and ``maturity_side/top.png`` into ``folder``.

    When the run does not reach maturity, its last stage gets the three views.

    Returns
    -------
    list of Path
        The PNG files.
    """
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    frames = stage_frames(run)
    if not frames:
        frames = {"frame_0": 0}
    shots = []
    for stage, frame in frames.items():
        caption = (f"{stage}   Z{run.zadoks[frame]:.0f}   "
                   f"{run.thermal_time[frame]:.0f} \N{DEGREE SIGN}Cd after heading")
        shots.append((frame, "front", folder / f"{stage}_front.png", caption))
    final_stage, final_frame = list(frames.items())[-1]
    for view in VIEWS[1:]:
        shots.append((final_frame, view, folder / f"{final_stage}_{view}.png", f"{final_stage}, {view}"))
    return render_views(run, shots, size=size, shared_scale=frames.values(), progress=progress)
