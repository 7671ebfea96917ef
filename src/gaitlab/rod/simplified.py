"""The appendix's approximate map (33)-(38), the simplified Jacobian (27)-(29)
and its stability conditions (30)-(32), composed from the steps of :mod:`.derivation`."""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from . import derivation as rod_derivation
from . import model as rod_model
from .derivation import dtheta_k, theta_k, theta_k1
from .fixed_point import derive


def approximate_next_dtheta() -> sp.Expr:
    """(38): dtheta+_{k+1} from (3) with the flight (33), (36)-(37) and the
    post-collision velocities as the appendix prints them, (34)-(35)."""
    vx, vy = rod_derivation.printed_post_velocity()  # (34)-(35)
    vx_minus, vy_minus, _ = rod_derivation.velocities_before_next(vx, vy, dtheta_k,
                                                                  rod_derivation.next_collision_time())  # (33), (36)-(37)
    return rod_derivation.next_spin(rod_model.impact_map(-1), vx_minus, vy_minus)


@lru_cache(maxsize=1)
def partials_at_fixed_point() -> dict[str, sp.Expr]:
    """Partial derivatives of (38) at the fixed point theta_k = theta_k1 = -gamma.

    d(dtheta_{k+1})/d(theta_k)  = F_th_k  + F_th_k1 * A          -> (27) needs F_th_k = 0
    d(dtheta_{k+1})/d(dtheta_k) = F_w     + F_th_k1 * B          -> (28) needs F_w = 1
    with a_f = F_th_k1.
    """
    parts = rod_derivation.partials(approximate_next_dtheta(), rod_derivation.fixed_point_of_map(derive().dtheta))
    return {"F_theta_k": parts[theta_k], "a_f": parts[theta_k1], "F_omega": parts[dtheta_k]}


def stability_region_conditions():
    """Jury's conditions for J = [[A, B], [a A, a B + 1]] (29), as sympy relations."""
    A, B, a = sp.symbols("A B a_f", real=True)
    J = rod_derivation.reduced_jacobian(A, B, a)
    names = ("|det| < 1", "1 - tr + det > 0", "1 + tr + det > 0")
    return (A, B, a), dict(zip(names, rod_derivation.jury_conditions(J))), (J.trace(), sp.simplify(J.det()))


def printed_velocity_error() -> sp.Matrix:
    """Exact post-collision velocity (impact map) minus (34)-(35), at an end-A collision."""
    imp = rod_model.impact_map(-1)
    exact = sp.Matrix([imp[rod_model.dx], imp[rod_model.dy]])
    printed = sp.Matrix(rod_derivation.printed_post_velocity())
    printed = printed.subs({theta_k: rod_model.theta, dtheta_k: imp[rod_model.dtheta]}, simultaneous=True)
    return sp.simplify(exact - printed)
