"""Command line of spica: ``spica grow | plot | mesh | check | profile | batch | synth | fit | view | export | lsystem |
render | config``.

This is the only module that writes to the terminal. Exit codes: 0 success,
1 failure while running, 2 bad input or usage, with one clear line and no traceback.
"""

from __future__ import annotations

import argparse
import os
import sys
import threading
from typing import Sequence

from spica._version import __version__
from spica.errors import InputError, SpicaError
from spica.meshing.presets import QUALITIES

__all__ = ["main"]



class _Parser(argparse.ArgumentParser):
    """argparse that exits with code 2 and one line, as every bad input does."""

    def error(self, message: str):  # noqa: D102
        self.exit(2, f"{self.prog}: error: {message}\n")


def _build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="spica", description="Grow a 3D wheat ear from heading to maturity.")
    parser.add_argument("--version", action="version", version=f"spica {__version__}")
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    commands.required = True

    mesh = commands.add_parser(
        "mesh", help="re-polygonize one organ template and write it (OBJ or PLY)",
        description="Re-polygonize one organ template: a built-in name (floret, leaf, glume, awn) "
                    "or an L-Studio .s file.")
    mesh.add_argument("template", help="floret | leaf | glume | awn | path to a .s file")
    mesh.add_argument("--quality", choices=QUALITIES, default="normal")
    mesh.add_argument("--out", help="output mesh file (.obj or .ply); default <template>.obj")
    mesh.add_argument("--scale", type=float, default=None,
                      help="uniform scale applied to the written vertices (default: paper units)")
    mesh.add_argument("--lambda", dest="lambda_file", metavar="FILE.func",
                      help="row spacing lambda(s) as a graphically defined function (replaces the preset)")
    mesh.add_argument("--eta", dest="eta_file", metavar="FILE.func",
                      help="vertices per row eta(s) as a graphically defined function (replaces the preset)")
    mesh.add_argument("--report", action="store_true", help="print the mesh quality report")
    mesh.set_defaults(run=_run_mesh)

    grow = commands.add_parser(
        "grow", help="grow the ear from heading to maturity and write every output",
        description="Grow a wheat ear from heading to maturity. With no options: the built-in awned "
                    "ear, 100 frames, collisions on, outputs in spica-out/.")
    grow.add_argument("--config", metavar="FILE.toml", help="TOML configuration (see `spica config`)")
    grow.add_argument("--lsystem", metavar="FILE", help="L-system model (default: the built-in ear)")
    grow.add_argument("--weather", metavar="FILE.csv", help="daily weather: date,tmin,tmax (degrees C)")
    grow.add_argument("--seed", type=int, default=None, help="random seed (default 0)")
    grow.add_argument("--frames", type=int, default=None, help="frames from heading to maturity (default 100)")
    grow.add_argument("--quality", choices=QUALITIES, default=None, help="mesh density (default normal)")
    grow.add_argument("--out", default="spica-out", help="output folder (default spica-out)")
    grow.add_argument("--no-render", action="store_true", help="skip the PNG renders")
    grow.add_argument("--no-collisions", action="store_true", help="skip collision detection and resolution")
    grow.add_argument("--set", dest="parameters", action="append", default=[], metavar="NAME=VALUE",
                      help="override an L-system parameter, e.g. --set SPIKELETS=22 --set AWNED=0 (repeatable)")
    grow.set_defaults(run=_run_grow)

    check = commands.add_parser("check", help="report intersecting organs, and organs that cross themselves, in an "
                                              "ear_frames.npz",
                                description="Exit 0 when no two unattached organs intersect and no organ crosses "
                                            "itself at any frame, 1 when some do (listed by frame and organ).")
    check.add_argument("path", help="an ear_frames.npz written by spica grow")
    check.add_argument("--self", dest="self_test", action=argparse.BooleanOptionalAction, default=True,
                       help="also test each organ against itself (exact) and name those that cross themselves, by "
                            "frame (the default; --no-self tests pairs of organs only)")
    check.set_defaults(run=_run_check)

    profile = commands.add_parser(
        "profile", help="measure the enclosed cross-section profile of an ear or a spike mesh",
        description="Measure the enclosed cross-section profile as the micro-CT spikes of ct-profiles were "
                    "measured (PCA axis, 100 slices, enclosed areas): of an ear_frames.npz frame (florets, "
                    "glumes and rachis, the whole spike: awns are left out by type) or of a surface mesh in mm "
                    "(STL, PLY, OBJ; awns clipped by the CT rule). Prints length, "
                    "largest section, volume and peak position; writes one row per slice.")
    profile.add_argument("input", metavar="INPUT", help="an ear_frames.npz, or a .stl, .ply or .obj mesh")
    profile.add_argument("--frame", type=int, default=None, metavar="K",
                         help="frame of an npz (default: the last; negative counts from the end)")
    profile.add_argument("--out", default="profile.csv", metavar="FILE.csv",
                         help="slice table: slice,u,z_mm,area_mm2 (default profile.csv)")
    profile.add_argument("--compare", metavar="GENOTYPE", default=None,
                         help="print the figures beside those of this accession of the reference spikes "
                              "(mean ± sd over its ears, and the profile correlation), e.g. WATDE0354")
    profile.add_argument("--reference", metavar="NAME", default="watkins",
                         help="the reference spikes of --compare (default watkins, the one set shipped)")
    profile.set_defaults(run=_run_profile)

    batch = commands.add_parser(
        "batch", help="run a design of experiments (many ears, or plots) on Dask, locally or on a cluster",
        description="Run every run of a design: a CSV (one row per run: name, seed, L-system parameters, "
                    "dotted config keys) or a TOML [sample] (sobol, lhs, grid). Outputs in DIR/runs/<name>/, "
                    "DIR/traits.parquet, DIR/summary.csv, DIR/batch.json. A design with a plot_config column "
                    "sweeps plots instead (its columns are plot keys such as plants.density; each run writes "
                    "what spica plot writes). Rerunning resumes. "
                    "Exit 0 when every run succeeds, 1 when some fail.")
    batch.add_argument("design", metavar="DESIGN", help="design file (.csv or .toml)")
    batch.add_argument("--out", required=True, metavar="DIR", help="batch folder (new, empty, or a batch to resume)")
    batch.add_argument("--scheduler", metavar="ADDRESS",
                       help="a running Dask scheduler, e.g. tcp://host:8786 (default: a local cluster)")
    batch.add_argument("--workers", type=int, default=None, metavar="N",
                       help="local worker processes (default: the cores); with --scheduler, wait for N workers")
    batch.add_argument("--frames", type=int, default=None, help="frames of every run (default 100)")
    batch.add_argument("--quality", choices=QUALITIES, default=None, help="mesh density (default normal)")
    batch.add_argument("--no-render", action="store_true", help="skip the PNG renders")
    batch.add_argument("--outputs", metavar="LIST", default=None,
                       help="write only these outputs per run: npz,traits,glb,stages,growth,renders,usd "
                            "(traits and run.json always)")
    batch.set_defaults(run=_run_batch)

    synth = commands.add_parser(
        "synth", help="a labelled image dataset of plots sampled by a design (cameras, light, soil), on Dask",
        description="Sample plots, cameras, light and soil with a design (a TOML [sample] like spica batch's, or "
                    "a CSV), grow each distinct plot once, render every image with its labels on Dask and gather "
                    "DIR/coco.json, DIR/yolo/, DIR/gwhd*.csv, DIR/contact_sheet.png and DIR/dataset.json. "
                    "Rerunning resumes. Exit 0 when every image is rendered, 1 when some fail.")
    synth.add_argument("design", metavar="DESIGN", help="design file (.toml or .csv)")
    synth.add_argument("--out", required=True, metavar="DIR", help="dataset folder (new, empty, or one to resume)")
    synth.add_argument("--scheduler", metavar="ADDRESS",
                       help="a running Dask scheduler, e.g. tcp://host:8786 (default: a local cluster)")
    synth.add_argument("--workers", type=int, default=None, metavar="N",
                       help="local worker processes (default: the cores); with --scheduler, wait for N workers")
    synth.add_argument("--frames", type=int, default=20, help="frames of every plot (default 20)")
    synth.add_argument("--quality", choices=QUALITIES, default="draft", help="mesh density (default draft)")
    synth.add_argument("--size", default="1024x1024", metavar="WxH", help="image size (default 1024x1024)")
    synth.add_argument("--split", default="0.8,0.1,0.1", metavar="TRAIN,VAL,TEST",
                       help="fractions of the images in each split (default 0.8,0.1,0.1)")
    synth.add_argument("--split-seed", type=int, default=0, metavar="N", help="seed of the split (default 0)")
    synth.add_argument("--border-rule", type=float, default=0.3, metavar="F",
                       help="GWHD rule: keep a head cut by the border when this fraction is inside (default 0.3)")
    synth.set_defaults(run=_run_synth)

    view = commands.add_parser(
        "view", help="open a run, a plot or a dataset in the browser: time slider, organ picking, traits, labels",
        description="Serve a run, a plot or a `spica synth` dataset (or every run of a `spica batch` folder) as a "
                    "local web page on 127.0.0.1 and open it in the default browser. Read-only; stop with Ctrl-C.")
    view.add_argument("run_dir", nargs="?", default="spica-out", metavar="RUN_DIR",
                      help="output of spica grow, spica plot, spica synth or spica batch (default spica-out)")
    view.add_argument("--port", type=int, default=8765, help="port (default 8765; 0 picks a free one)")
    view.add_argument("--host", default="127.0.0.1", help="address to listen on (default 127.0.0.1)")
    view.add_argument("--no-browser", action="store_true", help="only print the URL")
    view.set_defaults(run=_run_view)

    export = commands.add_parser(
        "export", help="write a run for other tools: a Blender scene (--blend)",
        description="Write a Blender scene of a run: the growth as shape keys, the stage colours as animated "
                    "materials, the run's frame range and rate, a camera and a sun. Needs Blender's Python "
                    "(PyPI bpy, numpy<2, so usually its own venv: --blender-python) or blender on PATH.")
    export.add_argument("run_dir", nargs="?", default="spica-out", metavar="RUN_DIR",
                        help="output of spica grow (default spica-out)")
    export.add_argument("--blend", required=True, metavar="FILE.blend", help="the Blender file to write")
    export.add_argument("--blender-python", metavar="PYTHON",
                        help="a Python where `import bpy` works (default: $SPICA_BLENDER_PYTHON, this Python, "
                             "or blender on PATH)")
    export.set_defaults(run=_run_export)

    fit = commands.add_parser(
        "fit", help="calibrate the ear's parameters to a measured spike (CT profiles or a mesh)",
        description="Fit the free L-system parameters with CMA-ES (evaluations on Dask) so that the mature ear "
                    "reproduces a measured spike: a CSV of CT profiles (the ct-profiles format; the mean of the "
                    "rows of --genotype), an accession of the reference spikes shipped with spica (--reference "
                    "watkins --genotype NAME) or a surface mesh (STL, PLY, OBJ). Writes DIR/fitted.toml, fit.json, "
                    "fit.png and fitted-run/ (one full spica grow of the best parameters).")
    fit.add_argument("target", metavar="TARGET", nargs="?", default=None,
                     help="profile table (.csv) or spike mesh (.stl, .ply, .obj); or give --reference")
    fit.add_argument("--reference", metavar="NAME", default=None,
                     help="fit to reference spikes shipped with spica instead of a file: watkins (with --genotype)")
    fit.add_argument("--out", required=True, metavar="DIR", help="output folder (new, empty, or an earlier fit)")
    fit.add_argument("--genotype", metavar="NAME", help="fit the mean of the rows of this genotype")
    fit.add_argument("--budget", type=int, default=None, metavar="N", help="evaluations (default 600)")
    fit.add_argument("--workers", type=int, default=None, metavar="N",
                     help="local worker processes (default: the cores); with --scheduler, wait for N workers")
    fit.add_argument("--scheduler", metavar="ADDRESS",
                     help="a running Dask scheduler, e.g. tcp://host:8786 (default: a local cluster)")
    fit.add_argument("--parameters", metavar="A,B=LOW:HIGH,...",
                     help="free parameters instead of the default set; bounds as NAME=LOW:HIGH")
    fit.add_argument("--seed", type=int, default=0, help="seed of the search and of every ear (default 0)")
    fit.add_argument("--spikelets", type=int, default=None, metavar="N", help="known spikelet count (joins the objective)")
    fit.add_argument("--grains", type=int, default=None, metavar="N", help="known grain count (joins the objective)")
    fit.set_defaults(run=_run_fit)

    lsystem = commands.add_parser(
        "lsystem", help="run any L-system model file and write its geometry (OBJ, GLB) or module string",
        description="Derive an L-system model (spica's language: cpfg / L-Py style rules, see docs/lsystems.md) "
                    "and write what its turtle draws as a mesh (.obj in mm, or .glb in metres +Y up), or with "
                    "--string the derived module string.")
    lsystem.add_argument("model", metavar="MODEL", help="the model file")
    lsystem.add_argument("--steps", type=int, default=None, metavar="N",
                         help="derivation steps (default: the model's derivation length)")
    lsystem.add_argument("--out", default=None, metavar="FILE",
                         help="FILE.obj or FILE.glb (default MODEL.obj); with --string, a text file "
                              "(default: print the string)")
    lsystem.add_argument("--string", action="store_true", help="write the derived module string, not geometry")
    lsystem.add_argument("--seed", type=int, default=0, help="seed of stochastic rules (default 0)")
    lsystem.add_argument("--set", dest="parameters", action="append", default=[], metavar="NAME=VALUE",
                         help="override an extern parameter of the model (repeatable)")
    lsystem.set_defaults(run=_run_lsystem)

    render = commands.add_parser(
        "render",
        help="synthetic camera images of a grown ear or a plot, with exact labels (masks, boxes, COCO, YOLO)",
        description="Render frames of a `spica grow` or `spica plot` folder with a pinhole camera (a preset or a "
                    "JSON/TOML "
                    "file): DIR/<frame>/rgb.png, with --labels the id, semantic, depth and normal maps and "
                    "coco.json, yolo/, gwhd.csv; always DIR/cameras.json (K, world_to_camera, size, metres).")
    render.add_argument("input", metavar="INPUT",
                        help="a spica grow folder (or its ear_frames.npz), or a spica plot folder")
    render.add_argument("--out", required=True, metavar="DIR", help="output folder")
    render.add_argument("--camera", default="gwhd", metavar="PRESET|FILE",
                        help="gwhd, uav, oblique, side, closeup, or a .json/.toml camera (default gwhd)")
    shown = render.add_mutually_exclusive_group()
    shown.add_argument("--frame", type=int, default=None, metavar="K",
                       help="the frame shown (default: the last; negative counts from the end)")
    shown.add_argument("--stages", action="store_true", help="one image per stage the run reaches")
    render.add_argument("--size", default=None, metavar="WxH", help="image size in pixels (default 1024x1024)")
    render.add_argument("--labels", action="store_true", help="write the label maps and annotations too")
    render.add_argument("--seed", type=int, default=None, metavar="N",
                        help="randomise the preset camera with this seed (default: the nominal preset)")
    render.add_argument("--border-rule", type=float, default=0.3, metavar="F",
                        help="keep a head cut by the border when this fraction of it is inside (default 0.3, GWHD)")
    render.add_argument("--engine", default="preview", choices=("preview", "photoreal"),
                        help="preview: spica's own shading (default); photoreal: Mitsuba 3 path tracing on the CPU "
                             "(pip install 'spica[render]')")
    render.add_argument("--samples", type=int, default=None, metavar="N",
                        help="photoreal samples per pixel (default 64; 8 with --draft)")
    render.add_argument("--draft", action="store_true", help="fast check: few samples, 256x256 unless --size")
    render.add_argument("--sun-elevation", type=float, default=None, metavar="DEG",
                        help="sun elevation in degrees (default 55, 60 for closeup)")
    render.add_argument("--sun-azimuth", type=float, default=None, metavar="DEG",
                        help="sun azimuth in degrees, counter-clockwise from world +x (default 135, -60 for closeup)")
    render.add_argument("--overcast", action="store_true", help="an overcast sky (CIE standard overcast), no sun")
    render.add_argument("--variant", default="auto", choices=("auto", "scalar_rgb", "llvm_ad_rgb"),
                        help="Mitsuba variant (default auto: llvm_ad_rgb where it runs, else scalar_rgb)")
    render.set_defaults(run=_run_render)

    plot = commands.add_parser(
        "plot", help="grow a field plot: plants, tillers, culms and ears, nothing through anything",
        description="Grow a plot of wheat (see `spica config --plot`): its distinct ears grown once on Dask, every "
                    "culm an instance turned clear of the others; writes plot.json, plot_traits.parquet, "
                    "plot_frames.npz, stages/<stage>.obj, plot.glb, renders/ and run.json.")
    plot.add_argument("--config", metavar="PLOT.toml", help="plot configuration (see `spica config --plot`)")
    plot.add_argument("--set", dest="settings", action="append", default=[], metavar="KEY=VALUE",
                      help="set a dotted plot key, e.g. plot.width=0.5 (repeatable)")
    plot.add_argument("--out", default="spica-plot", help="output folder (default spica-plot)")
    plot.add_argument("--frames", type=int, default=None, help="frames from heading to maturity (default 100)")
    plot.add_argument("--quality", choices=QUALITIES, default=None, help="mesh density (default normal)")
    plot.add_argument("--seed", type=int, default=None, help="seed of the stand (default plot.seed)")
    plot.add_argument("--scheduler", metavar="ADDRESS", help="a running Dask scheduler (default: a local cluster)")
    plot.add_argument("--workers", type=int, default=None, help="local worker processes, or workers to wait for")
    plot.add_argument("--no-render", action="store_true", help="skip the PNG renders")
    plot.set_defaults(run=_run_plot)

    config = commands.add_parser("config", help="print the full default configuration (TOML)")
    config.add_argument("--plot", action="store_true", help="print the full default plot configuration instead")
    config.add_argument("--plot-config", metavar="PLOT.toml", help="with --plot: check this plot configuration and print it resolved")
    config.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="with --plot: set a dotted plot key, e.g. plot.width=0.5 (repeatable)")
    config.set_defaults(run=_run_config)
    return parser


