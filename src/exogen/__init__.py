"""exogen: derived, compiled models, observers and flatness controllers for exoskeletons (any planar chain).

    import exogen
    sc = exogen.load_scenario("hgo-do")
    res = exogen.simulate(sc)          # res.t, res.x, res.xhat, res.tauhat_d, ...
    m = exogen.model("exo3")           # m.M(q), m.c(q, qdot), m.G(q), m.J(q), m.foot(q), m.qddot(q, qdot, tau)
    A, B = m.linearize(q, qdot, tau)   # the plant's Jacobians; exogen.linearize(sc, t, state): the closed loop's
    s = exogen.symbolic("exo3")        # SymPy: s.M, s.C, s.G, s.f, s.g (docs/linearize.md)

Reading models and scenarios imports no compiled code; the compiled runtime
(exogen._native, and the SIMD lanes' target that exogen.models.lanes picks for this CPU)
loads on the first run; exogen.native_info() says which target runs.
"""
from .errors import ModelError, ScenarioError, SimulationDiverged
from .models.lanes import native_info
from .models.registry import Model, controller_sources, model
from .models.symbolic import symbolic
from .scenario.file import Scenario, available, load_scenario
from .scenario.wearer import wearer_segments
from .sim.batch import BatchResult, simulate_batch
from .sim.plant import Plant, Plants
from .sim.sampled import Controller
from .sim.simulate import Result, Stepper, simulate
from .sim.stability import linearize
from .sim.statespace import controller_system, plant_system, to_control
from .sweep import sweep  # the function; the package exogen.sweep is also `python -m exogen.sweep`

from ._version import __version__  # noqa: F401  (exogen.__version__)

__all__ = ["BatchResult", "Controller", "Model", "ModelError", "Plant", "Plants", "Result", "Scenario",
           "ScenarioError", "SimulationDiverged", "Stepper", "available", "controller_sources", "controller_system",
           "linearize", "load_scenario", "model", "native_info", "plant_system", "simulate", "simulate_batch", "sweep",
           "symbolic", "to_control", "wearer_segments"]
