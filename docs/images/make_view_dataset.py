"""Take docs/images/view-dataset.png: `spica view` of a small `spica synth` dataset in headless chromium.

    PYTHONPATH=src python docs/images/make_view_dataset.py [--out docs/images/view-dataset.png]

The dataset is three 320 x 320 images of one small draft plot at maturity (the design below, grown and
rendered by ``spica synth`` with one worker); the page shows the image with the most heads, its head boxes
and spikelet masks on, and the record of the largest head after a click on it. Needs chromium and
playwright, as the browser tests do (``bash tools/setup-test-tools.sh``).
"""

from __future__ import annotations

import argparse
import json
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
DESIGN = """\
[sample]
method = "lhs"
n = 3
seed = 2

[sample.parameters]
light.sun_elevation = [30.0, 70.0]
camera.height = [2.0, 2.6]

[fixed]
plot.width = 0.3
plot.length = 0.1
plot.rows = 2
culms.distinct_ears = 2
seed = 1
camera.preset = "gwhd"
"""


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "images" / "view-dataset.png")
    args = parser.parse_args()
    import numpy as np
    from playwright.sync_api import sync_playwright
    from pycocotools import mask as coco_mask

    from spica.view import open_server
    from spica.view.server import serve_in_thread

    with tempfile.TemporaryDirectory() as scratch:
        folder = Path(scratch)
        (folder / "design.toml").write_text(DESIGN)
        subprocess.run([sys.executable, "-m", "spica", "synth", str(folder / "design.toml"), "--out",
                        str(folder / "dataset"), "--frames", "4", "--quality", "draft", "--size", "320x320",
                        "--workers", "1", "--split", "0.34,0.33,0.33"], check=True)
        coco = json.loads((folder / "dataset" / "coco.json").read_text())
        heads = [a for a in coco["annotations"] if a["category_id"] == 1]
        busiest = max(coco["images"], key=lambda image: sum(a["image_id"] == image["id"] for a in heads))
        head = max((a for a in heads if a["image_id"] == busiest["id"]), key=lambda a: a["area"])
        # the head's pixel nearest its centroid
        rows, columns = np.nonzero(coco_mask.decode(head["segmentation"]))
        nearest = np.argmin((rows - rows.mean()) ** 2 + (columns - columns.mean()) ** 2)
        x, y = int(columns[nearest]), int(rows[nearest])
        server = open_server(folder / "dataset", port=0)
        serve_in_thread(server)
        try:
            with sync_playwright() as playwright:
                browser = playwright.chromium.launch(executable_path=shutil.which("chromium"), headless=True,
                                                     args=["--enable-unsafe-swiftshader", "--no-sandbox"])
                page = browser.new_page(viewport={"width": 1280, "height": 760})
                page.goto(f"{server.url}?image={busiest['sample']}")
                page.evaluate("window.spicaViewer.ready")
                page.locator("#toggle-mask-2").check()
                frame = page.locator("#picture-frame").bounding_box()
                scale = frame["width"] / busiest["width"]
                page.mouse.click(frame["x"] + (x + 0.5) * scale, frame["y"] + (y + 0.5) * scale)
                page.evaluate("new Promise(done => requestAnimationFrame(() => requestAnimationFrame(done)))")
                page.screenshot(path=str(args.out))
                browser.close()
        finally:
            server.shutdown()
            server.server_close()
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
