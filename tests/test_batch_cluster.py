"""spica.batch.cluster: one client, independent calls, errors as lines (a 2-process LocalCluster)."""

import math
import sys
from pathlib import Path

import cloudpickle
import pytest

from spica.batch.cluster import Completed, cluster_description, error_line, map_completed, open_client
from spica.errors import InputError

# the worker processes cannot import this test module by name: send its functions by value
cloudpickle.register_pickle_by_value(sys.modules[__name__])


def _count_and_fail(item: tuple[str, str]) -> None:
    """Append one line per attempt to a file, then fail the way ``item`` says."""
    log, kind = item
    with open(log, "a") as f:
        f.write("attempt\n")
    if kind == "spica":
        raise InputError("not a valid thing", parameter="THING")
    raise RuntimeError("transient\nsecond line")


@pytest.fixture(scope="module")
def client():
    with open_client(workers=2) as client:
        yield client


def test_every_call_runs_even_with_equal_inputs(client):
    done = list(map_completed(client, math.sqrt, [4.0, 4.0, 9.0, -1.0]))
    assert sorted(d.index for d in done) == [0, 1, 2, 3]
    by_index = {d.index: d for d in done}
    assert by_index[0].value == by_index[1].value == 2.0 and by_index[2].value == 3.0
    assert by_index[3] == Completed(3, None, "ValueError: math domain error", 0.0, None)
    # two equal inputs are two tasks: both report a worker and a time of their own
    assert by_index[0].ok and by_index[1].ok and by_index[0].worker and by_index[1].worker
    description = cluster_description(client)
    assert description["workers"] == 2 and description["threads"] == 2


def test_spica_errors_are_not_retried_others_are(client, tmp_path: Path):
    spica_log, other_log = tmp_path / "spica.log", tmp_path / "other.log"
    done = {d.index: d for d in map_completed(client, _count_and_fail,
                                              [(str(spica_log), "spica"), (str(other_log), "other")],
                                              retries=2)}
    assert done[0].error == "THING: not a valid thing"
    assert done[1].error == "RuntimeError: transient"
    assert spica_log.read_text().count("attempt") == 1
    assert other_log.read_text().count("attempt") == 3


def test_error_line_is_one_line():
    assert error_line(ValueError("a\nb")) == "ValueError: a"
    assert error_line(KeyError()) == "KeyError"
    assert error_line(InputError("bad", path="x.csv", line=3, parameter="seed")) == "x.csv:3: seed: bad"


def test_bad_worker_count_and_unreachable_scheduler():
    with pytest.raises(InputError, match="workers"):
        with open_client(workers=0):
            pass
    with pytest.raises(InputError, match="tcp://127.0.0.1:9"):
        with open_client("tcp://127.0.0.1:9", timeout=2):
            pass