def _run_grow(args: argparse.Namespace) -> int:
    import time

    from rich.console import Console
    from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

    from spica.commands.grow import grow_command

    console = Console(stderr=True)
    start = time.perf_counter()
    progress = Progress(TextColumn("{task.description:<12}"), BarColumn(), TextColumn("{task.percentage:>3.0f}%"),
                        TimeElapsedColumn(), console=console, transient=not console.is_terminal)
    tasks: dict[str, int] = {}

    def report(stage: str, fraction: float) -> None:
        if not tasks:  # shown from the first report on: its refresh thread, started before, would keep
            progress.start()  # grow_command from computing stages 1-4 in a forked process
        if stage not in tasks:
            tasks[stage] = progress.add_task(stage, total=1.0)
        progress.update(tasks[stage], completed=min(max(fraction, 0.0), 1.0))

    try:
        result = grow_command(config=args.config, lsystem=args.lsystem, weather=args.weather, seed=args.seed,
                              frames=args.frames, quality=args.quality, out=args.out, render=not args.no_render,
                              collisions=not args.no_collisions, parameters=_parameters(args.parameters),
                              progress=report)
    finally:
        progress.stop()
    _print(f"wrote {result.out} ({result.n_frames} frames, {result.n_organs} organs, "
           f"{result.n_faces} triangles) in {time.perf_counter() - start:.1f} s")
    return 0


