"""The Dask layer of spica: one client, many independent calls, results as they complete.

Shared by ``spica batch`` (one call per design run) and ``spica fit`` (one call per CMA-ES
candidate). Nothing here knows what a run is: it opens a :class:`distributed.Client` and maps
a picklable function over inputs.

>>> with open_client(workers=2) as client:                          # doctest: +SKIP
...     for done in map_completed(client, grow_one, inputs):
...         print(done.index, done.error or done.value)

Failure model
-------------
- An exception of spica (:class:`spica.errors.SpicaError`, e.g. a bad parameter value) is
  deterministic: it comes back at once as ``Completed.error``, a one-line message, and is not
  retried.
- Any other exception is retried ``retries`` times (on whichever worker is free), then comes
  back as ``"<Type>: <message>"``.
- A worker that dies (killed, out of memory, node lost) loses only the calls it was running:
  the scheduler reruns them on the remaining workers, up to
  ``distributed.scheduler.allowed-failures`` (default 3) deaths per call, after which the call
  comes back as a ``KilledWorker`` error line. The map itself never raises for one bad call.

The API (:func:`open_client`, :func:`map_completed`, :class:`Completed`,
:func:`dashboard_link`, :func:`cluster_description`) is stable.
"""

from __future__ import annotations

import logging
import os
import time
import uuid
from contextlib import contextmanager
from typing import Any, Callable, Iterable, Iterator, NamedTuple

from spica.errors import InputError, SpicaError

__all__ = ["open_client", "map_completed", "Completed", "dashboard_link", "cluster_description",
           "error_line"]


class Completed(NamedTuple):
    """One finished call of :func:`map_completed`.

    Attributes
    ----------
    index : int
        Position of the input in the ``inputs`` given to :func:`map_completed`.
    value : Any
        What the function returned (None when it failed).
    error : str or None
        One-line error message when the call failed, else None.
    seconds : float
        Wall time of the successful attempt inside the worker (0.0 when it failed).
    worker : str or None
        Address of the worker that ran the successful attempt.
    """

    index: int
    value: Any
    error: str | None
    seconds: float
    worker: str | None

    @property
    def ok(self) -> bool:
        return self.error is None


def error_line(error: BaseException) -> str:
    """One line describing ``error``: spica errors by their message, others as ``Type: message``."""
    text = str(error).strip().splitlines()
    first = text[0].strip() if text else ""
    if isinstance(error, SpicaError):
        return first or type(error).__name__
    name = type(error).__name__
    return f"{name}: {first}" if first else name


@contextmanager
def open_client(scheduler: str | None = None, workers: int | None = None, *,
                timeout: float = 60.0) -> Iterator[Any]:
    """A :class:`distributed.Client` for the duration of a ``with`` block.

    Parameters
    ----------
    scheduler : str, optional
        Address of a running scheduler (``tcp://host:8786``: ``dask scheduler``,
        dask-jobqueue, Kubernetes ...). Without it a :class:`distributed.LocalCluster` of
        worker processes (one thread each) is started and closed with the block.
    workers : int, optional
        Without ``scheduler``: the number of worker processes (default: the machine's cores).
        With ``scheduler``: wait (up to ``timeout``) until at least this many workers are
        connected before yielding.
    timeout : float, default: 60
        Seconds to wait for the scheduler and for ``workers`` workers.

    Raises
    ------
    InputError
        ``workers`` is not a positive integer, or the scheduler cannot be reached in time
        (the message names the address).
    """
    from distributed import Client, LocalCluster

    if workers is not None and (isinstance(workers, bool) or not isinstance(workers, int) or workers < 1):
        raise InputError(f"expected a positive whole number of workers, got {workers!r}", parameter="workers")
    if scheduler is None:
        n = workers or os.cpu_count() or 1
        # a free port: the scheduler's HTTP server always runs, and 8787 may be another batch's
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                               dashboard_address=":0", silence_logs=logging.CRITICAL)
        try:
            client = Client(cluster, timeout=timeout)
            try:
                yield client
            finally:
                client.close()
        finally:
            cluster.close()
        return
    try:
        client = Client(scheduler, timeout=timeout)
    except (OSError, TimeoutError, ValueError) as error:
        raise InputError(f"cannot reach the Dask scheduler at {scheduler} ({error_line(error)})",
                         parameter="scheduler") from None
    try:
        if workers:
            try:
                client.wait_for_workers(workers, timeout=timeout)
            except TimeoutError:
                raise InputError(f"fewer than {workers} workers joined the scheduler at {scheduler} "
                                 f"within {timeout:g} s", parameter="workers") from None
        yield client
    finally:
        client.close()


