"""Assist-as-needed's keys (controller.assist, docs/wearer.md): which runs change their record between
chunks, and the rules of the keys; exogen.sim.schedule runs them (the law: Emken et al. 2007, there)."""
from . import wearer

#: as-needed's defaults: forgetting factor f, error gain g [1/deg], lowest level lambda_min
ASSIST_DEFAULTS = {"assist_forgetting": 0.7, "assist_gain": 0.3, "assist_min": 0.1}


def as_needed(scenario) -> bool:
    return scenario.data["controller"].get("assist", "full") == "as-needed"


def needed(scenario) -> bool:
    """Does the scenario's run change its record between chunks (a capability ramp, assist-as-needed)?"""
    return as_needed(scenario) or wearer.ramps(scenario)


def check(scenario, fail) -> None:
    """The rules of controller.assist and its keys (a one-line ScenarioError through fail(key, message))."""
    c = scenario.data["controller"]
    if not as_needed(scenario):
        for key in ASSIST_DEFAULTS:
            if key in c:
                fail(f"controller.{key}", "only used with controller.assist = 'as-needed'")
        return
    if not scenario.has_do or scenario.momentum:
        fail("controller.assist", "'as-needed' scales the DO of eq. (12): allowed with mode do-full-state or "
                                  "hgo-do and controller.do = 'acceleration'")
    if scenario.rate_hz is not None:
        fail("controller.assist", "'as-needed' runs the continuous-time controller: remove controller.rate_hz")
    if scenario.data["reference"].get("kind") != "gait":
        fail("controller.assist", "'as-needed' updates once per gait cycle: allowed with reference.kind = 'gait'")
