"""`spica view`'s HTTP server: what it serves, what it refuses (traversal, listings, symlinks out), the CLI.

Requests go through http.client, which sends the path exactly as written (no normalization),
so encoded and doubled dots reach the server as an attacker would send them.
"""

import http.client
import json
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from spica.errors import InputError
from benchmarks.scenes import synthetic_ear_run
from spica.outputs.gltf import write_gltf
from spica.view import find_runs, open_server, static_folder
from spica.view.server import serve_in_thread

REPO = Path(__file__).resolve().parents[1]
SECRET = b"top secret: outside the run"


def make_run(folder: Path, n_frames: int = 4) -> Path:
    """A minimal spica output folder: run.json, ear.glb, traits.csv, stages/heading.obj."""
    folder.mkdir(parents=True)
    run = synthetic_ear_run(n_frames=n_frames, n_spikelets=2)
    write_gltf(run, folder / "ear.glb", n_keyframes=None)
    (folder / "run.json").write_text(json.dumps({"generator": "spica", "frames": n_frames}))
    (folder / "traits.csv").write_text("frame,thermal_time\n" + "".join(f"{i},{10 * i}\n" for i in range(n_frames)))
    (folder / "stages").mkdir()
    (folder / "stages" / "heading.obj").write_text("o a\nv 0 0 0\n")
    return folder


@pytest.fixture(scope="module")
def layout(tmp_path_factory):
    """A run beside a secret file, with a symlink out of the run and one inside it."""
    base = tmp_path_factory.mktemp("view")
    run = make_run(base / "ear-run")
    (base / "secret.txt").write_bytes(SECRET)
    (run / ".hidden").write_bytes(SECRET)
    os.symlink(base / "secret.txt", run / "stages" / "link.obj")
    os.symlink(base, run / "up")
    os.symlink(run / "traits.csv", run / "inside.csv")
    return base, run


@pytest.fixture(scope="module")
def server(layout):
    _, run = layout
    server = open_server(run, port=0)
    serve_in_thread(server)
    yield server
    server.shutdown()
    server.server_close()


def request(server, path: str, method: str = "GET", headers: dict | None = None):
    host, port = server.server_address[:2]
    connection = http.client.HTTPConnection(host, port, timeout=10)
    try:
        connection.putrequest(method, path, skip_host=True, skip_accept_encoding=True)
        connection.putheader("Host", (headers or {}).get("Host", f"{host}:{port}"))
        connection.endheaders()
        response = connection.getresponse()
        return response.status, response.read(), dict(response.getheaders())
    finally:
        connection.close()


def test_listens_on_loopback_by_default(server):
    assert server.server_address[0] == "127.0.0.1"
    assert server.url == f"http://127.0.0.1:{server.server_address[1]}/"


def test_serves_the_page_its_assets_and_the_run(server, layout):
    _, run = layout
    status, page, headers = request(server, "/")
    assert status == 200 and headers["Content-Type"].startswith("text/html")
    assert "default-src 'self'" in headers["Content-Security-Policy"]
    assets = re.findall(r'(?:src|href)="\./(assets/[^"]+)"', page.decode())
    assert any(a.endswith(".js") for a in assets) and any(a.endswith(".css") for a in assets)
    for asset in assets:
        status, body, _ = request(server, "/" + asset)
        assert status == 200 and body == (static_folder() / asset).read_bytes()
    status, body, _ = request(server, "/runs.json")
    assert status == 200 and json.loads(body) == {"kind": "run", "runs": [{"name": "ear-run", "base": "runs/ear-run/",
                                                                            "kind": "ear"}]}
    status, body, headers = request(server, "/runs/ear-run/ear.glb")
    assert status == 200 and body == (run / "ear.glb").read_bytes()
    assert headers["Content-Type"] == "model/gltf-binary"
    # a symlink that stays inside the run is the run's file
    assert request(server, "/runs/ear-run/inside.csv")[1] == (run / "traits.csv").read_bytes()
    assert request(server, "/runs/ear-run/stages/heading.obj")[0] == 200


