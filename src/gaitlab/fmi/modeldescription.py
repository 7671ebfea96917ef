"""modelDescription.xml (FMI 2.0 and 3.0) written from :func:`fmu_variables`."""
from __future__ import annotations

import re
import xml.etree.ElementTree as ET

from ..core.hybrid import HybridModel
from .codegen import model_guid
from .variables import FmuVariable, base_units, fmu_variables

#: C sources shipped in every FMU (the generated model first)
SOURCES = ("gl_model.c", "gl_solver.c", "gl_instance.c", "gl_api.c")
LOG_CATEGORIES = {
    "logEvents": "every event (impact) with its time",
    "logStatusError": "errors: bad arguments, calls in the wrong state, values out of range",
    "logStatusWarning": "warnings: a reset that left an active event indicator <= 0",
    "logStatusDiscard": "calls whose result is discarded",
}
_QUANTITY = {"m": "Length", "m/s": "Velocity", "m/s2": "Acceleration", "rad": "Angle", "rad/s": "AngularVelocity",
             "rad/s2": "AngularAcceleration", "kg": "Mass", "kg.m2": "MomentOfInertia", "s": "Time", "J": "Energy",
             "N": "Force", "N/m": "Stiffness", "N.s/m": "Damping", "N.m": "Torque", "1": "Dimensionless",
             "1/s": "Frequency"}


def model_identifier(model: HybridModel) -> str:
    """The FMU's model identifier and file stem: "rod" -> "Rod"."""
    ident = re.sub(r"\W", "_", model.name)
    return ident[:1].upper() + ident[1:]


def _fmt(v: float) -> str:
    return repr(float(v))


def type_name(unit: str) -> str | None:
    if not unit:
        return None
    return _QUANTITY.get(unit, "Unit_" + re.sub(r"\W", "_", unit))


def _units(variables: list[FmuVariable]) -> tuple[ET.Element, list[str]]:
    units = sorted({v.unit for v in variables if v.unit and v.type == "Real"})
    unit_defs = ET.Element("UnitDefinitions")
    for u in units:
        el = ET.SubElement(unit_defs, "Unit", name=u)
        base = base_units(u)
        if base is not None:
            ET.SubElement(el, "BaseUnit", {k: str(e) for k, e in base.items()})
    return unit_defs, units


def _experiment(model: HybridModel, stop_time: float | None) -> dict:
    return {"startTime": "0.0", "stopTime": _fmt(stop_time or model.default_stop_time),
            "tolerance": _fmt(model.default_tolerance)}


def _attrs(v: FmuVariable) -> dict:
    a = {"name": v.name, "valueReference": str(v.vr)}
    if v.description:
        a["description"] = v.description
    a["causality"] = v.causality
    a["variability"] = v.variability
    if v.initial:
        a["initial"] = v.initial
    return a


def _type_attrs(v: FmuVariable, state_vrs: set[int]) -> dict:
    a = {}
    if v.type == "Real" and type_name(v.unit):
        a["declaredType"] = type_name(v.unit)
    if v.start is not None:
        a["start"] = _fmt(v.start) if v.type == "Real" else str(int(v.start))
    if v.min is not None:
        a["min"] = _fmt(v.min) if v.type == "Real" else str(int(v.min))
    if v.max is not None:
        a["max"] = _fmt(v.max) if v.type == "Real" else str(int(v.max))
    if v.derivative is not None:
        a["derivative"] = str(v.derivative)
    if v.vr in state_vrs:
        a["reinit"] = "true"
    return a


def _tostring(root: ET.Element) -> str:
    ET.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(root, encoding="unicode") + "\n"


def _categories_experiment_variables(root, model: HybridModel, stop_time: float | None):
    """LogCategories and DefaultExperiment (the same in FMI 2 and 3); returns the empty ModelVariables."""
    cats = ET.SubElement(root, "LogCategories")
    for name, text in LOG_CATEGORIES.items():
        ET.SubElement(cats, "Category", name=name, description=text)
    ET.SubElement(root, "DefaultExperiment", _experiment(model, stop_time))
    return ET.SubElement(root, "ModelVariables")


