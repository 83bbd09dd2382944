"""FMI 2.0 Co-Simulation FMUs of a scenario (exogen.fmu, issue 14): valid, and the numbers of exogen.simulate."""
import shutil
import subprocess
import zipfile
import xml.etree.ElementTree as ET

import numpy as np
import pytest

import exogen

fmpy = pytest.importorskip("fmpy")
pytestmark = pytest.mark.skipif(shutil.which("gcc") is None, reason="gcc not installed")

from fmpy import extract, read_model_description  # noqa: E402
from fmpy.fmi2 import FMU2Slave  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

from exogen import fmu  # noqa: E402

SCENARIOS = ["hgo-do-fb", "exo3-hgo-do-fb"]
KINDS = ["closed-loop", "controller", "plant"]
# 1 kHz controller, 3 s (CI), the load on at 1.5 s so that tau_d moves
SHORT = ["controller.rate_hz=1000", "simulation.duration=3", "disturbance.t_on=1.5"]
TOL = 1e-9
#: the FMU's output names by base name, joints from 1 (exogen.names; docs/results.md), written out here
SIGNALS = {"q": "q{i}", "qdot": "q{i}dot", "tau": "tau{i}", "tau_d": "tau{i}_d"}


@pytest.fixture(scope="module")
def built(tmp_path_factory):
    """{(scenario, kind): path of its FMU}, built once."""
    out = tmp_path_factory.mktemp("fmu")
    return {(s, k): fmu.build(s, k, out / f"{s}-{k}.fmu", SHORT) for s in SCENARIOS for k in KINDS}


def columns(result, names, n):
    """(samples, n) arrays of fmpy's result by base name: q -> q1..qn, tau_d -> tau1_d..taun_d (SIGNALS)."""
    return {k: np.stack([result[SIGNALS[k].format(i=i + 1)] for i in range(n)], axis=1) for k in names}


def simulate_fmu(path, n, duration=3.0):
    """FMPy's run of a closed-loop FMU, every 1 ms: (time, columns)."""
    names = [SIGNALS[k].format(i=i + 1) for k in ("q", "qdot", "tau", "tau_d") for i in range(n)]
    r = fmpy.simulate_fmu(str(path), start_time=0.0, stop_time=duration, step_size=1e-3, output_interval=1e-3,
                          output=names)
    return r["time"], columns(r, ("q", "qdot", "tau", "tau_d"), n)


def agreement(time, fm, res):
    """The largest difference of the FMU's q, qdot, tau, tau_d and time to exogen.simulate's Result."""
    assert len(time) == len(res.t)
    return max(np.abs(time - res.t).max(), np.abs(fm["q"] - res.x[:, 0::2]).max(),
               np.abs(fm["qdot"] - res.x[:, 1::2]).max(), np.abs(fm["tau"] - res.tau).max(),
               np.abs(fm["tau_d"] - res.tau_d).max())


@pytest.mark.parametrize("kind", KINDS)
@pytest.mark.parametrize("scenario", SCENARIOS)
def test_fmpy_validates_every_kind(built, scenario, kind):
    path = built[(scenario, kind)]
    assert validate_fmu(str(path)) == []
    md = read_model_description(str(path))
    ident = md.coSimulation.modelIdentifier
    with zipfile.ZipFile(path) as zf:
        files = set(zf.namelist())
    assert f"binaries/linux64/{ident}.so" in files
    listed = [f.attrib["name"] for f in ET.fromstring(zipfile.ZipFile(path).read("modelDescription.xml"))
              .iter("File")]
    assert "exogen_fmi2.c" in listed and all(f"sources/{f}" in files for f in listed)
    assert {"sources/fmi2Functions.h", "sources/loop.h", "sources/metrics.h"} <= files
    units = {v.name: v.unit for v in md.modelVariables}
    assert units["tau1"] == "N.m" and units.get("q1") == "rad"
    params = {v.name: v.variability for v in md.modelVariables if v.causality == "parameter"}
    if kind != "plant":
        assert all(params[f"{k}1"] == "tunable" for k in ("kp", "kd", "alpha", "theta"))
    if kind != "controller":
        assert params["plant.m1"] == "tunable" and params["h"] == "fixed" and params["t_on"] == "fixed"


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_closed_loop_fmu_agrees_with_simulate(built, scenario):
    sc = exogen.load_scenario(scenario, SHORT)
    time, fm = simulate_fmu(built[(scenario, "closed-loop")], sc.n_joints)
    assert agreement(time, fm, exogen.simulate(sc)) <= TOL


