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

FRAMES = 6
DESIGN = "name,seed,SPIKELETS\nr1,1,6\nr2,2,7\nr3,3,6\nr4,4,7\n"
TIMEOUT = 120  # seconds for any one process to come up


def _dask() -> str:
    path = Path(sys.executable).parent / "dask"
    if not path.exists():
        pytest.fail(f"the dask command is not in the venv ({path})")
    return str(path)


def _start(arguments: list[str], log: Path) -> subprocess.Popen:
    handle = open(log, "wb")
    try:
        return subprocess.Popen([_dask(), *arguments], stdout=handle, stderr=subprocess.STDOUT,
                                start_new_session=True, env=os.environ.copy())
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

    def add_worker(self, name: str) -> None:
        self.workers[name] = _start(["worker", self.address, "--name", name, "--nthreads", "1", "--host",
                                     "127.0.0.1", "--no-dashboard", "--death-timeout", "60"],
                                    self.folder / f"{name}.log")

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
    manifest = json.loads((folder / "run.json").read_text())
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


def test_a_killed_worker_loses_no_run(dask_processes, tmp_path):
    from distributed import Client

    (tmp_path / "design.csv").write_text(DESIGN)
    out = tmp_path / "out"
    killed: dict[str, str] = {}
    with Client(dask_processes.address, timeout=TIMEOUT) as client:
        client.wait_for_workers(2, timeout=TIMEOUT)
        names = {address: info["name"] for address, info in client.scheduler_info()["workers"].items()}
        victim = "w1"

        def kill_while_it_runs() -> None:
            # wait until the victim has a run (one takes a second or more), then kill it mid-run
            deadline = time.monotonic() + TIMEOUT
            with Client(dask_processes.address, timeout=TIMEOUT) as watcher:
                while time.monotonic() < deadline:
                    busy = {names.get(address): keys for address, keys in watcher.processing().items()}
                    if busy.get(victim):
                        killed["task"] = busy[victim][0]
                        time.sleep(0.1)
                        dask_processes.kill(victim)
                        killed["at"] = time.monotonic()
                        return
                    time.sleep(0.05)

        watcher = threading.Thread(target=kill_while_it_runs, daemon=True)
        watcher.start()
        summary = run_design(tmp_path / "design.csv", out, client=client, frames=FRAMES, quality="draft",
                             outputs="npz")
        watcher.join(timeout=TIMEOUT)
    assert "at" in killed, "the victim never got a run"
    assert summary.column("status").to_pylist() == ["ok"] * 4
    record = json.loads((out / "batch.json").read_text())
    survivor = next(address for address, name in names.items() if name == "w2")
    # the killed worker finished nothing: every run, the interrupted one too, was done by the other
    assert {run["worker"] for run in record["runs"]} == {survivor}
    runs = sorted(p.name for p in (out / "runs").iterdir())
    assert runs == ["r1", "r2", "r3", "r4"]  # no half-written folder left behind
    assert all(_complete(out / "runs" / name) for name in runs)
