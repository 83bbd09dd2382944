"""Results as tables, figures and sweep summaries (issue 15: "Results as tables", the figures paragraph)."""
import re
import struct
import sys
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import exogen
from exogen.results import plot
from exogen.run import main as run_main
from exogen.sweep import parse_spec, sweep
from exogen.sweep.__main__ import main as sweep_main

pd = pytest.importorskip("pandas")
xr = pytest.importorskip("xarray")
needs_plot = pytest.mark.skipif(not plot.available(), reason="matplotlib (exogen[plot]) not installed")

SHORT = ["simulation.duration=11.0"]
#: the SI units of docs/design.md section 1, written out here by the signal's meaning (not exogen.results.tables.UNITS)
EXPECTED_UNITS = [(r"t", "s"), (r"q\d", "rad"), (r"q\ddot", "rad/s"), (r"q\d_d", "rad"), (r"q\ddot_d", "rad/s"),
                  (r"q\dhat", "rad"), (r"q\ddothat", "rad/s"), (r"tau\d", "N m"), (r"tau\d_d", "N m"),
                  (r"tau\dhat", "rad/s^2"), (r"tau\dhat_d", "N m"), (r"z\d", "rad/s^2"), (r"xi\d", "N m s"),
                  (r"eta\d", "rad")]


def expected_unit(name):
    units = [u for pattern, u in EXPECTED_UNITS if re.fullmatch(pattern, name)]
    assert len(units) == 1, name
    return units[0]


def per_joint(result):
    """{column: array} straight from the Result's arrays, by the layout its docstring states."""
    n = result.tau.shape[1]
    want = {}
    for i in range(n):
        want[f"q{i + 1}"], want[f"q{i + 1}dot"] = result.x[:, 2 * i], result.x[:, 2 * i + 1]
        want[f"q{i + 1}_d"], want[f"q{i + 1}dot_d"] = result.x_ref[:, 2 * i], result.x_ref[:, 2 * i + 1]
        want[f"tau{i + 1}"], want[f"tau{i + 1}_d"] = result.tau[:, i], result.tau_d[:, i]
        if result.xhat is not None:
            want[f"q{i + 1}hat"], want[f"q{i + 1}dothat"] = result.xhat[:, 2 * i], result.xhat[:, 2 * i + 1]
        if result.tauhat is not None:
            want[f"tau{i + 1}hat"], want[f"tau{i + 1}hat_d"] = result.tauhat[:, i], result.tauhat_d[:, i]
    return want


RUNS = [("hgo-do", []), ("nominal", []), ("exo3-do-full-state", []), ("do-full-state", ["controller.do=momentum"]),
        ("exo3-hgo-do-fb", ["controller.rate_hz=500"])]


@pytest.fixture(scope="module", params=RUNS, ids=lambda r: "+".join([r[0], *r[1]]))
def result(request):
    name, extra = request.param
    return exogen.simulate(exogen.load_scenario(name, SHORT + extra))


def test_to_pandas_is_the_results_arrays_with_units(result):
    df = result.to_pandas()
    sc = result.scenario
    assert df.index.name == "t"
    np.testing.assert_array_equal(df.index.to_numpy(), result.t)
    want = per_joint(result)
    for name, arr in want.items():
        np.testing.assert_array_equal(df[name].to_numpy(), arr)
    units = df.attrs["units"]
    assert set(units) == {"t", *df.columns}
    assert all(units[c] == expected_unit(c) for c in units)
    assert {k: df.attrs[k] for k in ("scenario", "model_file", "model", "mode")} == \
        {"scenario": sc.name, "model_file": sc.model_file, "model": sc.model, "mode": sc.mode}
    # the rest of the closed-loop state: the DO state, and (sampled) the filtered HGO's eta, all finite
    rest = [c for c in df.columns if c not in want]
    n = sc.n_joints
    if sc.rate_hz is not None:
        assert rest == [f"z{i}" for i in range(1, n + 1)] + [f"eta{i}" for i in range(1, n + 1)]
    else:
        prefix = {"nominal": [], "do-full-state": ["xi" if sc.momentum else "z"], "hgo-do": ["z"]}[sc.mode]
        assert rest == [f"{p}{i}" for p in prefix for i in range(1, n + 1)]
        for c in rest:
            k = exogen.model(sc.model_file).states(sc.kernel_mode).index(c)
            np.testing.assert_array_equal(df[c].to_numpy(), result.state[:, k])
    if sc.has_do and not sc.momentum:
        # docs/design.md eq. (12): tauhat = z + alpha w, with w = qdothat (HGO) or the measured qdot
        alpha = np.asarray(sc.params()["alpha"])
        for i in range(1, n + 1):
            w = df[f"q{i}dothat"] if sc.has_hgo else df[f"q{i}dot"]
            np.testing.assert_allclose(df[f"tau{i}hat"], df[f"z{i}"] + alpha[i - 1] * w, rtol=1e-12, atol=1e-12)


