"""Designs of spica batch: CSV rows, TOML samples, and every bad design refused before a run (no Dask)."""

from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.stats import qmc

from spica.batch.design import read_design, sample_design
from spica.batch.runs import OUTPUTS, parse_outputs, plan_runs
from spica.cli import main
from spica.config import config_from_mapping
from spica.errors import InputError


def _write(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


def test_csv_rows_names_types_and_empty_cells(tmp_path):
    design = read_design(_write(tmp_path / "d.csv", "seed,SPIKELETS,weather.temperature,name,collisions.enabled\n"
                                                     "1,16,18.5,first,False\n\n2,,20,,\n"))
    assert [run.name for run in design.runs] == ["first", "run-2"]
    assert design.columns == ("seed", "SPIKELETS", "weather.temperature", "collisions.enabled")
    first, second = design.runs
    assert first.values == {"seed": 1, "SPIKELETS": 16, "weather.temperature": 18.5, "collisions.enabled": False}
    assert type(first.values["SPIKELETS"]) is int and type(first.values["weather.temperature"]) is float
    assert second.values == {"seed": 2, "weather.temperature": 20}  # an empty cell keeps the default
    assert (first.line, second.line) == (2, 4)


def test_plan_maps_columns_to_the_configuration(tmp_path):
    design = read_design(_write(tmp_path / "d.csv", "name,seed,AWNED,development.base_temperature,"
                                                     "collisions.enabled\na,7,0,2.5,false\n"))
    (task,) = plan_runs(design, tmp_path / "out", frames=6, quality="draft", render=False)
    assert task.folder == str((tmp_path / "out" / "runs" / "a").resolve())
    config = config_from_mapping(task.settings)
    assert config["run.seed"] == 7 and config["run.frames"] == 6 and config["run.quality"] == "draft"
    assert config["outputs.render"] is False and config["collisions.enabled"] is False
    assert config.lsystem_parameters == {"AWNED": 0.0}
    assert config.development.base_temperature == 2.5
    # nothing set that the design and options do not set
    assert config.development.heading_to_anthesis == config_from_mapping({}).development.heading_to_anthesis


@settings(max_examples=25)
@given(n=st.integers(1, 40), seed=st.integers(0, 2**32), low=st.integers(-5, 30), width=st.integers(1, 20),
       method=st.sampled_from(["sobol", "lhs"]))
def test_sampled_integers_stay_integers_in_range_and_floats_follow_qmc(n, seed, low, width, method):
    design = sample_design(method, n, {"SPIKELETS": (low, low + width), "weather.temperature": (10.0, 25.0)},
                           seed=seed)
    assert [run.name for run in design.runs] == [f"run-{i}" for i in range(1, n + 1)]
    whole = [run.values["SPIKELETS"] for run in design.runs]
    assert all(type(v) is int and low <= v <= low + width for v in whole)
    # the float column is the scrambled qmc point itself, scaled: check against scipy's sampler
    rng = np.random.default_rng(seed)
    sampler = qmc.Sobol(2, scramble=True, rng=rng) if method == "sobol" else qmc.LatinHypercube(2, rng=rng)
    with pytest.warns(UserWarning) if method == "sobol" and n & (n - 1) else _nothing():
        unit = sampler.random(n)
    assert np.allclose([run.values["weather.temperature"] for run in design.runs], 10 + 15 * unit[:, 1])
    assert whole == [min(low + int(np.floor(u * (width + 1))), low + width) for u in unit[:, 0]]
    if method == "lhs" and n >= width + 1:
        # LHS stratifies each axis into n bins: every whole number of the range is drawn
        assert set(whole) == set(range(low, low + width + 1))


class _nothing:
    def __enter__(self):
        return self

    def __exit__(self, *exc):
        return False


def test_toml_grid_and_fixed(tmp_path):
    path = _write(tmp_path / "d.toml", '[sample]\nmethod = "grid"\nn = 3\n\n[sample.parameters]\n'
                                        "SPIKELETS = [16, 17]\ndevelopment.base_temperature = [0.0, 4.0]\n\n"
                                        "[fixed]\nAWNED = 0\nseed = 5\n")
    design = read_design(path)
    values = [dict(run.values) for run in design.runs]
    # an integer range with fewer whole numbers than levels gives each once: 2 x 3 runs
    assert values == [{"SPIKELETS": s, "development.base_temperature": t, "AWNED": 0, "seed": 5}
                      for s in (16, 17) for t in (0.0, 2.0, 4.0)]
    assert design.sample["method"] == "grid" and design.lines["SPIKELETS"] == 6
    assert design.lines["development.base_temperature"] == 7
    # the same file gives the same runs
    assert read_design(path).runs == design.runs


def test_outputs_names():
    assert parse_outputs("npz") == ("ear_frames.npz", "traits.csv")
    assert parse_outputs("glb, npz,traits") == ("ear_frames.npz", "traits.csv", "ear.glb")
    assert parse_outputs(None) is None
    assert set(parse_outputs(",".join(OUTPUTS))) == set(OUTPUTS.values())
    with pytest.raises(InputError, match="unknown output 'npzz'; did you mean 'npz'"):
        parse_outputs("npzz")


BAD_DESIGNS = [
    ("unknown.csv", "name,seed,SPIKELETZ\na,1,16\n", "unknown.csv:1: SPIKELETZ: unknown parameter; did you mean 'SPIKELETS'?"),
    ("dotted.csv", "seed,development.base_temperatur\n1,2\n",
     "dotted.csv:1: development.base_temperatur: unknown configuration key; did you mean 'development.base_temperature'?"),
    ("value.csv", "name,seed\na,1\nb,-4\n", "value.csv:3: seed: expected at least 0, got -4"),
    ("text.csv", "name,weather.temperature\na,warm\n", "text.csv:2: weather.temperature: expected a number, got 'warm'"),
    ("range.csv", "name,weather.temperature\na,90\n", "range.csv:2: weather.temperature: expected at most 45 degC, got 90"),
    ("lsys.csv", "name,SPIKELETS\na,16\nb,2.5\n", "lsys.csv:3: SPIKELETS: the model cannot be derived with these values: "
     "expected a whole number of steps from 0 to 100000, got 4.5 (model default_ear.lsys, line"),
    ("duplicate.csv", "name,seed\na,1\nb,2\na,3\n", "duplicate.csv:4: name: duplicate run name 'a' (first on line 2)"),
    ("ragged.csv", "name,seed\na,1,9\n", "ragged.csv:2: malformed CSV: expected 2 fields, got 3"),
    ("quote.csv", 'name,seed\n"a,1\n', "quote.csv:2: malformed CSV: unexpected end of data"),
    ("badname.csv", "name,seed\n../x,1\n", "badname.csv:2: name: expected a run name of letters"),
    ("empty.csv", "name,seed\n", "empty.csv: the design has no runs"),
    ("nofile.csv", "name,weather.file\na,missing.csv\n", "nofile.csv:2: weather.file: no such file:"),
    ("broken.toml", "[sample\nmethod = 1\n", "broken.toml:1:8: malformed TOML:"),
    ("method.toml", '[sample]\nmethod = "sobl"\nn = 4\n[sample.parameters]\nSPIKELETS = [16, 20]\n',
     "method.toml:2: sample.method: expected one of sobol, lhs, grid, got 'sobl'"),
    ("toml-unknown.toml", '[sample]\nmethod = "lhs"\nn = 4\n[sample.parameters]\nSPIKELET = [16, 20]\n',
     "toml-unknown.toml:5: SPIKELET: unknown parameter; did you mean 'SPIKELETS'?"),
    ("toml-bounds.toml", '[sample]\nmethod = "lhs"\nn = 4\n[sample.parameters]\nweather.temperature = [20.0, 60.0]\n',
     "toml-bounds.toml:5: weather.temperature: expected at most 45 degC"),
    ("toml-range.toml", '[sample]\nmethod = "lhs"\nn = 4\n[sample.parameters]\nSPIKELETS = [20, 16]\n',
     "toml-range.toml:5: SPIKELETS: expected low < high"),
    ("toml-table.toml", '[sampel]\nmethod = "lhs"\n', "toml-table.toml:1: sampel: unknown table [sampel]; did you mean 'sample'?"),
    ("design.json", "{}", "design.json: DESIGN: expected a .csv or .toml design"),
]


@pytest.mark.parametrize("name, text, expected", BAD_DESIGNS, ids=[b[0] for b in BAD_DESIGNS])
def test_bad_designs_exit_2_with_one_line_and_run_nothing(tmp_path, capsys, monkeypatch, name, text, expected):
    import spica.batch.batch

    def no_cluster(*args, **kwargs):
        raise AssertionError("a cluster was opened for a bad design")

    monkeypatch.setattr(spica.batch.batch, "open_client", no_cluster)
    monkeypatch.chdir(tmp_path)
    _write(tmp_path / name, text)
    out = tmp_path / "out"
    assert main(["batch", name, "--out", str(out), "--frames", "6"]) == 2
    captured = capsys.readouterr()
    lines = captured.err.splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"spica: error: {expected}"), captured.err
    assert not out.exists()


