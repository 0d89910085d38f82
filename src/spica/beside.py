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
- :func:`decide_in_order`: items decided one after another, each seeing the ones before it, shared
  with a forked partner that decides every other item ahead of its turn and has it checked when its
  turn comes (a plot's placement, :mod:`spica.plots.placement`).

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
           "HelperThreads", "decide_in_order"]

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


def decide_in_order(owner: list[bool], decide: Callable[[int, int], Any], stands: Callable[[int, Any, int], bool],
                    redecide: Callable[[int, Any, int, int, list], Any], undo: Callable[[int], None],
                    take: Callable[[int, Any, int], None], *, revise: Callable | None = None,
                    report: Callable[[], Any] = lambda: None, progress: Callable[[int], None] | None = None,
                    paired: bool = True, lookahead: int = 16) -> tuple[list, Any]:
    """Decide items ``0 .. n - 1`` as one process deciding them in order would, each seeing the decisions of
    the items before it, with a forked partner deciding the items that ``owner`` marks (n,).

    The caller's state changes only through the callbacks, each of which applies one decision and is told the
    number of decisions applied before it (its stamp, counted in this process):

    - ``decide(item, stamp)`` decides ``item`` on the state as it is and applies the decision, which it returns
      (picklable);
    - ``take(item, decision, stamp)`` applies the other process's decision;
    - ``stands(item, decision, stamp)``: whether the decision made at ``stamp`` still holds given the decisions
      the other process applied since (the ones with a later stamp);
    - ``undo(item)`` takes back this process's latest applied decision (``item``'s), the latest first;
    - ``redecide(item, decision, at, stamp, later)`` undoes ``item``'s decision (made at ``at``), which did not
      stand, and decides it again, once the decisions made here ahead after it are undone (``later`` empty);
    - with ``revise``, those are not undone first: ``redecide`` must not see them (``later``: their items, still
      applied), and each of them is then revised, in order, by ``revise(item, decision, stamp, later)`` ->
      (decision, made again): kept if what changed before it does not change it, else undone and made again
      (on what comes before it).

    Each process decides its own items ahead of their turn (at most ``lookahead``; a quarter as many after a
    decision that did not stand, one more after each that did), on what it has been told so far. An item's
    turn comes once every item before it has its final decision (which the other process sends as soon as it
    has one); a decision made ahead then stands if the decisions applied since do not change it (``stands``);
    else it is made again, and this process's later ones undone and made again, or revised. So the decisions
    are the ones a single process deciding in order makes, whenever either learns of the other's, if
    ``stands`` is right: a decision that held on fewer earlier items than the whole can change only through
    the ones added (the search each item makes must be monotone: an answer ruled out on a part of the earlier
    items is ruled out on all of them).

    If the partner dies, this process decides its items too, from the first without a final decision (an
    exception in the partner is raised here as :class:`ChildFailed`, with its traceback); with ``paired``
    False, no second CPU or no safe fork (:func:`can_fork`), it decides them all here, in order.

    Returns
    -------
    decisions : list
        The final decision of every item.
    partner_report : object
        ``report()`` called in the partner when it has finished (None without a partner).
    """
    n = len(owner)
    connection = None
    role = 0
    if paired and n > 1 and any(owner) and not all(owner) and can_fork() and helper_threads(1):
        mine, theirs = multiprocessing.Pipe(duplex=True)
        pid = os.fork()
        if pid == 0:  # the partner: its own items, then its report, and out without the parent's clean-up
            code = 1
            try:
                mine.close()
                _decide_shared(n, [bool(o) for o in owner], True, theirs, decide, stands, redecide, undo, take,
                               None, lookahead, revise)
                theirs.send(("report", report()))
                code = 0
            except (EOFError, OSError):  # the caller is gone
                code = 0
            except BaseException:  # noqa: BLE001 - a failure here is the caller's to raise
                try:
                    theirs.send(("failed", traceback.format_exc()))
                except (OSError, ValueError):
                    pass
            finally:
                os._exit(code)
        theirs.close()
        connection, role = mine, 0
    try:
        decisions, partner_report = _decide_shared(n, [bool(o) for o in owner] if connection else [False] * n, False,
                                                   connection, decide, stands, redecide, undo, take, progress,
                                                   lookahead, revise)
    finally:
        if connection is not None:
            connection.close()
            try:
                os.kill(pid, signal.SIGKILL)
            except OSError:  # it has ended
                pass
            os.waitpid(pid, 0)
    return decisions, partner_report


def _decide_shared(n, owner, partner, connection, decide, stands, redecide, undo, take, progress, lookahead,
                   revise=None):
    """The loop of :func:`decide_in_order` in one process (``partner``: the items ``owner`` marks are its own,
    else the others); returns (decisions, the partner's report)."""
    from collections import deque

    decisions: list = [None] * n
    ahead: deque = deque()  # (item, decision, stamp) decided here before their turn, in order, applied
    turn = 0  # the first item without a final decision
    stamp = 0
    own = [item for item in range(n) if owner[item] == partner]
    next_own = 0  # into own: the next to decide
    window = lookahead  # how many to decide ahead now
    partner_report = None
    reported = False

    def learn(message) -> None:
        nonlocal turn, stamp, partner_report, reported
        kind, item, decision = message if len(message) == 3 else (*message, None)
        if kind == "report":
            partner_report, reported = item, True
            return
        if kind == "failed":
            raise ChildFailed(f"the partner process failed:\n{item}")
        take(item, decision, stamp)
        stamp += 1
        decisions[item] = decision
        turn = item + 1
        if progress is not None:
            progress(turn)

    def take_over() -> None:  # the partner is gone: its items are decided here from the turn on
        nonlocal connection, own, next_own
        while ahead:
            undo(ahead.pop()[0])
        connection = None
        own = list(range(turn, n))
        next_own = 0

    while turn < n:
        if connection is not None:
            try:
                while connection.poll():
                    learn(connection.recv())
            except (EOFError, OSError):
                if partner:
                    raise
                take_over()
            if turn >= n:
                break
        if ahead and ahead[0][0] == turn:  # this item's turn: its decision stands, or is made again
            item, decision, at = ahead.popleft()
            holds = stands(item, decision, at)
            if not holds and revise is None:
                while ahead:
                    undo(ahead.pop()[0])
                next_own = own.index(item) + 1
                decision = redecide(item, decision, at, stamp, [])
                stamp += 1
            elif not holds:
                later = [other for other, _, _ in ahead]
                decision = redecide(item, decision, at, stamp, later)
                stamp += 1
                revised: deque = deque()
                for position, (other, made, made_at) in enumerate(ahead):
                    made, again = revise(other, made, stamp, later[position + 1:])
                    revised.append((other, made, stamp if again else made_at))
                    stamp += again
                ahead = revised
            # decide less far ahead after a decision that did not stand, further again after each that did
            window = min(lookahead, window + 1) if holds else max(1, window // 4)
            decisions[item] = decision
            turn = item + 1
            if connection is not None:
                connection.send(("decided", item, decision))
            if progress is not None:
                progress(turn)
        elif next_own < len(own) and (len(ahead) < window or own[next_own] == turn):
            item = own[next_own]
            next_own += 1
            ahead.append((item, decide(item, stamp), stamp))
            stamp += 1
        else:  # nothing to do here before the other's next decision
            try:
                learn(connection.recv())
            except (EOFError, OSError):
                if partner:
                    raise
                take_over()
    if connection is not None and not partner:
        try:
            while not reported:
                learn(connection.recv())
        except (EOFError, OSError):  # it died after its last decision: no report
            pass
    return decisions, partner_report
