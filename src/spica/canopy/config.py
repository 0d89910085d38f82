"""The plot configuration: a TOML file, defaults built in, every key with its unit, default and source.

``spica config --plot`` prints the full default (:func:`default_plot_config_text`): one square
metre of the modern bread-wheat plot of ``docs/plots.md``. Sections:

- ``[plot]`` the plot's size, rows, sowing direction and seed;
- ``[plants]`` plants per m2, grid or random sowing, position noise along and across the row,
  plant azimuths;
- ``[tillers]`` fertile tillers per plant (from an ears/m2 target or given), their
  distribution and their heading lag behind the main stem;
- ``[culms]`` how each culm varies: base lean, azimuth jitter, heading offsets, and
  ``[culms.ear_spread]``, relative spread of named ear (L-system) parameters among culms;
- ``[genotypes.<name>]`` the genotype mixture: a spica ear configuration file and a share.

Every key is named ``section.key`` as ``--set`` takes it (``plot.width``,
``genotypes.default.share``); a bad file or value is refused naming the file, line and key.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field
from os import PathLike
from pathlib import Path
from typing import Any, Mapping, Sequence

from spica.config import Setting, _line_of, _toml_value, parse_toml
from spica.errors import InputError, did_you_mean

__all__ = ["PLOT_SETTINGS", "Genotype", "PlotConfig", "plot_config_from_mapping", "load_plot_config",
           "apply_plot_settings", "default_plot_config_text", "with_values"]

#: (setting, its published source); sources are spelled out in docs/plots.md
PLOT_SETTINGS = (
    (Setting("plot", "width", 1.0, "m", "plot size across the rows", 0.01, 100.0), ""),
    (Setting("plot", "length", 1.0, "m", "plot size along the rows (the sowing direction)", 0.01, 100.0), ""),
    (Setting("plot", "row_spacing", 0.15, "m", "distance between rows", 0.02, 2.0),
     "ADEL-Wheat / WheatFspm default; 12.5-30.5 cm in the GWHD plots"),
    (Setting("plot", "rows", 0, "-", "number of rows, centred across the width; 0: round(width / row_spacing)", 0, 10000), ""),
    (Setting("plot", "sowing_direction", 0.0, "deg", "direction of the rows, counter-clockwise from +x", -360.0, 360.0), ""),
    (Setting("plot", "seed", 0, "-", "seed of the stand (positions, tillers, azimuths, offsets, ear seeds)", 0, 2**63 - 1), ""),
    (Setting("plants", "density", 250.0, "1/m2", "plants per square metre", 1.0, 2000.0),
     "WheatFspm default; 203-278 measured in the ECHAP / ADEL-Wheat trials"),
    (Setting("plants", "layout", "grid", "-", "'grid': round(density * area) plants evenly along the rows; "
             "'random': a Poisson number of plants, uniform along the rows", choices=("grid", "random")), ""),
    (Setting("plants", "noise_along", 0.03, "m", "largest shift of a plant along its row (uniform in the ellipse "
             "of the two noise radii)", 0.0, 1.0), "ADEL-Wheat stand noise, 0.03-0.04 m"),
    (Setting("plants", "noise_across", 0.03, "m", "largest shift of a plant across its row", 0.0, 1.0),
     "ADEL-Wheat stand noise, 0.03-0.04 m"),
    (Setting("plants", "least_distance", 0.01, "m", "least distance between two plants' bases: a plant closer than "
             "this to one sown before it is shifted again (a new draw in its noise ellipse; a new place along its row "
             "for random sowing); 0: no least distance", 0.0, 0.5),
     "two sheath diameters (0.40-0.50 cm, ADEL-Wheat dimT): the stems of two crowns side by side; the mean "
     "in-row spacing is 2.7 cm at 250 plants/m2 in 15 cm rows"),
    (Setting("plants", "azimuth", "uniform", "-", "plant azimuths: 'uniform' on 0-360 deg or 'von_mises' about azimuth_mean",
             choices=("uniform", "von_mises")), "ADEL-Wheat"),
    (Setting("plants", "azimuth_mean", 0.0, "deg", "mean plant azimuth of the von Mises choice", -360.0, 360.0), ""),
    (Setting("plants", "azimuth_kappa", 3.0, "-", "concentration of the von Mises choice", 0.0, 1000.0), "ADEL-Wheat option"),
    (Setting("tillers", "ears_density", 450.0, "1/m2", "target ears per square metre; fertile tillers per plant = "
             "ears_density / plants.density - 1 (0: use tillers.mean)", 0.0, 5000.0),
     "344-491 in the ECHAP / ADEL-Wheat trials; 600 in a high-yielding NZ crop"),
    (Setting("tillers", "mean", 0.8, "-", "mean fertile tillers per plant when ears_density = 0", 0.0, 30.0),
     "ears per plant 1.6-2.2 in the ECHAP / ADEL-Wheat trials"),
    (Setting("tillers", "max", 4, "-", "most fertile tillers of a plant (T1..Tmax)", 0, 30),
     "2-4 survive at normal seed rates (UC Small Grains)"),
    (Setting("tillers", "distribution", "binomial", "-", "fertile tillers per plant: 'binomial' (max trials, "
             "probability mean / max) or 'fixed' (floor or ceil of the mean, least spread)",
             choices=("binomial", "fixed")), ""),
    (Setting("tillers", "lag", 100.0, "Cd", "heading lag of the first tiller (T1) behind its main stem", 0.0, 500.0),
     "ADEL-Wheat dynT tables: +70 to +167 Cd"),
    (Setting("tillers", "lag_step", 12.5, "Cd", "further lag of each later tiller (T2, T3, ...)", 0.0, 200.0),
     "ADEL-Wheat dynT tables: T1-T4 span 30 Cd (Mariem) to 50 Cd (Maxwell)"),
    (Setting("culms", "lean_main", 2.0, "deg", "mean lean of a main stem at its base, from vertical", 0.0, 90.0),
     "ADEL-Wheat genGeoAxe"),
    (Setting("culms", "lean_main_sd", 1.0, "deg", "standard deviation of the main-stem lean", 0.0, 45.0), "ADEL-Wheat genGeoAxe"),
    (Setting("culms", "lean_tiller", 60.0, "deg", "mean lean of a tiller at its base, from vertical (its culm "
             "turns upright above)", 0.0, 90.0), "ADEL-Wheat genGeoAxe"),
    (Setting("culms", "lean_tiller_sd", 2.5, "deg", "standard deviation of the tiller lean", 0.0, 45.0), "ADEL-Wheat genGeoAxe"),
    (Setting("culms", "azimuth_jitter", 9.0, "deg", "standard deviation of a culm's azimuth about its side of the "
             "plant (tillers alternate sides, as the leaves whose axils they grow from)", 0.0, 180.0),
     "WheatFspm canopy duplication, 0.157 rad"),
    (Setting("culms", "heading_sd_plant", 30.0, "Cd", "standard deviation of a plant's heading (its main stem's)", 0.0, 500.0),
     "ADEL-Wheat: emergence SD 0.3 phyllochron, phyllochron about 100 Cd"),
    (Setting("culms", "heading_sd_tiller", 20.0, "Cd", "further standard deviation of each tiller's heading", 0.0, 500.0),
     "ADEL-Wheat: tiller SD 0.2 phyllochron"),
    (Setting("culms", "distinct_ears", 8, "-", "distinct ears grown per genotype; every culm of the genotype shows one "
             "of them (with its own place, turn and time offset)", 1, 10000), ""),
)

SETTINGS_BY_KEY = {(s.section, s.key): s for s, _ in PLOT_SETTINGS}
_SECTIONS = ("plot", "plants", "tillers", "culms", "genotypes")
_GENOTYPE_KEYS = ("config", "share")
DEFAULT_GENOTYPE = "default"


@dataclass(frozen=True)
class Genotype:
    """One genotype of the mixture: its spica ear configuration (``""``: the built-in ear) and share."""

    name: str
    config: str
    share: float


@dataclass(frozen=True)
class PlotConfig:
    """A resolved plot configuration.

    ``values[(section, key)]`` holds the fixed settings, ``ear_spread`` maps ear (L-system)
    parameter names to their relative standard deviation among culms, ``genotypes`` the mixture
    (shares sum to 1). ``path`` is the TOML file it came from, if any.
    """

    values: Mapping[tuple[str, str], Any] = field(default_factory=lambda: {k: s.default for k, s in SETTINGS_BY_KEY.items()})
    ear_spread: Mapping[str, float] = field(default_factory=dict)
    genotypes: tuple[Genotype, ...] = (Genotype(DEFAULT_GENOTYPE, "", 1.0),)
    path: str | None = None

    def __getitem__(self, key: str) -> Any:
        """``config["plot.width"]``."""
        section, _, name = key.partition(".")
        return self.values[(section, name)]

    @property
    def area(self) -> float:
        """Plot area in m2."""
        return self["plot.width"] * self["plot.length"]

    @property
    def n_rows(self) -> int:
        """Rows of the plot (``plot.rows``, or as many as the width holds at the row spacing)."""
        return self["plot.rows"] or max(1, round(self["plot.width"] / self["plot.row_spacing"]))

    @property
    def tillers_mean(self) -> float:
        """Mean fertile tillers per plant: from the ears/m2 target when it is set."""
        ears = self["tillers.ears_density"]
        return ears / self["plants.density"] - 1.0 if ears > 0 else self["tillers.mean"]

    def resolve_path(self, value: str) -> Path:
        """A path from the config, relative to the config file's folder."""
        path = Path(value)
        return Path(self.path).parent / path if self.path and not path.is_absolute() else path

    def as_dict(self) -> dict[str, Any]:
        """JSON-able nested dict of every value (for plot.json)."""
        out: dict[str, Any] = {section: {} for section in _SECTIONS}
        for (section, key), value in self.values.items():
            out[section][key] = value
        out["culms"]["ear_spread"] = dict(sorted(self.ear_spread.items()))
        out["genotypes"] = {g.name: {"config": g.config, "share": g.share} for g in self.genotypes}
        return out


