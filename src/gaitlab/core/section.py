"""The one Poincare-section abstraction: event, embedding, read-out -> return map.

A :class:`Section` of a :class:`~gaitlab.core.hybrid.HybridModel` says

* which event(s) define it (the rod: an impact of either end; the biped: a heel
  strike; the hopper: lift-off) and how many events one return takes;
* how section coordinates y embed into a start of the simulation (state,
  discretes, mode);
* how y is read out of the event record that closes the return.

:class:`ReturnMap` turns a section, parameters and an engine ("python" or "c",
:mod:`gaitlab.core.engine`) into P(y), its finite-difference Jacobian
(:mod:`gaitlab.core.fd`) and its fixed points (:mod:`gaitlab.core.solve`).
"""
from __future__ import annotations

from dataclasses import dataclass
from collections.abc import Callable

import numpy as np

from . import fd, solve
from .engine import engine as get_engine
from .hybrid import HybridModel
from .simulate import DEFAULTS, EventRecord, Trajectory
from .status import Status

#: y, p -> (x0, d0 or None for the model's start values, mode0 or None for its start mode)
Embed = Callable[[np.ndarray, np.ndarray], tuple]
#: closing event record, p -> y
Read = Callable[[EventRecord, np.ndarray], np.ndarray]


class SectionMissed(RuntimeError):
    """The run from y did not return to the section (a fall, no event, an irregular return)."""

    def __init__(self, y, traj: Trajectory, why: str):
        super().__init__(f"no return to the section from y = {list(map(float, y))}: {why} "
                         f"(status {traj.status}{': ' + traj.message if traj.message else ''})")
        self.status, self.trajectory = traj.status, traj


@dataclass(frozen=True)
class Section:
    events: tuple[str, ...]  # names of the events that close a return
    coords: tuple[str, ...]  # names of the section coordinates
    embed: Embed
    read: Read
    events_per_return: int = 1  # events of one return (the hopper: apex, touch-down, bottom, lift-off)
    max_interval: float | None = None  # the longest time between two events (past it: NO_EVENT)


class ReturnMap:
    """P: y -> y' on a section at fixed parameters, by one engine."""

    def __init__(self, model: HybridModel, section: Section, p, engine: str = "python",
                 rtol: float = DEFAULTS["rtol"], atol: float = DEFAULTS["atol"]):
        self.model, self.section = model, section
        self.p = np.asarray(p, dtype=float)
        self.engine_name = engine
        self.engine = get_engine(model, engine)
        self.tol = dict(rtol=rtol, atol=atol)
        self.n_rhs = 0

    def run(self, y, t0: float = 0.0) -> Trajectory:
        x0, d0, mode0 = self.section.embed(np.asarray(y, dtype=float), self.p)
        traj = self.engine.simulate(x0, self.p, d0=d0, mode0=mode0, t0=t0, max_events=self.section.events_per_return,
                                    max_interval=self.section.max_interval, **self.tol)
        self.n_rhs += traj.n_rhs
        return traj

    def step(self, y, t0: float = 0.0) -> tuple[np.ndarray, EventRecord, Trajectory]:
        """(P(y), the closing event, the run); :class:`SectionMissed` if the run does not return."""
        traj = self.run(y, t0)
        closing = [e for e in traj.events if e.name in self.section.events]
        if traj.status != Status.MAX_EVENTS:
            raise SectionMissed(y, traj, "the run stopped before its events")
        if not traj.events or traj.events[-1].name not in self.section.events or len(closing) != 1:
            raise SectionMissed(y, traj, f"irregular return {[e.name for e in traj.events]}")
        ev = traj.events[-1]
        return np.asarray(self.section.read(ev, self.p), dtype=float), ev, traj

    def __call__(self, y) -> np.ndarray:
        return self.step(y)[0]

    def jacobian(self, y, h) -> np.ndarray:
        """Central differences of P at y (step h: a scalar or one per coordinate)."""
        return fd.central(self, y, h)

    def fixed_point(self, y0, h, tol: float = 1e-10, **kw) -> solve.SolveResult:
        """Newton on P(y) - y with the central-difference Jacobian; raises if it does not converge."""
        return solve.fixed_point(self, y0, tol, jacobian=lambda y: self.jacobian(y, h), **kw)


def state_vector(model: HybridModel, values: dict) -> np.ndarray:
    """A state vector from named values (the rest at the states' start values)."""
    unknown = set(values) - {s.name for s in model.states}
    if unknown:
        raise KeyError(f"{model.name} has no states {sorted(unknown)}")
    return np.array([float(values.get(s.name, s.start)) for s in model.states])
