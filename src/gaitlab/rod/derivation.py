"""The rod's derivation, one step per function: Sec. II-B (2)-(3), Sec. IV (5)-(22), the appendix (33)-(38)
and Sec. V (27)-(32).

Each function does one named step of the paper (one ``solve``, one ``subs``, one ``diff``...), so
that the notebook ``notebooks/rod.py`` can call them one at a time and show each result, and the
library (:mod:`.model`, :mod:`.fixed_point`, :mod:`.simplified`) composes the same steps: there is
one derivation, not two.  Nothing here is typed in from the paper; the printed forms are only
compared with these results, in the notebook and in ``tests/test_rod_derivation.py``.
"""
from __future__ import annotations

import sympy as sp

from . import model as rod_model
from .model import e, g, gamma, l

# --- the paper's symbols (LaTeX names: they are what the notebook displays) -------------------
#: the state just after collision k in the paper's contact frame, x+_k = [theta+_k, thetadot+_k, Ldot+_k]
theta_k = sp.Symbol(r"\theta^{+}_{k}", real=True)
#: positive: the running rod turns forwards (clockwise); fixes the root of (18)
dtheta_k = sp.Symbol(r"\dot{\theta}^{+}_{k}", positive=True)
Ldot_k = sp.Symbol(r"\dot{L}^{+}_{k}", real=True)
#: the posture just after collision k+1, in the frame of the end that strikes then
theta_k1 = sp.Symbol(r"\theta^{+}_{k+1}", real=True)
#: the centre's velocity just after collision k (positive at the fixed point: forwards and upwards)
xdot_k, ydot_k = sp.symbols(r"\dot{x}^{+}_{k} \dot{y}^{+}_{k}", positive=True)
#: the velocities just before collision k+1, and its posture from the vertical, varphi = theta + gamma
xdot_minus, ydot_minus, dtheta_minus = sp.symbols(r"\dot{x}^{-}_{k+1} \dot{y}^{-}_{k+1} \dot{\theta}^{-}_{k+1}",
                                                  real=True)
phi = sp.Symbol(r"\varphi", real=True)
#: time since collision k
t = sp.Symbol("t", positive=True)
#: the abscissa of the centre along its flight (the variable of the trajectory (6))
x_t = sp.Symbol("x_t", real=True)


# --- Sec. II-B: the collision --------------------------------------------------------------------
def impact_unknowns() -> tuple[sp.Symbol, sp.Symbol, sp.Symbol]:
    """The post-impact velocity in the rod's frame: a along the axis from the contact, b across it, and the spin."""
    return sp.symbols(r"a^{+} b^{+} \dot{\theta}^{+}", real=True)


def impact_conditions(sign: int, unknowns) -> list[sp.Eq]:
    """The three conditions of Sec. II-B on v+ = a u + b u_perp and thetadot+, end A (sign=-1) or B (+1) striking:
    the axial restitution (2), the contact end sticking across the axis (the hinge), and the angular
    momentum about the contact point, conserved (which gives (3))."""
    a_p, b_p, w_p = unknowns
    ang = rod_model.contact_angle(sign)
    contact = rod_model.end_position(sign)
    v_p = a_p * rod_model.axis(ang) + b_p * rod_model.across(ang)
    dx, dy, dtheta = rod_model.dx, rod_model.dy, rod_model.dtheta
    return [
        sp.Eq(a_p, -e * rod_model.axial_velocity(ang, dx, dy)),
        sp.Eq(b_p - l * w_p, 0),
        sp.Eq(sp.trigsimp(sp.expand(rod_model.angular_momentum_about(contact, v_p[0], v_p[1], w_p))),
              sp.trigsimp(sp.expand(rod_model.angular_momentum_about(contact, dx, dy, dtheta)))),
    ]


def solve_impact(conditions: list[sp.Eq], unknowns) -> dict[sp.Symbol, sp.Expr]:
    """The conditions are linear in the unknowns: their unique solution."""
    return sp.solve(conditions, list(unknowns), dict=True)[0]