def _check_consistency(values: Mapping[tuple[str, str], Any], genotypes: Sequence[Genotype]) -> tuple[str, str] | None:
    """(key, problem) of the first setting that contradicts the others, or None."""
    rows = values[("plot", "rows")]
    width, spacing = values[("plot", "width")], values[("plot", "row_spacing")]
    if rows and (rows - 1) * spacing > width + 1e-12:
        return "plot.rows", f"expected at most {int(width / spacing + 1e-12) + 1} rows at {spacing:g} m in {width:g} m, got {rows}"
    ears, density = values[("tillers", "ears_density")], values[("plants", "density")]
    most = values[("tillers", "max")]
    mean = ears / density - 1.0 if ears > 0 else values[("tillers", "mean")]
    if ears > 0 and not density - 1e-9 <= ears <= density * (1 + most) + 1e-9:
        return ("tillers.ears_density", f"expected {density:g} to {density * (1 + most):g} ears/m2 for {density:g} "
                f"plants/m2 with at most {most} fertile tillers each, got {ears:g}")
    if ears == 0 and mean > most:
        return "tillers.mean", f"expected at most tillers.max = {most}, got {mean:g}"
    if values[("tillers", "distribution")] == "binomial" and most == 0 and mean > 0:
        return "tillers.max", "expected at least 1 for a positive mean with the binomial distribution"
    total = math.fsum(g.share for g in genotypes)
    if abs(total - 1.0) > 1e-9:
        return f"genotypes.{genotypes[-1].name}.share", f"expected the shares to sum to 1, they sum to {total:g}"
    return None


