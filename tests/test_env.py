"""exogen.sim.env.TrackingEnv: a Gymnasium environment on exogen.Plant (issue 32, item 4)."""
import importlib
import sys
import warnings

import numpy as np
import pytest

import exogen

SC = ["controller.rate_hz=100", "simulation.duration=1.0", "sensor.noise_std_rad=0.001", "sensor.seed=4"]


def test_gymnasiums_checker_passes():
    pytest.importorskip("gymnasium")
    from gymnasium.utils.env_checker import check_env
    from exogen.sim.env import TrackingEnv
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")           # its advice (normalised boxes, finite bounds), not failures
        check_env(TrackingEnv(exogen.load_scenario("hgo-do-fb", SC)))


def test_reward_observation_and_truncation_follow_the_docs():
    """The sine reference of section 6.1 (amp sin(freq t) + offset) and the reward -sum e^2 dt, written here
    from docs/api.md; the episode ends at simulation.duration (truncated)."""
    pytest.importorskip("gymnasium")
    from exogen.sim.env import TrackingEnv
    sc = exogen.load_scenario("hgo-do-fb", SC)
    env = TrackingEnv(sc)
    amp, freq, off = (np.array(sc.data["reference"][k]) for k in ("amp", "freq", "offset"))
    obs, info = env.reset(seed=9)
    assert env.hold == 10 and info["t"] == 0.0
    plant = exogen.Plant(sc, seed=9)                  # the same plant, fed the same torque: the oracle
    assert np.array_equal(obs[:2], plant.measure())
    rng, ret, steps = np.random.default_rng(0), 0.0, 0
    while True:
        tau = rng.uniform(-5.0, 5.0, 2)
        obs, reward, terminated, truncated, info = env.step(tau)
        plant.step(tau, 10)
        t = plant.t
        assert info["t"] == t and np.array_equal(info["x"], plant.state)
        e = plant.state[0::2] - (amp * np.sin(freq * t) + off)
        assert reward == pytest.approx(-np.sum(e**2) * 10 * sc.h, rel=1e-12, abs=1e-300)
        assert np.allclose(obs[2:4], amp * np.sin(freq * t) + off, rtol=0, atol=1e-12)
        assert np.allclose(obs[4:6], amp * freq * np.cos(freq * t), rtol=0, atol=1e-12)
        assert np.array_equal(obs[:2], plant.measure())
        ret, steps = ret + reward, steps + 1
        assert not terminated
        if truncated:
            break
    assert steps == 100 and abs(t - 1.0) < 1e-12 and ret < 0


def test_actions_are_bounded_by_the_actuator_and_divergence_terminates():
    pytest.importorskip("gymnasium")
    from exogen.sim.env import DEFAULT_TAU_LIMIT, DIVERGED_REWARD, TrackingEnv
    limited = TrackingEnv(exogen.load_scenario("nominal", ["actuator.tau_max=[3.0, 2.0]"]))
    assert np.array_equal(limited.action_space.high, [3.0, 2.0]) and limited.hold == 1
    assert np.array_equal(TrackingEnv(exogen.load_scenario("nominal")).action_space.high, [DEFAULT_TAU_LIMIT] * 2)
    env = TrackingEnv(exogen.load_scenario("nominal"), tau_limit=1e300)
    env.reset()
    for _ in range(100):
        obs, reward, terminated, truncated, info = env.step([1e300, -1e300])
        if terminated:
            break
    assert terminated and not truncated and reward == DIVERGED_REWARD and info["diverged"]
    assert np.all(np.isfinite(obs))


def test_bad_arguments():
    pytest.importorskip("gymnasium")
    from exogen.sim.env import TrackingEnv
    sc = exogen.load_scenario("nominal")
    with pytest.raises(RuntimeError, match="reset"):
        TrackingEnv(sc).step([0.0, 0.0])
    for kw, match in (({"hold": 0}, "hold must be"), ({"tau_limit": -1.0}, "tau_limit"),
                      ({"tau_limit": "x"}, "tau_limit")):
        with pytest.raises((ValueError, TypeError), match=match):
            TrackingEnv(sc, **kw)
    env = TrackingEnv(sc)
    env.reset()
    with pytest.raises(ValueError, match="action"):
        env.step([0.0, np.nan])


def test_missing_gymnasium_is_one_line(monkeypatch):
    monkeypatch.setitem(sys.modules, "gymnasium", None)
    monkeypatch.delitem(sys.modules, "exogen.sim.env", raising=False)
    with pytest.raises(ImportError, match=r"exogen\[gymnasium\]") as info:
        importlib.import_module("exogen.sim.env")
    assert "\n" not in str(info.value)
