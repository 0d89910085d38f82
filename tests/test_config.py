import tomllib

import pytest

from spica.config import SETTINGS, config_from_mapping, default_config_text, load_config
from spica.errors import InputError
from spica.phenology.parameters import DevelopmentParameters


def test_default_text_parses_back_to_the_defaults():
    config = config_from_mapping(tomllib.loads(default_config_text({"N_SPIKELETS": 20})))
    for setting in SETTINGS:
        assert config[f"{setting.section}.{setting.key}"] == setting.default
    assert config.development == DevelopmentParameters()
    assert config.lsystem_parameters == {}  # the model defaults are shown commented out


def test_every_key_is_documented_with_a_unit():
    text = default_config_text()
    for setting in SETTINGS:
        assert f"{setting.key} = " in text
        assert f"[{setting.unit}]" in text


def test_values_are_read_and_relative_paths_resolve_against_the_file(tmp_path):
    path = tmp_path / "run.toml"
    path.write_text('[run]\nseed = 7\nframes = 12\n[lsystem]\nfile = "models/ear.lsys"\n'
                    '[lsystem.parameters]\nN_SPIKELETS = 18\n[development]\nheading_to_anthesis = 120\n')
    config = load_config(path)
    assert config["run.seed"] == 7 and config["run.frames"] == 12
    assert config.lsystem_parameters == {"N_SPIKELETS": 18.0}
    assert config.development.heading_to_anthesis == 120.0
    assert config.resolve_path(config["lsystem.file"]) == tmp_path / "models" / "ear.lsys"


@pytest.mark.parametrize("text, line, message", [
    ("[run]\nseed = 1\nframez = 10\n", 3, "unknown key; did you mean 'frames'?"),
    ("[runn]\nseed = 1\n", 1, "unknown section [runn]; did you mean 'run'?"),
    ("[run]\nframes = \"ten\"\n", 2, "expected a whole number"),
    ("[run]\nframes = 1\n", 2, "expected at least 2"),
    ("[run]\nquality = \"ultra\"\n", 2, "expected one of draft, normal, fine"),
    ("[collisions]\nenabled = 1\n", 2, "expected true or false"),
    ("[weather]\n\ntemperature = 99\n", 3, "expected at most 45"),
    ("[run]\nseed = = 3\n", 2, "malformed TOML"),
    ("[development]\nheading_to_anthesiss = 100\n", 2, "heading_to_anthesis"),
    ("[lsystem.parameters]\nN = \"many\"\n", 2, "expected a number"),
    ("[collisions]\npress = true\npress_shape = \"flat\"\n", 3, "expected one of flatten, plane, squash, got 'flat'"),
])
def test_bad_config_names_file_line_and_key(tmp_path, text, line, message):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    with pytest.raises(InputError) as error:
        load_config(path)
    assert message in str(error.value)
    assert error.value.line == line and str(error.value).startswith(f"{path}:{line}")


def test_overrides_are_validated():
    config = config_from_mapping({})
    assert config.with_values(run__frames=5)["run.frames"] == 5
    with pytest.raises(InputError, match="run.frames"):
        config.with_values(run__frames=0)


def test_user_key_poses_are_read_and_checked(tmp_path):
    path = tmp_path / "run.toml"
    path.write_text('[key_poses.floret]\nfiles = ["a.s", "b.s"]\ntimes = [-100, 400]\nunit = 2\n')
    poses = load_config(path).key_poses["floret"]
    assert poses.files == (str(tmp_path / "a.s"), str(tmp_path / "b.s")) and poses.times == (-100.0, 400.0)
    assert poses.unit == 2.0
    for body, message in [('[key_poses.florett]\nfiles = ["a.s", "b.s"]\ntimes = [0, 1]\n', "did you mean 'floret'"),
                          ('[key_poses.floret]\nfiles = ["a.s"]\ntimes = [0]\n', "at least 2"),
                          ('[key_poses.floret]\nfiles = ["a.s", "b.s"]\ntimes = [5, 1]\n', "increasing"),
                          ('[key_poses.floret]\nfiles = ["a.s", "b.s"]\ntimes = [0, 1]\nunits = 2\n', "did you mean 'unit'")]:
        path.write_text(body)
        with pytest.raises(InputError, match=message) as error:
            load_config(path)
        assert error.value.line is not None


def test_spica_config_prints_the_full_default_configuration(capsys):
    from spica.cli import main
    from spica.lsystem import default_ear_model

    assert main(["config"]) == 0
    text = capsys.readouterr().out
    config = config_from_mapping(tomllib.loads(text))
    assert config.development == DevelopmentParameters() and config["run.frames"] == 100
    for name, value in default_ear_model().parameters.items():
        assert f"# {name} = {float(value)!r}" in text


def test_press_shape_defaults_to_flatten_and_is_explained_in_spica_config(tmp_path, capsys):
    """``collisions.press_shape``: "flatten" unless set, "squash" and "plane" read from a file, and
    ``spica config`` says what each costs (flatten and squash never fold, squash encloses less, plane
    can fold)."""
    from spica.cli import main

    assert config_from_mapping({})["collisions.press_shape"] == "flatten"
    for shape in ("squash", "plane"):
        path = tmp_path / f"{shape}.toml"
        path.write_text(f'[collisions]\npress_shape = "{shape}"\n')
        assert load_config(path)["collisions.press_shape"] == shape
    assert main(["config"]) == 0
    lines = capsys.readouterr().out.splitlines()
    index = lines.index('press_shape = "flatten"')
    comment = lines[index - 1]
    assert comment.startswith("# ") and comment.endswith("[-]; one of flatten, plane, squash")
    assert all(words in comment for words in ("never folds", "less volume", "can fold", "calibrated under"))
