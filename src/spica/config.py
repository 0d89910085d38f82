"""The run configuration: a TOML file, defaults built in, every key with its unit and default.

``spica config`` prints the full default configuration (this module's :func:`default_config_text`).
Sections:

- ``[run]`` seed, frames, quality;
- ``[lsystem]`` the model file (empty: the built-in default ear) and ``[lsystem.parameters]``,
  overrides of the model's ``extern`` parameters (names checked against the model);
- ``[weather]`` a daily CSV file or a constant temperature;
- ``[development]`` every field of :class:`spica.phenology.parameters.DevelopmentParameters`;
- ``[collisions]`` detection and resolution settings;
- ``[outputs]`` renders, USD, glTF keyframes.

Unknown sections or keys are refused with a did-you-mean; wrong types and out-of-range values
are refused naming the file, line and key.
"""

from __future__ import annotations

import math
import re
import tomllib
from dataclasses import dataclass, field, fields, replace
from os import PathLike
from pathlib import Path
from typing import Any, Mapping

from spica.errors import InputError, did_you_mean
from spica.meshing.presets import QUALITIES
from spica.phenology.parameters import DevelopmentParameters

__all__ = ["Config", "resolved_config", "Setting", "SETTINGS", "UserKeyPoses", "KEY_POSE_ORGANS", "load_config",
           "parse_toml", "config_from_mapping", "default_config_text"]


@dataclass(frozen=True)
class Setting:
    """One configuration key: section, key, default, unit, meaning and allowed values."""

    section: str
    key: str
    default: Any
    unit: str
    description: str
    minimum: float | None = None
    maximum: float | None = None
    choices: tuple = ()

    def check(self, value: Any) -> str:
        """An error message for a bad value, or ''."""
        kind = type(self.default)
        if kind is bool:
            if not isinstance(value, bool):
                return f"expected true or false, got {value!r}"
        elif kind is int:
            if isinstance(value, bool) or not isinstance(value, int):
                return f"expected a whole number, got {value!r}"
        elif kind is float:
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                return f"expected a number, got {value!r}"
        elif kind is str and not isinstance(value, str):
            return f"expected a string, got {value!r}"
        if self.choices and value not in self.choices:
            return f"expected one of {', '.join(map(str, self.choices))}, got {value!r}"
        if self.minimum is not None and value < self.minimum:
            return f"expected at least {self.minimum:g}{' ' + self.unit if self.unit != '-' else ''}, got {value!r}"
        if self.maximum is not None and value > self.maximum:
            return f"expected at most {self.maximum:g}{' ' + self.unit if self.unit != '-' else ''}, got {value!r}"
        return ""


SETTINGS = (
    Setting("run", "seed", 0, "-", "seed of every random choice (L-system, jitter, fertility)", 0, 2**63 - 1),
    Setting("run", "frames", 100, "-", "frames from heading to maturity, both included", 2, 2000),
    Setting("run", "quality", "normal", "-", "mesh density of every organ", choices=QUALITIES),
    Setting("lsystem", "file", "", "path", "L-system model; empty for the built-in default ear"),
    Setting("weather", "file", "", "path", "daily weather CSV (date,tmin,tmax in degrees C); empty for a constant temperature"),
    Setting("weather", "temperature", 20.0, "degC", "constant daily mean temperature when no file is given", -10, 45),
    Setting("weather", "method", "average", "-", "thermal time from (tmin + tmax) / 2 - base ('average') or with each "
            "extreme clipped at the base first ('clipped', McMaster & Wilhelm 1997)", choices=("average", "clipped")),
    Setting("collisions", "enabled", True, "-", "detect and resolve collisions between organs"),
    Setting("collisions", "min_distance", 0.0, "mm", "gap kept between organs (CCD thickness)", 0, 1),
    Setting("collisions", "max_iterations", 12, "-", "correction rounds per step before an organ is held", 1, 200),
    Setting("collisions", "step_angle", 1.5, "deg", "rotation of a yielding organ per correction round", 0.01, 30),
    Setting("collisions", "awns", True, "-", "also keep awns from passing through other organs (they yield to all)"),
    Setting("collisions", "press", True, "-", "florets and glumes flatten where they press on each other and on the rachis (else they turn apart)"),
    Setting("collisions", "press_gap", 0.02, "mm", "slab left between pressed organs", 0.001, 0.5),
    Setting("collisions", "press_scope", "side", "-", "florets and glumes press on those of their side of the ear (imbricate spikelets), or of their spikelet only",
            choices=("spikelet", "side")),
    Setting("collisions", "press_shape", "flatten", "-",
            "how a pressed floret or glume gives: its cap is flattened into a 0.05 mm band below the contact "
            "plane ('flatten': never folds an organ through itself; what the ear is calibrated under), its "
            "vertices past the plane snap onto it ('plane': can fold a ridged organ through itself) or it is "
            "squashed along the contact normal ('squash': an affine map, never folds, but the ear encloses about "
            "40 % less volume)", choices=("flatten", "plane", "squash")),
    Setting("outputs", "render", True, "-", "write the PNG renders (pyvista, off-screen)"),
    Setting("outputs", "usd", False, "-", "also write ear.usdc (needs the usd-core extra)"),
    Setting("outputs", "keyframes", 11, "-", "morph-target keyframes in ear.glb", 2, 200),
)