def _genotype(name: str, table: Any, where) -> Genotype:
    if not isinstance(table, dict):
        raise InputError("expected a table with config and share", **where(f"genotypes.{name}", None))
    for key, value in table.items():
        if key not in _GENOTYPE_KEYS:
            raise InputError(f"unknown key{did_you_mean(key, _GENOTYPE_KEYS)}", **where(f"genotypes.{name}", key))
    config, share = table.get("config", ""), table.get("share", 1.0)
    if not isinstance(config, str):
        raise InputError(f"expected a file name (a spica ear configuration), got {config!r}",
                         **where(f"genotypes.{name}", "config"))
    if isinstance(share, bool) or not isinstance(share, (int, float)) or not math.isfinite(share) or not share > 0:
        raise InputError(f"expected a positive number, got {share!r}", **where(f"genotypes.{name}", "share"))
    return Genotype(name, config, float(share))


def plot_config_from_mapping(data: Mapping[str, Any], *, path: str | PathLike | None = None,
                             text: str | None = None) -> PlotConfig:
    """Validate a parsed TOML mapping into a :class:`PlotConfig`.

    Raises
    ------
    InputError
        Naming the file, line and dotted key (``plot.width``) of the first bad entry.
    """
    def where(section: str, key: str | None) -> dict:
        line = _line_of(text, section, key) if key is not None else _line_of(text, section, None)
        return dict(path=path, line=line, parameter=f"{section}.{key}" if key else section)

    values = {k: s.default for k, s in SETTINGS_BY_KEY.items()}
    ear_spread: dict[str, float] = {}
    genotypes: list[Genotype] | None = None
    for section, table in data.items():
        if section not in _SECTIONS:
            raise InputError(f"unknown section [{section}]{did_you_mean(section, _SECTIONS)}", path=path,
                             line=_line_of(text, section, None), parameter=section)
        if not isinstance(table, dict):
            raise InputError(f"expected a table [{section}], got a value", path=path,
                             line=_line_of(text, None, section), parameter=section)
        if section == "genotypes":
            if not table:
                raise InputError("expected at least one [genotypes.<name>] table", **where("genotypes", None))
            genotypes = [_genotype(name, entry, where) for name, entry in table.items()]
            continue
        for key, value in table.items():
            if section == "culms" and key == "ear_spread":
                if not isinstance(value, dict):
                    raise InputError("expected a table of parameter name = relative standard deviation", **where(section, key))
                for name, spread in value.items():
                    if (isinstance(spread, bool) or not isinstance(spread, (int, float)) or not math.isfinite(spread)
                            or not 0 <= spread <= 1):
                        raise InputError(f"expected a relative standard deviation from 0 to 1, got {spread!r}",
                                         **where("culms.ear_spread", name))
                    ear_spread[name] = float(spread)
                continue
            setting = SETTINGS_BY_KEY.get((section, key))
            if setting is None:
                known = [k for (s, k) in SETTINGS_BY_KEY if s == section] + (["ear_spread"] if section == "culms" else [])
                raise InputError(f"unknown key{did_you_mean(key, known)}", **where(section, key))
            problem = setting.check(value)
            if problem:
                raise InputError(problem, **where(section, key))
            values[(section, key)] = float(value) if isinstance(setting.default, float) else value
    genotypes = genotypes or [Genotype(DEFAULT_GENOTYPE, "", 1.0)]
    contradiction = _check_consistency(values, genotypes)
    if contradiction is not None:
        key, problem = contradiction
        section, _, name = key.rpartition(".")
        raise InputError(problem, path=path, line=_line_of(text, section, name), parameter=key)
    return PlotConfig(values, ear_spread, tuple(genotypes), None if path is None else str(path))


