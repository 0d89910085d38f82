import atexit
import importlib.util
import os
import shutil
import sys
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, settings

# CI is deterministic: hypothesis draws the same examples on every run
settings.register_profile("ci", derandomize=True, deadline=None, print_blob=True,
                          suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("ci")
os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
# the template cache of this session, empty at its start (and never the user's own ~/.cache/spica);
# set before any test imports spica, inherited by every process a test starts
os.environ["SPICA_CACHE_DIR"] = tempfile.mkdtemp(prefix="spica-test-cache-")
atexit.register(shutil.rmtree, os.environ["SPICA_CACHE_DIR"], True)

REPO = Path(__file__).resolve().parents[1]


def load_ccd_sets():
    """The module ``tests/data/ccd_sets.py`` (loaded by path: the tests are not a package)."""
    if "ccd_sets" not in sys.modules:
        spec = importlib.util.spec_from_file_location("ccd_sets", REPO / "tests" / "data" / "ccd_sets.py")
        module = sys.modules["ccd_sets"] = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
    return sys.modules["ccd_sets"]


@pytest.fixture(scope="session")
def ccd_sets():
    """``tests/data/ccd_sets.py``: the CCD ground truth kept in ``tests/data/ccd``."""
    return load_ccd_sets()


@pytest.fixture(scope="session")
def wang_sets(ccd_sets):
    """[(file name, QuerySet)] of the 24 handcrafted Wang et al. 2021 query files."""
    return ccd_sets.wang2021_sets()


@pytest.fixture(scope="session")
def belgrod(ccd_sets):
    """The two Belgrod et al. 2023 scenes (cloth-funnel, rod-twist) as ``BelgrodScene``."""
    return ccd_sets.belgrod2023_scenes()


def grow_in_subprocess(out: Path, *, seed: int = 0, frames: int = 12) -> Path:
    """Grow a small run with the CLI in a fresh process (draft, no renders, no collision
    resolution, which can take minutes on a loaded machine): ``out``."""
    import subprocess
    import sys

    env = {**os.environ, "VTK_DEFAULT_OPENGL_WINDOW": "vtkEGLRenderWindow"}
    result = subprocess.run([sys.executable, "-m", "spica", "grow", "--frames", str(frames), "--quality", "draft",
                             "--no-render", "--no-collisions", "--seed", str(seed), "--out", str(out)],
                            capture_output=True, text=True, env=env, timeout=600)
    assert result.returncode == 0, result.stderr
    return out


@pytest.fixture(scope="session")
def grow_small():
    """:func:`grow_in_subprocess`, for tests that need a run of their own."""
    return grow_in_subprocess


@pytest.fixture(scope="session")
def small_grown_run(tmp_path_factory) -> Path:
    """One small `spica grow` output (12 frames, draft, no collisions, seed 0), grown once per session in
    its own process."""
    return grow_in_subprocess(tmp_path_factory.mktemp("small-run") / "run")


#: a small plot (two rows 15 cm apart, 10 cm long, tillers and all, two distinct ears), as tests/test_plot_grow.py's
SMALL_PLOT = ("plot.width=0.3", "plot.length=0.1", "plot.rows=2", "culms.distinct_ears=2")


@pytest.fixture(scope="session")
def small_plot_folder(tmp_path_factory) -> Path:
    """One small `spica plot` output (SMALL_PLOT, 4 frames, draft, seed 1, one worker, no renders), grown once per
    session with the CLI in its own process; it holds plot.usdc when usd-core is installed."""
    import subprocess

    out = tmp_path_factory.mktemp("small-plot") / "plot"
    env = {**os.environ, "VTK_DEFAULT_OPENGL_WINDOW": "vtkEGLRenderWindow"}
    result = subprocess.run([sys.executable, "-m", "spica", "plot", *sum((["--set", s] for s in SMALL_PLOT), []),
                             "--frames", "4", "--quality", "draft", "--seed", "1", "--workers", "1", "--no-render",
                             "--out", str(out)], capture_output=True, text=True, env=env, timeout=1800)
    assert result.returncode == 0, result.stderr
    return out


def _stopped_in_group(group: int) -> bool:
    """Whether a process of process group ``group`` is stopped (state T in /proc; Linux)."""
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rsplit(")", 1)[1].split()  # state, parent, process group, ...
        except (OSError, IndexError):
            continue
        if fields[0] == "T" and int(fields[2]) == group:
            return True
    return False


@pytest.fixture(scope="session")
def stopped_in_group():
    """:func:`_stopped_in_group`: finds a writer stopped by its test hook
    (:data:`spica.outputs.writer.STOP_AFTER_VARIABLE`)."""
    return _stopped_in_group


@pytest.fixture(scope="session")
def default_grown_run(tmp_path_factory) -> Path:
    """The default ear as `spica grow` writes it with every default (seed 0, 100 frames, normal
    quality, collisions and renders on), grown once per session: its output folder, read only.
    The tests of the command's files and of the ear's shape share it, so the default ear is grown
    and checked over its 100 frames once."""
    from spica.cli import main

    out = tmp_path_factory.mktemp("default-run") / "spica-out"
    assert main(["grow", "--out", str(out)]) == 0
    return out


def _ray_cast(origins, directions, triangles, chunk: int = 256):
    """Nearest hit of every ray on a triangle soup (Moller-Trumbore, numpy): an oracle of the tests'
    own, independent of spica's rasterizer.

    Parameters: origins, directions (N, 3); triangles (M, 3, 3). Returns (distance (N,) along the
    direction, inf for a miss; triangle index (N,), -1 for a miss); the first triangle wins a tie.
    """
    import numpy as np

    origins = np.asarray(origins, float)
    directions = np.asarray(directions, float)
    best = np.full(len(origins), np.inf)
    index = np.full(len(origins), -1)
    for start in range(0, len(triangles), chunk):
        tri = np.asarray(triangles[start:start + chunk], float)
        a, e1, e2 = tri[:, 0], tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0]
        p = np.cross(directions[:, None, :], e2[None])
        det = np.einsum("nmk,mk->nm", p, e1)
        with np.errstate(divide="ignore", invalid="ignore"):
            inverse = 1.0 / det
            s = origins[:, None, :] - a[None]
            u = np.einsum("nmk,nmk->nm", s, p) * inverse
            q = np.cross(s, e1[None])
            v = np.einsum("nk,nmk->nm", directions, q) * inverse
            t = np.einsum("nmk,mk->nm", q, e2) * inverse
        ok = (det != 0) & (u >= 0) & (v >= 0) & (u + v <= 1) & (t > 0)
        t = np.where(ok, t, np.inf)
        nearest = np.argmin(t, axis=1)
        distance = t[np.arange(len(t)), nearest]
        better = distance < best
        best[better] = distance[better]
        index[better] = start + nearest[better]
    return best, index


