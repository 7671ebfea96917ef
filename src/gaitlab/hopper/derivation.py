"""The paper's mapping matrices (9)-(13), derived from the model one step at a time.

Each function is ONE step of the derivation (a ``dsolve``, ``solve``, ``series``,
``integrate``, ``diff`` or ``jacobian`` on the result of the step before), so that
the notebook calls them in turn and shows every intermediate result, and so that
the library (:mod:`gaitlab.hopper.maps`) evaluates the very expressions the
notebook shows (:func:`numeric_maps`).  Everything starts from the Lagrangian
model of :mod:`gaitlab.hopper.dynamics`.

Boundary states (Sec. 3.2): x_s^- = [th1, th1d, th2, dd] after touch-down, x_s^+
the same before lift-off, x_f^- = [th1, th1d, th2, xd, yd] after lift-off, x_f^+
the same before touch-down.  Results are written with the abbreviations I_s
(inertia about the toe at d = l0) and r_c (toe -> COM at d = l0, the paper's
l_com); :data:`ABBREVIATIONS` gives their definitions.
"""
from __future__ import annotations

import functools

import numpy as np
import sympy as sp

from ..core import cache
from . import dynamics as hopper_dynamics

th1, th2, dth1, dth2 = hopper_dynamics.th1, hopper_dynamics.th2, hopper_dynamics.dth1, hopper_dynamics.dth2
d, dd, dx, dy, l0 = hopper_dynamics.d, hopper_dynamics.dd, hopper_dynamics.dx, hopper_dynamics.dy, hopper_dynamics.l0
M = hopper_dynamics.M

t, tau = sp.symbols("t tau", nonnegative=True)  # time since the phase began, integration variable
#: the approximate radial motion d = -A sin(w t - phi) + B of (9)
omega, phi, A_amp, B_off = sp.symbols(r"\omega \phi A B", positive=True)
#: the touch-down state and radial speed, the stance duration
th1_0, dth1_0 = sp.symbols(r"\theta_{10} \dot{\theta}_{10}", real=True)
dd_td = sp.Symbol(r"\dot{d}_{td}", negative=True)
t_s = sp.Symbol("t_s", positive=True)
#: angular momentum about the toe (H_c of (9)); the stance swing Delta theta_2s over T_2 = sigma_s t_s
H_c = sp.Symbol("H_c", real=True)
delta_s = sp.Symbol(r"\Delta\theta_{2s}", real=True)
T_2 = sp.Symbol("T_2", positive=True)
#: the flight: duration, swing, lift-off vertical speed, apex-to-ground height
t_f = sp.Symbol("t_f", positive=True)
delta_f = sp.Symbol(r"\Delta\theta_{2f}", real=True)
dy_lo = sp.Symbol(r"\dot{y}_{lo}", positive=True)
#: abbreviations of the results and their definitions
M_t, I_s, r_c, I_f = sp.symbols("M I_s r_c I_f", positive=True)
ABBREVIATIONS = {M_t: hopper_dynamics.M, I_s: hopper_dynamics.I_s, r_c: hopper_dynamics.r_c0, I_f: hopper_dynamics.I_f}
#: an unspecified inertia law I(d) and upper-body angle theta_2s(t), kept abstract while expanding/integrating
inertia = sp.Function("I")
th2_s = sp.Function(r"\theta_{2s}")
_eps = sp.Symbol(r"\epsilon")  # order-counting parameter of the first-order expansion
#: the boundary states x_s and x_f of Sec. 3.2
x_s = sp.Matrix([th1, dth1, th2, dd])
x_f = sp.Matrix([th1, dth1, th2, dx, dy])


# ---------------------------------------------------------------- (9): the radial motion
def radial_equation(lag) -> sp.Eq:
    """The d-row of the stance equations M(q) q'' = rhs with the leg vertical and not
    rotating and the thrust off: M d'' = -K (d - l0) - M g."""
    row = lag.q.index(d)
    dfun = sp.Function("d")(t)
    rest = {th1: 0, dth1: 0, dth2: 0, hopper_dynamics.f: 0}
    return sp.Eq(lag.mass[row, row] * dfun.diff(t, 2), lag.rhs[row].subs(rest).subs(d, dfun))