def _run_plot(args: argparse.Namespace) -> int:
    import time

    from spica.commands.plot import plot_command

    start = time.perf_counter()
    result = plot_command(config=args.config, settings=tuple(args.settings), out=args.out, frames=args.frames,
                          quality=args.quality, seed=args.seed, scheduler=args.scheduler, workers=args.workers,
                          render=not args.no_render)
    placement = result.placement
    _print(f"wrote {result.out} ({result.n_plants} plants, {result.n_culms} culms, {result.n_distinct_ears} distinct "
           f"ears, {result.n_frames} frames; {placement.get('culms_turned', 0)} culms and "
           f"{placement.get('blades_turned', 0)} leaves turned, {placement.get('blades_shed', 0)} blades shed where "
           f"they would meet another culm, {placement.get('blades_dropped', 0)} blades and "
           f"{placement.get('flag_leaves_dropped', 0)} flag leaves dropped, "
           f"{placement.get('tillers_crowded_out', 0)} tillers and {placement.get('main_stems_crowded_out', 0)} main "
           f"stems crowded out) in {time.perf_counter() - start:.1f} s")
    return 0


def _parameters(items: list[str]) -> dict[str, float]:
    values = {}
    for item in items:
        name, sep, value = item.partition("=")
        try:
            if not sep or not name.strip():
                raise ValueError
            values[name.strip()] = float(value)
        except ValueError:
            raise InputError(f"expected NAME=NUMBER, got '{item}'", parameter="--set") from None
    return values


