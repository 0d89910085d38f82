"""`spica render PLOT_DIR`: a plot's images and exact labels, checked against the plot's own stage OBJ.

The triangles every check projects come from ``stages/anthesis.obj`` (frame 1 of the plot) (written by the plot writer from
the culms organ by organ, one group ``<plant>.<culm>.<organ>`` each), not from the scene spica's
renderer builds out of ``plot_frames.npz``; the masks are compared with the tests' own ray cast, the
GWHD border rule with the tests' own polygon union (shapely).
"""

import contextlib
import io
import json
import re

import numpy as np
import pytest
from PIL import Image
from pycocotools import mask as coco_mask
from pycocotools.coco import COCO
from pycocotools.cocoeval import COCOeval

from spica.cli import main
from spica.images.camera import Camera

#: a small plot: two rows 15 cm apart, 20 cm long, two distinct ears, four frames (anthesis is frame 1)
PLOT = ["plot.width=0.3", "plot.length=0.2", "plot.rows=2", "culms.distinct_ears=2"]
SIZE = "512x512"
HEAD_TYPES = ("floret", "glume", "rachis")
pytestmark = [pytest.mark.slow,
              pytest.mark.filterwarnings("ignore:__array__ implementation doesn't accept a copy keyword")]


def _quiet(arguments):
    with contextlib.redirect_stdout(io.StringIO()):
        return main(arguments)


@pytest.fixture(scope="module")
def plot_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("plot") / "plot"
    settings = sum((["--set", s] for s in PLOT), [])
    assert _quiet(["plot", *settings, "--frames", "4", "--quality", "draft", "--seed", "1", "--no-render",
                   "--workers", "1", "--out", str(out)]) == 0
    return out


@pytest.fixture(scope="module")
def anthesis_groups(plot_dir):
    """Every group of stages/anthesis.obj: name -> (m, 3, 3) triangles in metres."""
    text = (plot_dir / "stages" / "anthesis.obj").read_text()
    vertices, groups, current = [], {}, None
    for line in text.splitlines():
        if line.startswith("v "):
            vertices.append(line[2:])
        elif line.startswith("o "):
            current = groups.setdefault(line[2:].strip(), [])
        elif line.startswith("f "):
            current.append([int(corner.split("/")[0]) - 1 for corner in line[2:].split()])
    points = np.loadtxt(io.StringIO("\n".join(vertices)))
    return {name: points[np.array(faces)] for name, faces in groups.items()}


@pytest.fixture(scope="module")
def gwhd(plot_dir, tmp_path_factory):
    out = tmp_path_factory.mktemp("gwhd") / "out"
    assert _quiet(["render", str(plot_dir), "--out", str(out), "--camera", "gwhd", "--frame", "1", "--size", SIZE,
                   "--labels"]) == 0
    return out


def _camera(out, index=0):
    entry = json.loads((out / "cameras.json").read_text())["cameras"][index]
    return Camera(np.array(entry["K"]), np.array(entry["world_to_camera"]), entry["width"], entry["height"])


def _own_mask(camera, triangles, ray_cast, margin=2):
    """Pixel centres whose rays hit ``triangles`` (the tests' own ray cast), as a mask."""
    pixels, _ = camera.project(triangles.reshape(-1, 3))
    low = np.maximum(np.floor(pixels.min(axis=0)).astype(int) - margin, 0)
    high = np.minimum(np.ceil(pixels.max(axis=0)).astype(int) + margin, [camera.width - 1, camera.height - 1])
    v, u = np.mgrid[low[1]:high[1] + 1, low[0]:high[0] + 1]
    rays = np.stack([u.ravel(), v.ravel(), np.ones(u.size)], axis=1) @ np.linalg.inv(camera.K).T
    directions = rays @ camera.world_to_camera[:3, :3]
    distance, _ = ray_cast(np.broadcast_to(camera.position, directions.shape), directions, triangles)
    mask = np.zeros((camera.height, camera.width), bool)
    hit = np.isfinite(distance)
    mask[v.ravel()[hit], u.ravel()[hit]] = True
    return mask