def radial_solution(eq: sp.Eq) -> sp.Expr:
    """``dsolve`` from touch-down: d(0) = l0, d'(0) = dd_td."""
    dfun = sp.Function("d")(t)
    return sp.dsolve(eq, dfun, ics={dfun.subs(t, 0): l0, dfun.diff(t).subs(t, 0): dd_td}).rhs


def harmonic_form() -> sp.Expr:
    """The form (9) prints: d = -A sin(w t - phi) + B."""
    return -A_amp * sp.sin(omega * t - phi) + B_off


def harmonic_constants(solution: sp.Expr) -> dict:
    """w, B, A, phi: the printed form matched to the ``dsolve`` solution, coefficient by
    coefficient of 1, cos(w t), sin(w t) (w read off the solution's sine)."""
    arg = next(iter(solution.atoms(sp.sin))).args[0]
    w = sp.simplify(arg / t)
    s_c = sp.symbols("s_c c_c")  # A sin(phi), A cos(phi)
    form = B_off + s_c[0] * sp.cos(omega * t) - s_c[1] * sp.sin(omega * t)  # expand_trig of harmonic_form
    diff = sp.expand((form.subs(omega, w) - solution).subs({sp.sin(arg): sp.Symbol("S"), sp.cos(arg): sp.Symbol("C")}))
    coeffs = sp.Poly(diff, sp.Symbol("S"), sp.Symbol("C")).coeffs()
    sol = sp.solve(coeffs, [B_off, *s_c], dict=True)[0]
    a_sin, a_cos = sp.simplify(sol[s_c[0]]), sp.simplify(sol[s_c[1]])
    return {omega: w, B_off: sp.simplify(sol[B_off]), A_amp: sp.sqrt(a_sin**2 + a_cos**2),
            phi: sp.atan2(a_sin, a_cos)}


def stance_duration(form: sp.Expr) -> sp.Expr:
    """t_s: ``solve`` d(t) = l0 for its root after t = 0, with d(0) = l0 written as
    A sin(phi) = l0 - B (phi in (0, pi/2): both A sin(phi) and A cos(phi) are positive)."""
    roots = sp.solve(sp.Eq(form, B_off + A_amp * sp.sin(phi)), t)
    roots = [sp.simplify(r.subs(sp.asin(sp.sin(phi)), phi)) for r in roots]
    return next(r for r in roots if r != 0)


def liftoff_radial_speed(form: sp.Expr, duration: sp.Expr) -> sp.Expr:
    """d'(t_s) by ``diff``, as a function of w, A, phi."""
    return sp.simplify(form.diff(t).subs(t, duration))


# ---------------------------------------------------------------- (9): the leg rotation
def momentum_about_toe() -> sp.Expr:
    """H_c = I(d) th1d + J2 th2d, the stance angular momentum about the toe, with I(d) abstract."""
    return inertia(d) * dth1 + hopper_dynamics.J2 * dth2


def leg_rate_from_momentum(momentum: sp.Expr) -> sp.Expr:
    """th1d = (H_c - J2 th2d) / I(d): ``solve`` H_c = momentum for th1d."""
    return sp.solve(sp.Eq(H_c, momentum), dth1)[0]


def inertia_slope() -> sp.Expr:
    """dI/dd at d = l0 of the model's inertia about the toe (it is 2 M r_c)."""
    return sp.factor(sp.diff(hopper_dynamics.inertia_about_toe(d), d).subs(d, l0))


def first_order(rate: sp.Expr) -> sp.Expr:
    """``series`` to first order in the small d - l0 and th2d (their product is second order),
    written with I(l0) = I_s and I'(l0) = 2 M r_c."""
    small = rate.subs({d: l0 + _eps * sp.Symbol("delta"), dth2: _eps * sp.Symbol("w2")})
    lin = sp.series(small, _eps, 0, 2).removeO().subs(_eps, 1).doit()
    lin = lin.subs({sp.Symbol("delta"): d - l0, sp.Symbol("w2"): dth2})
    slope = sp.Subs(sp.Derivative(inertia(d), d), d, l0)
    lin = lin.subs(sp.Derivative(inertia(l0), l0), 2 * M_t * r_c).subs(slope, 2 * M_t * r_c)
    return sp.expand(lin.subs(inertia(l0), I_s))


