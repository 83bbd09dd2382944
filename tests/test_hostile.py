"""Hostile input (issue 13): every bad input is one `error:` line, exit 2, nothing written, nothing lost.

Each CLI case runs `python -m exogen.run` or `python -m exogen.sweep` in a
subprocess with its working directory in tmp_path, beside a user's folder and
file in --out; the whole tmp_path must be byte for byte as it was.
"""
import errno
import json
import importlib
import os
import shutil
import signal
import stat
import subprocess
import sys
import time
import tracemalloc
from pathlib import Path

import numpy as np
import pytest

import exogen
from exogen import folders, safety, scenario
from exogen.results import output, tables
from exogen.errors import ScenarioError, UsageError

SWEEP = importlib.import_module("exogen.sweep")
NOMINAL = (scenario.scenario_dir() / "nominal.toml").read_text()
FAST = ["--set", "simulation.h=0.01", "--set", "simulation.duration=11.0"]
HUGE = "1" + "0" * 400
ROOT = os.geteuid() == 0
SPEC = ('name = "sw"\nbase = "nominal"\nset = ["simulation.h=0.01", "simulation.duration=11.0"]\nsamples = 4\n'
        '[[vary]]\nkey = "plant.m"\ndist = "uniform"\nlow = 0.8\nhigh = 1.2\n')


def spec_text(**changes):
    """SPEC with top-level keys replaced (TOML values as text)."""
    lines = [ln for ln in SPEC.splitlines() if ln.split(" = ")[0] not in changes]
    return "\n".join([f"{k} = {v}" for k, v in changes.items()] + lines) + "\n"


def cli(module, *args, cwd, timeout=60):
    return subprocess.run([sys.executable, "-m", f"exogen.{module}", *map(str, args)], cwd=cwd,
                          capture_output=True, text=True, timeout=timeout)


def snapshot(root):
    """{relative path: file bytes, link target or None for folders} of everything under root."""
    out = {}
    for d, dirs, files in os.walk(root):
        for n in dirs + files:
            p = Path(d) / n
            rel = str(p.relative_to(root))
            if p.is_symlink():
                out[rel] = ("link", os.readlink(p))
            elif p.is_dir():
                out[rel] = None
            elif not p.is_file():                      # a FIFO or a device: never read (it would block)
                out[rel] = ("special", stat.S_IFMT(p.lstat().st_mode))
            else:
                try:
                    out[rel] = p.read_bytes()
                except PermissionError:
                    out[rel] = ("unreadable", p.stat().st_size)
    return out


