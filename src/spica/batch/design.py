"""A design of experiments: the runs of ``spica batch``, read from a CSV or sampled from a TOML.

CSV: one row per run. Columns: ``name`` (optional; default ``run-<row>``, rows counted from 1),
``seed``, any L-system ``extern`` parameter (``SPIKELETS``) and any dotted configuration key
(``development.base_temperature``, ``weather.temperature``, ``collisions.enabled``). Cells are
whole numbers, numbers, ``true``/``false`` or text; an empty cell keeps the default.

TOML::

    [sample]
    method = "sobol"          # "sobol" | "lhs" | "grid"
    n = 8                     # runs (sobol, lhs) or levels per parameter (grid: n ** d runs)
    seed = 1                  # seed of the sampler

    [sample.parameters]       # [low, high]; two whole numbers give a whole-number parameter
    SPIKELETS = [16, 24]
    development.base_temperature = [0.0, 4.0]

    [fixed]                   # optional: one value for every run (a number, true/false or text)
    AWNED = 0

Sobol and LHS points are scrambled with ``seed`` (scipy.stats.qmc); an integer range
``[a, b]`` maps each point to one of the b - a + 1 whole numbers with equal probability; grid
levels are evenly spaced from low to high, both included. Runs are named ``run-1`` ... ``run-n``.

A design with a ``plot_config`` column (a CSV column, or ``plot_config = "plot.toml"`` in ``[fixed]``)
runs plots, and its other columns are keys of the plot configuration (``plants.density``): see
:mod:`spica.batch.plots`, which says why the plot file is a column.

Reading checks only the file's form (shape, names, numbers). :func:`spica.batch.runs.plan_runs`
(ears) and :func:`spica.batch.plots.plan_plot_runs` (plots) check every value against the
configuration and the model before any run starts.
"""

from __future__ import annotations

import csv
import io
import itertools
import math
import re
import warnings
from dataclasses import dataclass, field
from os import PathLike
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

import numpy as np

from spica.config import parse_toml
from spica.errors import InputError, did_you_mean

__all__ = ["Design", "DesignRun", "read_design", "design_from_rows", "sample_design", "SAMPLE_METHODS",
           "NAME_PATTERN"]

SAMPLE_METHODS = ("sobol", "lhs", "grid")
#: run names become folder names: letters, digits, '.', '_' and '-', not starting with '.'
NAME_PATTERN = re.compile(r"[A-Za-z0-9][A-Za-z0-9._-]{0,99}")
_INTEGER = re.compile(r"[+-]?\d+")


@dataclass(frozen=True)
class DesignRun:
    """One run of a design.

    Attributes
    ----------
    name : str
        Unique; the run's folder under ``DIR/runs/``.
    values : dict of str -> int, float or str
        Design column -> value, only the columns this run sets.
    line : int or None
        Line of the design file the run comes from (the CSV row, or the TOML range it was
        sampled from is found by column), for error messages.
    """

    name: str
    values: Mapping[str, Any]
    line: int | None = None


@dataclass(frozen=True)
class Design:
    """The runs of a batch and where they came from.

    Attributes
    ----------
    runs : tuple of DesignRun
        In design order.
    columns : tuple of str
        Every design column (parameters, not ``name``), in file order.
    path : str or None
        The design file.
    kind : {"csv", "toml", "rows"}
    sample : dict or None
        For a TOML design: method, n, seed, parameter ranges and fixed values (JSON-able).
    lines : dict of str -> int
        The line naming each column: the CSV header, or the TOML range or fixed value.
    """

    runs: tuple[DesignRun, ...]
    columns: tuple[str, ...]
    path: str | None = None
    kind: str = "rows"
    sample: Mapping[str, Any] | None = None
    lines: Mapping[str, int] = field(default_factory=dict)

    def line_of(self, run: DesignRun | None, column: str | None) -> int | None:
        """The file line to name in an error about ``column`` of ``run`` (``run`` None: the column itself)."""
        if self.kind == "toml" or run is None:
            return self.lines.get(column) if column else None
        return run.line


def _cell(text: str) -> int | float | str | None:
    """A CSV cell: empty -> None, true/false -> bool, whole number -> int, number -> float, else the text."""
    text = text.strip()
    if not text:
        return None
    if text.lower() in ("true", "false"):
        return text.lower() == "true"
    if _INTEGER.fullmatch(text):
        return int(text)
    try:
        value = float(text)
    except ValueError:
        return text
    return value


