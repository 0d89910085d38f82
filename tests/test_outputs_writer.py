"""write_outputs: every output file, atomic replacement, failures leave the old folder intact."""

import csv
import json
import os
import re

import numpy as np
import pytest
import trimesh
from PIL import Image

import spica.outputs.writer as writer
from spica.errors import InputError, SpicaError
from spica.outputs.profile import format_profile_csv, profile_of_file
from benchmarks.scenes import synthetic_ear_run
from spica.beside import SWITCH, can_fork
from spica.outputs.npz import read_ear_frames
from spica.outputs.writer import write_outputs
from spica.run import STAGES, TRAIT_COLUMNS


@pytest.fixture(scope="module")
def run():
    return synthetic_ear_run(n_frames=10, n_spikelets=4)


def snapshot(folder):
    return {path.relative_to(folder).as_posix(): path.read_bytes()
            for path in sorted(folder.rglob("*")) if path.is_file()}


def leftovers(parent, name):
    return sorted(p.name for p in parent.iterdir() if p.name.startswith(f".{name}."))


@pytest.fixture(scope="module")
def full(run, tmp_path_factory):
    folder = tmp_path_factory.mktemp("full") / "spica-out"
    calls = []
    written = write_outputs(run, folder, render=True, usd=True, progress=lambda *a: calls.append(a))
    return folder, written, calls


def test_every_spec_file_exists_and_parses(run, full):
    folder, written, _ = full
    assert written.folder == folder
    assert read_ear_frames(folder / "ear_frames.npz").n_frames == run.n_frames
    rows = list(csv.reader((folder / "traits.csv").read_text().splitlines()))
    assert rows[0] == list(TRAIT_COLUMNS) and len(rows) == run.n_frames + 1
    # profile.csv is what `spica profile ear_frames.npz --frame <maturity>` measures
    maturity = json.loads((folder / "run.json").read_text())["stage_frames"]["maturity"]
    mature = profile_of_file(folder / "ear_frames.npz", frame=maturity)
    assert (folder / "profile.csv").read_text() == format_profile_csv(mature)
    scene = trimesh.load(folder / "ear.glb", force="scene")
    assert sorted(scene.geometry) == sorted(run.organ_name.tolist())
    for stage in STAGES:
        mesh = trimesh.load(folder / "stages" / f"{stage}.obj", force="mesh", process=False)
        assert len(mesh.faces) > 0
        assert (folder / "stages" / f"{stage}.mtl").is_file()
        with Image.open(folder / "renders" / f"{stage}_front.png") as image:
            assert image.size == (800, 1000)
    for view in ("side", "top"):
        assert (folder / "renders" / f"maturity_{view}.png").is_file()
    with Image.open(folder / "growth.png") as image:
        assert image.format == "PNG"
    assert (folder / "ear.usdc").stat().st_size > 0
    manifest = json.loads((folder / "run.json").read_text())
    assert manifest["files"] == sorted(snapshot(folder))
    assert list(written.files) == manifest["files"]
    assert {"outputs", "outputs.ear.glb", "outputs.renders"} <= set(manifest["timings"])
    assert leftovers(folder.parent, folder.name) == []


def test_progress_is_monotone_and_ends_at_one(full):
    _, _, calls = full
    names = [name for name, _ in calls]
    fractions = [fraction for _, fraction in calls]
    assert names[0] == "ear_frames.npz" and names[-1] == "done"
    assert {"ear.glb", "renders", "ear.usdc", "run.json"} <= set(names)
    assert fractions[0] == 0.0 and fractions[-1] == 1.0
    assert all(b > a for a, b in zip(fractions, fractions[1:]))


def test_same_run_same_bytes(run, tmp_path):
    first = snapshot(write_outputs(run, tmp_path / "a", render=False).folder)
    again = synthetic_ear_run(n_frames=10, n_spikelets=4)
    second = snapshot(write_outputs(again, tmp_path / "b", render=False).folder)
    for name in ("ear_frames.npz", "traits.csv", "profile.csv", "ear.glb", "stages/maturity.obj",
                 "stages/maturity.mtl"):
        assert first[name] == second[name], name
    assert set(first) == set(second)


