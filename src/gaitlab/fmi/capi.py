"""ctypes access to the generated C model and solver (``gl_simulate``), for fast sweeps.

    sim = CModel(get_model("rod"))
    traj = sim.simulate(x0, p, t_end=3.0, max_events=20)   # traj.events[k].t, .x_plus, ...

:meth:`CModel.simulate` has the signature, the defaults and the result type
(:class:`~gaitlab.core.simulate.Trajectory` of
:class:`~gaitlab.core.simulate.EventRecord`) of the Python reference
:meth:`~gaitlab.core.simulate.Simulator.simulate`, so that any return map or sweep
switches engine with one argument (:func:`gaitlab.core.engine.engine`).  The
trajectory holds the start, each event's states before and after, and the end:
the C solver records no dense output.

Batches (:meth:`CModel.simulate_batch`, :meth:`CModel.poincare`) run N starts and/or N
parameter vectors in one C call with no Python between steps or events; the Poincare
map optionally carries the variational equations with the saltation matrix at every
event (``jacobian=True``), differentiated symbolically from the same HybridModel
(:func:`gaitlab.fmi.codegen.generate_jacobian_source`).  Its result,
:class:`~gaitlab.core.section.Crossings`, is the one the Python reference's
:func:`~gaitlab.core.section.crossings` returns.

The shared library is built once per model definition into ``build/fmi/lib``
(its file name carries a hash of the generated and shared C sources and of the
generator): the FMUs' C layer plus ``gl_batch.c`` and the generated ``gl_jacobian.c``.
"""
from __future__ import annotations

import ctypes
import hashlib
from dataclasses import dataclass
from pathlib import Path
from collections.abc import Mapping, Sequence

import numpy as np

from ..core.hybrid import HybridModel
from ..core.section import Crossings
from ..core.simulate import DEFAULTS, EventRecord, Trajectory, check_stop, start_discretes
from ..core.status import C_CODES, Status, status
from . import codegen
from .build import C_DIR, CAPI_SOURCES, SHARED, build_library
from .codegen import generate_header, generate_source, smooth_flow

_dbl = np.ctypeslib.ndpointer(dtype=np.float64, flags="C_CONTIGUOUS")
_int = np.ctypeslib.ndpointer(dtype=np.int32, flags="C_CONTIGUOUS")

#: events recorded per gl_simulate call when the caller sets no max_events (the run
#: continues from the last state in further calls, so this bounds memory, not the run)
CHUNK = 4096


#: the batch calls' status codes: gl_simulate's, plus no event (3) and a failed run (-1)
BATCH_CODES = {**C_CODES, 3: Status.NO_EVENT, -1: Status.SOLVER_FAILED}


def library_path(model: HybridModel, root: Path = Path("build/fmi/lib"), sanitize: bool = False) -> Path:
    # the generator's own text stands for gl_jacobian.c, which is slow to generate and a
    # function of the model (in gl_model.c's text) and of codegen.py only
    h = hashlib.sha1((generate_header(model) + generate_source(model)).encode())
    h.update(Path(codegen.__file__).read_bytes())
    for name in (*SHARED, *CAPI_SOURCES):
        h.update((C_DIR / name).read_bytes())
    return root / f"libgl_{model.name}_{h.hexdigest()[:12]}{'_asan' if sanitize else ''}.so"


def _rows(a, width: int, what: str) -> np.ndarray:
    """``a`` as a C-contiguous (n, width) array (a single vector is one row)."""
    a = np.ascontiguousarray(np.atleast_2d(np.asarray(a, dtype=float)))
    if a.ndim != 2 or a.shape[1] != width:
        raise ValueError(f"{what} has shape {np.shape(a)}; expected ({width},) or (n, {width})")
    return a


@dataclass
class Batch:
    """N runs of :meth:`CModel.simulate_batch`: event k of run i at [i, k] (NaN / -1 past ``n_events[i]``)."""

    t: np.ndarray  # (N, K) event times
    index: np.ndarray  # (N, K) event indices
    x_minus: np.ndarray  # (N, K, nx)
    x_plus: np.ndarray  # (N, K, nx)
    d_plus: np.ndarray  # (N, K, nd)
    n_events: np.ndarray  # (N,)
    x_final: np.ndarray  # (N, nx)
    d_final: np.ndarray  # (N, nd)
    mode_final: np.ndarray  # (N,)
    t_final: np.ndarray  # (N,)
    status: list  # N Status
    stats: np.ndarray  # (N, 3): accepted steps, rejected steps, right-hand sides