def _run_batch(args: argparse.Namespace) -> int:
    import contextlib
    import time

    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, \
        TimeRemainingColumn

    from spica.batch.batch import run_design

    console = Console(stderr=True)
    start = time.perf_counter()
    final = {}
    progress = Progress(TextColumn("runs"), BarColumn(), MofNCompleteColumn(), TextColumn("{task.fields[counts]}"),
                        TimeElapsedColumn(), TextColumn("ETA"), TimeRemainingColumn(), console=console,
                        transient=not console.is_terminal)
    with contextlib.ExitStack() as stack:
        def report(state) -> None:
            if "bar" not in final:  # the first report comes after the design is checked
                stack.enter_context(progress)
                final["bar"] = progress.add_task("runs", total=None, counts="")
            bar = final["bar"]
            cluster = state.cluster or {}
            if cluster.get("dashboard") and "dashboard" not in final:
                final["dashboard"] = cluster["dashboard"]
                progress.console.print(f"dashboard: {cluster['dashboard']}")
            final["state"] = state
            # resumed runs are not work: the ETA counts only the runs computed now
            progress.update(bar, total=state.total - state.resumed,
                            completed=state.done - state.resumed + state.failed,
                            counts=f"{state.done} done, {state.failed} failed, {state.running} running"
                                   + (f" ({state.resumed} resumed)" if state.resumed else ""))

        summary = run_design(args.design, args.out, scheduler=args.scheduler, workers=args.workers,
                             frames=args.frames, quality=args.quality, render=not args.no_render,
                             outputs=args.outputs, progress=report)
    rows = summary.select(["name", "status", "error"]).to_pylist()
    failed = [row for row in rows if row["status"] != "ok"]
    for row in failed:
        sys.stderr.write(f"spica: run {row['name']} failed: {row['error']}\n")
    resumed = final["state"].resumed if "state" in final else 0
    _print(f"wrote {args.out}: {len(rows) - len(failed)} of {len(rows)} runs ok"
           + (f" ({resumed} resumed)" if resumed else "") + (f", {len(failed)} failed" if failed else "")
           + f" in {time.perf_counter() - start:.1f} s")
    return 1 if failed else 0


