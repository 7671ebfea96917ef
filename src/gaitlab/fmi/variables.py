"""The FMU's variable list, derived from a HybridModel: the one description source.

Both modelDescription.xml files (FMI 2.0 and 3.0) and the generated C
value-reference table are produced from :func:`fmu_variables`; nothing about a
variable is written twice.  The value reference of a variable is its position
in the list (global and unique, as FMI 3.0 requires; FMI 2.0 allows it).
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass

from ..core.hybrid import HybridModel, Parameter
from .units import derivative_unit, unit_name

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
    unit: str  # the FMI unit name (units.unit_name of the model's unit string)
    description: str
    min: float | None = None  # the accepted range, closed: [min, max]
    max: float | None = None
    derivative: int | None = None  # vr of the state this is the derivative of


def c_name(name: str) -> str:
    """A C identifier for a model symbol name (for comments and enums)."""
    return re.sub(r"\W", "_", name)


def model_identifier(model: HybridModel) -> str:
    """The FMU's model identifier and file stem: "rod" -> "Rod"."""
    ident = c_name(model.name)
    return ident[:1].upper() + ident[1:]


def closed_range(par: Parameter) -> tuple[float | None, float | None]:
    """The accepted range of ``par`` as closed bounds [lo, hi] (None: unbounded):
    an open bound becomes the nearest double inside it, so that the exported
    min/max and the values the FMU accepts are exactly the same set."""
    lo = None if par.min is None else (math.nextafter(par.min, math.inf) if par.min_open else float(par.min))
    hi = None if par.max is None else (math.nextafter(par.max, -math.inf) if par.max_open else float(par.max))
    return lo, hi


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
        lo, hi = closed_range(par)
        add(name=par.name, type="Real", kind="PARAM", index=i, causality="parameter", variability="fixed",
            initial="exact", start=par.default, unit=unit_name(par.unit),
            description=f"{par.description} (valid range {par.range_text()})", min=lo, max=hi)
    state_vr = {}
    for i, st in enumerate(model.states):
        state_vr[i] = len(out)
        add(name=st.name, type="Real", kind="STATE", index=i, causality="output", variability="continuous",
            initial="exact", start=st.start, unit=unit_name(st.unit), description=st.description)
    for i, st in enumerate(model.states):
        add(name=f"der({st.name})", type="Real", kind="DER", index=i, causality="local", variability="continuous",
            initial="calculated", start=None, unit=derivative_unit(st.unit),
            description=f"time derivative of {st.name}", derivative=state_vr[i])
    for i, ds in enumerate(model.discretes):
        # a timer that starts at the start time is calculated (not settable); a counter is an Integer
        timer = ds.at_start_time
        add(name=ds.name, type="Integer" if ds.integer else "Real", kind="DISCRETE", index=i, causality="output",
            variability="discrete", initial="calculated" if timer else "exact", start=None if timer else ds.start,
            unit="" if ds.integer else unit_name(ds.unit),
            description=ds.description + (" (its start value is the start time)" if timer else ""))
    for i, o in enumerate(model.outputs):
        add(name=o.name, type="Real", kind="OUTPUT", index=i, causality="output", variability="continuous",
            initial="calculated", start=None, unit=unit_name(o.unit), description=o.description)
    add(name=LAST_EVENT_TIME, type="Real", kind="LAST_EVENT_TIME", index=0, causality="output",
        variability="discrete", initial="calculated", start=None, unit="s",
        description="time of the last event (impact); 0 before the first")
    for i, st in enumerate(model.states):
        add(name=f"{st.name}_after_last_event", type="Real", kind="X_AFTER_EVENT", index=i, causality="output",
            variability="discrete", initial="calculated", start=None, unit=unit_name(st.unit),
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
