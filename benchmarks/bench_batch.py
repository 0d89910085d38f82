"""spica batch: runs per minute with 1 and 2 local workers, scaling efficiency, overhead per run.

The anchor is ``spica grow`` alone: the same runs grown and written one after another in this
process (the pipeline's ``grow`` + ``write_outputs``, what ``grow_command`` does), timed twice,
before and after the batches, so that both see the same machine load. The batches use
``run_design`` with a client opened before the clock starts and warmed up (every worker has
grown a small ear), so the times are the steady state of a batch: task dispatch, pickling,
atomic folders, resume checks and the batch tables. Cluster start-up is reported apart.

Long (minutes): not run by default; ``python -m benchmarks batch``.
``SPICA_BENCH_BATCH_RUNS`` (default 8) and ``SPICA_BENCH_BATCH_FRAMES`` (default 20) size it.
"""

import os
import statistics
import tempfile
import time
from pathlib import Path

RUNS = int(os.environ.get("SPICA_BENCH_BATCH_RUNS", "8"))
FRAMES = int(os.environ.get("SPICA_BENCH_BATCH_FRAMES", "20"))
QUALITY = "draft"


def _rows() -> list[dict]:
    return [{"name": f"seed-{seed}", "seed": seed} for seed in range(1, RUNS + 1)]


def _warm_up() -> None:
    """Grow and write a small ear (imports, numba kernels from the cache) in this process."""
    from spica.config import Config
    from spica.outputs.writer import write_outputs
    from spica.pipeline import grow

    run = grow(Config().with_values(run__frames=3, run__quality="draft", outputs__render=False))
    with tempfile.TemporaryDirectory() as folder:
        write_outputs(run, Path(folder) / "out", render=False)


def _alone(folder: Path) -> float:
    """Seconds per run of ``spica grow`` alone, the same runs one after another."""
    from spica.commands import grow_command

    start = time.perf_counter()
    for row in _rows():
        grow_command(seed=row["seed"], frames=FRAMES, quality=QUALITY, render=False,
                     out=str(folder / row["name"]))
    return (time.perf_counter() - start) / RUNS


def _batch(workers: int, folder: Path) -> tuple[float, float]:
    """(cluster start-up seconds, batch seconds) of the design on ``workers`` local workers."""
    from spica.batch.batch import run_design
    from spica.batch.cluster import open_client

    start = time.perf_counter()
    with open_client(workers=workers) as client:
        client.wait_for_workers(workers, timeout=120)
        client.run(_warm_up)  # on every worker
        started = time.perf_counter() - start
        start = time.perf_counter()
        summary = run_design(_rows(), folder, client=client, frames=FRAMES, quality=QUALITY, render=False)
        seconds = time.perf_counter() - start
    failed = [s for s in summary.column("status").to_pylist() if s != "ok"]
    if failed:
        raise RuntimeError(f"{len(failed)} benchmark runs failed")
    return started, seconds


def main() -> None:
    _warm_up()
    print(f"{RUNS} runs of the default ear, {FRAMES} frames, quality {QUALITY}, collisions on, no renders, "
          f"every other output; {os.cpu_count()} cores")
    with tempfile.TemporaryDirectory() as root:
        root = Path(root)
        alone = [_alone(root / "alone-1")]
        one_start, one = _batch(1, root / "batch-1")
        two_start, two = _batch(2, root / "batch-2")
        alone.append(_alone(root / "alone-2"))
    per_run = statistics.mean(alone)
    rate_alone, rate_1, rate_2 = 60 / per_run, 60 * RUNS / one, 60 * RUNS / two
    print(f"spica grow alone      {per_run:6.2f} s/run  {rate_alone:6.1f} runs/min  "
          f"(before {alone[0]:.2f}, after {alone[1]:.2f} s/run)")
    print(f"batch, 1 worker       {one / RUNS:6.2f} s/run  {rate_1:6.1f} runs/min  (cluster start {one_start:.1f} s)")
    print(f"batch, 2 workers      {two / RUNS:6.2f} s/run  {rate_2:6.1f} runs/min  (cluster start {two_start:.1f} s)")
    print(f"scaling efficiency 1 -> 2 workers: {rate_2 / (2 * rate_1):.2f} (1.00 = perfect)")
    print(f"overhead per run, 1 worker vs alone: {one / RUNS - per_run:+.2f} s "
          f"({100 * (one / RUNS - per_run) / per_run:+.0f} %)")
