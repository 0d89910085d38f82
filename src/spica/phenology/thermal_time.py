"""Thermal time from a daily weather file or a constant temperature.

Weather CSV: a header naming the columns ``date``, ``tmin`` and ``tmax`` (any order, extra columns
ignored), then one row a day with an ISO date (``YYYY-MM-DD``) and the daily minimum and maximum
air temperature in degrees C. The first row is the day of heading (Z55). Blank lines and lines
starting with ``#`` are skipped. Every problem (empty file, missing header, unparsable or
implausible number, tmin above tmax, dates out of order or repeated, missing days) is refused with
the file, line, column and reason.

Daily thermal time is ``max(0, (tmin + tmax) / 2 - base)`` ("average" method, McMaster & Wilhelm
1997 method 1) or, with ``method="clamped"`` (their method 2), the same after raising tmin and
tmax to the base temperature. Thermal time accumulates linearly within a day.

A weather file that ends before the run does is an error (:meth:`ThermalClock.days_at` names the
file, its last line and how far it reaches): nothing is extrapolated silently.
"""

from __future__ import annotations

import datetime
from dataclasses import dataclass
from os import PathLike
from pathlib import Path

import numpy as np
from numpy.typing import ArrayLike, NDArray

from spica.errors import InputError

__all__ = ["Weather", "ThermalClock", "read_weather", "parse_weather", "daily_thermal_time",
           "weather_clock", "constant_temperature_clock", "PLAUSIBLE_TEMPERATURE"]

#: daily air temperatures outside this range (degrees C) are refused as typing errors
PLAUSIBLE_TEMPERATURE = (-60.0, 60.0)

_COLUMNS = ("date", "tmin", "tmax")


@dataclass(frozen=True, eq=False)
class Weather:
    """Daily weather from heading on.

    Parameters
    ----------
    dates : (D,) datetime64[D]
        Consecutive days; the first is the day of heading.
    tmin, tmax : (D,) float64
        Daily minimum and maximum temperature, degrees C.
    path : str, optional
        The file it came from (for messages).
    lines : (D,) int64
        1-based line of every day in that file.
    """

    dates: NDArray
    tmin: NDArray[np.float64]
    tmax: NDArray[np.float64]
    path: str | None = None
    lines: NDArray[np.int64] | None = None

    def __post_init__(self) -> None:
        for name in ("dates", "tmin", "tmax", "lines"):
            value = getattr(self, name)
            if value is not None:
                value = np.array(value)
                value.flags.writeable = False
                object.__setattr__(self, name, value)

    @property
    def n_days(self) -> int:
        return len(self.dates)


def _field_column(line: str, index: int) -> int:
    """1-based column where the index-th comma-separated field starts."""
    column = 1
    for _ in range(index):
        column = line.index(",", column - 1) + 2
    return column


