"""The one Poincare-section abstraction: event, embedding, read-out -> return map.

A :class:`Section` of a :class:`~gaitlab.core.hybrid.HybridModel` says

* which event(s) define it (the rod: an impact of either end; the biped: a heel
  strike; the hopper: lift-off) and how many events one return takes;
* how section coordinates y embed into a start of the simulation (state,
  discretes, mode);
* how y is read out of the event record that closes the return.

:class:`ReturnMap` turns a section, parameters and an engine ("python" or "c",
:mod:`gaitlab.core.engine`) into P(y) and its n-th iterate, their Jacobian (central
differences, :mod:`gaitlab.core.fd`, with either engine; or, on the C engine, the
variational equations with the saltation matrices) and fixed points
(:mod:`gaitlab.core.solve`).

:func:`crossings` is the Poincare map of N starts at once, state to state: the C
engine does it in one call (:meth:`gaitlab.fmi.capi.CModel.poincare`), the Python
reference event by event; both return :class:`Crossings`.
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from collections.abc import Callable, Sequence

import numpy as np

from . import fd, solve
from .engine import engine as get_engine
from .hybrid import HybridModel
from .simulate import DEFAULTS, EventRecord, Trajectory, start_discretes
from .status import Status

#: y, p -> (x0, d0 or None for the model's start values, mode0 or None for its start mode)
Embed = Callable[[np.ndarray, np.ndarray], tuple]
#: closing event record, p -> y
Read = Callable[[EventRecord, np.ndarray], np.ndarray]


@dataclass
class Crossings:
    """The k-th section crossing of N runs (row i: run i), the result of :func:`crossings` on both engines."""

    t: np.ndarray  # (N,) the crossing's time (the run's end time where it stopped before)
    x_plus: np.ndarray  # (N, nx) the states just after the crossing
    x_minus: np.ndarray  # (N, nx) the states just before it
    d_plus: np.ndarray  # (N, nd) the discretes just after it
    mode: np.ndarray  # (N,) the mode after it
    status: list  # N Status: MAX_EVENTS (crossed), TERMINAL, NO_EVENT, SOLVER_FAILED
    jacobian: np.ndarray | None = None  # (N, nz, nz), nz = nx + nd: d(x+, d+)/d(x0, d0) (C engine only)
    jacobian_minus: np.ndarray | None = None  # (N, nz, nz): d(x-, d-)/d(x0, d0)
    dt_dz: np.ndarray | None = None  # (N, nz): the crossing time's gradient
    n_rhs: int = 0
    message: str = ""


def crossings(eng, x0, p, events: Sequence[str], k: int = 1, d0=None, mode0: int | None = None, t0: float = 0.0,
              max_interval: float | None = None, t_end: float = DEFAULTS["t_end"], rtol: float = DEFAULTS["rtol"],
              atol: float = DEFAULTS["atol"], jacobian: bool = False) -> Crossings:
    """The state at the ``k``-th firing of one of ``events`` from each start (x0: (nx,) or (N, nx); p one
    vector or (N, np)), on engine ``eng`` (:func:`gaitlab.core.engine.engine`).  The C engine runs the
    batch in one call; the Python reference (the cross-check) runs each start event by event and has
    no variational Jacobian."""
    kw = dict(k=k, d0=d0, mode0=mode0, t0=t0, max_interval=max_interval, t_end=t_end, rtol=rtol, atol=atol)
    if eng.engine == "c":
        return eng.poincare(x0, p, events, jacobian=jacobian, **kw)
    if jacobian:
        raise ValueError("the Python reference has no variational Jacobian: use engine 'c' (finite differences of "
                         "the Python map are its cross-check)")
    model = eng.model
    for e in events:
        model.event_index(e)  # a KeyError names an unknown event before any work
    xs = np.atleast_2d(np.asarray(x0, float))
    ps = np.atleast_2d(np.asarray(model.parameter_vector(p) if p is None or isinstance(p, dict) else p, float))
    ds = None if d0 is None else np.atleast_2d(np.asarray(d0, float))
    n = max(len(xs), len(ps), 1 if ds is None else len(ds))
    rows = [_cross_one(eng, xs[i % len(xs)], ps[i % len(ps)], None if ds is None else ds[i % len(ds)], events, **kw)
            for i in range(n)]
    return Crossings(*(np.array([r[j] for r in rows]) for j in range(5)), status=[r[5] for r in rows],
                     n_rhs=sum(r[6] for r in rows))


def _cross_one(eng, x, p, d, events, k, d0, mode0, t0, max_interval, t_end, rtol, atol):
    """One start of :func:`crossings` on the Python reference, one event per run (as the C loop)."""
    model = eng.model
    d = start_discretes(model, d, t0)
    mode = model.start_mode if mode0 is None else int(mode0)
    t, found, n_rhs, xm = t0, 0, 0, x
    while found < k:
        tr = eng.simulate(x, p, d0=d, mode0=mode, t0=t, t_end=t_end, max_events=1, max_interval=max_interval,
                          rtol=rtol, atol=atol)
        n_rhs += tr.n_rhs
        x, d, mode, t = tr.x_final, tr.d_final, tr.mode_final, tr.t_final
        if tr.status != Status.MAX_EVENTS:
            st = Status.NO_EVENT if tr.status == Status.OK else tr.status
            return t, x, x, d, mode, st, n_rhs
        ev = tr.events[-1]
        if ev.name in events:
            found += 1
            xm = ev.x_minus
    return t, x, xm, d, mode, Status.MAX_EVENTS, n_rhs


#: the end of a variational return on a section without max_interval (a model's own terminal event,
#: e.g. the biped's stall, normally ends a return that does not cross the section far sooner)
MAX_RETURN_TIME = 1e3


def _z(x0, d0, model: HybridModel) -> np.ndarray:
    """(x, d) of an embedding (d None: the start values)."""
    return np.concatenate([np.asarray(x0, float), start_discretes(model, d0, 0.0)])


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
    #: d(x0, d0)/dy of the embedding, (nx + nd) x len(coords); None: central differences of ``embed``
    embed_jacobian: Callable[[np.ndarray, np.ndarray], np.ndarray] | None = None
    #: dy/d(x+, d+) of the read-out, len(coords) x (nx + nd), for a read-out of the post-event values only;
    #: None: central differences of ``read`` in the values before and after the closing event
    read_jacobian: Callable[[EventRecord, np.ndarray], np.ndarray] | None = None


#: step of the central differences of an embedding or read-out (algebraic, no simulation: their
#: error is rounding, about 1e-16 / STEP times the function's scale, or STEP^2 times its curvature)
ALGEBRAIC_STEP = 1e-6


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

    def iterate(self, y, n: int = 1) -> np.ndarray:
        """P^n(y): n returns, each re-embedded from its section coordinates."""
        for _ in range(int(n)):
            y = self(y)
        return np.asarray(y, dtype=float)

    def jacobian_variational(self, y, n: int = 1) -> np.ndarray:
        """D(P^n) at y by the C engine's variational equations with the saltation matrix at every event:
        per return dy'/dy = dread/dz (d(x, d) at the closing event / d(x0, d0)) dembed/dy, multiplied
        over the n returns (as :meth:`iterate` re-embeds each)."""
        if self.engine_name != "c":
            raise ValueError(f"the variational Jacobian needs engine 'c' (this map runs on {self.engine_name!r}); "
                             "use jacobian(y, h) for central differences")
        y = np.asarray(y, dtype=float)
        J = np.eye(len(y))
        for _ in range(int(n)):
            Jk, y = self._one_variational(y)
            J = Jk @ J
        return J

    def _one_variational(self, y) -> tuple[np.ndarray, np.ndarray]:
        sec, model = self.section, self.model
        x0, d0, mode0 = sec.embed(y, self.p)
        d0 = start_discretes(model, d0, 0.0)
        t_end = np.inf if sec.max_interval is not None else MAX_RETURN_TIME
        cr = self.engine.poincare(x0, self.p, sec.events, k=1, d0=d0, mode0=mode0, max_interval=sec.max_interval,
                                  t_end=t_end, jacobian=True, **self.tol)
        self.n_rhs += cr.n_rhs
        if cr.status[0] != Status.MAX_EVENTS:
            raise SectionMissed(y, Trajectory(t=cr.t, x=cr.x_plus, mode=cr.mode, events=[], status=cr.status[0],
                                              x_final=cr.x_plus[0], d_final=cr.d_plus[0], mode_final=int(cr.mode[0]),
                                              t_final=float(cr.t[0]), message=cr.message), "no crossing")
        nx = len(model.states)
        ev = EventRecord(float(cr.t[0]), -1, sec.events[0], -1, int(cr.mode[0]), cr.x_minus[0], cr.x_plus[0],
                         np.full(len(model.discretes), np.nan), cr.d_plus[0])
        E = (sec.embed_jacobian(y, self.p) if sec.embed_jacobian is not None
             else fd.central(lambda v: _z(*sec.embed(v, self.p)[:2], model), y, ALGEBRAIC_STEP))
        y_next = np.asarray(sec.read(ev, self.p), dtype=float)
        if sec.read_jacobian is not None:
            DR = sec.read_jacobian(ev, self.p) @ cr.jacobian[0]
        else:  # the read-out may use the values before the event (the hopper) and after it
            z_plus, z_minus = np.concatenate([ev.x_plus, ev.d_plus]), np.concatenate([ev.x_minus, ev.d_plus])

            def read_at(v):
                return np.asarray(sec.read(replace(ev, x_plus=v[:nx], d_plus=v[nx:len(z_plus)],
                                                   x_minus=v[len(z_plus):len(z_plus) + nx]), self.p), float)
            Rz = fd.central(read_at, np.concatenate([z_plus, z_minus[:nx]]), ALGEBRAIC_STEP)
            DR = Rz[:, :len(z_plus)] @ cr.jacobian[0] + Rz[:, len(z_plus):] @ cr.jacobian_minus[0][:nx]
        return DR @ E, y_next

    def fixed_point(self, y0, h, tol: float = 1e-10, **kw) -> solve.SolveResult:
        """Newton on P(y) - y with the central-difference Jacobian; raises if it does not converge."""
        return solve.fixed_point(self, y0, tol, jacobian=lambda y: self.jacobian(y, h), **kw)


def state_vector(model: HybridModel, values: dict) -> np.ndarray:
    """A state vector from named values (the rest at the states' start values)."""
    unknown = set(values) - {s.name for s in model.states}
    if unknown:
        raise KeyError(f"{model.name} has no states {sorted(unknown)}")
    return np.array([float(values.get(s.name, s.start)) for s in model.states])
