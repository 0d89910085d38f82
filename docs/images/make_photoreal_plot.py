"""Render docs/images/photoreal-plot.png: a small plot from above at anthesis and maturity, preview and photoreal.

    PYTHONPATH=src python docs/images/make_photoreal_plot.py [--plot PLOT_DIR] [--size 480] [--samples 32]
                                                             [--out docs/images/photoreal-plot.png]

Every picture is ``spica render PLOT_DIR --camera gwhd --frame K`` of one plot, with ``--engine
preview`` and ``--engine photoreal``: the same camera and the same triangles, so the two pictures of a
frame register pixel for pixel (the labels are the preview's raster). Without ``--plot`` a small plot
is grown first (0.3 m x 0.3 m, the default rows and density, 4 frames, draft, seed 1: the plot frame
1 is past anthesis, frame 3 maturity). What to look for, against photographs of a wheat field from
above: green leaves and ears at anthesis with the soil showing between the rows, straw-gold ears and
dead, browner blades at maturity; the sun's shadows on the soil and between the leaves (the preview
draws none).
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from PIL import Image  # noqa: E402

from spica.commands.render import render_command  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
FRAMES = (1, 3)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--plot", default=None, help="a spica plot folder (default: grow a small plot)")
    parser.add_argument("--size", type=int, default=480, help="side of every picture in pixels")
    parser.add_argument("--samples", type=int, default=32, help="photoreal samples per pixel")
    parser.add_argument("--out", default=str(ROOT / "docs" / "images" / "photoreal-plot.png"))
    options = parser.parse_args()
    with tempfile.TemporaryDirectory() as folder:
        plot = options.plot
        if plot is None:
            from spica.commands.plot import plot_command

            plot = str(Path(folder) / "plot")
            plot_command(settings=("plot.width=0.3", "plot.length=0.3"), out=plot, frames=4, quality="draft",
                         seed=1, render=False, workers=1)
        pictures = {}
        for engine in ("preview", "photoreal"):
            for frame in FRAMES:
                out = Path(folder) / f"{engine}-{frame}"
                render_command(plot, out, camera="gwhd", frame=frame, size=(options.size, options.size),
                               engine=engine, samples=options.samples, variant="scalar_rgb")
                entry = json.loads((out / "cameras.json").read_text())["cameras"][0]
                pictures[engine, frame] = entry["thermal_time"], Image.open(out / entry["image"]).copy()
    fig, axes = plt.subplots(1, 2 * len(FRAMES), figsize=(2.4 * 2 * len(FRAMES), 2.6))
    for column, (frame, engine) in enumerate((f, e) for f in FRAMES for e in ("preview", "photoreal")):
        thermal_time, image = pictures[engine, frame]
        axes[column].imshow(image)
        axes[column].set_title(f"{engine}{f', {options.samples} spp' if engine == 'photoreal' else ''}: "
                               f"{thermal_time:.0f} °Cd after heading", fontsize=8)
        axes[column].axis("off")
    fig.subplots_adjust(left=0.005, right=0.995, bottom=0.01, top=0.9, wspace=0.03)
    fig.savefig(options.out, dpi=120)


if __name__ == "__main__":
    main()
