"""Where exogen meets other tools (issue 34): the resolved scenario.toml, netCDF, short metric windows, the CLIs'
names and versions, the package's metadata."""
import importlib.metadata
import io
import json
import os
import re
import shutil
import subprocess
import sys
import tomllib
from pathlib import Path

import numpy as np
import pytest

import exogen
from exogen.errors import ShortWindowWarning
from exogen.results.metrics import metrics
from exogen.run import main
from exogen.scenario.file import scenario_dir

ROOT = Path(__file__).resolve().parents[1]
TRICKY = 'a "quoted" word, a back\\slash,\na second line, a tab\t and an accent: é'


@pytest.mark.parametrize("name", exogen.available())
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
            if key == "model_file" and v.endswith(".toml"):        # a path: resolved against the scenario's folder
                assert Path(got) == (Path(str(source)).parent / v).resolve(), (key, got)
                continue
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


# --- short metric windows ----------------------------------------------------------------------------------------

def trapezoid(t, e):
    """IAE by the trapezoid rule, written out here (not exogen's compiled routine)."""
    return [float(np.sum(0.5 * np.diff(t) * (np.abs(e[1:, j]) + np.abs(e[:-1, j])))) for j in range(e.shape[1])]


def test_run_with_a_one_sample_window_gives_nan_and_a_note(tmp_path, capsys):
    # hgo-do's t_on is 10 s: a 10 s run has one sample in the window t >= t_on
    assert main(["hgo-do", "--set", "simulation.duration=10.0", "--out", str(tmp_path)]) == 0
    out, err = capsys.readouterr()
    rows = [line.split() for line in out.splitlines() if line.startswith("  after_t_on")]
    assert len(rows) == 6 and all(r[-3:] == ["nan", "nan", "nan"] for r in rows)
    notes = [line for line in out.splitlines() if "note:" in line]
    assert len(notes) == 3 and all("1 sample" in n and "NaN" in n for n in notes)
    warned = err.strip().splitlines()
    assert len(warned) == 1 and warned[0].startswith("warning: ") and "1 sample" in warned[0]
    m = json.loads((tmp_path / "hgo-do" / "metrics.json").read_text())
    assert m.pop("schema_version") == 2 and set(m) == {"tracking", "velocity_estimate", "disturbance_estimate"}
    for channel, windows in m.items():
        assert windows["after_t_on"]["iae"] == windows["after_t_on"]["rmse"] == [None, None], channel
        assert "1 sample" in windows["after_t_on"]["note"]
        assert all(v > 0 for v in windows["whole_run"]["iae"]) and "note" not in windows["whole_run"]


def test_a_two_sample_window_has_its_metrics(tmp_path, capsys):
    assert main(["hgo-do", "--set", "simulation.duration=10.001", "--out", str(tmp_path), "--quiet"]) == 0
    assert capsys.readouterr().err == ""
    d = tmp_path / "hgo-do"
    m = json.loads((d / "metrics.json").read_text())["tracking"]["after_t_on"]
    npz = np.load(d / "trajectory.npz")
    t, e = npz["t"][-2:], npz["x"][-2:, 0::2] - npz["x_ref"][-2:, 0::2]
    assert t[0] == pytest.approx(10.0) and "note" not in m
    np.testing.assert_allclose(m["iae"], trapezoid(t, e), rtol=1e-12)
    np.testing.assert_allclose(m["rmse"], np.sqrt(np.mean(e ** 2, axis=0)), rtol=1e-12)


def test_library_metrics_of_an_empty_window_warn():
    res = exogen.simulate(exogen.load_scenario("do-full-state", ["simulation.duration=1.0"]))   # t_on = 10 s
    with pytest.warns(ShortWindowWarning, match="0 samples"):
        m = metrics(res)
    assert m.pop("schema_version") == 2 and set(m) == {"tracking", "disturbance_estimate"}
    for windows in m.values():
        assert np.isnan(windows["after_t_on"]["ise"]).all() and np.isfinite(windows["whole_run"]["ise"]).all()


