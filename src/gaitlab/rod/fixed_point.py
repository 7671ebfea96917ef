"""The rod's period-one fixed point in closed form, Eqs. (13)-(22), derived by sympy.

Nothing here is typed in from the paper: each step solves the conditions of
Sec. IV with the impact map of :mod:`gaitlab.rod.model`.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from . import model as rod_model
from .model import e, g, gamma, l

# the state just after collision k, in the contact frame of the paper
theta_p, dtheta_p, Ldot_p = sp.symbols("theta_p dtheta_p Ldot_p", real=True)
tau = sp.Symbol("tau", positive=True)  # time since the collision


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
    steps: dict  # intermediate results, for the notebook


def post_collision_velocity(theta_c, dtheta_c, Ldot_c) -> sp.Matrix:
    """Centre-of-mass velocity after a collision, from the paper's state [theta, dtheta, Ldot]."""
    return Ldot_c * rod_model.axis(theta_c) + l * dtheta_c * rod_model.across(theta_c)


@lru_cache(maxsize=1)
def derive() -> ClosedForm:
    steps = {}
    phi = sp.Symbol("phi", real=True)  # theta + gamma at the collision
    vx_m, vy_m, w_m = sp.symbols("vx_m vy_m w_m", real=True)
    # (13): horizontal and angular velocity unchanged by the collision of end A
    imp = rod_model.impact_map(-1)
    sub = {rod_model.theta: phi - gamma, rod_model.dx: vx_m, rod_model.dy: vy_m, rod_model.dtheta: w_m}
    dx_plus, dtheta_plus = imp[rod_model.dx].subs(sub), imp[rod_model.dtheta].subs(sub)
    cond_w = sp.solve(sp.Eq(dtheta_plus, w_m), vx_m)  # gives vx- in terms of vy-, phi
    steps["(13) dtheta+ = dtheta-  =>  dx-"] = cond_w
    cond_x = sp.simplify((dx_plus - vx_m).subs(vx_m, cond_w[0]))
    steps["(13) dx+ = dx-  =>  0"] = sp.factor(cond_x)
    # cond_x vanishes only if sin(phi) = 0 (e > 0, vy- != 0): the posture is vertical, (14)
    phi_f = 0
    assert sp.simplify(cond_x.subs(phi, phi_f)) == 0
    theta_f = phi_f - gamma
    steps["(14) theta_f"] = theta_f
    steps["(14) dx- at phi=0"] = sp.simplify(cond_w[0].subs(phi, 0))  # = l*w
    # flight from the slope line back to it, (5)-(9); at phi = 0, dx+ = l dtheta, dy+ = Ldot (16)
    w, vy = sp.symbols("w v_y", positive=True)
    vx = l * w
    xt, yt = vx * tau, vy * tau - g * tau**2 / 2  # (5), relative to the centre at the collision
    t_f = [s for s in sp.solve(sp.Eq(yt, -xt * sp.tan(gamma)), tau) if s != 0][0]  # (7)-(9)
    steps["(9) t_f"] = t_f
    steps["(8) x_f"] = sp.simplify(vx * t_f)
    vy_minus = vy - g * t_f  # (11)
    steps["(11) dy-_{k+1}"] = sp.expand(vy_minus)
    # restitution at phi = 0 (L-dot = dy): dy+ = -e dy-  (15)
    vy_sol = sp.solve(sp.Eq(vy, -e * vy_minus), vy)[0]  # (17)
    steps["(17) dy+"] = sp.simplify(vy_sol)
    # half a turn in flight, (18)
    t_f_sol = sp.simplify(t_f.subs(vy, vy_sol))
    w_sol = [s for s in sp.solve(sp.Eq(w * t_f_sol, sp.pi), w) if s.is_positive is not False][0]
    w_sol = sp.simplify(w_sol)
    Ldot_f = sp.simplify(vy_sol.subs(w, w_sol))
    flight = sp.simplify(t_f_sol.subs(w, w_sol))
    speed = sp.simplify(vx.subs(w, w_sol) / sp.cos(gamma))  # (22): along-slope distance / time
    return ClosedForm(
        theta=theta_f, dtheta=w_sol, Ldot=Ldot_f, dx=sp.simplify(vx.subs(w, w_sol)), dy=Ldot_f,
        flight_time=flight, step_x=sp.simplify((vx * t_f_sol).subs(w, w_sol)), mean_speed=speed, steps=steps,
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
