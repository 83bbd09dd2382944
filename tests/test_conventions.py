"""Where exogen meets other tools (issue 34): the resolved scenario.toml, netCDF, short metric windows, the CLIs'
names and versions, the package's metadata."""
import shutil
import tomllib

import pytest

import exogen
from exogen.scenario import scenario_dir

TRICKY = 'a "quoted" word, a back\\slash,\na second line, a tab\t and an accent: é'


@pytest.mark.parametrize("name", [n for n in exogen.available()])
def test_resolved_toml_reloads_to_the_same_scenario(tmp_path, name):
    source = scenario_dir() / f"{name}.toml"
    for extra in scenario_dir().glob(f"{name}*.csv"):     # a table reference's file, beside the scenario
        shutil.copy(extra, tmp_path)
    sc = exogen.load_scenario(name)
    text = sc.to_toml()
    path = tmp_path / "scenario.toml"
    path.write_text(text)
    again = exogen.load_scenario(path)
    assert again.to_toml() == text
    assert again.params().tobytes() == sc.params().tobytes()
    # every key the source file states is in the resolved file with the source's value (one number given
    # for all joints written out per joint)
    written, given = tomllib.loads(text), tomllib.loads(source.read_text())
    for key, value in given.items():
        for sub, v in (value.items() if isinstance(value, dict) else [(None, value)]):
            got = written[key] if sub is None else written[key][sub]
            assert got == (v if isinstance(got, type(v)) else [v] * len(got)), (key, sub)


def test_resolved_toml_keeps_any_string_and_whole_numbers(tmp_path):
    sc = exogen.load_scenario("hgo-do-fb", {"description": TRICKY, "controller": {"rate_hz": 1000.0},
                                            "sensor": {"noise_std_rad": 1e-3, "seed": 7}})
    doc = tomllib.loads(sc.to_toml())
    assert doc["description"] == TRICKY
    assert doc["sensor"] == {"noise_std_rad": 1e-3, "seed": 7}
    path = tmp_path / "scenario.toml"
    path.write_text(sc.to_toml())
    assert exogen.load_scenario(path).data["description"] == TRICKY
