"""Run the benchmarks and print their tables.

Every module ``benchmarks/bench_<name>.py`` defines ``main() -> None`` and prints its own
lines: timings, and ratios against anchors (ipctk for the CCD, the per-query paths of other tools) measured in
the same run.
``python -m benchmarks surfaces ccd`` runs only those. The long ones in :data:`BY_NAME_ONLY`
run only when named. ``--markdown PAGE`` also writes what they printed into a Markdown page with
the date, the machine and the commit (``benchmarks/report.py``; the project's is
``docs/performance.md``), and ``--note TEXT`` adds a sentence about the run to it. A benchmark that raises
prints its traceback and the others still run; the command then exits 1 and writes no page (a page is
always one whole run).
"""

import contextlib
import importlib
import pkgutil
import sys
import time
import traceback
from pathlib import Path

from benchmarks import report


#: benchmarks that take minutes: not in the default set, run them by name
BY_NAME_ONLY = ("batch", "fit", "photoreal", "photoreal_plot", "plot", "plot_labels", "synth", "view_plot")


def _options(argv: list[str]) -> tuple[list[str], dict[str, str]] | str:
    """The benchmark names and the ``--markdown``/``--note`` values of ``argv``, or an error line."""
    names, options = [], {}
    words = iter(argv)
    for word in words:
        if word in ("--markdown", "--note"):
            value = next(words, None)
            if value is None:
                return f"{word} needs a value"
            options[word[2:]] = value
        elif word.startswith("-"):
            return f"unknown option {word}; known: --markdown PAGE.md, --note TEXT"
        else:
            names.append(word)
    if "note" in options and "markdown" not in options:
        return "--note goes with --markdown"
    return names, options


def main(argv: list[str]) -> int:
    parsed = _options(argv)
    if isinstance(parsed, str):
        print(parsed)
        return 2
    argv, options = parsed
    here = Path(__file__).parent
    names = sorted(m.name[len("bench_"):] for m in pkgutil.iter_modules([str(here)])
                   if m.name.startswith("bench_"))
    chosen = argv or [name for name in names if name not in BY_NAME_ONLY]
    unknown = sorted(set(chosen) - set(names))
    if unknown:
        print(f"unknown benchmark(s): {', '.join(unknown)}; known: {', '.join(names)}")
        return 2
    outputs, failed = [], []
    for name in chosen:
        print(f"\n== {name} ==", flush=True)
        start = time.perf_counter()
        tee = report.captured()
        try:
            with contextlib.redirect_stdout(tee):
                importlib.import_module(f"benchmarks.bench_{name}").main()
        except Exception:  # the others still run; the traceback says where this one broke
            traceback.print_exc()
            failed.append(name)
            print(f"({name}: failed after {time.perf_counter() - start:.1f} s)", flush=True)
            continue
        seconds = time.perf_counter() - start
        outputs.append(report.BenchmarkOutput(name, tee.getvalue(), seconds))
        print(f"({name}: {seconds:.1f} s)", flush=True)
    if failed:
        print(f"failed: {', '.join(failed)}" + (f"; {options['markdown']} not written" if "markdown" in options
                                                 else ""))
        return 1
    if "markdown" in options:
        report.write_page(Path(options["markdown"]), outputs, all_names=names, argv=["--markdown", options["markdown"], *argv],
                          note=options.get("note", ""))
        print(f"wrote {options['markdown']}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
