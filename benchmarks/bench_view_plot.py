"""`spica view` of a plot in headless chromium (SwiftShader): plot.glb size, load to ready, scrubbing.

The default plot (1 m x 1 m, the default frames, draft quality, renders off) is grown once through
``spica plot`` in its own process. Browser: time from navigation start to ``spicaViewer.ready`` (median of
3 loads), then, on the first load, frames per second while scrubbing every tenth frame (setFrame plus one
animation frame each: software WebGL takes seconds a frame here) and the JavaScript time of setFrame alone
over every frame, with the number of drawn instances and of shared meshes.
Set SPICA_VIEW_PLOT=DIR to measure an existing plot folder instead of growing one (for example
``spica plot --set plot.width=0.3 --set plot.length=0.3 --frames 4 --quality draft --seed 1 --no-render``).

Long (growing the default plot takes minutes): not run by default; ``python -m benchmarks view_plot``.
"""

import os
import shutil
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

#: frames drawn for the frame rate: software WebGL draws the default plot at a few seconds a frame, so the
#: scrub draws every tenth frame (setFrame alone is timed over every frame)
SCRUB_EVERY = 10

SCRUB = """async (every) => {
  const v = window.spicaViewer;
  const n = v.state().n_frames;
  let start = performance.now();
  for (let i = 0; i < n; i++) v.setFrame(i);
  const js = (performance.now() - start) / n;
  let drawn = 0;
  start = performance.now();
  for (let i = 0; i < n; i += every) { v.setFrame(i); await new Promise(done => requestAnimationFrame(done)); drawn++; }
  const fps = drawn / ((performance.now() - start) / 1000);
  const canvas = document.querySelector('#canvas');
  return { js_ms: js, fps, drawn, width: canvas.width, height: canvas.height };
}"""

SHARING = """() => {
  const instances = window.spicaViewer.instances();
  return { instances: instances.length, meshes: new Set(instances.map((i) => i.geometry)).size };
}"""


def _default_plot(folder: Path) -> Path:
    out = folder / "plot"
    subprocess.run([sys.executable, "-m", "spica", "plot", "--quality", "draft", "--no-render", "--out", str(out)],
                   check=True, env={**os.environ, "VTK_DEFAULT_OPENGL_WINDOW": "vtkEGLRenderWindow"})
    return out


def main() -> None:
    from playwright.sync_api import sync_playwright

    from spica.view import open_server
    from spica.view.server import serve_in_thread

    with tempfile.TemporaryDirectory() as temporary:
        plot_dir = Path(os.environ["SPICA_VIEW_PLOT"]) if os.environ.get("SPICA_VIEW_PLOT") else _default_plot(Path(temporary))
        print(f"plot.glb: {(plot_dir / 'plot.glb').stat().st_size / 1e6:.2f} MB ({plot_dir})")
        server = open_server(plot_dir, port=0)
        serve_in_thread(server)
        with sync_playwright() as playwright:
            browser = playwright.chromium.launch(executable_path=shutil.which("chromium"), headless=True,
                                                 args=["--enable-unsafe-swiftshader", "--no-sandbox"])
            loads = []
            for load in range(3):
                page = browser.new_page(viewport={"width": 1280, "height": 800})
                page.set_default_timeout(1_800_000)
                page.goto(server.url)
                loads.append(page.evaluate("window.spicaViewer.ready.then(() => performance.now())") / 1000)
                if load == 0:  # the scrub once: it is the long part
                    scrub = page.evaluate(SCRUB, SCRUB_EVERY)
                    sharing = page.evaluate(SHARING)
                page.close()
            browser.close()
        server.shutdown()
        server.server_close()
    renderer = "SwiftShader (software WebGL2), 2 shared cores"
    print(f"drawn: {sharing['instances']} instances of {sharing['meshes']} shared meshes")
    print(f"page load to ready: median {statistics.median(loads):.2f} s (loads: "
          f"{', '.join(f'{t:.2f}' for t in loads)}); {renderer}")
    print(f"scrubbing {scrub['width']}x{scrub['height']} canvas ({scrub['drawn']} frames drawn, every "
          f"{SCRUB_EVERY}th): {scrub['fps']:.2f} frames/s; "
          f"setFrame alone {scrub['js_ms']:.2f} ms (the rest is rendering)")