def test_to_xarray_has_the_same_variables_and_units(result):
    ds, df = result.to_xarray(), result.to_pandas()
    assert list(ds.data_vars) == list(df.columns)
    assert ds["t"].attrs["units"] == "s"
    np.testing.assert_array_equal(ds["t"].to_numpy(), result.t)
    for name, arr in per_joint(result).items():
        assert ds[name].dims == ("t",)
        np.testing.assert_array_equal(ds[name].to_numpy(), arr)
        assert ds[name].attrs["units"] == expected_unit(name)
    assert ds.attrs["scenario"] == result.scenario.name and ds.attrs["model_file"] == result.scenario.model_file


def diverging_batch():
    """Three runs of the nominal loop; the middle one diverges (as tests/test_reference.py makes one)."""
    sc = exogen.load_scenario("nominal", ["gains=custom", "controller.kp=13.0", "controller.kd=5.0",
                                          "simulation.h=0.01"])
    p = np.repeat(sc.params()[None], 3)
    p["kp"][1] = 1e5
    p["kd"][1] = 1e3
    p["plant"]["m"][1] = [6.0, 4.0]
    p["t_on"] = [10.0, 10.0, 12.0]
    return sc, p, exogen.simulate_batch(sc, p)


def test_batch_to_pandas_one_row_per_run():
    sc, p, b = diverging_batch()
    df = b.to_pandas()
    assert len(df) == 3 and df.index.name == "run"
    varied = ["plant.m1", "plant.m2", "kp1", "kp2", "kd1", "kd2", "t_on"]
    assert [c for c in df.columns if not re.match(r"(rmse|iae|ise)|diverged|t_diverged|final_", c)] == varied
    np.testing.assert_array_equal(df["plant.m2"], p["plant"]["m"][:, 1])
    np.testing.assert_array_equal(df["kd1"], p["kd"][:, 0])
    np.testing.assert_array_equal(df["t_on"], p["t_on"])
    for m in ("iae", "ise", "rmse", "iae_on", "ise_on", "rmse_on"):
        for j in range(2):
            np.testing.assert_array_equal(df[f"{m}{j + 1}"], getattr(b, m)[:, j])
    assert df["diverged"].tolist() == [False, True, False]
    np.testing.assert_array_equal(df["t_diverged"], b.t_diverged)
    states = exogen.model("exo2").states(sc.kernel_mode)
    for k, name in enumerate(states):
        np.testing.assert_array_equal(df[f"final_{name}"], b.final_state[:, k])
    units = df.attrs["units"]
    assert units["plant.m1"] == "kg" and units["kp2"] == "1/s^2" and units["t_on"] == "s"
    assert units["rmse_on1"] == "rad" and units["iae2"] == "rad s" and units["final_q1dot"] == "rad/s"
    every = b.to_pandas(params="all")
    assert len(every) == 3 and {"ctrl.m1", "alpha2", "k2_x", "plant.g"} <= set(every.columns)
    with pytest.raises(ValueError, match="allowed: 'varied', 'all'"):
        b.to_pandas(params="some")
    with pytest.raises(ValueError, match="simulate_batch"):
        exogen.BatchResult(*(getattr(b, f) for f in ("final_state", "iae", "ise", "rmse", "iae_on", "ise_on",
                                                     "rmse_on", "t_diverged", "params"))).to_pandas()


@pytest.mark.parametrize("module, call", [("pandas", lambda r, b: r.to_pandas()),
                                          ("xarray", lambda r, b: r.to_xarray()),
                                          ("pandas", lambda r, b: b.to_pandas())])
def test_missing_extra_is_one_line_naming_it(monkeypatch, module, call):
    sc = exogen.load_scenario("nominal", ["simulation.duration=1.0", "disturbance.t_on=0.5"])
    r, b = exogen.simulate(sc), exogen.simulate_batch(sc, sc.params()[None])
    monkeypatch.setitem(sys.modules, module, None)          # import pandas/xarray raises ImportError
    with pytest.raises(ImportError) as e:
        call(r, b)
    assert f"pip install 'exogen[{module}]'" in str(e.value) and "\n" not in str(e.value)


