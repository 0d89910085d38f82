"""spica.beside: work in a forked child, a thread or helper threads, and the one switch that puts it in line."""

import os
import subprocess
import sys
import threading

import numpy as np
import pytest

from spica.beside import (SWITCH, ChildFailed, ChildProcess, HelperThreads, ThreadCall, _decide_shared, can_fork,
                          decide_in_order)
from spica.errors import SpicaError


def test_a_child_hands_back_its_value_and_its_shared_array_without_a_copy():
    array = np.arange(3 * 1000 * 3, dtype=np.float64).reshape(3, 1000, 3)
    small = np.arange(5)
    child = ChildProcess(lambda: {"big": array * 2, "small": small + 1, "text": "ok"}, name="test",
                         shared=lambda value: [value["big"]])
    value = child.result()
    np.testing.assert_array_equal(value["big"], array * 2)
    np.testing.assert_array_equal(value["small"], small + 1)
    assert value["text"] == "ok"
    assert not value["big"].flags.writeable and value["small"].flags.writeable
    base = value["big"]
    while isinstance(base, (np.ndarray, memoryview)):
        base = base.base if isinstance(base, np.ndarray) else base.obj
    assert type(base).__name__ == "mmap"


class _Unpicklable(Exception):
    def __reduce__(self):
        raise TypeError("no")


@pytest.mark.parametrize("failure, expected", [(ValueError("bad value"), ValueError),
                                               (SpicaError("no fonts"), SpicaError),
                                               (_Unpicklable("odd"), ChildFailed)])
def test_a_child_s_exception_is_raised_in_the_parent(failure, expected):
    def task():
        raise failure

    with pytest.raises(expected, match="bad value|no fonts|odd") as error:
        ChildProcess(task, name="test-failing").result()
    if expected is not ChildFailed:
        assert any("in the process test-failing" in note for note in error.value.__notes__)


def test_a_child_that_dies_is_a_clear_failure():
    with pytest.raises(ChildFailed, match="ended without a word"):
        ChildProcess(lambda: os._exit(3), name="test-dying").result()


def test_a_cancelled_child_is_reaped_and_leaves_no_file_open():
    before = len(os.listdir("/proc/self/fd"))
    event = threading.Event()
    child = ChildProcess(lambda: event.wait(30), name="test-cancelled")
    pid = child._pid
    child.cancel()
    with pytest.raises(ChildProcessError):
        os.waitpid(pid, os.WNOHANG)
    assert len(os.listdir("/proc/self/fd")) == before


def test_a_thread_call_gives_its_value_or_raises_its_exception():
    assert ThreadCall(lambda: 6 * 7, name="test").result() == 42
    with pytest.raises(KeyError):
        ThreadCall(lambda: {}["missing"], name="test").result()


def test_the_switch_puts_everything_in_line():
    code = ("import os, sys; os.environ[{switch!r}] = '0'\n"
            "from spica.beside import can_fork, helper_threads, enabled\n"
            "print(enabled(), can_fork(), can_fork(alone=True), helper_threads(4))").format(switch=SWITCH)
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert result.stdout.split() == ["False", "False", "False", "0"], result.stderr
    code = code.replace("= '0'", "= '1'")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    cpus = len(os.sched_getaffinity(0))
    assert result.stdout.split() == ["True", "True", "True", "4" if cpus > 1 else "0"], result.stderr


def test_no_fork_from_a_thread_other_than_the_main_one():
    seen = []
    thread = threading.Thread(target=lambda: seen.append(can_fork()))
    thread.start()
    thread.join()
    assert seen == [False]


@pytest.mark.parametrize("threads", [0, 1, 2])
def test_tasks_done_beside_come_back_by_key_and_the_first_failure_is_raised(threads):
    import threading

    seen = set()

    def task(key):
        seen.add(threading.current_thread().name)
        if key in (7, 5):
            raise ValueError(f"task {key}")
        return key * key

    beside = HelperThreads(task, threads, name="test-helper")
    for key in range(10):
        beside.hand_in(key, key)
    with pytest.raises(ValueError, match="task 5"):
        beside.results()
    assert all(not helper.is_alive() for helper in beside._helpers)
    good = HelperThreads(lambda key: key * key, threads, name="test-helper")
    for key in reversed(range(50)):
        good.hand_in(key, key)
    assert good.results() == [key * key for key in range(50)]
    if threads == 0:
        assert seen == {threading.current_thread().name}


def test_abandoned_tasks_are_dropped_and_the_helpers_end():
    import threading

    never = threading.Event()
    done = []

    def task(key):
        never.wait(0.5)  # the helper is busy with its first task while the rest are dropped
        done.append(key)

    beside = HelperThreads(task, 1, name="test-helper")
    for key in range(20):
        beside.hand_in(key, key)
    beside.abandon()
    assert all(not helper.is_alive() for helper in beside._helpers) and done in ([], [0])


