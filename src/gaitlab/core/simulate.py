"""Python reference simulator for any :class:`~gaitlab.core.hybrid.HybridModel`.

The flow is integrated by scipy's DOP853 at tight tolerances; events are located
by scipy's Brent root finder on the dense output (to a few ulps of time), then
the event's reset is applied and integration restarts.  This is the reference
the FMUs are cross-checked against.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from collections.abc import Mapping, Sequence

import numpy as np
from scipy.integrate import solve_ivp

from .hybrid import HybridModel
from .numeric import NumericModel
from .status import Status

#: simulation outcomes (the names kept for the modules that import them from here)
OK, MAX_EVENTS, TERMINAL = Status.OK, Status.MAX_EVENTS, Status.TERMINAL
NO_EVENT, INVALID_RESET = Status.NO_EVENT, Status.INVALID_RESET

#: the defaults of both engines (this simulator and :class:`gaitlab.fmi.capi.CModel`).
#: No end time: a return map stops on events (max_events) or on a fall (max_interval),
#: and a default horizon would silently truncate long runs.  rtol = 1e-11, atol = 1e-12:
#: the reference's accuracy, at which the two engines agree to <= 1e-9 s in event times
#: and <= 1e-8 in states (tests/test_engines.py); the C solver's former 1e-10 was looser
#: than the cross-check it is held to.
DEFAULTS = {"t_end": np.inf, "rtol": 1e-11, "atol": 1e-12}


def start_discretes(model: HybridModel, d0: Sequence[float] | None, t0: float) -> np.ndarray:
    """The discretes at the start: ``d0``, or the start values (a timer starts at the start time t0)."""
    return np.array([t0 if v.at_start_time else v.start for v in model.discretes] if d0 is None else d0, dtype=float)


def check_stop(t_end: float, max_events: int | None, max_interval: float | None) -> None:
    """A run needs a finite end: ``t_end``, ``max_events`` or ``max_interval`` (checked before any work)."""
    if not np.isfinite(t_end) and max_events is None and max_interval is None:
        raise ValueError("simulate needs a finite t_end, max_events or max_interval")
    if max_events is not None and (int(max_events) != max_events or max_events < 0):
        raise ValueError(f"max_events = {max_events!r} must be an integer >= 0")
    if max_interval is not None and not max_interval > 0:
        raise ValueError(f"max_interval = {max_interval!r} must be > 0")


@dataclass
class EventRecord:
    """One event: its time, which event, and the states just before and after."""

    t: float
    index: int
    name: str
    mode_before: int
    mode_after: int
    x_minus: np.ndarray
    x_plus: np.ndarray
    d_minus: np.ndarray
    d_plus: np.ndarray


@dataclass
class Trajectory:
    t: np.ndarray
    x: np.ndarray  # shape (len(t), n_states)
    mode: np.ndarray
    events: list[EventRecord]
    status: Status
    x_final: np.ndarray
    d_final: np.ndarray
    mode_final: int
    t_final: float
    n_rhs: int = 0
    message: str = ""
    d: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))  # d along t
    stats: dict = field(default_factory=dict)  # engine-specific counters (the C solver's steps, rejections)

    def event_times(self, name: str | None = None) -> np.ndarray:
        return np.array([e.t for e in self.events if name is None or e.name == name])

    def event_indices(self) -> np.ndarray:
        return np.array([e.index for e in self.events], dtype=int)

    def event_states(self, which: str = "x_plus", name: str | None = None) -> np.ndarray:
        """The events' ``x_minus``, ``x_plus``, ``d_minus`` or ``d_plus`` stacked, one row per event."""
        if which not in ("x_minus", "x_plus", "d_minus", "d_plus"):
            raise ValueError(f"which = {which!r} is not one of x_minus, x_plus, d_minus, d_plus")
        rows = [getattr(e, which) for e in self.events if name is None or e.name == name]
        width = len(self.x_final) if which.startswith("x") else len(self.d_final)
        return np.array(rows).reshape(len(rows), width)