def slave(path, name, reference_inputs=False):
    """An instantiated, initialized FMU2Slave of an FMU, its value references by name, its folder."""
    md = read_model_description(str(path))
    folder = extract(str(path))
    s = FMU2Slave(guid=md.guid, unzipDirectory=folder, modelIdentifier=md.coSimulation.modelIdentifier,
                  instanceName=name)
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    if reference_inputs:
        s.setBoolean([0], [True])
    s.enterInitializationMode()
    s.exitInitializationMode()
    return s, {v.name: v.valueReference for v in md.modelVariables}, folder


def co_simulate(ctrl_path, plant_path, n, steps, Ts, reference=None):
    """The master loop: per 1 ms, plant q -> controller -> doStep controller -> tau -> plant -> doStep plant.

    reference(t) -> (q_d, qdot_d, qddot_d): fed to the controller's reference inputs (reference_inputs)."""
    (ctrl, cv, cdir), (plant, pv, pdir) = slave(ctrl_path, "controller", reference is not None), \
        slave(plant_path, "plant")
    ref_vr = [cv[p.format(i=i + 1)] for p in ("q{i}_d", "q{i}dot_d", "q{i}ddot_d") for i in range(n)]
    qs, ws, taus = [], [], []
    vq = [pv[f"q{i + 1}"] for i in range(n)]
    vw = [pv[f"q{i + 1}dot"] for i in range(n)]
    try:
        for k in range(steps + 1):
            t = k * Ts
            q, w = plant.getReal(vq), plant.getReal(vw)
            ctrl.setReal([cv[f"q{i + 1}"] for i in range(n)], q)
            if "q1dot" in cv:                   # the NOMINAL and DO configurations measure qdot too
                ctrl.setReal([cv[f"q{i + 1}dot"] for i in range(n)], w)
            if reference is not None:
                ctrl.setReal(ref_vr, list(np.concatenate(reference(t))))
            ctrl.doStep(currentCommunicationPoint=t, communicationStepSize=Ts)
            tau = ctrl.getReal([cv[f"tau{i + 1}"] for i in range(n)])
            qs.append(q), ws.append(w), taus.append(tau)
            if k < steps:
                plant.setReal([pv[f"tau{i + 1}"] for i in range(n)], tau)
                plant.doStep(currentCommunicationPoint=t, communicationStepSize=Ts)
    finally:
        for s, folder in ((ctrl, cdir), (plant, pdir)):
            s.terminate()
            s.freeInstance()
            shutil.rmtree(folder, ignore_errors=True)
    return {"q": np.array(qs), "qdot": np.array(ws), "tau": np.array(taus)}


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_controller_and_plant_fmus_coupled_reproduce_the_closed_loop(built, scenario):
    sc = exogen.load_scenario(scenario, SHORT)
    n = sc.n_joints
    _, closed = simulate_fmu(built[(scenario, "closed-loop")], n)
    co = co_simulate(built[(scenario, "controller")], built[(scenario, "plant")], n, sc.n_steps, 1e-3)
    worst = max(np.abs(co[k] - closed[k]).max() for k in ("q", "qdot", "tau"))
    assert worst <= TOL
    assert np.abs(closed["tau"]).max() > 1.0        # the loop does something