def assert_one_error(res, words=(), status=2):
    assert res.returncode == status, (res.returncode, res.stderr)
    assert "Traceback" not in res.stderr, res.stderr
    lines = [ln for ln in res.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("error: "), res.stderr
    for w in words:
        assert w in lines[0], (w, lines[0])


@pytest.fixture(scope="module")
def made(tmp_path_factory):
    """A run result and a sweep result exogen wrote, to copy into cases."""
    root = tmp_path_factory.mktemp("made")
    (root / "sw.toml").write_text(SPEC)
    assert cli("run", "nominal", "--out", root / "runs", "--quiet", *FAST, cwd=root).returncode == 0
    assert cli("sweep", "sw.toml", "--out", root / "sweeps", "--quiet", cwd=root).returncode == 0
    return root


# --- case set-ups: each writes into the case's folder `w` (the working directory; w/out is --out) --------

def _file(name, text):
    return lambda w, made: (w / name).write_text(text)


def _bytes(name, data):
    return lambda w, made: (w / name).write_bytes(data)


def _scn(**keys):
    """A scenario file bad.toml: nominal with keys replaced; section__key for a key of [section]."""
    def make(w, made):
        lines, section = [], ""
        todo = {tuple(k.split("__")) if "__" in k else ("", k): v for k, v in keys.items()}
        for ln in NOMINAL.splitlines():
            if ln.startswith("["):
                section = ln.split("]")[0][1:]
            key = (section, ln.split("=")[0].strip())
            lines.append(f"{key[1]} = {todo.pop(key)}" if "=" in ln and key in todo else ln)
        assert not todo, todo
        (w / "bad.toml").write_text("\n".join(lines) + "\n")
    return make


def _copy(what, dest):
    return lambda w, made: shutil.copytree(made / what, w / dest, symlinks=True)


def _edit_csv(fn):
    """Copy the made sweep into out/ and rewrite its samples.csv with fn(text)."""
    def make(w, made):
        shutil.copytree(made / "sweeps" / "sw", w / "out" / "sw")
        p = w / "out" / "sw" / "samples.csv"
        p.write_bytes(fn(p.read_bytes()))
        (w / "sw.toml").write_text(SPEC)
    return make


def _both(*fns):
    def make(w, made):
        for f in fns:
            f(w, made)
    return make


def _user_folder(name):
    def make(w, made):
        (w / "out" / name).mkdir()
        (w / "out" / name / "thesis.tex").write_text("years of work")
        (w / "out" / name / "samples.csv").write_text("sample,status\n")
    return make


def _symlink(name):
    return lambda w, made: (w / "out" / name).symlink_to(w / "out" / "mine", target_is_directory=True)


def _readonly(name):
    def make(w, made):
        (w / name).mkdir()
        os.chmod(w / name, 0o555)
    return make


def _unreadable(name, text):
    def make(w, made):
        (w / name).write_text(text)
        os.chmod(w / name, 0)
    return make


def _fifo(name):
    return lambda w, made: os.mkfifo(w / name)


def _table_scn(csv_setup):
    """bad.toml: nominal with a [reference] table t.csv, which csv_setup makes."""
    def make(w, made):
        text = NOMINAL.split("[reference]")
        rest = text[1].split("\n[", 1)[1]
        (w / "bad.toml").write_text(text[0] + '[reference]\nkind = "table"\nfile = "t.csv"\n\n[' + rest)
        csv_setup(w, made)
    return make


def _grid(n, samples):
    values = ", ".join(f"{1 + i / 1e5:.5f}" for i in range(n))
    return (f'name = "g"\nbase = "nominal"\nsamples = {samples}\n'
            f'[[vary]]\nkey = "controller.Tp"\ndist = "grid"\nvalues = [{values}]\n'
            f'[[vary]]\nkey = "controller.alpha"\ndist = "grid"\nscale = "absolute"\nvalues = [{values}]\n')


#: an absolute name the cases give, outside the working folder: {ABS} becomes tmp_path/abs (no fixed name
#: under the shared temporary folder); snapshot(tmp_path) then proves nothing appeared there
ABS = "{ABS}"
SKIP_ROOT = pytest.mark.skipif(ROOT, reason="root ignores file permissions")

RUN_CASES = [
    # data loss and writes outside --out: names
    ("name-dotdot", ["nominal", "--set", 'name=".."', "--force"], None, ["--set", "name", "'..'", "safe file name"]),
    ("name-dot", ["nominal", "--set", 'name="."', "--force"], None, ["--set", "name", "'.'"]),
    ("name-empty", ["nominal", "--set", 'name=""', "--force"], None, ["--set", "name", "''"]),
    ("name-up", ["nominal", "--set", 'name="../../x"'], None, ["--set", "name", "../../x"]),
    ("name-absolute", ["nominal", "--set", f'name="{ABS}/exogen-abs"'], None, ["--set", "name", f"{ABS}/exogen-abs"]),
    ("name-separator", ["nominal", "--set", 'name="a/b"'], None, ["--set", "name"]),
    ("name-space", ["nominal", "--set", 'name="a b"'], None, ["--set", "name", "allowed"]),
    ("name-long", ["nominal", "--set", f'name="{"x" * 300}"'], None, ["--set", "name"]),
    ("name-int", ["nominal", "--set", "name=7"], None, ["--set", "name", "expected a string"]),
    ("name-bare-dotdot", ["nominal", "--set", "name=.."], None, ["--set", "cannot parse"]),
    ("file-name-up", ["bad.toml"], _scn(name='"../escape"'), ["bad.toml", "name", "../escape"]),
    ("file-name-empty", ["bad.toml", "--force"], _scn(name='""'), ["bad.toml", "name"]),
    # existing results
    ("exists-no-force", ["nominal", *FAST], _copy("runs/nominal", "out/nominal"), ["exists", "--force"]),
    ("force-user-folder", ["nominal", "--force"], _user_folder("nominal"), ["not written by exogen", "refusing"]),
    ("force-symlink", ["nominal", "--force"], _symlink("nominal"), ["not written by exogen"]),
    ("force-sweep-folder", ["nominal", "--force"], _copy("sweeps/sw", "out/nominal"), ["not written by exogen run"]),
    # the output folder
    ("out-is-file", ["nominal", "--out", "out/notes.txt"], None, ["--out", "not a folder"]),
    ("out-under-file", ["nominal", "--out", "out/notes.txt/sub"], None, ["--out", "not a folder"]),
    ("out-dev-null", ["nominal", "--out", "/dev/null"], None, ["--out /dev/null", "not a folder"]),
    ("out-proc", ["nominal", "--out", "/proc/exogen-results"], None, ["--out /proc/exogen-results", "cannot write"]),
    ("out-proc-self", ["nominal", "--out", "/proc/self"], None, ["--out /proc/self", "cannot write"]),
    ("out-sysfs", ["nominal", "--out", "/sys/exogen-results"], None, ["--out /sys/exogen-results"]),
    pytest.param("out-read-only", ["nominal", "--out", "ro"], _readonly("ro"), ["--out ro", "cannot write"],
                 marks=SKIP_ROOT),
    pytest.param("out-no-permission", ["nominal", "--out", "ro/sub"], _readonly("ro"), ["--out ro/sub"],
                 marks=SKIP_ROOT),
    # unreadable input
    ("not-utf8", ["bad.toml"], _bytes("bad.toml", b'name = "\xff\xfe"\n'), ["bad.toml", "not UTF-8"]),
    ("folder-toml", ["dir.toml"], lambda w, m: (w / "dir.toml").mkdir(), ["dir.toml", "is a folder"]),
    ("missing-file", ["nope/x.toml"], None, ["no such scenario file"]),
    ("bad-toml", ["bad.toml"], _file("bad.toml", "mode = ["), ["not valid TOML"]),
    pytest.param("unreadable", ["bad.toml"], _unreadable("bad.toml", NOMINAL), ["bad.toml", "cannot read"],
                 marks=SKIP_ROOT),
    # numbers
    ("huge-int-file", ["bad.toml"], _scn(**{"controller__Tp": HUGE}), ["bad.toml", "controller.Tp", "too large"]),
    ("huge-int-list", ["bad.toml"], _scn(**{"reference__amp": f"[0.5, {HUGE}]"}), ["reference.amp[1]", "too large"]),
    ("huge-int-top", ["bad.toml"], _scn(description=HUGE), ["bad.toml", "description", "too large"]),
    ("huge-int-set", ["nominal", "--set", f"controller.alpha={HUGE}"], None, ["--set", "controller.alpha", "too large"]),
    ("huge-int-set-list", ["nominal", "--set", f"initial.x=[0, 0, 0, {HUGE}]"], None, ["--set", "initial.x"]),
    ("t-on-after-end-set", ["nominal", "--set", "disturbance.t_on=40"], None,
     ["--set", "disturbance.t_on", "simulation.duration = 30"]),
    ("t-on-after-end-file", ["bad.toml"], _scn(**{"simulation__duration": "5.0"}),
     ["bad.toml", "disturbance.t_on", "duration = 5"]),
    ("set-blamed-not-file", ["nominal", "--set", "simulation.h=50"], None, ["error: --set: simulation.h"]),
    ("set-blamed-missing", ["nominal", "--set", "gains=custom"], None, ["error: --set: controller.kp"]),
    ("memory-1e9-steps", ["nominal", "--set", "simulation.h=1e-8", "--set", "simulation.duration=10.0"], None,
     ["memory", "available"]),
    # arithmetic in validation (issue 33): never an ArithmeticError, the key named
    ("tp-overflow", ["nominal", "--set", "controller.Tp=1e200"], None, ["--set", "controller.Tp", "gains"]),
    ("tp-underflow", ["nominal", "--set", "controller.Tp=1e-170"], None, ["--set", "controller.Tp", "gains"]),
    ("h-smallest-double", ["nominal", "--set", "simulation.h=5e-324", "--set", "simulation.duration=5e-324"], None,
     ["--set", "disturbance.t_on", "step grid"]),
    ("rate-underflow", ["hgo-do-fb", "--set", "controller.rate_hz=1e-320"], None, ["--set", "controller.rate_hz"]),
    # physical bounds (exogen.bounds)
    ("mass-1e308", ["nominal", "--set", "plant.m=1e308"], None, ["--set", "plant.m1", "<= 1e+06"]),
    ("mass-near-zero", ["nominal", "--set", "parameters.m=1e-300"], None, ["--set", "parameters.m1", ">= 1e-06"]),
    ("inertia-huge-file", ["bad.toml"], _scn(**{"parameters__I": "[1e300, 0.02]"}), ["bad.toml", "parameters.I1"]),
    # special files: refused at once, never read (a FIFO would block, /dev/zero never ends)
    ("scenario-fifo", ["fifo.toml"], _fifo("fifo.toml"), ["fifo.toml", "not a regular file"]),
    ("scenario-dev-zero", ["/dev/zero"], None, ["/dev/zero", "not a regular file"]),
    ("table-fifo", ["bad.toml"], _table_scn(_fifo("t.csv")), ["reference.file", "t.csv", "not a regular file"]),
    ("table-rows-closer-than-h", ["bad.toml"], _table_scn(_file("t.csv", "t,q1,q2\n" + "".join(
        f"{i * 1e-5 if i < 6 else 30.0 * i / 40:.6g},{0.3 + 0.01 * (i % 2):g},0.2\n" for i in range(41)))),
     ["reference.file", "closer than the step", "allowed at most 0.1 rad"]),
    # the command line itself
    ("argparse-unknown", ["nominal", "--bogus"], None, ["unrecognized arguments: --bogus"]),
    ("argparse-choice", ["nominal", "--model", "quantum"], None, ["--model", "invalid choice"]),
    ("argparse-missing-value", ["nominal", "--set"], None, ["--set", "expected one argument"]),
    ("no-scenario", [], None, ["no scenario given"]),
    ("unknown-bare-name", ["nominal2"], None, ["unknown scenario", "'nominal2'"]),
]

SWEEP_CASES = [
    ("sweep-name-int", ["s.toml"], _file("s.toml", spec_text(name="5")), ["s.toml", "name", "expected a string"]),
    ("sweep-name-up", ["s.toml"], _file("s.toml", spec_text(name='"../../x"')), ["s.toml", "name", "../../x"]),
    ("sweep-name-dot", ["s.toml", "--force"], _file("s.toml", spec_text(name='"."')), ["name", "'.'"]),
    ("sweep-name-empty", ["s.toml", "--force"], _file("s.toml", spec_text(name='""')), ["name", "''"]),
    ("sweep-name-absolute", ["s.toml"], _file("s.toml", spec_text(name=f'"{ABS}/sw"')), ["name", f"{ABS}/sw"]),
    ("sweep-name-from-file", ["my sweep.toml"], _file("my sweep.toml", SPEC.replace('name = "sw"\n', "")),
     ["name", "set name"]),
    ("sweep-not-utf8", ["s.toml"], _bytes("s.toml", b'base = "nominal\xff"\n'), ["s.toml", "not UTF-8"]),
    pytest.param("sweep-unreadable", ["s.toml"], _unreadable("s.toml", SPEC), ["s.toml", "cannot read"],
                 marks=SKIP_ROOT),
    ("sweep-folder", ["dir.toml"], lambda w, m: (w / "dir.toml").mkdir(), ["dir.toml", "is a folder"]),
    ("sweep-missing", ["nope.toml"], None, ["no such sweep spec"]),
    ("sweep-huge-int", ["s.toml"], _file("s.toml", SPEC.replace("low = 0.8", f"low = {HUGE}")),
     ["vary[0].low", "too large"]),
    ("sweep-huge-samples", ["s.toml"], _file("s.toml", spec_text(samples=HUGE)), ["samples", "too large"]),
    ("sweep-relative-missing", ["s.toml"], _file("s.toml", SPEC.replace('"plant.m"', '"actuator.tau_max"')),
     ["vary[0].scale", "actuator.tau_max", "absolute"]),
    ("sweep-1e9-samples", ["s.toml"], _file("s.toml", spec_text(samples="1_000_000_000")), ["memory", "available"]),
    ("sweep-3000-grid", ["g.toml"], _file("g.toml", _grid(3000, 10)), ["9e+07 samples", "memory"]),
    ("sweep-t-on-after-end", ["s.toml"], _file("s.toml", SPEC.replace("simulation.duration=11.0",
                                                                        "simulation.duration=5.0")),
     ["base", "disturbance.t_on"]),
    ("sweep-out-file", ["s.toml", "--out", "out/notes.txt"], _file("s.toml", SPEC), ["not a folder"]),
    ("sweep-out-dev-null", ["s.toml", "--out", "/dev/null"], _file("s.toml", SPEC), ["--out /dev/null"]),
    ("sweep-out-proc", ["s.toml", "--out", "/proc/sweeps"], _file("s.toml", SPEC), ["--out /proc/sweeps"]),
    ("sweep-exists-no-force", ["sw.toml"], _both(_file("sw.toml", SPEC), _copy("sweeps/sw", "out/sw")),
     ["exists", "--force"]),
    ("sweep-force-user-folder", ["sw.toml", "--force"], _both(_file("sw.toml", SPEC), _user_folder("sw")),
     ["not written by exogen"]),
    ("sweep-resume-user-folder", ["sw.toml", "--resume"], _both(_file("sw.toml", SPEC), _user_folder("sw")),
     ["not written by exogen"]),
    ("sweep-resume-nothing", ["sw.toml", "--resume"], _file("sw.toml", SPEC), ["--resume", "no"]),
    ("sweep-resume-other-spec", ["sw.toml", "--resume"],
     _both(_copy("sweeps/sw", "out/sw"), _file("sw.toml", SPEC.replace("high = 1.2", "high = 1.3"))),
     ["--resume", "different spec"]),
    ("sweep-resume-truncated", ["sw.toml", "--resume"], _edit_csv(lambda b: b[:-7]), ["samples.csv", "truncated"]),
    ("sweep-resume-bad-number", ["sw.toml", "--resume"],
     _edit_csv(lambda b: b.replace(b",ok,", b",ok,abc", 1)), ["samples.csv", "line"]),
    ("sweep-resume-edited-input", ["sw.toml", "--resume"],
     _edit_csv(lambda b: b.replace(b"\n0,", b"\n0,9", 1)), ["samples.csv", "sample 0", "differ"]),
    ("sweep-resume-bad-status", ["sw.toml", "--resume"],
     _edit_csv(lambda b: b.replace(b",ok,", b",fine,", 1)), ["samples.csv", "status 'fine'"]),
    ("sweep-resume-extra-field", ["sw.toml", "--resume"],
     _edit_csv(lambda b: b.replace(b"\r\n1,", b",7\r\n1,", 1)), ["samples.csv", "number of fields"]),
    ("sweep-resume-repeated", ["sw.toml", "--resume"],
     _edit_csv(lambda b: b + b.split(b"\r\n")[1] + b"\r\n"), ["samples.csv", "repeated"]),
    ("sweep-resume-no-header", ["sw.toml", "--resume"], _edit_csv(lambda b: b"\r\n"), ["samples.csv", "header"]),
    ("sweep-resume-not-utf8", ["sw.toml", "--resume"], _edit_csv(lambda b: b"\xff" + b), ["not UTF-8"]),
    ("sweep-dask-refused", ["sw.toml", "--dask", "tcp://127.0.0.1:9", "--dask-timeout", "1"],
     _file("sw.toml", SPEC), ["--dask tcp://127.0.0.1:9", "cannot reach"]),
    ("sweep-dask-garbage", ["sw.toml", "--dask", "no address at all", "--dask-timeout", "1"],
     _file("sw.toml", SPEC), ["--dask", "cannot reach"]),
    ("sweep-dask-timeout-0", ["sw.toml", "--dask", "tcp://x:1", "--dask-timeout", "0"], _file("sw.toml", SPEC),
     ["--dask-timeout"]),
    ("sweep-threads-0", ["sw.toml", "--threads", "0"], _file("sw.toml", SPEC), ["--threads must be >= 1"]),
    ("sweep-threads-word", ["sw.toml", "--threads", "many"], _file("sw.toml", SPEC), ["--threads", "invalid int"]),
    ("sweep-no-spec", [], None, ["required", "spec"]),
]


PLANT = ["nominal", "--kind", "plant"]
FMU_CASES = [
    ("fmu-out-folder", [*PLANT, "--out", "out/mine"], None, ["--out out/mine", "is a folder"]),
    ("fmu-out-folder-force", [*PLANT, "--out", "out/mine", "--force"], None, ["--out out/mine", "is a folder"]),
    ("fmu-out-symlink-folder", [*PLANT, "--out", "out/link", "--force"], _symlink("link"), ["is a folder"]),
    ("fmu-out-under-file", [*PLANT, "--out", "out/notes.txt/x.fmu"], None, ["--out out/notes.txt", "not a folder"]),
    ("fmu-exists-no-force", [*PLANT, "--out", "out/notes.txt"], None, ["--out out/notes.txt", "exists", "--force"]),
    ("fmu-dev-null-force", [*PLANT, "--out", "/dev/null", "--force"], None, ["/dev/null", "not a regular file"]),
    ("fmu-out-proc", [*PLANT, "--out", "/proc/exogen.fmu"], None, ["--out /proc", "cannot write"]),
    pytest.param("fmu-out-read-only", [*PLANT, "--out", "ro/x.fmu"], _readonly("ro"), ["--out ro", "cannot write"],
                 marks=SKIP_ROOT),
    ("fmu-bad-scenario-first", ["nominal", "--out", "out/mine"], None, ["controller.rate_hz"]),
    ("fmu-argparse-kind", [*PLANT[:1], "--kind", "both", "--out", "x.fmu"], None, ["--kind", "invalid choice"]),
]


def _prepare(tmp_path, made, setup):
    w = tmp_path / "w"
    (w / "out" / "mine").mkdir(parents=True)
    (w / "out" / "mine" / "data.csv").write_text("1,2,3\n")
    (w / "out" / "notes.txt").write_text("my notes")
    if setup is not None:
        setup(w, made)
    return w


@pytest.mark.parametrize("case, args, setup, words", RUN_CASES + SWEEP_CASES + FMU_CASES,
                         ids=[c.values[0] if hasattr(c, "marks") else c[0] for c in RUN_CASES + SWEEP_CASES + FMU_CASES])
def test_hostile_cli_input_is_one_line_exit_2_nothing_written(tmp_path, made, case, args, setup, words):
    module = case.split("-")[0] if case.startswith(("sweep", "fmu")) else "run"
    w = _prepare(tmp_path, made, setup)
    outside = tmp_path / "abs"
    outside.mkdir()
    args, words = ([a.replace(ABS, str(outside)) for a in x] for x in (args, words))
    for f in w.glob("*.toml"):
        if f.is_file() and not f.is_symlink() and ABS in f.read_text(errors="replace"):
            f.write_text(f.read_text().replace(ABS, str(outside)))
    before = snapshot(tmp_path)
    res = cli(module, *args, *([] if "--out" in args else ["--out", "out"]), cwd=w)
    assert_one_error(res, words)
    assert snapshot(tmp_path) == before


def test_enough_cases():
    assert len(RUN_CASES) + len(SWEEP_CASES) >= 60


# --- the rules that let things through, each checked for what it keeps ------------------------------

def test_a_folder_named_like_a_bundled_scenario_does_not_shadow_it(tmp_path):
    (tmp_path / "nominal").mkdir()
    (tmp_path / "nominal" / "x").write_text("not a scenario")
    (tmp_path / "hgo-do").write_text("not a scenario either")
    res = cli("run", "nominal", "--out", ".", "--quiet", *FAST, cwd=tmp_path)
    assert res.returncode == 2 and "not written by exogen" in res.stderr        # ./nominal is the user's
    res = cli("run", "hgo-do", "--out", "r", "--quiet", *FAST, cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    assert 'name = "hgo-do"' in (tmp_path / "r" / "hgo-do" / "scenario.toml").read_text()
    # after --out . the result folder does not shadow the scenario either
    res = cli("run", "do-full-state", "--out", ".", "--quiet", *FAST, cwd=tmp_path)
    assert res.returncode == 0 and (tmp_path / "do-full-state").is_dir()
    res = cli("run", "do-full-state", "--out", ".", "--quiet", "--force", *FAST, cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    assert (tmp_path / "nominal" / "x").read_text() == "not a scenario"


def test_force_replaces_only_exogen_results_and_leaves_no_temporaries(tmp_path, made):
    out = tmp_path / "out"
    shutil.copytree(made / "runs", out)
    (out / "mine").mkdir()
    res = cli("run", "nominal", "--out", out, "--quiet", "--force", *FAST, cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    manifest = json.loads((out / "nominal" / folders.MANIFEST).read_text())
    assert manifest["written_by"] == "exogen" and manifest["kind"] == "run"
    assert sorted(p.name for p in out.iterdir()) == ["mine", "nominal"]


@pytest.mark.parametrize("theirs", [["theirs.txt"], []])
def test_a_result_appearing_during_the_write_is_never_replaced(tmp_path, theirs):
    target = tmp_path / "r"
    with pytest.raises(UsageError, match="appeared"):
        with folders.atomic_dir(target) as tmp:
            (tmp / "a").write_text("mine")
            target.mkdir()                          # another run (or the user) wins the race
            for n in theirs:
                (target / n).write_text("theirs")
    assert sorted(p.name for p in target.iterdir()) == theirs
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r"]          # no temporary left


def test_rename_noreplace_refuses_an_existing_empty_folder(tmp_path):
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    with pytest.raises(FileExistsError):
        folders.rename_noreplace(tmp_path / "a", tmp_path / "b")
    folders.rename_noreplace(tmp_path / "a", tmp_path / "c")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["b", "c"]


def test_a_full_disk_is_one_line_and_leaves_nothing(tmp_path, monkeypatch, capsys):
    def full(*a, **k):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC))
    monkeypatch.setattr(output.np, "savez", full)
    from exogen.run import main
    assert main(["nominal", "--out", str(tmp_path), "--quiet", *FAST]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "No space left on device" in err[0] and err[0].startswith("error: ")
    assert list(tmp_path.iterdir()) == []


def _dead_pid():
    p = subprocess.Popen([sys.executable, "-c", "pass"])
    p.wait()
    return p.pid


def test_stale_temporaries_of_dead_runs_are_cleaned_and_nothing_else(tmp_path):
    host = __import__("socket").gethostname()
    dead, me = _dead_pid(), os.getpid()

    def tmp(name, owner):
        d = tmp_path / name
        d.mkdir()
        (d / "trajectory.csv").write_text("partial")
        if owner is not None:
            (d / folders.PID_FILE).write_text(json.dumps(owner))
        return d

    stale = tmp(".nominal.tmp-aaaa", {"pid": dead, "start": None, "host": host, "name": "nominal"})
    alive = tmp(".nominal.tmp-bbbb", {"pid": me, "start": folders._start_time(me), "host": host, "name": "nominal"})
    unmarked = tmp(".nominal.tmp-cccc", None)
    other_host = tmp(".nominal.tmp-dddd", {"pid": dead, "host": "elsewhere", "name": "nominal"})
    other_name = tmp(".nominal.tmp-x.tmp-eeee", {"pid": dead, "host": host, "name": "nominal.tmp-x"})
    reused = tmp(".nominal.tmp-ffff", {"pid": me, "start": -1, "host": host, "name": "nominal"})
    users = tmp(".nominal.tmp-notes", None)
    old = tmp(".nominal.old-gggg", {"pid": dead, "host": host, "name": "nominal"})
    (old / "nominal").mkdir()
    (old / "nominal" / "metrics.json").write_text("{}")
    (old / "nominal" / folders.MANIFEST).write_text(json.dumps({"written_by": "exogen", "kind": "run"}))
    with pytest.raises(UsageError, match="exists; pass --force"):
        folders.check_target(tmp_path / "nominal", "run")
    assert not stale.exists() and not reused.exists() and not old.exists()
    assert alive.exists() and unmarked.exists() and other_host.exists() and other_name.exists() and users.exists()
    # a --force killed between moving the old result aside and putting the new one in: the old one is back
    assert (tmp_path / "nominal" / "metrics.json").read_text() == "{}"


def test_metrics_and_summary_of_diverged_runs_are_strict_json(tmp_path):
    # a physically unstable loop (the DO outruns the HGO it feeds: alpha = 64, theta = 10), not RK4's doing
    res = cli("run", "hgo-do-fb", "--out", tmp_path, "--set", "controller.alpha=64", "--set", "controller.theta=10",
              cwd=tmp_path)
    assert res.returncode == 1 and "diverged" in res.stderr and "Traceback" not in res.stderr
    text = (tmp_path / "hgo-do-fb" / "metrics.json").read_text()

    def reject(c):
        raise AssertionError(f"non-strict JSON constant {c}")
    m = json.loads(text, parse_constant=reject)
    assert m["diverged"]["t"] > 0 and "null" in text
    assert safety.strict_json({"a": [float("nan"), float("inf"), 1.0]}) == \
        '{\n  "a": [\n    null,\n    null,\n    1.0\n  ]\n}\n'


def test_list_into_a_closed_pipe_ends_quietly(tmp_path):
    p = subprocess.Popen([sys.executable, "-m", "exogen.run", "--list"], cwd=tmp_path, stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE)
    p.stdout.close()                                 # `| head` that has already gone
    err = p.stderr.read().decode()
    assert p.wait(timeout=60) == 141 and err == ""


@pytest.mark.parametrize("sig", [signal.SIGINT, signal.SIGTERM])
def test_ctrl_c_or_sigterm_is_one_line_exit_130_and_writes_nothing(tmp_path, sig):
    out = tmp_path / "out"
    # Ctrl-C as a terminal delivers it, even when this test runs where SIGINT is ignored (a background job
    # of a non-interactive shell), which the child would otherwise inherit
    p = subprocess.Popen([sys.executable, "-m", "exogen.run", "hgo-do", "--out", str(out), "--quiet",
                          "--set", "simulation.duration=1000.0"], cwd=tmp_path, stderr=subprocess.PIPE, text=True,
                         preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    deadline = time.monotonic() + 30
    while not out.exists() and time.monotonic() < deadline:   # --out appears once the run is checked
        time.sleep(0.02)
    time.sleep(0.1)                                           # into the simulation (~1 s)
    p.send_signal(sig)
    err = p.stderr.read()
    assert p.wait(timeout=60) == 130
    assert err.strip() == "error: interrupted"
    assert list(out.iterdir()) == []


# --- the Python API -----------------------------------------------------------------------------------

@pytest.mark.parametrize("make, call, words", [
    (lambda p: p.write_bytes(b"\xffname = 1"), lambda p: exogen.load_scenario(p), ["not UTF-8"]),
    (lambda p: p.write_text(NOMINAL.replace("Tp = 0.5", f"Tp = {HUGE}")), lambda p: exogen.load_scenario(p),
     ["controller.Tp", "too large"]),
    (lambda p: p.mkdir(), lambda p: exogen.load_scenario(p), ["is a folder"]),
    (None, lambda p: exogen.load_scenario("nominal", ['name="../x"']), ["--set", "name"]),
    (None, lambda p: exogen.load_scenario("nominal", [f"controller.Tp={HUGE}"]), ["--set", "controller.Tp"]),
    (None, lambda p: SWEEP.parse_spec({"base": "nominal", "name": 3, "vary": [
        {"key": "plant.m", "dist": "grid", "values": [1]}]}), ["name", "expected a string"]),
    (None, lambda p: SWEEP.parse_spec({"base": "nominal", "vary": [
        {"key": "actuator.tau_max", "dist": "grid", "values": [1]}]}), ["vary[0].scale", "absolute"]),
    (None, lambda p: SWEEP.parse_spec({"base": "nominal", "threshold": 10**400, "vary": []}), ["threshold"]),
    (lambda p: p.write_text("sample,status\n0,ok"), lambda p: SWEEP.read_rows(p), ["truncated"]),
    (lambda p: p.write_text("sample,status\nx,ok\n"), lambda p: SWEEP.read_rows(p), ["line 2"]),
    (lambda p: p.write_text("x"), lambda p: folders.check_target(p / "r", "run"), ["not a folder"]),
])
def test_api_hostile_input_raises_one_line(tmp_path, make, call, words):
    p = tmp_path / "in.toml"
    if make is not None:
        make(p)
    with pytest.raises((ScenarioError, UsageError)) as info:
        call(p)
    msg = str(info.value)
    assert "\n" not in msg and all(w in msg for w in words), msg


def test_bare_name_is_bundled_even_with_a_folder_of_that_name(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "nominal").mkdir()
    assert exogen.load_scenario("nominal").source == "scenarios/nominal.toml"
    (tmp_path / "nominal.toml").write_text(NOMINAL.replace('name = "nominal"', 'name = "local"'))
    assert exogen.load_scenario("nominal.toml").name == "local"


def test_a_sample_with_t_on_after_the_end_is_invalid_not_run():
    sp = SWEEP.parse_spec({"base": "nominal", "set": ["simulation.duration=11.0", "simulation.h=0.01"],
                           "vary": [{"key": "disturbance.t_on", "dist": "grid", "scale": "absolute",
                                     "values": [5.0, 20.0]}]})
    rows = exogen.sweep(sp, threads=1).rows
    assert rows[0]["status"] == "ok" and rows[1]["status"] == "invalid" and "t_on" in rows[1]["error"]


def test_memory_check_reads_the_machine():
    avail = safety.available_memory()
    assert avail is None or avail > 0
    with pytest.raises(UsageError, match="needs about 1e\\+03 PB"):
        safety.check_memory(10**18, "this")


def traced_peak(work):
    """The peak of the memory Python and numpy allocate (tracemalloc) while work() runs, in bytes."""
    tracemalloc.start()
    try:
        work()
        return tracemalloc.get_traced_memory()[1]
    finally:
        tracemalloc.stop()


@pytest.mark.parametrize("name", ["nominal", "exo3-hgo-do-fb"])
def test_run_memory_estimate_covers_a_measured_run(name):
    """output.run_bytes against what a run allocates: the simulation and the table trajectory.csv is written
    from, traced; the estimate is at least that and at most twice it (measured: 1.3-1.7x)."""
    sc = exogen.load_scenario(name)
    peak = traced_peak(lambda: np.column_stack([c for _, c in tables.named(exogen.simulate(sc))]))
    assert peak <= output.run_bytes(sc) <= 2 * peak, (output.run_bytes(sc), peak)


def test_sweep_memory_estimate_covers_a_measured_sweep(tmp_path):
    """SWEEP.sweep_bytes against what a sweep of 4,000 batched samples allocates, run and written, traced (after
    one small sweep has imported and warmed everything): at least that, at most 3x (measured: 2.4x)."""
    def spec(samples):
        return SWEEP.parse_spec({"base": "nominal", "samples": samples, "set": [
            "simulation.duration=0.5", "disturbance.t_on=0.2"], "vary": [
            {"key": "plant.m", "dist": "uniform", "low": 0.8, "high": 1.2}]})
    SWEEP.write(tmp_path / "warm", spec(10), exogen.sweep(spec(10), threads=1))
    sp = spec(4000)
    peak = traced_peak(lambda: SWEEP.write(tmp_path / "out", sp, exogen.sweep(sp, threads=1)))
    assert len(SWEEP.read_rows(tmp_path / "out" / "samples.csv")) == 4000
    assert peak <= SWEEP.sweep_bytes(sp) <= 3 * peak, (SWEEP.sweep_bytes(sp), peak)


def test_a_worker_without_exogen_fails_in_one_line(tmp_path):
    distributed = pytest.importorskip("distributed")
    block = tmp_path / "block.py"
    block.write_text("import sys\nsys.modules['exogen'] = None\n")
    sp = SWEEP.parse_spec({"base": "nominal", "vary": [{"key": "plant.m", "dist": "grid", "values": [1.0]}]})
    with distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True, dashboard_address=None,
                                  preload=[str(block)]) as cluster:
        with pytest.raises(UsageError) as info:
            exogen.sweep(sp, dask=cluster.scheduler_address)
    assert "cannot import exogen" in str(info.value) and "\n" not in str(info.value)


def test_strict_json_keeps_finite_numbers():
    assert json.loads(safety.strict_json({"x": np.float64(2.5), "y": [np.int64(3)]})) == {"x": 2.5, "y": [3]}


def test_two_runs_racing_to_one_folder_keep_one_result(tmp_path):
    args = [sys.executable, "-m", "exogen.run", "nominal", "--out", "out", "--quiet", *FAST]
    procs = [subprocess.Popen(args, cwd=tmp_path, stderr=subprocess.PIPE, text=True) for _ in range(2)]
    results = sorted((p.wait(timeout=120), p.stderr.read()) for p in procs)
    assert [r[0] for r in results] == [0, 2], results
    assert results[1][1].startswith("error: ") and ("exists" in results[1][1] or "appeared" in results[1][1])
    assert sorted(p.name for p in (tmp_path / "out").iterdir()) == ["nominal"]
    assert folders.owned(tmp_path / "out" / "nominal", "run")
