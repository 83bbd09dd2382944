"""The cost of one exogen.Plant.step(tau) against one exogen.Stepper.step() (issue 32: at most 2x).

Run: .venv/bin/python bench/plant_step.py [scenario ...]; prints ns per call (each through a lambda, so both
pay one Python call), best of 9 rounds of 20000 calls. Stepper: the scenario's continuous closed loop, and its
sampled-data loop at controller.rate_hz = 1000 (the driven plant with the embedded controller every step).
"""
import sys
import timeit

import numpy as np

import exogen


def per_call(fn, calls=20000, rounds=9):
    """Best ns per call of fn() over rounds of `calls` calls."""
    return min(timeit.repeat(fn, number=calls, repeat=rounds)) / calls * 1e9


def main(names):
    for name in names:
        sc = exogen.load_scenario(name, ["simulation.duration=1000.0"])
        cont, samp = exogen.Stepper(sc), exogen.Stepper(sc.replace(["controller.rate_hz=1000"]))
        plant = exogen.Plant(sc)
        tau, as_list = np.zeros(plant.n), [0.0] * plant.n
        base = per_call(lambda: cont.step())
        sampled = per_call(lambda: samp.step())
        arr = per_call(lambda: plant.step(tau))
        lst = per_call(lambda: plant.step(as_list))
        print(f"{name}: Stepper.step() {base:.0f} ns (sampled-data loop {sampled:.0f} ns); "
              f"Plant.step(ndarray) {arr:.0f} ns = {arr / base:.2f}x; Plant.step(list) {lst:.0f} ns = {lst / base:.2f}x")


if __name__ == "__main__":
    main(sys.argv[1:] or ["hgo-do-fb", "exo3-hgo-do-fb"])