def fmi2_xml(model: HybridModel, stop_time: float | None = None) -> str:
    variables = fmu_variables(model)
    ident = model_identifier(model)
    state_vrs = {v.derivative for v in variables if v.derivative is not None}
    root = ET.Element("fmiModelDescription", {
        "fmiVersion": "2.0", "modelName": model.name, "guid": model_guid(model), "description": model.description,
        "generationTool": "gaitlab.fmi", "numberOfEventIndicators": str(len(model.events))})
    common = {"modelIdentifier": ident, "canGetAndSetFMUstate": "true", "canSerializeFMUstate": "true",
              "canNotUseMemoryManagementFunctions": "true"}
    for tag, extra in (("ModelExchange", {"completedIntegratorStepNotNeeded": "false"}),
                       ("CoSimulation", {"canHandleVariableCommunicationStepSize": "true"})):
        el = ET.SubElement(root, tag, {**common, **extra})
        files = ET.SubElement(el, "SourceFiles")
        for f in (*SOURCES, "fmi2.c"):
            ET.SubElement(files, "File", name=f)
    unit_defs, units = _units(variables)
    root.append(unit_defs)
    types = ET.SubElement(root, "TypeDefinitions")
    for u in units:
        st = ET.SubElement(types, "SimpleType", name=type_name(u))
        ET.SubElement(st, "Real", {"quantity": type_name(u), "unit": u})
    mv = _categories_experiment_variables(root, model, stop_time)
    for v in variables:
        sv = ET.SubElement(mv, "ScalarVariable", _attrs(v))
        ta = _type_attrs(v, state_vrs)
        if v.derivative is not None:
            ta["derivative"] = str(v.derivative + 1)  # FMI 2.0: 1-based index of the state
        ET.SubElement(sv, v.type, ta)
    ms = ET.SubElement(root, "ModelStructure")
    outputs = [v for v in variables if v.causality == "output"]
    ders = [v for v in variables if v.kind == "DER"]
    initial = [v for v in variables if v.causality == "output" and v.initial == "calculated"] + ders
    for tag, items in (("Outputs", outputs), ("Derivatives", ders), ("InitialUnknowns", initial)):
        el = ET.SubElement(ms, tag)
        for v in sorted(items, key=lambda q: q.vr):
            ET.SubElement(el, "Unknown", index=str(v.vr + 1))
    return _tostring(root)


def fmi3_xml(model: HybridModel, stop_time: float | None = None) -> str:
    variables = fmu_variables(model)
    ident = model_identifier(model)
    state_vrs = {v.derivative for v in variables if v.derivative is not None}
    root = ET.Element("fmiModelDescription", {
        "fmiVersion": "3.0", "modelName": model.name, "instantiationToken": model_guid(model),
        "description": model.description, "generationTool": "gaitlab.fmi"})
    common = {"modelIdentifier": ident, "canGetAndSetFMUState": "true", "canSerializeFMUState": "true"}
    ET.SubElement(root, "ModelExchange", {**common, "needsCompletedIntegratorStep": "true"})
    ET.SubElement(root, "CoSimulation", {**common, "canHandleVariableCommunicationStepSize": "true",
                                         "hasEventMode": "false", "providesIntermediateUpdate": "false"})
    unit_defs, units = _units(variables)
    root.append(unit_defs)
    types = ET.SubElement(root, "TypeDefinitions")
    for u in units:
        ET.SubElement(types, "Float64Type", {"name": type_name(u), "quantity": type_name(u), "unit": u})
    mv = _categories_experiment_variables(root, model, stop_time)
    for v in variables:
        a = {**_attrs(v), **_type_attrs(v, state_vrs)}
        if v.kind == "TIME":
            a.pop("declaredType", None)
        ET.SubElement(mv, "Float64" if v.type == "Real" else "Int32", a)
    ms = ET.SubElement(root, "ModelStructure")
    outputs = [v for v in variables if v.causality == "output"]
    ders = [v for v in variables if v.kind == "DER"]
    initial = [v for v in variables if v.causality == "output" and v.initial == "calculated"] + ders
    indicators = [v for v in variables if v.kind == "INDICATOR"]
    for tag, items in (("Output", outputs), ("ContinuousStateDerivative", ders), ("InitialUnknown", initial),
                       ("EventIndicator", indicators)):
        for v in sorted(items, key=lambda q: q.vr):
            ET.SubElement(ms, tag, valueReference=str(v.vr))
    return _tostring(root)


def build_description_xml(model: HybridModel) -> str:
    """sources/buildDescription.xml of the FMI 3.0 FMU."""
    root = ET.Element("fmiBuildDescription", fmiVersion="3.0")
    cfg = ET.SubElement(root, "BuildConfiguration", modelIdentifier=model_identifier(model))
    files = ET.SubElement(cfg, "SourceFileSet", language="C99")
    for f in (*SOURCES, "fmi3.c"):
        ET.SubElement(files, "SourceFile", name=f)
    ET.SubElement(cfg, "Library", name="m")
    return _tostring(root)
