"""`spica view` in a real browser: Debian's chromium, headless, driven by playwright (no browser download).

One grown run (12 frames, draft) and one browser per session. Screenshots are written to the
folder printed by ``pytest -s`` (``<basetemp>/view-screenshots``) and were looked at.
"""

import csv
import io
import json
import re
import shutil
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from spica.view import open_server
from spica.view.server import serve_in_thread

# a headless chromium driving the page: the slow part of `make test`; pycocotools decodes the dataset's masks
pytestmark = [pytest.mark.slow,
              pytest.mark.filterwarnings("ignore:__array__ implementation doesn't accept a copy keyword")]

BACKGROUND = np.array([0xDF, 0xE2, 0xE5])  # the page's scene background (sRGB)


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright

    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        pytest.fail("chromium not found: run `bash tools/setup-test-tools.sh`")
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path=chromium, headless=True,
                                             args=["--enable-unsafe-swiftshader", "--no-sandbox"])
        yield browser
        browser.close()


@pytest.fixture(scope="module")
def shots(tmp_path_factory) -> Path:
    folder = tmp_path_factory.getbasetemp() / "view-screenshots"
    folder.mkdir(exist_ok=True)
    print(f"\nscreenshots in {folder}")
    return folder


def serve(folder):
    server = open_server(folder, port=0)
    serve_in_thread(server)
    return server


class Page:
    """A loaded viewer page plus what the browser reported while loading it."""

    def __init__(self, browser, url):
        self.problems = []
        self.page = browser.new_page(viewport={"width": 1200, "height": 800})
        self.page.on("console", lambda message: self.problems.append(f"console {message.type}: {message.text}")
                     if message.type == "error" else None)
        self.page.on("pageerror", lambda error: self.problems.append(f"page error: {error}"))
        self.page.on("requestfailed", lambda request: self.problems.append(f"failed: {request.url} ({request.failure})"))
        self.page.on("response", lambda response: self.problems.append(f"HTTP {response.status}: {response.url}")
                     if response.status >= 400 else None)
        self.page.goto(url)
        self.page.evaluate("window.spicaViewer.ready")

    def js(self, expression):
        return self.page.evaluate(expression)

    def drawn(self):
        """Wait until the page has rendered (two animation frames)."""
        self.js("new Promise(done => requestAnimationFrame(() => requestAnimationFrame(done)))")

    def canvas(self, path: Path | None = None) -> np.ndarray:
        """The canvas as (h, w, 3) uint8 sRGB, from a screenshot (saved to ``path``)."""
        self.drawn()
        png = self.page.locator("#canvas").screenshot(path=path)
        return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))

    def set_frame(self, frame):
        self.js(f"window.spicaViewer.setFrame({frame})")


@pytest.fixture(scope="module")
def run(small_grown_run):
    """The grown run and its facts, read from its own files (never hard-coded)."""
    frames = np.load(small_grown_run / "ear_frames.npz")
    with open(small_grown_run / "traits.csv", newline="") as stream:
        traits = list(csv.DictReader(stream))
    manifest = json.loads((small_grown_run / "run.json").read_text())
    # the shortest and longest floret at the last frame (farthest pair of vertices), in mm
    last = frames["vertices"][-1]
    lengths = [np.linalg.norm(points[:, None] - points[None], axis=-1).max()
               for organ, kind in enumerate(frames["organ_type"])
               if kind == "floret" and frames["present"][-1, organ]
               for points in [last[frames["vertex_organ"] == organ].astype(np.float64)]]
    return {"folder": small_grown_run, "names": set(frames["organ_name"].tolist()),
            "types": set(frames["organ_type"].tolist()), "n_frames": len(frames["thermal_time"]),
            "traits": traits, "stage_frames": manifest["stage_frames"],
            "floret_length": (min(lengths), max(lengths))}


@pytest.fixture(scope="module")
def viewer(browser, run):
    server = serve(run["folder"])
    page = Page(browser, server.url)
    yield page
    page.page.close()
    server.shutdown()
    server.server_close()


def foreground(image: np.ndarray) -> np.ndarray:
    return np.abs(image.astype(int) - BACKGROUND).sum(axis=2) > 24


def test_page_loads_without_console_errors_or_failed_requests(viewer):
    assert viewer.problems == []
    assert viewer.js("document.querySelector('#status').textContent").startswith("run:")


def test_canvas_shows_the_ear(viewer, shots):
    viewer.set_frame(0)
    image = viewer.canvas(shots / "heading.png")
    share = foreground(image).mean()
    assert 0.01 < share < 0.6, share
    # the background really is the page's (corners), the ear is not
    assert not foreground(image)[:5, :5].any()


