"""Work run beside other work: in a forked child process or in helper threads, behind one switch.

spica runs three pieces of a run beside the rest (their measured benefit is on the performance
page): stages 1-4 while the collision kernels load (:func:`spica.pipeline.targets.start_targets`),
the pressing, nodding and measuring of resolved frames while the next are resolved
(:mod:`spica.pipeline.ear`), and the pictures while the other files are written
(:mod:`spica.outputs.writer`). They all go through this module:

- :class:`ChildProcess`: a function in a forked child. Its value comes back pickled through a
  pipe, its large arrays out of band through an anonymous shared file (``memfd``) that the
  parent maps read-only (no copy); its exception is raised again in the parent.
- :class:`StepsInChild`: output files written by a forked child into the caller's staging folder
  while the caller writes the others (an ear's pictures, half a plot's stage meshes).
- :class:`ThreadCall`: a function in one thread, its value or exception handed to the caller.
- :class:`HelperThreads`: tasks handed to helper threads as they come; the caller takes the ones
  still waiting at the end.

``SPICA_BESIDE=0`` in the environment (:data:`SWITCH`) runs everything in line, in the calling
thread: the same results, for debugging and profiling. A forked child is used only where
forking is safe (:func:`can_fork`).
"""

from __future__ import annotations

import mmap
import multiprocessing
import os
import pickle
import queue
import signal
import sys
import threading
import time
import traceback
from pathlib import Path
from typing import Any, Callable

__all__ = ["SWITCH", "enabled", "can_fork", "helper_threads", "ChildProcess", "StepsInChild", "ThreadCall",
           "HelperThreads"]

#: the environment variable that turns all work beside off ("0")
SWITCH = "SPICA_BESIDE"


def enabled() -> bool:
    """Whether work may run beside the caller (``SPICA_BESIDE`` is not ``0``)."""
    return os.environ.get(SWITCH, "1") != "0"


def can_fork(*, alone: bool = False) -> bool:
    """Whether a forked child may run work: the switch on; Linux (macOS's fork is unsafe) with
    ``memfd_create``; the main thread of a process that may have children (a Dask worker runs
    tasks in other threads of a daemonic process). With ``alone``, also no other thread (one
    could hold a lock the child needs) and numba not loaded (its threading layer does not survive
    a fork)."""
    if not (enabled() and sys.platform.startswith("linux") and hasattr(os, "fork") and hasattr(os, "memfd_create")
            and "fork" in multiprocessing.get_all_start_methods()):
        return False
    if multiprocessing.current_process().daemon or threading.current_thread() is not threading.main_thread():
        return False
    return not alone or (threading.active_count() == 1 and "numba" not in sys.modules)


def helper_threads(wanted: int) -> int:
    """Helper threads to use: ``wanted``, or none with the switch off or a single CPU."""
    try:
        cpus = len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        cpus = os.cpu_count() or 1
    return wanted if enabled() and cpus > 1 else 0


class ChildFailed(Exception):
    """The child process ended without a value or an exception that could be rebuilt here."""


class ChildProcess:
    """``task()`` in a forked child process; :meth:`result` waits for its value.

    The child inherits the parent's memory (no copy, no pickling of the inputs). Its value is
    pickled (protocol 5) into a pipe; the arrays that ``shared(value)`` names go out of band into
    a ``memfd`` that the parent maps read-only, so a (T, n, 3) array crosses without a copy (and
    comes back read-only; the other arrays come back as writable copies). An exception in
    the child is raised again by :meth:`result` (with the child's traceback as a note);
    :class:`ChildFailed` when it cannot be rebuilt or the child died.
    """

    def __init__(self, task: Callable[[], Any], *, name: str,
                 shared: Callable[[Any], list] | None = None) -> None:
        self.name = name
        self._shared = os.memfd_create(name, os.MFD_CLOEXEC)
        self._read, write = os.pipe()
        try:
            self._pid = os.fork()
        except OSError as error:
            os.close(write)
            self._close()
            raise ChildFailed(f"cannot fork for {name}: {error}") from None
        if self._pid == 0:  # the child: work, hand over, leave without the parent's clean-up
            code = 1
            try:
                os.close(self._read)
                self._send(task, shared, write)
                code = 0
            finally:
                os._exit(code)
        os.close(write)

    def _send(self, task: Callable[[], Any], shared: Callable[[Any], list] | None, pipe: int) -> None:
        try:
            value = task()
            chosen = shared(value) if shared is not None else []
            buffers: list[pickle.PickleBuffer] = []

            def in_band(buffer: pickle.PickleBuffer) -> bool:  # False: out of band, into the shared file
                if any(buffer.raw().obj is array for array in chosen):
                    buffers.append(buffer)
                    return False
                return True

            payload = pickle.dumps(("done", value), protocol=5, buffer_callback=in_band)
            sizes = []
            with open(self._shared, "wb", closefd=False) as out:
                for buffer in buffers:
                    raw = buffer.raw()
                    out.write(raw)
                    sizes.append(raw.nbytes)
            message = (payload, sizes)
        except BaseException as error:  # noqa: BLE001 - raised again in the parent
            error.add_note(f"(in the process {self.name}:\n{traceback.format_exc()})")
            try:
                message = (pickle.dumps(("raise", error)), [])
            except Exception:  # noqa: BLE001 - an exception that cannot be pickled: its message
                message = (pickle.dumps(("failed", f"{type(error).__name__}: {error}")), [])
        with os.fdopen(pipe, "wb") as out:
            out.write(pickle.dumps(message))

    def result(self) -> Any:
        """The child's value (its arrays read-only, mapped from the shared file), or its exception."""
        try:
            with os.fdopen(self._read, "rb", closefd=False) as pipe:
                message = pipe.read()
            status = self._reap()
            if not message:
                raise ChildFailed(f"the process {self.name} ended without a word (status {status})")
            payload, sizes = pickle.loads(message)
            buffers = []
            if sizes:
                view = mmap.mmap(self._shared, sum(sizes), mmap.MAP_SHARED, mmap.PROT_READ)
                offsets = [0]
                for size in sizes:
                    offsets.append(offsets[-1] + size)
                buffers = [memoryview(view)[start:stop] for start, stop in zip(offsets[:-1], offsets[1:])]
            kind, value = pickle.loads(payload, buffers=buffers)
        finally:
            self._close()
        if kind == "raise":
            raise value
        if kind == "failed":
            raise ChildFailed(value)
        return value

    def cancel(self) -> None:
        """Stop the child if it still runs (the parent failed first) and free what it holds."""
        if self._pid > 0:
            try:
                os.kill(self._pid, signal.SIGKILL)
            except OSError:  # it has just ended
                pass
        self._reap()
        self._close()

    def _reap(self) -> int:
        """The child's exit status (-1: no child), once."""
        status = os.waitpid(self._pid, 0)[1] if self._pid > 0 else -1
        self._pid = -1
        return status

    def _close(self) -> None:
        for fd in (self._read, self._shared):
            if fd >= 0:
                os.close(fd)
        self._read = self._shared = -1