def test_extended_exact_delay_noise_and_coarse_steps_agree_with_simulate(tmp_path):
    """Friction, an actuator limit, exact delays, [sensor] noise and quantization, a 2.5 ms controller."""
    extra = SHORT + ["plant.friction_b=[0.1, 0.05]", "actuator.tau_max=[8.0, 6.0]", "interaction.delay=\"exact\"",
                     "sensor.noise_std_rad=1e-4", "sensor.seed=7", "sensor.quantization_rad=1e-5",
                     "controller.rate_hz=400", "simulation.h=0.0005"]
    sc = exogen.load_scenario("hgo-do-fb", extra)
    path = fmu.build(sc, "closed-loop", tmp_path / "x.fmu")
    assert validate_fmu(str(path)) == []
    res = exogen.simulate(sc, decimate=2)
    time, fm = simulate_fmu(path, sc.n_joints)
    assert agreement(time, fm, res) <= TOL


def test_errors_go_through_the_logger(built):
    md = read_model_description(str(built[("hgo-do-fb", "controller")]))
    messages = []
    from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2CallbackAllocateMemoryTYPE, \
        fmi2CallbackFreeMemoryTYPE, calloc, free
    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(lambda env, name, status, cat, msg, *a: messages.append((status, msg)))
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    folder = extract(str(built[("hgo-do-fb", "controller")]))
    s = FMU2Slave(guid=md.guid, unzipDirectory=folder, modelIdentifier=md.coSimulation.modelIdentifier)
    s.instantiate(callbacks=cb)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    with pytest.raises(Exception):
        s.doStep(currentCommunicationPoint=0.0, communicationStepSize=2e-3)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    with pytest.raises(Exception):
        s.setReal([vr["Ts"]], [0.01])                         # fixed after initialization
    s.setReal([vr["kp1"]], [20.0])                            # tunable
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
    s.terminate()
    s.freeInstance()
    shutil.rmtree(folder, ignore_errors=True)
    text = [m.decode() if isinstance(m, bytes) else str(m) for _, m in messages]
    assert any("communication step" in m for m in text) and any("fixed parameter" in m for m in text)


def test_the_fmi_layer_has_no_mutable_globals(built, tmp_path):
    with zipfile.ZipFile(built[("exo3-hgo-do-fb", "closed-loop")]) as zf:
        zf.extractall(tmp_path)
    obj = tmp_path / "fmi.o"
    subprocess.run(["gcc", "-std=c99", "-Wall", "-Wextra", "-O2", "-c", str(tmp_path / "sources" / "exogen_fmi2.c"),
                    "-I", str(tmp_path / "sources"), "-o", str(obj)], check=True)
    syms = subprocess.run(["nm", str(obj)], capture_output=True, text=True, check=True).stdout.split("\n")
    assert [s for s in syms if len(s.split()) == 3 and s.split()[1] in "BbDdC"] == []
    assert not {"printf", "puts", "exit", "malloc", "abort"} & {s.split()[-1] for s in syms if " U " in s}


def test_controller_fmu_needs_a_rate(tmp_path):
    with pytest.raises(exogen.ScenarioError, match="rate_hz"):
        fmu.build("hgo-do-fb", "controller", tmp_path / "c.fmu")


def test_controller_reference_inputs_replace_the_internal_sine(built):
    """The reference fed through q_d, qdot_d, qddot_d (the scenario's sine, computed here) runs the same loop."""
    sc = exogen.load_scenario("hgo-do-fb", SHORT)
    p = sc.params()
    a, w, o = (np.asarray(p[k], dtype=float) for k in ("ref_amp", "ref_freq", "ref_offset"))

    def sine(t):
        """The scenario's reference and its derivatives at t."""
        return a * np.sin(w * t) + o, a * w * np.cos(w * t), -a * w * w * np.sin(w * t)

    steps = 500
    paths = built[("hgo-do-fb", "controller")], built[("hgo-do-fb", "plant")]
    inside = co_simulate(*paths, sc.n_joints, steps, 1e-3)
    fed = co_simulate(*paths, sc.n_joints, steps, 1e-3, reference=sine)
    assert max(np.abs(fed[k] - inside[k]).max() for k in ("q", "qdot", "tau")) <= TOL