def _run_fit(args: argparse.Namespace) -> int:
    import time

    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from spica.commands.fit import fit_command
    from spica.fit.search import DEFAULT_BUDGET

    console = Console(stderr=True)
    start = time.perf_counter()
    budget = DEFAULT_BUDGET if args.budget is None else args.budget
    # started with the first evaluation, so that bad input gets its one line and nothing else
    progress = Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(),
                        TextColumn("best loss {task.fields[best]}"), TimeElapsedColumn(), console=console,
                        transient=not console.is_terminal)
    bar = progress.add_task("evaluations", total=budget, best="-")

    def report(done: int, total: int, best: float) -> None:
        progress.start()
        progress.update(bar, completed=done, total=total, best=f"{best:.4g}")

    def cluster(description: dict) -> None:
        if description.get("dashboard"):
            console.print(f"dashboard: {description['dashboard']}")

    def step(name: str) -> None:
        progress.update(bar, description=name)

    try:
        result = fit_command(args.target, out=args.out, reference=args.reference, genotype=args.genotype,
                             budget=budget, workers=args.workers, scheduler=args.scheduler,
                             parameters=args.parameters, seed=args.seed, spikelets=args.spikelets, grains=args.grains,
                             progress=report, step=step, cluster=cluster)
    finally:
        if progress.live.is_started:
            progress.stop()
    best, check = result.fitted, result.check
    _print(f"wrote {result.out}: loss {best.loss:.4g} (start {result.result.start.loss:.4g}) after "
           f"{len(result.result.evaluations)} evaluations; full run: loss {check.loss:.4g}, "
           f"profile correlation {check.correlation:.3f} in {time.perf_counter() - start:.1f} s")
    for outside in (c for c in check.morphology if not c.within):
        _print(f"note: the fitted ear's {outside.describe()}: the target does not pin it; bound the parameters "
               f"that move it with --parameters (docs/guide/fit.md, What the fit cannot see)")
    if not check.intersection_free:
        sys.stderr.write(f"spica: failed: the fitted run has intersecting organs ({result.out}/fitted-run)\n")
        return 1
    return 0