def load_plot_config(path: str | PathLike | None = None, settings: Sequence[str] = ()) -> PlotConfig:
    """Read and validate a plot TOML file (None: the defaults), then apply ``--set KEY=VALUE`` items."""
    data: dict = {}
    text = None
    if path is not None:
        try:
            text = Path(path).read_text()
        except OSError as error:
            raise InputError(f"cannot read plot config file ({error.strerror})", path=path) from None
        data = parse_toml(text, path)
    if settings:
        data = apply_plot_settings(data, settings)
        text = None  # the values no longer all come from the file: errors name the key, not a line
    return plot_config_from_mapping(data, path=path, text=text)


def apply_plot_settings(data: Mapping[str, Any], settings: Sequence[str]) -> dict:
    """A copy of a parsed plot mapping with ``KEY=VALUE`` items set (VALUE is a TOML value;
    a bare word is taken as a string): ``plot.width=0.5``, ``genotypes.tall.config=tall.toml``."""
    out = _deep_copy(data)
    for item in settings:
        key, sep, raw = item.partition("=")
        key = key.strip()
        parts = key.split(".")
        if not sep or len(parts) < 2 or not all(parts):
            raise InputError(f"expected KEY=VALUE with a dotted key such as plot.width=0.5, got {item!r}",
                             parameter="--set")
        try:
            value = tomllib.loads(f"value = {raw.strip()}")["value"]
        except tomllib.TOMLDecodeError:
            value = raw.strip()
        table = out
        for part in parts[:-1]:
            table = table.setdefault(part, {})
            if not isinstance(table, dict):
                raise InputError("is not a table", parameter=key)
        table[parts[-1]] = value
    return out


