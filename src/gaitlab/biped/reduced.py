"""Virtual holonomic constraints: the reduced dynamics and the gait relations.

q1 = theta, q2 = phi(theta) (4.2).  Along the constraint (4.3),
dq2 = phi' dtheta and ddq2 = phi'' dtheta^2 + phi' ddtheta.  Here phi, phi',
phi'' are plain symbols (``phi``, ``dphi``, ``ddphi``) wherever the formulas
are evaluated pointwise; :func:`phi_function` gives the same with a sympy
Function where derivatives along theta are needed.

Gait parameters (5.1)-(5.2) use the thesis' letters a..h; to avoid clashing
with the leg lengths a, b they are ``ga, gb, ..., gh`` here, printed as
sans-serif a..h.  Every symbol carries its LaTeX name (theta-dot, phi', E_0).
The substitutions and coefficient extractions are the steps of
:mod:`gaitlab.biped.derivation`.
"""
from __future__ import annotations

from functools import cache

import sympy as sp

from . import derivation as biped_derivation
from . import dynamics as biped_dynamics
from .impact import impact_matrix_momentum

theta, dtheta, ddtheta = sp.symbols(r"\theta \dot{\theta} \ddot{\theta}", real=True)
# braced, so that a power prints as {\phi'}^{2}, never as a double superscript
phi, dphi, ddphi = sp.symbols(r"\phi {\phi'} {\phi''}", real=True)
E0 = sp.Symbol("E_0", real=True)
# sans-serif, so that the gait's a, b are not confused with the leg lengths a, b
ga, gb, gc, gd, ge, gf, gg, gh = sp.symbols(" ".join(rf"\mathsf{{{k}}}" for k in "abcdefgh"), real=True)

P = {**biped_dynamics.P_EOM}
p1, p2, p3, p4, p5 = (P[k] for k in ("p1", "p2", "p3", "p4", "p5"))


#: (4.3): ddq2 = phi'' dtheta^2 + phi' ddtheta, dq2 = phi' dtheta, (4.2): q1 = theta, q2 = phi(theta)
CONSTRAINT_ACCELERATIONS = {biped_dynamics.ddq1: ddtheta, biped_dynamics.ddq2: ddphi * dtheta**2 + dphi * ddtheta}
CONSTRAINT_RATES = {biped_dynamics.dq1: dtheta, biped_dynamics.dq2: dphi * dtheta}
CONSTRAINT_ANGLES = {biped_dynamics.q1: theta, biped_dynamics.q2: phi}


def _on_constraint(expr):
    return biped_derivation.on_constraint(expr, CONSTRAINT_ACCELERATIONS, CONSTRAINT_RATES, CONSTRAINT_ANGLES)


@cache  # every relation below starts from these; tuples, so the cached value cannot be altered
def alpha_beta_gamma() -> tuple[tuple[sp.Expr, sp.Expr, sp.Expr], tuple[sp.Expr, sp.Expr, sp.Expr]]:
    """(4.4)-(4.6): coefficients of ddtheta, dtheta^2 and 1 in the two rows of (3.7)."""
    M, C, G = biped_dynamics.euler_lagrange()
    eom = M * biped_dynamics.ddq + C * biped_dynamics.dq + G
    rows = [biped_derivation.reduced_coefficients(_on_constraint(eom[k]), ddtheta, dtheta) for k in range(2)]
    return tuple(tuple(sp.simplify(c) for c in row) for row in rows)


def printed_alpha_beta_gamma():
    """(4.6) as printed."""
    c, s = sp.cos(theta - phi), sp.sin(theta - phi)
    return ((-p2 * c * dphi + p1, -p2 * s * dphi**2 - p2 * c * ddphi, -p4 * sp.sin(theta)),
            (-p2 * c + p3 * dphi, p2 * s + p3 * ddphi, p5 * sp.sin(phi)))


def kinetic_on_constraint() -> sp.Expr:
    """(4.22): K along the constraint."""
    return sp.expand(_on_constraint(biped_dynamics.kinetic_energy()))


def energy_on_constraint() -> sp.Expr:
    """(5.10): E(theta, dtheta) along the constraint."""
    return sp.expand(_on_constraint(biped_dynamics.energy()))


def printed_kinetic_on_constraint() -> sp.Expr:
    """(4.22) as printed: (p1/2 - p2 cos(theta - phi) phi' + p3/2 phi'^2) dtheta^2."""
    return (p1 / 2 - p2 * sp.cos(theta - phi) * dphi + p3 / 2 * dphi**2) * dtheta**2


def printed_energy_on_constraint() -> sp.Expr:
    """(5.10) as printed: (4.22) + p4 [cos(theta) - 1] + p5 [1 - cos(phi)]."""
    return printed_kinetic_on_constraint() + p4 * (sp.cos(theta) - 1) + p5 * (1 - sp.cos(phi))