def only_type(viewer, run, kind):
    """Show only the organs of type ``kind`` (True) or all of them again (None)."""
    for other in run["types"]:
        toggle = viewer.page.locator(f"#toggle-{other}")
        toggle.check() if kind is None or other == kind else toggle.uncheck()


def test_the_ear_stands_upright(viewer, run, shots):
    """ear.glb is +Y up in metres; the page shows the spike standing, its peduncle below the florets."""
    for frame in (0, run["n_frames"] - 1):
        viewer.set_frame(frame)
        rows = {}
        for kind in ("floret", "peduncle"):
            only_type(viewer, run, kind)
            mask = foreground(viewer.canvas(shots / f"upright-{frame}-{kind}.png"))
            ys, xs = np.nonzero(mask)
            assert ys.size, kind
            rows[kind] = ys
            if kind == "floret":  # the florets stack up the spike: a tall, narrow column
                assert np.ptp(ys) > 2 * np.ptp(xs), (frame, np.ptp(ys), np.ptp(xs))
        only_type(viewer, run, None)
        # image rows grow downwards: the peduncle holds the spike from below
        assert np.median(rows["peduncle"]) > rows["floret"].max() - 0.1 * np.ptp(rows["floret"]), frame


def mean_foreground_colour(image):
    mask = foreground(image)
    return image[mask].astype(float).mean(axis=0)


def test_heading_is_greener_and_maturity_more_golden(viewer, run, shots):
    viewer.set_frame(0)
    heading = mean_foreground_colour(viewer.canvas(shots / "frame-first.png"))
    viewer.set_frame(run["n_frames"] - 1)
    mature = mean_foreground_colour(viewer.canvas(shots / "frame-last.png"))
    # green: G above R; golden: R above G, both well above B, and brighter
    assert heading[1] - heading[0] > mature[1] - mature[0] + 5, (heading, mature)
    assert mature[0] > mature[1] > mature[2] + 20, mature
    assert mature.sum() > heading.sum(), (heading, mature)


