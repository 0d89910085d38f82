"""spica synth: a dataset of the default plot, images per minute on a LocalCluster of 1 and of 2 workers (issue 27).

The design is the guide's (docs/guide/synth.md): ``$SPICA_BENCH_SYNTH_IMAGES`` (default 100) GWHD-preset
images at 1024 x 1024 of the default plot (1 m x 1 m, seed 1; grown with synth's defaults: 20 frames,
draft) at frame 10, the light, the soil and the camera's height sampled by a Latin hypercube. A first
dataset of one image grows the plot on 2 workers; the datasets timed start from a copy of its plot folder
and render every image, on 1 worker then on 2, so that the rates count the same work (rendering, labels
and files; the gathering of the COCO, YOLO and GWHD files after them is timed apart). Each dataset is one ``spica.commands.synth.synth_command`` call in this process, the phases timed
by its progress callback.

``$SPICA_BENCH_SYNTH_ENGINE`` (default ``preview``) sets ``image.engine``: with ``photoreal`` (Mitsuba's path
tracer at its default 64 samples per pixel) give fewer images, and ``$SPICA_BENCH_SYNTH_WORKERS`` (default
``1,2``) the worker counts timed after the first dataset, for example ``2`` alone.

Long (tens of minutes): not run by default; ``python -m benchmarks synth``.
"""

import os
import shutil
import tempfile
import time
from pathlib import Path

IMAGES = int(os.environ.get("SPICA_BENCH_SYNTH_IMAGES", "100"))
ENGINE = os.environ.get("SPICA_BENCH_SYNTH_ENGINE", "preview")
WORKERS = tuple(int(n) for n in os.environ.get("SPICA_BENCH_SYNTH_WORKERS", "1,2").split(","))

DESIGN = """[sample]
method = "lhs"
n = {n}
seed = 2

[sample.parameters]
light.sun_elevation = [30.0, 70.0]
light.sun_azimuth = [0.0, 360.0]
light.sky = [0.3, 0.6]
soil.brightness = [0.6, 1.3]
camera.height = [1.8, 3.0]

[fixed]
seed = 1
camera.preset = "gwhd"
image.frame = 10
image.engine = "{engine}"
"""


def _timed(design: Path, out: Path, workers: int) -> dict:
    """One synth_command call: seconds growing, rendering and gathering, and images rendered."""
    from spica.commands.synth import synth_command

    marks: dict = {}

    def progress(stage: str, done: int, total: int) -> None:
        now = time.perf_counter()
        marks.setdefault(f"{stage} start", now)
        if done == total:
            marks[f"{stage} end"] = now

    start = time.perf_counter()
    report = synth_command(design, out, workers=workers, progress=progress)
    end = time.perf_counter()
    images = marks.get("images end", end) - marks.get("images start", end)
    return {"grow": marks.get("plots end", start) - start, "render": images,
            "gather": end - marks.get("images end", end), "rendered": report.rendered, "images": report.images}


def main() -> None:
    with tempfile.TemporaryDirectory(prefix="spica-bench-synth-") as folder:
        root = Path(folder)
        design, one = root / "design.toml", root / "one.toml"
        design.write_text(DESIGN.format(n=IMAGES, engine=ENGINE))
        one.write_text(DESIGN.format(n=1, engine=ENGINE))  # the same plot
        first = _timed(one, root / "first", 2)
        print(f"{IMAGES} images of 1024 x 1024 of the default plot (1 m2, 20 frames, draft), gwhd preset, "
              f"{ENGINE} engine")
        print(f"  growing the plot (2 workers): {first['grow']:.1f} s")
        rates = {}
        for workers in WORKERS:
            again = root / f"again-{workers}"
            shutil.copytree(root / "first" / "plots", again / "plots")
            timed = _timed(design, again, workers)
            assert timed["grow"] < 60.0 and timed["rendered"] == IMAGES, timed  # the plot was reused
            rates[workers] = 60.0 * timed["rendered"] / timed["render"]
            print(f"  {workers} worker{'s' if workers > 1 else ''}: {timed['render']:.1f} s rendering "
                  f"({rates[workers]:.1f} images/min, {timed['render'] / timed['rendered'] * workers:.2f} s of a "
                  f"worker per image), {timed['gather']:.1f} s gathering")
        if 1 in rates and 2 in rates:
            print(f"  images per minute, 2 workers / 1 worker: {rates[2] / rates[1]:.2f}")


if __name__ == "__main__":
    main()