_BY_KEY = {(s.section, s.key): s for s in SETTINGS}
_SECTIONS = ("run", "lsystem", "weather", "development", "collisions", "outputs", "key_poses")
#: organ types whose key poses a user may give as .s files
KEY_POSE_ORGANS = ("floret", "glume", "leaf")


@dataclass(frozen=True)
class UserKeyPoses:
    """``[key_poses.<organ>]``: one ``.s`` file per pose, their pose times (Cd) and mm per unit."""

    files: tuple[str, ...]
    times: tuple[float, ...]
    unit: float = 1.0


@dataclass(frozen=True)
class Config:
    """A resolved configuration.

    Attributes are grouped by section: ``values[(section, key)]`` for the fixed settings,
    ``development`` (DevelopmentParameters) and ``lsystem_parameters`` (model overrides).
    ``path`` is the TOML file it came from, if any (relative paths in it resolve against its folder).
    """

    values: Mapping[tuple[str, str], Any] = field(default_factory=lambda: {k: s.default for k, s in _BY_KEY.items()})
    development: DevelopmentParameters = field(default_factory=DevelopmentParameters)
    lsystem_parameters: Mapping[str, float] = field(default_factory=dict)
    path: str | None = None
    key_poses: Mapping[str, UserKeyPoses] = field(default_factory=dict)

    def __getitem__(self, key: str) -> Any:
        """``config["run.seed"]``."""
        section, _, name = key.partition(".")
        return self.values[(section, name)]

    def with_values(self, **overrides: Any) -> Config:
        """A copy with ``section__key=value`` overrides (validated like file values)."""
        values = dict(self.values)
        for name, value in overrides.items():
            section, _, key = name.partition("__")
            setting = _BY_KEY.get((section, key))
            if setting is None:
                raise InputError("unknown setting", parameter=f"{section}.{key}")
            problem = setting.check(value)
            if problem:
                raise InputError(problem, parameter=f"{section}.{key}")
            values[(section, key)] = float(value) if isinstance(setting.default, float) else value
        return replace(self, values=values)

    def with_lsystem_parameters(self, parameters: Mapping[str, float]) -> Config:
        """A copy with more L-system parameter overrides (names are checked against the model later)."""
        return replace(self, lsystem_parameters={**self.lsystem_parameters, **{k: float(v) for k, v in parameters.items()}})

    def resolve_path(self, value: str) -> Path:
        """A path from the config, relative to the config file's folder."""
        path = Path(value)
        if self.path and not path.is_absolute():
            return Path(self.path).parent / path
        return path

    def as_dict(self) -> dict[str, Any]:
        """JSON-able nested dict of every value (for run.json)."""
        out: dict[str, Any] = {section: {} for section in _SECTIONS}
        for (section, key), value in self.values.items():
            out[section][key] = value
        out["lsystem"]["parameters"] = dict(sorted(self.lsystem_parameters.items()))
        out["key_poses"] = {organ: {"files": list(poses.files), "times": list(poses.times), "unit": poses.unit}
                            for organ, poses in sorted(self.key_poses.items())}
        out["development"] = {f.name: getattr(self.development, f.name) for f in fields(self.development)}
        for key, value in out["development"].items():
            if isinstance(value, tuple):
                out["development"][key] = list(value)
        return out


