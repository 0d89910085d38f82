"""spica batch over plots: a design naming a plot_config, checked before any run; two small plots whose swept
density shows in their files, the second byte for byte what `spica plot --set` writes; resume; a dask scheduler.

The plots are small (20 cm x 20 cm, one culm per plant, two distinct ears, 4 frames, draft): every test that
grows one is marked slow.
"""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pyarrow.parquet as pq
import pytest

from spica.batch.batch import run_design
from spica.batch.design import read_design
from spica.batch.plots import PLOT_COLUMNS, is_plot_complete, is_plot_design, plan_plot_runs
from spica.cli import main

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
FRAMES = 4
OPTIONS = dict(frames=FRAMES, quality="draft")
#: examples/small-plot.toml's keys, as --set items (the byte-for-byte comparison with spica plot)
SMALL_PLOT = ("plot.width=0.2", "plot.length=0.2", "tillers.ears_density=0", "tillers.mean=0", "culms.distinct_ears=2")
GRID = """[sample]
method = "grid"
n = 2

[sample.parameters]
plants.density = [200, 400]

[fixed]
plot_config = "small.toml"
seed = 1
"""


def _write(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


def _small_plot(folder: Path) -> Path:
    return _write(folder / "small.toml", (EXAMPLES / "small-plot.toml").read_text())


def _refused(arguments: list[str], capsys) -> str:
    """The one stderr line of a batch that exits 2."""
    assert main(arguments) == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1, lines
    return lines[0]


# ------------------------------------------------------------------ checked before any run (no Dask)


def test_a_bad_plot_key_exits_2_with_one_line_naming_the_file_line_and_key(tmp_path, capsys):
    _small_plot(tmp_path)
    design = _write(tmp_path / "design.toml", GRID.replace("plants.density =", "plants.densty ="))
    line = _refused(["batch", str(design), "--out", str(tmp_path / "out"), "--frames", "4"], capsys)
    assert "design.toml:6:" in line and "plants.densty" in line and "did you mean 'plants.density'" in line
    assert not (tmp_path / "out").exists()
    # an ear parameter is no plot key: it comes from a genotype's file or culms.ear_spread
    design = _write(tmp_path / "ear.csv", "plot_config,SPIKELETS\nsmall.toml,18\n")
    line = _refused(["batch", str(design), "--out", str(tmp_path / "out")], capsys)
    assert "ear.csv:1:" in line and "SPIKELETS" in line and "unknown plot configuration key" in line


def test_a_bad_value_names_the_row_the_key_and_what_was_expected(tmp_path, capsys):
    _small_plot(tmp_path)
    design = _write(tmp_path / "design.csv", "name,plot_config,plants.density\na,small.toml,300\nb,small.toml,-4\n")
    line = _refused(["batch", str(design), "--out", str(tmp_path / "out")], capsys)
    assert line.startswith("spica: error: ") and "design.csv:3:" in line and "plants.density" in line
    assert "expected at least 1" in line and "-4" in line
    # a value of the wrong kind, and a whole number where the plot wants one
    design = _write(tmp_path / "kind.csv", "plot_config,plants.layout,plot.rows\nsmall.toml,hexagonal,1\n")
    line = _refused(["batch", str(design), "--out", str(tmp_path / "out")], capsys)
    assert "kind.csv:2:" in line and "plants.layout" in line and "expected one of grid, random" in line
    design = _write(tmp_path / "rows.csv", "plot_config,plot.rows\nsmall.toml,1.5\n")
    assert "plot.rows: expected a whole number" in _refused(["batch", str(design), "--out", str(tmp_path / "o")],
                                                             capsys)
    # an ear parameter the genotype's model does not have, before any ear grows
    design = _write(tmp_path / "spread.csv", "plot_config,culms.ear_spread.SPIKLETS\nsmall.toml,0.1\n")
    line = _refused(["batch", str(design), "--out", str(tmp_path / "out")], capsys)
    assert "culms.ear_spread.SPIKLETS" in line and "SPIKELETS" in line
    assert not (tmp_path / "out").exists()


def test_a_missing_or_bad_plot_file_is_named(tmp_path, capsys):
    design = _write(tmp_path / "design.csv", "plot_config,plants.density\nnowhere.toml,300\n")
    line = _refused(["batch", str(design), "--out", str(tmp_path / "out")], capsys)
    assert "design.csv:2:" in line and "plot_config" in line and "nowhere.toml" in line
    # the plot file's own error: its file, line and key
    _write(tmp_path / "bad.toml", "[plot]\nwidth = 0.2\nrow_spacing = -3\n")
    design = _write(tmp_path / "design.csv", "plot_config,plants.density\nbad.toml,300\n")
    line = _refused(["batch", str(design), "--out", str(tmp_path / "out")], capsys)
    assert "bad.toml:3:" in line and "plot.row_spacing" in line
    # --outputs chooses ear files: refused for plots
    _small_plot(tmp_path)
    design = _write(tmp_path / "design.csv", "plot_config,plants.density\nsmall.toml,300\n")
    line = _refused(["batch", str(design), "--out", str(tmp_path / "out"), "--outputs", "npz"], capsys)
    assert "--outputs" in line


def test_the_plan_gives_each_run_its_configuration_seed_and_renders(tmp_path):
    _small_plot(tmp_path)
    design = read_design(_write(tmp_path / "design.csv", "name,plot_config,seed,plants.density,outputs.render\n"
                                                         "a,small.toml,3,300,true\nb,,,250.5,\n"))
    assert is_plot_design(design)
    tasks = plan_plot_runs(design, tmp_path / "out", frames=4, quality="draft", render=True)
    first, second = tasks
    assert first.config["plants.density"] == 300.0 and first.config["plot.width"] == 0.2 and first.seed == 3
    assert first.render and not second.render  # renders only where the design asks
    assert second.config["plot.width"] == 1.0 and second.seed is None  # "" is the default plot
    assert second.config["plants.density"] == 250.5
    assert first.folder == str((tmp_path / "out" / "runs" / "a").resolve())
    assert not plan_plot_runs(design, tmp_path / "out", frames=4, quality="draft", render=False)[0].render


def test_the_example_plot_design_is_valid(tmp_path):
    design = read_design(EXAMPLES / "batch-plots.toml")
    tasks = plan_plot_runs(design, tmp_path / "out", **OPTIONS)
    assert [task.config["plants.density"] for task in tasks] == [200.0, 400.0]
    assert all(task.config["plot.width"] == 0.2 and task.seed == 1 and not task.render for task in tasks)


# ------------------------------------------------------------------ grown (slow)


@pytest.fixture(scope="module")
def plot_batch(one_worker_client, tmp_path_factory):
    """The 2-run grid design over plants.density, run once for the tests of this module."""
    root = tmp_path_factory.mktemp("plot-batch")
    _small_plot(root)
    _write(root / "design.toml", GRID)
    summary = run_design(root / "design.toml", root / "out", client=one_worker_client, **OPTIONS)
    return root, summary


def _read_csv(path: Path) -> list[dict[str, str]]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


@pytest.mark.slow
def test_two_plots_show_the_swept_density_in_their_files_and_tables(plot_batch):
    root, summary = plot_batch
    out = root / "out"
    assert summary.column("status").to_pylist() == ["ok", "ok"]
    record = json.loads((out / "batch.json").read_text())
    assert record["runs_of"] == "plot" and record["counts"] == {"ok": 2, "failed": 0, "pending": 0, "resumed": 0}
    lines = _read_csv(out / "summary.csv")
    assert list(lines[0])[:4] == ["name", "plants.density", "plot_config", "seed"]
    assert list(lines[0])[-len(PLOT_COLUMNS):] == list(PLOT_COLUMNS)
    traits = pq.read_table(out / "traits.parquet").to_pylist()
    plants = {}
    for name, density, line in zip(("run-1", "run-2"), (200, 400), lines):
        folder = out / "runs" / name
        document = json.loads((folder / "plot.json").read_text())
        assert document["config"]["plants"]["density"] == density
        area = document["config"]["plot"]["width"] * document["config"]["plot"]["length"]
        # a grid plot sows round(density * area) plants: per m2 within half a plant of the asked density
        plants[name] = len(document["plants"])
        assert plants[name] == round(density * area)
        assert abs(plants[name] / area - density) <= 0.5 / area
        culms = [c for c in document["culms"] if not c["crowded_out"]]
        assert len(document["culms"]) == plants[name]  # one culm per plant: no tillers asked
        # summary.csv: the plot's own figures
        assert line["name"] == name and line["status"] == "ok" and int(line["plants.density"]) == density
        assert int(line["plants"]) == plants[name] and int(line["ears"]) == len(culms)
        assert float(line["plants_per_m2"]) == pytest.approx(plants[name] / area, rel=1e-9)
        manifest = json.loads((folder / "run.json").read_text())
        assert int(line["placement_tests"]) == manifest["placement"]["tests"] > 0
        assert "renders" not in manifest["files"] and not (folder / "renders").exists()  # --no-render unless asked
        assert manifest["batch"]["values"] == {"plants.density": density, "plot_config": "small.toml", "seed": 1}
        # traits.parquet: this plot's plot_traits.parquet rows, after its name and design values
        own = pq.read_table(folder / "plot_traits.parquet").to_pylist()
        mine = [row for row in traits if row["name"] == name]
        assert len(mine) == len(own) == len(culms) * FRAMES
        assert all(row["plants.density"] == density and row["seed"] == 1 for row in mine)
        selected = [{k: row[k] for k in own[0]} for row in mine]
        assert json.dumps(selected) == json.dumps(own)  # every value, NaN (no grains yet) included
    assert plants["run-2"] == 2 * plants["run-1"]


@pytest.mark.slow
def test_run_2_is_spica_plot_with_its_value_byte_for_byte(plot_batch, tmp_path):
    root, _ = plot_batch
    assert main(["plot", *sum((["--set", s] for s in SMALL_PLOT + ("plants.density=400",)), []), "--seed", "1",
                 "--frames", str(FRAMES), "--quality", "draft", "--workers", "1", "--no-render",
                 "--out", str(tmp_path / "alone")]) == 0
    alone, run = tmp_path / "alone", root / "out" / "runs" / "run-2"
    files = sorted(p.relative_to(alone) for p in alone.rglob("*") if p.is_file() and p.name != "run.json")
    assert {"plot.json", "plot_frames.npz", "plot_traits.parquet", "plot.glb", "stages/maturity.obj"} <= set(
        map(str, files))
    assert files == sorted(p.relative_to(run) for p in run.rglob("*") if p.is_file() and p.name != "run.json")
    for name in files:  # run.json holds timings and the batch record
        assert (alone / name).read_bytes() == (run / name).read_bytes(), name


@pytest.mark.slow
def test_resume_grows_only_the_missing_plot(plot_batch, one_worker_client):
    import shutil

    root, first = plot_batch
    out = root / "out"
    kept = {p: p.stat().st_mtime_ns for p in (out / "runs" / "run-2").rglob("*") if p.is_file()}
    table_before = pq.read_table(out / "traits.parquet")
    shutil.rmtree(out / "runs" / "run-1")
    summary = run_design(root / "design.toml", out, client=one_worker_client, **OPTIONS)
    assert summary.column("resumed").to_pylist() == [False, True] and (out / "runs" / "run-1" / "plot.json").is_file()
    assert {p: p.stat().st_mtime_ns for p in (out / "runs" / "run-2").rglob("*") if p.is_file()} == kept
    after = pq.read_table(out / "traits.parquet")
    assert after.schema == table_before.schema and after.num_rows == table_before.num_rows
    assert json.dumps(after.to_pylist()) == json.dumps(table_before.to_pylist())  # NaN is no Arrow equal of itself
    for column in ("plants", "ears", "placement_tests", "plants_per_m2"):
        assert summary.column(column).to_pylist() == first.column(column).to_pylist()
    # the same runs are complete; other frames, or an edited plot file, make other plots
    design = read_design(root / "design.toml")
    assert all(is_plot_complete(task) for task in plan_plot_runs(design, out, **OPTIONS))
    assert not any(is_plot_complete(task) for task in plan_plot_runs(design, out, frames=FRAMES + 1, quality="draft"))
    text = (root / "small.toml").read_text()
    _write(root / "small.toml", text.replace("width = 0.2", "width = 0.25"))
    try:
        assert not any(is_plot_complete(task) for task in plan_plot_runs(design, out, **OPTIONS))
    finally:
        _write(root / "small.toml", text)


@pytest.mark.slow
def test_a_plot_sweep_runs_on_a_dask_scheduler_with_two_workers(tmp_path, capsys, dask_processes_type):
    _small_plot(tmp_path)
    design = _write(tmp_path / "design.csv", "name,plot_config,seed,plants.density\nsparse,small.toml,2,150\n"
                                             "dense,small.toml,2,300\n")
    (tmp_path / "dask").mkdir()
    processes = dask_processes_type(tmp_path / "dask")
    try:
        processes.add_worker("w1")
        processes.add_worker("w2")
        code = main(["batch", str(design), "--out", str(tmp_path / "out"), "--scheduler", processes.address,
                     "--workers", "2", "--frames", "2", "--quality", "draft"])
        assert code == 0, capsys.readouterr().err
    finally:
        processes.close()
    record = json.loads((tmp_path / "out" / "batch.json").read_text())
    assert record["cluster"]["scheduler"] == processes.address and record["cluster"]["workers"] == 2
    assert [run["status"] for run in record["runs"]] == ["ok", "ok"]
    assert all(run["worker"] and run["worker"].startswith("tcp://127.0.0.1:") for run in record["runs"])
    for run, density in zip(record["runs"], (150, 300)):
        document = json.loads((tmp_path / "out" / "runs" / run["name"] / "plot.json").read_text())
        assert len(document["plants"]) == round(density * 0.04) == run["figures"]["plants"]
        # the plot grew whole in its worker: no cluster of its own
        assert json.loads((tmp_path / "out" / "runs" / run["name"] / "run.json").read_text())["cluster"] is None
    assert "2 of 2 runs ok" in capsys.readouterr().out
