"""The read-only HTTP server of ``spica view``.

It answers GET and HEAD for exactly three kinds of path, and 404 for everything else:

- ``/`` and the files of the built page (``spica/view/static``), a fixed set read at start;
- ``/runs.json``: ``{"kind": "run" | "plot" | "dataset" | "batch", "runs": [{"name", "base",
  "kind": "ear" | "plot" | "dataset"}]}``;
- ``/runs/<name>/<file>``: a regular file inside that run's folder, after following symlinks
  (a link that leads out of the run is not served); hidden files are not served.

Paths are percent-decoded once before they are split, so ``%2e%2e`` and ``..%2f`` are plain
``..`` segments; any ``.``, ``..`` or empty segment, backslash or NUL gives 404. There are no
directory listings. Bound to 127.0.0.1 by default; when bound to a loopback address, requests
whose ``Host`` is not a loopback name are refused (DNS rebinding).
"""

from __future__ import annotations

import errno
import json
import mimetypes
import os
import threading
from http import HTTPStatus
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from importlib import resources
from pathlib import Path
from urllib.parse import unquote, urlsplit

from spica.errors import InputError, SpicaError
from spica.view.runs import RunFolder, find_runs

__all__ = ["ViewServer", "open_server", "serve_in_thread", "static_folder", "DEFAULT_PORT"]

DEFAULT_PORT = 8765
_LOOPBACK_NAMES = {"127.0.0.1", "localhost", "::1"}
_TYPES = {".glb": "model/gltf-binary", ".gltf": "model/gltf+json", ".js": "text/javascript",
          ".mjs": "text/javascript", ".css": "text/css", ".html": "text/html; charset=utf-8",
          ".json": "application/json", ".csv": "text/csv; charset=utf-8", ".png": "image/png",
          ".obj": "text/plain; charset=utf-8", ".mtl": "text/plain; charset=utf-8",
          ".svg": "image/svg+xml", ".npz": "application/octet-stream", ".usdc": "application/octet-stream",
          ".wasm": "application/wasm", ".txt": "text/plain; charset=utf-8"}
_PAGE_POLICY = ("default-src 'self'; img-src 'self' data: blob:; connect-src 'self' data: blob:; "
                "style-src 'self'; script-src 'self'; worker-src 'self' blob:; object-src 'none'; "
                "base-uri 'none'; frame-ancestors 'none'")


def static_folder() -> Path:
    """The built page shipped in the package (``index.html`` and ``assets/``)."""
    return Path(str(resources.files("spica.view") / "static"))


def _static_files(folder: Path) -> dict[str, Path]:
    index = folder / "index.html"
    if not index.is_file():
        raise SpicaError(f"the viewer page is missing from {folder}; rebuild it with `npm run build` in viewer/")
    files = {"/": index}
    for path in sorted(folder.rglob("*")):
        if path.is_file() and not any(part.startswith(".") for part in path.relative_to(folder).parts):
            files["/" + path.relative_to(folder).as_posix()] = path
    return files


def _segments(raw_path: str) -> list[str] | None:
    """The decoded path segments of a request target, or None if it may not be served."""
    if not raw_path.startswith("/"):
        return None
    try:
        path = unquote(urlsplit(raw_path).path, errors="strict")
    except (UnicodeDecodeError, ValueError):
        return None
    if "\\" in path or "\0" in path:
        return None
    segments = path.split("/")[1:]
    if segments == [""]:
        return []
    if any(segment in ("", ".", "..") for segment in segments):
        return None
    return segments


def _inside(path: Path, folder: Path) -> Path | None:
    """``path`` with symlinks followed, if it is a regular file inside ``folder``."""
    try:
        real = path.resolve(strict=True)
    except (OSError, RuntimeError):
        return None
    if not real.is_relative_to(folder) or not real.is_file():
        return None
    return real


class _Handler(BaseHTTPRequestHandler):
    server: "ViewServer"
    server_version = "spica-view"
    sys_version = ""
    # keep-alive: every answer has a Content-Length; browsers reuse connections instead of
    # racing new ones against closed ones (which chromium reports as aborted requests)
    protocol_version = "HTTP/1.1"
    timeout = 30  # seconds an idle connection is kept

    def log_message(self, format, *args):  # noqa: A002 - library code never prints
        pass

    def do_GET(self):  # noqa: N802
        self._answer(body=True)

    def do_HEAD(self):  # noqa: N802
        self._answer(body=False)

    def _refuse_method(self):
        self.send_response(HTTPStatus.METHOD_NOT_ALLOWED)
        self.send_header("Allow", "GET, HEAD")
        self.send_header("Content-Length", "0")
        self.end_headers()

    do_POST = do_PUT = do_DELETE = do_PATCH = do_OPTIONS = _refuse_method  # noqa: N815

    def _answer(self, *, body: bool) -> None:
        if not self.server.host_allowed(self.headers.get("Host", "")):
            return self._plain(HTTPStatus.FORBIDDEN, "forbidden host", body)
        found = self.server.resolve(self.path)
        if found is None:
            return self._plain(HTTPStatus.NOT_FOUND, "not found", body)
        if isinstance(found, bytes):
            return self._send(found, "application/json", body, page=False)
        try:
            data = found.read_bytes()
        except OSError:
            return self._plain(HTTPStatus.NOT_FOUND, "not found", body)
        kind = _TYPES.get(found.suffix.lower()) or mimetypes.guess_type(found.name)[0] or "application/octet-stream"
        self._send(data, kind, body, page=found.suffix == ".html")

    def _plain(self, status: HTTPStatus, text: str, body: bool) -> None:
        data = (text + "\n").encode()
        self.send_response(status)
        self.send_header("Content-Type", "text/plain; charset=utf-8")
        self.send_header("Content-Length", str(len(data)))
        self.send_header("X-Content-Type-Options", "nosniff")
        self.end_headers()
        if body:
            self.wfile.write(data)

    def _send(self, data: bytes, kind: str, body: bool, *, page: bool) -> None:
        self.send_response(HTTPStatus.OK)
        self.send_header("Content-Type", kind)
        self.send_header("Content-Length", str(len(data)))
        self.send_header("Cache-Control", "no-store")  # a regrown run replaces its files
        self.send_header("X-Content-Type-Options", "nosniff")
        self.send_header("Referrer-Policy", "no-referrer")
        if page:
            self.send_header("Content-Security-Policy", _PAGE_POLICY)
        self.end_headers()
        if body:
            self.wfile.write(data)


