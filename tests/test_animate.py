"""`exogen-run --animate` (issue 30 item 7): a stick-figure animation written beside the figures."""
import subprocess
import sys

import numpy as np
import pytest

import exogen
from exogen.results import animate

pytest.importorskip("matplotlib", reason="--animate needs matplotlib (exogen[plot])")


def test_a_one_second_run_writes_its_animation(tmp_path):
    out = tmp_path / "out"
    r = subprocess.run([sys.executable, "-m", "exogen.run", "exo3-hgo-do-fb", "--set", "simulation.duration=1.0", "--set", "disturbance.t_on=0.5",
                        "--animate", "--out", str(out), "--quiet"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    name, how = animate.writer()
    if name is None:
        assert r.stderr.strip() == how and not list((out / "exo3-hgo-do-fb").glob("animation.*"))
        pytest.skip(how)
    path = out / "exo3-hgo-do-fb" / name
    assert path.stat().st_size > 1000
    if name.endswith(".gif"):
        from PIL import Image
        with Image.open(path) as gif:
            assert gif.n_frames == 26                              # 0 .. 1 s at 25 frames per second


def test_the_frames_are_the_runs_positions():
    """Frame k's joints are Model.positions of the run's q at the frame's time; the hip never moves."""
    r = exogen.simulate(exogen.load_scenario("exo3-hgo-do-fb", ["simulation.duration=0.4", "disturbance.t_on=0.2"]))
    t, joints, coms, ref = animate.frames(r)
    m, p = exogen.model("exo3"), r.scenario.params()
    assert np.allclose(np.diff(t), 1 / animate.FPS, atol=r.scenario.h)
    k = int(np.searchsorted(r.t, t[3]))
    assert np.array_equal(joints[3], m.positions(r.x[k, 0::2], p)[0])
    assert np.array_equal(coms[3], m.positions(r.x[k, 0::2], p)[1])
    assert np.all(joints[:, 0] == joints[0, 0]) and joints.shape == (len(t), 4, 2) and ref.shape == joints.shape
