"""spica batch against a real `dask scheduler` and 2 `dask worker` processes on 127.0.0.1.

The processes are the venv's own ``dask`` command, on free ports (port 0, the address read from
a scheduler file), each in its own process group so a test can kill one whole worker (nanny and
worker process) at once; every one is ended when the module's tests are done.
"""

import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from spica.batch.batch import run_design
from spica.cli import main

# a dask scheduler and worker processes, killed and restarted: the slow part of `make test`
pytestmark = pytest.mark.slow

FRAMES = 6
DESIGN = "name,seed,SPIKELETS\nr1,1,6\nr2,2,7\nr3,3,6\nr4,4,7\n"
TIMEOUT = 120  # seconds for any one process to come up


def _dask() -> str:
    path = Path(sys.executable).parent / "dask"
    if not path.exists():
        pytest.fail(f"the dask command is not in the venv ({path})")
    return str(path)


def _start(arguments: list[str], log: Path, env: dict[str, str] | None = None) -> subprocess.Popen:
    handle = open(log, "wb")
    try:
        return subprocess.Popen([_dask(), *arguments], stdout=handle, stderr=subprocess.STDOUT,
                                start_new_session=True, env={**os.environ, **(env or {})})
    finally:
        handle.close()


def _end(process: subprocess.Popen) -> None:
    if process.poll() is not None:
        return
    for sig, wait in ((signal.SIGTERM, 10), (signal.SIGKILL, 10)):
        try:
            os.killpg(process.pid, sig)
        except ProcessLookupError:
            return
        try:
            process.wait(timeout=wait)
            return
        except subprocess.TimeoutExpired:
            continue


class DaskProcesses:
    """A scheduler and named workers; ``kill(name)`` ends one worker's whole process group."""

    def __init__(self, folder: Path):
        self.folder = folder
        self.scheduler_file = folder / "scheduler.json"
        self.scheduler = _start(["scheduler", "--host", "127.0.0.1", "--port", "0", "--dashboard-address",
                                 "127.0.0.1:0", "--scheduler-file", str(self.scheduler_file)],
                                folder / "scheduler.log")
        self.workers: dict[str, subprocess.Popen] = {}
        deadline = time.monotonic() + TIMEOUT
        while not self.scheduler_file.exists():
            if self.scheduler.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError("the dask scheduler did not start: "
                                   + (folder / "scheduler.log").read_text(errors="replace")[-2000:])
            time.sleep(0.1)
        time.sleep(0.2)  # the file is written whole, but give it a moment
        self.address = json.loads(self.scheduler_file.read_text())["address"]

    def add_worker(self, name: str, env: dict[str, str] | None = None) -> None:
        self.workers[name] = _start(["worker", self.address, "--name", name, "--nthreads", "1", "--host",
                                     "127.0.0.1", "--no-dashboard", "--death-timeout", "60"],
                                    self.folder / f"{name}.log", env)

    def end(self, name: str) -> None:
        """Stop one worker as an operator would (SIGTERM, then SIGKILL)."""
        _end(self.workers.pop(name))

    def kill(self, name: str) -> None:
        os.killpg(self.workers[name].pid, signal.SIGKILL)
        self.workers[name].wait(timeout=30)

    def close(self) -> None:
        for process in [*self.workers.values(), self.scheduler]:
            _end(process)


@pytest.fixture(scope="module")
def dask_processes(tmp_path_factory):
    # one scheduler and two workers for the module; the kill test is last
    processes = DaskProcesses(tmp_path_factory.mktemp("dask"))
    try:
        processes.add_worker("w1")
        processes.add_worker("w2")
        yield processes
    finally:
        processes.close()


def _complete(folder: Path) -> bool:
    try:
        manifest = json.loads((folder / "run.json").read_text())
    except (OSError, ValueError):
        return False
    files = sorted(str(p.relative_to(folder)) for p in folder.rglob("*") if p.is_file())
    return files == manifest["files"]


