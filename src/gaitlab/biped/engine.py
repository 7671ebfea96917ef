"""The biped's sweep engine: many steps of the compiled model, with no per-step Python.

Every robustness sweep (bifurcation, basin, pushes) walks the generated C of the
FMUs through :class:`gaitlab.fmi.capi.CModel`.  :func:`walk` is the ONE place that
reads the engine's result (the shared :class:`~gaitlab.core.simulate.Trajectory`
of both engines).  ``tests/test_robust_engine.py``
cross-checks it against the Python reference (:class:`gaitlab.biped.fast.Biped`).

The return map on the post-impact section (coordinates y = (q1, dq1, dq2), as in
:mod:`.returnmap`) is THE return map of every model, :class:`gaitlab.core.section.ReturnMap`,
on the compiled engine: :class:`ReturnMap` only fixes the biped's section and the sweeps'
tolerance.  Its Jacobian is the C engine's variational equations with the saltation
matrix at the heel strike (``tests/test_capi_batch.py`` checks it against central
differences of the Python reference); with a step ``h`` it is central differences with
Richardson extrapolation instead (:mod:`gaitlab.core.fd`).  Period-n orbits come from the
shared Newton (:func:`gaitlab.core.solve.fixed_point`) with that Jacobian.
"""
from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache

import numpy as np

from ..core import fd, solve
from ..core import section
from ..core.engine import engine as get_engine
from .model import MAX_STEP_TIME, build_model
from .returnmap import E_EMBED, R_READ, embed, read

#: integrator tolerances of the sweeps (the Python reference uses 1e-12; see the engine test)
RTOL = ATOL = 1e-10


@cache
def model():
    """The biped's HybridModel, loaded once per process (build_model() unpickles it at every call)."""
    return build_model()


@cache
def _engine():
    m = model()  # the engine cache's CModel: the one the ReturnMap runs on too
    return get_engine(m, "c"), [e.name for e in m.events], [p.name for p in m.parameters]


def parameter_names() -> list[str]:
    return _engine()[2]


@dataclass
class Walk:
    """``n`` heel strikes: step periods T[k], post-impact states x_plus[k]; how the walk ended."""

    T: np.ndarray
    x_plus: np.ndarray
    outcome: str  # "walking" (all requested steps made), "fall" (hip on the slope) or "stall" (no strike in 5 s)


def parameters(psi: float, **overrides: float) -> np.ndarray:
    """The model's parameter vector (config defaults, range-checked) at slope ``psi`` (rad)."""
    return model().parameter_vector({"psi": float(psi), **overrides})


def walk(p: np.ndarray | Mapping[str, float], x0, n_steps: int, rtol: float = RTOL, atol: float = ATOL) -> Walk:
    """Up to ``n_steps`` heel strikes from the post-impact state ``x0`` (the single engine adapter)."""
    cm, events, _ = _engine()
    n_steps = int(n_steps)
    if n_steps < 1:
        raise ValueError(f"n_steps = {n_steps}: must be >= 1")
    r = cm.simulate(np.asarray(x0, float), p, t_end=(n_steps + 1) * MAX_STEP_TIME + 1.0,
                    max_events=n_steps + 1, rtol=rtol, atol=atol)
    names = [e.name for e in r.events]
    strikes = [k for k, nm in enumerate(names) if nm == "heel_strike"][:n_steps]
    t = np.concatenate([[0.0], r.event_times()[strikes]])
    outcome = "walking" if len(strikes) == n_steps else next(
        (nm for nm in names if nm in ("fall", "stall")), "stall")
    return Walk(np.diff(t), r.event_states("x_plus")[strikes], outcome)


def heel_strike_section(psi: float) -> section.Section:
    """The post-impact section y = (q1, dq1, dq2) with its exact (linear) embedding and read-out Jacobians."""
    nd = len(model().discretes)

    def start(y, _p):
        return embed(y, psi), None, None

    def read_out(ev, _p):
        return read(ev.x_plus)
    return section.Section(
        events=("heel_strike",), coords=("q1", "dq1", "dq2"), embed=start, read=read_out,
        max_interval=MAX_STEP_TIME,  # the stall event's own horizon: no strike within it is no return
        embed_jacobian=lambda _y, _p: np.vstack([E_EMBED, np.zeros((nd, 3))]),  # d0: start values, not y's
        read_jacobian=lambda _ev, _p: np.hstack([R_READ, np.zeros((3, nd))]))


class ReturnMap(section.ReturnMap):
    """The compiled impact-to-impact map P(y) at parameters ``p`` (parameter-vector order of the model)."""

    def __init__(self, p, rtol: float = RTOL):
        p = np.asarray(p, float)
        self.rtol = float(rtol)
        self.psi = float(p[parameter_names().index("psi")])
        super().__init__(model(), heel_strike_section(self.psi), p, engine="c", rtol=self.rtol, atol=self.rtol)

    def __call__(self, y, n: int = 1) -> np.ndarray:
        """P^n(y) in one walk of n strikes; a RuntimeError if the walker does not make them."""
        w = walk(self.p, embed(y, self.psi), n, rtol=self.rtol, atol=self.rtol)
        if w.outcome != "walking":
            raise RuntimeError(f"no {n} steps from y = {list(map(float, y))}: {w.outcome}")
        return read(w.x_plus[-1])

    def jacobian(self, y, n: int = 1, h: float | None = None) -> np.ndarray:
        """D(P^n) by the variational equations (``h`` None), or by central differences at h and h/2,
        Richardson-extrapolated (truncation O(h^4); the cross-check)."""
        if h is None:
            return self.jacobian_variational(y, n)
        return fd.richardson(lambda v: self(v, n), y, h)

    def orbit(self, y0, n: int = 1, tol: float = 1e-11, max_iter: int = 25) -> tuple[np.ndarray, float]:
        """The shared fixed-point Newton on P^n(y) - y; returns (y, residual): callers judge the residual."""
        res = solve.fixed_point(lambda v: self(v, n), y0, tol, max_iter, raise_on_failure=False,
                                what=f"the period-{n} orbit Newton")
        return res.x, res.residual


def multipliers(J) -> np.ndarray:
    """Eigenvalues sorted by modulus then real part (as :func:`gaitlab.biped.returnmap.multipliers`)."""
    ev = np.linalg.eigvals(J)
    return ev[np.lexsort((ev.imag, ev.real, np.abs(ev)))]