def test_start_values_of_parameters_act_as_the_scenario_keys(built):
    """Gains, reference and initial state set as start values: the run of the scenario with those keys."""
    sc = exogen.load_scenario("hgo-do-fb", SHORT + ["controller.alpha=[6.0, 7.0]", "reference.amp=[0.3, 0.4]",
                                                    "initial.x=[0.2, 0.1, 0.1, 0.0]", "plant.m=[3.5, 2.0]"])
    start = {"alpha1": 6.0, "alpha2": 7.0, "ref_amp1": 0.3, "ref_amp2": 0.4, "q1_0": 0.2, "q1dot_0": 0.1,
             "plant.m1": 3.5}
    names = [SIGNALS[k].format(i=i + 1) for k in ("q", "qdot", "tau", "tau_d") for i in range(2)]
    r = fmpy.simulate_fmu(str(built[("hgo-do-fb", "closed-loop")]), stop_time=3.0, step_size=1e-3,
                          output_interval=1e-3, output=names, start_values=start)
    assert agreement(r["time"], columns(r, ("q", "qdot", "tau", "tau_d"), 2), exogen.simulate(sc)) <= TOL


def test_command_line_builds_and_reports_errors(tmp_path):
    import sys
    out = tmp_path / "plant.fmu"
    ok = subprocess.run([sys.executable, "-m", "exogen.fmu", "exo3-hgo-do-fb", "--set", "simulation.duration=2",
                         "--kind", "plant", "--out", str(out)], capture_output=True, text=True)
    assert ok.returncode == 0, ok.stderr
    assert validate_fmu(str(out)) == []
    bad = subprocess.run([sys.executable, "-m", "exogen.fmu", "hgo-do-fb", "--kind", "controller", "--out",
                          str(tmp_path / "c.fmu")], capture_output=True, text=True)
    assert bad.returncode == 2 and "controller.rate_hz" in bad.stderr and not (tmp_path / "c.fmu").exists()


def test_measured_velocity_configuration_couples_too(tmp_path):
    """do-full-state (the DO on measured qdot): the controller FMU takes qdot inputs as well."""
    sc = exogen.load_scenario("do-full-state", SHORT)
    paths = {k: fmu.build(sc, k, tmp_path / f"{k}.fmu") for k in KINDS}
    assert "q1dot" in {v.name for v in read_model_description(str(paths["controller"])).modelVariables}
    time, closed = simulate_fmu(paths["closed-loop"], 2)
    assert agreement(time, closed, exogen.simulate(sc)) <= TOL
    co = co_simulate(paths["controller"], paths["plant"], 2, sc.n_steps, 1e-3)
    assert max(np.abs(co[k] - closed[k]).max() for k in ("q", "qdot", "tau")) <= TOL


def test_tunable_actuator_limit_while_stepping(built):
    """tau_max set mid-run: the controller clips to it and the plant switches to the extended kernel."""
    s, vr, folder = slave(built[("hgo-do-fb", "closed-loop")], "closed")
    try:
        tau = [vr["tau1"], vr["tau2"]]
        for k in range(500):
            s.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=1e-3)
        assert max(abs(x) for x in s.getReal(tau)) > 1.0
        s.setReal([vr["tau_max1"], vr["tau_max2"]], [1.0, 1.0])
        worst = 0.0
        for k in range(500, 1000, 5):                           # 5 ms communication steps
            s.doStep(currentCommunicationPoint=k * 1e-3, communicationStepSize=5e-3)
            worst = max(worst, *(abs(x) for x in s.getReal(tau)))
        assert worst <= 1.0
    finally:
        s.terminate()
        s.freeInstance()
        shutil.rmtree(folder, ignore_errors=True)


