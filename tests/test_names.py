"""One naming scheme in every output (issue 34 item 2): joints from 1, units in metadata, metrics.json's machine
keys, the old names read with a DeprecationWarning."""
import importlib
import json
import re

import numpy as np
import pytest

import exogen
from exogen.results.metrics import read_metrics
from exogen.names import legacy_entry, public
from exogen.run import main as run_main
from exogen.sweep import read_rows

#: the scheme of docs/results.md, written out here: symbol, joint number from 1, dot, hat, then _d or _0
SIGNAL = re.compile(r"(q|tau|z|xi|eta|u)[1-9]\d*(dot|ddot)?(hat)?(_d|_w|_0)?")
SHORT = ["simulation.duration=11.0"]


@pytest.mark.parametrize("name", ["exo2", "exo3"])
def test_every_generated_signal_has_a_public_name_of_the_scheme(name):
    m = exogen.model(name)
    for mode in m.meta["modes"]:
        names = [public(s) for s in m.states(mode)]
        assert all(SIGNAL.fullmatch(s) for s in names), names
        assert len(set(names)) == len(names)
        assert names[:2 * m.n] == [p.format(i=i) for i in range(1, m.n + 1) for p in ("q{i}", "q{i}dot")]
    outs = [public(s) for s in m.outputs]
    assert all(SIGNAL.fullmatch(s) for s in outs) and len(set(outs)) == len(outs)
    assert {"tau1_d", "tau1hat", "tau1hat_d", "q1_d", "q1dot_d"} <= set(outs)
    assert public("qhat2") == "q2hat" and public("what2") == "q2dothat" and public("q2d_dot") == "q2dot_d"


def test_csv_pandas_xarray_and_the_sidecar_share_the_names(tmp_path):
    xr = pytest.importorskip("xarray")
    assert run_main(["hgo-do", "--out", str(tmp_path), "--quiet", "--set", SHORT[0]]) == 0
    d = tmp_path / "hgo-do"
    header = (d / "trajectory.csv").read_text().splitlines()[0].split(",")
    side = json.loads((d / "trajectory.json").read_text())
    r = exogen.simulate(exogen.load_scenario("hgo-do", SHORT))
    df, ds = r.to_pandas(), r.to_xarray()
    assert all(SIGNAL.fullmatch(c) for c in header[1:]) and not any("[" in c for c in header)
    assert header[1:] == list(df.columns)[:len(header) - 1] and set(df.columns) == set(ds.data_vars)
    assert {c: side["units"][c] for c in header} == {c: df.attrs["units"][c] for c in header}
    assert all(ds[c].attrs["units"] == side["units"][c] for c in header[1:])
    assert side["units"]["q1dothat"] == "rad/s" and side["units"]["tau2hat_d"] == "N m"
    # the FMU's signals by the same names: its outputs and initial states are columns of the CSV
    from exogen.fmu._layout import layout
    sc = exogen.load_scenario("hgo-do-fb", ["controller.rate_hz=1000"])
    fmu = {v.name for v in layout(sc, "closed-loop").variables}
    assert {"q1", "q1dot", "tau1", "tau1_d", "q1dot_0", "q1dothat_0"} <= fmu
    assert {"plant.m1", "kp2", "k1_x"} <= fmu
    assert {n for n in fmu if SIGNAL.fullmatch(n) and not n.endswith("_0")} <= set(header)


