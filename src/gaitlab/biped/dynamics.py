"""Compass-gait biped: kinematics and Euler-Lagrange equations, derived in sympy.

Frames and angles (thesis Sec. 3.2-3.3, Figs. 3.1-3.2).  The stance foot is the
origin, x is horizontal (the walker moves towards +x, down the slope), y is
vertical.  Both angles are absolute and counter-clockwise:

* ``q1`` (stance) is the angle of the stance leg: the hip is at
  ``l (-sin q1, cos q1)``;
* ``q2`` (swing) is the angle of the swing leg: its foot is at
  ``hip + l (sin q2, -cos q2)``.

Point masses: ``m1`` on the stance leg at distance ``b`` from its foot, ``mH``
at the hip, ``m2`` on the swing leg at distance ``a`` from the hip (Table 1,
m1 = m2 = m).  The slope descends towards +x at the angle ``psi``.
"""
from __future__ import annotations

import sympy as sp

from . import derivation as biped_derivation

# generalized coordinates (3.7): q = [q1 (stance), q2 (swing)]
# LaTeX names, so that every printed expression reads as the thesis' (the C and
# FMU names come from the State/Parameter declarations, not from these)
q1, q2 = sp.symbols("q_1 q_2", real=True)
dq1, dq2 = sp.symbols(r"\dot{q}_1 \dot{q}_2", real=True)
ddq1, ddq2 = sp.symbols(r"\ddot{q}_1 \ddot{q}_2", real=True)
q = sp.Matrix([q1, q2])
dq = sp.Matrix([dq1, dq2])
ddq = sp.Matrix([ddq1, ddq2])

# physical parameters (Table 1); m = m1 = m2
m, mH, a, b, g = sp.symbols("m m_H a b g", positive=True)
psi = sp.Symbol(r"\psi", positive=True)  # slope angle (rad)
m1 = m2 = m
l = a + b

# the constant parameters p1..p5 printed under (3.10)
P_EOM = {
    "p1": mH * l**2 + m1 * b**2 + m2 * l**2,
    "p2": m2 * l * a,
    "p3": m2 * a**2,
    "p4": (m1 * b + m2 * l + mH * l) * g,
    "p5": m2 * a * g,
}


def unit(angle) -> sp.Matrix:
    """Unit vector from a hip towards a foot for a leg at ``angle`` (CCW from the downward vertical)."""
    return sp.Matrix([sp.sin(angle), -sp.cos(angle)])


def points(qa=q1, qb=q2, origin=(0, 0)) -> dict[str, sp.Matrix]:
    """Positions (3.3) of the stance foot, the three point masses and the swing foot."""
    foot = sp.Matrix(origin)
    hip = foot - l * unit(qa)
    return {
        "stance_foot": foot,
        "m1": foot - b * unit(qa),
        "hip": hip,
        "m2": hip + a * unit(qb),
        "swing_foot": hip + l * unit(qb),
    }


MASSES = {"m1": m1, "hip": mH, "m2": m2}


def mass_velocities(coords=(q1, q2), rates=(dq1, dq2), origin=(0, 0)) -> dict[str, sp.Matrix]:
    """(3.15): the velocities of the three point masses, by the chain rule."""
    pts = points(coords[0], coords[1], origin)
    return {k: biped_derivation.velocity(pts[k], coords, rates) for k in MASSES}


def kinetic_energy(coords=(q1, q2), rates=(dq1, dq2), origin=(0, 0)) -> sp.Expr:
    """(3.5): translational kinetic energy of the three point masses."""
    return biped_derivation.kinetic_energy(mass_velocities(coords, rates, origin), MASSES)


def potential_energy(qa=q1, qb=q2) -> sp.Expr:
    """(3.4): gravity, zero with both legs vertical (the constant of B.1's P0)."""
    pts = points(qa, qb)
    pe = biped_derivation.potential_energy({k: pts[k][1] for k in MASSES}, MASSES, g)
    return biped_derivation.shift_to_zero(pe, {qa: 0, qb: 0})


def mass_matrix() -> sp.Matrix:
    """M(q) of (3.8): the Hessian of K in dq."""
    return sp.simplify(biped_derivation.mass_matrix_from_hessian(kinetic_energy(), dq))