def _run_check(args: argparse.Namespace) -> int:
    from spica.commands.check import check_frames

    report = check_frames(args.path, self_test=args.self_test)
    _print(report.format())
    return 0 if report.ok else 1


def _run_profile(args: argparse.Namespace) -> int:
    from spica.commands.profile import profile_command

    report = profile_command(args.input, out=args.out, frame=args.frame, compare=args.compare,
                             reference=args.reference)
    profile = report.profile
    _print(f"length {profile.length_mm:.1f} mm (slices over {profile.slice_span_mm:.1f} mm)"
           f"{', awns clipped' if profile.clipped else ''}")
    _print(f"largest section {profile.max_section_mm2:.1f} mm² (largest bin {profile.bin_max_mm2:.1f} mm²)")
    _print(f"volume {profile.volume_mm3:.0f} mm³")
    _print(f"peak at {profile.peak_pos:.3f} of the length")
    _print(f"wrote {report.out} ({len(profile.z_mm)} slices)")
    if report.comparison is not None:
        for line in report.comparison.lines():
            _print(line)
    return 0


def _run_view(args: argparse.Namespace) -> int:
    import signal
    import webbrowser

    from spica.view import open_server

    server = open_server(args.run_dir, host=args.host, port=args.port)

    def stop(signum, frame):
        raise KeyboardInterrupt

    # SIGINT is set here too: a command started in the background of a non-interactive shell
    # (`make test &` in a script) inherits SIGINT ignored, and Python then leaves it ignored, so
    # Ctrl-C would not stop the server. Requests are served by daemon threads, which never hold
    # the stop up; the browser is opened from one too (a console browser would block this thread).
    previous = {number: signal.signal(number, stop) for number in (signal.SIGINT, signal.SIGTERM)}
    try:
        _print(f"spica view: serving {server.runs.folder} at {server.url} (Ctrl-C stops)")
        sys.stdout.flush()
        if not args.no_browser:
            threading.Thread(target=webbrowser.open, args=(server.url,), name="spica-view-browser",
                             daemon=True).start()
        server.serve_forever()
    except KeyboardInterrupt:
        _print("spica view: stopped")
    finally:
        for number, handler in previous.items():
            signal.signal(number, handler)
        server.server_close()
    return 0


