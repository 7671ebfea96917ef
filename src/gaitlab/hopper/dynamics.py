"""Equations of motion of the SLIP hopper with an upper body, by Lagrange.

Geometry (paper Fig. 2, appendix): the toe is the origin of stance, angles are
clockwise positive from the vertical.  The spring (length ``d``, rest length
``l0``) runs from the toe to the lower end of the leg body (length ``l1``, mass
``m1`` at its middle, inertia ``J1``); the torso (mass ``m2``, inertia ``J2``) has
its centre of mass on the hip joint at the upper end of the leg, so that its
orientation (``th1 + th2``, ``th2`` the joint angle) does not enter the
potential energy.  Inputs: the joint torque ``tau2`` (leg on torso) and the
leg thrust ``f`` along the spring.  In flight the leg is locked at ``d = l0``.
"""
from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import sympy as sp

# physical parameters (Table 1)
# (LaTeX names, so that every notebook and printed expression renders them as the paper writes them;
# the FMU variables are the State / Parameter names; the C locals are fmi.variables.c_name of these)
m1, m2, J1, J2, l0, l1, K, g = sp.symbols("m_1 m_2 J_1 J_2 l_0 l_1 K g", positive=True)
# generalized coordinates and velocities, shared by both phases
th1, th2, d, x, y = sp.symbols(r"\theta_1 \theta_2 d x y", real=True)
dth1, dth2, dd, dx, dy = sp.symbols(r"\dot{\theta}_1 \dot{\theta}_2 \dot{d} \dot{x} \dot{y}", real=True)
# inputs
tau2, f = sp.symbols(r"\tau_2 f", real=True)

M = m1 + m2
e_r = sp.Matrix([sp.sin(th1), sp.cos(th1)])  # unit vector along the leg, toe -> hip


def leg_com_distance(length):
    """Distance toe -> system COM when the spring has length ``length``."""
    return (m1 * (length + l1 / 2) + m2 * (length + l1)) / M


def inertia_about_toe(length):
    """I(d) about the toe (I_s of Sec. 3.2.4 at d = l0)."""
    return J1 + J2 + m1 * (length + l1 / 2) ** 2 + m2 * (length + l1) ** 2


#: inertia of the rigid hopper about its own COM in flight (I_f, Eq. (4))
I_f = J1 + J2 + m1 * m2 / M * (l1 / 2) ** 2
#: inertia about the toe at touch-down (I_s, Sec. 3.2.4)
I_s = inertia_about_toe(l0)
#: toe -> COM distance with the leg at its limit (l_com)
r_c0 = leg_com_distance(l0)


@dataclass(frozen=True)
class Lagrangian:
    """M(q) qdd = rhs(q, qd, u) of one phase, plus its energy."""

    q: list
    dq: list
    mass: sp.Matrix
    rhs: sp.Matrix
    kinetic: sp.Expr
    potential: sp.Expr
    generalized_force: sp.Matrix

    @property
    def energy(self) -> sp.Expr:
        return self.kinetic + self.potential


def lagrange(T, V, q, dq, Q) -> Lagrangian:
    """Euler-Lagrange equations d/dt dT/dqd - dT/dq + dV/dq = Q in mass-matrix form."""
    qv, dqv = sp.Matrix(q), sp.Matrix(dq)
    p = sp.Matrix([sp.diff(T, v) for v in dq])
    mass = p.jacobian(dqv).applyfunc(sp.factor)
    coriolis = p.jacobian(qv) * dqv
    grad_T = sp.Matrix([sp.diff(T, v) for v in q])
    grad_V = sp.Matrix([sp.diff(V, v) for v in q])
    rhs = (sp.Matrix(Q) - coriolis + grad_T - grad_V).applyfunc(sp.expand)
    return Lagrangian(list(q), list(dq), mass, rhs, T, V, sp.Matrix(Q))


def _torso_and_leg_kinetic(r1, r2, v1, v2, w1, w2):
    return (m1 * v1.dot(v1) + m2 * v2.dot(v2) + J1 * w1**2 + J2 * w2**2) / 2


@cache
def stance() -> Lagrangian:
    """Stance, Eq. (2): q = [th1, th2, d]; toe a hinge, spring along the leg."""
    q, dq = [th1, th2, d], [dth1, dth2, dd]
    r1 = (d + l1 / 2) * e_r  # leg COM
    r2 = (d + l1) * e_r  # torso COM = hip
    v1 = r1.jacobian(q) * sp.Matrix(dq)
    v2 = r2.jacobian(q) * sp.Matrix(dq)
    T = sp.simplify(_torso_and_leg_kinetic(r1, r2, v1, v2, dth1, dth1 + dth2))
    V = g * (m1 * r1[1] + m2 * r2[1]) + K * (d - l0) ** 2 / 2
    # joint torque acts on the relative angle th2 only; thrust along d
    return lagrange(T, V, q, dq, [0, tau2, f])


@cache
def flight() -> Lagrangian:
    """Flight, Eq. (4): q = [th1, th2, x, y] with (x, y) the COM; leg locked at l0."""
    q, dq = [th1, th2, x, y], [dth1, dth2, dx, dy]
    # point masses relative to the COM, along the leg
    a1 = l0 + l1 / 2 - r_c0
    a2 = l0 + l1 - r_c0
    c = sp.Matrix([x, y])
    r1, r2 = c + a1 * e_r, c + a2 * e_r
    v1 = r1.jacobian(q) * sp.Matrix(dq)
    v2 = r2.jacobian(q) * sp.Matrix(dq)
    T = sp.simplify(_torso_and_leg_kinetic(r1, r2, v1, v2, dth1, dth1 + dth2))
    V = M * g * y
    return lagrange(T, V, q, dq, [0, tau2, 0, 0])


def com_from_stance(length=l0):
    """COM position and velocity relative to the toe in stance (Eq. (3))."""
    r = leg_com_distance(d)
    pos = r * e_r
    vel = pos.jacobian([th1, d]) * sp.Matrix([dth1, dd])
    return pos, vel


def liftoff_com_velocity():
    """(xdot, ydot) of the COM just after lift-off at d = l0, Eq. (3)."""
    _, vel = com_from_stance()
    return vel.subs(d, l0)


def touchdown_dth1():
    """th1dot just after the plastic touch-down, angular momentum about the toe
    conserved (Eq. (5), (12)); the joint is rigid during the impact (th2dot kept)."""
    xc, yc = r_c0 * sp.sin(th1), r_c0 * sp.cos(th1)  # COM relative to the toe
    H_before = I_f * dth1 + J2 * dth2 + M * (yc * dx - xc * dy)  # clockwise
    H_after_minus_joint = J2 * dth2  # the stance angular momentum is I_s dth1 + J2 dth2
    return sp.simplify((H_before - H_after_minus_joint) / I_s)


def touchdown_dd():
    """Radial velocity just after touch-down: the spring transmits no impulse."""
    return sp.sin(th1) * dx + sp.cos(th1) * dy


def angular_momentum_about_toe_stance():
    """H = I(d) th1dot + J2 th2dot about the toe in stance."""
    return inertia_about_toe(d) * dth1 + J2 * dth2


def angular_momentum_about_toe_flight(toe_x, toe_y=0):
    """Angular momentum (clockwise) of the flying hopper about a ground point."""
    return I_f * dth1 + J2 * dth2 + M * ((y - toe_y) * dx - (x - toe_x) * dy)