def impact_velocities(solution: dict, unknowns, sign: int) -> dict[sp.Symbol, sp.Expr]:
    """The post-impact (xdot, ydot, thetadot) of the model, from the solution in the rod's frame."""
    a_p, b_p, w_p = unknowns
    ang = rod_model.contact_angle(sign)
    v_new = solution[a_p] * rod_model.axis(ang) + solution[b_p] * rod_model.across(ang)
    return {rod_model.dx: v_new[0], rod_model.dy: v_new[1], rod_model.dtheta: solution[w_p]}


# --- Sec. IV-A: the flight ----------------------------------------------------------------------
def flight_position(vx, vy) -> tuple[sp.Expr, sp.Expr]:
    """(5): the centre's position t after the collision, relative to its position at the collision."""
    return vx * t, vy * t - g * t**2 / 2


def trajectory(position: tuple[sp.Expr, sp.Expr]) -> sp.Expr:
    """(6): y as a function of x_t, eliminating t from (5)."""
    x_of_t, y_of_t = position
    (t_of_x,) = sp.solve(sp.Eq(x_of_t, x_t), t)
    return sp.expand(y_of_t.subs(t, t_of_x))


def landing_position(path: sp.Expr) -> sp.Expr:
    """(8): where the trajectory (6) meets the line (7), y = -x tan(gamma), besides the start x = 0."""
    roots = sp.solve(sp.Eq(path, -x_t * sp.tan(gamma)), x_t)
    (x_f,) = [r for r in roots if r != 0]
    return sp.factor(x_f)


def flight_time(position: tuple[sp.Expr, sp.Expr], x_f: sp.Expr) -> sp.Expr:
    """(9): the time at which (5) reaches x_f."""
    (t_f,) = sp.solve(sp.Eq(position[0], x_f), t)
    return sp.factor(t_f)


def velocities_before_next(vx, vy, w, duration) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """(10)-(12), and (36)-(37): the flight (1) changes only ydot, by -g times the flight's duration."""
    return vx, sp.expand(vy - g * duration), w


# --- Sec. IV-B: the necessary condition of a fixed point --------------------------------------
def before_collision(expr: sp.Expr) -> sp.Expr:
    """An expression of the model's state at collision k+1, written in the paper's pre-impact
    variables: varphi = theta + gamma and the velocities just before."""
    return expr.subs({rod_model.theta: phi - gamma, rod_model.dx: xdot_minus, rod_model.dy: ydot_minus,
                      rod_model.dtheta: dtheta_minus})


def invariance_conditions(impact: dict) -> tuple[sp.Eq, sp.Eq]:
    """(13): the collision leaves xdot and thetadot unchanged (end A's impact map, in pre-impact variables)."""
    return (sp.Eq(sp.simplify(before_collision(impact[rod_model.dx])), xdot_minus),
            sp.Eq(sp.simplify(before_collision(impact[rod_model.dtheta])), dtheta_minus))


def speed_for_unchanged_spin(spin_condition: sp.Eq) -> sp.Expr:
    """The xdot- that the spin condition of (13) requires."""
    (vx,) = sp.solve(spin_condition, xdot_minus)
    return vx


def posture_condition(speed_condition: sp.Eq, vx) -> sp.Expr:
    """The speed condition of (13) with the spin condition's xdot-: an expression that must vanish."""
    residual = (speed_condition.lhs - speed_condition.rhs).subs(xdot_minus, vx)
    return sp.factor(sp.trigsimp(sp.simplify(residual)))


def vertical_postures(condition: sp.Expr) -> list[sp.Expr]:
    """(14): the postures varphi at which the condition holds whatever the velocities, with the
    contact end below the centre (|varphi| < pi/2; varphi = pi would strike with the upper end).
    The other factor vanishes only if ydot- = -l thetadot- sin(varphi), when the contact end
    arrives at rest: no collision at all."""
    return [r for r in sp.solve(condition, phi) if not r.free_symbols and sp.Abs(r) < sp.pi / 2]


def restitution_at_vertical(impact: dict) -> sp.Eq:
    """(15): at the vertical posture the axis is vertical, so the collision reverses ydot with factor -e."""
    return sp.Eq(ydot_k, sp.simplify(before_collision(impact[rod_model.dy]).subs(phi, 0)))


