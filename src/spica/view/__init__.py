"""``spica view``: the grown ear, a plot or a labelled dataset in a local web page (three.js), served read-only
on 127.0.0.1.

- :mod:`spica.view.runs`   which folders are runs, plots, ``spica synth`` datasets or ``spica batch`` outputs
  (:func:`find_runs`);
- :mod:`spica.view.server` the HTTP server (:class:`ViewServer`, :func:`open_server`): the page's
  bundled assets, ``runs.json`` and the runs' own files, nothing else.

The page itself is built from ``viewer/`` (three.js + vite) into ``spica/view/static``; the
built bundle is committed, so installing spica needs no Node.js.
"""

from spica.view.runs import RunEntry, RunFolder, find_runs
from spica.view.server import ViewServer, open_server, static_folder

__all__ = ["RunEntry", "RunFolder", "find_runs", "ViewServer", "open_server", "static_folder"]
