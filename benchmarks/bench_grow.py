"""The whole run without renders: time per pipeline stage at three qualities and three spike sizes."""

import tempfile
import time

from spica.config import Config
from spica.outputs.writer import write_outputs
from spica.pipeline import grow

STAGES = ("phenology", "architecture", "templates", "growth", "collisions", "traits")


def _run(quality: str, spikelets: int, frames: int = 100):
    config = Config().with_values(run__quality=quality)
    config = Config(config.values, config.development, {"SPIKELETS": float(spikelets)})
    start = time.perf_counter()
    run = grow(config, frames=frames)
    grown = time.perf_counter() - start
    with tempfile.TemporaryDirectory() as folder:
        start = time.perf_counter()
        write_outputs(run, f"{folder}/out", render=False)
        written = time.perf_counter() - start
    return run, grown, written


def main() -> None:
    _run("draft", 4, frames=3)  # compile the numba kernels once, outside the timings
    header = f"{'quality':8s} {'spikelets':>9s} {'organs':>6s} {'triangles':>9s} " + " ".join(
        f"{s[:10]:>10s}" for s in STAGES) + f" {'grow':>7s} {'write':>7s} {'total':>7s}  contacts resolved held"
    print("default run, 100 frames, collisions on, no renders (seconds)")
    print(header)
    cases = [("draft", 20), ("normal", 20), ("fine", 20), ("normal", 10), ("normal", 40)]
    for quality, spikelets in cases:
        run, grown, written = _run(quality, spikelets)
        timings = run.metadata["timings"]
        counts = run.metadata["collisions"]
        print(f"{quality:8s} {spikelets:9d} {run.n_organs:6d} {len(run.faces):9d} "
              + " ".join(f"{timings[s]:10.2f}" for s in STAGES)
              + f" {grown:7.2f} {written:7.2f} {grown + written:7.2f}  "
              f"{counts['contacts']:8d} {counts['resolved']:8d} {counts['held']:4d}", flush=True)
