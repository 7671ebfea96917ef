"""The rod's period-one fixed point in closed form, Eqs. (13)-(22), composed from the steps of
:mod:`gaitlab.rod.derivation` (the notebook shows the same steps one at a time).

Nothing here is typed in from the paper: each step solves the conditions of
Sec. IV with the impact map of :mod:`gaitlab.rod.model`.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from ..core import cache
from . import derivation as rod_derivation
from . import model as rod_model
from .derivation import dtheta_k, xdot_k, ydot_k
from .model import l


@dataclass(frozen=True)
class ClosedForm:
    """Closed-form fixed point and derived quantities (sympy expressions)."""

    theta: sp.Expr  # (19)
    dtheta: sp.Expr  # (20)
    Ldot: sp.Expr  # (21)
    dx: sp.Expr  # horizontal speed, l*dtheta (14)
    dy: sp.Expr  # vertical speed after collision (16)-(17)
    flight_time: sp.Expr  # (9)
    step_x: sp.Expr  # (8)
    mean_speed: sp.Expr  # (22)


def post_collision_velocity(theta_c, dtheta_c, Ldot_c) -> sp.Matrix:
    """Centre-of-mass velocity after a collision, from the paper's state [theta, dtheta, Ldot]."""
    return Ldot_c * rod_model.axis(theta_c) + l * dtheta_c * rod_model.across(theta_c)


@lru_cache(maxsize=1)
def derive() -> ClosedForm:
    """The closed form, from the disk cache of derivations when gaitlab's sources are unchanged
    (every rod job of the pipeline needs it; deriving costs a few seconds)."""
    label = f"{__name__}.derive"
    return cache.cached(label, cache.source_key(label, __name__), _derive)


def _derive() -> ClosedForm:
    """(13) -> (14) -> (5)-(9) -> (11) -> (15)-(17) -> (18) -> (19)-(22)."""
    imp = rod_model.impact_map(-1)
    speed_condition, spin_condition = rod_derivation.invariance_conditions(imp)  # (13)
    vx_minus = rod_derivation.speed_for_unchanged_spin(spin_condition)
    (phi_f,) = rod_derivation.vertical_postures(rod_derivation.posture_condition(speed_condition, vx_minus))  # (14)
    # (14), second half, with (10) and (12): xdot+_k = l thetadot+_k
    hinge = {xdot_k: vx_minus.subs(rod_derivation.phi, phi_f).subs(rod_derivation.dtheta_minus, dtheta_k)}
    position = rod_derivation.flight_position(xdot_k, ydot_k)  # (5)
    x_f = rod_derivation.landing_position(rod_derivation.trajectory(position))  # (6)-(8)
    t_f = rod_derivation.flight_time(position, x_f)  # (9)
    _, ydot_next, _ = rod_derivation.velocities_before_next(xdot_k, ydot_k, dtheta_k, t_f)  # (10)-(12)
    ydot_f = rod_derivation.vertical_speed(rod_derivation.restitution_at_vertical(imp), ydot_next)  # (15), (17)
    at_f = {ydot_k: ydot_f}
    w_f = rod_derivation.solve_spin(rod_derivation.half_turn_condition(dtheta_k, t_f).subs(at_f).subs(hinge))  # (18)->(20)

    def at_fixed_point(expr):
        return sp.simplify(expr.subs(at_f).subs(hinge).subs(dtheta_k, w_f))

    return ClosedForm(
        theta=phi_f - rod_model.gamma, dtheta=w_f, Ldot=at_fixed_point(rod_derivation.axial_speed_at_vertical()),
        dx=at_fixed_point(xdot_k), dy=at_fixed_point(ydot_k), flight_time=at_fixed_point(t_f),
        step_x=at_fixed_point(x_f), mean_speed=at_fixed_point(rod_derivation.mean_speed(x_f, t_f)),
    )


def evaluate(expr: sp.Expr, params: dict[str, float]) -> float:
    """Evaluate a closed-form expression at numeric parameters (names of the model)."""
    subs = {rod_model.M: params["M"], rod_model.I: params["I"], rod_model.L: params["L"], rod_model.e: params["e"],
            rod_model.gamma: params["gamma"], rod_model.g: params["g"]}
    return float(sp.N(expr.subs(subs), 17))


def fixed_point(params: dict[str, float]) -> tuple[float, float, float]:
    """[theta_f, dtheta_f, Ldot_f] at numeric parameters."""
    cf = derive()
    return evaluate(cf.theta, params), evaluate(cf.dtheta, params), evaluate(cf.Ldot, params)


def full_state(theta_c: float, dtheta_c: float, Ldot_c: float, params: dict[str, float]) -> list[float]:
    """Full state [x, y, theta, dx, dy, dtheta] just after a collision of end A at the origin.

    The contact end is placed at the model's contact clearance above the slope,
    as a reset would leave it.
    """
    import math

    gam, half = params["gamma"], params["L"] / 2
    phi = theta_c + gam
    clearance = float(rod_model.CONTACT_CLEARANCE)
    cx = half * math.sin(phi) + clearance * math.sin(gam)
    cy = half * math.cos(phi) + clearance * math.cos(gam)
    vx = Ldot_c * math.sin(phi) + half * dtheta_c * math.cos(phi)
    vy = Ldot_c * math.cos(phi) - half * dtheta_c * math.sin(phi)
    return [cx, cy, theta_c, vx, vy, dtheta_c]
