"""Run the benchmarks and print their tables.

Every module ``benchmarks/bench_<name>.py`` defines ``main() -> None`` and prints its own
lines: timings, and ratios against the anchors of SPEC section 6 measured in the same run.
``python -m benchmarks surfaces ccd`` runs only those. The long ones in :data:`BY_NAME_ONLY`
run only when named.
"""

import importlib
import pkgutil
import sys
import time
from pathlib import Path


#: benchmarks that take minutes: not in the default set, run them by name
BY_NAME_ONLY = ("batch", "fit")


def main(argv: list[str]) -> int:
    here = Path(__file__).parent
    names = sorted(m.name[len("bench_"):] for m in pkgutil.iter_modules([str(here)])
                   if m.name.startswith("bench_"))
    chosen = argv or [name for name in names if name not in BY_NAME_ONLY]
    unknown = sorted(set(chosen) - set(names))
    if unknown:
        print(f"unknown benchmark(s): {', '.join(unknown)}; known: {', '.join(names)}")
        return 2
    for name in chosen:
        print(f"\n== {name} ==", flush=True)
        start = time.perf_counter()
        importlib.import_module(f"benchmarks.bench_{name}").main()
        print(f"({name}: {time.perf_counter() - start:.1f} s)", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