@pytest.mark.slow
def test_replaces_an_earlier_output_completely(run, tmp_path):
    folder = tmp_path / "out"
    write_outputs(run, folder, render=True)
    assert (folder / "renders").is_dir()
    other = synthetic_ear_run(n_frames=10, n_spikelets=4, seed=5)
    write_outputs(other, folder, render=False)
    assert not (folder / "renders").exists()  # nothing stale survives from the first run
    assert np.array_equal(read_ear_frames(folder / "ear_frames.npz").vertices, other.vertices)
    assert leftovers(tmp_path, "out") == []


@pytest.mark.parametrize("failure", [RuntimeError("writer bug"), KeyboardInterrupt(),
                                     OSError(28, "No space left on device")],
                         ids=["error", "interrupt", "disk-full"])
def test_failure_midway_leaves_earlier_output_untouched(run, tmp_path, monkeypatch, failure):
    folder = tmp_path / "out"
    write_outputs(run, folder, render=False)
    before = snapshot(folder)
    reached = []

    def failing(*args, **kwargs):
        reached.append(True)
        raise failure

    monkeypatch.setattr(writer, "write_stage_meshes", failing)
    other = synthetic_ear_run(n_frames=10, n_spikelets=4, seed=9)
    expected = SpicaError if isinstance(failure, OSError) else type(failure)
    with pytest.raises(expected) as error:
        write_outputs(other, folder, render=False)
    assert reached
    assert snapshot(folder) == before
    assert leftovers(tmp_path, "out") == []
    if isinstance(failure, OSError):
        assert "unchanged" in str(error.value) and not isinstance(error.value, InputError)


@pytest.mark.parametrize("failure", [RuntimeError("plot bug"), OSError(28, "No space left on device"),
                                     SpicaError("no fonts")], ids=["error", "disk-full", "spica-error"])
def test_a_picture_drawn_beside_that_fails_leaves_earlier_output_untouched(run, tmp_path, monkeypatch, failure):
    """With the renders, growth.png and the renders are drawn in a forked process: a failure there
    reaches the caller as it would from here, and nothing is replaced."""
    assert can_fork()  # Linux, not a daemonic process: the pictures are drawn beside
    folder = tmp_path / "out"
    write_outputs(run, folder, render=False)
    before = snapshot(folder)

    def failing(*args, **kwargs):
        (args[1].parent / "child-was-here").write_text(str(os.getpid()))
        raise failure

    monkeypatch.setattr(writer, "plot_growth", failing)
    expected = SpicaError if isinstance(failure, OSError) else type(failure)  # as if written here
    with pytest.raises(expected) as error:
        write_outputs(synthetic_ear_run(n_frames=10, n_spikelets=4, seed=9), folder, render=True)
    assert (folder.parent / "child-was-here").exists() is False  # it wrote into the temporary folder
    if isinstance(failure, OSError):
        assert "No space left on device" in str(error.value) and "growth.png" in str(error.value)
        assert "unchanged" in str(error.value)
    else:
        assert str(error.value) == str(failure)
        assert any("in the process writing" in note for note in getattr(error.value, "__notes__", []))
    assert snapshot(folder) == before
    assert leftovers(tmp_path, "out") == []


def test_pictures_drawn_beside_are_the_bytes_drawn_in_process(run, tmp_path, monkeypatch):
    """The renders and growth.png, drawn in a forked process (renders on), are the bytes drawn in line
    (SPICA_BESIDE=0); without the renders growth.png is drawn in line anyway."""
    beside = snapshot(write_outputs(run, tmp_path / "beside", render=True).folder)
    monkeypatch.setenv(SWITCH, "0")  # everything in line
    inline = snapshot(write_outputs(run, tmp_path / "inline", render=True).folder)
    assert beside.keys() == inline.keys() and "growth.png" in beside and any(n.startswith("renders/") for n in beside)
    assert all(beside[name] == inline[name] for name in beside if name != "run.json")
    timings = {json.loads(inline["run.json"])["timings"][k] is not None for k in ("outputs", "outputs.growth.png")}
    assert timings == {True}


def test_failure_on_first_write_creates_nothing(run, tmp_path, monkeypatch):
    monkeypatch.setattr(writer, "write_gltf", lambda *a, **k: (_ for _ in ()).throw(RuntimeError("boom")))
    with pytest.raises(RuntimeError, match="boom"):
        write_outputs(run, tmp_path / "new", render=False)
    assert list(tmp_path.iterdir()) == []


def test_parent_that_is_a_file_is_an_input_error(run, tmp_path):
    blocker = tmp_path / "file.txt"
    blocker.write_text("keep me")
    with pytest.raises(InputError) as error:
        write_outputs(run, blocker / "out", render=False)
    assert error.value.parameter == "out"
    assert str(blocker / "out") in str(error.value)
    assert blocker.read_text() == "keep me"


