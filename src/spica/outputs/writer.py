"""Every output of ``spica grow``, written all at once or not at all.

:func:`write_outputs` writes into a fresh hidden folder beside ``out_dir`` and only when
everything is written swaps it into place, so an interrupted or failed run leaves an earlier
``out_dir`` exactly as it was. It replaces only an empty folder or an earlier spica output
(a folder whose ``run.json`` says ``"generator": "spica"``), never anything else.

The pictures (``growth.png`` and the renders: matplotlib and VTK, their imports included, are
half of the writing time and need nothing the other files need) are drawn in a forked
process while this one writes the rest, where that is safe (Linux, the main thread of a
process that may have children; not a Dask worker). Every file is the same either way.
"""

from __future__ import annotations

import os
import shutil
import signal
import threading
import time
from dataclasses import dataclass, field
from os import PathLike
from pathlib import Path
from typing import Callable, Collection

from spica.atomic import swap_folder
from spica.beside import StepsInChild, can_fork
from spica.errors import SpicaError
from spica.outputs.folders import output_folder, staging_folder
from spica.outputs.gltf import DEFAULT_COLOUR_ENCODING, DEFAULT_KEYFRAMES, write_gltf
from spica.outputs.manifest import write_manifest
from spica.outputs.npz import write_ear_frames
from spica.outputs.obj import write_stage_meshes
from spica.outputs.plots import plot_growth
from spica.outputs.profile import write_maturity_profile
from spica.outputs.stages import stage_frames
from spica.outputs.traits import write_traits
from spica.run import EarRun

__all__ = ["write_outputs", "output_folder", "WrittenOutputs", "Progress", "STEPS"]

#: progress callback: (step name, fraction of all output work done, in [0, 1])
Progress = Callable[[str, float], None]

# rough relative cost of each step, for the progress fraction
_COST = {"ear_frames.npz": 3.0, "traits.csv": 0.1, "profile.csv": 0.2, "ear.glb": 2.0, "stages": 1.0,
         "growth.png": 1.0, "renders": 4.0, "ear.usdc": 4.0, "run.json": 0.1}
#: the steps ``write_outputs(only=...)`` can pick (run.json is always written)
STEPS = tuple(name for name in _COST if name != "run.json")
#: steps drawn beside the others, in a forked process (see the module notes)
BESIDE = ("growth.png", "renders")
#: test hook: a step's name here makes the writer stop its own process (SIGSTOP) once that step is
#: written, so that a test can kill a writer between two files (tests/test_batch_*.py)
STOP_AFTER_VARIABLE = "SPICA_TEST_STOP_AFTER"


@dataclass(frozen=True)
class WrittenOutputs:
    """What :func:`write_outputs` wrote.

    Attributes
    ----------
    folder : Path
        The output folder (absolute).
    files : tuple of str
        Every file, relative to ``folder``, sorted.
    timings : dict of str -> float
        Seconds spent on each step.
    """

    folder: Path
    files: tuple[str, ...]
    timings: dict[str, float] = field(default_factory=dict)


