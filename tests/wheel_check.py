"""The installed wheel, outside the clone (CI, .ci/run): a model file the repository does not ship, run
through a scenario file, exogen-run and the Python API, checked against the numpy oracle of its chain; and
docs/urdf.md's walkthrough on the shipped Solo-12 URDF.

    python wheel_check.py CLONE      # in an empty folder, with the wheel's environment first on PATH
"""
import importlib.resources
import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np

import chain_oracle



def scenario_text():
    """The installed wheel's exo3-hgo-do-fb scenario, on models/leg3.toml beside it, for 3 s."""
    from importlib import resources
    text = (resources.files("exogen.scenarios") / "exo3-hgo-do-fb.toml").read_text()
    text = text.replace('name = "exo3-hgo-do-fb"', 'name = "leg3-study"')
    return text.replace('model_file = "exo3"', 'model_file = "models/leg3.toml"')


def run(*argv):
    res = subprocess.run(argv, capture_output=True, text=True)
    assert res.returncode == 0, (argv, res.stdout[-2000:], res.stderr[-2000:])
    return res.stdout


def main(clone):
    import exogen
    here = Path.cwd()
    assert not Path(exogen.__file__).resolve().is_relative_to(Path(clone).resolve()), exogen.__file__
    (here / "models").mkdir()
    (here / "models" / "leg3.toml").write_text(chain_oracle.THREE_LINK)
    (here / "study.toml").write_text(scenario_text())
    run("exogen-run", "study.toml", "--out", "results", "--set", "simulation.duration=3.0",
        "--set", "disturbance.t_on=1.5")
    metrics = json.loads((here / "results" / "leg3-study" / "metrics.json").read_text())
    m = exogen.model("models/leg3.toml")
    rng = np.random.default_rng(7)
    worst = 0.0
    for _ in range(200):
        q, w = rng.uniform(-np.pi, np.pi, 3), rng.uniform(-4, 4, 3)
        for got, want in zip((m.M(q), m.c(q, w), m.G(q)), chain_oracle.terms(chain_oracle.LEG3, q, w)):
            worst = max(worst, np.abs(got - want).max() / max(np.abs(want).max(), 1.0))
    assert worst <= 1e-12, worst
    res = exogen.simulate(exogen.load_scenario("study.toml", ["simulation.duration=3.0", "disturbance.t_on=1.5"]))
    assert np.all(np.isfinite(res.state)) and res.state.shape[1] == len(m.states(res.scenario.kernel_mode))
    listing = run("exogen-cache", "list")
    assert "leg3" in listing, listing
    run("exogen-derive", "models/leg3.toml", "--out", "generated", "--quiet")
    assert (here / "generated" / "leg3_kernels.c").is_file() and (here / "generated" / "leg3_table.c").is_file()
    solo = importlib.resources.files("exogen.scenarios") / "robots"          # docs/urdf.md's walkthrough
    run("exogen-urdf", str(solo / "solo12.urdf"), "--chain", "base_link:FL_FOOT", "--lock", "FL_HAA",
        "--allow-lateral", "--name", "sololeg", "--out", "robots")
    assert (here / "robots" / "sololeg.toml").read_bytes() == (solo / "sololeg.toml").read_bytes()
    assert (solo / "NOTICE.md").is_file() and (solo / "LICENSE-example-robot-data.txt").is_file()
    run("exogen-run", "solo-leg", "--out", "results", "--set", "simulation.duration=2.0", "--set",
        "disturbance.t_on=1.0")
    assert (here / "results" / "solo-leg" / "metrics.json").is_file()
    print(f"installed wheel: {exogen.__file__}; leg3.toml by path: M, c, G within {worst:.1e} of the oracle; "
          f"exogen-run wrote {len(metrics)} metric groups; cache: {os.environ.get('EXOGEN_CACHE')}")


if __name__ == "__main__":
    main(sys.argv[1])
