"""``python -m benchmarks --markdown PAGE``: the performance page is what the benchmarks printed."""

import datetime
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _benchmarks(*args, cwd=ROOT, variables=None):
    environment = {**os.environ, **(variables or {})}
    environment["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), str(ROOT / "src"), environment.get("PYTHONPATH")]))
    return subprocess.run([sys.executable, "-m", "benchmarks", *args], cwd=cwd, env=environment,
                          capture_output=True, text=True)


@pytest.mark.slow
def test_the_page_holds_the_printed_table_with_its_date_and_machine(tmp_path):
    page = tmp_path / "performance.md"
    before = datetime.datetime.now(datetime.timezone.utc).replace(second=0, microsecond=0)
    result = _benchmarks("--markdown", str(page), "--note", "A note about the run.", "growth")
    assert result.returncode == 0, result.stdout + result.stderr
    text = page.read_text(encoding="utf-8")
    # every line the benchmark printed is on the page, in its own section, unedited
    printed = result.stdout.split("== growth ==\n", 1)[1].split("(growth: ", 1)[0].strip().splitlines()
    assert printed and "batched RMF interpolation" in printed[1]
    section = text.split("## growth\n", 1)[1]
    assert "\n".join(printed) in section
    stamp = re.search(r"Generated on (\d{4}-\d\d-\d\d \d\d:\d\d) UTC", text)
    when = datetime.datetime.strptime(stamp.group(1), "%Y-%m-%d %H:%M").replace(tzinfo=datetime.timezone.utc)
    assert before <= when <= datetime.datetime.now(datetime.timezone.utc)
    assert f"{os.cpu_count()} logical cores" in text and "A note about the run." in text
    assert re.search(r"Run here: `growth` \(\d+\.\d s\)", text)
    not_run = re.search(r"Not run for this page: (.*)", text).group(1)
    assert "`grow`" in not_run and "`fit`" in not_run and "`growth`" not in not_run


def test_bad_options_exit_2_with_one_line(tmp_path):
    for args, expected in [(["--markdown"], "--markdown needs a value"),
                           (["--note", "x", "growth"], "--note goes with --markdown"),
                           (["--html", "page"], "unknown option --html")]:
        result = _benchmarks(*args)
        assert result.returncode == 2 and result.stdout.startswith(expected), (args, result.stdout)
        assert len(result.stdout.strip().splitlines()) == 1
    assert not list(tmp_path.iterdir())


@pytest.mark.slow
def test_the_pressing_benchmark_replays_what_the_pipeline_asks(tmp_path):
    """``benchmarks press`` records the pressing questions and CCD steps of a grow and answers them both ways,
    asserting that the face-pair oracle and ``intersecting_groups`` name the same organ pairs (and the rigid
    resolution's CCD the same pairs with and without the skip): it must keep up with what the pipeline asks
    (its recorders fell behind two new arguments of the pipeline, unseen until the page was generated)."""
    result = _benchmarks("press", variables={"SPICA_BENCH_PRESS_FRAMES": "8", "SPICA_BENCH_PRESS_EVERY": "2"})
    assert result.returncode == 0, result.stdout + result.stderr
    assert "identical answers" in result.stdout
    rounds = re.search(r"later rounds \(pressed\)\s+(\d+)", result.stdout)
    assert rounds and int(rounds.group(1)) > 0  # the later rounds' questions (the pairs pressing reaches) were asked
    assert re.search(r"rigid resolution: \d+ CCD steps recorded", result.stdout)


@pytest.mark.slow
def test_a_benchmark_that_raises_leaves_the_others_to_run_and_writes_no_page(tmp_path):
    """A copy of the runner with one benchmark that raises before a good one: the good one still runs and
    prints, the run exits 1 naming the broken one with its traceback, and no page is written."""
    copy = tmp_path / "benchmarks"
    copy.mkdir()
    for name in ("__init__.py", "__main__.py", "report.py", "bench_growth.py"):
        shutil.copy(ROOT / "benchmarks" / name, copy / name)
    (copy / "bench_broken.py").write_text("def main():\n    print('started')\n    raise RuntimeError('broken on purpose')\n")
    page = tmp_path / "page.md"
    result = _benchmarks("--markdown", str(page), "broken", "growth", cwd=tmp_path)
    assert result.returncode == 1, result.stdout + result.stderr
    assert "RuntimeError: broken on purpose" in result.stderr
    assert "(broken: failed after" in result.stdout
    growth = result.stdout.split("== growth ==\n", 1)[1]
    assert "batched RMF interpolation" in growth and "(growth: " in growth
    assert result.stdout.strip().splitlines()[-1] == f"failed: broken; {page} not written"
    assert not page.exists()
