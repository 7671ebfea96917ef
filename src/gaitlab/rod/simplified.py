"""The appendix's approximate map (33)-(38), the simplified Jacobian (27)-(29)
and its stability conditions (30)-(32), derived with sympy."""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from . import model as rod_model
from .fixed_point import derive
from .model import I, M, g, gamma, l

theta_k, theta_k1, w_k = sp.symbols("theta_k theta_k1 omega_k", real=True)


def approximate_next_dtheta() -> sp.Expr:
    """(38): dtheta+_{k+1} from (3) with the flight (33), (36)-(37) and the
    post-collision velocities as the appendix prints them, (34)-(35)."""
    t_next = (theta_k1 - theta_k + sp.pi) / w_k  # (33)
    xdot = l * w_k * sp.cos(theta_k + gamma)  # (34), (36)
    ydot = -l * w_k * sp.sin(theta_k + gamma) - g * t_next  # (35), (37)
    # (3) at the next collision, with theta+_{k+1} = theta-_{k+1} - pi
    return (M * l * (xdot * sp.cos(theta_k1 + gamma) - ydot * sp.sin(theta_k1 + gamma)) + I * w_k) / (M * l**2 + I)


@lru_cache(maxsize=1)
def partials_at_fixed_point() -> dict[str, sp.Expr]:
    """Partial derivatives of (38) at the fixed point theta_k = theta_k1 = -gamma.

    d(dtheta_{k+1})/d(theta_k)  = F_th_k  + F_th_k1 * A          -> (27) needs F_th_k = 0
    d(dtheta_{k+1})/d(dtheta_k) = F_w     + F_th_k1 * B          -> (28) needs F_w = 1
    with a_f = F_th_k1.
    """
    F = approximate_next_dtheta()
    at = {theta_k: -gamma, theta_k1: -gamma, w_k: derive().dtheta}
    return {name: sp.simplify(F.diff(var).subs(at)) for name, var in (("F_theta_k", theta_k), ("a_f", theta_k1),
                                                                      ("F_omega", w_k))}


def stability_region_conditions():
    """Jury's conditions for J = [[A, B], [a A, a B + 1]] (29), as sympy relations.

    A 2x2 real matrix has both eigenvalues inside the unit circle iff
    |det| < 1, 1 - tr + det > 0 and 1 + tr + det > 0.
    """
    A, B, a = sp.symbols("A B a", real=True)
    J = sp.Matrix([[A, B], [a * A, a * B + 1]])
    tr, det = sp.simplify(J.trace()), sp.simplify(J.det())
    return (A, B, a), {"|det| < 1": sp.Abs(det) < 1, "1 - tr + det > 0": sp.simplify(1 - tr + det) > 0,
                       "1 + tr + det > 0": sp.simplify(1 + tr + det) > 0}, (tr, det)


def printed_velocity_error() -> sp.Matrix:
    """Exact post-collision velocity (impact map) minus (34)-(35), at an end-A collision."""
    imp = rod_model.impact_map(-1)
    exact = sp.Matrix([imp[rod_model.dx], imp[rod_model.dy]])
    w_plus = imp[rod_model.dtheta]
    printed = sp.Matrix([l * w_plus * sp.cos(rod_model.theta + gamma), -l * w_plus * sp.sin(rod_model.theta + gamma)])
    return sp.simplify(exact - printed)