def _deep_copy(data: Mapping[str, Any]) -> dict:
    return {k: _deep_copy(v) if isinstance(v, dict) else v for k, v in data.items()}


def default_plot_config_text(config: PlotConfig | None = None) -> str:
    """The full plot configuration as commented TOML: the defaults (what ``spica config --plot``
    prints) or, given a config, its resolved values with the same documentation."""
    config = config or PlotConfig()
    out = ["# spica plot configuration: every key with its unit, default and the default's source",
           "# (docs/plots.md cites each source in full). Copy, change what you need, and set single",
           "# keys with --set SECTION.KEY=VALUE.", ""]
    for section in _SECTIONS:
        if section == "genotypes":
            continue
        out.append(f"[{section}]")
        for setting, source in PLOT_SETTINGS:
            if setting.section != section:
                continue
            allowed = f"; one of {', '.join(setting.choices)}" if setting.choices else ""
            out.append(f"# {setting.description} [{setting.unit}]{allowed}")
            if source:
                out.append(f"#   source: {source}")
            out.append(f"{setting.key} = {_toml_value(config.values[(setting.section, setting.key)])}")
        if section == "culms":
            out.append("")
            out.append("[culms.ear_spread]")
            out.append("# relative standard deviation among culms of named ear (L-system extern) parameters: each")
            out.append("# distinct ear grows with its culm's factor (log-normal, mean 1) on the genotype's value, e.g.")
            out.append("# SPIKELETS = 0.05; CULM_LENGTHS = 0.09 spreads all a culm's internode and sheath lengths by one")
            out.append("# factor (a within-plot height CV of 9 %, ECHAP)")
            out.extend(f"{name} = {_toml_value(value)}" for name, value in sorted(config.ear_spread.items()))
        out.append("")
    out.append("# the genotype mixture: one table per genotype, a spica ear configuration (see `spica config`;")
    out.append('# "" for the built-in ear) and its share of the plants (shares sum to 1)')
    for genotype in config.genotypes:
        out.append(f"[genotypes.{genotype.name}]")
        out.append(f"config = {_toml_value(genotype.config)}")
        out.append(f"share = {_toml_value(genotype.share)}")
        out.append("")
    return "\n".join(out)


def with_values(config: PlotConfig, **overrides: Any) -> PlotConfig:
    """A copy with ``section__key=value`` overrides, validated like file values."""
    data = config.as_dict()
    for name, value in overrides.items():
        section, _, key = name.partition("__")
        data.setdefault(section, {})[key] = value
    return plot_config_from_mapping(data, path=config.path)