def coriolis_matrix(M: sp.Matrix | None = None) -> sp.Matrix:
    """C(q, dq) of (3.9) from the Christoffel symbols of M."""
    M = mass_matrix() if M is None else M
    return biped_derivation.coriolis_from_christoffel(M, q, dq).applyfunc(sp.simplify)


def gravity_vector() -> sp.Matrix:
    """G(q) of (3.10) = dP/dq."""
    return sp.simplify(biped_derivation.gravity_vector(potential_energy(), q))


def euler_lagrange() -> tuple[sp.Matrix, sp.Matrix, sp.Matrix]:
    """M(q), C(q, dq), G(q) of (3.7): the three steps above, for the library.

    C is built from the Christoffel symbols of M, so that dM/dt - 2C is skew.
    """
    M = mass_matrix()
    return M, coriolis_matrix(M), gravity_vector()


def lagrange_residual() -> sp.Matrix:
    """d/dt dL/ddq - dL/dq written with ddq: the raw Euler-Lagrange equations (3.6)."""
    return biped_derivation.lagrange_equations(kinetic_energy() - potential_energy(), q, dq, ddq)


def printed_frame_origins() -> dict[str, sp.Matrix]:
    """(3.3) as B.1 computes it: the frame origins from the worksheet's homogeneous
    transformations H01, H1h, H02, H2e (an independent route to :func:`points`)."""
    c, s_ = sp.cos, sp.sin
    H01 = sp.Matrix([[c(-q1), s_(-q1), 0, s_(-q1) * b], [-s_(-q1), c(-q1), 0, c(-q1) * b], [0, 0, 1, 0], [0, 0, 0, 1]])
    H1h = sp.Matrix([[1, 0, 0, 0], [0, 1, 0, a], [0, 0, 1, 0], [0, 0, 0, 1]])
    H02 = sp.Matrix([[c(q2), -s_(q2), 0, l * s_(-q1) + a * s_(q2)], [s_(q2), c(q2), 0, l * c(-q1) - a * c(q2)],
                     [0, 0, 1, 0], [0, 0, 0, 1]])
    H2e = sp.Matrix([[1, 0, 0, 0], [0, 1, 0, -b], [0, 0, 1, 0], [0, 0, 0, 1]])
    origin = sp.Matrix([0, 0, 0, 1])
    frames = {"m1": H01, "hip": H01 * H1h, "m2": H02, "swing_foot": H02 * H2e}
    return {k: (H * origin)[:2, 0] for k, H in frames.items()}


def printed_eom(p: dict[str, sp.Expr] = P_EOM) -> tuple[sp.Matrix, sp.Matrix, sp.Matrix]:
    """(3.8)-(3.10) as printed, with the p1..p5 of the thesis."""
    c12, s12 = sp.cos(q1 - q2), sp.sin(q1 - q2)
    M = sp.Matrix([[p["p1"], -p["p2"] * c12], [-p["p2"] * c12, p["p3"]]])
    C = sp.Matrix([[0, -p["p2"] * dq2 * s12], [p["p2"] * dq1 * s12, 0]])
    G = sp.Matrix([-p["p4"] * sp.sin(q1), p["p5"] * sp.sin(q2)])
    return M, C, G


def energy() -> sp.Expr:
    """Total energy (4.7), zero potential with both legs vertical."""
    return kinetic_energy() + potential_energy()


def switching_function(qa=q1, qb=q2) -> sp.Expr:
    """H(q) of (3.31): proportional to the swing foot's height above the slope."""
    return sp.cos(qa + psi) - sp.cos(qb + psi)


def swing_foot_clearance(qa=q1, qb=q2) -> sp.Expr:
    """Distance of the swing foot above the slope surface, measured along the slope normal."""
    foot = points(qa, qb)["swing_foot"]
    normal = sp.Matrix([sp.sin(psi), sp.cos(psi)])
    return (foot.T * normal)[0]


def hip_height(qa=q1) -> sp.Expr:
    """Distance of the hip above the slope surface (along the normal)."""
    hip = points(qa, q2)["hip"]
    return (hip.T * sp.Matrix([sp.sin(psi), sp.cos(psi)]))[0]