def leg_angle(rate: sp.Expr) -> sp.Expr:
    """th1m(t) = th1_0 + ``integrate`` of the rate from 0 to t, d(t) harmonic and th2d = th2s'(t)."""
    integrand = rate.subs({d: harmonic_form().subs(t, tau), dth2: th2_s(tau).diff(tau)})
    return th1_0 + sp.integrate(sp.expand(integrand), (tau, 0, t))


def swing_profile() -> sp.Expr:
    """th2s(t) of (7): C_s (1 - cos(pi t / T_2)) + D_s with C_s = Delta/2, held at D_s + Delta
    after T_2 (D_s = th2 at touch-down)."""
    return sp.Piecewise((delta_s / 2 * (1 - sp.cos(sp.pi * t / T_2)), t < T_2), (delta_s, True)) + th2

def with_swing(expr: sp.Expr) -> sp.Expr:
    """``subs`` the swing (7) for th2s(t) (and th2 for th2s(0))."""
    return expr.subs(th2_s(0), th2).subs(th2_s(t), swing_profile()).subs(th2_s(t).diff(t), swing_profile().diff(t))


def gravity_torque(lag) -> sp.Expr:
    """The gravity torque about the toe, -dV/dth1 (the rate of H_c that gravity causes)."""
    return sp.factor(-sp.diff(lag.potential, th1))


def linear_gravity(torque: sp.Expr) -> sp.Expr:
    """The torque to first order about th1 = 0 at d = l0: ``diff`` at the vertical, times th1;
    written with r_c (it is g M r_c th1)."""
    slope = sp.diff(torque, th1).subs({th1: 0, d: l0})
    per_moment = sp.simplify(slope / (M * ABBREVIATIONS[r_c]))  # g: the slope is g M r_c
    return per_moment * M_t * r_c * th1


def gravity_rate(torque: sp.Expr, angle: sp.Expr) -> sp.Expr:
    """th1d_grav(t_s) = (1/I_s) ``integrate`` of the linear torque along th1m over the stance
    (one Picard step)."""
    return after_swing(sp.integrate(torque.subs(th1, angle.subs(t, tau)), (tau, 0, t_s)) / I_s)


def gravity_angle(torque: sp.Expr, angle: sp.Expr) -> sp.Expr:
    """th1_grav(t_s) = ``integrate`` of th1d_grav over the stance, written as one integral
    (Cauchy's formula for the repeated integral: the weight t_s - tau)."""
    return after_swing(sp.integrate((t_s - tau) * torque.subs(th1, angle.subs(t, tau)), (tau, 0, t_s)) / I_s)


def after_swing(expr: sp.Expr) -> sp.Expr:
    """Resolve the swing's Min/Piecewise with T_2 <= t_s (the swing ends before lift-off: choice
    swing_duration)."""
    expr = expr.replace(sp.Min, lambda *a: T_2 if set(a) == {T_2, t_s} else sp.Min(*a))
    return expr.subs({sp.StrictGreaterThan(T_2, t_s): sp.false, sp.StrictLessThan(t_s, T_2): sp.false,
                      sp.StrictLessThan(T_2, t_s): sp.true, sp.StrictGreaterThan(t_s, T_2): sp.true})


def at_liftoff(expr: sp.Expr) -> sp.Expr:
    """``subs`` t = t_s, the swing over by then."""
    return after_swing(expr.subs(t, t_s))


def stance_matrices(th1_lo: sp.Expr, dth1_lo: sp.Expr, dd_lo: sp.Expr) -> tuple[sp.Matrix, sp.Matrix]:
    """A_s, B_s of (9): ``jacobian`` of x_s^+ on x_s^- = [th1_0, th1d_0, th2, dd_td] and Delta,
    with H_c = I_s th1d_0 (at touch-down d = l0 and th2d = 0)."""
    lo = sp.Matrix([th1_lo, dth1_lo, th2 + delta_s, dd_lo]).subs(H_c, I_s * dth1_0)
    xs = [th1_0, dth1_0, th2, dd_td]
    return lo.jacobian(xs).applyfunc(sp.expand), lo.jacobian([delta_s]).applyfunc(sp.expand)


