"""The SIMD lanes' carried sin and cos (docs/design.md section 9, the SIMD lanes) against the scalar batch.

Every lane kernel of every bundled model (each mode, variant and the extended `_x` family) runs a batch
across several REFRESH boundaries (every 16 steps the angles' and the sine reference's sin and cos come
from libm or libmvec again, the addition formula in between), with a sine reference that a group's runs
share (one evaluation broadcast to the lanes) or that differs from run to run (one per lane); every step
of every run must equal the scalar batch (native/loop.h, its own carried trig) to 1e-12 of each state's
scale, and the metrics to 1e-12.
"""
import numpy as np
import pytest

import exogen
from exogen import models
from exogen.models import lanes

MODES = {"nominal": ["mode=nominal"], "do_full_state": ["mode=do-full-state"], "hgo_do": ["mode=hgo-do"],
         "do_full_state_momentum": ["mode=do-full-state", "controller.do=momentum"],
         "hgo_do_momentum": ["mode=hgo-do", "controller.do=momentum"]}
BASE = {"exo2": "nominal", "exo3": "exo3-nominal"}
CASES = [(name, *row) for name in BASE for row in models.model(name).meta["lanes"]]
RUNS = max(lanes.WIDTH.values()) + 3          # more than one group of every target's width, and a part group


def lane_batch(name, mode, variant, ext, sine, steps):
    """(scenario, records) of `name` in one lane mode: RUNS runs of `steps` steps, masses jittered; the
    sine's amp, freq and offset the same for all runs ("shared") or different per run ("per-lane");
    friction in every record for the extended kernels."""
    sc = exogen.load_scenario(BASE[name], MODES[mode] + [f"model={variant}", f"simulation.duration={steps / 1000}",
                                                         "simulation.h=0.001", "reference.freq=7.0"])
    rng = np.random.default_rng(steps)
    p = np.repeat(sc.params()[None], RUNS)
    p["plant"]["m"] *= rng.uniform(0.9, 1.1, p["plant"]["m"].shape)
    p["t_on"] = 0.05
    if sine == "per-lane":
        p["ref_amp"] *= rng.uniform(0.5, 1.5, p["ref_amp"].shape)
        p["ref_freq"] *= rng.uniform(0.5, 2.0, p["ref_freq"].shape)
        p["ref_offset"] += rng.uniform(-0.2, 0.2, p["ref_offset"].shape)
    if ext:
        p["friction_b"] = 0.2
        p["friction_fc"] = 0.1
        p["friction_eps"] = 0.05
    assert sc.n_steps == steps and sc.kernel_mode == mode and bool(exogen.sim.batch.extended(p).all()) == ext
    return sc, p


@pytest.mark.parametrize("sine", ["shared", "per-lane"])
@pytest.mark.parametrize("name, mode, variant, ext", CASES)
def test_carried_trig_across_refreshes_equals_the_scalar_batch(name, mode, variant, ext, sine):
    for steps in (211, 208):              # ending between refreshes, and on one
        sc, p = lane_batch(name, mode, variant, ext, sine, steps)
        a = exogen.simulate_batch(sc, p, trajectories=True)
        b = exogen.simulate_batch(sc, p, trajectories=True, simd=True)
        scale = np.abs(a.states).max(axis=(0, 1))
        assert np.all(np.abs(a.states - b.states).max(axis=(0, 1)) <= 1e-12 * scale), (steps, sine)
        for field in ("iae", "ise", "rmse", "iae_on", "ise_on", "rmse_on"):
            assert np.allclose(getattr(a, field), getattr(b, field), rtol=1e-12, atol=0), field
        assert not b.diverged.any()
        # the reference moves the runs: with it frozen the states differ by far more than the tolerance
        still = p.copy()
        still["ref_amp"] = 0.0
        frozen = exogen.simulate_batch(sc, still, simd=True)
        assert np.abs(frozen.final_state - b.final_state).max() > 1e-6 * scale.max()


def group_of(fast, runs=3 * max(lanes.WIDTH.values())):
    """The runs that share run `fast`'s group, measured: every run alike but `fast`, whose angle moves past
    the series' EXO_SERIES_MAX each step, so that its group's kernel takes that angle's sin and cos from
    libm in every lane (exo_sincos_from) where the others' groups carry it by the series; the runs whose
    trajectories are not bit for bit those of a batch without the fast run (and differ by rounding only)."""
    sc = exogen.load_scenario("nominal", ["simulation.duration=0.2", "simulation.h=0.005", "disturbance.t_on=0.1"])
    p = np.repeat(sc.params()[None], runs)
    x0 = np.repeat(sc.initial_state()[None], runs, axis=0)
    slow = exogen.simulate_batch(sc, p, trajectories=True, x0=x0, simd=True).states
    x0[fast, models.model("exo2").states(sc.kernel_mode).index("q1dot")] = 60.0
    mixed = exogen.simulate_batch(sc, p, trajectories=True, x0=x0, simd=True).states
    changed = [i for i in range(runs) if i != fast and not np.array_equal(slow[i], mixed[i])]
    scale = np.abs(slow).max(axis=(0, 1))
    assert all(np.all(np.abs(slow[i] - mixed[i]).max(axis=0) <= 1e-12 * scale) for i in changed)
    return sorted(changed + [fast])


def test_each_built_target_groups_its_width(monkeypatch):
    """The runs per group each target runs, measured from what one fast run changes: a whole group, aligned,
    of the width docs/design.md states (8 on base, 16 on avx2, 24 on avx512), which the module reports."""
    info = exogen.native_info()
    for target in info["runnable"]:
        monkeypatch.setenv(lanes.ENV, target)
        width = {"base": 8, "avx2": 16, "avx512": 24}.get(target, lanes.WIDTH[target])
        fast = 29                                   # in the second group of every width, not its first lane
        start = fast // width * width
        assert group_of(fast) == list(range(start, start + width)), target
        assert lanes.module().LANES == width and exogen.native_info()["width"] == width, target


@pytest.mark.parametrize("name", sorted(BASE))
def test_increments_past_the_series_take_libm_as_the_scalar_batch(name):
    """Runs whose angles move 0.1-0.5 rad a step, past the series' EXO_SERIES_MAX (1/64), among slow ones: where
    a lane's increment is past it, its group's kernel takes that angle's sin and cos from libm (trig.h's
    exo_sincos_from), as the scalar loop does; the series alone would be off by up to 1.5e-6 at 0.5 rad."""
    sc = exogen.load_scenario(BASE[name], ["simulation.duration=0.06", "simulation.h=0.005"])
    p = np.repeat(sc.params()[None], RUNS)
    p["plant"]["m"] *= np.random.default_rng(1).uniform(0.9, 1.1, p["plant"]["m"].shape)
    states = models.model(sc.model_file).states(sc.kernel_mode)
    x0 = np.repeat(sc.initial_state()[None], RUNS, axis=0)
    x0[::5, states.index("q1dot")] = np.linspace(20.0, 100.0, len(x0[::5]))
    a = exogen.simulate_batch(sc, p, trajectories=True, x0=x0)
    b = exogen.simulate_batch(sc, p, trajectories=True, x0=x0, simd=True)
    step = np.abs(np.diff(a.states[:, :, states.index("q1")], axis=1)).max()
    assert 0.1 < step and not a.diverged.any(), step
    scale = np.abs(a.states).max(axis=(0, 1))
    assert np.all(np.abs(a.states - b.states).max(axis=(0, 1)) <= 1e-12 * scale)