def mu_from_kinetic_energy() -> sp.Expr:
    """(4.23): mu = (2K/dtheta^2 - alpha1)/alpha2; (4.24) says it equals phi'."""
    (a1, _, _), (a2, _, _) = alpha_beta_gamma()
    return sp.simplify((2 * kinetic_on_constraint() / dtheta**2 - a1) / a2)


def phi_function():
    """phi as a sympy Function of theta, for identities that differentiate along theta."""
    F = sp.Function("phi")
    return F, {phi: F(theta), dphi: sp.diff(F(theta), theta), ddphi: sp.diff(F(theta), theta, 2)}


def weights_residual(mu=None) -> tuple[sp.Expr, sp.Expr]:
    """(4.16) with M_theta = 2K/dtheta^2: returns the two residuals for a weight mu (default phi')."""
    (a1, b1, _), (a2, b2, _) = alpha_beta_gamma()
    F, sub = phi_function()
    mu = dphi if mu is None else mu
    Mth = sp.expand(2 * kinetic_on_constraint() / dtheta**2)
    r1 = sp.simplify((Mth - (a1 + mu * a2)).subs(sub))
    r2 = sp.simplify((sp.diff(Mth.subs(sub), theta) / 2 - (b1 + mu * b2).subs(sub)).doit())
    return r1, r2


def mu_family_residual() -> sp.Expr:
    """(4.28) solves (4.19): residual of the ODE for mu = phi' + K alpha2(theta0)/alpha2 exp(2 int beta2/alpha2)."""
    (a1, b1, _), (a2, b2, _) = alpha_beta_gamma()
    F, sub = phi_function()
    A1, B1, A2, B2 = (e.subs(sub) for e in (a1, b1, a2, b2))
    Kc = sp.Symbol("K_c")
    W = sp.Function("W")(theta)  # W' = 2 beta2/alpha2  -> exp(W) = exp(2 int beta2/alpha2)
    mu = sp.diff(F(theta), theta) + Kc * sp.exp(W) / A2
    ode = sp.diff(mu, theta) + (sp.diff(A2, theta) - 2 * B2) / A2 * mu - (2 * B1 - sp.diff(A1, theta)) / A2
    ode = ode.subs(sp.Derivative(W, theta), 2 * B2 / A2)
    return sp.simplify(ode.doit())


def f0_expression() -> sp.Expr:
    """(5.19): phi'' from (5.17) = (5.18), solved for phi''."""
    (a1, b1, g1), (a2, b2, g2) = alpha_beta_gamma()
    # (5.17) = (5.18), cross-multiplied; beta1, beta2 are linear in phi'', so is the equation
    Mth = sp.expand(2 * kinetic_on_constraint() / dtheta**2)
    pot = sp.expand(energy_on_constraint() - kinetic_on_constraint())
    return biped_derivation.linear_root((a2 * g1 - a1 * g2) * Mth / 2 - (E0 - pot) * (a1 * b2 - a2 * b1), ddphi)


def printed_f0() -> sp.Expr:
    """f0 of (5.19) as printed in Appendix C.3 (f0.m), with -theta+phi as printed."""
    c, s = sp.cos(-theta + phi), sp.sin(-theta + phi)
    den = -p1 * p3 + c**2 * p2**2
    en = E0 - sp.cos(theta) * p4 - p5 + sp.cos(phi) * p5 + p4
    return (-1 / den * (-c * p2**2 * s * dphi + p3 * s * p2 * dphi**3 - c * p2**2 * s * dphi**2 + p1 * s * p2)
            - 1 / den / en * (-sp.sin(theta) * p4 * p3 * dphi + sp.sin(theta) * p4 * p2 * c
                              + sp.sin(phi) * p5 * c * p2 * dphi - sp.sin(phi) * p5 * p1)
            * (p1 + p3 * dphi**2 - 2 * p2 * c * dphi) / 2)


def printed_f0_text() -> sp.Expr:
    """f0 of (5.19) as printed in the text of Sec. 5.2."""
    c, s = sp.cos(theta - phi), sp.sin(theta - phi)
    en = E0 - p4 * sp.cos(theta) - p5 + p5 * sp.cos(phi) + p4
    num = (-2 * (-s * p2 * (-c * p2 * dphi - p2 * c * dphi**2 + p3 * dphi**3 + p1)) * en
           - (-sp.sin(theta) * p4 * p3 * dphi + sp.sin(theta) * p4 * p2 * c + sp.sin(phi) * p5 * c * p2 * dphi
              - sp.sin(phi) * p5 * p1) * (p1 + p3 * dphi**2 - 2 * c * p2 * dphi))
    return num / (2 * (-p1 * p3 + p2**2 * c**2) * en)