TRAVERSALS = [
    "/../secret.txt", "/../../secret.txt", "/runs/../../secret.txt", "/runs/ear-run/../secret.txt",
    "/runs/ear-run/../../secret.txt", "/runs/ear-run/%2e%2e/secret.txt", "/runs/ear-run/%2E%2E/%2e%2e/secret.txt",
    "/runs/ear-run/..%2fsecret.txt", "/runs/ear-run/..%2F..%2Fsecret.txt", "/runs/ear-run/%2e%2e%2fsecret.txt",
    "/runs/ear-run/%252e%252e/secret.txt", "/runs/ear-run/.%2e/secret.txt", "/runs/ear-run/..\\secret.txt",
    "/runs/ear-run/..%5csecret.txt", "/runs/ear-run/stages/link.obj", "/runs/ear-run/up/secret.txt",
    "/runs/ear-run/.hidden", "/runs/ear-run/./ear.glb", "/runs/ear-run//ear.glb", "/runs/ear-run/ear.glb/..",
    "/runs/ear-run/%00", "/runs/ear-run/ear.glb%00.png", "/runs/nosuch/ear.glb", "/runs/ear-run", "/runs/ear-run/",
    "/runs/ear-run/stages/", "/runs/", "/assets/", "/assets", "/index.html/..", "/%2e%2e/secret.txt",
    "/runs/ear-run/%ff%fe", "http://127.0.0.1/../secret.txt", "*",
]


@pytest.mark.parametrize("path", TRAVERSALS)
def test_traversal_listing_and_links_out_get_404(server, path):
    status, body, _ = request(server, path)
    assert status == 404, path
    assert SECRET not in body


def test_absolute_paths_get_404(server, layout):
    base, run = layout
    secret = (base / "secret.txt").as_posix()
    for path in (secret, "/" + secret, f"/runs/ear-run/{secret}", f"/runs/ear-run/%2f{secret.lstrip('/')}",
                 f"/runs/ear-run{secret}", "/etc/passwd", "//etc/passwd", f"/runs/ear-run/{run.as_posix()}/ear.glb"):
        status, body, _ = request(server, path)
        assert status == 404, path
        assert SECRET not in body


@settings(max_examples=150)
@given(st.lists(st.sampled_from(["..", "%2e%2e", "%2E%2e", ".", "", "runs", "ear-run", "ear.glb", "%2f", "..%2f",
                                 "stages", "link.obj", "secret.txt", "up", "%252e%252e", "assets", "\\", "%5c"]),
                min_size=1, max_size=6))
def test_any_path_serves_a_served_file_or_404(server, layout, segments):
    _, run = layout
    allowed = {(run / name).read_bytes() for name in ("ear.glb", "traits.csv", "stages/heading.obj")}
    allowed |= {path.read_bytes() for path in static_folder().rglob("*") if path.is_file()}
    status, body, _ = request(server, "/" + "/".join(segments))
    assert SECRET not in body
    assert status == 404 or (status == 200 and (body in allowed or json.loads(body)["kind"] == "run"))


def test_read_only_and_head(server):
    for method in ("POST", "PUT", "DELETE"):
        assert request(server, "/runs/ear-run/ear.glb", method=method)[0] == 405
    status, body, headers = request(server, "/runs/ear-run/ear.glb", method="HEAD")
    assert status == 200 and body == b"" and int(headers["Content-Length"]) > 0


def test_a_foreign_host_name_is_refused(server):
    # a page on another site that rebinds its name to 127.0.0.1 must not read the run
    assert request(server, "/runs/ear-run/ear.glb", headers={"Host": "evil.example:80"})[0] == 403
    assert request(server, "/", headers={"Host": f"localhost:{server.server_address[1]}"})[0] == 200


def make_plot(folder: Path) -> Path:
    """A minimal spica plot output folder: run.json of kind plot, plot.glb (a glTF of a synthetic ear), plot.json."""
    folder.mkdir(parents=True)
    write_gltf(synthetic_ear_run(n_frames=2, n_spikelets=1), folder / "plot.glb", n_keyframes=None)
    (folder / "run.json").write_text(json.dumps({"generator": "spica", "kind": "plot", "frames": 2}))
    (folder / "plot.json").write_text(json.dumps({"culms": []}))
    return folder