def test_bad_options_exit_2(tmp_path, capsys):
    _write(tmp_path / "d.csv", "name,seed\na,1\n")
    assert main(["batch", str(tmp_path / "d.csv"), "--out", str(tmp_path / "out"), "--frames", "1"]) == 2
    assert capsys.readouterr().err.strip() == "spica: error: --frames: expected at least 2, got 1"
    assert main(["batch", str(tmp_path / "d.csv"), "--out", str(tmp_path / "out"), "--outputs", "npz,render"]) == 2
    assert "did you mean 'renders'" in capsys.readouterr().err
    # a folder that is not a batch is never written into
    (tmp_path / "other").mkdir()
    (tmp_path / "other" / "notes.txt").write_text("mine")
    assert main(["batch", str(tmp_path / "d.csv"), "--out", str(tmp_path / "other")]) == 2
    assert "not a spica batch folder" in capsys.readouterr().err
    assert sorted(p.name for p in (tmp_path / "other").iterdir()) == ["notes.txt"]


@pytest.mark.parametrize("name", ["batch-seeds.csv", "batch-sobol.toml"])
def test_the_example_designs_are_valid(name, tmp_path):
    path = Path(__file__).resolve().parents[1] / "examples" / name
    design = read_design(path)
    tasks = plan_runs(design, tmp_path / "out", frames=6, quality="draft", render=False)
    assert len(tasks) == len(design.runs) >= 6
    if name.endswith(".toml"):
        assert all(type(run.values["SPIKELETS"]) is int and 14 <= run.values["SPIKELETS"] <= 24
                   for run in design.runs)