def axial_speed_at_vertical() -> sp.Expr:
    """(16): Ldot+ at the vertical posture theta = -gamma, with the centre's velocity (xdot+, ydot+)."""
    return sp.simplify(rod_model.axial_velocity(-gamma, xdot_k, ydot_k))


def vertical_speed(restitution: sp.Eq, ydot_next) -> sp.Expr:
    """(17): at the fixed point ydot-_{k+1} = ydot-_k, so (15) with (11) fixes ydot+ in terms of xdot+."""
    (pre,) = sp.solve(restitution, ydot_minus)
    (vy,) = sp.solve(sp.Eq(pre, ydot_next), ydot_k)
    return sp.factor(vy)


def half_turn_condition(w, t_f) -> sp.Eq:
    """(18): the rod turns by pi in the flight, so the other end strikes in the same posture."""
    return sp.Eq(sp.pi, w * t_f)


def solve_spin(condition: sp.Eq) -> sp.Expr:
    """(20): the half-turn condition, with (14) and (17) substituted, solved for the spin: the root
    that is positive for a restitution 0 < e < 1 and a slope 0 < gamma < pi/2 (the roots are
    +-w, and sympy's symbols are only declared positive, so the sign is read at one such point)."""
    physical = {e: sp.Rational(1, 2), gamma: sp.Rational(3, 10), rod_model.L: 1, g: 10}
    (w,) = [r for r in sp.solve(condition, dtheta_k) if r.subs(physical).is_positive]
    return sp.simplify(w)


def mean_speed(x_f, t_f) -> sp.Expr:
    """(22): along-slope distance between the contacts, x_f / cos(gamma), over the flight time."""
    return sp.simplify(x_f / (t_f * sp.cos(gamma)))


# --- appendix: the approximate map (33)-(38) ----------------------------------------------------
def next_collision_time() -> sp.Expr:
    """(33): with a constant spin, the rod turns from theta+_k to theta-_{k+1} = theta+_{k+1} + pi."""
    return (theta_k1 + sp.pi - theta_k) / dtheta_k


def printed_post_velocity() -> tuple[sp.Expr, sp.Expr]:
    """(34)-(35) as the appendix writes them: the hinge velocity l thetadot+ u_perp only (erratum rod.eq34_35)."""
    return l * dtheta_k * sp.cos(theta_k + gamma), -l * dtheta_k * sp.sin(theta_k + gamma)


def next_spin(impact: dict, vx_minus, vy_minus) -> sp.Expr:
    """(38): (3), the impact map's thetadot+, at collision k+1 in the frame of the end that strikes
    (posture theta+_{k+1}), with the velocities (36)-(37) and the unchanged spin (12)."""
    return impact[rod_model.dtheta].subs({rod_model.theta: theta_k1, rod_model.dx: vx_minus, rod_model.dy: vy_minus,
                                          rod_model.dtheta: dtheta_k}, simultaneous=True)


def fixed_point_of_map(w_f) -> dict[sp.Symbol, sp.Expr]:
    """The fixed point (19)-(20) in the appendix's variables."""
    return {theta_k: -gamma, theta_k1: -gamma, dtheta_k: w_f}


def partials(spin_map: sp.Expr, point: dict) -> dict[sp.Symbol, sp.Expr]:
    """The partial derivatives of (38) with respect to theta+_k, theta+_{k+1} and thetadot+_k, at ``point``."""
    return {var: sp.simplify(spin_map.diff(var).subs(point)) for var in (theta_k, theta_k1, dtheta_k)}


# --- Sec. V: the reduced Jacobian and its stability region --------------------------------------
def reduced_jacobian(A, B, a_f) -> sp.Matrix:
    """(29): J_f on [theta+, thetadot+], with the second row from (27)-(28) by the chain rule."""
    return sp.Matrix([[A, B], [a_f * A, a_f * B + 1]])


def jury_conditions(J: sp.Matrix) -> list[sp.Expr]:
    """Both eigenvalues of a real 2x2 matrix lie inside the unit circle iff |det| < 1,
    1 - tr + det > 0 and 1 + tr + det > 0 (Jury): as inequalities, simplified."""
    tr, det = J.trace(), sp.simplify(J.det())
    return [sp.Abs(det) < 1, sp.simplify(1 - tr + det) > 0, sp.simplify(1 + tr + det) > 0]