def test_the_cli_runs_a_design_on_a_dask_scheduler(dask_processes, tmp_path, capsys):
    (tmp_path / "design.csv").write_text(DESIGN)
    out = tmp_path / "out"
    code = main(["batch", str(tmp_path / "design.csv"), "--out", str(out), "--scheduler", dask_processes.address,
                 "--workers", "2", "--frames", str(FRAMES), "--quality", "draft", "--outputs", "npz"])
    assert code == 0, capsys.readouterr().err
    record = json.loads((out / "batch.json").read_text())
    assert record["cluster"]["scheduler"] == dask_processes.address and record["cluster"]["workers"] == 2
    assert record["cluster"]["local"] is False
    assert [run["status"] for run in record["runs"]] == ["ok"] * 4
    assert all(_complete(out / "runs" / name) for name in ("r1", "r2", "r3", "r4"))


@pytest.mark.alone  # its watcher races the stopped writer: no other test file beside it
def test_a_worker_killed_between_two_files_loses_no_run(dask_processes, tmp_path, stopped_in_group):
    """A worker is stopped by the writer's test hook (``SPICA_TEST_STOP_AFTER``) once a run's first
    file is written and the second is not, and killed there: the run is not in ``runs/<name>/``
    then, the scheduler gives it to the other worker, and no half-written folder is left."""
    from distributed import Client

    from spica.outputs.writer import STOP_AFTER_VARIABLE

    # the victim: a worker whose writer stops after ear_frames.npz, before traits.csv
    dask_processes.end("w1")
    dask_processes.add_worker("victim", env={STOP_AFTER_VARIABLE: "ear_frames.npz"})
    (tmp_path / "design.csv").write_text(DESIGN)
    out = tmp_path / "out"
    seen: dict[str, object] = {}
    with Client(dask_processes.address, timeout=TIMEOUT) as client:
        deadline = time.monotonic() + TIMEOUT
        while {info["name"] for info in client.scheduler_info()["workers"].values()} != {"victim", "w2"}:
            assert time.monotonic() < deadline, "the victim worker did not join"
            time.sleep(0.1)
        names = {address: info["name"] for address, info in client.scheduler_info()["workers"].items()}

        def kill_between_two_files() -> None:
            deadline = time.monotonic() + 4 * TIMEOUT
            try:
                watch(deadline)
            finally:  # whatever happened, the batch must not wait for a stopped worker
                if dask_processes.workers["victim"].poll() is None:
                    dask_processes.kill("victim")

        def watch(deadline: float) -> None:
            runs = out / "runs"
            stopped_at = None
            while time.monotonic() < deadline:
                if stopped_in_group(dask_processes.workers["victim"].pid):
                    stopped_at = stopped_at or time.monotonic()
                    # what the stopped writer left, before the kill: a hidden partial folder with the
                    # first file; a folder under a run's own name is a complete run (the other
                    # worker's, moved into place whole), never the victim's half
                    try:
                        seen["listing"] = sorted(p.relative_to(runs).as_posix() for p in runs.rglob("*"))
                        partials = [sorted(f.name for f in p.iterdir()) for p in runs.iterdir()
                                    if ".partial-" in p.name]
                        complete = [_complete(p) for p in runs.iterdir() if not p.name.startswith(".")]
                    except OSError:  # the other worker moved its folder in meanwhile: look again
                        continue
                    if ["ear_frames.npz"] in partials or not all(complete) or time.monotonic() > stopped_at + 30:
                        seen["partials"], seen["complete"] = partials, complete
                        return
                time.sleep(0.05)

        watcher = threading.Thread(target=kill_between_two_files, daemon=True)
        watcher.start()
        summary = run_design(tmp_path / "design.csv", out, client=client, frames=FRAMES, quality="draft",
                             outputs="npz")
        watcher.join(timeout=TIMEOUT)
    assert "partials" in seen, "the victim never stopped in a run"
    assert ["ear_frames.npz"] in seen["partials"] and all(seen["complete"]), seen
    assert summary.column("status").to_pylist() == ["ok"] * 4
    record = json.loads((out / "batch.json").read_text())
    survivor = next(address for address, name in names.items() if name == "w2")
    # the killed worker finished nothing: every run, the interrupted one too, was done by the other
    assert {run["worker"] for run in record["runs"]} == {survivor}
    runs = sorted(p.name for p in (out / "runs").iterdir())
    assert runs == ["r1", "r2", "r3", "r4"]  # the partial folder is gone, no other is left
    assert all(_complete(out / "runs" / name) for name in runs)