# ---------------------------------------------------------------- (10): lift-off
def as_matrix(rows: sp.Matrix, state: sp.Matrix) -> sp.Matrix:
    """A transition written as a matrix on ``state``, the way (10) and (12) write it: the rows are
    linear in the state once the angle inside sin/cos is frozen; ``jacobian`` with it frozen, then
    the angle back (so the entries depend on th1, and the product reproduces the rows exactly)."""
    frozen = sp.Dummy("th1")
    rows_frozen = rows.xreplace({sp.sin(th1): sp.sin(frozen), sp.cos(th1): sp.cos(frozen)})
    return rows_frozen.jacobian(list(state)).subs(frozen, th1).applyfunc(sp.factor)


def liftoff_transition() -> sp.Matrix:
    """Gamma_s->f (10): th1, th1d, th2 continuous; the COM velocity (3) at d = l0 on (th1d, dd)."""
    vel = hopper_dynamics.liftoff_com_velocity()
    rows = sp.Matrix([th1, dth1, th2, vel[0], vel[1]])
    return as_matrix(rows, x_s)


# ---------------------------------------------------------------- (11): flight
def flight_momentum(lag) -> sp.Expr:
    """The momentum conjugate to th1, dT/dth1d (conserved: th1 is cyclic about the COM)."""
    return sp.factor(sp.diff(lag.kinetic, dth1))


def ballistic_height() -> sp.Expr:
    """y(t) - y(0) by ``dsolve`` of y'' = -g from lift-off at vertical speed yd_lo."""
    yfun = sp.Function("y")(t)
    sol = sp.dsolve(sp.Eq(yfun.diff(t, 2), -hopper_dynamics.g), yfun,
                    ics={yfun.subs(t, 0): 0, yfun.diff(t).subs(t, 0): dy_lo})
    return sol.rhs


def flight_duration(height: sp.Expr) -> sp.Expr:
    """t_f: the nonzero root of y(t) = y(0) (touch-down at the lift-off height, flat ground)."""
    return next(r for r in sp.solve(height, t) if r != 0)


def flight_leg_angle(momentum: sp.Expr) -> sp.Expr:
    """th1(t_f): ``integrate`` th1d = (H - J2 th2d)/I_f (``solve`` momentum = H) over the flight,
    H = I_f th1d at lift-off (th2d = 0 there, Sec. 2.1.2)."""
    rate = sp.solve(sp.Eq(sp.Symbol("H"), momentum.subs(th2, th2_s(t))), dth1)[0]
    rate = rate.subs(dth2, th2_s(tau).diff(tau)).subs(sp.Symbol("H"), ABBREVIATIONS[I_f] * dth1)
    integral = sp.integrate(rate.subs(t, tau), (tau, 0, t_f))
    return sp.simplify(th1 + integral.subs({th2_s(t_f): th2 + delta_f, th2_s(0): th2}))


def flight_matrices(angle: sp.Expr) -> tuple[sp.Matrix, sp.Matrix]:
    """A_f, B_f of (11): ``jacobian`` of x_f^+ = [th1(t_f), th1d, th2 + Delta, xd, -yd] on x_f^- and Delta."""
    td = sp.Matrix([angle, dth1, th2 + delta_f, dx, -dy])
    return td.jacobian(list(x_f)).applyfunc(sp.simplify), td.jacobian([delta_f]).applyfunc(sp.simplify)


# ---------------------------------------------------------------- (12): touch-down
def touchdown_transition() -> sp.Matrix:
    """Gamma_f->s (12): th1, th2 continuous; th1d from the angular momentum about the toe and dd the
    radial COM velocity (5), on (th1d, xd, yd) with th2d = 0."""
    rows = sp.Matrix([th1, hopper_dynamics.touchdown_dth1().subs(dth2, 0), th2, hopper_dynamics.touchdown_dd()])
    return as_matrix(rows, x_f)


# ---------------------------------------------------------------- (13): the Poincare map
def poincare_matrices(As, Bs, Af, Bf, Gsf, Gfs) -> tuple[sp.Matrix, sp.Matrix, sp.Matrix]:
    """A-bar, B-bar_1, B-bar_2 of (13) by the matrix products."""
    return Gsf * As * Gfs * Af, Gsf * Bs, Gsf * As * Gfs * Bf