def _check_name(name: str, *, path, line) -> None:
    if not NAME_PATTERN.fullmatch(name):
        raise InputError(f"expected a run name of letters, digits, '.', '_' or '-' (at most 100, not "
                         f"starting with '.'), got {name!r}", path=path, line=line, parameter="name")


def _check_numbers(values: Mapping[str, Any], *, path, line) -> None:
    for column, value in values.items():
        if isinstance(value, float) and not math.isfinite(value):
            raise InputError(f"expected a finite number, got {value!r}", path=path, line=line, parameter=column)


def design_from_rows(rows: Iterable[Mapping[str, Any]], *, path: str | PathLike | None = None) -> Design:
    """A design from mappings (one per run), as a notebook would give it.

    A ``name`` key names the run (default ``run-<i>``, from 1); ``None`` values are unset.

    Raises
    ------
    InputError
        No runs, a bad or duplicate name, a value that is not a number or text.
    """
    runs: list[DesignRun] = []
    columns: dict[str, None] = {}
    first_line: dict[str, int] = {}
    for number, row in enumerate(rows, start=1):
        row = dict(row)
        name = row.pop("name", None)
        name = f"run-{number}" if name is None or name == "" else str(name)
        _check_name(name, path=path, line=None)
        if name in first_line:
            raise InputError(f"duplicate run name {name!r} (runs {first_line[name]} and {number})",
                             path=path, parameter="name")
        first_line[name] = number
        values = {}
        for column, value in row.items():
            if value is None:
                continue
            if isinstance(value, (np.integer, np.floating)):
                value = value.item()
            if isinstance(value, np.bool_):
                value = bool(value)
            if not isinstance(value, (int, float, str)):
                raise InputError(f"expected a number, true/false or text, got {value!r} (run {name})", path=path,
                                 parameter=str(column))
            values[str(column)] = value
            columns.setdefault(str(column))
        _check_numbers(values, path=path, line=None)
        runs.append(DesignRun(name, values))
    if not runs:
        raise InputError("the design has no runs", path=path, parameter="design")
    return Design(tuple(runs), tuple(columns), None if path is None else str(path))


def read_csv_design(path: str | PathLike) -> Design:
    """A design from a CSV file (see the module notes)."""
    text = _read_text(path)
    reader = csv.reader(io.StringIO(text, newline=""), strict=True)
    try:
        header = next(reader, None)
        while header is not None and not any(cell.strip() for cell in header):
            header = next(reader, None)
        if header is None:
            raise InputError("the design is empty (expected a header line of column names)", path=path)
        header_line = reader.line_num
        columns = [cell.strip() for cell in header]
        for index, column in enumerate(columns, start=1):
            if not column:
                raise InputError(f"column {index} has no name", path=path, line=header_line)
            if columns.index(column) != index - 1:
                raise InputError("duplicate column", path=path, line=header_line, parameter=column)
        runs: list[DesignRun] = []
        first_line: dict[str, int] = {}
        for cells in reader:
            line = reader.line_num
            if not any(cell.strip() for cell in cells):
                continue
            if len(cells) != len(columns):
                raise InputError(f"malformed CSV: expected {len(columns)} fields, got {len(cells)}",
                                 path=path, line=line)
            values = {column: _cell(cell) for column, cell in zip(columns, cells)}
            name = values.pop("name", None)
            name = f"run-{len(runs) + 1}" if name is None else str(cells[columns.index("name")].strip())
            _check_name(name, path=path, line=line)
            if name in first_line:
                raise InputError(f"duplicate run name {name!r} (first on line {first_line[name]})",
                                 path=path, line=line, parameter="name")
            first_line[name] = line
            values = {column: value for column, value in values.items() if value is not None}
            _check_numbers(values, path=path, line=line)
            runs.append(DesignRun(name, values, line))
    except csv.Error as error:
        raise InputError(f"malformed CSV: {error}", path=path, line=reader.line_num) from None
    if not runs:
        raise InputError("the design has no runs (a header line and no rows)", path=path)
    kept = tuple(c for c in columns if c != "name")
    return Design(tuple(runs), kept, str(path), "csv", None, {c: header_line for c in kept})