def test_a_plot_folder_is_served_as_a_plot_and_a_batch_lists_plots_too(tmp_path):
    plot = make_plot(tmp_path / "field")
    found = find_runs(plot)
    assert found.kind == "plot" and [(e.name, e.kind) for e in found.runs] == [("field", "plot")]
    server = open_server(plot, port=0)
    serve_in_thread(server)
    try:
        assert json.loads(request(server, "/runs.json")[1]) == {
            "kind": "plot", "runs": [{"name": "field", "base": "runs/field/", "kind": "plot"}]}
        status, body, headers = request(server, "/runs/field/plot.glb")
        assert status == 200 and body == (plot / "plot.glb").read_bytes()
        assert headers["Content-Type"] == "model/gltf-binary"
        assert request(server, "/runs/field/plot.json")[0] == 200
    finally:
        server.shutdown()
        server.server_close()
    # a plot's run.json beside an ear.glb is neither an ear run nor a plot
    (plot / "plot.glb").rename(plot / "ear.glb")
    with pytest.raises(InputError, match="plot.glb"):
        find_runs(plot)
    make_plot(tmp_path / "batch" / "runs" / "p")
    make_run(tmp_path / "batch" / "runs" / "e")
    assert [(e.name, e.kind) for e in find_runs(tmp_path / "batch").runs] == [("e", "ear"), ("p", "plot")]


def test_batch_folder_lists_its_runs(tmp_path):
    make_run(tmp_path / "runs" / "b")
    make_run(tmp_path / "runs" / "a")
    (tmp_path / "runs" / "failed").mkdir()  # a run that wrote nothing is not offered
    (tmp_path / "batch.json").write_text("{}")
    found = find_runs(tmp_path)
    assert found.kind == "batch" and [entry.name for entry in found.runs] == ["a", "b"]
    server = open_server(tmp_path, port=0)
    serve_in_thread(server)
    try:
        listing = json.loads(request(server, "/runs.json")[1])
        assert listing["kind"] == "batch" and [r["base"] for r in listing["runs"]] == ["runs/a/", "runs/b/"]
        assert request(server, "/runs/b/ear.glb")[1] == (tmp_path / "runs" / "b" / "ear.glb").read_bytes()
        assert request(server, "/runs/failed/run.json")[0] == 404
        assert request(server, "/batch.json")[0] == 404
    finally:
        server.shutdown()
        server.server_close()


def make_dataset(folder: Path) -> Path:
    """A minimal spica synth dataset folder: dataset.json (generator spica, kind synth, one image), coco.json,
    the image."""
    (folder / "images" / "run-1" / "f0").mkdir(parents=True)
    (folder / "images" / "run-1" / "f0" / "rgb.png").write_bytes(b"\x89PNG not really")
    (folder / "dataset.json").write_text(json.dumps({"generator": "spica", "kind": "synth", "images": [
        {"name": "run-1", "image": "images/run-1/f0/rgb.png", "split": "train", "values": {}}]}))
    (folder / "coco.json").write_text(json.dumps({"images": [], "annotations": [], "categories": []}))
    return folder


def test_a_dataset_folder_is_served_as_a_dataset(tmp_path):
    dataset = make_dataset(tmp_path / "my set")
    found = find_runs(dataset)
    assert found.kind == "dataset" and [(e.name, e.kind) for e in found.runs] == [("my_set", "dataset")]
    server = open_server(dataset, port=0)
    serve_in_thread(server)
    try:
        assert json.loads(request(server, "/runs.json")[1]) == {
            "kind": "dataset", "runs": [{"name": "my_set", "base": "runs/my_set/", "kind": "dataset"}]}
        for name in ("dataset.json", "coco.json", "images/run-1/f0/rgb.png"):
            status, body, _ = request(server, f"/runs/my_set/{name}")
            assert status == 200 and body == (dataset / name).read_bytes(), name
        assert request(server, "/runs/my_set/../coco.json")[0] == 404
    finally:
        server.shutdown()
        server.server_close()
    # the plots a dataset grew are plot folders: the dataset is still what the folder is
    make_plot(dataset / "plots" / "p")
    assert find_runs(dataset).kind == "dataset"


