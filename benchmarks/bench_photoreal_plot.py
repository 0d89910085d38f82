"""A photoreal ``gwhd`` image of a plot at small sizes (issue 28): the time per image, and what it is made of.

The plot is ``$SPICA_BENCH_PLOT`` (a ``spica plot`` folder) or, without it, a small one grown here
(0.3 m x 0.3 m, draft, 4 frames, seed 1), shown at its last frame (maturity) from above with the
``gwhd`` preset, path-traced by Mitsuba's ``scalar_rgb`` variant on the CPU. For each size, the median
of 2 rounds: the scene (:func:`spica.images.plot_scene.plot_scene`, every culm's organs and the soil),
then :func:`spica.commands.render.photoreal_plot_frame` at 1 sample per pixel (about Mitsuba's scene
set-up: meshes, textures, its BVH) and at 16 samples; the difference over the 15 more samples is the
cost of one sample per pixel, from which the time at other sample counts follows.
"""

import os
import statistics
import tempfile
import time
from pathlib import Path

#: image sides (pixels) and samples per pixel measured
SIZES = (128, 256, 512)
SAMPLES = (1, 16)


def _plot_folder() -> Path:
    given = os.environ.get("SPICA_BENCH_PLOT")
    if given:
        return Path(given)
    from spica.commands.plot import plot_command

    out = Path(tempfile.mkdtemp(prefix="spica-bench-plot-")) / "plot"
    plot_command(settings=("plot.width=0.3", "plot.length=0.3"), out=str(out), frames=4, quality="draft", seed=1,
                 render=False, workers=1)
    return out


def main() -> None:
    from spica.commands.render import photoreal_plot_frame, plot_camera, plot_ear_flowering
    from spica.images.photoreal import Quality
    from spica.images.plot_scene import plot_scene
    from spica.images.shading import DEFAULT_LIGHTING
    from spica.outputs.plot_frames import read_plot_folder

    run, _ = read_plot_folder(_plot_folder())
    frame = run.n_frames - 1
    flowering = plot_ear_flowering(run)
    started = time.perf_counter()
    drawn = plot_scene(run, frame)
    scene_seconds = time.perf_counter() - started
    print(f"plot: {int(run.culm_kept.sum())} culms, {len(drawn.scene.faces):,} triangles at frame {frame}; "
          f"scene {scene_seconds:.2f} s; Mitsuba scalar_rgb, gwhd preset from above")
    for side in SIZES:
        camera = plot_camera(run, frame, "gwhd", size=(side, side), rng=None)
        seconds = {}
        for samples in SAMPLES:
            rounds = []
            for _ in range(2):
                mark = time.perf_counter()
                photoreal_plot_frame(run, frame, drawn, camera, DEFAULT_LIGHTING,
                                     Quality(samples=samples, variant="scalar_rgb"), flowering=flowering)
                rounds.append(time.perf_counter() - mark)
            seconds[samples] = statistics.median(rounds)
        per_sample = (seconds[SAMPLES[-1]] - seconds[SAMPLES[0]]) / (SAMPLES[-1] - SAMPLES[0])
        print(f"  {side} x {side}: " + ", ".join(f"{s} spp {seconds[s]:6.1f} s" for s in SAMPLES)
              + f"; {1000 * per_sample:.0f} ms the image per extra sample per pixel")
