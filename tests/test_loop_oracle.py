"""The compiled closed loops of exo2, exo3 and a 4-link model file loaded by path (tests/data/chain4.toml)
against tests/loop_oracle.py, a numpy oracle written from docs/design.md (issue 31): the right-hand side and
the recorded outputs of every mode (hgo-do with beta = 0 and hgo-do-fb with beta = 1), ideal and with friction
and the actuator limit (`_x`), at random states, records and times, to 1e-12 of each point's scale."""
from pathlib import Path

import numpy as np
import pytest

import exogen

import loop_oracle
from conftest import ROOT, random_params

N_POINTS = 300
MODES = [("passive", None), ("driven", None), ("nominal", None), ("do_full_state", None), ("hgo_do", 0.0),
         ("hgo_do", 1.0), ("do_full_state_momentum", None), ("hgo_do_momentum", 0.0), ("hgo_do_momentum", 1.0)]
FILES = {"exo2": ROOT / "models" / "exo2.toml", "exo3": ROOT / "models" / "exo3.toml",
         "chain4": ROOT / "tests" / "data" / "chain4.toml"}


@pytest.fixture(scope="module")
def models(tmp_path_factory):
    """{name: exogen.Model}: the shipped exo2, exo3 and chain4.toml by path, built into an empty cache."""
    cache = tmp_path_factory.mktemp("cache")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("EXOGEN_CACHE", str(cache))
        chain4 = exogen.model(str(FILES["chain4"]))
        assert chain4.n == 4 and Path(str(chain4._libraries(None))).is_relative_to(cache)
    return {"exo2": exogen.model("exo2"), "exo3": exogen.model("exo3"), "chain4": chain4}


def record(rng, m, beta):
    """A random record with centres of mass anywhere near the links (d from -0.5 l to 1.5 l, d_perp up to
    0.3 l either side), plant and controller drawn apart (a mismatch); beta = hgo_uses_tauhat; friction
    and a finite limit on some joints (which only the `_x` loops have, section 10.4)."""
    p = random_params(rng, m.dtype)
    for where in ("plant", "ctrl"):
        p[where]["d"] = rng.uniform(-0.5, 1.5, m.n) * p[where]["l"]
        p[where]["d_perp"] = rng.uniform(-0.3, 0.3, m.n) * p[where]["l"]
    if beta is not None:
        p["hgo_uses_tauhat"] = beta
    return p


def relative_error(got, want):
    return float(np.max(np.abs(np.asarray(got) - want)) / max(np.abs(want).max(), 1e-300))


@pytest.mark.parametrize("extended", [False, True], ids=["ideal", "extended"])
@pytest.mark.parametrize("mode, beta", MODES, ids=[f"{m}-beta{b}" if b is not None else m for m, b in MODES])
@pytest.mark.parametrize("name", sorted(FILES))
def test_closed_loop_equals_the_design_oracle(models, name, mode, beta, extended, rng):
    """Half the points with the Taylor delay (qdel NULL), half with given delayed angles q_i(t - r_ij)."""
    m = models[name]
    chain = loop_oracle.chain_of(FILES[name])
    assert len(chain["signs"]) == m.n and m.states(mode)[:2] == ["q1", "q1dot"]
    worst = 0.0
    for i in range(N_POINTS):
        p = record(rng, m, beta)
        x = rng.uniform(-2.0, 2.0, len(m.states(mode)))
        t, on = rng.uniform(0.0, 30.0), bool(rng.integers(0, 2))
        qdel = rng.uniform(-np.pi, np.pi, (m.n, 2)) if i % 2 else None
        dx, out = m.closed_loop(mode, t, x, p, on, "lagrangian", extended, qdel)
        want_dx, want_out = loop_oracle.closed_loop(chain, mode, t, x, p, on, extended, qdel)
        worst = max(worst, relative_error(dx, want_dx), relative_error(out, want_out))
    assert worst <= 1e-12, f"{name} {mode} beta={beta}: max relative error {worst:.3g}"


def test_the_oracle_sees_a_wrong_term(models, rng):
    """The comparison can fail: the oracle with the HGO's feedback of tauhat dropped (beta = 0 where the
    record says 1) or with the interaction point moved off the link's centre differs from the kernel."""
    m = models["chain4"]
    chain = loop_oracle.chain_of(FILES["chain4"])
    p = record(rng, m, 1.0)
    x = rng.uniform(-2.0, 2.0, len(m.states("hgo_do")))
    dx, _ = m.closed_loop("hgo_do", 1.0, x, p, True)
    q = p.copy()
    q["hgo_uses_tauhat"] = 0.0
    assert relative_error(dx, loop_oracle.closed_loop(chain, "hgo_do", 1.0, x, q, True)[0]) > 1e-6
    moved = {**chain, "contact": (chain["contact"][0], "end")}
    assert relative_error(dx, loop_oracle.closed_loop(moved, "hgo_do", 1.0, x, p, True)[0]) > 1e-6