def test_batch_runs_with_a_short_window_have_nan_metrics_after_t_on():
    sc = exogen.load_scenario("hgo-do-fb", ["simulation.duration=10.0"])           # t_on = 10 s: one sample
    p = np.repeat(sc.params()[None], 4)
    p["t_on"][[1, 3]] = 9.0, 9.999                                                  # 1001 and 2 samples
    with pytest.warns(ShortWindowWarning, match="2 of 4 runs"):
        b = exogen.simulate_batch(sc, p)
    for name in ("iae_on", "ise_on", "rmse_on"):
        on = getattr(b, name)
        assert np.isnan(on[[0, 2]]).all() and np.isfinite(on[[1, 3]]).all() and (on[[1, 3]] > 0).all(), name
    assert np.isfinite(b.iae).all() and np.isfinite(b.rmse).all()
    one = exogen.simulate(sc.replace(["disturbance.t_on=9.999"]))
    np.testing.assert_allclose(b.iae_on[3], trapezoid(one.t[-2:], one.error[-2:]), rtol=1e-12)


@pytest.mark.parametrize("name, cited", [("hgo-do", True), ("do-full-state", True), ("hgo-do-fb", False),
                                         ("exo3-hgo-do-fb", False)])
def test_table_2_is_cited_beside_the_papers_scenarios_only(tmp_path, capsys, name, cited):
    assert main([name, "--set", "simulation.duration=10.5", "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert ("paper Table 2" in out) == cited
    assert "disturbance_estimate: tau_d - tauhat_d [N m]" in out


# --- the command lines and the package's metadata ------------------------------------------------------------------

def script(name):
    path = Path(sys.executable).parent / name
    if not path.exists():
        pytest.skip(f"{name}: no console script beside {sys.executable} (not installed with pip)")
    return str(path)


@pytest.mark.parametrize("name, module", [("exogen-run", "exogen.run"), ("exogen-sweep", "exogen.sweep"),
                                          ("exogen-cache", "exogen.cache_cli"), ("exogen-fmu", "exogen.fmu"),
                                          ("exogen-derive", "exogen.derive"), ("exogen-urdf", None)])
def test_every_console_script_prints_its_version(name, module):
    version = importlib.metadata.version("exogen")          # the installed metadata, not exogen.__version__
    cmds = [[script(name), "--version"]] + ([[sys.executable, "-m", module, "--version"]] if module else [])
    for cmd in cmds:
        res = subprocess.run(cmd, capture_output=True, text=True)
        assert res.returncode == 0 and res.stdout.split()[-1] == version and res.stderr == "", cmd


def test_exogen_run_names_itself_as_it_was_called():
    res = subprocess.run([script("exogen-run"), "--help"], capture_output=True, text=True)
    assert res.returncode == 0 and res.stdout.startswith("usage: exogen-run [-h] [--version]")
    res = subprocess.run([script("exogen-run"), "--set"], capture_output=True, text=True)
    assert res.returncode == 2 and res.stderr.strip().endswith("(see exogen-run --help)")
    res = subprocess.run([sys.executable, "-m", "exogen.run", "--help"], capture_output=True, text=True)
    assert res.stdout.startswith("usage: python -m exogen.run ")


def test_metadata_classifiers():
    meta = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    classifiers = meta["classifiers"]
    trove = pytest.importorskip("trove_classifiers")
    assert set(classifiers) <= trove.classifiers
    assert ("Typing :: Typed" in classifiers) == (ROOT / "src" / "exogen" / "py.typed").exists()
    lowest = meta["requires-python"].removeprefix(">=")
    assert f"Programming Language :: Python :: {lowest}" in classifiers


def test_the_sdist_carries_every_file_the_readme_links():
    """MANIFEST.in, applied as setuptools' sdist applies it to the files git keeps, takes every target of
    the README's relative links (and the figures the docs show)."""
    from setuptools._distutils.filelist import FileList
    listed = subprocess.run(["git", "-C", str(ROOT), "ls-files", "--cached", "--others", "--exclude-standard"], capture_output=True, text=True)
    if listed.returncode != 0:
        pytest.skip("not a git checkout")
    files = FileList()
    files.allfiles = listed.stdout.split()
    for line in (ROOT / "MANIFEST.in").read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            files.process_template_line(line)
    links = re.findall(r"\]\(([^)#:]+)(?:#[^)]*)?\)", (ROOT / "README.md").read_text())
    figures = [f"docs/{m}" for m in re.findall(r"\]\((figures/[^)]+)\)", (ROOT / "docs" / "guide.md").read_text())]
    assert len(links) > 10 and figures
    missing = sorted(set(links + figures) - set(files.files))
    assert not missing, missing
    assert "src/exogen/py.typed" in files.files


# --- make embedded-size --------------------------------------------------------------------------------------------

SIZE_TABLE = ROOT / "examples" / "embedded" / "size-table.sh"
#: a stand-in for arm-none-eabi-gcc: -dumpversion, or an empty object and a stack-usage file at -o's path
FAKE_CC = """#!/bin/sh
if [ "$1" = -dumpversion ]; then echo 13.2.1; exit 0; fi
{fail}
while [ $# -gt 0 ]; do if [ "$1" = -o ]; then obj=$2; fi; shift; done
: > "$obj"
printf 'x.c:1:1:exo_controller_step\\t48\\tstatic\\nx.c:2:1:exo_ctrl_observe\\t16\\tstatic\\n' > "${{obj%.o}}.su"
"""
FAKE_SIZE = "#!/bin/sh\nprintf '   text\\t   data\\t    bss\\t    dec\\t    hex\\tfilename\\n   1234\\t      0\\t      0\\t   1234\\t    4d2\\tx.o\\n'\n"


def size_table(tmp_path, cc, size):
    env = {**os.environ, "ARM_CC": str(cc), "ARM_SIZE": str(size)}
    return subprocess.run(["sh", str(SIZE_TABLE), str(tmp_path / "out" / "sizes.md"), str(tmp_path / "m4")],
                          cwd=ROOT, env=env, capture_output=True, text=True)


def tool(path, text):
    path.write_text(text)
    path.chmod(0o755)
    return path


def test_size_table_without_the_toolchain_says_what_to_install_and_writes_nothing(tmp_path):
    res = size_table(tmp_path, tmp_path / "no-such-gcc", tmp_path / "no-such-size")
    assert res.returncode != 0 and res.stdout == ""
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and "no-such-gcc not found" in lines[0] and "apt-get install gcc-arm-none-eabi" in lines[0]
    assert list(tmp_path.iterdir()) == []


def test_size_table_failing_midway_keeps_the_old_table_and_no_temporary(tmp_path):
    (tmp_path / "out").mkdir()
    (tmp_path / "out" / "sizes.md").write_text("the old table\n")
    res = size_table(tmp_path, tool(tmp_path / "cc", FAKE_CC.format(fail="exit 1")), tool(tmp_path / "size", FAKE_SIZE))
    assert res.returncode != 0
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["sizes.md"]
    assert (tmp_path / "out" / "sizes.md").read_text() == "the old table\n"


def test_size_table_with_a_toolchain_writes_a_row_per_model_and_build(tmp_path):
    res = size_table(tmp_path, tool(tmp_path / "cc", FAKE_CC.format(fail="")), tool(tmp_path / "size", FAKE_SIZE))
    assert res.returncode == 0, res.stderr
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["sizes.md"]
    table = [r for r in (tmp_path / "out" / "sizes.md").read_text().splitlines() if r.startswith("|")]
    assert table[0].startswith("| model | joints |")
    rows = table[2:]
    models = sorted(p.stem for p in (ROOT / "models").glob("*.toml"))
    assert [r.split(" | ")[0][2:] for r in rows] == [m for m in models for _ in (0, 1)]
    assert all(r.endswith("| 1234 | 0 | 0 | 64 |") for r in rows)
