"""exogen: derived, compiled models, observers and flatness controllers for exoskeletons (any planar chain).

    import exogen
    sc = exogen.load_scenario("hgo-do")
    res = exogen.simulate(sc)          # res.t, res.x, res.xhat, res.tauhat_d, ...
    m = exogen.model("exo3")           # m.M(q), m.c(q, qdot), m.G(q), m.J(q), m.foot(q), m.qddot(q, qdot, tau)

Reading models and scenarios imports no compiled code; the rest loads the
compiled runtime on first use.
"""
import importlib

from .errors import ScenarioError, SimulationDiverged
from .models import Model, controller_sources, model
from .scenario import Scenario, available, load_scenario

__version__ = "0.2.0"

#: public names of the modules that need the compiled runtime, loaded on first use
_LAZY = {"simulate": "simulate", "Stepper": "simulate", "Result": "simulate", "simulate_batch": "batch",
         "BatchResult": "batch", "Controller": "sampled", "sweep": "sweep"}


def __getattr__(name):
    if name in _LAZY:
        module = importlib.import_module(f".{_LAZY[name]}", __name__)
        value = getattr(module, name) if name != "sweep" else module.sweep
        globals()[name] = value
        return value
    raise AttributeError(f"module 'exogen' has no attribute {name!r}")


__all__ = ["BatchResult", "Controller", "Model", "controller_sources", "Result", "Scenario", "ScenarioError", "SimulationDiverged",
           "Stepper", "available", "load_scenario", "model", "simulate", "simulate_batch", "sweep"]
