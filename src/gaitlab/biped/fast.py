"""Fast scalar numerics of the biped, generated from :func:`gaitlab.biped.model.build_model`.

The core simulator is generic (a mass-matrix solve per call); gait searches
and Jacobians call the right-hand side millions of times, so this module
lambdifies the same symbolic flow, its Jacobian, the heel-strike indicator,
guard and reset into plain-float functions (``math`` module) and integrates one
step (impact to impact) with scipy's DOP853.  Every right-hand-side call is
counted in :attr:`Biped.n_rhs`.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

from . import dynamics as biped_dynamics
from .model import build_model

PARAM_NAMES = ("m", "mH", "a", "b", "g", "psi")


@cache
def _compiled():
    model = build_model()
    x = sp.Matrix(model.x)
    p = [getattr(biped_dynamics, n) for n in PARAM_NAMES]
    flow = model.flows[0]
    # explicit dx/dt: the mass matrix is diag(I, M(q)); invert the 2x2 block in closed form
    M = flow.mass[2:, 2:]
    det = M[0, 0] * M[1, 1] - M[0, 1] * M[1, 0]
    Minv = sp.Matrix([[M[1, 1], -M[0, 1]], [-M[1, 0], M[0, 0]]]) / det
    f = sp.Matrix([*flow.rhs[:2], *(Minv * flow.rhs[2:, 0])])
    J = f.jacobian(x)
    strike = model.events[model.event_index("heel_strike")]
    reset = sp.Matrix([strike.reset[s] for s in model.x])
    s_expr = biped_dynamics.q1 + biped_dynamics.q2 + 2 * biped_dynamics.psi  # the indicator near the strike (swing foot in front)
    args = (*model.x, *p)
    lam = lambda e: sp.lambdify(args, e, modules="math", cse=True)
    return {
        "f": lam(list(f)),
        "J": lam(J.tolist()),
        "indicator": lam(strike.indicator),
        "guard": lam(strike.guard),
        "s": lam(s_expr),
        "grad_s": lam(list(sp.Matrix([s_expr]).jacobian(x))),
        "reset": lam(list(reset)),
        "dreset": lam(reset.jacobian(x).tolist()),
        "energy": lam(biped_dynamics.energy()),
        "clearance": lam(biped_dynamics.swing_foot_clearance()),
        "hip_height": lam(biped_dynamics.hip_height()),
    }


@dataclass
class StepResult:
    ok: bool
    T: float
    x_minus: np.ndarray
    x_plus: np.ndarray
    t: np.ndarray | None = None
    x: np.ndarray | None = None
    status: str = "ok"


@dataclass
class Biped:
    """Numeric biped at fixed parameters; counts right-hand-side evaluations."""

    m: float
    mH: float
    a: float
    b: float
    g: float
    psi: float
    n_rhs: int = field(default=0, init=False)

    @classmethod
    def from_params(cls, params: dict) -> Biped:
        return cls(**{k: float(params[k]) for k in PARAM_NAMES})

    @classmethod
    def default(cls, **overrides) -> Biped:
        """The model's default parameters (config/biped.yaml), range-checked, with overrides."""
        model = build_model()
        values = dict(zip([q.name for q in model.parameters], model.parameter_vector(overrides)))
        return cls.from_params(values)

    @property
    def p(self) -> tuple[float, ...]:
        return tuple(getattr(self, k) for k in PARAM_NAMES)

    @property
    def l(self) -> float:  # noqa: E743
        return self.a + self.b

    # --- pointwise functions
    def f(self, x) -> np.ndarray:
        self.n_rhs += 1
        return np.array(_compiled()["f"](*x, *self.p))

    def jac(self, x) -> np.ndarray:
        return np.array(_compiled()["J"](*x, *self.p))

    def reset(self, x) -> np.ndarray:
        return np.array(_compiled()["reset"](*x, *self.p))

    def dreset(self, x) -> np.ndarray:
        return np.array(_compiled()["dreset"](*x, *self.p))

    def grad_s(self, x) -> np.ndarray:
        return np.array(_compiled()["grad_s"](*x, *self.p))

    def energy(self, x) -> float:
        return _compiled()["energy"](*x, *self.p)

    def clearance(self, x) -> float:
        return _compiled()["clearance"](*x, *self.p)

    def hip_height(self, x) -> float:
        return _compiled()["hip_height"](*x, *self.p)

    # --- one step
    def step(self, x_plus, t_max: float = 5.0, rtol: float = 1e-12, atol: float = 1e-12,
             dense: bool = False, max_step: float = np.inf) -> StepResult:
        """Integrate from a post-impact state to the next heel strike (or a fall)."""
        c = _compiled()
        p = self.p

        def rhs(_t, x):
            self.n_rhs += 1
            return c["f"](*x, *p)

        def strike(_t, x):
            return c["indicator"](*x, *p)
        strike.terminal, strike.direction = True, -1.0

        def fall(_t, x):
            return c["hip_height"](*x, *p)
        fall.terminal, fall.direction = True, -1.0

        x0 = np.asarray(x_plus, float)
        t0 = 0.0
        ts, xs = [], []
        while True:
            sol = solve_ivp(rhs, (t0, t_max), x0, method="DOP853", rtol=rtol, atol=atol,
                            events=[strike, fall], max_step=max_step)
            if dense:
                ts.append(sol.t); xs.append(sol.y.T)
            if sol.status == 1 and len(sol.t_events[0]):
                te, xe = sol.t_events[0][0], sol.y_events[0][0]
                if c["guard"](*xe, *p) > 0:
                    return StepResult(True, te, xe, self.reset(xe),
                                      *( (np.concatenate(ts), np.vstack(xs)) if dense else (None, None)))
                t0, x0 = te, xe  # legs passing: not an impact, go on
                sol2 = solve_ivp(rhs, (t0, t0 + 1e-6), x0, method="DOP853", rtol=rtol, atol=atol)
                t0, x0 = sol2.t[-1], sol2.y[:, -1]
                continue
            status = "fall" if sol.status == 1 else "no_strike"
            xe = sol.y[:, -1]
            return StepResult(False, sol.t[-1], xe, xe,
                              *((np.concatenate(ts), np.vstack(xs)) if dense else (None, None)), status=status)

    def walk(self, x0, n_steps: int, **kw) -> list[StepResult]:
        """``n_steps`` consecutive steps from ``x0`` (stops at a fall)."""
        out, x = [], np.asarray(x0, float)
        for _ in range(n_steps):
            r = self.step(x, **kw)
            out.append(r)
            if not r.ok:
                break
            x = r.x_plus
        return out