def test_the_plot_folder_holds_its_frames_and_gives_back_the_stage_geometry(plot_dir, anthesis_groups):
    """plot_frames.npz read back gives, organ by organ, the vertices stages/anthesis.obj holds."""
    from spica.outputs.plot_frames import read_plot_folder

    run, document = read_plot_folder(plot_dir)
    assert run.n_culms == len(document["culms"])
    frame = document["frames"]["stage_frames"]["anthesis"]
    checked = 0
    for c in np.flatnonzero(run.culm_kept)[:6]:
        for name, points, faces, _ in run.culm_parts(int(c), frame):
            np.testing.assert_allclose(points[faces] * 1e-3, anthesis_groups[f"{run.culm_ids[c]}.{name}"], atol=2e-6)
            checked += 1
    assert checked > 100


def test_every_label_file_and_the_world_of_the_plot(gwhd):
    from spica.commands.render import PLOT_LABEL_FILES

    document = json.loads((gwhd / "cameras.json").read_text())
    assert "plot.json" in document["world"]
    folder = gwhd / document["cameras"][0]["image"].split("/")[0]
    for name in PLOT_LABEL_FILES + ("rgb.png",):
        assert (folder / name).is_file(), name
    semantic = np.asarray(Image.open(folder / "semantic.png"))
    classes = json.loads((folder / "labels.json").read_text())["semantic"]
    shown = {classes[i] for i in np.unique(semantic)}
    assert {"ear", "leaf", "soil"} <= shown  # from above: heads among leaves over soil
    # the nadir camera 2 m above the ground, over the plot's centre, looking straight down
    camera = _camera(gwhd)
    np.testing.assert_allclose(camera.position, [0.0, 0.0, 2.0], atol=0.05)
    np.testing.assert_allclose(camera.world_to_camera[2, :3], [0.0, 0.0, -1.0], atol=1e-9)


def test_ids_name_plot_organs_and_leaves_and_stems_per_culm(gwhd):
    folder = next(p for p in gwhd.iterdir() if p.name.startswith("frame_"))
    labels = json.loads((folder / "labels.json").read_text())
    name = re.compile(r"^p\d{3}\.c\d+\.[a-z]+\.\d+$")
    for level in ("organ", "ear", "spikelet", "floret", "awn", "leaf", "stem"):
        with Image.open(folder / f"{level}.png") as picture:
            ids = np.asarray(picture)
        shown = set(np.unique(ids).tolist()) - {0}
        assert shown == {int(i) for i in labels[level]}, level  # every id shown is named, and no other
        for members in labels[level].values():
            members = [members] if isinstance(members, str) else members
            assert all(name.match(m) for m in members)
            assert len({m.rsplit(".", 2)[0] for m in members}) == 1, level  # an instance is one culm's
    for members in labels["stem"].values():
        assert {m.split(".")[2] for m in members} <= {"peduncle", "internode", "sheath"}
    for members in labels["leaf"].values():
        assert len(members) == 1 and members[0].split(".")[2] in ("leaf", "blade")


def test_every_mask_is_what_the_tests_own_ray_cast_sees_of_its_obj_triangles(gwhd, anthesis_groups, ray_cast):
    """Each instance's mask is the set of pixel centres whose nearest surface (the tests' own ray cast of the
    plot's OBJ triangles) is one of its organs: for an unoccluded instance the projection of its own triangles,
    for an occluded one (a head under its awns, a spikelet under a leaf) that projection less what lies in
    front of it. Large heads are sampled on a lattice of every third pixel."""
    camera = _camera(gwhd)
    coco = json.loads((gwhd / "coco.json").read_text())
    names = sorted(anthesis_groups)
    triangles = np.concatenate([anthesis_groups[name] for name in names])
    group = np.repeat(np.arange(len(names)), [len(anthesis_groups[name]) for name in names])
    index_of = {name: i for i, name in enumerate(names)}
    corners, depth = camera.project(triangles.reshape(-1, 3))
    assert (depth > 0).all()
    corners = corners.reshape(-1, 3, 2)
    low_corner, high_corner = corners.min(axis=1), corners.max(axis=1)
    checked = {1: 0, 2: 0, 3: 0}
    for annotation in coco["annotations"]:
        category = annotation["category_id"]
        if annotation["area"] < 100 or checked[category] >= 6:  # one edge pixel of 100 is the 1 %
            continue
        mask = coco_mask.decode(annotation["segmentation"]).astype(bool)
        rows, columns = np.nonzero(mask)
        low = np.maximum([columns.min() - 3, rows.min() - 3], 0)
        high = np.minimum([columns.max() + 3, rows.max() + 3], [camera.width - 1, camera.height - 1])
        near = (high_corner >= low - 1).all(axis=1) & (low_corner <= high + 1).all(axis=1)
        step = 1 if annotation["area"] < 1500 else 3
        v, u = np.mgrid[low[1]:high[1] + 1:step, low[0]:high[0] + 1:step]
        rays = np.stack([u.ravel(), v.ravel(), np.ones(u.size)], axis=1) @ np.linalg.inv(camera.K).T
        directions = rays @ camera.world_to_camera[:3, :3]
        _, hit = ray_cast(np.broadcast_to(camera.position, directions.shape), directions, triangles[near])
        seen = np.where(hit >= 0, group[near][np.maximum(hit, 0)], -1)
        expected = np.isin(seen, [index_of[name] for name in annotation["organs"]])
        found = mask[v.ravel(), u.ravel()]
        assert (found & expected).sum() / (found | expected).sum() >= 0.99, annotation["organs"][:2]
        checked[category] += 1
    assert checked[1] >= 3 and checked[2] >= 3  # heads and spikelets large enough for a 1 % test