def test_sweep_and_batch_name_the_inputs_alike():
    pytest.importorskip("pandas")
    sw = importlib.import_module("exogen.sweep")           # the module (exogen.sweep is also the function)
    sp = sw.parse_spec({"base": "hgo-do-fb", "set": SHORT, "samples": 2, "seed": 1,
                        "vary": [{"key": "plant.m", "dist": "uniform", "low": 0.9, "high": 1.1},
                                 {"key": "interaction.k", "dist": "uniform", "low": 0.9, "high": 1.1}]})
    res = sw.sweep(sp, threads=1)
    row = res.rows[0]
    assert {"plant.m1", "plant.m2", "interaction.k1_x", "interaction.k2_y", "rmse_on1"} <= set(row)
    assert row["plant.m2"] == sw.draws(sp)[0]["plant.m"][1] and row["interaction.k1_y"] == sw.draws(sp)[0]["interaction.k"][0][1]
    sc = sp.base
    params = np.concatenate([sc.replace({"plant": {"m": [3.3, 2.5]}}).params()[None], sc.params()[None]])
    df = exogen.simulate_batch(sc, params, threads=1).to_pandas()
    assert "plant.m1" in df.columns and "final_q1dothat" in df.columns and df.attrs["units"]["plant.m1"] == "kg"


def test_old_entry_names_are_read_with_a_deprecation_warning(tmp_path):
    with pytest.warns(DeprecationWarning, match=r"'plant.m\[0\]'.*'plant.m1'"):
        assert legacy_entry("plant.m[0]") == "plant.m1"
    with pytest.warns(DeprecationWarning):
        assert legacy_entry("interaction.k[1][0]") == "interaction.k2_x"
    assert legacy_entry("rmse_on1") == "rmse_on1"
    # a samples.csv of exogen 0.2 (0-based input columns), as it wrote them
    path = tmp_path / "samples.csv"
    path.write_text("sample,plant.m[0],plant.m[1],status,rmse_on1\n0,3.1,2.2,ok,0.01\n")
    with pytest.warns(DeprecationWarning):
        (row,) = read_rows(path)
    assert row == {"sample": 0, "plant.m1": 3.1, "plant.m2": 2.2, "status": "ok", "rmse_on1": 0.01}


#: a metrics.json as exogen 0.2 wrote it (prose keys, no schema_version), numbers made up here
V1 = {"tracking error q - q_d [rad]": {"whole run": {"IAE": [1.0, 2.0], "ISE": [3.0, 4.0], "RMSE": [5.0, 6.0]},
                                       "t >= t_on": {"IAE": [None, None], "ISE": [None, None], "RMSE": [None, None],
                                                     "note": "the window: 1 sample"}},
      "actuator saturation": {"fraction of samples at the limit": [0.25, 0.0]},
      "diverged": {"t": 3.5, "state": [1.0]}}


def test_metrics_json_schema_2_and_schema_1_read_as_2(tmp_path):
    path = tmp_path / "metrics.json"
    path.write_text(json.dumps(V1))
    with pytest.warns(DeprecationWarning, match="schema 1"):
        m = read_metrics(path)
    assert m["schema_version"] == 2
    assert m["tracking"]["whole_run"] == {"iae": [1.0, 2.0], "ise": [3.0, 4.0], "rmse": [5.0, 6.0]}
    assert m["tracking"]["after_t_on"]["note"] == "the window: 1 sample"
    assert m["tracking"]["error"] == "q - q_d" and m["tracking"]["units"]["rmse"] == "rad"
    assert m["saturation"] == {"fraction_at_limit": [0.25, 0.0]} and m["diverged"] == {"t": 3.5, "state": [1.0]}
    with pytest.raises(ValueError, match="schema_version 7"):
        read_metrics({"schema_version": 7})
    assert run_main(["hgo-do", "--out", str(tmp_path), "--quiet", "--set", SHORT[0]]) == 0
    new = json.loads((tmp_path / "hgo-do" / "metrics.json").read_text())
    assert read_metrics(tmp_path / "hgo-do" / "metrics.json") == new and new["schema_version"] == 2
    r = exogen.simulate(exogen.load_scenario("hgo-do", SHORT))
    on = r.t >= r.scenario.t_on
    e = r.x[on][:, 0::2] - r.x_ref[on][:, 0::2]
    np.testing.assert_allclose(new["tracking"]["after_t_on"]["rmse"], np.sqrt(np.mean(e ** 2, axis=0)), rtol=1e-12)