def _run_export(args: argparse.Namespace) -> int:
    from spica.commands.export import export_blend

    path = export_blend(args.run_dir, args.blend, python=args.blender_python)
    _print(f"wrote {path}")
    return 0


def _run_lsystem(args: argparse.Namespace) -> int:
    from spica.commands.lsystem import lsystem_command

    report = lsystem_command(args.model, steps=args.steps, out=args.out, string=args.string, seed=args.seed,
                             parameters=_parameters(args.parameters))
    if report.text is not None:
        sys.stdout.write(report.text)
    elif report.n_faces:
        _print(f"wrote {report.path} ({report.n_modules} modules after {report.steps} steps, "
               f"{report.n_vertices} vertices, {report.n_faces} triangles)")
    else:
        _print(f"wrote {report.path} ({report.n_modules} modules after {report.steps} steps)")
    return 0


def _run_render(args: argparse.Namespace) -> int:
    from spica.commands.render import parse_size, render_command

    report = render_command(args.input, args.out, camera=args.camera, frame=args.frame, stages=args.stages,
                            size=parse_size(args.size), labels=args.labels, seed=args.seed,
                            border_rule=args.border_rule, engine=args.engine, samples=args.samples, draft=args.draft,
                            sun_elevation=args.sun_elevation, sun_azimuth=args.sun_azimuth, overcast=args.overcast,
                            variant=args.variant)
    for name, seconds in zip(report.images, report.seconds):
        _print(f"{name}: {seconds:.1f} s")
    _print(f"wrote {report.out}: {len(report.images)} image{'s' if len(report.images) != 1 else ''}"
           + (" with labels" if report.labels else "")
           + (f" ({report.engine}, Mitsuba {report.variant})" if report.variant else f" ({report.engine})"))
    return 0