def write_outputs(run: EarRun, out_dir: str | PathLike, *, render: bool = True, usd: bool = False,
                  progress: Progress | None = None, n_keyframes: int | None = DEFAULT_KEYFRAMES,
                  colour_encoding: str = DEFAULT_COLOUR_ENCODING, compress: bool = True,
                  only: Collection[str] | None = None) -> WrittenOutputs:
    """Write every output file of a run into ``out_dir``, atomically.

    Writes ``ear_frames.npz``, ``traits.csv``, ``profile.csv``, ``ear.glb``, ``stages/<stage>.obj`` + ``.mtl``,
    ``growth.png``, ``renders/<stage>_<view>.png`` (with ``render``), ``ear.usdc`` (with
    ``usd``) and last ``run.json``, which lists the files and adds the writing times (``outputs``
    the wall time of all, ``outputs.<step>`` each step's own, the pictures' overlapping the rest).

    Parameters
    ----------
    run : EarRun
        The grown ear; ``metadata`` must hold what ``run.json`` needs
        (:data:`spica.outputs.manifest.REQUIRED_METADATA`).
    out_dir : str or PathLike
        Output folder; created with its parents. An existing one is replaced only if it is
        empty or an earlier spica output.
    render : bool, default: True
        Write the pyvista renders (the slowest step).
    usd : bool, default: False
        Write ``ear.usdc`` (needs ``usd-core``).
    progress : callable, optional
        ``progress(step, fraction)`` before each step and ``("done", 1.0)`` at the end.
    n_keyframes : int or None, default: 11
        Keyframes of ``ear.glb`` (None: every frame).
    colour_encoding : {"material", "vertex"}, default: "material"
        How ``ear.glb`` animates colours (see :mod:`spica.outputs.gltf`).
    compress : bool, default: True
        Deflate ``ear_frames.npz``.
    only : collection of str, optional
        Write only these steps (:data:`STEPS`: ``ear_frames.npz``, ``traits.csv``, ``profile.csv``, ``ear.glb``,
        ``stages``, ``growth.png``, ``renders``, ``ear.usdc``; the last two also need ``render``
        / ``usd``). ``run.json`` is always written. None: every step.

    Returns
    -------
    WrittenOutputs

    Raises
    ------
    InputError
        ``out_dir`` is a file, a folder that is not spica output, or cannot be written
        (the message names the folder).
    SpicaError
        Writing failed part way (disk full, ...); ``out_dir`` is unchanged.
    MissingDependencyError
        ``usd=True`` without ``usd-core``.
    """
    target = output_folder(out_dir)
    temporary = staging_folder(target)
    if usd:
        from spica.outputs.usd import usd_available, write_usd

        if not usd_available():
            shutil.rmtree(temporary, ignore_errors=True)
            from spica.errors import MissingDependencyError

            raise MissingDependencyError("USD output needs usd-core: pip install 'spica[usd]'")
    frames = stage_frames(run)
    steps: list[tuple[str, Callable[[Path], object]]] = [
        ("ear_frames.npz", lambda folder: write_ear_frames(run, folder / "ear_frames.npz", compress=compress)),
        ("traits.csv", lambda folder: write_traits(run.traits, folder / "traits.csv")),
        ("profile.csv", lambda folder: write_maturity_profile(run, folder / "profile.csv")),
        ("ear.glb", lambda folder: write_gltf(run, folder / "ear.glb", n_keyframes=n_keyframes,
                                                  colour_encoding=colour_encoding)),
        ("stages", lambda folder: write_stage_meshes(run, folder / "stages")),
        ("growth.png", lambda folder: plot_growth(run.traits, folder / "growth.png", stage_frames=frames)),
    ]
    if render:
        def renders(folder: Path) -> object:
            from spica.outputs.renders import render_outputs

            return render_outputs(run, folder / "renders")

        steps.append(("renders", renders))
    if usd:
        steps.append(("ear.usdc", lambda folder: write_usd(run, folder / "ear.usdc")))
    if only is not None:
        unknown = sorted(set(only) - set(STEPS))
        if unknown:
            shutil.rmtree(temporary, ignore_errors=True)
            raise ValueError(f"unknown output steps {unknown}, expected some of {', '.join(STEPS)}")
        steps = [(name, write) for name, write in steps if name in only]
    total = sum(_COST[name] for name, _ in steps) + _COST["run.json"]
    timings: dict[str, float] = {}
    done = 0.0
    step = "start"
    started = time.perf_counter()
    beside = None
    try:
        if can_fork():
            beside = StepsInChild([(name, write) for name, write in steps if name in BESIDE], temporary)
            steps = [(name, write) for name, write in steps if name not in BESIDE]
        for step, write in steps:
            if progress is not None:
                progress(step, done / total)
            start = time.perf_counter()
            write(temporary)
            timings[step] = time.perf_counter() - start
            done += _COST[step]
            if os.environ.get(STOP_AFTER_VARIABLE) == step and hasattr(signal, "SIGSTOP"):
                _stop_this_process()
        if beside is not None:  # the rest is written: what is left is the pictures' time
            for name in beside.names:
                if progress is not None:
                    progress(name, done / total)
                done += _COST[name] / 2
            step = " and ".join(beside.names)
            timings |= beside.wait()
            done += sum(_COST[name] for name in beside.names) / 2
        step = "run.json"
        if progress is not None:
            progress(step, done / total)
        files = sorted(path.relative_to(temporary).as_posix()
                       for path in temporary.rglob("*") if path.is_file()) + ["run.json"]
        write_manifest(run, temporary / "run.json", files=sorted(files),
                       extra_timings={"outputs": time.perf_counter() - started} | {
                           f"outputs.{name}": seconds for name, seconds in timings.items()})
        swap_folder(temporary, target)
    except OSError as error:
        _stop(beside)  # before the folder goes: the child writes into it
        shutil.rmtree(temporary, ignore_errors=True)
        raise SpicaError(f"writing {step} for {target} failed: {error}; "
                         f"the output folder is unchanged") from error
    except BaseException:
        _stop(beside)
        shutil.rmtree(temporary, ignore_errors=True)
        raise
    if progress is not None:
        progress("done", 1.0)
    return WrittenOutputs(folder=target, files=tuple(sorted(files)), timings=timings)


def _stop_this_process() -> None:
    """Stop this whole process (SIGSTOP) before the calling thread runs on: the test hook.

    The signal goes to the calling thread (``pthread_kill``), not to the process
    (``os.kill(os.getpid(), ...)``): Linux gives a signal sent to a process to a thread of its
    choosing, the main thread first, so a writer in a Dask worker's task thread went on writing
    files (traits.csv, even run.json) until the main thread was scheduled and stopped the others.
    Sent to itself, the calling thread stops on its way back from the call, and a stop signal
    stops every other thread of the process with it.
    """
    signal.pthread_kill(threading.get_ident(), signal.SIGSTOP)


def _stop(beside: "StepsInChild | None") -> None:
    if beside is not None:
        beside.stop()


