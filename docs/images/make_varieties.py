"""Compose docs/images/varieties.png: the maturity renders of the default, lax and dense ears side by side.

    spica grow --out runs/default
    spica grow --config examples/lax.toml --out runs/lax
    spica grow --config examples/dense.toml --out runs/dense
    python docs/images/make_varieties.py runs/default runs/lax runs/dense

Each panel is the run's own ``renders/maturity_side.png`` (the face view: spikelets left and right
of the rachis), titled with its config and its measured profile figures (``profile.csv``).
"""

import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from PIL import Image  # noqa: E402

TITLES = ("default (spica grow)", "examples/lax.toml (WATDE0354)", "examples/dense.toml (WATDE0323)")


def _largest_section(run: Path) -> float:
    with (run / "profile.csv").open(newline="") as handle:
        return max(float(row["area_mm2"]) for row in csv.DictReader(handle))


def main(runs: list[str], out: str = "docs/images/varieties.png") -> None:
    fig, axes = plt.subplots(1, len(runs), figsize=(4.2 * len(runs), 5.6))
    for ax, run, title in zip(np.atleast_1d(axes), map(Path, runs), TITLES):
        ax.imshow(Image.open(run / "renders" / "maturity_side.png"))
        ax.set_title(f"{title}\nlargest section {_largest_section(run):.0f} mm² (own scale bar)", fontsize=10)
        ax.axis("off")
    fig.subplots_adjust(left=0.01, right=0.99, bottom=0.01, top=0.9, wspace=0.03)
    fig.savefig(out, dpi=90)


if __name__ == "__main__":
    main(sys.argv[1:])