class CModel:
    """The compiled engine of one model; :meth:`simulate` mirrors the Python reference's."""

    engine = "c"

    def __init__(self, model: HybridModel, lib: Path | None = None):
        self.model = model
        path = Path(lib) if lib is not None else library_path(model)
        if not path.exists():
            build_library(model, path)
        self.lib = ctypes.CDLL(str(path.resolve()))
        self._declare_batches()
        f = self.lib.gl_simulate
        f.restype = ctypes.c_long
        f.argtypes = [_dbl, _dbl, ctypes.c_void_p, ctypes.c_int, ctypes.c_double, ctypes.c_double, ctypes.c_long, ctypes.c_double, ctypes.c_double,
                      _dbl, _int, _dbl, _dbl, _dbl, _dbl, _dbl, ctypes.POINTER(ctypes.c_int), ctypes.POINTER(ctypes.c_double),
                      np.ctypeslib.ndpointer(dtype=np.int64), ctypes.POINTER(ctypes.c_int), ctypes.c_char_p, ctypes.c_size_t]
        self.nx, self.nd = len(model.states), len(model.discretes)

    def _call(self, p, x0, d0, mode0, t0, t_end, n, rtol, atol):
        """One gl_simulate call recording at most n events: the raw arrays."""
        nx, nd = self.nx, max(self.nd, 1)
        m = max(n, 1)
        ev_t, ev_i = np.zeros(m), np.zeros(m, dtype=np.int32)
        xm, xp, dp = np.zeros(m * nx), np.zeros(m * nx), np.zeros(m * nd)
        xf, df = np.zeros(nx), np.zeros(nd)
        mode_f, t_f, code = ctypes.c_int(), ctypes.c_double(), ctypes.c_int()
        stats = np.zeros(3, dtype=np.int64)
        msg = ctypes.create_string_buffer(512)
        d0a = None if d0 is None else np.ascontiguousarray(d0, dtype=float)
        k = self.lib.gl_simulate(p, x0, None if d0a is None else d0a.ctypes.data, -1 if mode0 is None else int(mode0),
                                 t0, t_end, n, rtol, atol, ev_t, ev_i, xm, xp, dp, xf, df, ctypes.byref(mode_f),
                                 ctypes.byref(t_f), stats, ctypes.byref(code), msg, len(msg))
        if k == -2:
            raise ValueError(msg.value.decode())
        if k < 0:
            raise RuntimeError(f"gl_simulate failed: {msg.value.decode()}")
        k = min(k, n)
        return (ev_t[:k], ev_i[:k], xm[:k * nx].reshape(k, nx), xp[:k * nx].reshape(k, nx),
                dp[:k * nd].reshape(k, nd)[:, :self.nd], xf, df[:self.nd], mode_f.value, t_f.value,
                status(code.value), stats)

    def simulate(self, x0: Sequence[float], p: Sequence[float] | Mapping[str, float] | None = None,
                 d0: Sequence[float] | None = None, mode0: int | None = None, t0: float = 0.0,
                 t_end: float = DEFAULTS["t_end"], max_events: int | None = None, max_interval: float | None = None,
                 rtol: float = DEFAULTS["rtol"], atol: float = DEFAULTS["atol"]) -> Trajectory:
        """Simulate from ``x0`` until ``t_end``, ``max_events`` events, a terminal event, or
        ``max_interval`` without an event (status NO_EVENT), as the Python reference does."""
        model = self.model
        check_stop(t_end, max_events, max_interval)
        if p is None or isinstance(p, Mapping):
            p = model.parameter_vector(p)
        p = np.ascontiguousarray(p, dtype=float)
        x = np.ascontiguousarray(x0, dtype=float)
        if x.shape != (self.nx,):
            raise ValueError(f"x0 has shape {x.shape}; model {model.name} has {self.nx} states")
        d = start_discretes(model, d0, t0)
        mode = model.start_mode if mode0 is None else int(mode0)
        ts, xs, ms = [t0], [x.copy()], [mode]
        events: list[EventRecord] = []
        tt, t_last, stats = float(t0), float(t0), np.zeros(3, dtype=np.int64)
        while True:
            left = None if max_events is None else int(max_events) - len(events)
            if left is not None and left <= 0:
                st = Status.MAX_EVENTS
                break
            seg_end = t_end if max_interval is None else min(t_end, t_last + max_interval)
            if tt >= seg_end:
                st = Status.OK if tt >= t_end else Status.NO_EVENT
                break
            # with max_interval, one event per call: each interval has its own end time
            n = 1 if max_interval is not None else min(CHUNK, CHUNK if left is None else left)
            ev_t, ev_i, xm, xp, dp, xf, df, mode_f, t_f, st, s = self._call(
                p, x, d, mode, tt, seg_end, n, rtol, atol)
            stats += s
            for k in range(len(ev_t)):
                ev = model.events[int(ev_i[k])]
                after = mode if ev.next_mode is None else ev.next_mode
                events.append(EventRecord(float(ev_t[k]), int(ev_i[k]), ev.name, mode, after,
                                          xm[k].copy(), xp[k].copy(), d.copy(), dp[k].copy()))
                ts += [float(ev_t[k]), float(ev_t[k])]
                xs += [xm[k].copy(), xp[k].copy()]
                ms += [mode, after]
                mode, d, t_last = after, dp[k].copy(), float(ev_t[k])
            x, d, mode, tt = xf.copy(), df.copy(), mode_f, float(t_f)
            if st == Status.TERMINAL:
                break
            if st == Status.OK and tt < t_end:  # reached the interval's end without an event
                st = Status.NO_EVENT
                break
            if st == Status.OK:
                break
        if ts[-1] != tt or len(ts) == 1:
            ts.append(tt); xs.append(x.copy()); ms.append(mode)
        return Trajectory(t=np.array(ts), x=np.array(xs), mode=np.array(ms), events=events, status=st,
                          x_final=x, d_final=d, mode_final=mode, t_final=tt, n_rhs=int(stats[2]),
                          stats={"steps": int(stats[0]), "rejected": int(stats[1])})

    # --- batches ------------------------------------------------------------------------------

    def _declare_batches(self) -> None:
        L, D, I, V = ctypes.c_long, ctypes.c_double, ctypes.c_int, ctypes.c_void_p
        self.lib.gl_simulate_batch.restype = L
        self.lib.gl_simulate_batch.argtypes = [L, V, L, V, L, V, L, I, D, D, L, D, D, V, V, V, V, V, V, V, V, V, V, V,
                                               V, ctypes.c_char_p, ctypes.c_size_t]
        self.lib.gl_poincare_batch.restype = L
        self.lib.gl_poincare_batch.argtypes = [L, V, L, V, L, V, L, I, D, V, I, L, D, D, D, D, V, V, V, V, V, V, V, V,
                                               V, V, ctypes.c_char_p, ctypes.c_size_t]

    def _starts(self, x0, p, d0):
        """The batch's starts as C arrays with strides (0: one vector shared by every run)."""
        model = self.model
        if p is None or isinstance(p, Mapping):
            p = model.parameter_vector(p)
        ps = _rows(p, len(model.parameters), "p")
        xs = _rows(x0, self.nx, "x0")
        ds = None if d0 is None else _rows(d0, self.nd, "d0")
        rows = {len(a) for a in (ps, xs, ds) if a is not None and len(a) > 1}
        if len(rows) > 1:
            raise ValueError(f"x0, p and d0 have different numbers of runs {sorted(rows)}")
        n = rows.pop() if rows else 1
        strides = [0 if len(a) == 1 else a.shape[1] for a in (ps, xs)] + [0 if ds is None or len(ds) == 1 else self.nd]
        return n, ps, xs, ds, strides

    @staticmethod
    def _ptr(a):
        return None if a is None else a.ctypes.data

    def _check(self, rc, msg, what: str) -> None:
        if rc == -2:
            raise ValueError(msg.value.decode())
        if rc == -1:
            raise ValueError(f"{what}: {msg.value.decode()}")

    def simulate_batch(self, x0, p=None, d0=None, mode0: int | None = None, t0: float = 0.0,
                       t_end: float = DEFAULTS["t_end"], max_events: int = 1, rtol: float = DEFAULTS["rtol"],
                       atol: float = DEFAULTS["atol"]) -> Batch:
        """N runs of :meth:`simulate` in one C call (x0: (nx,) or (N, nx); p: (np,), (N, np) or a mapping;
        d0: None, (nd,) or (N, nd)), each to ``t_end``, ``max_events`` (>= 1) events or a terminal event."""
        check_stop(t_end, max_events, None)
        if max_events is None or int(max_events) < 1:
            raise ValueError(f"max_events = {max_events!r} must be an integer >= 1 (it sizes the event buffers)")
        n, ps, xs, ds, (sp_, sx, sd) = self._starts(x0, p, d0)
        nx, nd, K = self.nx, self.nd, int(max_events)
        ev_t, ev_i = np.full((n, K), np.nan), np.full((n, K), -1, dtype=np.int32)
        xm, xp, dp = np.full((n, K, nx), np.nan), np.full((n, K, nx), np.nan), np.full((n, K, max(nd, 1)), np.nan)
        n_ev, xf, df = np.zeros(n, dtype=np.int64), np.zeros((n, nx)), np.zeros((n, max(nd, 1)))
        mode_f, t_f, st = np.zeros(n, dtype=np.int32), np.zeros(n), np.zeros(n, dtype=np.int32)
        stats, msg = np.zeros((n, 3), dtype=np.int64), ctypes.create_string_buffer(512)
        P = self._ptr
        rc = self.lib.gl_simulate_batch(n, P(ps), sp_, P(xs), sx, P(ds), sd, -1 if mode0 is None else int(mode0),
                                        t0, t_end, K, rtol, atol, P(ev_t), P(ev_i), P(xm), P(xp), P(dp), P(n_ev),
                                        P(xf), P(df), P(mode_f), P(t_f), P(st), P(stats), msg, len(msg))
        self._check(rc, msg, "gl_simulate_batch")
        return Batch(ev_t, ev_i, xm, xp, dp[:, :, :nd], n_ev, xf, df[:, :nd], mode_f, t_f,
                     [BATCH_CODES[int(c)] for c in st], stats)

    def jacobian_restriction(self) -> str | None:
        """Why the variational Jacobian is refused for this model (None: it is available)."""
        rough = [m for m in sorted(self.model.modes) if not smooth_flow(self.model, m)]
        if not rough:
            return None
        return (f"model {self.model.name}: the flow of modes {rough} is not smooth (a Piecewise, Min or Max switches "
                f"it inside the mode without an event), so the variational equations would miss a saltation; "
                f"use finite differences of the return map for its Jacobian")

    def poincare(self, x0, p=None, events: Sequence[str] = (), k: int = 1, d0=None, mode0: int | None = None,
                 t0: float = 0.0, max_interval: float | None = None, t_end: float = DEFAULTS["t_end"],
                 rtol: float = DEFAULTS["rtol"], atol: float = DEFAULTS["atol"], jacobian: bool = False) -> Crossings:
        """The Poincare map of N starts in one C call: the state at the ``k``-th firing of an event named in
        ``events`` (the section), each within ``max_interval`` of the previous event.  ``jacobian``: also
        d(x+, d+)/d(x0, d0) there by the variational equations and the saltation matrices (a
        :class:`ValueError` for a model whose flows are not smooth: :meth:`jacobian_restriction`)."""
        model = self.model
        idx = np.array([model.event_index(e) for e in events], dtype=np.int32)  # KeyError names an unknown event
        if len(idx) == 0:
            raise ValueError(f"events = {list(events)!r}: name at least one event of {[e.name for e in model.events]}")
        if int(k) != k or k < 1:
            raise ValueError(f"k = {k!r} must be an integer >= 1")
        if not np.isfinite(t_end) and max_interval is None:
            raise ValueError("poincare needs a finite t_end or max_interval")
        if max_interval is not None and not max_interval > 0:
            raise ValueError(f"max_interval = {max_interval!r} must be > 0")
        if jacobian and self.jacobian_restriction():
            raise ValueError(self.jacobian_restriction())
        n, ps, xs, ds, (sp_, sx, sd) = self._starts(x0, p, d0)
        nx, nd, nz = self.nx, self.nd, self.nx + self.nd
        t_o, x_o, xm_o = np.full(n, np.nan), np.full((n, nx), np.nan), np.full((n, nx), np.nan)
        d_o, mode_o, st = np.full((n, max(nd, 1)), np.nan), np.zeros(n, dtype=np.int32), np.zeros(n, dtype=np.int32)
        jac = np.full((n, nz, nz), np.nan) if jacobian else None
        jac_m = np.full((n, nz, nz), np.nan) if jacobian else None
        dt = np.full((n, nz), np.nan) if jacobian else None
        stats, msg = np.zeros((n, 3), dtype=np.int64), ctypes.create_string_buffer(512)
        P = self._ptr
        rc = self.lib.gl_poincare_batch(n, P(ps), sp_, P(xs), sx, P(ds), sd, -1 if mode0 is None else int(mode0), t0,
                                        P(idx), len(idx), int(k), -1.0 if max_interval is None else float(max_interval),
                                        t_end, rtol, atol, P(t_o), P(x_o), P(xm_o), P(d_o), P(mode_o), P(st), P(jac),
                                        P(jac_m), P(dt), P(stats), msg, len(msg))
        self._check(rc, msg, "gl_poincare_batch")
        return Crossings(t=t_o, x_plus=x_o, x_minus=xm_o, d_plus=d_o[:, :nd], mode=mode_o,
                         status=[BATCH_CODES[int(c)] for c in st], jacobian=jac, jacobian_minus=jac_m, dt_dz=dt,
                         n_rhs=int(stats[:, 2].sum()), message=msg.value.decode())
