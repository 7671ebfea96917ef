"""The FMU's variable list, derived from a HybridModel: the one description source.

Both modelDescription.xml files (FMI 2.0 and 3.0) and the generated C
value-reference table are produced from :func:`fmu_variables`; nothing about a
variable is written twice.  The value reference of a variable is its position
in the list (global and unique, as FMI 3.0 requires; FMI 2.0 allows it).
"""
from __future__ import annotations

import re
from dataclasses import dataclass

from ..core.hybrid import HybridModel

# kinds: how the C layer reads or writes a variable (values of gl_kind in gl_model.h)
KINDS = ("TIME", "PARAM", "STATE", "DER", "DISCRETE", "MODE", "OUTPUT",
         "EVENT_COUNT", "LAST_EVENT_TIME", "INDICATOR", "X_AFTER_EVENT")

#: names of the variables the C layer adds to every model
MODE, EVENT_COUNT, LAST_EVENT_TIME = "mode", "event_count", "last_event_time"


@dataclass(frozen=True)
class FmuVariable:
    name: str
    vr: int
    type: str  # "Real" or "Integer"
    kind: str  # one of KINDS
    index: int  # index into x, d, p, outputs or events
    causality: str
    variability: str
    initial: str | None
    start: float | None
    unit: str
    description: str
    min: float | None = None
    max: float | None = None
    min_open: bool = False
    max_open: bool = False
    derivative: int | None = None  # vr of the state this is the derivative of


def c_name(name: str) -> str:
    """A C identifier for a model symbol name (for comments and enums)."""
    return re.sub(r"\W", "_", name)


def fmu_variables(model: HybridModel) -> list[FmuVariable]:
    """Every FMU variable of ``model`` in value-reference order."""
    taken = {v.name for v in model.all_variables()}
    reserved = {"time", MODE, EVENT_COUNT, LAST_EVENT_TIME} | {f"{st.name}_after_last_event" for st in model.states}
    clash = taken & reserved
    if clash:
        raise ValueError(f"model {model.name}: variable names {sorted(clash)} are reserved by the FMU layer")
    out: list[FmuVariable] = []

    def add(**kw):
        out.append(FmuVariable(vr=len(out), **kw))

    add(name="time", type="Real", kind="TIME", index=0, causality="independent", variability="continuous",
        initial=None, start=None, unit="s", description="simulation time")
    for i, par in enumerate(model.parameters):
        add(name=par.name, type="Real", kind="PARAM", index=i, causality="parameter", variability="fixed",
            initial="exact", start=par.default, unit=par.unit,
            description=f"{par.description} (valid range {par.range_text()})",
            min=par.min, max=par.max, min_open=par.min_open, max_open=par.max_open)
    state_vr = {}
    for i, st in enumerate(model.states):
        state_vr[i] = len(out)
        add(name=st.name, type="Real", kind="STATE", index=i, causality="output", variability="continuous",
            initial="exact", start=st.start, unit=st.unit, description=st.description)
    for i, st in enumerate(model.states):
        add(name=f"der({st.name})", type="Real", kind="DER", index=i, causality="local", variability="continuous",
            initial="calculated", start=None, unit=derivative_unit(st.unit),
            description=f"time derivative of {st.name}", derivative=state_vr[i])
    for i, ds in enumerate(model.discretes):
        add(name=ds.name, type="Real", kind="DISCRETE", index=i, causality="output", variability="discrete",
            initial="exact", start=ds.start, unit=ds.unit, description=ds.description)
    for i, o in enumerate(model.outputs):
        add(name=o.name, type="Real", kind="OUTPUT", index=i, causality="output", variability="continuous",
            initial="calculated", start=None, unit=o.unit, description=o.description)
    add(name=LAST_EVENT_TIME, type="Real", kind="LAST_EVENT_TIME", index=0, causality="output",
        variability="discrete", initial="calculated", start=None, unit="s",
        description="time of the last event (impact); 0 before the first")
    for i, st in enumerate(model.states):
        add(name=f"{st.name}_after_last_event", type="Real", kind="X_AFTER_EVENT", index=i, causality="output",
            variability="discrete", initial="calculated", start=None, unit=st.unit,
            description=f"{st.name} just after the last event (its start value before the first)")
    for i, ev in enumerate(model.events):
        add(name=f"indicator_{ev.name}", type="Real", kind="INDICATOR", index=i, causality="local",
            variability="continuous", initial="calculated", start=None, unit="",
            description=f"event indicator of {ev.name} (fires on a downward zero crossing): {ev.description}")
    modes = ", ".join(f"{k} = {v}" for k, v in sorted(model.modes.items()))
    add(name=MODE, type="Integer", kind="MODE", index=0, causality="output", variability="discrete",
        initial="exact", start=float(model.start_mode), unit="", description=f"mode of the hybrid model ({modes})",
        min=float(min(model.modes)), max=float(max(model.modes)))
    add(name=EVENT_COUNT, type="Integer", kind="EVENT_COUNT", index=0, causality="output", variability="discrete",
        initial="calculated", start=None, unit="", description="number of events (impacts) so far")
    return out


def derivative_unit(unit: str) -> str:
    """Unit of d/dt of a quantity in ``unit`` ("m" -> "m/s", "m/s" -> "m/s2")."""
    if unit in ("", "1"):
        return "1/s"
    m = re.fullmatch(r"(.*)/s(\d*)", unit)
    if m:
        return f"{m.group(1)}/s{int(m.group(2) or 1) + 1}"
    return f"{unit}/s"


_SI = {  # unit symbol -> exponents of (kg, m, s, A, K, mol, cd, rad)
    "kg": (1, 0, 0, 0, 0, 0, 0, 0), "m": (0, 1, 0, 0, 0, 0, 0, 0), "s": (0, 0, 1, 0, 0, 0, 0, 0),
    "rad": (0, 0, 0, 0, 0, 0, 0, 1), "N": (1, 1, -2, 0, 0, 0, 0, 0), "J": (1, 2, -2, 0, 0, 0, 0, 0),
    "W": (1, 2, -3, 0, 0, 0, 0, 0), "1": (0,) * 8, "g": None,
}
BASE = ("kg", "m", "s", "A", "K", "mol", "cd", "rad")


def base_units(unit: str) -> dict[str, int] | None:
    """SI base-unit exponents of a unit string such as "kg.m2", "m/s2", "N.m/rad"; None if unknown."""
    if unit in ("", "1"):
        return {}
    num, *den = unit.split("/")
    total = [0] * 8
    for sign, part in [(1, num)] + [(-1, q) for q in den]:
        for tok in re.split(r"[.*]", part):
            if tok == "1":
                continue
            m = re.fullmatch(r"([A-Za-z]+)\^?(-?\d*)", tok)
            if not m or _SI.get(m.group(1)) is None:
                return None
            exp = int(m.group(2) or 1) * sign
            total = [a + exp * b for a, b in zip(total, _SI[m.group(1)])]
    return {b: e for b, e in zip(BASE, total) if e}
