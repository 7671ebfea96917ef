"""The rod's collision-to-collision return map f, Eq. (23), two ways.

* :class:`SimulatedMap` runs the full hybrid model (either end may strike)
  with the reference simulator and reads the paper's state
  x+ = [theta+, dtheta+, Ldot+] after the next collision.
* :func:`symbolic_jacobian` differentiates the same map in closed form: the
  flight is ballistic, so the next state is an explicit function of x+_k and
  of the collision time, which is defined implicitly by the striking end's
  height; the implicit-function theorem gives dt/dx.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import sympy as sp

from ..core import solve
from ..core.engine import engine
from ..core.section import ReturnMap, Section
from . import model as rod_model
from .derivation import Ldot_k, dtheta_k, t, theta_k
from .fixed_point import full_state, post_collision_velocity
from .model import gamma, l


@dataclass
class StepResult:
    x_next: np.ndarray  # [theta+, dtheta+, Ldot+] after the next collision
    flight_time: float
    end: str  # "impact_A" (same edge) or "impact_B" (opposite edge)
    n_rhs: int


#: one model for every map (its lambdified functions are the expensive part)
_model = lru_cache(maxsize=1)(rod_model.build_model)


def section(params: dict[str, float]) -> Section:
    """The rod's section: just after a collision of end A at the origin, y = x+ = [theta+, dtheta+, Ldot+];
    the next collision of either end closes the return (read in the paper's frame of the striking end)."""
    model = _model()
    num = engine(model, "python").num  # the read-out is a function of the state, whichever engine ran
    names = [o.name for o in model.outputs]
    params = dict(params)

    def embed(y, _p):
        return full_state(*y, params), None, None

    def read(ev, p):
        out = dict(zip(names, num.outputs(ev.t, ev.x_plus, ev.d_plus, p)))
        return np.array([out["theta_contact"], ev.x_plus[5], out["Ldot"]])
    return Section(events=("impact_A", "impact_B"), coords=("theta+", "dtheta+", "Ldot+"), embed=embed, read=read,
                   max_interval=20.0)


class SimulatedMap:
    """f(x+_k) by simulating the full hybrid rod from a collision of end A (``engine``: "python" or "c")."""

    def __init__(self, params: dict[str, float], rtol: float = 1e-12, atol: float = 1e-13, engine: str = "python"):
        self.model = _model()
        self.params = dict(params)
        self.p = self.model.parameter_vector(self.params)
        self.map = ReturnMap(self.model, section(self.params), self.p, engine, rtol=rtol, atol=atol)

    @property
    def n_rhs(self) -> int:
        return self.map.n_rhs

    def step(self, xk) -> StepResult:
        x_next, ev, traj = self.map.step(xk)
        return StepResult(x_next, ev.t, ev.name, traj.n_rhs)

    def __call__(self, xk) -> np.ndarray:
        return self.step(xk).x_next

    def jacobian_fd(self, xk, rel_step: float = 1e-6) -> np.ndarray:
        """Central finite differences of f at xk, step rel_step * max(|x_i|, scale_i)."""
        xk = np.asarray(xk, dtype=float)
        scale = np.array([1.0, max(abs(xk[1]), 1.0), max(abs(xk[2]), 1e-2)])
        return self.map.jacobian(xk, rel_step * scale)

    def newton(self, x0, tol: float = 1e-12, max_iter: int = 30) -> tuple[np.ndarray, int]:
        """Fixed point of the simulated map by Newton (full steps) with the central-difference
        Jacobian; raises :class:`~gaitlab.core.solve.NotConverged` above ``tol``."""
        res = solve.fixed_point(self, x0, tol, max_iter, jacobian=self.jacobian_fd, line_search=False,
                                what="Newton on the rod's return map")
        return res.x, res.iterations


@lru_cache(maxsize=1)
def symbolic_map():
    """The map f in closed form, for a strike of the opposite end (end B).

    Returns (F, h, T): F(x_k, T) the next state [theta, dtheta, Ldot] when end B
    strikes at time T after the collision; h(x_k, T) the height of end B, whose
    zero defines T.
    """
    v = post_collision_velocity(theta_k, dtheta_k, Ldot_k)
    centre0 = l * rod_model.axis(theta_k)  # contact end at the origin
    x_t = centre0[0] + v[0] * t
    y_t = centre0[1] + v[1] * t - rod_model.g * t**2 / 2
    th_t = theta_k + dtheta_k * t
    pre = {rod_model.x: x_t, rod_model.y: y_t, rod_model.theta: th_t, rod_model.dx: v[0], rod_model.dy: v[1] - rod_model.g * t, rod_model.dtheta: dtheta_k}
    h = rod_model.height(rod_model.end_position(+1)).subs(pre)
    post = rod_model.impact_map(+1)
    vx_n, vy_n, w_n = (post[s].subs(pre) for s in (rod_model.dx, rod_model.dy, rod_model.dtheta))
    theta_next = th_t - sp.pi  # paper's angle: axis from end B to the centre
    Ldot_next = rod_model.axial_velocity(theta_next, vx_n, vy_n)
    F = sp.Matrix([theta_next, w_n, Ldot_next])
    return F, h


@lru_cache(maxsize=1)
def _jacobian_functions():
    F, h = symbolic_map()
    X = sp.Matrix([theta_k, dtheta_k, Ldot_k])
    # dF/dx = F_x + F_T dT/dx,   dT/dx = -h_x / h_T   (implicit function theorem)
    J = F.jacobian(X) - F.diff(t) * (h.diff(t) ** -1) * sp.Matrix([h]).jacobian(X)
    args = (theta_k, dtheta_k, Ldot_k, t, rod_model.M, rod_model.I, rod_model.L, rod_model.e, gamma, rod_model.g)
    return (sp.lambdify(args, J, "numpy", cse=True), sp.lambdify(args, h, "numpy", cse=True),
            sp.lambdify(args, F, "numpy", cse=True))


def symbolic_jacobian(xk, flight_time: float, params: dict[str, float]) -> np.ndarray:
    """J_f from the symbolic derivative, at xk with its (simulated) flight time."""
    jac, _, _ = _jacobian_functions()
    return np.asarray(jac(*xk, flight_time, *(params[k] for k in ("M", "I", "L", "e", "gamma", "g"))), dtype=float)


def symbolic_step(xk, flight_time: float, params: dict[str, float]) -> tuple[np.ndarray, float]:
    """(F(xk, T), h(xk, T)): the closed-form next state, and end B's height (0 at the strike)."""
    _, hf, Ff = _jacobian_functions()
    args = (*xk, flight_time, *(params[k] for k in ("M", "I", "L", "e", "gamma", "g")))
    return np.asarray(Ff(*args), dtype=float).reshape(-1), float(hf(*args))
