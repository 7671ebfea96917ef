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

The shared library is built once per model definition into ``build/fmi/lib``
(its file name carries a hash of the generated and shared C sources).
"""
from __future__ import annotations

import ctypes
import hashlib
from pathlib import Path
from collections.abc import Mapping, Sequence

import numpy as np

from ..core.hybrid import HybridModel
from ..core.simulate import DEFAULTS, EventRecord, Trajectory, check_stop, start_discretes
from ..core.status import Status, status
from .build import C_DIR, SHARED, build_library
from .codegen import generate_header, generate_source

_dbl = np.ctypeslib.ndpointer(dtype=np.float64, flags="C_CONTIGUOUS")
_int = np.ctypeslib.ndpointer(dtype=np.int32, flags="C_CONTIGUOUS")

#: events recorded per gl_simulate call when the caller sets no max_events (the run
#: continues from the last state in further calls, so this bounds memory, not the run)
CHUNK = 4096


def library_path(model: HybridModel, root: Path = Path("build/fmi/lib"), sanitize: bool = False) -> Path:
    h = hashlib.sha1((generate_header(model) + generate_source(model)).encode())
    for name in SHARED:
        h.update((C_DIR / name).read_bytes())
    return root / f"libgl_{model.name}_{h.hexdigest()[:12]}{'_asan' if sanitize else ''}.so"


class CModel:
    """The compiled engine of one model; :meth:`simulate` mirrors the Python reference's."""

    engine = "c"

    def __init__(self, model: HybridModel, lib: Path | None = None):
        self.model = model
        path = Path(lib) if lib is not None else library_path(model)
        if not path.exists():
            build_library(model, path)
        self.lib = ctypes.CDLL(str(path.resolve()))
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
