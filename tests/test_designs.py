"""Sweep designs (Latin hypercube, Sobol, Halton; scipy.stats.qmc) and Sobol sensitivity indices (issue 34 item 7),
the indices against the Ishigami function's published values."""
import importlib
import json
import math

import numpy as np
import pytest

pytest.importorskip("scipy.stats")
pytest.importorskip("SALib")

from exogen.errors import ScenarioError, UsageError  # noqa: E402
from exogen.sweep.__main__ import main  # noqa: E402

sw = importlib.import_module("exogen.sweep")             # the module (exogen.sweep is also the function)
designs = importlib.import_module("exogen.sweep.designs")

SHORT = ["simulation.duration=11.0"]
#: Ishigami's function, a = 7, b = 0.1, on (-pi, pi)^3, and its published indices (Saltelli et al. 2008, sec. 4.7;
#: Sobol' & Levitan 1999): S1 = 0.3139, 0.4424, 0; ST = 0.5576, 0.4424, 0.2437
S1 = [0.3139, 0.4424, 0.0]
ST = [0.5576, 0.4424, 0.2437]


def ishigami(x1, x2, x3, a=7.0, b=0.1):
    return np.sin(x1) + a * np.sin(x2) ** 2 + b * x3 ** 4 * np.sin(x1)


def spec(**kw):
    doc = {"base": "hgo-do-fb", "set": SHORT, "samples": 16, "seed": 2,
           "vary": [{"key": "plant.m", "dist": "uniform", "low": 0.8, "high": 1.2}], **kw}
    return sw.parse_spec(doc)


def test_sobol_indices_of_the_ishigami_function_through_the_sweep():
    """Three entries drawn by the sweep (reference.offset per joint, disturbance.t_on) on (-pi, pi), absolute;
    each row's metric is Ishigami's function of the row's inputs: the sweep's indices are the published ones."""
    box = {"dist": "uniform", "scale": "absolute", "low": -math.pi, "high": math.pi}
    sp = sw.parse_spec({"base": "hgo-do-fb", "samples": 2 ** 13, "seed": 5, "sensitivity": True,
                        "vary": [{"key": "reference.offset", **box}, {"key": "disturbance.t_on", **box}]})
    assert sw.entries(sp) == ["reference.offset1", "reference.offset2", "disturbance.t_on"]
    inputs = sw.draws(sp)
    assert len(inputs) == sw.n_samples(sp) == 2 ** 13 * 5
    x = np.array([[*s["reference.offset"], s["disturbance.t_on"]] for s in inputs])
    assert np.all(np.abs(x) < math.pi)
    y = ishigami(*x.T)
    rows = [{"sample": i, "status": "ok", **{f"{m}{j}": float(v) for m in sw.METRICS for j in (1, 2)}}
            for i, v in enumerate(y)]
    got = sw.sensitivity(sp, rows)
    assert got["inputs"] == sw.entries(sp)
    ix = got["metrics"]["rmse_on1"]
    s1 = [ix["S1"][n] for n in got["inputs"]]
    st = [ix["ST"][n] for n in got["inputs"]]
    # 40,960 runs: the estimators' standard error is ~0.01 here (their bootstrap says so: S1_conf, ST_conf)
    np.testing.assert_allclose(s1, S1, atol=0.02)
    np.testing.assert_allclose(st, ST, atol=0.02)
    assert all(abs(s - p) <= 2 * ix["S1_conf"][n] for s, p, n in zip(s1, S1, got["inputs"]))
    # a sample that did not finish: no indices, a note
    rows[3]["status"] = "diverged"
    assert "1 of 40960 samples" in sw.sensitivity(sp, rows)["note"]


def test_saltelli_rows_are_a_b_and_a_with_one_column_of_b():
    sp = spec(sensitivity=True, samples=8)
    x = np.array([s["plant.m"] for s in sw.draws(sp)]).reshape(8, 4, 2)     # per base point: A, AB1, AB2, B
    a, ab1, ab2, b = x[:, 0], x[:, 1], x[:, 2], x[:, 3]
    assert np.array_equal(ab1[:, 0], b[:, 0]) and np.array_equal(ab1[:, 1], a[:, 1])
    assert np.array_equal(ab2[:, 1], b[:, 1]) and np.array_equal(ab2[:, 0], a[:, 0])
    assert not np.any(a == b)