class Simulator:
    """Reusable simulator: lambdifies the model once."""

    engine = "python"

    def __init__(self, model: HybridModel, numeric: NumericModel | None = None):
        self.model = model
        self.num = numeric or NumericModel(model)

    def simulate(
        self,
        x0: Sequence[float],
        p: Sequence[float] | Mapping[str, float] | None = None,
        d0: Sequence[float] | None = None,
        mode0: int | None = None,
        t0: float = 0.0,
        t_end: float = DEFAULTS["t_end"],
        max_events: int | None = None,
        max_interval: float | None = None,
        rtol: float = DEFAULTS["rtol"],
        atol: float = DEFAULTS["atol"],
        dt_out: float | None = None,
        count_guarded: bool = False,
        max_step: float | None = None,
    ) -> Trajectory:
        """Simulate from ``x0`` until ``t_end``, ``max_events`` events, or a stop.

        ``max_interval`` bounds the time between events (a walker that never
        lands again has fallen): past it the status is :data:`NO_EVENT`.
        ``dt_out`` samples the trajectory on a uniform grid per segment (else
        the integrator's own steps are recorded).  ``max_step`` defaults to the
        model's ``max_step``.
        """
        model, num = self.model, self.num
        max_step = model.max_step if max_step is None else max_step
        if p is None or isinstance(p, Mapping):
            p = model.parameter_vector(p)
        p = np.asarray(p, dtype=float)
        x = np.asarray(x0, dtype=float).copy()
        d = start_discretes(model, d0, t0)
        mode = model.start_mode if mode0 is None else int(mode0)
        check_stop(t_end, max_events, max_interval)
        ts, xs, ms, ds = [np.array([t0])], [x[None, :]], [np.array([mode])], [d[None, :]]
        events: list[EventRecord] = []
        tt = t0
        status, message = OK, ""
        n_rhs = 0
        t_last_event = t0
        while True:
            seg_end = t_end if max_interval is None else min(t_end, t_last_event + max_interval)
            if tt >= seg_end:
                status = OK if tt >= t_end else NO_EVENT
                break
            active = [i for i, ev in enumerate(model.events) if ev.active_in(mode)]
            funcs = []
            for i in active:
                f = (lambda tq, xq, i=i, dd=d: num.indicator(i, tq, xq, dd, p))
                f.terminal = True
                f.direction = -1.0
                funcs.append(f)
            sol = solve_ivp(
                lambda tq, xq, dd=d, m=mode: num.rhs(m, tq, xq, dd, p),
                (tt, seg_end), x, method="DOP853", rtol=rtol, atol=atol, max_step=max_step,
                events=funcs or None, dense_output=dt_out is not None,
            )
            n_rhs += sol.nfev
            if sol.status == -1:
                status, message = Status.SOLVER_FAILED, sol.message
                break
            hit = None
            if sol.status == 1:
                # earliest crossing; of the events crossing then (several may share an
                # indicator), the first in declaration order whose guard holds
                cands = sorted((sol.t_events[k][0], k) for k in range(len(active)) if len(sol.t_events[k]))
                t_hit = cands[0][0]
                same = [k for tk, k in cands if tk - t_hit <= 1e-12 * max(1.0, abs(t_hit))]
                # scipy keeps only the first of simultaneous terminal events: add those
                # sharing the hit's indicator value (the same indicator expression)
                y_hit, z_hit = sol.y_events[same[0]][0], num.indicator(active[same[0]], t_hit, sol.y_events[same[0]][0], d, p)
                same += [k for k in range(len(active)) if k not in same
                         and num.indicator(active[k], t_hit, y_hit, d, p) == z_hit]
                same.sort()
                k = next((k for k in same if num.guard(active[k], t_hit, y_hit, d, p)), same[0])
                hit = (t_hit, active[k], y_hit)
            t_stop = sol.t[-1] if hit is None else hit[0]
            self._record(sol, tt, t_stop, dt_out, ts, xs, ms, ds, mode, d)
            if hit is None:
                tt, x = sol.t[-1], sol.y[:, -1].copy()
                status = OK if tt >= t_end else NO_EVENT
                break
            tt, index, x_minus = hit
            ev = model.events[index]
            if not num.guard(index, tt, x_minus, d, p):
                if count_guarded:
                    events.append(EventRecord(tt, index, ev.name + ":guarded", mode, mode, x_minus, x_minus, d, d))
                # the crossing is not an event: step past it and go on
                x = x_minus.copy()
                x, tt = self._step_past(tt, x, d, p, mode, seg_end, rtol, atol)
                continue
            x_plus, d_plus = num.reset(index, tt, x_minus, d, p)
            mode_after = mode if ev.next_mode is None else ev.next_mode
            events.append(EventRecord(tt, index, ev.name, mode, mode_after, x_minus.copy(), x_plus, d.copy(), d_plus))
            x, d, mode = x_plus, d_plus, mode_after
            t_last_event = tt
            ts.append(np.array([tt])); xs.append(x[None, :]); ms.append(np.array([mode])); ds.append(d[None, :])
            if ev.terminal:
                status = TERMINAL
                break
            bad = [model.events[i].name for i, e in enumerate(model.events)
                   if e.active_in(mode) and num.indicator(i, tt, x, d, p) <= 0.0]
            if bad:
                status, message = INVALID_RESET, f"after {ev.name} at t={tt!r} the indicators {bad} are <= 0"
                break
            if max_events is not None and len(events) >= max_events:
                status = MAX_EVENTS
                break
        return Trajectory(
            t=np.concatenate(ts), x=np.concatenate(xs), mode=np.concatenate(ms), events=events,
            status=status, x_final=x, d_final=d, mode_final=mode, t_final=tt, n_rhs=n_rhs,
            message=message, d=np.concatenate(ds),
        )

    def _step_past(self, tt, x, d, p, mode, seg_end, rtol, atol):
        """Integrate a short while without events, past a guarded crossing."""
        h = min(1e-6, max(seg_end - tt, 0.0))
        sol = solve_ivp(lambda tq, xq: self.num.rhs(mode, tq, xq, d, p), (tt, tt + h), x,
                        method="DOP853", rtol=rtol, atol=atol)
        return sol.y[:, -1].copy(), sol.t[-1]

    @staticmethod
    def _record(sol, t_start, t_stop, dt_out, ts, xs, ms, ds, mode, d):
        if dt_out is not None and sol.sol is not None:
            grid = np.arange(np.ceil(t_start / dt_out) * dt_out, t_stop, dt_out)
            grid = grid[grid > t_start]
            grid = np.append(grid, t_stop)
            y = sol.sol(grid).T
        else:
            keep = sol.t <= t_stop
            grid, y = sol.t[keep][1:], sol.y[:, keep].T[1:]
            if len(grid) == 0 or grid[-1] < t_stop:
                grid = np.append(grid, t_stop)
                y = np.vstack([y, _state_at(sol, t_stop)[None, :]])
        ts.append(grid); xs.append(y); ms.append(np.full(len(grid), mode)); ds.append(np.tile(d, (len(grid), 1)))


def _state_at(sol, t_stop):
    """State at ``t_stop``: the event state if the solver stopped on an event."""
    for k, te in enumerate(sol.t_events or []):
        if len(te) and te[0] == t_stop:
            return sol.y_events[k][0]
    return sol.y[:, -1]