def _read_text(path: str | PathLike) -> str:
    try:
        data = Path(path).read_bytes()
    except OSError as error:
        raise InputError(f"cannot read the design ({error.strerror})", path=path) from None
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        raise InputError(f"expected UTF-8 text, found byte 0x{data[error.start]:02x} at offset {error.start}",
                         path=path) from None


def _flatten(table: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    """``{"development": {"base_temperature": [0, 4]}}`` -> ``{"development.base_temperature": [0, 4]}``."""
    flat: dict[str, Any] = {}
    for key, value in table.items():
        name = f"{prefix}{key}"
        if isinstance(value, dict):
            flat.update(_flatten(value, f"{name}."))
        else:
            flat[name] = value
    return flat


def _toml_line(text: str, table: str, column: str) -> int | None:
    """1-based line of ``column`` (a dotted or plain key) inside ``[table]``, best effort."""
    current = None
    pattern = re.compile(r"\s*" + r"\s*\.\s*".join(rf"(?:{re.escape(part)}|\"{re.escape(part)}\")"
                                                 for part in column.split(".")) + r"\s*=")
    quoted = re.compile(rf"\s*\"{re.escape(column)}\"\s*=")
    for number, line in enumerate(text.splitlines(), start=1):
        header = re.fullmatch(r"\s*\[\s*([^\]]+?)\s*\]\s*(#.*)?", line)
        if header:
            current = header.group(1).replace(" ", "")
            continue
        if current == table and (pattern.match(line) or quoted.match(line)):
            return number
    return None


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def read_toml_design(path: str | PathLike) -> Design:
    """A design sampled from the ``[sample]`` of a TOML file (see the module notes)."""
    text = _read_text(path)
    data = parse_toml(text, path)

    def header_line(table: str) -> int | None:
        for number, line in enumerate(text.splitlines(), start=1):
            if re.fullmatch(rf"\s*\[\s*{re.escape(table)}\s*\]\s*(#.*)?", line):
                return number
        return None

    for table in data:
        if table not in ("sample", "fixed"):
            raise InputError(f"unknown table [{table}]{did_you_mean(table, ['sample', 'fixed'])} "
                             f"(expected [sample], [sample.parameters] and [fixed])", path=path,
                             line=header_line(table), parameter=table)
    sample = data.get("sample")
    if not isinstance(sample, dict):
        raise InputError("expected a [sample] table with method, n, seed and [sample.parameters]", path=path,
                         parameter="sample")
    for key in sample:
        if key not in ("method", "n", "seed", "parameters"):
            raise InputError(f"unknown key{did_you_mean(key, ['method', 'n', 'seed', 'parameters'])}", path=path,
                             line=_toml_line(text, "sample", key), parameter=f"sample.{key}")
    method = sample.get("method")
    if method not in SAMPLE_METHODS:
        raise InputError(f"expected one of {', '.join(SAMPLE_METHODS)}, got {method!r}", path=path,
                         line=_toml_line(text, "sample", "method"), parameter="sample.method")
    n, seed = sample.get("n"), sample.get("seed", 0)
    if isinstance(n, bool) or not isinstance(n, int) or not 1 <= n <= 1_000_000:
        raise InputError(f"expected a whole number of runs from 1 to 1000000, got {n!r}", path=path,
                         line=_toml_line(text, "sample", "n"), parameter="sample.n")
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise InputError(f"expected a whole number >= 0, got {seed!r}", path=path,
                         line=_toml_line(text, "sample", "seed"), parameter="sample.seed")
    ranges_table = sample.get("parameters")
    if not isinstance(ranges_table, dict) or not ranges_table:
        raise InputError("expected a [sample.parameters] table of name = [low, high]", path=path,
                         line=header_line("sample"), parameter="sample.parameters")
    ranges = _flatten(ranges_table)
    lines = {column: _toml_line(text, "sample.parameters", column) for column in ranges}
    for column, bounds in ranges.items():
        where = dict(path=path, line=lines[column], parameter=column)
        if not (isinstance(bounds, list) and len(bounds) == 2 and all(_is_number(b) for b in bounds)):
            raise InputError(f"expected a range [low, high] of two numbers, got {bounds!r}", **where)
        if not bounds[0] < bounds[1]:
            raise InputError(f"expected low < high, got {bounds!r} (put a constant in [fixed])", **where)
    fixed = _flatten(data.get("fixed", {}))
    for column, value in fixed.items():
        line = _toml_line(text, "fixed", column)
        lines[column] = line
        if column in ranges:
            raise InputError("given both as a range in [sample.parameters] and in [fixed]", path=path,
                             line=line, parameter=column)
        if column == "name":
            raise InputError("runs of a sampled design are named run-1 ... run-n", path=path, line=line,
                             parameter=column)
        if not (_is_number(value) or isinstance(value, (str, bool))):
            raise InputError(f"expected a number, true/false or text, got {value!r}", path=path, line=line,
                             parameter=column)
    if "name" in ranges:
        raise InputError("runs of a sampled design are named run-1 ... run-n", path=path,
                         line=lines["name"], parameter="name")
    design = sample_design(method, n, {c: (b[0], b[1]) for c, b in ranges.items()}, seed=seed, fixed=fixed)
    return Design(design.runs, design.columns, str(path), "toml", design.sample, lines)


def _levels(low, high, n: int) -> list:
    if isinstance(low, int) and isinstance(high, int):
        return sorted({int(round(v)) for v in np.linspace(low, high, n)})
    return [float(v) for v in np.linspace(low, high, n)]


def sample_design(method: str, n: int, ranges: Mapping[str, tuple[float, float]], *, seed: int = 0,
                  fixed: Mapping[str, Any] | None = None) -> Design:
    """Sample runs over parameter ranges with ``scipy.stats.qmc``.

    Parameters
    ----------
    method : {"sobol", "lhs", "grid"}
    n : int
        Runs (sobol, lhs), or levels per parameter (grid: up to ``n ** len(ranges)`` runs).
    ranges : mapping of column -> (low, high)
        Two ints give a whole-number parameter (each of ``low .. high`` equally likely).
    seed : int, default: 0
        Scrambling seed of the sampler.
    fixed : mapping of column -> value, optional
        The same value in every run.

    Returns
    -------
    Design
        Runs ``run-1 ... run-n``; ``sample`` records the method, n, seed, ranges and fixed values.
    """
    from scipy.stats import qmc

    columns = list(ranges)
    d = len(columns)
    fixed = dict(fixed or {})
    if method == "grid":
        rows = [dict(zip(columns, point))
                for point in itertools.product(*(_levels(*ranges[c], n) for c in columns))]
    else:
        rng = np.random.default_rng(seed)
        sampler = qmc.Sobol(d, scramble=True, rng=rng) if method == "sobol" else qmc.LatinHypercube(d, rng=rng)
        with warnings.catch_warnings():
            # Sobol balance wants n = 2**m; any n is still a valid (scrambled) low-discrepancy set
            warnings.simplefilter("ignore", UserWarning)
            unit = sampler.random(n)  # (n, d) in [0, 1)
        rows = []
        for point in unit:
            row = {}
            for column, u in zip(columns, point):
                low, high = ranges[column]
                if isinstance(low, int) and isinstance(high, int):
                    row[column] = min(int(low + math.floor(u * (high - low + 1))), high)
                else:
                    row[column] = float(low + u * (high - low))
            rows.append(row)
    runs = tuple(DesignRun(f"run-{i}", {**row, **fixed}) for i, row in enumerate(rows, start=1))
    record = {"method": method, "n": n, "seed": seed,
              "parameters": {c: list(ranges[c]) for c in columns}, "fixed": fixed}
    return Design(runs, tuple(columns) + tuple(c for c in fixed if c not in ranges), None, "sampled", record)


def read_design(design: str | PathLike | Design | Sequence[Mapping[str, Any]]) -> Design:
    """A :class:`Design` from a ``.csv`` or ``.toml`` path, a Design, or a sequence of row mappings."""
    if isinstance(design, Design):
        return design
    if isinstance(design, (str, PathLike)):
        path = Path(design)
        suffix = path.suffix.lower()
        if suffix == ".csv":
            return read_csv_design(path)
        if suffix == ".toml":
            return read_toml_design(path)
        raise InputError(f"expected a .csv or .toml design, got '{path.name}'", path=path, parameter="DESIGN")
    return design_from_rows(design)
