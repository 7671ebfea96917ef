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

from ..core.simulate import Simulator
from . import model as rm
from .fixed_point import Ldot_p, dtheta_p, full_state, post_collision_velocity, tau, theta_p
from .model import gamma, l


@dataclass
class StepResult:
    x_next: np.ndarray  # [theta+, dtheta+, Ldot+] after the next collision
    flight_time: float
    end: str  # "impact_A" (same edge) or "impact_B" (opposite edge)
    n_rhs: int


class SimulatedMap:
    """f(x+_k) by simulating the full hybrid rod from a collision of end A."""

    def __init__(self, params: dict[str, float], rtol: float = 1e-12, atol: float = 1e-13):
        self.model = rm.build_model()
        self.sim = Simulator(self.model)
        self.params = dict(params)
        self.p = self.model.parameter_vector(self.params)
        self.rtol, self.atol = rtol, atol
        self.n_rhs = 0
        self._out = [o.name for o in self.model.outputs]

    def step(self, xk) -> StepResult:
        state = full_state(*xk, self.params)
        traj = self.sim.simulate(state, self.p, max_events=1, max_interval=20.0, rtol=self.rtol, atol=self.atol)
        self.n_rhs += traj.n_rhs
        if not traj.events or traj.events[0].name == "fall":
            raise RuntimeError(f"no collision after x+ = {list(xk)}: status {traj.status}")
        ev = traj.events[0]
        out = dict(zip(self._out, self.sim.num.outputs(ev.t, ev.x_plus, ev.d_plus, self.p)))
        x_next = np.array([out["theta_contact"], ev.x_plus[5], out["Ldot"]])
        return StepResult(x_next, ev.t, ev.name, traj.n_rhs)

    def __call__(self, xk) -> np.ndarray:
        return self.step(xk).x_next

    def jacobian_fd(self, xk, rel_step: float = 1e-6) -> np.ndarray:
        """Central finite differences of f at xk, step rel_step * max(|x_i|, scale_i)."""
        xk = np.asarray(xk, dtype=float)
        scale = np.array([1.0, max(abs(xk[1]), 1.0), max(abs(xk[2]), 1e-2)])
        J = np.zeros((3, 3))
        for j in range(3):
            h = rel_step * scale[j]
            dxv = np.zeros(3)
            dxv[j] = h
            J[:, j] = (self(xk + dxv) - self(xk - dxv)) / (2 * h)
        return J

    def newton(self, x0, tol: float = 1e-12, max_iter: int = 30) -> tuple[np.ndarray, int]:
        """Fixed point of the simulated map by Newton with a finite-difference Jacobian."""
        xk = np.asarray(x0, dtype=float)
        for it in range(1, max_iter + 1):
            r = self(xk) - xk
            if np.max(np.abs(r)) < tol:
                return xk, it - 1
            J = self.jacobian_fd(xk) - np.eye(3)
            xk = xk - np.linalg.solve(J, r)
        r = self(xk) - xk
        if np.max(np.abs(r)) >= tol * 100:
            raise RuntimeError(f"Newton on the rod's return map did not converge: residual {np.max(np.abs(r)):.3e}")
        return xk, max_iter


@lru_cache(maxsize=1)
def symbolic_map():
    """The map f in closed form, for a strike of the opposite end (end B).

    Returns (F, h, T): F(x_k, T) the next state [theta, dtheta, Ldot] when end B
    strikes at time T after the collision; h(x_k, T) the height of end B, whose
    zero defines T.
    """
    v = post_collision_velocity(theta_p, dtheta_p, Ldot_p)
    centre0 = l * rm.axis(theta_p)  # contact end at the origin
    x_t = centre0[0] + v[0] * tau
    y_t = centre0[1] + v[1] * tau - rm.g * tau**2 / 2
    th_t = theta_p + dtheta_p * tau
    pre = {rm.x: x_t, rm.y: y_t, rm.theta: th_t, rm.dx: v[0], rm.dy: v[1] - rm.g * tau, rm.dtheta: dtheta_p}
    h = rm.height(rm.end_position(+1)).subs(pre)
    post = rm.impact_map(+1)
    vx_n, vy_n, w_n = (post[s].subs(pre) for s in (rm.dx, rm.dy, rm.dtheta))
    theta_next = th_t - sp.pi  # paper's angle: axis from end B to the centre
    Ldot_next = rm.axial_velocity(theta_next, vx_n, vy_n)
    F = sp.Matrix([theta_next, w_n, Ldot_next])
    return F, h


@lru_cache(maxsize=1)
def _jacobian_functions():
    F, h = symbolic_map()
    X = sp.Matrix([theta_p, dtheta_p, Ldot_p])
    # dF/dx = F_x + F_T dT/dx,   dT/dx = -h_x / h_T   (implicit function theorem)
    J = F.jacobian(X) - F.diff(tau) * (h.diff(tau) ** -1) * sp.Matrix([h]).jacobian(X)
    args = (theta_p, dtheta_p, Ldot_p, tau, rm.M, rm.I, rm.L, rm.e, gamma, rm.g)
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