@pytest.mark.parametrize("design", ["lhs", "sobol"])
def test_latin_hypercube_and_sobol_points_fill_every_stratum(design):
    """n points of a Latin hypercube, or 2^m scrambled Sobol points, put one point in each 1/n slice of every
    entry's range (the property that makes them better than n random draws)."""
    n = 32
    sp = spec(design=design, samples=n)
    base = np.array(sp.base.data["plant"]["m"] if "m" in sp.base.data.get("plant", {}) else sp.base.parameters["m"])
    factor = np.array([s["plant.m"] for s in sw.draws(sp)]) / base          # relative: in (0.8, 1.2)
    u = (factor - 0.8) / 0.4
    for col in u.T:
        assert sorted(np.floor(col * n).astype(int)) == list(range(n))
    again = np.array([s["plant.m"] for s in sw.draws(spec(design=design, samples=n))])
    other = np.array([s["plant.m"] for s in sw.draws(spec(design=design, samples=n, seed=3))])
    assert np.array_equal(again, factor * base) and not np.allclose(other, again)


def test_halton_and_normal_keys():
    sp = spec(design="halton", samples=1024, vary=[{"key": "controller.alpha", "dist": "normal", "mean": 1.0,
                                                     "std": 0.05}])
    base = np.array(sp.base.data["controller"]["alpha"])
    f = np.array([s["controller.alpha"] for s in sw.draws(sp)]) / base
    assert np.allclose(f.mean(axis=0), 1.0, atol=2e-3) and np.allclose(f.std(axis=0), 0.05, rtol=0.02)
    assert len({tuple(r) for r in f}) == 1024


@pytest.mark.parametrize("change, message", [
    ({"design": "montecarlo"}, "design: 'montecarlo' is not allowed; allowed: 'random', 'lhs', 'sobol', 'halton'"),
    ({"design": "sobol", "samples": 1000}, "samples: 1000 is not a power of 2"),
    ({"sensitivity": True, "samples": 12}, "allowed e.g. 8 or 16"),
    ({"sensitivity": "yes"}, "sensitivity: expected true or false"),
    ({"sensitivity": True, "design": "lhs"}, "'lhs' is not allowed with it"),
    ({"sensitivity": True, "vary": [{"key": "plant.m", "dist": "uniform", "low": 0.8, "high": 1.2},
                                    {"key": "controller.alpha", "dist": "grid", "values": [1.0]}]}, "grid"),
])
def test_bad_design_keys_are_one_line_errors(change, message):
    with pytest.raises(ScenarioError, match=message.replace("(", r"\(").replace(")", r"\)")) as info:
        spec(**change)
    assert "\n" not in str(info.value)


def test_a_missing_extra_is_named(monkeypatch):
    real = importlib.import_module

    def no_scipy(name, *a):
        if name.split(".")[0] in ("scipy", "SALib"):
            raise ImportError(name)
        return real(name, *a)
    monkeypatch.setattr(designs.importlib, "import_module", no_scipy)
    with pytest.raises(UsageError, match=r"^design = 'lhs' needs scipy: pip install 'exogen\[sweep\]'$"):
        sw.draws(spec(design="lhs"))
    with pytest.raises(UsageError, match=r"^sensitivity = true needs SALib: pip install 'exogen\[sweep\]'$"):
        sw.draws(spec(sensitivity=True))


def test_the_hash_of_a_random_spec_is_unchanged_by_the_design_keys():
    assert sw.spec_hash(spec()) == sw.spec_hash(spec(design="random"))
    assert len({sw.spec_hash(spec(design=d)) for d in ("random", "lhs", "sobol", "halton")}) == 4


def test_cli_prints_and_writes_the_indices(tmp_path, capsys):
    path = tmp_path / "s.toml"
    path.write_text('base = "hgo-do-fb"\nset = ["simulation.duration=11.0"]\nsamples = 8\nsensitivity = true\n'
                    '[[vary]]\nkey = "plant.m"\ndist = "uniform"\nlow = 0.8\nhigh = 1.2\n')
    assert main([str(path), "--out", str(tmp_path / "out"), "--threads", "1"]) == 0
    out = capsys.readouterr().out
    assert "Sobol indices of the tracking RMSE after t_on, joint 2 (S1 / ST): plant.m1" in out
    s = json.loads((tmp_path / "out" / "s" / "summary.json").read_text())
    assert s["samples"] == 32 and s["sensitivity"]["inputs"] == ["plant.m1", "plant.m2"]
    ix = s["sensitivity"]["metrics"]["rmse_on2"]
    assert all(math.isfinite(ix[k][n]) for k in ("S1", "ST") for n in ("plant.m1", "plant.m2"))