def parse_weather(text: str, *, path: str | PathLike | None = None) -> Weather:
    """Parse the text of a weather CSV (see the module notes).

    Raises
    ------
    InputError
        With path, line, column, the column name as parameter and the reason.
    """
    rows = [(number, line.rstrip("\r")) for number, line in enumerate(text.split("\n"), start=1)]
    rows = [(number, line) for number, line in rows if line.strip() and not line.lstrip().startswith("#")]
    if not rows:
        raise InputError("empty weather file: expected a header 'date,tmin,tmax' and one row a day",
                         path=path, line=1, parameter="weather")
    header_line, header = rows[0]
    names = [name.strip().lower() for name in header.split(",")]
    missing = [name for name in _COLUMNS if name not in names]
    if missing:
        raise InputError(f"missing header: expected columns 'date,tmin,tmax', got '{header.strip()}' "
                         f"(no {', '.join(missing)})", path=path, line=header_line, parameter="weather")
    if len(set(names)) != len(names):
        raise InputError(f"repeated column name in header '{header.strip()}'", path=path, line=header_line,
                         parameter="weather")
    index = {name: names.index(name) for name in _COLUMNS}
    if len(rows) == 1:
        raise InputError("no data rows after the header: expected one row a day from heading",
                         path=path, line=header_line, parameter="weather")
    dates, tmin, tmax, lines = [], [], [], []
    low, high = PLAUSIBLE_TEMPERATURE
    for number, line in rows[1:]:
        values = line.split(",")
        if len(values) != len(names):
            raise InputError(f"expected {len(names)} comma-separated fields like the header, got {len(values)}",
                             path=path, line=number, parameter="weather")
        text_date = values[index["date"]].strip()
        try:
            date = datetime.date.fromisoformat(text_date)
        except ValueError:
            raise InputError(f"expected an ISO date YYYY-MM-DD, got '{text_date}'", path=path, line=number,
                             column=_field_column(line, index["date"]), parameter="date") from None
        parsed = {}
        for name in ("tmin", "tmax"):
            field_text = values[index[name]].strip()
            column = _field_column(line, index[name])
            try:
                value = float(field_text)
            except ValueError:
                raise InputError(f"expected a temperature in degrees C, got '{field_text}'", path=path,
                                 line=number, column=column, parameter=name) from None
            if not np.isfinite(value) or not low <= value <= high:
                raise InputError(f"expected a temperature between {low:g} and {high:g} degrees C, got '{field_text}'",
                                 path=path, line=number, column=column, parameter=name)
            parsed[name] = value
        if parsed["tmin"] > parsed["tmax"]:
            raise InputError(f"tmin {parsed['tmin']:g} is above tmax {parsed['tmax']:g}", path=path, line=number,
                             column=_field_column(line, index["tmin"]), parameter="tmin")
        if dates:
            gap = (date - dates[-1]).days
            if gap <= 0:
                what = "repeats" if gap == 0 else "comes before"
                raise InputError(f"dates must increase by one day: {date} {what} {dates[-1]} (line {lines[-1]})",
                                 path=path, line=number, column=_field_column(line, index["date"]),
                                 parameter="date")
            if gap > 1:
                first = dates[-1] + datetime.timedelta(days=1)
                last = date - datetime.timedelta(days=1)
                span = str(first) if first == last else f"{first} to {last}"
                raise InputError(f"missing day{'s' if gap > 2 else ''} {span} (one row a day is needed) "
                                 f"between line {lines[-1]} and line {number}", path=path, line=number,
                                 column=_field_column(line, index["date"]), parameter="date")
        dates.append(date)
        tmin.append(parsed["tmin"])
        tmax.append(parsed["tmax"])
        lines.append(number)
    return Weather(np.array(dates, dtype="datetime64[D]"), np.array(tmin), np.array(tmax),
                   None if path is None else str(path), np.array(lines, dtype=np.int64))