@pytest.mark.skipif(os.geteuid() == 0, reason="root may write into read-only folders")
def test_read_only_parent_is_an_input_error(run, tmp_path):
    parent = tmp_path / "locked"
    parent.mkdir()
    parent.chmod(0o500)
    try:
        with pytest.raises(InputError, match="cannot write"):
            write_outputs(run, parent / "out", render=False)
    finally:
        parent.chmod(0o700)


def test_unwritable_system_location_is_an_input_error(run):
    with pytest.raises(InputError) as error:
        write_outputs(run, "/proc/spica-out", render=False)
    assert error.value.parameter == "out" and "/proc/spica-out" in str(error.value)


def test_out_that_is_a_file_is_refused_and_kept(run, tmp_path):
    target = tmp_path / "out"
    target.write_text("data")
    with pytest.raises(InputError, match="not a folder"):
        write_outputs(run, target, render=False)
    assert target.read_text() == "data"


def test_foreign_folder_is_never_replaced(run, tmp_path):
    folder = tmp_path / "thesis"
    folder.mkdir()
    (folder / "chapter1.tex").write_text("precious")
    (folder / "run.json").write_text('{"generator": "someone else"}')
    before = snapshot(folder)
    with pytest.raises(InputError, match="not a spica output folder"):
        write_outputs(run, folder, render=False)
    assert snapshot(folder) == before
    assert leftovers(tmp_path, "thesis") == []


def test_current_folder_is_refused(run, tmp_path, monkeypatch):
    write_outputs(run, tmp_path / "out", render=False)
    monkeypatch.chdir(tmp_path / "out")
    with pytest.raises(InputError, match="current folder"):
        write_outputs(run, ".", render=False)
    assert (tmp_path / "out" / "run.json").is_file()


def test_empty_existing_folder_is_used(run, tmp_path):
    (tmp_path / "out").mkdir()
    written = write_outputs(run, tmp_path / "out", render=False)
    assert "run.json" in written.files


# a writer in a thread that is not the main one (a Dask worker's task thread is not), on one CPU, beside a
# main thread that runs only when nothing else can (SCHED_IDLE): a stop that does not halt the writer
# thread itself at once lets it write the next files before the main thread gets to stop the process
_STOPPED_IN_A_THREAD = """
import os, sys, threading
from benchmarks.scenes import synthetic_ear_run
from spica.outputs.writer import write_outputs

run = synthetic_ear_run(n_frames=10, n_spikelets=4)
os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})  # inherited by the writer thread
start = threading.Event()


def write():
    start.wait()
    write_outputs(run, sys.argv[1], render=False)


writer = threading.Thread(target=write)
writer.start()
os.sched_setscheduler(0, os.SCHED_IDLE, os.sched_param(0))  # the main thread only: the writer has started
start.set()
writer.join()
"""


@pytest.mark.skipif(not (hasattr(os, "SCHED_IDLE") and hasattr(os, "sched_setaffinity")),
                    reason="needs Linux scheduling policies")
def test_the_stop_hook_halts_a_writer_thread_before_its_next_file(tmp_path, stopped_in_group):
    """``SPICA_TEST_STOP_AFTER=ear_frames.npz`` stops the writer between that file and traits.csv even
    when the writer is not the main thread and keeps the CPU: what the kill tests of spica batch rely on."""
    import subprocess
    import sys
    import time
    from pathlib import Path

    child = subprocess.Popen([sys.executable, "-c", _STOPPED_IN_A_THREAD, str(tmp_path / "out")],
                             cwd=Path(__file__).resolve().parents[1], start_new_session=True,
                             env={**os.environ, writer.STOP_AFTER_VARIABLE: "ear_frames.npz"})
    try:
        deadline = time.monotonic() + 300
        while not stopped_in_group(child.pid):
            assert child.poll() is None and time.monotonic() < deadline, "the writer never stopped"
            time.sleep(0.05)
        left = sorted(p.name for p in tmp_path.iterdir())
        [partial] = left  # nothing under the run's own name
        assert re.fullmatch(r"\.out\.partial-[0-9a-f]{8}", partial)
        assert sorted(p.name for p in (tmp_path / partial).iterdir()) == ["ear_frames.npz"]
    finally:
        child.kill()
        child.wait(timeout=60)
