"""ctypes access to the generated C model and solver (``gl_simulate``), for fast sweeps.

    sim = CModel(get_model("rod"))
    res = sim.simulate(x0, p, t_end=3.0, max_events=20)   # res.t, res.x_plus, ...

The shared library is built once per model definition into ``build/fmi/lib``
(its file name carries a hash of the generated and shared C sources).
"""
from __future__ import annotations

import ctypes as C
import hashlib
from dataclasses import dataclass
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from ..core.hybrid import HybridModel
from .build import C_DIR, SHARED, build_library
from .codegen import generate_header, generate_source

STATUS = {0: "ok", 1: "max_events", 2: "terminal"}
_dbl = np.ctypeslib.ndpointer(dtype=np.float64, flags="C_CONTIGUOUS")
_int = np.ctypeslib.ndpointer(dtype=np.int32, flags="C_CONTIGUOUS")


@dataclass
class CResult:
    t: np.ndarray
    index: np.ndarray
    x_minus: np.ndarray
    x_plus: np.ndarray
    d_plus: np.ndarray
    x_final: np.ndarray
    d_final: np.ndarray
    mode_final: int
    t_final: float
    status: str
    steps: int
    rejected: int
    n_rhs: int


def library_path(model: HybridModel, root: Path = Path("build/fmi/lib"), sanitize: bool = False) -> Path:
    h = hashlib.sha1((generate_header(model) + generate_source(model)).encode())
    for name in SHARED:
        h.update((C_DIR / name).read_bytes())
    return root / f"libgl_{model.name}_{h.hexdigest()[:12]}{'_asan' if sanitize else ''}.so"


class CModel:
    def __init__(self, model: HybridModel, lib: Path | None = None):
        self.model = model
        path = Path(lib) if lib is not None else library_path(model)
        if not path.exists():
            build_library(model, path)
        self.lib = C.CDLL(str(path.resolve()))
        f = self.lib.gl_simulate
        f.restype = C.c_long
        f.argtypes = [_dbl, _dbl, C.c_void_p, C.c_int, C.c_double, C.c_double, C.c_long, C.c_double, C.c_double,
                      _dbl, _int, _dbl, _dbl, _dbl, _dbl, _dbl, C.POINTER(C.c_int), C.POINTER(C.c_double),
                      np.ctypeslib.ndpointer(dtype=np.int64), C.POINTER(C.c_int), C.c_char_p, C.c_size_t]
        self.nx, self.nd = len(model.states), len(model.discretes)

    def simulate(self, x0: Sequence[float], p: Sequence[float] | Mapping[str, float] | None = None,
                 d0: Sequence[float] | None = None, mode0: int | None = None, t0: float = 0.0,
                 t_end: float = 1.0, max_events: int = 1000, rtol: float = 1e-10, atol: float = 1e-10) -> CResult:
        if p is None or isinstance(p, Mapping):
            p = self.model.parameter_vector(p)
        nx, nd, n = self.nx, max(self.nd, 1), max(int(max_events), 0)
        p = np.ascontiguousarray(p, dtype=float)
        x0 = np.ascontiguousarray(x0, dtype=float)
        if x0.shape != (nx,):
            raise ValueError(f"x0 has shape {x0.shape}; model {self.model.name} has {nx} states")
        d0a = None if d0 is None else np.ascontiguousarray(d0, dtype=float)
        ev_t, ev_i = np.zeros(max(n, 1)), np.zeros(max(n, 1), dtype=np.int32)
        xm, xp, dp = np.zeros(max(n, 1) * nx), np.zeros(max(n, 1) * nx), np.zeros(max(n, 1) * nd)
        xf, df = np.zeros(nx), np.zeros(nd)
        mode_f, t_f, status = C.c_int(), C.c_double(), C.c_int()
        stats = np.zeros(3, dtype=np.int64)
        msg = C.create_string_buffer(512)
        k = self.lib.gl_simulate(p, x0, None if d0a is None else d0a.ctypes.data, -1 if mode0 is None else int(mode0),
                                 t0, t_end, n, rtol, atol, ev_t, ev_i, xm, xp, dp, xf, df, C.byref(mode_f),
                                 C.byref(t_f), stats, C.byref(status), msg, len(msg))
        if k == -2:
            raise ValueError(msg.value.decode())
        if k < 0:
            raise RuntimeError(f"gl_simulate failed: {msg.value.decode()}")
        m = min(k, n)
        return CResult(ev_t[:m], ev_i[:m], xm[:m * nx].reshape(m, nx), xp[:m * nx].reshape(m, nx),
                       dp[:m * nd].reshape(m, nd)[:, :self.nd], xf, df[:self.nd], mode_f.value, t_f.value,
                       STATUS[status.value], int(stats[0]), int(stats[1]), int(stats[2]))
