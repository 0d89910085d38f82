"""``growth.png``: the traits of a run over thermal time, with the stages as shaded bands.

Four panels share the thermal-time axis: spike length; grain length and width; grain
volume; counts of spikelets, florets and grains with the collisions resolved so far. Bands
run from one stage to the next (heading, anthesis, milk, dough, maturity) and are named at
the top. matplotlib's Agg canvas is used directly, so no global pyplot state is touched.
"""

from __future__ import annotations

from os import PathLike
from pathlib import Path
from typing import Mapping

import numpy as np

__all__ = ["plot_growth", "STAGE_BAND_COLOURS"]

#: band fill per stage, from green to straw
STAGE_BAND_COLOURS = {"heading": "#e3eedb", "anthesis": "#edf2d5", "milk": "#f3f1d4",
                      "dough": "#f5ead0", "maturity": "#f3e2c4"}


def plot_growth(traits: Mapping[str, np.ndarray], path: str | PathLike, *,
                stage_frames: Mapping[str, int] | None = None, dpi: int = 100) -> Path:
    """Draw ``growth.png``.

    Parameters
    ----------
    traits : mapping of str -> (T,) array
        The columns of ``traits.csv`` (see :data:`spica.run.TRAIT_COLUMNS`).
    path : str or PathLike
        The PNG to write.
    stage_frames : mapping of str -> int, optional
        Frame at which each stage starts; draws the bands.
    dpi : int, default: 100
        Resolution; the figure is 8 x 9.5 inches.

    Returns
    -------
    Path
        ``path``.
    """
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    path = Path(path)
    time = np.asarray(traits["thermal_time"], dtype=np.float64)
    # fixed margins: the constrained layout engine measured every label at each draw (a third of
    # the drawing time) to place what is the same four panels every time
    figure = Figure(figsize=(8.0, 9.5), dpi=dpi)
    figure.subplots_adjust(left=0.095, right=0.98, bottom=0.055, top=0.935, hspace=0.09)
    FigureCanvasAgg(figure)
    axes = figure.subplots(4, 1, sharex=True)
    series = [
        (axes[0], [("spike_length_mm", "spike", "#4a6b2a")], "spike length (mm)"),
        (axes[1], [("grain_length_mm", "length", "#8a5a1e"), ("grain_width_mm", "width", "#c79a3a")],
         "grain size (mm)"),
        (axes[2], [("grain_volume_mm3", "volume", "#a0522d")], "grain volume (mm\N{SUPERSCRIPT THREE})"),
        (axes[3], [("n_spikelets", "spikelets", "#4a6b2a"), ("n_florets", "florets", "#7f9f3f"),
                   ("n_grains", "grains", "#b8860b"), ("collisions_resolved", "collisions resolved", "#777777")],
         "count"),
    ]
    for axis, lines, label in series:
        for column, name, colour in lines:
            axis.plot(time, np.asarray(traits[column], dtype=np.float64), color=colour, lw=1.8, label=name)
        axis.set_ylabel(label)
        axis.grid(True, color="#dddddd", lw=0.6)
        axis.set_axisbelow(True)
        if len(lines) > 1:
            axis.legend(loc="best", frameon=False, fontsize=9)
    axes[-1].set_xlabel("thermal time after heading (\N{DEGREE SIGN}C d)")
    axes[0].set_xlim(time[0], time[-1] if time[-1] > time[0] else time[0] + 1.0)
    if stage_frames:
        ordered = sorted(stage_frames.items(), key=lambda item: item[1])
        starts = [time[frame] for _, frame in ordered] + [time[-1]]
        for (stage, _), start, stop in zip(ordered, starts[:-1], starts[1:]):
            for axis in axes:
                axis.axvspan(start, max(stop, start), color=STAGE_BAND_COLOURS.get(stage, "#eeeeee"),
                             lw=0, zorder=0)
                axis.axvline(start, color="#b0b0a0", lw=0.8, zorder=0.5)
            at_end = start >= time[-1]  # a stage reached on the last frame is named leftward
            axes[0].annotate(stage, xy=(start, 1.0), xycoords=("data", "axes fraction"),
                             xytext=(-3 if at_end else 3, 3), textcoords="offset points",
                             ha="right" if at_end else "left", fontsize=9, color="#404040")
    figure.suptitle("Growth of the ear from heading to maturity", fontsize=12)
    figure.savefig(path, format="png", metadata={"Software": None})
    return path
