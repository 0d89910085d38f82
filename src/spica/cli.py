"""Command line of spica: ``spica grow | mesh | check | config``.

This is the only module that writes to the terminal. Exit codes (SPEC 4.1): 0 success,
1 failure while running, 2 bad input or usage, with one clear line and no traceback.
"""

from __future__ import annotations

import argparse
import sys
from typing import Sequence

from spica._version import __version__
from spica.errors import InputError, SpicaError

__all__ = ["main"]

QUALITIES = ("draft", "normal", "fine")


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
    return parser


def _run_mesh(args: argparse.Namespace) -> int:
    from spica.commands import mesh_command

    report = mesh_command(args.template, quality=args.quality, out=args.out, scale=args.scale,
                          lambda_file=args.lambda_file, eta_file=args.eta_file)
    _print(f"wrote {report.path} ({report.quality.n_vertices} vertices, "
           f"{report.quality.n_triangles} triangles)")
    if args.report:
        _print(report.quality.format())
    return 0


def _print(text: str) -> None:
    sys.stdout.write(text + "\n")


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
        sys.stderr.write(f"spica: error: {error}\n")
        return 2
    except SpicaError as error:
        sys.stderr.write(f"spica: failed: {error}\n")
        return 1
    except KeyboardInterrupt:
        sys.stderr.write("spica: interrupted\n")
        return 130