def _run_synth(args: argparse.Namespace) -> int:
    from rich.console import Console
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn

    from spica.commands.render import parse_size
    from spica.commands.synth import parse_split, synth_command

    console = Console(stderr=True)
    size, split = parse_size(args.size), parse_split(args.split)
    bars: dict[str, int] = {}
    with Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                  console=console, transient=not console.is_terminal) as progress:
        def report(stage: str, done: int, total: int) -> None:
            if stage not in bars:
                bars[stage] = progress.add_task(stage, total=max(total, 1))
            progress.update(bars[stage], completed=done, total=max(total, 1))

        result = synth_command(args.design, args.out, scheduler=args.scheduler, workers=args.workers,
                               frames=args.frames, quality=args.quality, size=size, split=split,
                               split_seed=args.split_seed, border_rule=args.border_rule, progress=report)
    for line in result.failed:
        sys.stderr.write(f"spica: {line}\n")
    _print(f"wrote {result.out}: {result.images} images ({result.rendered} rendered, {result.resumed} kept), "
           f"{result.plots_grown} plot{'s' if result.plots_grown != 1 else ''} grown"
           + (f", {len(result.failed)} failed" if result.failed else "")
           + (f"; {sum(result.seconds) / len(result.seconds):.1f} s per image on a worker" if result.seconds else ""))
    return 1 if result.failed else 0


def _run_config(args: argparse.Namespace) -> int:
    from spica.commands.config import config_text

    sys.stdout.write(config_text(plot=args.plot, plot_config=args.plot_config, settings=args.set or ()))
    return 0


def _run_mesh(args: argparse.Namespace) -> int:
    from spica.commands.mesh import mesh_command

    report = mesh_command(args.template, quality=args.quality, out=args.out, scale=args.scale,
                          lambda_file=args.lambda_file, eta_file=args.eta_file)
    _print(f"wrote {report.path} ({report.quality.n_vertices} vertices, "
           f"{report.quality.n_triangles} triangles)")
    if args.report:
        _print(report.quality.format())
    return 0


def _print(text: str) -> None:
    sys.stdout.write(text + "\n")


def console() -> int:
    """The ``spica`` executable: :func:`main` on ``sys.argv``."""
    return main()


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line; returns the exit code."""
    parser = _build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exit_:
        return int(exit_.code or 0)
    try:
        return args.run(args)
    except InputError as error:
        # one line that says it all; a terminal also gets the source excerpt with its caret
        first, *excerpt = str(error).splitlines() or [""]
        sys.stderr.write(f"spica: error: {first}\n")
        if excerpt and sys.stderr.isatty():
            sys.stderr.write("\n".join(excerpt) + "\n")
        return 2
    except SpicaError as error:
        sys.stderr.write(f"spica: failed: {error}\n")
        return 1
    except KeyboardInterrupt:
        sys.stderr.write("spica: interrupted\n")
        return 130
    except BrokenPipeError:
        # the reader of our output went away (``spica profile x | head``): the work is done and
        # written; stop quietly, as command-line tools do
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 141
