"""`spica synth`: a tiny dataset (three images of one small draft plot) on a LocalCluster and on a real
`dask scheduler` with `dask worker`s: the merged files, resuming, the same label bytes, bad designs."""

import contextlib
import io
import json
import shutil
from pathlib import Path

import numpy as np
import pytest
from pycocotools.coco import COCO

from spica.cli import main

pytestmark = [pytest.mark.slow,
              pytest.mark.filterwarnings("ignore:__array__ implementation doesn't accept a copy keyword")]

DESIGN = """\
[sample]
method = "lhs"
n = 3
seed = 2

[sample.parameters]
light.sun_elevation = [30.0, 70.0]
light.sun_azimuth = [0.0, 360.0]
soil.brightness = [0.6, 1.3]
camera.height = [1.8, 2.4]

[fixed]
plot.width = 0.3
plot.length = 0.2
plot.rows = 2
culms.distinct_ears = 2
seed = 1
camera.preset = "gwhd"
image.frame = 1
"""
OPTIONS = dict(frames=4, quality="draft", size=(256, 256), split=(0.34, 0.33, 0.33))


@pytest.fixture(scope="module")
def dataset(tmp_path_factory, one_worker_client):
    from spica.commands.synth import synth_command

    folder = tmp_path_factory.mktemp("synth")
    (folder / "design.toml").write_text(DESIGN)
    report = synth_command(folder / "design.toml", folder / "out", client=one_worker_client, **OPTIONS)
    assert report.images == 3 and report.rendered == 3 and report.plots_grown == 1 and not report.failed
    return folder


def _files(folder: Path) -> dict[str, bytes]:
    return {str(p.relative_to(folder)): p.read_bytes() for p in sorted(folder.rglob("*"))
            if p.is_file() and "plots" not in p.relative_to(folder).parts}


def test_the_dataset_records_every_image_and_its_merged_labels_load(dataset):
    out = dataset / "out"
    record = json.loads((out / "dataset.json").read_text())
    assert record["kind"] == "synth" and record["version"]
    assert [image["name"] for image in record["images"]] == ["run-1", "run-2", "run-3"]
    assert sorted(image["split"] for image in record["images"]) == ["test", "train", "val"]
    for image in record["images"]:
        assert {"light.sun_elevation", "soil.brightness", "camera.height", "plot.width"} <= set(image["values"])
        assert (out / image["image"]).is_file()
        # nadir at the sampled height above the ground (z = 0): the camera-frame z of the origin
        assert image["camera"]["world_to_camera"][2][3] == pytest.approx(image["values"]["camera.height"])
    plot = next(iter(record["plots"].values()))
    assert plot["config"]["plot"]["width"] == 0.3 and plot["seed"] == 1
    coco = COCO(str(out / "coco.json"))
    assert len(coco.getImgIds()) == 3 and len(coco.getAnnIds(catIds=[1])) > 10
    assert len({a["id"] for a in coco.dataset["annotations"]}) == len(coco.dataset["annotations"])
    for image in coco.dataset["images"]:
        assert (out / image["file_name"]).is_file() and image["split"] in ("train", "val", "test")
    lines = [line for path in (out / "yolo" / "labels").rglob("*.txt") for line in path.read_text().splitlines()]
    values = np.array([float(x) for line in lines for x in line.split()[1:]])
    assert len(lines) > 10 and values.min() >= 0.0 and values.max() <= 1.0
    rows = (out / "gwhd.csv").read_text().splitlines()
    assert rows[0] == "image_name,BoxesString,domain" and len(rows) == 4
    splits = sum(len((out / f"gwhd_{s}.csv").read_text().splitlines()) - 1 for s in ("train", "val", "test"))
    assert splits == 3
    heads = {a["image_id"]: 0 for a in coco.dataset["annotations"]}
    for annotation in coco.dataset["annotations"]:
        heads[annotation["image_id"]] += annotation["category_id"] == 1
    # the images differ in their light and soil: not three copies of one picture
    pictures = [(out / image["file_name"]).read_bytes() for image in coco.dataset["images"]]
    assert len(set(pictures)) == 3
    sheet = out / "contact_sheet.png"
    from PIL import Image

    with Image.open(sheet) as picture:
        assert picture.size == (4 * 256, 256)


def test_a_second_run_renders_nothing_and_a_lost_image_comes_back_byte_for_byte(dataset, one_worker_client):
    from spica.commands.synth import synth_command

    out = dataset / "out"
    before = _files(out)
    again = synth_command(dataset / "design.toml", out, client=one_worker_client, **OPTIONS)
    assert again.rendered == 0 and again.resumed == 3 and again.plots_grown == 0
    assert _files(out) == before
    shutil.rmtree(out / "images" / "run-2")
    third = synth_command(dataset / "design.toml", out, client=one_worker_client, **OPTIONS)
    assert third.rendered == 1 and third.plots_grown == 0
    assert _files(out) == before  # the same design and seed: the same label files, byte for byte