def test_coco_loads_and_scores_ap_one_and_yolo_lies_in_the_unit_square(gwhd):
    ground_truth = COCO(str(gwhd / "coco.json"))
    assert len(ground_truth.getAnnIds(catIds=[1])) > 0
    for kind in ("bbox", "segm"):
        detections = ground_truth.loadRes([{"image_id": a["image_id"], "category_id": a["category_id"],
                                            "bbox": a["bbox"], "segmentation": a["segmentation"], "score": 1.0}
                                           for a in ground_truth.dataset["annotations"]])
        evaluation = COCOeval(ground_truth, detections, kind)
        # a plot's image holds hundreds of spikelets and grains: the summary's 100 detections would cap
        # recall, so AP (IoU 0.50:0.95, every area) is read at as many detections as there are instances
        evaluation.params.maxDets = [1, 10, len(ground_truth.dataset["annotations"])]
        with contextlib.redirect_stdout(io.StringIO()):
            evaluation.evaluate()
            evaluation.accumulate()
        precision = evaluation.eval["precision"][:, :, :, 0, -1]
        assert precision[precision > -1].mean() == pytest.approx(1.0)
    for folder in ("yolo", "yolo-seg"):
        lines = [line for path in (gwhd / folder / "labels").glob("*.txt") for line in path.read_text().splitlines()]
        assert lines
        values = np.array([float(x) for line in lines for x in line.split()[1:]])
        assert values.min() >= 0.0 and values.max() <= 1.0
    rows = (gwhd / "gwhd.csv").read_text().splitlines()
    assert rows[0] == "image_name,BoxesString,domain"
    for row in rows[1:]:
        boxes = row.split(",")[1]
        assert boxes == "no_box" or re.fullmatch(r"\d+ \d+ \d+ \d+(;\d+ \d+ \d+ \d+)*", boxes)


def _inside_fraction(camera, triangles):
    """The part of the pixel centres inside the union of the projected triangles that lie in the image
    (the tests' own, shapely); 0 when none is."""
    import shapely

    pixels, _ = camera.project(triangles.reshape(-1, 3))
    polygons = shapely.polygons(pixels.reshape(-1, 3, 2))
    outline = shapely.union_all(polygons[shapely.area(polygons) > 0])
    low, high = np.floor(pixels.min(axis=0)).astype(int), np.ceil(pixels.max(axis=0)).astype(int)
    v, u = np.mgrid[low[1]:high[1] + 1, low[0]:high[0] + 1]
    covered = shapely.contains_xy(outline, u.ravel(), v.ravel())
    inside = (u.ravel() >= 0) & (u.ravel() < camera.width) & (v.ravel() >= 0) & (v.ravel() < camera.height)
    return (covered & inside).sum() / max(covered.sum(), 1)


