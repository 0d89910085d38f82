"""spica batch on a LocalCluster of 2 worker processes: tables, same bytes as spica grow, resume, failures."""

import csv
import dataclasses
import datetime as dt
import json
import re
from pathlib import Path

import pyarrow.parquet as pq
import pytest

from spica.batch.batch import run_design
from spica.batch.cluster import open_client
from spica.cli import main
from spica.commands.grow import grow_command
from spica.outputs.profile import profile_of_file

# a LocalCluster and whole batches, interrupted and resumed: the slow part of `make test`
pytestmark = pytest.mark.slow

FRAMES = 6
OPTIONS = dict(frames=FRAMES, quality="draft", render=False)
DESIGN = "name,seed,SPIKELETS,AWNED\nawned-1,1,6,1\nbare-2,2,6,0\nawned-3,3,7,1\nbare-4,4,7,0\n"


@pytest.fixture(scope="module")
def client():
    with open_client(workers=2) as client:
        yield client


@pytest.fixture(scope="module")
def batch(client, tmp_path_factory):
    """The 4-run design, run once for the tests of this module."""
    root = tmp_path_factory.mktemp("batch")
    (root / "design.csv").write_text(DESIGN)
    summary = run_design(root / "design.csv", root / "out", client=client, **OPTIONS)
    return root, summary


def _read_csv(path: Path) -> list[dict[str, str]]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_four_runs_give_folders_and_tables(batch, client):
    root, summary = batch
    out = root / "out"
    assert summary.column("name").to_pylist() == ["awned-1", "bare-2", "awned-3", "bare-4"]
    assert summary.column("status").to_pylist() == ["ok"] * 4
    record = json.loads((out / "batch.json").read_text())
    assert record["counts"] == {"ok": 4, "failed": 0, "pending": 0, "resumed": 0}
    assert record["cluster"]["workers"] == 2 and record["design"]["columns"] == ["seed", "SPIKELETS", "AWNED"]
    workers = {run["worker"] for run in record["runs"]}
    assert workers <= set(client.scheduler_info()["workers"])
    # every run folder is complete: the files run.json lists, and nothing half-written beside them
    assert sorted(p.name for p in (out / "runs").iterdir()) == sorted(summary.column("name").to_pylist())
    for name in summary.column("name").to_pylist():
        folder = out / "runs" / name
        manifest = json.loads((folder / "run.json").read_text())
        assert sorted(str(p.relative_to(folder)) for p in folder.rglob("*") if p.is_file()) == manifest["files"]
        assert manifest["batch"]["name"] == name and manifest["frames"] == FRAMES
    # traits.parquet: runs x frames rows, design columns typed, traits equal to each run's traits.csv
    table = pq.read_table(out / "traits.parquet")
    assert table.num_rows == 4 * FRAMES
    assert table.schema.field("SPIKELETS").type == "int64" and table.schema.field("seed").type == "int64"
    rows = table.to_pylist()
    design = {r["name"]: r for r in _read_csv(root / "design.csv")}
    for row in rows:
        assert row["SPIKELETS"] == int(design[row["name"]]["SPIKELETS"])
    for name in design:
        traits = _read_csv(out / "runs" / name / "traits.csv")
        mine = [r for r in rows if r["name"] == name]
        assert [r["frame"] for r in mine] == [int(t["frame"]) for t in traits]
        for column in ("spike_length_mm", "n_grains", "zadoks"):
            assert [r[column] for r in mine] == [float(t[column]) if "." in t[column] else int(t[column])
                                                 for t in traits]
    # summary.csv: one row per run, the mature traits are each run's last traits.csv row
    lines = _read_csv(out / "summary.csv")
    assert [line["name"] for line in lines] == list(design)
    for line in lines:
        last = _read_csv(out / "runs" / line["name"] / "traits.csv")[-1]
        assert line["status"] == "ok" and line["error"] == ""
        assert all(line[key] == last[key] for key in last if key != "frame")
        assert line["AWNED"] == design[line["name"]]["AWNED"]
        # profile figures: what spica profile measures on the run's own ear_frames.npz
        profile = profile_of_file(out / "runs" / line["name"] / "ear_frames.npz")
        assert float(line["profile_volume_mm3"]) == pytest.approx(profile.volume_mm3, abs=1e-4)
        assert float(line["profile_peak_pos"]) == pytest.approx(profile.peak_pos, abs=1e-4)
        assert [float(line[f"profile_p{i:02d}"]) for i in range(20)] == pytest.approx(profile.bins, abs=1e-4)
        assert max(float(line[f"profile_p{i:02d}"]) for i in range(20)) == 1.0