@pytest.mark.parametrize("line, expected", [
    ('camera.preset = "drone"', "camera.preset"),
    ("camera.zoom = 2", "camera.zoom"),
    ("plants.densty = 300", "plants.densty"),
    ("plot.row_spacing = -1", "plot.row_spacing"),
])
def test_a_bad_design_exits_2_with_one_line_before_anything(tmp_path, capsys, line, expected):
    design = tmp_path / "bad.toml"
    design.write_text(DESIGN.replace('camera.preset = "gwhd"', line if line.startswith("camera.preset") else
                                     f'camera.preset = "gwhd"\n{line}'))
    assert main(["synth", str(design), "--out", str(tmp_path / "out")]) == 2
    error = capsys.readouterr().err.strip().splitlines()
    assert len(error) == 1 and expected in error[0] and "bad.toml" in error[0]
    assert not (tmp_path / "out").exists()


def test_a_photoreal_design_renders_with_mitsuba_and_keeps_the_labels(dataset, one_worker_client, tmp_path):
    """`image.engine = "photoreal"` path-traces every image on the workers (the plot grown by the preview run
    reused): the pictures are new, with their alpha, and every label file is the preview dataset's, byte for
    byte (same names, so the same cameras; same plot); the merged COCO loads as the preview one does."""
    from spica.commands.synth import synth_command

    out = tmp_path / "out"
    out.mkdir()
    shutil.copytree(dataset / "out" / "plots", out / "plots")
    design = tmp_path / "photoreal.toml"
    design.write_text(DESIGN + 'image.engine = "photoreal"\nimage.draft = 1\nimage.samples = 4\n')
    report = synth_command(design, out, client=one_worker_client, **OPTIONS)
    assert report.rendered == 3 and report.plots_grown == 0 and not report.failed
    assert len(report.seconds) == 3 and min(report.seconds) > 0
    preview = dataset / "out"
    coco = COCO(str(out / "coco.json"))
    assert len(coco.getImgIds()) == 3 and len(coco.getAnnIds(catIds=[1])) > 10
    assert [a["segmentation"] for a in coco.dataset["annotations"]] == \
        [a["segmentation"] for a in json.loads((preview / "coco.json").read_text())["annotations"]]
    for image in json.loads((out / "dataset.json").read_text())["images"]:
        assert image["values"]["image.engine"] == "photoreal"
        folder = out / "images" / image["name"]
        frame = Path(image["image"]).parent.name
        for label in folder.joinpath(frame).iterdir():
            if label.name not in ("rgb.png", "alpha.png"):
                assert label.read_bytes() == (preview / "images" / image["name"] / frame / label.name).read_bytes()
        assert (folder / frame / "alpha.png").is_file()
        assert (folder / frame / "rgb.png").read_bytes() != (preview / "images" / image["name"] / frame /
                                                             "rgb.png").read_bytes()
        assert json.loads((folder / "sample.json").read_text())["variant"] in ("scalar_rgb", "llvm_ad_rgb")


@pytest.mark.parametrize("line, expected", [
    ('image.engine = "raytrace"', "expected one of preview, photoreal"),
    ("image.draft = 2", "expected 0 or 1"),
    ("image.samples = 0", "expected a positive number"),
])
def test_a_bad_engine_setting_exits_2_with_one_line(tmp_path, capsys, line, expected):
    design = tmp_path / "bad.toml"
    design.write_text(DESIGN + line + "\n")
    assert main(["synth", str(design), "--out", str(tmp_path / "out")]) == 2
    error = capsys.readouterr().err.strip().splitlines()
    assert len(error) == 1 and expected in error[0] and "bad.toml:" in error[0] and line.split()[0] in error[0]
    assert not (tmp_path / "out").exists()


def test_a_photoreal_design_without_mitsuba_exits_2_naming_what_to_install(tmp_path, capsys, monkeypatch):
    import sys

    monkeypatch.setitem(sys.modules, "mitsuba", None)
    design = tmp_path / "photo.toml"
    design.write_text(DESIGN + 'image.engine = "photoreal"\n')
    assert main(["synth", str(design), "--out", str(tmp_path / "out")]) == 2
    error = capsys.readouterr().err.strip().splitlines()
    assert len(error) == 1 and "pip install 'spica[render]'" in error[0] and "image.engine" in error[0]
    assert not (tmp_path / "out").exists()


def test_images_render_on_a_dask_scheduler_with_its_workers(dataset, tmp_path, dask_processes_type):
    """The plot grown by the LocalCluster run is reused; the images are rendered by two `dask worker`
    processes of a `dask scheduler` on 127.0.0.1, and are the LocalCluster's, byte for byte."""
    out = tmp_path / "out"
    out.mkdir()
    shutil.copytree(dataset / "out" / "plots", out / "plots")
    (tmp_path / "dask").mkdir()
    processes = dask_processes_type(tmp_path / "dask")
    try:
        processes.add_worker("w1")
        processes.add_worker("w2")
        with contextlib.redirect_stdout(io.StringIO()) as printed:
            code = main(["synth", str(dataset / "design.toml"), "--out", str(out), "--scheduler", processes.address,
                         "--workers", "2", "--frames", "4", "--quality", "draft", "--size", "256x256",
                         "--split", "0.34,0.33,0.33"])
    finally:
        processes.close()
    assert code == 0 and "3 rendered" in printed.getvalue() and "0 plots grown" in printed.getvalue()
    ours, theirs = _files(out), _files(dataset / "out")
    assert ours.keys() == theirs.keys()
    for name in ours:
        assert ours[name] == theirs[name], name
