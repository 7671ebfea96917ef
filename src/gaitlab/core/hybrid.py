"""A hybrid mechanical model, declared once in sympy.

Every model of gaitlab (rod, biped, hopper) is one :class:`HybridModel`:
continuous states ``x`` that flow, discrete variables ``d`` that change only at
events, parameters ``p``, a mode, one :class:`Flow` per mode and a list of
:class:`Event` (impacts, lift-off, touch-down, falls).  The Python reference
simulator (:mod:`gaitlab.core.simulate`), the notebooks and the FMU's generated
C (:mod:`gaitlab.fmi`) are all derived from this one object.

Conventions
-----------
* An event fires when its ``indicator`` crosses zero *downwards* (from > 0 to
  <= 0) while the model is in one of the event's ``modes`` and its ``guard``
  (if any) is > 0 at the crossing.  Crossings that fail the guard are not
  events (e.g. the legs of the biped passing each other).
* ``reset`` maps the pre-event values to the post-event values.  Symbols not
  listed keep their value.  Resets may use ``t`` (the event time).  A reset must
  leave every indicator of the new mode strictly positive, so that an importer's
  model-exchange loop sees the next crossing (see DEVELOPERS.md pitfalls).
* A ``terminal`` event (a fall) freezes the model: after it, all derivatives are
  zero and no further event fires.  The model reports it through a discrete
  variable that the event's reset sets.
* ``max_step`` caps every integrator's step so that no pair of zero
  crossings of an indicator is stepped over.
* ``Flow.mass`` (optional) makes the flow implicit: ``mass * dx/dt = rhs``.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from collections.abc import Mapping, Sequence

import sympy as sp

t = sp.Symbol("t", real=True)  # time, shared by every model


@dataclass(frozen=True)
class Variable:
    """A named model quantity: its identifier is the same in Python, C and FMI."""

    name: str
    symbol: sp.Symbol
    unit: str = ""
    description: str = ""


@dataclass(frozen=True)
class Parameter(Variable):
    """A settable physical parameter with its valid range.

    ``min``/``max`` are the bounds; ``min_open``/``max_open`` make them strict,
    e.g. the coefficient of restitution lives in the open interval (0, 1).
    """

    default: float = 0.0
    min: float | None = None
    max: float | None = None
    min_open: bool = False
    max_open: bool = False

    def range_text(self) -> str:
        lo = "-inf" if self.min is None else repr(self.min)
        hi = "inf" if self.max is None else repr(self.max)
        return f"{'(' if self.min_open or self.min is None else '['}{lo}, {hi}{')' if self.max_open or self.max is None else ']'}"

    def contains(self, value: float) -> bool:
        if self.min is not None and (value < self.min or (self.min_open and value == self.min)):
            return False
        if self.max is not None and (value > self.max or (self.max_open and value == self.max)):
            return False
        return True


@dataclass(frozen=True)
class State(Variable):
    """A continuous state with its default start value."""

    start: float = 0.0


@dataclass(frozen=True)
class Discrete(Variable):
    """A variable that is constant along the flow and changed only by resets.

    ``integer``: its values are whole numbers (a counter, a flag); the FMU
    exports it as an Integer.  ``at_start_time``: a timer whose start value is
    the simulation's start time (``start`` is then ignored), e.g. the time of
    the last step, from which a stall is measured.
    """

    start: float = 0.0
    integer: bool = False
    at_start_time: bool = False


@dataclass(frozen=True)
class Output(Variable):
    """An output computed from (t, x, d, p)."""

    expr: sp.Expr = sp.S.Zero


@dataclass(frozen=True)
class Flow:
    """Continuous dynamics of one mode: ``mass * dx/dt = rhs`` (mass = I if None)."""

    rhs: sp.Matrix
    mass: sp.Matrix | None = None


@dataclass(frozen=True)
class Event:
    """A state event: indicator crossing zero downwards, then a reset."""

    name: str
    indicator: sp.Expr
    reset: Mapping[sp.Symbol, sp.Expr] = field(default_factory=dict)
    modes: tuple[int, ...] | None = None  # modes where active; None: every mode
    guard: sp.Expr | None = None  # fires only where guard > 0
    next_mode: int | None = None  # None: stay in the current mode
    terminal: bool = False
    description: str = ""

    def active_in(self, mode: int) -> bool:
        return self.modes is None or mode in self.modes


@dataclass(frozen=True)
class HybridModel:
    """One hybrid model, declared symbolically; the single source of truth."""

    name: str
    description: str
    states: Sequence[State]
    parameters: Sequence[Parameter]
    flows: Mapping[int, Flow]
    events: Sequence[Event]
    discretes: Sequence[Discrete] = ()
    outputs: Sequence[Output] = ()
    modes: Mapping[int, str] = field(default_factory=lambda: {0: "default"})
    start_mode: int = 0
    default_stop_time: float = 1.0
    default_tolerance: float = 1e-10
    #: longest integration step (s).  Smooth flows (ballistic flight is exactly
    #: polynomial) let an error-controlled integrator take huge steps that can
    #: jump over a pair of indicator zeros; every solver caps its step here.
    max_step: float = 0.01
    #: set by :func:`gaitlab.core.cache.derived_once`: the key of the source this
    #: model was derived from, under which its lambdified numerics are cached
    cache_key: str | None = field(default=None, compare=False, repr=False)

    def __post_init__(self) -> None:
        names = [v.name for v in self.all_variables()]
        dup = {n for n in names if names.count(n) > 1}
        if dup:
            raise ValueError(f"model {self.name}: duplicate variable names {sorted(dup)}")
        n = len(self.states)
        for mode, flow in self.flows.items():
            if flow.rhs.shape != (n, 1):
                raise ValueError(f"model {self.name}: flow of mode {mode} has shape {flow.rhs.shape}, expected ({n}, 1)")
            if flow.mass is not None and flow.mass.shape != (n, n):
                raise ValueError(f"model {self.name}: mass of mode {mode} has shape {flow.mass.shape}, expected ({n}, {n})")
        if set(self.flows) != set(self.modes):
            raise ValueError(f"model {self.name}: flows for modes {sorted(self.flows)} but modes {sorted(self.modes)}")
        known = set(self.x) | set(self.d) | set(self.p) | {t}
        for ev in self.events:
            for sym in ev.reset:
                if sym not in set(self.x) | set(self.d):
                    raise ValueError(f"model {self.name}: event {ev.name} resets {sym}, which is not a state or discrete")
            exprs = [ev.indicator, *ev.reset.values()] + ([ev.guard] if ev.guard is not None else [])
            for e in exprs:
                extra = sp.sympify(e).free_symbols - known
                if extra:
                    raise ValueError(f"model {self.name}: event {ev.name} uses unknown symbols {sorted(map(str, extra))}")

    # symbol vectors, in declaration order
    @property
    def x(self) -> list[sp.Symbol]:
        return [s.symbol for s in self.states]

    @property
    def d(self) -> list[sp.Symbol]:
        return [s.symbol for s in self.discretes]

    @property
    def p(self) -> list[sp.Symbol]:
        return [s.symbol for s in self.parameters]

    def all_variables(self) -> list[Variable]:
        return [*self.parameters, *self.states, *self.discretes, *self.outputs]

    def parameter(self, name: str) -> Parameter:
        for par in self.parameters:
            if par.name == name:
                return par
        raise KeyError(f"model {self.name} has no parameter {name!r}; parameters: {[q.name for q in self.parameters]}")

    def event_index(self, name: str) -> int:
        for i, ev in enumerate(self.events):
            if ev.name == name:
                return i
        raise KeyError(f"model {self.name} has no event {name!r}")

    def parameter_vector(self, overrides: Mapping[str, float] | None = None) -> list[float]:
        """Default parameter values with ``overrides`` applied; range-checked."""
        overrides = dict(overrides or {})
        unknown = set(overrides) - {q.name for q in self.parameters}
        if unknown:
            raise KeyError(f"model {self.name}: unknown parameters {sorted(unknown)}; known: {[q.name for q in self.parameters]}")
        values = []
        for par in self.parameters:
            v = float(overrides.get(par.name, par.default))
            if not par.contains(v):
                raise ValueError(f"model {self.name}: parameter {par.name} = {v!r} is outside its valid range {par.range_text()}")
            values.append(v)
        return values