# ---------------------------------------------------------------- gait relations
def gait_relations() -> dict[sp.Symbol, sp.Expr]:
    """(5.5), (5.6) and (5.9): c, e, g and f, h in terms of (a, b, d).

    (5.7): [b, f] = P_q(c, g) [d, h]; the first row is solved for h, then f.
    """
    c_ = -ga - 2 * biped_dynamics.psi  # (5.5) with g = a (5.6)
    Pq = impact_matrix_momentum().subs({biped_dynamics.q1: c_, biped_dynamics.q2: ga})
    # first row of (5.7): b = Pq[0,0] d + Pq[0,1] h, linear in h
    h_ = (gb - Pq[0, 0] * gd) / Pq[0, 1]
    f_ = Pq[1, 0] * gd + Pq[1, 1] * h_
    return {gc: c_, ge: c_, gg: ga, gh: h_, gf: f_}


def printed_gait_relations() -> dict[sp.Symbol, sp.Expr]:
    """(5.9) as printed (with p6..p11 of (3.17))."""
    from .impact import P_IMPACT
    c2 = sp.cos(2 * ga + 2 * biped_dynamics.psi)
    return {
        gf: (P_IMPACT["p7"] * c2 * gb - P_IMPACT["p9"] * gd) / P_IMPACT["p8"],
        gh: ((P_IMPACT["p7"]**2 * c2**2 - P_IMPACT["p6"] * P_IMPACT["p8"]) * gb + (P_IMPACT["p8"] * P_IMPACT["p10"] - P_IMPACT["p7"] * P_IMPACT["p9"]) * c2 * gd)
        / (P_IMPACT["p8"] * P_IMPACT["p11"]),
    }


def energy_at(th, dth, ph, dph_dt) -> sp.Expr:
    """(5.12): E at a state with q = (th, ph), dq = (dth, dph_dt)."""
    return energy_on_constraint().subs({dphi: dph_dt / dth}).subs({theta: th, dtheta: dth, phi: ph})


def quadratic_in_d() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """(5.13): E(c, d) - E(a, b) = A d^2 + B d + C with (5.5), (5.6), (5.9) substituted."""
    rel = gait_relations()
    e_ab = energy_at(ga, gb, rel[ge], rel[gf])
    e_cd = energy_at(rel[gc], gd, rel[gg], rel[gh])
    return biped_derivation.polynomial_coefficients(e_cd - e_ab, gd, 2)


def printed_quadratic() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """A2, B2, C2 of Appendix C.3 (solving_E0_for_d.m)."""
    from .impact import P_IMPACT
    p6, p7, p8, p9, p10, p11 = (P_IMPACT[k] for k in ("p6", "p7", "p8", "p9", "p10", "p11"))
    c2 = sp.cos(2 * ga + 2 * biped_dynamics.psi)
    k = p7**2 / p8 / p11 * c2**2 - p6 / p11
    A = (p8 * p10 - p9 * p7)**2 / p8**2 / p11**2 * c2**2 * p3 / 2 - p9**2 / p8**2 * p3 / 2 + p1 / 2 \
        - (p8 * p10 - p9 * p7) / p8 / p11 * c2**2 * p2
    B = (-p9 / p8 * c2 * p2 * gb - k * gb * c2 * p2 + k * gb * (p8 * p10 - p9 * p7) / p8 / p11 * c2 * p3
         + gb * p7 * c2 * p9 / p8**2 * p3)
    C = (-p1 * gb**2 / 2 - sp.cos(ga) * p4 + k**2 * gb**2 * p3 / 2 - sp.cos(ga) * p5 + gb**2 * p7 * c2**2 / p8 * p2
         + sp.cos(ga + 2 * biped_dynamics.psi) * p4 + sp.cos(ga + 2 * biped_dynamics.psi) * p5 - gb**2 * p7**2 * c2**2 / p8**2 * p3 / 2)
    return A, B, C


def velocity_map_at_impact() -> tuple[sp.Expr, sp.Expr]:
    """(5.7): b and f from d, h through P_q(c, g) with c = -a - 2 psi, g = a."""
    c_ = -ga - 2 * biped_dynamics.psi
    rows = impact_matrix_momentum().subs({biped_dynamics.q1: c_, biped_dynamics.q2: ga}) * sp.Matrix([gd, gh])
    return rows[0], rows[1]


def printed_velocity_map() -> tuple[sp.Expr, sp.Expr]:
    """(5.8) as printed."""
    from .impact import P_IMPACT
    p6, p7, p8, p9, p10, p11 = (P_IMPACT[k] for k in ("p6", "p7", "p8", "p9", "p10", "p11"))
    c2 = sp.cos(2 * ga + 2 * biped_dynamics.psi)
    den = p6 * p8 - p7**2 * c2**2
    return (((p8 * p10 - p7 * p9) * c2 * gd - p8 * p11 * gh) / den,
            ((p7 * p10 * c2**2 - p6 * p9) * gd - p7 * p11 * c2 * gh) / den)
