"""Models as data (issue 28): a model file by path, derived and compiled into the cache on first use.

M, c and G of a model file exogen does not ship against an independent numpy oracle of the chain's
kinematics (tests/chain_oracle.py); the cache under concurrent builders, a build killed with SIGKILL, a
truncated entry, no C compiler; a library compiled from another derivation refused.
"""
import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import numpy as np
import pytest

import exogen
from exogen import models
from exogen.models import build
from exogen.models import cache
from exogen.errors import ModelError

import chain_oracle

ROOT = Path(__file__).resolve().parents[1]
TWO_LINK = textwrap.dedent('''\
    name = "duo"
    description = "a two-link chain for the cache's tests"
    [[links]]
    name = "upper"
    mass = 4.0
    length = 0.45
    com = 0.2
    inertia = 0.07
    [[links]]
    name = "lower"
    mass = 2.5
    length = 0.4
    com = 0.17
    inertia = 0.03
    [[joints]]
    name = "hip"
    sign = 1
    [[joints]]
    name = "knee"
    sign = -1
    [interaction]
    link = "lower"
    point = "end"
    k = [[0.1, 0.1], [0.2, 0.2]]
    ''')
DUO = {"signs": [1, -1], "rest": [0.0, 0.0], "m": [4.0, 2.5], "l": [0.45, 0.4], "d": [0.2, 0.17],
       "I": [0.07, 0.03], "g": 9.81}
#: a child that loads the model file argv[1] and prints its library, M at a state and the oracle's
LOAD = ("import json, sys, numpy as np, exogen\n"
        "m = exogen.model(sys.argv[1])\n"
        "print(json.dumps({'library': str(m._libraries(None)), 'M': m.M([0.3, -0.7]).tolist()}))\n")


def child(model_file, cache_dir, **kw):
    env = {**os.environ, "EXOGEN_CACHE": str(cache_dir), **kw.pop("env", {})}
    return subprocess.Popen([sys.executable, "-c", LOAD, str(model_file)], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=env, **kw)


def entries(cache_dir):
    root = Path(cache_dir) / "models"
    return sorted(p.name for p in root.iterdir()) if root.exists() else []


@pytest.fixture(scope="module")
def leg3(tmp_path_factory):
    """The three-link model file, loaded by path in this process into a fresh cache."""
    folder = tmp_path_factory.mktemp("leg3")
    (folder / "leg3.toml").write_text(chain_oracle.THREE_LINK)
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("EXOGEN_CACHE", str(folder / "cache"))
        yield exogen.model(folder / "leg3.toml")


def test_a_model_file_by_path_agrees_with_the_chain_kinematics(leg3):
    """M, c, G of leg3.toml (built on first use) against the numpy oracle, 1000 random states, 1e-12."""
    rng = np.random.default_rng(28)
    for _ in range(1000):
        q, w = rng.uniform(-np.pi, np.pi, 3), rng.uniform(-4, 4, 3)
        for got, want in zip((leg3.M(q), leg3.c(q, w), leg3.G(q)), chain_oracle.terms(chain_oracle.LEG3, q, w)):
            assert np.abs(got - want).max() <= 1e-12 * max(np.abs(want).max(), 1.0), (q, w, got, want)


def test_a_scenario_names_a_model_file_beside_it(leg3, tmp_path):
    """model_file relative to the scenario file, and the same model loaded again from the cache."""
    model_file = Path(leg3.id)
    text = (ROOT / "scenarios" / "exo3-do-full-state.toml").read_text().replace(
        'model_file = "exo3"', f'model_file = "{os.path.relpath(model_file, tmp_path)}"')
    (tmp_path / "run.toml").write_text(text)
    sc = exogen.load_scenario(tmp_path / "run.toml", ["simulation.duration=2.0"])
    assert sc.model_file == str(model_file) and sc.n_joints == 3
    res = exogen.simulate(sc)
    assert np.all(np.isfinite(res.x)) and res.x.shape == (2001, 6)
    batch = exogen.simulate_batch(sc, np.repeat(sc.params()[None], 5), simd=True)
    assert np.allclose(batch.final_state, res.state[-1], rtol=1e-10, atol=1e-12)