def resolved_config(config: Config | None = None, *, seed: int | None = None, frames: int | None = None,
                    quality: str | None = None, collisions: bool | None = None, render: bool | None = None,
                    lsystem: str | PathLike | None = None, weather: str | PathLike | None = None,
                    parameters: Mapping[str, float] | None = None) -> Config:
    """The configuration of a run: ``config`` (default: built in) with the overrides that are given.

    The one place where the command line's options (``spica grow --seed --frames --quality
    --no-collisions --no-render --lsystem --weather --set``) and the keywords of
    :func:`spica.pipeline.ear.grow` (``spica.grow``) meet the configuration. ``lsystem`` and
    ``weather`` files are made absolute; ``parameters`` override the model file's ``extern``
    parameters.
    """
    config = config or Config()
    values = {"run__seed": seed, "run__frames": frames, "run__quality": quality, "collisions__enabled": collisions,
              "outputs__render": render,
              "lsystem__file": str(Path(lsystem).resolve()) if lsystem is not None else None,
              "weather__file": str(Path(weather).resolve()) if weather is not None else None}
    config = config.with_values(**{key: value for key, value in values.items() if value is not None})
    return config.with_lsystem_parameters(parameters) if parameters else config


def _line_of(text: str, section: str | None, key: str | None) -> int | None:
    """1-based line of ``key =`` inside ``[section]`` (or of the section header), best effort."""
    if text is None:
        return None
    lines = text.splitlines()
    current = None
    for number, line in enumerate(lines, start=1):
        stripped = line.strip()
        header = re.fullmatch(r"\[\s*([^\]]+?)\s*\]\s*(#.*)?", stripped)
        if header:
            current = header.group(1)
            if key is None and current == section:
                return number
            continue
        if key is not None and current == section and re.match(rf"{re.escape(key)}\s*=", stripped):
            return number
        if key is not None and section and current is None and re.match(rf"{re.escape(section)}\s*=\s*\{{", stripped):
            return number
    return None


def config_from_mapping(data: Mapping[str, Any], *, path: str | PathLike | None = None, text: str | None = None) -> Config:
    """Validate a parsed TOML mapping into a :class:`Config`."""
    values = {k: s.default for k, s in _BY_KEY.items()}
    development: dict[str, Any] = {}
    lsystem_parameters: dict[str, float] = {}
    key_poses: dict[str, UserKeyPoses] = {}
    for section, table in data.items():
        if section not in _SECTIONS:
            raise InputError(f"unknown section [{section}]{did_you_mean(section, _SECTIONS)}", path=path,
                             line=_line_of(text, section, None), parameter=section)
        if not isinstance(table, dict):
            raise InputError(f"expected a table [{section}], got a value", path=path,
                             line=_line_of(text, None, section), parameter=section)
        for key, value in table.items():
            where = dict(path=path, line=_line_of(text, section, key), parameter=f"{section}.{key}")
            if section == "development":
                development[key] = value
                continue
            if section == "key_poses":
                key_poses[key] = _user_key_poses(key, value, path, text)
                continue
            if section == "lsystem" and key == "parameters":
                if not isinstance(value, dict):
                    raise InputError("expected a table of name = number", **where)
                for name, number in value.items():
                    if isinstance(number, bool) or not isinstance(number, (int, float)) or not math.isfinite(number):
                        raise InputError(f"expected a number, got {number!r}", path=path,
                                         line=_line_of(text, "lsystem.parameters", name),
                                         parameter=f"lsystem.parameters.{name}")
                    lsystem_parameters[name] = float(number)
                continue
            setting = _BY_KEY.get((section, key))
            if setting is None:
                known = [k for (s, k) in _BY_KEY if s == section] + (["parameters"] if section == "lsystem" else [])
                raise InputError(f"unknown key{did_you_mean(key, known)}", **where)
            problem = setting.check(value)
            if problem:
                raise InputError(problem, **where)
            values[(section, key)] = float(value) if isinstance(setting.default, float) else value
    try:
        parameters = DevelopmentParameters.from_mapping(development, path=path)
    except InputError as error:
        key = (error.parameter or "").split(".")[-1]
        raise InputError(error.message, path=path, line=_line_of(text, "development", key),
                         parameter=f"development.{key}" if key else "development") from None
    if path is not None:
        folder = Path(path).parent
        key_poses = {organ: replace(poses, files=tuple(str(folder / f) if not Path(f).is_absolute() else f
                                                     for f in poses.files))
                     for organ, poses in key_poses.items()}
    return Config(values, parameters, lsystem_parameters, None if path is None else str(path), key_poses)