# --- figures --------------------------------------------------------------------------------------

def png_info(path):
    """(width, height, pixels per metre x, y) from the PNG's IHDR and pHYs chunks."""
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    width, height = struct.unpack(">II", data[16:24])
    at = data.index(b"pHYs")
    ppm_x, ppm_y, unit = struct.unpack(">IIB", data[at + 4:at + 13])
    assert unit == 1                                           # the metre
    return width, height, ppm_x, ppm_y


@needs_plot
@pytest.mark.parametrize("fmt", ["png", "svg", "pdf"])
def test_run_writes_figures_in_the_format_at_150_dpi(tmp_path, fmt):
    assert run_main(["hgo-do", "--plot", "--format", fmt, "--quiet", "--out", str(tmp_path),
                     "--set", SHORT[0]]) == 0
    files = sorted(p.name for p in (tmp_path / "hgo-do").iterdir() if p.suffix not in (".json", ".toml", ".csv",
                                                                                           ".npz"))
    assert files == sorted(f"{s}.{fmt}" for s in ("angles", "torques", "disturbance", "velocity"))
    path = tmp_path / "hgo-do" / f"angles.{fmt}"
    if fmt == "png":
        width, height, ppm_x, ppm_y = png_info(path)
        assert abs(ppm_x * 0.0254 - 150) < 0.05 and ppm_x == ppm_y
        assert (width, height) == (8 * 150, round(2 * 2.75 * 150))          # figsize (8, 2.75 per joint) in
    elif fmt == "svg":
        root = ET.parse(path).getroot()
        assert root.tag == "{http://www.w3.org/2000/svg}svg" and root.get("width") == "576pt"   # 8 in
    else:
        assert path.read_bytes()[:5] == b"%PDF-"


@pytest.mark.parametrize("main, args", [(run_main, ["nominal", "--plot"]),
                                        (sweep_main, ["scenarios/sweeps/gain-grid.toml", "--plot"])])
def test_bad_format_is_one_line_exit_2_nothing_written(tmp_path, capsys, main, args):
    with pytest.raises(SystemExit) as e:
        main([*args, "--format", "bmp", "--out", str(tmp_path / "out")])
    assert e.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "--format" in err[0] and "'png', 'svg', 'pdf'" in err[0]
    assert not (tmp_path / "out").exists()


def onset_lines(fig):
    return [ln for ax in fig.axes for ln in ax.get_lines() if ln.get_label() == plot.T_ON]


@needs_plot
@pytest.mark.parametrize("name", ["hgo-do", "exo3-do-full-state"])
def test_time_plots_mark_t_on_and_use_symbols(name):
    r = exogen.simulate(exogen.load_scenario(name, SHORT))
    figs = plot.figures(r)
    n = r.scenario.n_joints
    for stem, fig in figs.items():
        lines = onset_lines(fig)
        assert len(lines) == n == len(fig.axes), stem                      # one per joint's panel
        assert all(list(ln.get_xdata()) == [r.scenario.t_on] * 2 for ln in lines)
        assert all(ax.get_legend() is not None and plot.T_ON in [t.get_text() for t in ax.get_legend().get_texts()]
                   for ax in fig.axes)
    labels = [t.get_text() for fig in figs.values() for ax in fig.axes for t in ax.get_legend().get_texts()]
    labels += [ax.get_ylabel() for fig in figs.values() for ax in fig.axes]
    assert r"$\hat{\tau}_{d,1}" in " ".join(labels) and r"$\tau_{d,2}$ [N m]" in labels
    assert not any(re.search(r"\b(tau|tauhat|qdot|tau_d)\d", s) for s in labels)    # no ASCII names
    if r.xhat is not None:
        assert any(r"$\hat{q}_{1}$" in s for s in labels)


def gain_spec(**more):
    return parse_spec({"base": "hgo-do-fb", "set": SHORT, "threshold": 0.02, **more,
                       "vary": [{"key": "controller.alpha", "dist": "grid", "scale": "absolute", "values": [8, 64]},
                                {"key": "controller.theta", "dist": "grid", "scale": "absolute", "values": [10, 50]}]},
                      "gains.toml")


