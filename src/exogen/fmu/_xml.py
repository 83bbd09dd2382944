"""modelDescription.xml of an exogen FMU (FMI 2.0 Co-Simulation)."""
import xml.etree.ElementTree as ET

import numpy as np

from .._version import __version__

#: SI base-unit exponents of every unit the FMUs use
UNIT_BASE = {"rad": {"rad": 1}, "rad/s": {"rad": 1, "s": -1}, "rad/s2": {"rad": 1, "s": -2},
             "N.m": {"kg": 1, "m": 2, "s": -2}, "s": {"s": 1}, "kg": {"kg": 1}, "m": {"m": 1},
             "kg.m2": {"kg": 1, "m": 2}, "m/s2": {"m": 1, "s": -2}, "1/s": {"s": -1}, "1/s2": {"s": -2},
             "N/rad": {"kg": 1, "m": 1, "s": -2, "rad": -1}, "N.m.s/rad": {"kg": 1, "m": 2, "s": -1, "rad": -1}}

KIND_TEXT = {
    "closed-loop": "the plant, its interaction and load, and its embedded controller sampled every Ts "
                   "(exogen.simulate with controller.rate_hz)",
    "controller": "the embedded controller: one sample per communication step Ts, the torque held",
    "plant": "the plant with its interaction and load, the input torque held over a communication step "
             "(RK4 steps of h)",
}


def _real(x):
    """A double as xs:double (INF for inf)."""
    if np.isinf(x):
        return "INF" if x > 0 else "-INF"
    return repr(float(x))


def _variable(parent, v):
    """One ScalarVariable element."""
    attrs = {"name": v.name, "valueReference": str(v.vr), "description": v.description, "causality": v.causality,
             "variability": v.variability if v.type == "Real" or v.variability != "continuous" else "discrete"}
    if v.causality == "parameter":
        attrs["initial"] = "exact"
    sv = ET.SubElement(parent, "ScalarVariable", attrs)
    typed = {}
    if v.unit:
        typed["unit"] = v.unit
    if v.start is not None:
        typed["start"] = ("true" if v.start else "false") if v.type == "Boolean" else _real(v.start)
    ET.SubElement(sv, v.type, typed)


def _units(root, variables):
    """UnitDefinitions of the units the variables use."""
    used = sorted({v.unit for v in variables if v.unit})
    defs = ET.SubElement(root, "UnitDefinitions")
    for u in used:
        unit = ET.SubElement(defs, "Unit", {"name": u})
        ET.SubElement(unit, "BaseUnit", {k: str(e) for k, e in UNIT_BASE[u].items()})


def model_description(sc, kind, lay, identifier, guid, source_files, noise):
    """The XML text: the kind's variables, units, the Co-Simulation capabilities and the source files."""
    root = ET.Element("fmiModelDescription", {
        "fmiVersion": "2.0", "modelName": f"{sc.name} ({kind})", "guid": guid,
        "description": f"exogen scenario {sc.name} (model {sc.model_file}): {KIND_TEXT[kind]}."
                       + (" [sensor] noise: the scenario's seeded table (resources/noise.bin), up to "
                          "simulation.duration." if noise else
                          " No [sensor] noise is modelled in this FMU." if kind != "plant" else ""),
        "generationTool": f"exogen {__version__} (exogen.fmu)", "variableNamingConvention": "flat",
        "numberOfEventIndicators": "0"})
    cs = ET.SubElement(root, "CoSimulation", {
        "modelIdentifier": identifier, "canHandleVariableCommunicationStepSize": str(kind != "controller").lower(),
        "canInterpolateInputs": "false", "maxOutputDerivativeOrder": "0", "canRunAsynchronuously": "false",
        "canBeInstantiatedOnlyOncePerProcess": "false", "canNotUseMemoryManagementFunctions": "false",
        "canGetAndSetFMUstate": "false", "canSerializeFMUstate": "false",
        "providesDirectionalDerivative": "false"})
    files = ET.SubElement(cs, "SourceFiles")
    for f in source_files:
        ET.SubElement(files, "File", {"name": f})
    variables = lay.variables + lay.booleans
    _units(root, variables)
    cats = ET.SubElement(root, "LogCategories")
    for name, text in (("logStatusError", "errors of the FMI layer"), ("logStatusWarning", "warnings")):
        ET.SubElement(cats, "Category", {"name": name, "description": text})
    step = sc.h if kind == "plant" else sc.sample_period
    ET.SubElement(root, "DefaultExperiment", {"startTime": "0.0", "stopTime": repr(float(sc.duration)),
                                              "stepSize": repr(float(step))})
    mv = ET.SubElement(root, "ModelVariables")
    for v in variables:
        _variable(mv, v)
    ms = ET.SubElement(root, "ModelStructure")
    outs = [str(i + 1) for i, v in enumerate(variables) if v.causality == "output"]
    for tag in ("Outputs", "InitialUnknowns"):
        el = ET.SubElement(ms, tag)
        for i in outs:
            ET.SubElement(el, "Unknown", {"index": i})
    ET.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"
