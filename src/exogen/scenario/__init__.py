"""Scenarios: TOML files (file) of the schema (schema, documented by keys), their references (desired,
gait), the wearer (wearer) and the parameter record and initial state they give (params)."""
from .file import Scenario, available, from_document, load_scenario, scenario_dir

__all__ = ["Scenario", "available", "from_document", "load_scenario", "scenario_dir"]