class _Line:
    """Items are intervals of one width on a line, each at the first offset from its centre (0, 1, -1, 2, ...) where
    it overlaps none placed before it, or left out (a monotone search: more intervals, fewer free offsets)."""

    OFFSETS = [0] + [sign * k for k in range(1, 8) for sign in (1, -1)]

    def __init__(self, centres, width=1.0, slow_partner=0.0):
        self.centres, self.width, self.slow = list(centres), width, slow_partner
        self.placed = {}  # item: (low, high, stamp, taken)
        self.parent = os.getpid()
        self.redecided = 0

    def _interval(self, item, k):
        low = self.centres[item] + self.OFFSETS[k] - 0.5 * self.width
        return low, low + self.width

    def _free(self, item, k, since=None):
        low, high = self._interval(item, k)
        return all(high <= a or b <= low for other, (a, b, stamp, taken) in self.placed.items()
                   if other != item and (since is None or (taken and stamp >= since)))

    def decide(self, item, stamp, start=0):
        if self.slow and os.getpid() != self.parent:
            import time
            time.sleep(self.slow)
        k = next((k for k in range(start, len(self.OFFSETS)) if self._free(item, k)), len(self.OFFSETS))
        if k < len(self.OFFSETS):
            self.placed[item] = (*self._interval(item, k), stamp, False)
        return k

    def stands(self, item, k, stamp):
        return k == len(self.OFFSETS) or self._free(item, k, since=stamp)

    def redecide(self, item, k, at, stamp, later):
        assert not later  # no revise: the later ones were undone
        self.undo(item)
        self.redecided += 1
        return self.decide(item, stamp, start=k + 1)

    def undo(self, item):
        self.placed.pop(item, None)

    def take(self, item, k, stamp):
        if k < len(self.OFFSETS):
            self.placed[item] = (*self._interval(item, k), stamp, True)

    def shares(self, owner, **options):
        return decide_in_order(owner, self.decide, self.stands, self.redecide, self.undo, self.take,
                               report=lambda: self.redecided, **options)


def _crowd(seed, n=60):
    rng = np.random.default_rng(seed)
    return rng.uniform(0.0, 12.0, n)  # many intervals that overlap, some left out


@pytest.mark.skipif(not can_fork(), reason="no safe fork here")
@pytest.mark.parametrize("seed", range(4))
def test_two_processes_decide_in_order_as_one_does(seed):
    centres = _crowd(seed)
    owner = [bool(i % 2) for i in range(len(centres))]
    alone, _ = _Line(centres).shares(owner, paired=False)
    paired, partner_redecided = _Line(centres, slow_partner=0.002 * (seed % 2)).shares(owner, lookahead=4 + seed)
    assert partner_redecided is not None  # there was a partner, and it finished
    assert paired == alone
    assert len(set(alone)) > 3 and len(_Line.OFFSETS) in alone  # turned and left-out items both


@pytest.mark.parametrize("delay", [1, 3, 50])
def test_decisions_made_ahead_and_told_late_are_made_again_where_they_do_not_stand(delay, late_partner):
    centres = _crowd(11)
    owner = [bool(i % 3 == 0) for i in range(len(centres))]
    alone, _ = _Line(centres).shares(owner, paired=False)
    line = _Line(centres)
    late = late_partner(alone, owner, delay)
    decisions, _ = _decide_shared(len(owner), owner, False, late, line.decide, line.stands, line.redecide,
                                  line.undo, line.take, None, 8, None)
    assert decisions == alone
    assert {i: line.placed[i][:2] for i in line.placed} == {
        i: line._interval(i, k) for i, k in enumerate(alone) if k < len(_Line.OFFSETS)}
    if delay > 1:
        assert line.redecided > 0  # told late, some decisions made ahead did not stand


@pytest.mark.skipif(not can_fork(), reason="no safe fork here")
def test_the_caller_decides_the_partners_items_once_it_dies():
    centres = _crowd(3)
    owner = [bool(i % 2) for i in range(len(centres))]
    alone, _ = _Line(centres).shares(owner, paired=False)
    line = _Line(centres)
    real = line.decide

    def dies(item, stamp, start=0):
        if os.getpid() != line.parent and item > 30:
            os._exit(7)
        return real(item, stamp, start)

    line.decide = dies
    decisions, report = line.shares(owner)
    assert decisions == alone and report is None


@pytest.mark.skipif(not can_fork(), reason="no safe fork here")
def test_a_failure_in_the_partner_is_raised_in_the_caller_with_its_traceback():
    centres = _crowd(3)
    owner = [bool(i % 2) for i in range(len(centres))]
    line = _Line(centres)
    real = line.decide

    def fails(item, stamp, start=0):
        if os.getpid() != line.parent and item > 20:
            raise KeyError("a bug in the partner")
        return real(item, stamp, start)

    line.decide = fails
    with pytest.raises(ChildFailed, match="a bug in the partner"):
        line.shares(owner)