def _has_bokeh() -> bool:
    import importlib.util

    return importlib.util.find_spec("bokeh") is not None


def dashboard_link(client: Any) -> str | None:
    """The scheduler's dashboard URL, or None when it serves none.

    A local cluster without bokeh serves only a page asking for bokeh: None. A remote
    scheduler's link is given as it is (its own environment decides).
    """
    try:
        info = client.scheduler_info()
        if not info.get("services", {}).get("dashboard"):
            return None
        if getattr(client, "cluster", None) is not None and not _has_bokeh():
            return None
        return client.dashboard_link
    except Exception:  # noqa: BLE001 - a missing dashboard is not an error
        return None


def cluster_description(client: Any) -> dict[str, Any]:
    """What ``batch.json`` records about the cluster: scheduler address, workers and threads."""
    info = client.scheduler_info()
    workers = info.get("workers", {})
    return {"scheduler": info.get("address"),
            "workers": len(workers),
            "threads": int(sum(w.get("nthreads", 0) for w in workers.values())),
            "dashboard": dashboard_link(client)}


def _guarded(function: Callable[[Any], Any], item: Any) -> tuple[str, Any, float, str | None]:
    """Run ``function(item)`` in a worker: spica errors come back as a value (never retried)."""
    try:
        from distributed import get_worker

        worker = get_worker().address
    except ValueError:  # not inside a worker (synchronous scheduler)
        worker = None
    start = time.perf_counter()
    try:
        value = function(item)
    except SpicaError as error:
        return "error", error_line(error), 0.0, worker
    return "ok", value, time.perf_counter() - start, worker


def map_completed(client: Any, function: Callable[[Any], Any], inputs: Iterable[Any], *,
                  retries: int = 1, name: str = "spica") -> Iterator[Completed]:
    """Call ``function(item)`` for every item on ``client``; yield each :class:`Completed` as it finishes.

    Every call is a separate task (``pure=False``: equal inputs still run twice), so the
    order of completion is the order in which workers finish. ``function`` and the inputs
    must be picklable (a module-level function; small inputs: each is sent to one worker).
    Closing the generator early (``break``, an exception, Ctrl-C) cancels the calls not yet
    finished.

    Parameters
    ----------
    client : distributed.Client
    function : callable
        ``function(item) -> value``; raise :class:`spica.errors.SpicaError` for a
        deterministic failure.
    inputs : iterable
    retries : int, default: 1
        Extra attempts after an exception that is not a spica error.
    name : str, default: "spica"
        Prefix of the task keys (shown on the dashboard).
    """
    from distributed import as_completed

    items = list(inputs)
    token = uuid.uuid4().hex[:8]
    futures = {}
    for index, item in enumerate(items):
        future = client.submit(_guarded, function, item, pure=False, retries=retries,
                               key=f"{name}-{index}-{token}")
        futures[future.key] = (index, future)
    try:
        for future in as_completed([future for _, future in futures.values()]):
            index, _ = futures.pop(future.key)
            if future.status == "finished":
                try:
                    kind, value, seconds, worker = future.result()
                except Exception as error:  # noqa: BLE001 - e.g. the result cannot be unpickled
                    yield Completed(index, None, error_line(error), 0.0, None)
                    continue
                if kind == "ok":
                    yield Completed(index, value, None, seconds, worker)
                else:
                    yield Completed(index, None, value, 0.0, worker)
            elif future.status == "cancelled":
                yield Completed(index, None, "cancelled", 0.0, None)
            else:
                try:
                    error = future.exception()
                except Exception as exception:  # noqa: BLE001 - lost future, scheduler gone
                    error = exception
                yield Completed(index, None, error_line(error) if error else future.status, 0.0, None)
    finally:
        if futures:
            client.cancel([future for _, future in futures.values()])