def test_a_batch_run_equals_spica_grow_byte_for_byte(batch, tmp_path):
    root, _ = batch
    alone = grow_command(seed=3, frames=FRAMES, quality="draft", render=False, parameters={"SPIKELETS": 7, "AWNED": 1},
                         out=str(tmp_path / "alone"))
    for name in ("ear_frames.npz", "traits.csv", "ear.glb"):
        assert (alone.out / name).read_bytes() == (root / "out" / "runs" / "awned-3" / name).read_bytes(), name


def test_resume_recomputes_only_the_missing_run(batch, client):
    import shutil

    root, _ = batch
    out = root / "out"
    before = {p: p.stat().st_mtime_ns for p in (out / "runs").rglob("*") if p.is_file()}
    table_before = pq.read_table(out / "traits.parquet")
    shutil.rmtree(out / "runs" / "bare-2")
    summary = run_design(root / "design.csv", out, client=client, **OPTIONS)
    assert summary.column("resumed").to_pylist() == [True, False, True, True]
    after = {p: p.stat().st_mtime_ns for p in (out / "runs").rglob("*") if p.is_file()}
    assert set(after) == set(before)
    changed = {p.relative_to(out / "runs").parts[0] for p in after if after[p] != before[p]}
    assert changed == {"bare-2"}
    assert pq.read_table(out / "traits.parquet").equals(table_before)
    assert summary.column("profile_volume_mm3").to_pylist()[0] == batch[1].column("profile_volume_mm3").to_pylist()[0]
    # other frames or quality are other runs: nothing is taken as complete
    assert not any(run_design(root / "design.csv", root / "other", client=client, frames=4, quality="draft",
                              render=False).column("resumed").to_pylist())


@pytest.mark.alone  # its watcher races the stopped writer: no other test file beside it
def test_an_interrupted_batch_resumes(batch, client, tmp_path, stopped_in_group):
    """``spica batch`` killed while a run writes (its writer stopped between two files by the test
    hook) leaves the complete runs and a hidden partial folder; the same command again redoes only
    the unfinished runs, removes the partial folder, and gives the bytes of an uninterrupted batch."""
    import os
    import shutil
    import signal
    import subprocess
    import sys
    import time

    from spica.outputs.writer import STOP_AFTER_VARIABLE

    root, _ = batch
    out = tmp_path / "out"
    shutil.copytree(root / "out", out)
    for name in ("bare-2", "bare-4"):  # not done yet when the batch was interrupted
        shutil.rmtree(out / "runs" / name)
    command = [sys.executable, "-m", "spica", "batch", str(root / "design.csv"), "--out", str(out), "--workers", "1",
               "--frames", str(FRAMES), "--quality", "draft", "--no-render"]
    interrupted = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                   start_new_session=True, env={**os.environ, STOP_AFTER_VARIABLE: "ear_frames.npz"})
    try:
        deadline = time.monotonic() + 600
        while not stopped_in_group(interrupted.pid):
            assert interrupted.poll() is None and time.monotonic() < deadline, "the batch never stopped in a run"
            time.sleep(0.1)
    finally:
        os.killpg(interrupted.pid, signal.SIGKILL)
        interrupted.wait(timeout=60)
    left = sorted(p.name for p in (out / "runs").iterdir())
    assert [name for name in left if not name.startswith(".")] == ["awned-1", "awned-3"]
    [partial] = [name for name in left if name.startswith(".")]
    assert re.fullmatch(r"\.bare-[24]\.partial-[0-9a-f]{8}", partial)
    assert sorted(p.name for p in (out / "runs" / partial).iterdir()) == ["ear_frames.npz"]
    # the same batch again, uninterrupted
    summary = run_design(root / "design.csv", out, client=client, **OPTIONS)
    assert summary.column("status").to_pylist() == ["ok"] * 4
    assert summary.column("resumed").to_pylist() == [True, False, True, False]
    assert sorted(p.name for p in (out / "runs").iterdir()) == ["awned-1", "awned-3", "bare-2", "bare-4"]
    for name in ("bare-2", "bare-4"):
        for file in ("ear_frames.npz", "traits.csv"):
            assert (out / "runs" / name / file).read_bytes() == (root / "out" / "runs" / name / file).read_bytes()
    assert pq.read_table(out / "traits.parquet").equals(pq.read_table(root / "out" / "traits.parquet"))


