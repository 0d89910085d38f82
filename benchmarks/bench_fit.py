"""spica fit: evaluation speed on Dask with 1 and 2 workers, and the Watkins accessions fitted one by one.

1. Evaluations per second: the same candidates (the start and the first CMA-ES generation of a
   default fit) evaluated in this process one after another (the anchor: what one evaluation
   costs alone), then on a LocalCluster of 1 and of 2 workers, in the same run. Each cluster is
   warmed up first (imports, templates), so the figure is the steady rate of a long fit.
2. The Watkins table: every accession of the reference spikes shipped with spica fitted at the default
   budget on 2 workers (``spica fit`` as a user runs it, with the full grow and its
   intersection check), then the full run against its accession's mean: length within 5 %,
   largest section within 10 %, volume within 15 %, profile correlation >= 0.95.
3. Loss against budget: the best loss after the first b evaluations of each fit. A fit with a
   smaller budget evaluates exactly these candidates (the search is deterministic), so this is
   how the loss falls with the budget.

Environment: ``SPICA_BENCH_FIT_ACCESSIONS`` (comma-separated, default all eleven, the three of
the issue first), ``SPICA_BENCH_FIT_BUDGET`` (default: the default budget),
``SPICA_BENCH_FIT_OUT`` (keep the fit folders there instead of a temporary folder),
``SPICA_BENCH_FIT_SPEED=0`` (skip part 1).
"""

from __future__ import annotations

import os
import tempfile
import time
from pathlib import Path

import numpy as np

#: the issue's three first (lax, dense, in between), then the others
ORDER = ("WATDE0354", "WATDE0323", "WATDE0020", "WATDE0045", "WATDE0227", "WATDE0228", "WATDE0253", "WATDE0296",
         "WATDE0347", "WATDE0748", "WATDE0930")
BUDGETS = (13, 25, 50, 100, 200, 300, 400, 600, 800)


def _table() -> Path:
    from spica.data import reference_table_path

    return reference_table_path("watkins")


def _speed(table: Path) -> None:
    import cma  # noqa: F401 - imported here so the timings below do not pay for it

    from spica.batch.cluster import map_completed, open_client
    from spica.fit.parameters import free_parameters
    from spica.fit.search import EvaluationTask, evaluate_candidate, fit_parameters
    from spica.fit.target import read_profile_table

    target = read_profile_table(table, "WATDE0354")
    free = free_parameters()
    population = fit_parameters(target, free, budget=2, seed=0).settings["population"]
    # in process, one after another (the anchor): the start and the first generation of a default fit
    search = fit_parameters(target, free, budget=1 + population, seed=0)
    tasks = [EvaluationTask(search.config, e.values) for e in search.evaluations]
    alone = search.seconds
    failed = sum(e.error is not None for e in search.evaluations)
    print(f"evaluation speed: {len(tasks)} candidates (start + first generation of a default fit, "
          f"{len(free)} free parameters), draft quality")
    print(f"  in process, one after another: {len(tasks) / alone:6.3f} evaluations/s ({alone:6.1f} s, "
          f"{failed} candidates cannot be grown)", flush=True)
    rates = {}
    for workers in (1, 2):
        with open_client(workers=workers) as client:
            for _ in map_completed(client, evaluate_candidate, tasks[:workers]):  # warm up every worker
                pass
            start = time.perf_counter()
            for _ in map_completed(client, evaluate_candidate, tasks):
                pass
            seconds = time.perf_counter() - start
        rates[workers] = len(tasks) / seconds
        print(f"  LocalCluster, {workers} worker{'s' if workers > 1 else ' '}:    {rates[workers]:6.3f} evaluations/s "
              f"({seconds:6.1f} s; {rates[workers] / (len(tasks) / alone):4.2f}x the in-process rate)", flush=True)
    print(f"  scaling 1 -> 2 workers: {rates[2] / rates[1]:4.2f}x (efficiency {rates[2] / rates[1] / 2:4.0%}); "
          f"this 2-core machine is shared, so the load of others is in every figure", flush=True)