def _user_key_poses(organ: str, table: Any, path, text) -> UserKeyPoses:
    section = f"key_poses.{organ}"

    def fail(message, key=None):
        return InputError(message, path=path, line=_line_of(text, section, key) or _line_of(text, section, None),
                          parameter=f"{section}.{key}" if key else section)

    if organ not in KEY_POSE_ORGANS:
        raise fail(f"key poses can be given for {', '.join(KEY_POSE_ORGANS)}{did_you_mean(organ, KEY_POSE_ORGANS)}")
    if not isinstance(table, dict):
        raise fail("expected a table with files, times and unit")
    unknown = sorted(set(table) - {"files", "times", "unit"})
    if unknown:
        raise fail(f"unknown key{did_you_mean(unknown[0], ['files', 'times', 'unit'])}", unknown[0])
    files, times, unit = table.get("files"), table.get("times"), table.get("unit", 1.0)
    if not isinstance(files, list) or len(files) < 2 or not all(isinstance(f, str) and f for f in files):
        raise fail("expected a list of at least 2 .s file names, one per pose", "files")
    if (not isinstance(times, list) or len(times) != len(files)
            or not all(isinstance(t, (int, float)) and not isinstance(t, bool) and math.isfinite(t) for t in times)):
        raise fail(f"expected {len(files)} numbers (Cd), one per file", "times")
    if any(b <= a for a, b in zip(times, times[1:])):
        raise fail("expected increasing times", "times")
    if isinstance(unit, bool) or not isinstance(unit, (int, float)) or not unit > 0:
        raise fail(f"expected a positive number (mm per surface unit), got {unit!r}", "unit")
    return UserKeyPoses(tuple(files), tuple(float(t) for t in times), float(unit))


def load_config(path: str | PathLike) -> Config:
    """Read and validate a TOML configuration file."""
    path = Path(path)
    try:
        text = path.read_text()
    except OSError as error:
        raise InputError(f"cannot read config file ({error.strerror})", path=path) from None
    return config_from_mapping(parse_toml(text, path), path=path, text=text)


def parse_toml(text: str, path: str | PathLike | None = None) -> dict:
    """Parse TOML text; a syntax error becomes an :class:`InputError` naming the file, line and column."""
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError as error:
        match = re.search(r"line (\d+), column (\d+)", str(error))
        line, column = (int(match.group(1)), int(match.group(2))) if match else (None, None)
        message = re.sub(r"\s*\(at line \d+, column \d+\)", "", str(error))
        raise InputError(f"malformed TOML: {message}", path=path, line=line, column=column) from None


def _toml_value(value: Any) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, str):
        return f'"{value}"'
    if isinstance(value, tuple):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def _development_docs() -> dict[str, str]:
    """Field name -> its documentation line, read from the DevelopmentParameters docstring."""
    docs: dict[str, str] = {}
    lines = (DevelopmentParameters.__doc__ or "").splitlines()
    for index, line in enumerate(lines):
        match = re.match(r"\s{4}([a-z_][a-z0-9_, ]*) : ", line)
        if match and index + 1 < len(lines):
            text = " ".join(part.strip() for part in lines[index + 1:index + 3]
                            if part.startswith(" " * 8)).strip()
            for name in match.group(1).split(","):
                docs[name.strip()] = text
    return docs


def default_config_text(lsystem_defaults: Mapping[str, float] | None = None) -> str:
    """The full default configuration as commented TOML (what ``spica config`` prints)."""
    out = ["# spica configuration: every key with its unit and default.",
           "# Copy this file, change what you need and pass it with `spica grow --config FILE.toml`.", ""]
    for section in _SECTIONS:
        out.append(f"[{section}]")
        if section == "development":
            docs = _development_docs()
            defaults = DevelopmentParameters()
            for item in fields(DevelopmentParameters):
                value = getattr(defaults, item.name)
                out.append(f"# {docs.get(item.name, '')}".rstrip())
                out.append(f"{item.name} = {_toml_value(value)}")
        for setting in SETTINGS:
            if setting.section != section:
                continue
            allowed = f"; one of {', '.join(setting.choices)}" if setting.choices else ""
            out.append(f"# {setting.description} [{setting.unit}]{allowed}")
            out.append(f"{setting.key} = {_toml_value(setting.default)}")
        if section == "key_poses":
            out.append("# your own key poses of a surface organ (floret, glume or leaf), one L-Studio .s file per pose:")
            out.append("# [key_poses.floret]")
            out.append('# files = ["young.s", "anthesis.s", "filled.s"]   # same patch layout in every file')
            out.append("# times = [-100, 0, 400]   # pose times, Cd: -100 at heading .. 0 at the organ's anthesis, then Cd after it")
            out.append("# unit = 1.0               # millimetres per surface unit (after dividing by SIZE)")
        if section == "lsystem":
            out.append("")
            out.append("[lsystem.parameters]")
            out.append("# overrides of the model's extern parameters (defaults of the built-in ear shown)")
            for name, value in sorted((lsystem_defaults or {}).items()):
                out.append(f"# {name} = {_toml_value(float(value))}")
        out.append("")
    return "\n".join(out)
