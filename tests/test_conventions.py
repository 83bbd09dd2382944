"""Where exogen meets other tools (issue 34): the resolved scenario.toml, netCDF, short metric windows, the CLIs'
names and versions, the package's metadata."""
import io
import shutil
import tomllib

import numpy as np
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


# --- netCDF -------------------------------------------------------------------------------------------------------

def netcdf_reserved():
    """Names scipy's netCDF writer (xarray's default engine) keeps on its file and variable objects."""
    from scipy.io import netcdf_file, netcdf_variable
    f = netcdf_file(io.BytesIO(), "w")
    f.createDimension("t", 1)
    v = f.createVariable("x", "d", ("t",))
    return set(vars(f)) | set(dir(netcdf_file)) | set(vars(v)) | set(dir(netcdf_variable))


def netcdf_safe(attrs):
    """The attributes netCDF stores as they are: str, int, float or 1-D number arrays; no name of the writer's."""
    for name, value in attrs.items():
        assert name not in netcdf_reserved() and not name.startswith("_"), name
        ok = isinstance(value, (str, int, float, np.number)) and not isinstance(value, (bool, np.bool_))
        ok = ok or (isinstance(value, np.ndarray) and value.ndim == 1 and value.dtype.kind in "iuf")
        assert ok, (name, value)


@pytest.mark.parametrize("engine", [None, "scipy"])
@pytest.mark.parametrize("name", ["hgo-do", "exo3-do-full-state"])
def test_to_xarray_writes_netcdf_and_reads_back(tmp_path, name, engine):
    xr = pytest.importorskip("xarray")
    pytest.importorskip("scipy")
    sc = exogen.load_scenario(name, ["simulation.duration=0.5"])
    ds = exogen.simulate(sc).to_xarray()
    netcdf_safe(ds.attrs)
    for var in ds.variables.values():
        netcdf_safe(var.attrs)
    path = tmp_path / "run.nc"
    ds.to_netcdf(path, engine=engine)
    with xr.open_dataset(path, engine=engine) as back:
        assert back.attrs == {"scenario": name, "model_file": sc.model_file, "model": "lagrangian",
                              "scenario_mode": sc.mode}
        assert list(back.data_vars) == list(ds.data_vars)
        for v in ds.variables:
            np.testing.assert_array_equal(back[v].to_numpy(), ds[v].to_numpy())
            assert back[v].attrs["units"] == ds[v].attrs["units"] != ""