# ---------------------------------------------------------------- the numbers the library uses
#: the arguments of the lambdified maps, after the plant parameters (dynamics' symbols)
PLANT = (hopper_dynamics.m1, hopper_dynamics.m2, hopper_dynamics.J1, hopper_dynamics.J2, l0, hopper_dynamics.l1,
         hopper_dynamics.K, hopper_dynamics.g)
sigma = sp.Symbol(r"\sigma_s", positive=True)


def stance_map_steps(lag) -> tuple[sp.Matrix, sp.Matrix]:
    """A_s, B_s of (9) by the steps above in their order (what the notebook shows one by one)."""
    rate = first_order(leg_rate_from_momentum(momentum_about_toe()))
    angle = with_swing(leg_angle(rate))
    torque = linear_gravity(gravity_torque(lag))
    rate_t = with_swing(rate.subs({d: harmonic_form(), dth2: th2_s(t).diff(t)}))
    th1_lo = at_liftoff(angle) + gravity_angle(torque, angle)
    dth1_lo = at_liftoff(rate_t) + gravity_rate(torque, angle)
    return stance_matrices(th1_lo, dth1_lo, -dd_td)


def in_parameters(expr, lag):
    """``subs`` the radial constants, t_s, T_2 = sigma_s t_s and the abbreviations: an expression
    in the plant parameters and the map's own arguments only."""
    consts = harmonic_constants(radial_solution(radial_equation(lag)))
    expr = expr.subs(T_2, sigma * t_s).subs(t_s, stance_duration(harmonic_form())).subs(consts)
    return expr.subs({k: v for k, v in ABBREVIATIONS.items()})


def stance_time(lag) -> sp.Expr:
    """t_s of (9) in the plant parameters and the radial speed dd at touch-down (the controller's
    stance swing lasts sigma_s t_s).  dd is only real here, not negative, so that phi stays the atan2
    of (A sin(phi), A cos(phi)) and t_s stays defined (and continuous) for any touch-down state."""
    consts = harmonic_constants(radial_solution(radial_equation(lag)).subs(dd_td, dd))
    return stance_duration(harmonic_form()).subs(consts).subs(ABBREVIATIONS)


def _symbolic_maps() -> dict:
    st, fl = hopper_dynamics.stance(), hopper_dynamics.flight()
    As, Bs = stance_map_steps(st)
    height = ballistic_height()
    Af, Bf = flight_matrices(flight_leg_angle(flight_momentum(fl)))
    return {"As": in_parameters(As, st), "Bs": in_parameters(Bs, st),
            "Af": Af, "Bf": in_parameters(Bf, st),
            "Gsf": liftoff_transition(), "Gfs": touchdown_transition(), "t_f": flight_duration(height),
            "radial": [in_parameters(e, st) for e in (omega, phi, A_amp, t_s)]}


@functools.cache
def numeric_maps() -> dict:
    """The maps (9)-(12) lambdified: As(plant, dd_td, sigma_s), Af(t_f), Bf(plant), Gsf(plant, th1),
    Gfs(plant, th1), derived once per change of gaitlab's sources (disk cache) and lambdified here."""
    key = cache.source_key(f"{__name__}.numeric_maps", __name__)
    sym = cache.cached(f"{__name__}.numeric_maps", key, _symbolic_maps)

    def fn(args, expr):
        f = sp.lambdify(args, expr, modules="numpy", cse=True)
        return lambda *a: np.array(f(*a), dtype=float)

    return {"As": fn((*PLANT, dd_td, sigma), sym["As"]), "Bs": fn((*PLANT, dd_td, sigma), sym["Bs"]),
            "Af": fn((t_f,), sym["Af"]), "Bf": fn(PLANT, sym["Bf"]),
            "Gsf": fn((*PLANT, th1), sym["Gsf"]), "Gfs": fn((*PLANT, th1), sym["Gfs"]),
            "radial": fn((*PLANT, dd_td), sym["radial"]),
            "abbreviations": {k.name: fn(PLANT, v) for k, v in ABBREVIATIONS.items()}}