def test_state_follows_the_slider_and_the_run(viewer, run):
    last = run["n_frames"] - 1
    viewer.page.locator("#time").fill(str(last // 2))
    state = viewer.js("window.spicaViewer.state()")
    assert state["frame"] == last // 2 and state["n_frames"] == run["n_frames"]
    row = run["traits"][last // 2]
    assert state["thermal_time"] == pytest.approx(float(row["thermal_time"]), abs=1e-3)
    assert state["zadoks"] == pytest.approx(float(row["zadoks"]), abs=1e-3)
    assert state["stage"] == row["stage"] == viewer.js("document.querySelector('#stage').textContent")
    # the keyboard moves the real range input too
    viewer.page.locator("#time").focus()
    viewer.page.keyboard.press("ArrowRight")
    assert viewer.js("window.spicaViewer.state().frame") == last // 2 + 1


def test_stage_buttons_jump_to_their_stage(viewer, run):
    for stage, frame in run["stage_frames"].items():
        viewer.page.locator(f"#stages button[data-stage='{stage}']").click()
        state = viewer.js("window.spicaViewer.state()")
        assert state["frame"] == frame and state["stage"] == stage


def test_traits_cursor_follows_the_slider(viewer, run):
    xs = []
    for frame in (0, run["n_frames"] - 1):
        viewer.set_frame(frame)
        xs.append(float(viewer.js("document.querySelector('#cursor').getAttribute('x1')")))
    assert xs[1] > xs[0] + 100
    assert viewer.js("document.querySelectorAll('#chart path').length") >= 2


def canvas_origin(viewer):
    box = viewer.page.locator("#canvas").bounding_box()
    return box["x"], box["y"]


def solid_pixel(mask):
    """A foreground pixel whose 5x5 neighbourhood is all foreground (not an anti-aliased edge)."""
    inner = mask.copy()
    for dy in range(-2, 3):
        for dx in range(-2, 3):
            inner &= np.roll(np.roll(mask, dy, 0), dx, 1)
    ys, xs = np.nonzero(inner)
    middle = np.argsort(np.abs(ys - ys.mean()))[len(ys) // 2]
    return int(xs[middle]), int(ys[middle])


def test_pick_returns_the_organ_drawn_there_or_null(viewer, run, shots):
    viewer.set_frame(run["n_frames"] - 1)
    image = viewer.canvas(shots / "pick.png")
    x, y = solid_pixel(foreground(image))
    left, top = canvas_origin(viewer)
    picked = viewer.js(f"window.spicaViewer.pick({left + x + 0.5}, {top + y + 0.5})")
    assert picked is not None and picked["name"] in run["names"] and picked["type"] in run["types"]
    assert viewer.js(f"window.spicaViewer.pick({left + 2}, {top + 2})") is None
    # with only the picked type shown, an organ is still drawn there; with it hidden, pick never
    # returns that type
    others = [viewer.page.locator(f"#toggle-{kind}") for kind in run["types"] - {picked["type"]}]
    for toggle in others:
        toggle.uncheck()
    alone = viewer.canvas(shots / f"pick-only-{picked['type']}.png")
    assert foreground(alone)[y, x]
    assert foreground(alone).sum() < foreground(image).sum()
    for toggle in others:
        toggle.check()
    toggle = viewer.page.locator(f"#toggle-{picked['type']}")
    toggle.uncheck()
    again = viewer.js(f"window.spicaViewer.pick({left + x + 0.5}, {top + y + 0.5})")
    assert again is None or again["type"] != picked["type"]
    toggle.check()
    # a click shows the organ's panel
    viewer.page.mouse.click(left + x + 0.5, top + y + 0.5)
    panel = viewer.js("document.querySelector('#picked').textContent")
    assert picked["name"] in panel and picked["type"] in panel


def test_floret_panel_shows_the_grain_state(viewer, run):
    viewer.set_frame(run["n_frames"] - 1)
    viewer.page.locator("#toggle-awn").uncheck() if viewer.js("!!document.querySelector('#toggle-awn')") else None
    for other in run["types"] - {"floret"}:
        viewer.page.locator(f"#toggle-{other}").uncheck()
    image = viewer.canvas()
    x, y = solid_pixel(foreground(image))
    left, top = canvas_origin(viewer)
    viewer.page.mouse.click(left + x + 0.5, top + y + 0.5)
    panel = viewer.js("document.querySelector('#picked').textContent")
    for other in run["types"] - {"floret"}:
        viewer.page.locator(f"#toggle-{other}").check()
    assert "floret" in panel and "spikelet" in panel and "grain" in panel
    assert any(word in panel for word in ("ripe grain", "no grain", "aborted", "sterile")), panel
    # the drawn floret's size, in millimetres (the scene is in metres), as long as a floret of the run
    length, width = (float(value) for value in re.search(r"floret size([\d.]+) × ([\d.]+) mm", panel).groups())
    assert run["floret_length"][0] * 0.9 <= length <= run["floret_length"][1] * 1.1, (length, run["floret_length"])
    assert 0 < width < length


def test_save_png_downloads_the_view(viewer, tmp_path):
    with viewer.page.expect_download() as download:
        viewer.page.locator("#save").click()
    path = tmp_path / "saved.png"
    download.value.save_as(path)
    with Image.open(path) as image:
        size = viewer.js("[document.querySelector('#canvas').width, document.querySelector('#canvas').height]")
        assert image.format == "PNG" and list(image.size) == size
        assert foreground(np.asarray(image.convert("RGB"))).mean() > 0.01


def test_batch_folder_shows_its_run_picker(browser, small_grown_run, tmp_path, shots):
    for name in ("seed-a", "seed-b"):
        shutil.copytree(small_grown_run, tmp_path / "runs" / name)
    (tmp_path / "batch.json").write_text(json.dumps({"runs": ["seed-a", "seed-b"]}))
    server = serve(tmp_path)
    try:
        page = Page(browser, server.url)
        assert page.js("!document.querySelector('#run-picker').hidden")
        options = page.js("[...document.querySelectorAll('#run option')].map(o => o.value)")
        assert options == ["seed-a", "seed-b"]
        requested = []
        page.page.on("request", lambda request: requested.append(request.url))
        page.page.locator("#run").select_option("seed-b")
        page.js("window.spicaViewer.ready")
        assert page.js("document.querySelector('#status').textContent").startswith("seed-b:")
        assert any(url.endswith("/runs/seed-b/ear.glb") for url in requested)
        page.canvas(shots / "batch.png")
        assert page.problems == []
        page.page.close()
    finally:
        server.shutdown()
        server.server_close()


# ---------------------------------------------------------------- a plot folder (spica plot)
def _stage_obj(path):
    """{group: (vertices (n, 3) m, faces (m, 3))} of a spica plot stage OBJ, read line by line."""
    groups, name, vertices, offset = {}, None, [], 0
    for line in path.read_text().splitlines():
        if line.startswith("o "):
            name = line[2:]
            groups[name] = ([], [])
            offset = len(vertices)
        elif line.startswith("v "):
            vertices.append([float(x) for x in line.split()[1:]])
            groups[name][0].append(len(vertices) - 1)
        elif line.startswith("f "):
            groups[name][1].append([int(word.split("/")[0]) - 1 - offset for word in line.split()[1:]])
    points = np.array(vertices)
    return {n: (points[ids], np.array(faces)) for n, (ids, faces) in groups.items()}


@pytest.fixture(scope="module")
def plot_run(small_plot_folder):
    """The small plot's facts from its own files: plot.json, the meshes of plot.glb."""
    document = json.loads((small_plot_folder / "plot.json").read_text())
    glb = (small_plot_folder / "plot.glb").read_bytes()
    gltf = json.loads(glb[20:20 + int.from_bytes(glb[12:16], "little")])
    culms = [c for c in document["culms"] if not c["crowded_out"]]
    return {"folder": small_plot_folder, "json": document, "culms": culms,
            "organs": {name for c in culms for name in c["organs"]},
            "n_meshes": len(gltf["meshes"]), "n_mesh_nodes": sum("mesh" in node for node in gltf["nodes"]),
            "stage_frames": document["frames"]["stage_frames"], "n_frames": len(document["frames"]["thermal_time"])}


@pytest.fixture(scope="module")
def plot_viewer(browser, plot_run):
    server = serve(plot_run["folder"])
    page = Page(browser, server.url)
    yield page
    page.page.close()
    server.shutdown()
    server.server_close()


def test_a_plot_loads_instanced_without_errors(plot_viewer, plot_run, shots):
    assert plot_viewer.problems == []
    status = plot_viewer.js("document.querySelector('#status').textContent")
    assert f"plot of {len(plot_run['culms'])} culms" in status
    instances = plot_viewer.js("window.spicaViewer.instances()")
    # one drawn object per glTF node with a mesh, all sharing one geometry per glTF mesh: no copies
    assert len(instances) == plot_run["n_mesh_nodes"] > plot_run["n_meshes"]
    assert len({i["geometry"] for i in instances}) == plot_run["n_meshes"]
    assert sorted(i["name"][:-len(".ear")] for i in instances if i["part"] == "ear") == sorted(
        c["id"] for c in plot_run["culms"])
    image = plot_viewer.canvas(shots / "plot-heading.png")
    assert 0.02 < foreground(image).mean() < 0.8 and not foreground(image)[:5, :5].any()


def test_a_plots_instances_develop_each_their_own_way(plot_viewer, plot_run, shots):
    """Culms sharing a blade mesh senesce at their own pace (their heading offsets differ): their weights differ."""
    plot_viewer.page.locator("#stages button[data-stage='milk']").click()
    by_geometry = {}
    for instance in plot_viewer.js("window.spicaViewer.instances()"):
        if instance["part"] == "blade":
            by_geometry.setdefault(instance["geometry"], set()).add(tuple(round(w, 6) for w in instance["influences"]))
    assert any(len(weights) > 1 for weights in by_geometry.values())
    plot_viewer.page.locator("#stages button[data-stage='maturity']").click()
    ripe = plot_viewer.canvas(shots / "plot-maturity.png")
    # golden at maturity: more red than green in the plants' pixels, not so at heading
    plot_viewer.page.locator("#stages button[data-stage='heading']").click()
    green = plot_viewer.canvas()
    for image, golden in ((ripe, True), (green, False)):
        pixels = image[foreground(image)].astype(int)
        assert (pixels[:, 0].mean() > pixels[:, 1].mean()) == golden


def test_a_plots_slider_and_stage_buttons_move_its_frame(plot_viewer, plot_run):
    last = plot_run["n_frames"] - 1
    plot_viewer.page.locator("#time").fill(str(last))
    state = plot_viewer.js("window.spicaViewer.state()")
    assert state["kind"] == "plot" and state["frame"] == last and state["n_frames"] == plot_run["n_frames"]
    assert state["thermal_time"] == pytest.approx(plot_run["json"]["frames"]["thermal_time"][last])
    for stage, frame in plot_run["stage_frames"].items():
        plot_viewer.page.locator(f"#stages button[data-stage='{stage}']").click()
        state = plot_viewer.js("window.spicaViewer.state()")
        assert state["frame"] == frame, stage
    shown = plot_viewer.js("[...document.querySelectorAll('#stages button')].map(b => b.dataset.stage)")
    assert sorted(shown) == sorted(plot_run["stage_frames"])
    assert [plot_run["stage_frames"][s] for s in shown] == sorted(plot_run["stage_frames"].values())


def test_a_click_on_a_plot_names_plant_culm_and_organ_where_the_stage_obj_has_it(plot_viewer, plot_run, shots):
    import ipctk

    for stage in ("milk", "heading"):
        plot_viewer.page.locator(f"#stages button[data-stage='{stage}']").click()
        image = plot_viewer.canvas(shots / f"plot-pick-{stage}.png")
        x, y = solid_pixel(foreground(image))
        left, top = canvas_origin(plot_viewer)
        plot_viewer.page.mouse.click(left + x + 0.5, top + y + 0.5)
        panel = plot_viewer.js("document.querySelector('#picked').textContent")
        picked = plot_viewer.js(f"window.spicaViewer.pick({left + x + 0.5}, {top + y + 0.5})")
        assert picked is not None and picked["name"] in plot_run["organs"], picked
        assert re.fullmatch(r"p\d{3}\.c\d+\.[a-z]+\.[0-9.]+", picked["name"]) and picked["name"] in panel
        assert picked["name"] == f"{picked['culm']}.{picked['organ']}" and picked["culm"].startswith(picked["plant"] + ".")
        # the hit point lies on that organ as the stage OBJ has it (metres, +z up)
        vertices, faces = _stage_obj(plot_run["folder"] / "stages" / f"{stage}.obj")[picked["name"]]
        point = np.asarray(picked["point"], dtype=np.float64)
        distance = min(ipctk.point_triangle_distance(point, *vertices[face]) for face in faces) ** 0.5  # squared
        assert distance < 5e-4, (picked, distance)
    assert plot_viewer.js(f"window.spicaViewer.pick({left + 2}, {top + 2})") is None


# ---------------------------------------------------------------- a dataset folder (spica synth)
#: two 128 x 128 images of one small plot (test_synth.py's design, smaller): one plot grown, two images rendered
DATASET_DESIGN = """\
[sample]
method = "lhs"
n = 2
seed = 2

[sample.parameters]
light.sun_elevation = [30.0, 70.0]
camera.height = [2.8, 3.4]

[fixed]
plot.width = 0.3
plot.length = 0.1
plot.rows = 2
culms.distinct_ears = 2
seed = 1
camera.preset = "gwhd"
"""


@pytest.fixture(scope="module")
def dataset(tmp_path_factory, one_worker_client):
    """A real `spica synth` dataset and its labels, decoded by pycocotools (the tests' oracle)."""
    from pycocotools import mask as coco_mask

    from spica.commands.synth import synth_command

    folder = tmp_path_factory.mktemp("dataset")
    (folder / "design.toml").write_text(DATASET_DESIGN)
    out = folder / "synth"
    report = synth_command(folder / "design.toml", out, client=one_worker_client, frames=4, quality="draft",
                           size=(128, 128), split=(0.5, 0.5, 0.0))
    assert report.images == 2 and not report.failed
    coco = json.loads((out / "coco.json").read_text())
    manifest = json.loads((out / "dataset.json").read_text())
    masks = {a["id"]: coco_mask.decode(a["segmentation"]).astype(bool) for a in coco["annotations"]}
    return {"folder": out, "coco": coco, "manifest": manifest, "masks": masks,
            "image_of": {image["file_name"]: image for image in coco["images"]}}


@pytest.fixture(scope="module")
def dataset_viewer(browser, dataset):
    server = serve(dataset["folder"])
    page = Page(browser, server.url)
    yield page
    page.page.close()
    server.shutdown()
    server.server_close()


def annotations_of(dataset, name, category=None):
    """The COCO annotations of the image of dataset.json's entry ``name`` (of one category)."""
    entry = next(e for e in dataset["manifest"]["images"] if e["name"] == name)
    image = dataset["image_of"][entry["image"]]
    return [a for a in dataset["coco"]["annotations"] if a["image_id"] == image["id"]
            and (category is None or a["category_id"] == category)]


def show_image(viewer, name, *, boxes=(), masks=(), layer="picture"):
    """Show image ``name`` with the boxes and masks of those categories only, over ``layer``."""
    viewer.js(f"window.spicaViewer.show({json.dumps(name)})")
    for category in (1, 2, 3):
        for kind, chosen in (("box", boxes), ("mask", masks)):
            toggle = viewer.page.locator(f"#toggle-{kind}-{category}")
            toggle.check() if category in chosen else toggle.uncheck()
    viewer.page.locator(f"input[name='layer'][value='{layer}']").check()
    viewer.drawn()


def canvas_pixels(viewer, canvas_id) -> np.ndarray:
    """(h, w, 4) uint8 RGBA of a page canvas at its own resolution (the image's pixels)."""
    width, height, values = viewer.js(f"""(() => {{
        const canvas = document.getElementById({json.dumps(canvas_id)});
        const data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
        return [canvas.width, canvas.height, Array.from(data)];
    }})()""")
    return np.array(values, dtype=np.uint8).reshape(height, width, 4)


def frame_rect(viewer):
    return viewer.page.locator("#picture-frame").bounding_box()


def test_a_dataset_lists_its_images_with_split_and_design_values(dataset_viewer, dataset, shots):
    assert dataset_viewer.problems == []
    entries = dataset["manifest"]["images"]
    assert dataset_viewer.js("document.querySelector('#status').textContent").startswith(
        f"{dataset['folder'].name}: dataset of {len(entries)} images")
    listed = dataset_viewer.js("""[...document.querySelectorAll('.image-entry')].map(b => [b.dataset.name,
        b.querySelector('.split').textContent, b.querySelector('.values').textContent, b.querySelector('img').src])""")
    assert [row[0] for row in listed] == [e["name"] for e in entries]
    for (name, split, values, src), entry in zip(listed, entries):
        assert split == entry["split"] and src.endswith("/" + entry["image"])
        # the sampled values (they differ between the images), not the fixed ones
        assert f"camera.height {entry['values']['camera.height']:.3f}" in values
        assert f"light.sun_elevation {entry['values']['light.sun_elevation']:.3f}" in values
        assert "plot.width" not in values
    assert "plot.width 0.300" in dataset_viewer.js("document.querySelector('#fixed-values').textContent")
    # the thumbnails are the images themselves, decoded by the browser
    assert dataset_viewer.js("[...document.querySelectorAll('.image-entry img')].every(i => i.complete && i.naturalWidth"
                             " === 128)") is True
    # a click on the second entry shows that image, at its own size
    dataset_viewer.page.locator(f".image-entry[data-name='{entries[1]['name']}']").click()
    dataset_viewer.js("window.spicaViewer.ready")
    state = dataset_viewer.js("window.spicaViewer.state()")
    assert state["kind"] == "dataset" and state["image"] == entries[1]["name"] and state["n_images"] == len(entries)
    assert (state["width"], state["height"]) == (128, 128)
    dataset_viewer.page.screenshot(path=shots / "dataset-page.png")
    assert dataset_viewer.problems == []


def tight_box(mask):
    """COCO [x, y, width, height] of a mask's pixels, in pixel-edge coordinates."""
    ys, xs = np.nonzero(mask)
    return [xs.min(), ys.min(), xs.max() - xs.min() + 1, ys.max() - ys.min() + 1]


@pytest.mark.parametrize("category", [1, 2])
def test_a_datasets_toggled_boxes_are_drawn_at_the_coco_boxes(dataset_viewer, dataset, category, shots):
    for entry in dataset["manifest"]["images"]:
        show_image(dataset_viewer, entry["name"], boxes=(category,))
        annotations = annotations_of(dataset, entry["name"], category)
        frame = frame_rect(dataset_viewer)
        scale = frame["width"] / 128
        drawn = dataset_viewer.js("""[...document.querySelectorAll('#boxes rect')].map(r => {
            const b = r.getBoundingClientRect();
            return [Number(r.dataset.id), b.left, b.top, b.width, b.height]; })""")
        assert sorted(row[0] for row in drawn) == sorted(a["id"] for a in annotations) and annotations
        by_id = {a["id"]: a for a in annotations}
        for number, left, top, width, height in drawn:
            # on screen, in image pixels: where the mask's own tight box is (decoded here by pycocotools)
            on_screen = [(left - frame["x"]) / scale, (top - frame["y"]) / scale, width / scale, height / scale]
            assert on_screen == pytest.approx(tight_box(dataset["masks"][number]), abs=0.05), number
            assert tight_box(dataset["masks"][number]) == by_id[number]["bbox"]
    dataset_viewer.page.locator("#picture-frame").screenshot(path=shots / f"dataset-boxes-{category}.png")
    dataset_viewer.page.locator(f"#toggle-box-{category}").uncheck()
    assert dataset_viewer.js("document.querySelectorAll('#boxes rect').length") == 0


def test_a_datasets_toggled_masks_cover_exactly_each_instances_pixels(dataset_viewer, dataset, shots):
    name = max(dataset["manifest"]["images"], key=lambda e: len(annotations_of(dataset, e["name"], 1)))["name"]
    for category in (1, 2, 3):
        show_image(dataset_viewer, name, masks=(category,))
        annotations = annotations_of(dataset, name, category)
        masks = np.array([dataset["masks"][a["id"]] for a in annotations])
        assert masks.sum(axis=0).max() == 1  # one instance map a level: the instances of a category never overlap
        overlay = canvas_pixels(dataset_viewer, "overlay")
        np.testing.assert_array_equal(overlay[..., 3] > 0, masks.any(axis=0))
        colours = []
        for mask in masks:  # every instance in one colour of its own
            inside = {tuple(rgb) for rgb in overlay[mask][:, :3].tolist()}
            assert len(inside) == 1
            colours.append(inside.pop())
        assert len(set(colours)) == len(colours)
    # all three at once: their union, grains drawn over spikelets over heads
    show_image(dataset_viewer, name, masks=(1, 2, 3))
    every = np.array([dataset["masks"][a["id"]] for a in annotations_of(dataset, name)])
    np.testing.assert_array_equal(canvas_pixels(dataset_viewer, "overlay")[..., 3] > 0, every.any(axis=0))
    # and the page shows them: on screen, a head's pixels change with its mask, the soil's do not
    heads = np.array([dataset["masks"][a["id"]] for a in annotations_of(dataset, name, 1)]).any(axis=0)
    shown, hidden = [], []
    for masks in ((1,), ()):
        show_image(dataset_viewer, name, masks=masks)
        png = dataset_viewer.page.locator("#picture-frame").screenshot(
            path=shots / f"dataset-masks-{'on' if masks else 'off'}.png")
        picture = np.asarray(Image.open(io.BytesIO(png)).convert("RGB").resize((128, 128), Image.NEAREST)).astype(int)
        (shown if masks else hidden).append(picture)
    changed = np.abs(shown[0] - hidden[0]).sum(axis=2) > 30
    eroded = heads & np.roll(heads, 1, 0) & np.roll(heads, -1, 0) & np.roll(heads, 1, 1) & np.roll(heads, -1, 1)
    far = ~(heads | np.roll(heads, 1, 0) | np.roll(heads, -1, 0) | np.roll(heads, 1, 1) | np.roll(heads, -1, 1))
    assert changed[eroded].mean() > 0.9 and changed[far].mean() < 0.01


def interior_pixel(mask):
    """(x, y) of a mask pixel whose 3 x 3 neighbourhood is all in the mask, nearest the mask's centre."""
    inner = mask.copy()
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            inner &= np.roll(np.roll(mask, dy, 0), dx, 1)
    ys, xs = np.nonzero(inner)
    best = np.argmin((ys - ys.mean()) ** 2 + (xs - xs.mean()) ** 2)
    return int(xs[best]), int(ys[best])


def test_a_click_on_a_datasets_head_shows_its_coco_record(dataset_viewer, dataset, shots):
    name = max(dataset["manifest"]["images"], key=lambda e: len(annotations_of(dataset, e["name"], 1)))["name"]
    show_image(dataset_viewer, name, boxes=(1,), masks=(1,))
    head = max(annotations_of(dataset, name, 1), key=lambda a: a["area"])
    x, y = interior_pixel(dataset["masks"][head["id"]])
    frame = frame_rect(dataset_viewer)
    scale = frame["width"] / 128
    at = (frame["x"] + (x + 0.5) * scale, frame["y"] + (y + 0.5) * scale)
    dataset_viewer.page.mouse.click(*at)
    panel = dataset_viewer.js("document.querySelector('#instance').textContent")
    picked = dataset_viewer.js(f"window.spicaViewer.pick({at[0]}, {at[1]})")
    assert picked["pixel"] == [x, y] and picked["image"] == name
    # every instance whose decoded mask holds that pixel, and no other: the head first
    holding = [a for a in annotations_of(dataset, name) if dataset["masks"][a["id"]][y, x]]
    assert [a["id"] for a in picked["annotations"]] == [a["id"] for a in sorted(holding, key=lambda a: a["category_id"])]
    record = picked["annotations"][0]
    assert record["id"] == head["id"] and record["category"] == "wheat head"
    for key in ("organs", "stage", "spikelets", "grains", "visible_fraction", "bbox"):
        assert record[key] == head[key], key
    assert f"annotation id{head['id']}" in panel and f"{len(head['organs'])} organs" in panel
    assert all(organ in panel for organ in head["organs"])
    assert f"spikelets{head['spikelets']}" in panel and f"grains{head['grains']}" in panel
    assert f"visible fraction{head['visible_fraction']:.3f}" in panel and head["stage"] in panel
    # the picked head's box is marked
    assert dataset_viewer.js("[...document.querySelectorAll('#boxes rect.picked')].map(r => Number(r.dataset.id))"
                             )[0] == head["id"]
    dataset_viewer.page.locator("#picture-frame").screenshot(path=shots / "dataset-picked.png")
    # a pixel no instance holds names none
    empty = np.argwhere(~np.array([dataset["masks"][a["id"]] for a in annotations_of(dataset, name)]).any(axis=0))[0]
    nothing = dataset_viewer.js(f"window.spicaViewer.pick({frame['x'] + (empty[1] + 0.5) * scale}, "
                                f"{frame['y'] + (empty[0] + 0.5) * scale})")
    assert nothing["annotations"] == []


def test_a_datasets_semantic_map_and_depth_are_drawn_from_their_files(dataset_viewer, dataset, shots):
    entry = dataset["manifest"]["images"][-1]
    folder = dataset["folder"] / Path(entry["image"]).parent
    classes = np.asarray(Image.open(folder / "semantic.png"))
    names = json.loads((folder / "labels.json").read_text())["semantic"]
    show_image(dataset_viewer, entry["name"], layer="semantic")
    drawn = canvas_pixels(dataset_viewer, "base")[..., :3].reshape(-1, 3)
    # one colour a class, a different one for each class
    colour_of = {}
    for value, rgb in zip(classes.ravel().tolist(), map(tuple, drawn.tolist())):
        assert colour_of.setdefault(value, rgb) == rgb
    assert len(set(colour_of.values())) == len(colour_of) >= 2
    legend = dataset_viewer.js("document.querySelector('#layer-legend').textContent")
    assert all(names[value] in legend for value in colour_of)
    dataset_viewer.page.locator("#picture-frame").screenshot(path=shots / "dataset-semantic.png")
    depth = np.load(folder / "geometry.npz")["depth"]
    show_image(dataset_viewer, entry["name"], layer="depth")
    grey = canvas_pixels(dataset_viewer, "base")[..., 0].astype(int)
    hit = np.isfinite(depth)
    assert hit.any() and (grey[~hit] == 0).all()
    # nearer is brighter: grey never rises with depth, and spans the near and the far pixel
    order = np.argsort(depth[hit], kind="stable")
    assert (np.diff(grey[hit][order]) <= 0).all() and grey[hit].max() == 255 and grey[hit].min() < 60
    legend = dataset_viewer.js("document.querySelector('#layer-legend').textContent")
    assert f"{np.nanmin(depth):.3f} m" in legend and f"{np.nanmax(depth):.3f} m" in legend
    dataset_viewer.page.locator("#picture-frame").screenshot(path=shots / "dataset-depth.png")
    # the keyboard steps through the images (when no radio button has the arrows)
    dataset_viewer.page.locator("#toggle-box-1").focus()
    dataset_viewer.page.keyboard.press("ArrowLeft")
    dataset_viewer.js("window.spicaViewer.ready")
    assert dataset_viewer.js("window.spicaViewer.state().image") == dataset["manifest"]["images"][-2]["name"]
    assert dataset_viewer.problems == []


def test_a_datasets_save_png_is_the_image_with_its_labels_at_its_own_size(dataset_viewer, dataset, tmp_path):
    entry = dataset["manifest"]["images"][-1]
    show_image(dataset_viewer, entry["name"], boxes=(1,))
    with dataset_viewer.page.expect_download() as download:
        dataset_viewer.page.locator("#save").click()
    path = tmp_path / "saved.png"
    download.value.save_as(path)
    saved = np.asarray(Image.open(path).convert("RGB")).astype(int)
    picture = np.asarray(Image.open(dataset["folder"] / entry["image"]).convert("RGB")).astype(int)
    assert saved.shape == picture.shape
    # the picture itself, but for the head boxes' outlines (a pixel either side of each edge)
    near_edge = np.zeros(saved.shape[:2], dtype=bool)
    for annotation in annotations_of(dataset, entry["name"], 1):
        x, y, w, h = annotation["bbox"]
        for x0, x1, y0, y1 in ((x - 1, x + 1, y - 1, y + h + 1), (x + w - 1, x + w + 1, y - 1, y + h + 1),
                               (x - 1, x + w + 1, y - 1, y + 1), (x - 1, x + w + 1, y + h - 1, y + h + 1)):
            near_edge[max(y0, 0):y1, max(x0, 0):x1] = True
    np.testing.assert_array_equal(saved[~near_edge], picture[~near_edge])
    assert np.abs(saved[near_edge] - picture[near_edge]).sum(axis=1).mean() > 30  # the boxes are drawn