@pytest.fixture(scope="session")
def ray_cast():
    """:func:`_ray_cast`: nearest ray hits on triangles, the tests' own oracle."""
    return _ray_cast


@pytest.fixture(scope="session")
def dask_processes_type():
    """``DaskProcesses`` of tests/test_batch_dask.py: a real ``dask scheduler`` and ``dask worker`` processes on
    127.0.0.1 (tests import each other by path only)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location("batch_dask", Path(__file__).with_name("test_batch_dask.py"))
    module = importlib.util.module_from_spec(spec)
    sys.modules.setdefault(spec.name, module)
    spec.loader.exec_module(module)
    return module.DaskProcesses


@pytest.fixture(scope="module")
def one_worker_client():
    """A Dask client on a LocalCluster of one worker process, one per test module (plots and datasets)."""
    import logging

    from distributed import Client, LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=":0",
                      silence_logs=logging.CRITICAL) as cluster, Client(cluster) as active:
        yield active


class LatePartner:
    """A partner in this process that knows every decision (one process's, in order) and tells each only after
    ``delay`` polls and once every item of the caller's before it is decided: the caller decides ahead and
    is told late."""

    def __init__(self, decisions, owner, delay):
        self.decisions, self.owner, self.delay = decisions, owner, delay
        self.told, self.heard, self.polls = 0, set(), 0

    def _next(self):
        while self.told < len(self.decisions) and not self.owner[self.told]:
            self.told += 1
        return self.told

    def poll(self):
        self.polls += 1
        item = self._next()
        return (item < len(self.decisions) and all(i in self.heard for i in range(item) if not self.owner[i])
                and self.polls % self.delay == 0)

    def recv(self):
        item = self._next()
        if item >= len(self.decisions):
            return ("report", None)
        assert all(i in self.heard for i in range(item) if not self.owner[i]), "told before its turn"
        self.told += 1
        return ("decided", item, self.decisions[item])

    def send(self, message):
        self.heard.add(message[1])


@pytest.fixture
def late_partner():
    """:class:`LatePartner`: a partner of :func:`spica.beside._decide_shared` in the test's process, told late."""
    return LatePartner