def _accessions(table: Path, budget: int, out: Path) -> None:
    from spica.commands.fit import fit_command
    from spica.commands.fit import TOLERANCES

    chosen = os.environ.get("SPICA_BENCH_FIT_ACCESSIONS")
    names = [n.strip() for n in chosen.split(",")] if chosen else list(ORDER)
    print(f"\nWatkins accessions, each against its mean, budget {budget}, 2 workers, full run checked "
          f"(pass: length {TOLERANCES['length']:.0%}, largest section {TOLERANCES['max_section']:.0%}, "
          f"volume {TOLERANCES['volume']:.0%}, correlation >= {TOLERANCES['correlation']})")
    print(f"{'accession':10s} {'ears':>4s} {'length mm':>17s} {'section mm2':>17s} {'volume mm3':>19s} "
          f"{'r':>6s} {'loss start > best (full run)':>30s} {'evals':>5s} {'min':>5s}  pass")
    histories = {}
    passed = 0
    for name in names:
        started = time.perf_counter()
        try:
            report = fit_command(str(table), out=str(out / name), genotype=name, budget=budget, workers=2, seed=0)
        except Exception as error:  # noqa: BLE001 - a benchmark reports and goes on
            print(f"{name:10s} failed: {type(error).__name__}: {str(error).splitlines()[0] if str(error) else ''}",
                  flush=True)
            continue
        minutes = (time.perf_counter() - started) / 60
        result, check = report.result, report.check
        target, fitted = result.target, check.measurement
        errors, within = check.errors(target), check.within(target)
        ok = all(within.values()) and check.intersection_free
        passed += ok
        histories[name] = np.minimum.accumulate(result.losses)
        print(f"{name:10s} {target.n_ears:4d} {fitted.length_mm:6.1f}/{target.length_mm:5.1f} {100 * errors['length']:+4.0f}% "
              f"{fitted.max_section_mm2:6.1f}/{target.max_section_mm2:5.1f} {100 * errors['max_section']:+4.0f}% "
              f"{fitted.volume_mm3:6.0f}/{target.volume_mm3:5.0f} {100 * errors['volume']:+4.0f}% "
              f"{check.correlation:6.3f} {result.start.loss:9.2f} > {result.best.loss:7.2f} ({check.loss:7.2f}) "
              f"{len(result.evaluations):5d} {minutes:5.1f}  "
              f"{'yes' if ok else 'no: ' + ', '.join(k for k, v in within.items() if not v) + ('' if check.intersection_free else ' intersections')}",
              flush=True)
        for outside in (c for c in check.morphology if not c.within):
            print(f"{'':10s} outside its measured range: {outside.describe()}", flush=True)
    print(f"{passed} of {len(names)} accessions within every tolerance")
    if histories:
        budgets = [b for b in BUDGETS if b <= budget]
        print("\nbest loss after the first b evaluations (a fit of budget b)")
        print(f"{'accession':10s} " + " ".join(f"{b:>8d}" for b in budgets))
        for name, history in histories.items():
            print(f"{name:10s} " + " ".join(f"{history[min(b, len(history)) - 1]:8.2f}" for b in budgets))


def main() -> None:
    from spica.fit.search import DEFAULT_BUDGET

    table = _table()
    budget = int(os.environ.get("SPICA_BENCH_FIT_BUDGET", DEFAULT_BUDGET))
    if os.environ.get("SPICA_BENCH_FIT_SPEED", "1") != "0":
        _speed(table)
    kept = os.environ.get("SPICA_BENCH_FIT_OUT")
    if kept:
        Path(kept).mkdir(parents=True, exist_ok=True)
        _accessions(table, budget, Path(kept))
    else:
        with tempfile.TemporaryDirectory() as folder:
            _accessions(table, budget, Path(folder))