@pytest.mark.skipif(shutil.which("cmake") is None, reason="cmake not installed")
def test_the_sources_alone_rebuild_the_fmu(built, tmp_path):
    """FMPy's build from sources/ (cmake, <SourceFiles>) gives a binary with the same numbers."""
    from fmpy.build import build_platform_binary
    with zipfile.ZipFile(built[("exo3-hgo-do-fb", "closed-loop")]) as zf:
        zf.extractall(tmp_path / "fmu")
    shutil.rmtree(tmp_path / "fmu" / "binaries")
    (tmp_path / "build").mkdir()
    build_platform_binary(tmp_path / "fmu", build_dir=tmp_path / "build")
    sc = exogen.load_scenario("exo3-hgo-do-fb", SHORT)
    time, fm = simulate_fmu(tmp_path / "fmu", sc.n_joints)
    assert agreement(time, fm, exogen.simulate(sc)) <= TOL


def _fmu_cli(*args, env=None, umask=None):
    import os
    import sys
    pre = (lambda: os.umask(umask)) if umask is not None else None
    return subprocess.run([sys.executable, "-m", "exogen.fmu", "exo3-hgo-do-fb", "--kind", "plant",
                           "--set", "simulation.duration=2", *map(str, args)], capture_output=True, text=True,
                          env=env, preexec_fn=pre)


def test_export_replaces_a_file_only_with_force_and_takes_the_umask_mode(tmp_path):
    out = tmp_path / "notes.txt"
    out.write_text("my notes")
    refused = _fmu_cli("--out", out)
    assert refused.returncode == 2 and refused.stderr.count("\n") == 1 and "--force" in refused.stderr
    assert out.read_text() == "my notes" and sorted(p.name for p in tmp_path.iterdir()) == ["notes.txt"]
    forced = _fmu_cli("--out", out, "--force", umask=0o027)
    assert forced.returncode == 0, forced.stderr
    assert validate_fmu(str(out)) == [] and oct(out.stat().st_mode & 0o777) == oct(0o640)
    fresh = _fmu_cli("--out", tmp_path / "sub" / "p.fmu", umask=0o002)
    assert fresh.returncode == 0 and oct((tmp_path / "sub" / "p.fmu").stat().st_mode & 0o777) == oct(0o664)
    assert sorted(p.name for p in tmp_path.rglob("*")) == ["notes.txt", "p.fmu", "sub"]     # no temporaries


@pytest.mark.parametrize("cc", ["false", "/nonexistent/cc"])
def test_a_failed_build_is_one_line_and_leaves_nothing(tmp_path, cc):
    import os
    res = _fmu_cli("--out", tmp_path / "p.fmu", env={**os.environ, "CC": cc})
    assert res.returncode == 2 and res.stderr.startswith("error: ") and res.stderr.count("\n") == 1
    assert list(tmp_path.iterdir()) == []


def test_the_exogen_fmu_console_script():
    import sys
    from pathlib import Path
    script = Path(sys.executable).parent / "exogen-fmu"
    res = subprocess.run([str(script), "--help"], capture_output=True, text=True)
    assert res.returncode == 0 and "--force" in res.stdout and "closed-loop" in res.stdout


