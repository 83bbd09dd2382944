"""exogen: derived, compiled models, observers and flatness controllers for a 2-DoF exoskeleton.

    import exogen
    sc = exogen.load_scenario("hgo-do")
    res = exogen.simulate(sc)          # res.t, res.x, res.xhat, res.tauhat_d, ...
"""
from ._core import PARAMS_DTYPE, Controller, kernel, loop_kernel
from .batch import BatchResult, simulate_batch
from .errors import ScenarioError, SimulationDiverged
from .scenario import Scenario, available, load_scenario
from .simulate import Result, Stepper, simulate
from .sweep import sweep  # the function; the package exogen.sweep is also `python -m exogen.sweep`

__all__ = ["PARAMS_DTYPE", "BatchResult", "Controller", "Result", "Scenario", "ScenarioError", "SimulationDiverged", "Stepper", "available",
           "kernel", "load_scenario", "loop_kernel", "simulate", "simulate_batch", "sweep"]
__version__ = "0.1.0"
