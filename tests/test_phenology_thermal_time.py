"""Weather parsing, thermal time and its errors."""

import numpy as np
import pytest

from spica.errors import InputError
from spica.phenology import (constant_temperature_clock, daily_thermal_time, frame_schedule, parse_weather,
                             read_weather, weather_clock)

GOOD = "date,tmin,tmax\n2024-06-01,10,20\n2024-06-02,12.5,24.5\n# a comment\n\n2024-06-03,-4,2\n"


def write(tmp_path, text, name="weather.csv"):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_reads_a_valid_file(tmp_path):
    weather = read_weather(write(tmp_path, GOOD))
    assert weather.n_days == 3
    assert str(weather.dates[0]) == "2024-06-01" and str(weather.dates[-1]) == "2024-06-03"
    assert weather.tmin.tolist() == [10.0, 12.5, -4.0] and weather.tmax.tolist() == [20.0, 24.5, 2.0]
    assert weather.lines.tolist() == [2, 3, 6]
    # columns may come in any order, extra columns are ignored
    other = parse_weather("tmax,rain,date,tmin\n20,0,2024-06-01,10\n")
    assert other.tmin.tolist() == [10.0] and other.tmax.tolist() == [20.0]


def test_daily_thermal_time_methods():
    tmin, tmax = np.array([10.0, -4.0, -6.0]), np.array([20.0, 2.0, -1.0])
    assert daily_thermal_time(tmin, tmax).tolist() == [15.0, 0.0, 0.0]
    assert daily_thermal_time(tmin, tmax, method="clamped").tolist() == [15.0, 1.0, 0.0]
    assert daily_thermal_time(tmin, tmax, 5.0).tolist() == [10.0, 0.0, 0.0]
    with pytest.raises(InputError):
        daily_thermal_time(tmin, tmax, method="hourly")


def test_weather_clock_days(tmp_path):
    clock = weather_clock(read_weather(write(tmp_path, GOOD)))
    assert clock.cumulative.tolist() == [0.0, 15.0, 33.5, 33.5]
    assert clock.days_at([0.0, 7.5, 15.0, 24.25]).tolist() == [0.0, 0.5, 1.0, 1.5]
    with pytest.raises(InputError, match=r"ends after 3 days at 33\.5 Cd.*needs 40\.0 Cd") as info:
        clock.days_at(40.0)
    assert info.value.path.endswith("weather.csv") and info.value.line == 6


def test_constant_temperature_clock():
    clock = constant_temperature_clock(20.0, 2.0)
    assert clock.days_at([0.0, 18.0, 1070.0]).tolist() == [0.0, 1.0, 1070.0 / 18.0]
    schedule = frame_schedule(3, clock=clock)
    assert np.allclose(schedule.day, schedule.thermal_time / 18.0)
    with pytest.raises(InputError, match="not above the base temperature"):
        constant_temperature_clock(0.0)


def test_a_short_weather_file_cannot_drive_a_whole_run(tmp_path):
    clock = weather_clock(read_weather(write(tmp_path, GOOD)))
    with pytest.raises(InputError, match="harvest ripeness") as info:
        frame_schedule(10, clock=clock)
    assert info.value.parameter == "weather"


@pytest.mark.parametrize("text, line, column, parameter, reason", [
    ("", 1, None, "weather", "empty weather file"),
    ("\n\n# only comments\n", 1, None, "weather", "empty weather file"),
    ("2024-06-01,10,20\n2024-06-02,10,20\n", 1, None, "weather", "missing header"),
    ("date,tmin\n2024-06-01,10\n", 1, None, "weather", "no tmax"),
    ("date,tmin,tmax\n", 1, None, "weather", "no data rows"),
    ("date,tmin,tmax\n2024-06-01,10\n", 2, None, "weather", "expected 3 comma-separated fields"),
    ("date,tmin,tmax\n2024-06-01,10,20\n06/02/2024,10,20\n", 3, 1, "date", "expected an ISO date"),
    ("date,tmin,tmax\n2024-06-01,ten,20\n", 2, 12, "tmin", "expected a temperature in degrees C, got 'ten'"),
    ("date,tmin,tmax\n2024-06-01,10,2O\n", 2, 15, "tmax", "got '2O'"),
    ("date,tmin,tmax\n2024-06-01,nan,20\n", 2, 12, "tmin", "between -60 and 60"),
    ("date,tmin,tmax\n2024-06-01,10,200\n", 2, 15, "tmax", "between -60 and 60"),
    ("date,tmin,tmax\n2024-06-01,25,20\n", 2, 12, "tmin", "tmin 25 is above tmax 20"),
    ("date,tmin,tmax\n2024-06-02,10,20\n2024-06-01,10,20\n", 3, 1, "date", "2024-06-01 comes before 2024-06-02"),
    ("date,tmin,tmax\n2024-06-01,10,20\n2024-06-01,10,20\n", 3, 1, "date", "2024-06-01 repeats"),
    ("date,tmin,tmax\n2024-06-01,10,20\n2024-06-04,10,20\n", 3, 1, "date",
     "missing days 2024-06-02 to 2024-06-03"),
    ("date,tmin,tmax\n2024-06-01,10,20\n2024-06-03,10,20\n", 3, 1, "date", "missing day 2024-06-02 "),
])
def test_bad_weather_is_refused_with_file_line_and_reason(tmp_path, text, line, column, parameter, reason):
    path = write(tmp_path, text)
    with pytest.raises(InputError) as info:
        read_weather(path)
    error = info.value
    assert error.path == str(path) and error.line == line and error.column == column
    assert error.parameter == parameter
    assert reason in error.message
    assert str(error).startswith(f"{path}:{line}")


def test_unreadable_file(tmp_path):
    with pytest.raises(InputError, match="cannot read weather file"):
        read_weather(tmp_path / "missing.csv")