def test_four_processes_building_one_new_model_end_with_one_entry(tmp_path):
    (tmp_path / "duo.toml").write_text(TWO_LINK)
    procs = [child(tmp_path / "duo.toml", tmp_path / "cache") for _ in range(4)]
    outs = [p.communicate(timeout=600) for p in procs]
    assert all(p.returncode == 0 for p in procs), [o[1][-2000:] for o in outs]
    got = [json.loads(o[0]) for o in outs]
    assert len({g["library"] for g in got}) == 1
    want = chain_oracle.terms(DUO, [0.3, -0.7], [0.0, 0.0])[0]
    assert all(np.abs(np.array(g["M"]) - want).max() < 1e-13 for g in got)
    names = entries(tmp_path / "cache")
    built = [n for n in names if not n.startswith(".")]
    assert len(built) == 1 and not [n for n in names if n.startswith(".tmp-")], names
    manifest = json.loads((tmp_path / "cache" / "models" / built[0] / "manifest.json").read_text())
    assert manifest["name"] == "duo" and "duo.so" in manifest["files"]


def test_a_build_killed_half_way_leaves_nothing_trusted(tmp_path):
    (tmp_path / "duo.toml").write_text(TWO_LINK)
    p = child(tmp_path / "duo.toml", tmp_path / "cache", start_new_session=True)
    root = tmp_path / "cache" / "models"
    deadline = time.monotonic() + 120
    while not any(n.startswith(".tmp-") for n in entries(tmp_path / "cache")) and time.monotonic() < deadline:
        time.sleep(0.05)
    time.sleep(1.0)                                         # the derivation under way
    os.killpg(p.pid, signal.SIGKILL)
    p.communicate()
    assert p.returncode == -signal.SIGKILL
    assert not [n for n in entries(tmp_path / "cache") if not n.startswith(".")], "a killed build left an entry"
    again = child(tmp_path / "duo.toml", tmp_path / "cache")
    out, err = again.communicate(timeout=600)
    assert again.returncode == 0, err[-2000:]
    names = entries(tmp_path / "cache")
    assert not [n for n in names if n.startswith(".tmp-")], names
    assert Path(json.loads(out)["library"]).parent.parent == root