class ThreadCall:
    """``task()`` in a daemon thread; :meth:`result` joins it and returns its value or raises its exception."""

    def __init__(self, task: Callable[[], Any], *, name: str) -> None:
        self._outcome: list = []
        self._thread = threading.Thread(target=self._work, args=(task,), name=name, daemon=True)
        self._thread.start()

    def _work(self, task) -> None:
        try:
            self._outcome.append((True, task()))
        except BaseException as error:  # noqa: BLE001 - handed to the caller's thread
            self._outcome.append((False, error))

    def result(self) -> Any:
        self._thread.join()
        done, value = self._outcome.pop()
        if done:
            return value
        try:
            raise value
        finally:
            value = None  # the traceback would otherwise keep this frame, and its callers, alive


class HelperThreads:
    """Tasks run by helper threads as they are handed in; :meth:`results` has the caller take the
    ones still waiting too, so the last tasks are finished on every core.

    With no helper thread (``threads`` 0) every task runs when handed in.
    """

    def __init__(self, task: Callable[..., Any], threads: int, *, name: str) -> None:
        self._task = task
        self._waiting: queue.SimpleQueue = queue.SimpleQueue()
        self._results: dict[int, object] = {}
        self._failures: dict[int, BaseException] = {}
        self._helpers = [threading.Thread(target=self._help, name=name, daemon=True) for _ in range(threads)]
        for helper in self._helpers:
            helper.start()

    def hand_in(self, key: int, *arguments) -> None:
        if self._helpers:
            self._waiting.put((key, arguments))
        else:
            self._do(key, arguments)

    def _do(self, key, arguments) -> None:
        try:
            self._results[key] = self._task(*arguments)
        except BaseException as failure:  # noqa: BLE001 - raised again by results()
            self._failures[key] = failure

    def _help(self) -> None:
        while (item := self._waiting.get()) is not None:
            self._do(*item)

    def abandon(self) -> None:
        """Drop the waiting tasks and let the helpers end (after the task at hand)."""
        try:
            while True:
                self._waiting.get_nowait()
        except queue.Empty:
            pass
        for _ in self._helpers:
            self._waiting.put(None)
        for helper in self._helpers:
            helper.join()

    def results(self) -> list:
        """Every task's result, by key; the first failure (by key) raised."""
        for _ in self._helpers:
            self._waiting.put(None)  # one end mark per helper, after every task
        while True:
            try:
                item = self._waiting.get_nowait()
            except queue.Empty:  # the helpers took the rest
                break
            if item is None:
                self._waiting.put(None)  # a helper's end mark: put back
                break
            self._do(*item)
        for helper in self._helpers:
            helper.join()
        if self._failures:
            raise self._failures[min(self._failures)]
        return [self._results[key] for key in sorted(self._results)]


class StepsInChild:
    """Steps, ``(name, write(folder))``, written by a forked child (:class:`ChildProcess`) into
    ``folder`` while the caller writes the others.

    The child inherits the caller's data (no copy, no pickling) and sends back its timings, or the
    exception it met, which :meth:`wait` raises again (with the child's traceback as a note), so
    a failure there is handled exactly as one in the caller; an exception that cannot be pickled
    comes back as :class:`~spica.errors.SpicaError` with its message.
    """

    def __init__(self, steps: list[tuple[str, Callable[[Path], object]]], folder: Path):
        self.names = tuple(name for name, _ in steps)
        self._child = None
        if not steps:
            return

        def write_steps() -> dict[str, float]:
            timings = {}
            for name, write in steps:
                start = time.perf_counter()
                write(folder)
                timings[name] = time.perf_counter() - start
            return timings

        self._child = ChildProcess(write_steps, name=f"writing {' and '.join(self.names)}")

    def wait(self) -> dict[str, float]:
        """The child's timings once it is done; its failure raised here."""
        from spica.errors import SpicaError

        if self._child is None:
            return {}
        child, self._child = self._child, None
        try:
            return child.result()
        except ChildFailed as failure:
            raise SpicaError(f"writing {' and '.join(self.names)} failed: {failure}") from None

    def stop(self) -> None:
        """End the child if it is still running (the caller failed first)."""
        if self._child is not None:
            self._child.cancel()
            self._child = None
