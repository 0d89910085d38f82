"""Labels of one 1024 x 1024 ``gwhd`` image of a plot (issue 27), part by part, and how they grow with the ears.

The plot is ``$SPICA_BENCH_PLOT`` (a ``spica plot`` folder) or, without it, a small one grown here
(0.3 m x 0.3 m, draft, 4 frames, seed 1: about 30 culms). For the frame at anthesis, the median of 3
rounds of each part: scene set-up (every culm's organs at the frame, the triangles of those the camera
may see, the soil), rasterizing, the label maps, shading the picture, the instances (heads, spikelets,
grains with their visible fractions: one coverage raster per instance on its own box), and encoding (the
id PNGs, the npz, the COCO masks).
Then the whole of it with a quarter, half and all of the culms drawn, against the heads in view.
"""

import io
import os
import statistics
import tempfile
import time
from pathlib import Path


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
    import numpy as np

    from spica.commands.render import RenderedImage, compact_ids, plot_camera, plot_ear_grains
    from spica.images.annotations import scene_instances
    from spica.images.files import encode_png
    from spica.images.labels import label_maps, rasterize
    from spica.images.plot_scene import plot_scene
    from spica.images.shading import DEFAULT_LIGHTING, shade, to_srgb8
    from spica.outputs.npz import write_arrays
    from spica.outputs.plot_frames import read_plot_folder
    from spica.run import stage_frames_of

    folder = _plot_folder()
    run, document = read_plot_folder(folder)
    frame = stage_frames_of(run.zadoks).get("anthesis", run.n_frames - 1)
    grains = plot_ear_grains(run)
    camera = plot_camera(run, frame, "gwhd", size=(1024, 1024), rng=None,
                         sowing_direction=float(document["config"]["plot"].get("sowing_direction", 0.0)))
    kept = np.flatnonzero(run.culm_kept)
    rasterize(np.zeros((3, 3)), np.zeros((0, 3), int), camera)  # compile once

    def one(culms, times=None):
        mark = time.perf_counter()

        def lap(part):
            nonlocal mark
            now = time.perf_counter()
            if times is not None:
                times.setdefault(part, []).append(now - mark)
            mark = now

        drawn = plot_scene(run, frame, grains=grains, culms=culms, camera=camera)  # as spica render draws it
        lap("scene set-up")
        raster = rasterize(drawn.scene.vertices, drawn.scene.faces, camera)
        lap("rasterizing")
        maps = label_maps(raster, drawn.scene, drawn.organs.hierarchy, camera)
        lap("label maps")
        rgb = to_srgb8(shade(raster, drawn.scene, drawn.colour, camera, DEFAULT_LIGHTING))
        lap("shading")
        image = RenderedImage("bench", frame, camera, drawn.scene, raster, maps)
        instances = scene_instances(image, drawn.organs)
        lap("instances")
        for level in ("organ", "ear", "spikelet", "floret", "awn", "leaf", "stem"):
            encode_png(compact_ids(getattr(maps, level))[0].astype(np.uint16))
        encode_png(maps.semantic)
        encode_png(rgb)
        write_arrays({"depth": maps.depth, "normals": maps.normals}, io.BytesIO())
        for instance in instances:
            instance.rle()
        lap("encoding")
        return drawn, instances

    times: dict[str, list[float]] = {}
    for _ in range(3):
        drawn, instances = one(kept, times)
    heads = sum(i.category == 1 for i in instances)
    print(f"plot {folder.name}: {len(kept)} culms, {len(drawn.scene.faces)} triangles drawn at frame {frame}; "
          f"{len(instances)} instances ({heads} heads) in view")
    total = sum(statistics.median(values) for values in times.values())
    parts = ", ".join(f"{part} {statistics.median(values):.3f} s" for part, values in times.items())
    print(f"gwhd 1024x1024: {total:.2f} s = {parts}")
    for share in (0.25, 0.5, 1.0):
        culms = kept[: max(1, int(round(share * len(kept))))]
        started = time.perf_counter()
        _, found = one(culms)
        print(f"  {len(culms)} culms drawn, {sum(i.category == 1 for i in found)} heads in view: "
              f"{time.perf_counter() - started:.2f} s")


if __name__ == "__main__":
    main()