def read_weather(path: str | PathLike) -> Weather:
    """Read a weather CSV file (see the module notes)."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8-sig")
    except OSError as error:
        raise InputError(f"cannot read weather file ({error.strerror})", path=path, parameter="weather") from None
    except UnicodeDecodeError:
        raise InputError("not a text file (expected UTF-8 CSV)", path=path, parameter="weather") from None
    return parse_weather(text, path=path)


def daily_thermal_time(tmin: ArrayLike, tmax: ArrayLike, base_temperature: float = 0.0, *,
                       method: str = "average") -> NDArray[np.float64]:
    """Degree-days of each day.

    Parameters
    ----------
    tmin, tmax : (D,) float64
        Degrees C.
    base_temperature : float
        Degrees C.
    method : {"average", "clamped"}
        McMaster & Wilhelm (1997) method 1 or 2 (see the module notes).

    Returns
    -------
    (D,) float64
        Cd per day, never negative.
    """
    tmin = np.asarray(tmin, dtype=np.float64)
    tmax = np.asarray(tmax, dtype=np.float64)
    if method == "clamped":
        tmin = np.maximum(tmin, base_temperature)
        tmax = np.maximum(tmax, base_temperature)
    elif method != "average":
        raise InputError(f"expected 'average' or 'clamped', got '{method}'", parameter="method")
    return np.maximum(0.5 * (tmin + tmax) - base_temperature, 0.0)


@dataclass(frozen=True, eq=False)
class ThermalClock:
    """Cumulative thermal time since heading, day by day.

    Parameters
    ----------
    cumulative : (D + 1,) float64
        Cd since heading at the start of each day and at the end of the last one (non-decreasing).
    start_date : datetime64[D] or None
        Day of heading (None for a constant temperature).
    source : str
        Where the temperatures came from, for messages (a file, or 'constant 20 C').
    last_line : int or None
        Last line of the weather file.
    constant_rate : float or None
        Cd per day of a constant-temperature clock (which never runs out).
    """

    cumulative: NDArray[np.float64]
    start_date: np.datetime64 | None = None
    source: str = ""
    last_line: int | None = None
    constant_rate: float | None = None

    @property
    def end(self) -> float:
        """Thermal time reached at the end of the record, Cd (inf for a constant temperature)."""
        return np.inf if self.constant_rate is not None else float(self.cumulative[-1])

    def days_at(self, thermal_time: ArrayLike) -> NDArray[np.float64]:
        """Days since heading (fractional) at which the given thermal times are reached.

        Raises
        ------
        InputError
            If the weather record ends before the largest thermal time, or the temperature never
            rises above the base temperature.
        """
        thermal_time = np.asarray(thermal_time, dtype=np.float64)
        if self.constant_rate is not None:
            return thermal_time / self.constant_rate
        needed = float(np.max(thermal_time, initial=0.0))
        if needed > self.end * (1 + 1e-12):
            raise InputError(
                f"the weather record ends after {len(self.cumulative) - 1} days at {self.end:.1f} Cd since heading, "
                f"but the run needs {needed:.1f} Cd (harvest ripeness, Z92): add the missing days or give a "
                f"constant temperature", path=self.source or None, line=self.last_line, parameter="weather")
        days = np.arange(len(self.cumulative), dtype=np.float64)
        # on days without thermal time the clock stands still: take the first day reaching the value
        increasing = np.concatenate([[True], np.diff(self.cumulative) > 0])
        return np.interp(thermal_time, self.cumulative[increasing], days[increasing])


def weather_clock(weather: Weather, base_temperature: float = 0.0, *, method: str = "average") -> ThermalClock:
    """The thermal clock of a weather record (heading at the start of its first day)."""
    daily = daily_thermal_time(weather.tmin, weather.tmax, base_temperature, method=method)
    cumulative = np.concatenate([[0.0], np.cumsum(daily)])
    last_line = None if weather.lines is None else int(weather.lines[-1])
    return ThermalClock(cumulative, weather.dates[0], weather.path or "", last_line)


def constant_temperature_clock(temperature: float, base_temperature: float = 0.0) -> ThermalClock:
    """A clock at a constant daily mean temperature (degrees C); it never runs out.

    Raises
    ------
    InputError
        If the temperature is not above the base temperature (the ear would never develop).
    """
    if not np.isfinite(temperature) or not PLAUSIBLE_TEMPERATURE[0] <= temperature <= PLAUSIBLE_TEMPERATURE[1]:
        raise InputError(f"must be a temperature between {PLAUSIBLE_TEMPERATURE[0]:g} and "
                         f"{PLAUSIBLE_TEMPERATURE[1]:g} degrees C, got {temperature!r}", parameter="temperature")
    rate = temperature - base_temperature
    if not rate > 0:
        raise InputError(f"{temperature:g} C is not above the base temperature {base_temperature:g} C: "
                         f"no thermal time accumulates", parameter="temperature")
    return ThermalClock(np.array([0.0, rate]), None, f"constant {temperature:g} C", None, float(rate))