def test_gwhd_head_count_follows_the_border_rule(gwhd, anthesis_groups):
    """The heads of gwhd.csv are the visible heads with at least 30 % of their own projection in the image."""
    camera = _camera(gwhd)
    coco = json.loads((gwhd / "coco.json").read_text())
    rows = (gwhd / "gwhd.csv").read_text().splitlines()[1:]
    boxes = rows[0].split(",")[1]
    listed = 0 if boxes == "no_box" else len(boxes.split(";"))
    heads = {}
    for name, triangles in anthesis_groups.items():
        if name.split(".")[2] in HEAD_TYPES:
            heads.setdefault(name.rsplit(".", 2)[0], []).append(triangles)
    labelled = {a["organs"][0].rsplit(".", 2)[0]: a for a in coco["annotations"] if a["category_id"] == 1}
    in_view = cut = 0
    for culm, parts in heads.items():
        triangles = np.concatenate(parts)
        fraction = _inside_fraction(camera, triangles)
        if fraction == 0.0:
            assert culm not in labelled
            continue
        if culm not in labelled:  # wholly hidden under other organs: no pixel of it in the picture
            continue
        assert labelled[culm]["in_image_fraction"] == pytest.approx(fraction, abs=0.01)
        in_view += 1
        cut += fraction < 0.3
    assert in_view > 5 and cut >= 1  # the border of this view does cut heads
    assert listed == in_view - cut


def test_same_plot_same_seed_same_label_bytes(plot_dir, gwhd, tmp_path):
    again = tmp_path / "again"
    assert _quiet(["render", str(plot_dir), "--out", str(again), "--camera", "gwhd", "--frame", "1", "--size", SIZE,
                   "--labels"]) == 0
    files = sorted(p.relative_to(gwhd) for p in gwhd.rglob("*") if p.is_file())
    assert files == sorted(p.relative_to(again) for p in again.rglob("*") if p.is_file())
    for name in files:
        assert (gwhd / name).read_bytes() == (again / name).read_bytes(), name


def test_a_plot_folder_without_its_frames_exits_2(plot_dir, tmp_path, capsys):
    bare = tmp_path / "bare"
    bare.mkdir()
    (bare / "plot.json").write_bytes((plot_dir / "plot.json").read_bytes())
    assert main(["render", str(bare), "--out", str(tmp_path / "o")]) == 2
    error = capsys.readouterr().err.strip().splitlines()
    assert len(error) == 1 and "plot_frames.npz" in error[0]
    # the photoreal engine draws a plot too (tests/test_images_photoreal.py); its bad settings stop it before
    # anything is written
    assert main(["render", str(plot_dir), "--out", str(tmp_path / "o"), "--engine", "photoreal", "--samples", "0"]) == 2
    error = capsys.readouterr().err.strip().splitlines()
    assert len(error) == 1 and "--samples" in error[0]
    assert not (tmp_path / "o").exists()


def test_the_culms_out_of_view_are_left_out_and_nothing_drawn_changes(plot_dir):
    """A camera close over one end of the plot: the scene keeps the triangles of the culms it may see only, and
    every map and the picture are those of the scene with every culm's triangles."""
    from spica.commands.render import plot_camera, render_plot_frame
    from spica.images.shading import DEFAULT_LIGHTING
    from spica.outputs.plot_frames import read_plot_folder

    run, _ = read_plot_folder(plot_dir)
    wide = plot_camera(run, 1, "gwhd", size=(256, 256), rng=None)
    pose = wide.world_to_camera.copy()
    pose[:3, 3] -= pose[:3, :3] @ np.array([0.1, 0.0, -0.6])  # 0.6 m lower, 10 cm along +x: part of the plot
    camera = Camera(wide.K, pose, 256, 256)
    culled, culled_rgb, culled_drawn = render_plot_frame(run, 1, camera, name="a", lighting=DEFAULT_LIGHTING)
    whole, whole_rgb, whole_drawn = render_plot_frame(run, 1, camera, name="a", lighting=DEFAULT_LIGHTING, whole=True)
    drawn_culms = set(culled_drawn.culm[np.unique(culled_drawn.scene.face_organ[culled_drawn.scene.face_organ >= 0])])
    assert 0 < len(drawn_culms) < np.count_nonzero(run.culm_kept)  # some culms left out, some drawn
    assert len(culled.scene.faces) < len(whole.scene.faces)
    for level in ("organ", "ear", "spikelet", "floret", "awn", "leaf", "stem", "semantic"):
        np.testing.assert_array_equal(getattr(culled.maps, level), getattr(whole.maps, level), err_msg=level)
    np.testing.assert_array_equal(culled.maps.depth, whole.maps.depth)
    np.testing.assert_array_equal(culled.maps.normals, whole.maps.normals)
    np.testing.assert_array_equal(culled_rgb, whole_rgb)
    assert culled_drawn.organs.names.tolist() == whole_drawn.organs.names.tolist()
    assert (culled.maps.ear > 0).any()