def test_a_truncated_entry_is_rebuilt(tmp_path):
    (tmp_path / "duo.toml").write_text(TWO_LINK)
    first = child(tmp_path / "duo.toml", tmp_path / "cache")
    out, err = first.communicate(timeout=600)
    assert first.returncode == 0, err
    lib = Path(json.loads(out)["library"])
    size = lib.stat().st_size
    with open(lib, "r+b") as f:
        f.truncate(size // 2)
    again = child(tmp_path / "duo.toml", tmp_path / "cache")
    out, err = again.communicate(timeout=600)
    assert again.returncode == 0, err[-2000:]
    assert json.loads(out)["library"] == str(lib) and lib.stat().st_size == size


def test_no_c_compiler_is_one_line_saying_what_to_install(tmp_path):
    (tmp_path / "duo.toml").write_text(TWO_LINK)
    (tmp_path / "s.toml").write_text('name = "duo-run"\nmodel_file = "duo.toml"\n')
    env = {k: v for k, v in os.environ.items() if k != "CC"}
    env.update(PATH=str(tmp_path / "empty"), EXOGEN_CACHE=str(tmp_path / "cache"))
    res = subprocess.run([sys.executable, "-m", "exogen.run", str(tmp_path / "s.toml"), "--out", str(tmp_path / "o")],
                         capture_output=True, text=True, env=env, cwd=tmp_path)
    assert res.returncode == 2 and res.stdout == "", res
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and "no C compiler" in lines[0] and "apt-get install gcc" in lines[0], lines
    assert not (tmp_path / "o").exists() and not [n for n in entries(tmp_path / "cache") if not n.startswith(".")]


def test_a_bad_model_file_is_one_line_before_anything_compiles(tmp_path, monkeypatch):
    (tmp_path / "duo.toml").write_text(TWO_LINK.replace("mass = 2.5", "mass = -2.5"))
    monkeypatch.setenv("EXOGEN_CACHE", str(tmp_path / "cache"))
    with pytest.raises(ModelError, match=r"duo.toml: link 2 \(lower\): mass: must be a finite number > 0"):
        exogen.model(tmp_path / "duo.toml")
    assert not (tmp_path / "cache").exists()


def test_a_library_of_another_derivation_is_refused():
    """The shipped exo2 library against a metadata hash it was not compiled from: one line saying how."""
    m = exogen.model("exo2")
    with pytest.raises(build.BuildError, match="compiled from another derivation.*make install"):
        build.load_kernels(models.BUILT / "exo2.so", "0" * 64, models.REBUILD)
    assert build.load_kernels(models.BUILT / "exo2.so", m.hash, models.REBUILD).hash == m.hash


def test_cache_clear_removes_only_what_exogen_wrote(tmp_path, monkeypatch):
    monkeypatch.setenv("EXOGEN_CACHE", str(tmp_path))
    root = tmp_path / "models"
    (root / f"duo-{'a' * 32}").mkdir(parents=True)
    (root / f"duo-{'a' * 32}" / "manifest.json").write_text("{}")
    (root / ".tmp-duo-x-1-2").mkdir()
    (root / f".duo-{'a' * 32}.lock").write_text("")
    (root / "notes.txt").write_text("mine")
    (root / "mine").mkdir()
    assert cache.clear() == 3
    assert sorted(p.name for p in root.iterdir()) == ["mine", "notes.txt"]


def test_every_feature_takes_a_model_file_by_path(leg3, tmp_path):
    """exogen.symbolic, controller_sources, linearize, the FMU and a sweep on leg3.toml, as on a shipped model:
    each against an independent value (the oracle, the scenario's own run)."""
    sym = exogen.symbolic(leg3.id)
    q = np.array([0.4, -0.9, 0.2])
    subs = dict(zip(sym.q, q)) | dict(zip(sym.params, [*chain_oracle.LEG3["m"], *chain_oracle.LEG3["l"],
                                                       *chain_oracle.LEG3["d"], 0.0, 0.0, 0.0,
                                                       *chain_oracle.LEG3["I"], 9.81]))
    M = np.array(sym.M.evalf(subs=subs), dtype=float)
    assert np.abs(M - chain_oracle.terms(chain_oracle.LEG3, q, np.zeros(3))[0]).max() < 1e-12
    names = sorted(p.name for p in exogen.controller_sources(leg3.id))
    assert names == ["leg3_controller.c", "leg3_controller.h", "leg3_controller_f32.c", "leg3_controller_f32.h"]
    (tmp_path / "leg3.toml").write_text(chain_oracle.THREE_LINK)
    text = (ROOT / "scenarios" / "exo3-hgo-do-fb.toml").read_text().replace('model_file = "exo3"',
                                                                            'model_file = "leg3.toml"')
    (tmp_path / "fb.toml").write_text(text)
    sc = exogen.load_scenario(tmp_path / "fb.toml", ["simulation.duration=2.0"])
    x = sc.initial_state()
    A = exogen.linearize(sc, 0.0, x)
    assert A.shape == (len(x), len(x)) and np.all(np.isfinite(A))
    from exogen import fmu
    path = fmu.build(sc.replace(["controller.rate_hz=1000"]), "controller", tmp_path / "leg3.fmu")
    assert Path(path).is_file() and Path(path).stat().st_size > 10_000
    (tmp_path / "sw.toml").write_text('name = "leg3-sweep"\nbase = "fb.toml"\n[[vary]]\nkey = "controller.alpha"\n'
                                      'dist = "grid"\nscale = "absolute"\nvalues = [4.0, 8.0]\n')
    result = exogen.sweep(tmp_path / "sw.toml", threads=1)
    assert len(result.rows) == 2 and result.rows[0] != result.rows[1]


def test_a_pickled_scenario_carries_its_model_file_to_a_machine_without_it(leg3, tmp_path, monkeypatch):
    """A Dask worker on another machine: the scenario's model file is not there; the unpickled scenario names
    a copy of the same bytes in the worker's own cache, and runs the same numbers."""
    import pickle
    work = tmp_path / "client"
    work.mkdir()
    (work / "leg3.toml").write_text(chain_oracle.THREE_LINK)
    text = (ROOT / "scenarios" / "exo3-do-full-state.toml").read_text().replace('model_file = "exo3"',
                                                                                'model_file = "leg3.toml"')
    (work / "s.toml").write_text(text)
    sc = exogen.load_scenario(work / "s.toml", ["simulation.duration=0.5"])
    want = exogen.simulate(sc).state
    blob = pickle.dumps(sc)
    (work / "leg3.toml").unlink()                                  # the worker's machine has no such file
    monkeypatch.setenv("EXOGEN_CACHE", str(tmp_path / "worker-cache"))
    there = pickle.loads(blob)
    assert there.model_file != sc.model_file and Path(there.model_file).read_text() == chain_oracle.THREE_LINK
    assert str(tmp_path / "worker-cache") in there.model_file
    assert np.array_equal(exogen.simulate(there).state, want)