@pytest.mark.parametrize("kind", ["plant", "closed-loop"])
def test_a_communication_step_above_the_bound_is_discarded_at_once_not_run(built, kind):
    """1e6 s in one fmi2DoStep (1e9 steps of h = 1e-3 s, minutes of work) is refused with fmi2Discard within a
    second, logged, the state untouched; the master goes on with shorter steps (docs/guide.md)."""
    import time
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, fmi2CallbackAllocateMemoryTYPE, \
        fmi2CallbackFreeMemoryTYPE, calloc, free, fmi2LastSuccessfulTime, fmi2Terminated
    path = built[("hgo-do-fb", kind)]
    md = read_model_description(str(path))
    messages = []
    cb = fmi2CallbackFunctions()
    cb.logger = fmi2CallbackLoggerTYPE(lambda env, name, status, cat, msg, *a: messages.append((status, msg)))
    cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
    cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
    folder = extract(str(path))
    s = FMU2Slave(guid=md.guid, unzipDirectory=folder, modelIdentifier=md.coSimulation.modelIdentifier)
    s.instantiate(callbacks=cb)
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    vr = [v.valueReference for v in md.modelVariables if v.name in ("q1", "qdot1", "q2", "qdot2")]
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=0.1)
    before = s.getReal(vr)
    start = time.monotonic()
    for H in (1e6, 1000.001, 1e300):
        with pytest.raises(FMICallException) as info:
            s.doStep(currentCommunicationPoint=0.1, communicationStepSize=H)
        assert info.value.status == 2                                     # fmi2Discard
    elapsed = time.monotonic() - start
    assert elapsed < 1.0, elapsed
    assert s.getReal(vr) == before
    assert s.getRealStatus(fmi2LastSuccessfulTime) == pytest.approx(0.1, abs=1e-12)
    assert s.getBooleanStatus(fmi2Terminated) == 0
    s.doStep(currentCommunicationPoint=0.1, communicationStepSize=0.1)    # shorter steps go on
    assert s.getReal(vr) != before
    s.terminate()
    s.freeInstance()
    shutil.rmtree(folder, ignore_errors=True)
    text = [m.decode() if isinstance(m, bytes) else str(m) for st, m in messages if st == 2]
    assert len(text) == 3 and all("above the bound of 1000000 steps" in m for m in text), text


def test_the_bound_takes_about_a_second_at_most(built, tmp_path):
    """The largest allowed step, 1e6 steps of h, on the exo3 closed loop: prints its time (docs/guide.md)."""
    import time
    path = built[("exo3-hgo-do-fb", "closed-loop")]
    md = read_model_description(str(path))
    folder = extract(str(path))
    s = FMU2Slave(guid=md.guid, unzipDirectory=folder, modelIdentifier=md.coSimulation.modelIdentifier)
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    s.exitInitializationMode()
    h = next(v for v in md.modelVariables if v.name == "h").start
    start = time.process_time()
    s.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e6 * float(h))
    elapsed = time.process_time() - start
    s.terminate()
    s.freeInstance()
    shutil.rmtree(folder, ignore_errors=True)
    print(f"one fmi2DoStep of 1e6 steps of h = {h} s, exo3 closed loop: {elapsed:.2f} s CPU")
    assert elapsed < 10.0


@pytest.mark.parametrize("scenario, extra, key", [
    ("hgo-do-fb", ["wearer.mass=70", "wearer.height=1.75", "wearer.capability=0.2", "wearer.capability_end=0.6"],
     "wearer.capability_end"),
    ("gait", ["controller.assist=as-needed", "wearer.capability=0.5"], "controller.assist"),
])
@pytest.mark.parametrize("kind", KINDS)
def test_a_record_that_changes_between_chunks_is_refused_in_one_line(tmp_path, scenario, extra, key, kind):
    """An FMU runs one record throughout: a capability ramp or assist-as-needed (exogen.sim.schedule) would run
    the t = 0 record silently, so the export refuses them before anything is built (exit 2, nothing written)."""
    import sys
    out = tmp_path / "x.fmu"
    sc = exogen.load_scenario(scenario, extra)                 # the scenario itself runs (exogen.simulate)
    with pytest.raises(exogen.ScenarioError) as e:
        fmu.build(sc, kind, out)
    assert str(e.value).count("\n") == 0 and key in str(e.value) and "FMU runs one record" in str(e.value)
    cli = subprocess.run([sys.executable, "-m", "exogen.fmu", scenario, *(a for x in extra for a in ("--set", x)),
                          "--kind", kind, "--out", str(out)], capture_output=True, text=True)
    assert cli.returncode == 2 and cli.stderr.count("\n") == 1 and key in cli.stderr, cli.stderr
    assert list(tmp_path.iterdir()) == []