def test_is_complete_refuses_a_missing_file_and_a_partial_folder(batch, tmp_path):
    """A run folder is complete only when its run.json is this run's and every file it lists is there."""
    import shutil

    from spica.batch.design import read_design
    from spica.batch.runs import is_complete, plan_runs

    root, _ = batch
    [task] = [t for t in plan_runs(read_design(root / "design.csv"), tmp_path / "out", frames=FRAMES,
                                   quality="draft", render=False) if t.name == "awned-1"]
    folder = Path(task.folder)
    shutil.copytree(root / "out" / "runs" / "awned-1", folder)
    assert is_complete(task)
    # other settings: another run
    assert not is_complete(dataclasses.replace(task, record={**task.record, "name": "other"}))
    for name in ("traits.csv", "ear_frames.npz"):
        moved = folder.parent / f"{name}.aside"
        (folder / name).rename(moved)
        assert not is_complete(task), name
        moved.rename(folder / name)
    assert is_complete(task)
    # what a writer killed between two files leaves (its files, no run.json yet), under the run's name
    (folder / "run.json").unlink()
    assert not is_complete(task)
    (folder / "run.json").write_text("{\"generator\": \"spica\", \"batch\"")  # cut short
    assert not is_complete(task)


def test_a_failing_run_is_recorded_and_the_rest_complete(client, tmp_path, capsys):
    start = dt.date(2026, 6, 1)
    days = [f"{start + dt.timedelta(days=d)},8,22" for d in range(30)]  # ends long before maturity
    (tmp_path / "short.csv").write_text("date,tmin,tmax\n" + "\n".join(days) + "\n")
    (tmp_path / "design.csv").write_text("name,seed,weather.file\ngood,1,\nshort,2,short.csv\nalso-good,3,\n")
    out = tmp_path / "out"
    code = main(["batch", str(tmp_path / "design.csv"), "--out", str(out), "--frames", str(FRAMES),
                 "--quality", "draft", "--no-render", "--outputs", "npz", "--scheduler", client.scheduler.address])
    captured = capsys.readouterr()
    assert code == 1
    assert "2 of 3 runs ok, 1 failed" in captured.out
    summary = {row["name"]: row for row in _read_csv(out / "summary.csv")}
    assert summary["good"]["status"] == summary["also-good"]["status"] == "ok"
    error = summary["short"]["error"]
    assert summary["short"]["status"] == "failed" and "short.csv" in error and "\n" not in error
    record = {run["name"]: run for run in json.loads((out / "batch.json").read_text())["runs"]}
    assert record["short"]["error"] == error and record["good"]["error"] is None
    assert f"spica: run short failed: {error}" in captured.err
    # --outputs npz: the npz, the traits the tables need, and run.json
    assert sorted(p.name for p in (out / "runs" / "good").iterdir()) == ["ear_frames.npz", "run.json", "traits.csv"]
    assert not (out / "runs" / "short").exists()
    assert pq.read_table(out / "traits.parquet").num_rows == 2 * FRAMES