@pytest.fixture(scope="module")
def gain_sweep():
    """alpha x theta: alpha = 64 with theta = 10 diverges (the DO outruns the HGO it feeds, theta < alpha/2)."""
    sp = gain_spec()
    return sp, sweep(sp, threads=1)


def test_sweep_worst_case_counts_the_diverged_run(gain_sweep, capsys):
    sp, res = gain_sweep
    status = {(r["controller.alpha1"], r["controller.theta1"]): r["status"] for r in res.rows}
    assert status == {(8.0, 10.0): "ok", (8.0, 50.0): "ok", (64.0, 10.0): "diverged", (64.0, 50.0): "ok"}
    s = res.summary
    assert s["diverged"] == 1 and s["valid"] == 3
    assert s["worst"]["status"] == "diverged" and s["worst"]["controller.alpha1"] == 64.0
    assert s["worst"]["controller.theta1"] == 10.0 and 0 < s["worst"]["t_diverged"] < 11.0
    ok = [r for r in res.rows if r["status"] == "ok"]
    finished = max(ok, key=lambda r: max(r["rmse_on1"], r["rmse_on2"]))
    assert s["worst_finished"] == finished
    assert s["fraction_meeting_threshold"] == sum(max(r["rmse_on1"], r["rmse_on2"]) <= 0.02 for r in ok) / 4


def test_sweep_report_names_the_diverged_runs(tmp_path, capsys):
    spec = tmp_path / "gains.toml"
    spec.write_text('base = "hgo-do-fb"\nset = ["simulation.duration=11.0"]\n[[vary]]\nkey = "controller.alpha"\n'
                    'dist = "grid"\nscale = "absolute"\nvalues = [8, 64]\n[[vary]]\nkey = "controller.theta"\n'
                    'dist = "grid"\nscale = "absolute"\nvalues = [10]\n')
    assert sweep_main([str(spec), "--out", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "worst case: 1 of 2 runs diverged, the first at t = " in out
    assert "controller.alpha1 = 64" in out.split("worst case:")[1].splitlines()[0]
    assert "worst finished run (sample 0)" in out


@needs_plot
def test_heatmap_hatches_the_diverged_cell(gain_sweep):
    sp, res = gain_sweep
    fig = plot.sweep_figures(res, sp)["heatmap"]
    ax = fig.axes[0]
    hatched = [p for p in ax.patches if p.get_hatch() == "xx"]
    assert [(p.get_x() + 0.5, p.get_y() + 0.5) for p in hatched] == [(1.0, 0.0)]   # alpha = 64 (x), theta = 10 (y)
    image = np.ma.filled(ax.get_images()[0].get_array().astype(float), np.nan)
    assert np.isnan(image[0, 1])                                            # no colour of the scale for it
    assert np.isfinite(image[[0, 1, 1], [0, 0, 1]]).all()
    assert [t.get_text() for t in ax.get_legend().get_texts()] == ["diverged"]
    assert "1 diverged, not shown" in plot.sweep_figures(res, sp)["histograms"].get_suptitle()


@needs_plot
def test_delay_sweep_axis_is_the_delay_in_seconds():
    sp = parse_spec({"base": "hgo-do-fb", "set": SHORT,
                     "vary": [{"key": "interaction.r", "dist": "grid", "scale": "relative", "values": [0.0, 2.0]}]})
    res = sweep(sp, threads=1)
    ax = plot.sweep_figures(res, sp)["sweep"].axes[0]
    assert ax.get_xlabel().startswith("interaction.r1_x [s]") and "factor on the base" not in ax.get_xlabel()
    base_r = exogen.load_scenario("hgo-do-fb").data["interaction"]["r"][0][0]
    xs = [list(ln.get_xdata()) for ln in ax.get_lines()]
    assert xs == [[0.0, 2.0 * base_r]] * 2                                  # seconds, one line per joint


def test_metrics_table_fits_100_columns(tmp_path, capsys):
    names = exogen.available()
    assert {exogen.load_scenario(n).model_file for n in names} >= {"exo2", "exo3"}
    for name in names:
        for extra in ([], ["--set", "actuator.tau_max=5.0"]):
            assert run_main([name, "--out", str(tmp_path / name), "--force", "--set", SHORT[0], *extra]) == 0
            out = capsys.readouterr().out
            assert "IAE" in out and "RMSE" in out and (not extra or "saturation" in out)
            long = [line for line in out.splitlines()[:-1] if len(line) > 100]      # the last: wrote DIR/
            assert not long, (name, long)