class ViewServer(ThreadingHTTPServer):
    """Serves the viewer page and the runs of one :class:`~spica.view.runs.RunFolder`.

    Use :func:`open_server` to make one. ``url`` is the page's address; ``serve_forever()``
    serves until ``shutdown()`` (from another thread) or an exception in the serving thread.
    """

    daemon_threads = True
    allow_reuse_address = False

    def __init__(self, runs: RunFolder, host: str, port: int, static: Path) -> None:
        self.runs = runs
        self.static = _static_files(static)
        self.loopback = host in _LOOPBACK_NAMES or host.startswith("127.")
        super().__init__((host, port), _Handler)

    @property
    def url(self) -> str:
        host, port = self.server_address[:2]
        shown = f"[{host}]" if ":" in host else host
        return f"http://{shown}:{port}/"

    def host_allowed(self, header: str) -> bool:
        """True when the request's Host header may reach this server."""
        if not self.loopback:
            return True
        name = header.rsplit(":", 1)[0] if not header.endswith("]") else header
        name = name.strip("[]").lower()
        return name in _LOOPBACK_NAMES or name.startswith("127.")

    def runs_document(self) -> bytes:
        """``runs.json``: the kind of folder and each run's name, URL base and kind (ear, plot or dataset)."""
        return json.dumps({"kind": self.runs.kind, "runs": [
            {"name": entry.name, "base": f"runs/{entry.name}/", "kind": entry.kind}
            for entry in self.runs.runs]}).encode()

    def resolve(self, raw_path: str) -> Path | bytes | None:
        """What a request path serves: a file, the bytes of ``runs.json``, or None (404)."""
        segments = _segments(raw_path)
        if segments is None:
            return None
        key = "/" + "/".join(segments)
        if key in self.static:
            return self.static[key]
        if segments == ["runs.json"]:
            return self.runs_document()
        if len(segments) >= 3 and segments[0] == "runs":
            entry = self.runs.run(segments[1])
            if entry is None or any(segment.startswith(".") for segment in segments[2:]):
                return None
            return _inside(entry.folder.joinpath(*segments[2:]), entry.folder)
        return None


def open_server(run_dir: str | os.PathLike = "spica-out", *, host: str = "127.0.0.1",
                port: int = DEFAULT_PORT, static: Path | None = None) -> ViewServer:
    """A bound (not yet serving) :class:`ViewServer` for ``run_dir``.

    Parameters
    ----------
    run_dir : path
        A ``spica grow`` or ``spica plot`` output folder, a ``spica synth`` dataset, or a ``spica batch`` output
        folder (its ``runs/*/``).
    host : str, default: "127.0.0.1"
    port : int, default: 8765
        0 picks a free port (see ``ViewServer.url``).
    static : Path, optional
        The built page; default :func:`static_folder`.

    Raises
    ------
    InputError
        ``run_dir`` is not spica output (or a dataset without its ``coco.json``), or the port is in use or
        not allowed.
    """
    runs = find_runs(run_dir)
    if not 0 <= port <= 65535:
        raise InputError(f"expected a port number from 0 to 65535, got {port}", parameter="--port")
    try:
        return ViewServer(runs, host, port, static or static_folder())
    except OSError as error:
        if error.errno == errno.EADDRINUSE:
            raise InputError(f"port {port} on {host} is in use; choose another with --port (0 picks a free one)",
                             parameter="--port") from None
        if error.errno in (errno.EACCES, errno.EPERM):
            raise InputError(f"not allowed to listen on port {port}; choose one above 1023",
                             parameter="--port") from None
        raise InputError(f"cannot listen on {host}:{port}: {error.strerror}", parameter="--host") from None


def serve_in_thread(server: ViewServer) -> threading.Thread:
    """Start ``server.serve_forever()`` in a daemon thread (for tests and notebooks)."""
    thread = threading.Thread(target=server.serve_forever, name="spica-view", daemon=True)
    thread.start()
    return thread
