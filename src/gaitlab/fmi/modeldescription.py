"""modelDescription.xml (FMI 2.0 and 3.0) written from :func:`fmu_variables`.

Units come from :mod:`gaitlab.fmi.units` (pint): every unit a variable uses is
defined once in UnitDefinitions with its SI base units, angles with a ``deg``
display unit, and has one type definition (named after its physical quantity
where one is known) that the variables declare.  The header names the version, author, license and copyright of
gaitlab and a fixed generation date (reproducible bytes).
"""
from __future__ import annotations

import xml.etree.ElementTree as ElementTree
from importlib.metadata import PackageNotFoundError, version

from ..core.hybrid import HybridModel
from .codegen import LOG_CATEGORIES, model_guid
from .units import fmi_unit
from .variables import FmuVariable, fmu_variables, model_identifier

__all__ = ["SOURCES", "build_description_xml", "fmi2_xml", "fmi3_xml", "gaitlab_version", "model_identifier",
           "type_name"]

#: C sources an importer compiles (the generated model first); gl_simulate.c
#: and its header are shipped too, for direct use, but are no part of the FMU
SOURCES = ("gl_model.c", "gl_solver.c", "gl_instance.c")
#: the header of every modelDescription (gaitlab's pyproject.toml); the date is
#: fixed so that the same model gives the same bytes (a choice: FMI asks for
#: the date of generation, which would make every build differ)
AUTHOR = "gaitlab contributors"
LICENSE = "MIT"
COPYRIGHT = "Copyright (c) gaitlab contributors, MIT license"
GENERATION_DATE = "2026-01-01T00:00:00Z"
_QUANTITY = {"m": "Length", "m/s": "Velocity", "m/s2": "Acceleration", "rad": "Angle", "rad/s": "AngularVelocity",
             "rad/s2": "AngularAcceleration", "kg": "Mass", "kg.m2": "MomentOfInertia", "s": "Time", "J": "Energy",
             "N": "Force", "N/m": "Stiffness", "N.s/m": "Damping", "N.m": "Torque", "1": "Dimensionless",
             "1/s": "Frequency"}


def gaitlab_version() -> str:
    try:
        return version("gaitlab")
    except PackageNotFoundError:
        return "0.1.0"


def _fmt(v: float) -> str:
    return repr(float(v))


def type_name(unit: str) -> str | None:
    """The declared type of the variables in ``unit``: its physical quantity where one is known,
    else the unit's own name.  Every unit goes through a type (no unit attribute on a variable):
    some importers (fmi-sim) do not read a variable's own unit attribute in FMI 3.0."""
    return _QUANTITY.get(unit, unit) if unit else None


def _header(model: HybridModel) -> dict:
    return {"description": model.description, "author": AUTHOR, "version": gaitlab_version(), "copyright": COPYRIGHT,
            "license": LICENSE, "generationTool": "gaitlab.fmi", "generationDateAndTime": GENERATION_DATE}


def _units(variables: list[FmuVariable]) -> tuple[ElementTree.Element, list[str]]:
    units = sorted({v.unit for v in variables if v.unit and v.type == "Real"})
    unit_defs = ElementTree.Element("UnitDefinitions")
    for u in units:
        spec = fmi_unit(u)
        el = ElementTree.SubElement(unit_defs, "Unit", name=spec.name)
        base = {k: str(e) for k, e in spec.base.items()}
        if spec.factor != 1.0:
            base["factor"] = _fmt(spec.factor)
        ElementTree.SubElement(el, "BaseUnit", base)
        for name, factor in spec.display:
            ElementTree.SubElement(el, "DisplayUnit", name=name, factor=_fmt(factor))
    return unit_defs, units


def _type_definition(unit: str) -> dict:
    spec = fmi_unit(unit)
    a = {"quantity": _QUANTITY[unit]} if unit in _QUANTITY else {}
    a["unit"] = unit
    if spec.display:
        a["displayUnit"] = spec.display[0][0]
    return a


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


def _tostring(root: ElementTree.Element) -> str:
    ElementTree.indent(root)
    return '<?xml version="1.0" encoding="UTF-8"?>\n' + ElementTree.tostring(root, encoding="unicode") + "\n"


def _categories_experiment_variables(root, model: HybridModel, stop_time: float | None):
    """LogCategories and DefaultExperiment (the same in FMI 2 and 3); returns the empty ModelVariables."""
    cats = ElementTree.SubElement(root, "LogCategories")
    for name, text in LOG_CATEGORIES.items():
        ElementTree.SubElement(cats, "Category", name=name, description=text)
    ElementTree.SubElement(root, "DefaultExperiment", _experiment(model, stop_time))
    return ElementTree.SubElement(root, "ModelVariables")