@pytest.mark.parametrize("damage, named, expected", [
    (lambda folder: (folder / "coco.json").unlink(), "coco.json", "is missing"),
    (lambda folder: (folder / "dataset.json").write_text("{not json"), "dataset.json", "is not JSON"),
    (lambda folder: (folder / "dataset.json").write_text(json.dumps({"generator": "spica", "kind": "synth",
                                                                     "images": []})), "dataset.json", "no images"),
])
def test_a_broken_dataset_exits_2_with_one_line_naming_the_file(tmp_path, damage, named, expected):
    dataset = make_dataset(tmp_path / "set")
    damage(dataset)
    with pytest.raises(InputError, match=expected):
        find_runs(dataset)
    result = spica("view", str(dataset), "--no-browser", "--port", "0")
    assert result.returncode == 2 and "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and str(dataset / named) in lines[0] and expected in lines[0], lines


def test_a_foreign_dataset_json_is_not_a_dataset(tmp_path):
    (tmp_path / "dataset.json").write_text(json.dumps({"generator": "someone else", "kind": "synth", "images": [1]}))
    (tmp_path / "coco.json").write_text("{}")
    with pytest.raises(InputError, match="not spica output.*dataset.json from `spica synth`"):
        find_runs(tmp_path)


def test_not_a_run_is_an_input_error(tmp_path):
    (tmp_path / "run.json").write_text(json.dumps({"generator": "someone else"}))
    (tmp_path / "ear.glb").write_bytes(b"glTF")
    with pytest.raises(InputError, match="not spica output"):
        find_runs(tmp_path)
    with pytest.raises(InputError, match="does not exist"):
        find_runs(tmp_path / "missing")


def spica(*args, **kwargs):
    return subprocess.run([sys.executable, "-m", "spica", *args], capture_output=True, text=True, timeout=60,
                          **kwargs)


def test_cli_not_a_run_exits_2_with_one_line(tmp_path):
    result = spica("view", str(tmp_path), "--no-browser")
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and str(tmp_path) in lines[0] and "not spica output" in lines[0]
    assert "Traceback" not in result.stderr


def test_cli_busy_port_exits_2_with_one_line(layout):
    _, run = layout
    with socket.socket() as busy:
        busy.bind(("127.0.0.1", 0))
        busy.listen()
        port = busy.getsockname()[1]
        result = spica("view", str(run), "--no-browser", "--port", str(port))
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and f"port {port}" in lines[0] and "--port" in lines[0]


