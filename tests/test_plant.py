"""exogen.Plant: the scenario's plant driven by a caller's torque (issue 32, item 1)."""
import numpy as np
import pytest

import exogen
from test_simulate import energy

SAMPLED = ["controller.rate_hz=1000", "simulation.duration=2.0", "disturbance.t_on=1.0", "sensor.noise_std_rad=0.001",
           "sensor.quantization_rad=0.0005"]


@pytest.mark.parametrize("extra", [[], ["interaction.delay=exact"], ["actuator.tau_max=3.0", "plant.friction_b=0.2"],
                                   ["model_file=exo3"]])
def test_plant_fed_a_sampled_runs_torque_reproduces_its_states(extra):
    """The torque simulate() applied in a sampled-data run (held over each sample), fed back to a Plant,
    gives that run's plant states bit for bit: the same plant, interaction, delays, load and limits."""
    name = "exo3-hgo-do-fb" if "model_file=exo3" in extra else "hgo-do-fb"
    sc = exogen.load_scenario(name, SAMPLED + [e for e in extra if not e.startswith("model_file")])
    res = exogen.simulate(sc)
    n_sub = int(round(1.0 / (sc.rate_hz * sc.h)))
    plant = exogen.Plant(sc)
    states = [plant.state]
    for j in range(sc.n_steps // n_sub):
        assert plant.step(res.tau[j * n_sub], n_sub) == n_sub
        states.append(plant.state)
    assert np.array_equal(np.array(states), res.x[::n_sub])
    assert plant.done and plant.t == res.t[-1] and plant.step(res.tau[-1]) == 0


def test_passive_plant_conserves_energy():
    """tau = 0 and no interaction or load (t_on past the end): T + V of docs/design.md sections 1-2 stays."""
    sc = exogen.load_scenario("nominal", ["simulation.duration=10.0", "disturbance.t_on=20.0",
                                          "initial.x=[0.8, 0.0, 0.5, 0.0]"])
    plant = exogen.Plant(sc)
    x = [plant.state]
    while not plant.done:
        plant.step([0.0, 0.0], 100)
        x.append(plant.state)
    E = energy(sc.params(), np.array(x))
    assert len(x) == 101 and np.abs(E - E[0]).max() / abs(E[0]) < 1e-8
    assert abs(x[-1][0] - 0.8) > 1e-3          # it swung


def test_held_torque_is_clipped_by_the_actuator():
    """A held torque past actuator.tau_max acts as tau_max (the extended loop's limit): the same states."""
    sc = exogen.load_scenario("nominal", ["actuator.tau_max=2.0", "simulation.duration=0.5"])
    a, b = exogen.Plant(sc), exogen.Plant(sc)
    a.step([5.0, -7.0], 200)
    b.step([2.0, -2.0], 200)
    assert np.array_equal(a.state, b.state)
    assert np.array_equal(a.tau, [5.0, -7.0]) and np.array_equal(a.outputs()[:2], [2.0, -2.0])


def test_set_state_equals_starting_there():
    sc = exogen.load_scenario("hgo-do", ["simulation.duration=1.0"])
    x0 = [0.3, -0.2, 0.9, 0.4]
    a = exogen.Plant(sc)
    a.set_state(x0)
    b = exogen.Plant(sc.replace([f"initial.x={x0}"]))
    for p in (a, b):
        p.step(np.array([1.0, 0.5]), 300)
    assert np.array_equal(a.state, b.state) and a.t == b.t
    a.reset()
    assert np.array_equal(a.state, np.array(sc.data["initial"]["x"])) and a.k == 0


def test_measure_is_the_encoder_of_docs():
    """q + N(0, std) drawn from sensor.seed, rounded to the quantum: a numpy oracle of [sensor]."""
    sc = exogen.load_scenario("nominal", ["sensor.noise_std_rad=0.01", "sensor.quantization_rad=0.001",
                                          "sensor.seed=7", "controller.rate_hz=1000"])
    plant = exogen.Plant(sc)
    rng = np.random.default_rng(7)
    for _ in range(3):
        plant.step([0.1, 0.2], 10)
        q = plant.state[0::2]
        expected = 0.001 * np.floor((q + rng.normal(0.0, 0.01, 2)) / 0.001 + 0.5)
        assert np.array_equal(plant.measure(), expected)
    clean = exogen.Plant(exogen.load_scenario("nominal"))
    assert np.array_equal(clean.measure(), clean.state[0::2])


def test_plants_batch_equals_single_plants():
    sc = exogen.load_scenario("hgo-do-fb", ["simulation.duration=0.5", "sensor.noise_std_rad=0.001",
                                            "sensor.seed=3", "controller.rate_hz=1000"])
    batch = exogen.Plants(sc, 3)
    tau = np.array([[0.0, 0.0], [1.0, -1.0], [2.0, 0.5]])
    assert batch.step(tau, 50) == 50
    for i, row in enumerate(tau):
        p = exogen.Plant(sc, seed=3 + i)
        p.step(row, 50)
        assert np.array_equal(batch.state[i], p.state)
        assert np.array_equal(batch.plants[i].measure(), p.measure())
    assert batch.state.shape == (3, 4) and batch.t == 50 * sc.h


@pytest.mark.parametrize("tau, error, match", [
    ([1.0], ValueError, "tau: expected 2 numbers"),
    ([1.0, 2.0, 3.0], ValueError, "tau: expected 2 numbers"),
    ([[1.0, 2.0]], ValueError, "tau: expected one number per joint"),
    ([1.0, np.nan], ValueError, "tau: must be finite"),
    (np.array([np.inf, 0.0]), ValueError, "tau: must be finite"),
    ("ab", TypeError, "tau: expected numbers"),
    (None, TypeError, "tau: expected numbers"),
    ([object(), 1.0], TypeError, "tau: expected numbers"),
    ([10**400, 1.0], ValueError, "too large"),
])
def test_bad_torque_is_one_line_and_writes_nothing(tau, error, match):
    plant = exogen.Plant(exogen.load_scenario("nominal"))
    before = plant.state
    with pytest.raises(error, match=match) as info:
        plant.step(tau)
    assert "\n" not in str(info.value) and plant.k == 0 and np.array_equal(plant.state, before)
    assert np.array_equal(plant.tau, [0.0, 0.0])


@pytest.mark.parametrize("x, error, match", [
    ([0.1, 0.0, 0.2], ValueError, "state"),
    ([0.1, 0.0, 0.2, 0.0, 0.0], ValueError, "state"),
    ([0.1, np.nan, 0.2, 0.0], ValueError, "state"),
    ("abcd", TypeError, "state"),
])
def test_bad_state_is_one_line_and_writes_nothing(x, error, match):
    plant = exogen.Plant(exogen.load_scenario("nominal"))
    before = plant.state
    with pytest.raises(error, match=match) as info:
        plant.set_state(x)
    assert "\n" not in str(info.value) and np.array_equal(plant.state, before)


def test_bad_arguments():
    sc = exogen.load_scenario("nominal")
    with pytest.raises(TypeError, match="expected a Scenario"):
        exogen.Plant("nominal")
    for N in (0, 1.5, True):
        with pytest.raises(ValueError, match="N must be"):
            exogen.Plants(sc, N)
    batch = exogen.Plants(sc, 2)
    with pytest.raises(ValueError, match=r"tau: expected shape \(2, 2\)"):
        batch.step([1.0, 2.0])
    with pytest.raises(ValueError, match="tau: must be finite"):
        batch.step([[1.0, 2.0], [np.nan, 0.0]])
    with pytest.raises(ValueError, match="state"):
        batch.set_state(np.zeros((2, 3)))
    with pytest.raises(ValueError, match="n must be"):
        exogen.Plant(sc).step([0.0, 0.0], -1)
    for seed in (-1, 1.5, "3", True):
        with pytest.raises(ValueError, match="seed must be a whole number"):
            exogen.Plant(sc, seed=seed)