def fmi2_xml(model: HybridModel, stop_time: float | None = None) -> str:
    variables = fmu_variables(model)
    ident = model_identifier(model)
    state_vrs = {v.derivative for v in variables if v.derivative is not None}
    root = ElementTree.Element("fmiModelDescription", {
        "fmiVersion": "2.0", "modelName": model.name, "guid": model_guid(model), **_header(model),
        "variableNamingConvention": "flat", "numberOfEventIndicators": str(len(model.events))})
    common = {"modelIdentifier": ident, "canGetAndSetFMUstate": "true", "canSerializeFMUstate": "true",
              "canNotUseMemoryManagementFunctions": "true"}
    for tag, extra in (("ModelExchange", {"completedIntegratorStepNotNeeded": "false"}),
                       ("CoSimulation", {"canHandleVariableCommunicationStepSize": "true"})):
        el = ElementTree.SubElement(root, tag, {**common, **extra})
        files = ElementTree.SubElement(el, "SourceFiles")
        for f in (*SOURCES, "fmi2.c"):
            ElementTree.SubElement(files, "File", name=f)
    unit_defs, units = _units(variables)
    if units:
        root.append(unit_defs)
    types = ElementTree.SubElement(root, "TypeDefinitions") if units else None
    for u in units:
        st = ElementTree.SubElement(types, "SimpleType", name=type_name(u))
        ElementTree.SubElement(st, "Real", _type_definition(u))
    mv = _categories_experiment_variables(root, model, stop_time)
    for v in variables:
        sv = ElementTree.SubElement(mv, "ScalarVariable", _attrs(v))
        ta = _type_attrs(v, state_vrs)
        if v.derivative is not None:
            ta["derivative"] = str(v.derivative + 1)  # FMI 2.0: 1-based index of the state
        ElementTree.SubElement(sv, v.type, ta)
    ms = ElementTree.SubElement(root, "ModelStructure")
    outputs = [v for v in variables if v.causality == "output"]
    ders = [v for v in variables if v.kind == "DER"]
    initial = [v for v in variables if v.causality == "output" and v.initial == "calculated"] + ders
    for tag, items in (("Outputs", outputs), ("Derivatives", ders), ("InitialUnknowns", initial)):
        el = ElementTree.SubElement(ms, tag)
        for v in sorted(items, key=lambda q: q.vr):
            ElementTree.SubElement(el, "Unknown", index=str(v.vr + 1))
    return _tostring(root)


def fmi3_xml(model: HybridModel, stop_time: float | None = None) -> str:
    variables = fmu_variables(model)
    ident = model_identifier(model)
    state_vrs = {v.derivative for v in variables if v.derivative is not None}
    root = ElementTree.Element("fmiModelDescription", {
        "fmiVersion": "3.0", "modelName": model.name, "instantiationToken": model_guid(model), **_header(model),
        "variableNamingConvention": "flat"})
    common = {"modelIdentifier": ident, "canGetAndSetFMUState": "true", "canSerializeFMUState": "true"}
    ElementTree.SubElement(root, "ModelExchange", {**common, "needsCompletedIntegratorStep": "true"})
    ElementTree.SubElement(root, "CoSimulation", {**common, "canHandleVariableCommunicationStepSize": "true",
                                         "hasEventMode": "false", "providesIntermediateUpdate": "false"})
    unit_defs, units = _units(variables)
    if units:
        root.append(unit_defs)
    types = ElementTree.SubElement(root, "TypeDefinitions") if units else None
    for u in units:
        ElementTree.SubElement(types, "Float64Type", {"name": type_name(u), **_type_definition(u)})
    mv = _categories_experiment_variables(root, model, stop_time)
    for v in variables:
        a = {**_attrs(v), **_type_attrs(v, state_vrs)}
        if v.kind == "TIME":
            a.pop("declaredType", None)
        ElementTree.SubElement(mv, "Float64" if v.type == "Real" else "Int32", a)
    ms = ElementTree.SubElement(root, "ModelStructure")
    outputs = [v for v in variables if v.causality == "output"]
    ders = [v for v in variables if v.kind == "DER"]
    initial = [v for v in variables if v.causality == "output" and v.initial == "calculated"] + ders
    indicators = [v for v in variables if v.kind == "INDICATOR"]
    for tag, items in (("Output", outputs), ("ContinuousStateDerivative", ders), ("InitialUnknown", initial),
                       ("EventIndicator", indicators)):
        for v in sorted(items, key=lambda q: q.vr):
            ElementTree.SubElement(ms, tag, valueReference=str(v.vr))
    return _tostring(root)


def build_description_xml(model: HybridModel) -> str:
    """sources/buildDescription.xml of the FMI 3.0 FMU."""
    root = ElementTree.Element("fmiBuildDescription", fmiVersion="3.0")
    cfg = ElementTree.SubElement(root, "BuildConfiguration", modelIdentifier=model_identifier(model))
    files = ElementTree.SubElement(cfg, "SourceFileSet", language="C99")
    for f in (*SOURCES, "fmi3.c"):
        ElementTree.SubElement(files, "SourceFile", name=f)
    ElementTree.SubElement(cfg, "Library", name="m")
    return _tostring(root)