@pytest.mark.parametrize("stop", [signal.SIGTERM, signal.SIGINT])
def test_cli_serves_prints_the_url_and_stops_cleanly(layout, stop):
    _, run = layout
    process = subprocess.Popen([sys.executable, "-m", "spica", "view", str(run), "--no-browser", "--port", "0"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        line = process.stdout.readline()
        match = re.search(r"http://127\.0\.0\.1:(\d+)/", line)
        assert match, line
        connection = http.client.HTTPConnection("127.0.0.1", int(match.group(1)), timeout=10)
        connection.request("GET", "/runs/ear-run/ear.glb")
        assert connection.getresponse().read() == (run / "ear.glb").read_bytes()
        connection.close()
        process.send_signal(stop)
        out, err = process.communicate(timeout=20)
    finally:
        if process.poll() is None:
            process.kill()
    assert process.returncode == 0, err
    assert "stopped" in out and "Traceback" not in err


#: seconds within which `spica view` must end after SIGINT, whatever it is doing (it takes well
#: under one even on a loaded machine; the failure this guards against never ended)
STOP_WITHIN = 10.0


def _burn_cpu(seconds: float) -> subprocess.Popen:
    """A child process that keeps one core busy for at most ``seconds``."""
    return subprocess.Popen([sys.executable, "-c", "import time\nend = time.monotonic() + " + str(seconds)
                             + "\nwhile time.monotonic() < end:\n    pass\n"])


@pytest.mark.parametrize("inherited", ["default", "ignored"])
def test_ctrl_c_stops_the_server_at_once_under_load(tmp_path, inherited):
    """SIGINT ends `spica view` within :data:`STOP_WITHIN` seconds while clients hold connections
    open (half-sent requests, idle keep-alive connections, downloads they do not read), others stream
    requests, and two CPU-burning processes load the machine; also when the command was started
    with SIGINT ignored, as a background job of a non-interactive shell starts it (Python then
    leaves SIGINT ignored unless the command sets it)."""
    import threading
    import time

    run = make_run(tmp_path / "ear-run")
    (run / "big.bin").write_bytes(bytes(48 * 2**20))  # more than the socket buffers hold
    ignore = (lambda: signal.signal(signal.SIGINT, signal.SIG_IGN)) if inherited == "ignored" else None
    burners = [_burn_cpu(120) for _ in range(2)]
    process = subprocess.Popen([sys.executable, "-m", "spica", "view", str(run), "--no-browser", "--port", "0"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, preexec_fn=ignore)
    sockets: list[socket.socket] = []
    finished = threading.Event()
    served = {"streamed": 0}
    try:
        port = int(re.search(r"http://127\.0\.0\.1:(\d+)/", process.stdout.readline()).group(1))

        def connect() -> socket.socket:
            held = socket.create_connection(("127.0.0.1", port), timeout=30)
            sockets.append(held)
            return held

        for _ in range(4):  # half-sent requests: their threads wait for the rest of the line
            connect().sendall(b"GET /runs/ear-run/ear")
        for _ in range(2):  # idle keep-alive connections after one answer
            held = connect()
            held.sendall(b"GET /runs.json HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")
            assert held.recv(1 << 16).startswith(b"HTTP/1.1 200")
        for _ in range(2):  # downloads never read: their threads block in the write
            connect().sendall(b"GET /runs/ear-run/big.bin HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")

        def stream() -> None:
            for _ in range(100_000):
                if finished.is_set():
                    return
                connection = http.client.HTTPConnection("127.0.0.1", port, timeout=30)
                try:
                    connection.request("GET", "/runs/ear-run/ear.glb")
                    connection.getresponse().read()
                    served["streamed"] += 1
                except (OSError, http.client.HTTPException):  # the server stopped, mid-answer too
                    return
                finally:
                    connection.close()

        streams = [threading.Thread(target=stream, daemon=True) for _ in range(3)]
        for thread in streams:
            thread.start()
        deadline = time.monotonic() + 120
        while served["streamed"] < 10:
            assert time.monotonic() < deadline and process.poll() is None, "the server answered too little"
            time.sleep(0.05)
        process.send_signal(signal.SIGINT)
        sent = time.monotonic()
        try:
            out, err = process.communicate(timeout=STOP_WITHIN)
        except subprocess.TimeoutExpired:
            pytest.fail(f"spica view had not stopped {STOP_WITHIN} s after SIGINT")
        took = time.monotonic() - sent
    finally:
        finished.set()
        for held in sockets:
            held.close()
        for child in (process, *burners):
            if child.poll() is None:
                child.kill()
            child.wait(timeout=30)
    assert process.returncode == 0, err
    assert "stopped" in out and "Traceback" not in err, (took, err)


@pytest.mark.slow
def test_committed_bundle_is_the_build_of_viewer_sources(tmp_path):
    """The shipped static/ is exactly what vite builds from viewer/ (no stale bundle)."""
    viewer = REPO / "viewer"
    vite = viewer / "node_modules" / ".bin" / "vite"
    if not vite.exists() or shutil.which("node") is None:
        pytest.fail("viewer build tools not installed: run `bash tools/setup-test-tools.sh`")
    out = tmp_path / "static"
    result = subprocess.run([str(vite), "build", "--outDir", str(out), "--emptyOutDir", "--logLevel", "error"],
                            cwd=viewer, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    built = {p.relative_to(out).as_posix(): p.read_bytes() for p in out.rglob("*") if p.is_file()}
    shipped = {p.relative_to(static_folder()).as_posix(): p.read_bytes()
               for p in static_folder().rglob("*") if p.is_file()}
    assert built.keys() == shipped.keys(), "rebuild with `npm run build` in viewer/ and commit src/spica/view/static"
    assert all(built[name] == shipped[name] for name in built)
