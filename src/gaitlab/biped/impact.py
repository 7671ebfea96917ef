"""Heel strike: the impact map derived twice, and the leg relabelling (3.32).

1. Conservation of angular momentum (3.12)-(3.18): about the impacting foot for
   the whole walker, and about the hip for the leg that lifts off (the old
   stance leg, mass m1: its only impulsive force acts at the hip).
2. Integration of the dynamics in excess coordinates (3.19)-(3.28), after
   Grizzle, Abba & Plestan: x = [q1, q2, z1, z2] with (z1, z2) the stance
   foot, the impulse F acting at the swing foot, and the new stance foot at rest.

Both give the post-impact rates in the *old* labels; relabelling swaps the legs:
q+ = P q-, dq+ = P dq+_old, so that (3.7) holds unchanged for the next step.
"""
from __future__ import annotations

from functools import cache

import numpy as np
import sympy as sp

from . import derivation as biped_derivation
from .dynamics import MASSES, a, b, dq1, dq2, l, m1, m2, mH, points, psi, q1, q2

P = sp.Matrix([[0, 1], [1, 0]])  # leg relabelling (3.32)
dq1p, dq2p = sp.symbols(r"{\dot{q}_1^+} {\dot{q}_2^+}", real=True)  # post-impact rates, old labels

# p6..p11 printed under (3.17)
P_IMPACT = {
    "p6": m1 * l**2 + mH * l**2 + m2 * b**2,
    "p7": m1 * a * l,
    "p8": m1 * a**2,
    "p9": m1 * a * b,
    "p10": m2 * l * b + mH * l**2 + m1 * l * b,
    "p11": m2 * a * b,
}


def velocities_before() -> dict[str, sp.Matrix]:
    """(3.15), left: the stance foot pinned, the masses' velocities from the flow."""
    return {k: biped_derivation.velocity(points()[k], [q1, q2], [dq1, dq2]) for k in MASSES}


def velocities_after() -> dict[str, sp.Matrix]:
    """(3.15), right, in the old labels: the old swing foot is the pivot, the old
    swing leg rotates about it at dq2+, the old stance leg about the hip at dq1+."""
    pts = points()
    v_hip = biped_derivation.rotation_velocity(dq2p, pts["hip"] - pts["swing_foot"])
    return {
        "hip": v_hip,
        "m2": biped_derivation.rotation_velocity(dq2p, pts["m2"] - pts["swing_foot"]),
        "m1": v_hip + biped_derivation.rotation_velocity(dq1p, pts["m1"] - pts["hip"]),
    }


def printed_impact_velocities() -> tuple[dict[str, sp.Matrix], dict[str, sp.Matrix]]:
    """(3.15) as printed, v- and v+ in the old labels (the z-axis cross products written out)."""
    def w_cross(w, rx, ry):  # [0, 0, w] x [rx, ry, 0], planar part
        return sp.Matrix([-w * ry, w * rx])
    vH_m = w_cross(dq1, l * sp.sin(-q1), l * sp.cos(-q1))
    vH_p = w_cross(dq2p, -l * sp.sin(q2), l * sp.cos(q2))
    minus = {"hip": vH_m, "m1": w_cross(dq1, b * sp.sin(-q1), b * sp.cos(-q1)),
             "m2": vH_m + w_cross(dq2, a * sp.sin(q2), -a * sp.cos(q2))}
    plus = {"hip": vH_p, "m1": vH_p + w_cross(dq1p, -a * sp.sin(-q1), -a * sp.cos(-q1)),
            "m2": w_cross(dq2p, -b * sp.sin(q2), b * sp.cos(q2))}
    return minus, plus


def conserved_momenta(velocities: dict[str, sp.Matrix]) -> sp.Matrix:
    """[L_biped about the impacting foot (3.13), L of the lifting leg about the hip (3.16)]."""
    pts = points()
    whole = biped_derivation.angular_momentum(pts, velocities, MASSES, about=pts["swing_foot"])
    leg = biped_derivation.angular_momentum(pts, velocities, {"m1": m1}, about=pts["hip"])
    return sp.Matrix([whole, leg])


def _tidy(e: sp.Expr) -> sp.Expr:
    return sp.factor(sp.trigsimp(sp.expand(e)))


@cache
def momentum_matrices() -> tuple[sp.Matrix, sp.Matrix]:
    """Q+ and Q- of (3.17): [L_biped about the new foot, L_old-stance-leg about the hip].

    Q+ acts on the post-impact rates [dq1+, dq2+] in the old labels (before
    relabelling), Q- on the pre-impact rates.
    """
    Qp = biped_derivation.coefficient_matrix(conserved_momenta(velocities_after()), [dq1p, dq2p]).applyfunc(_tidy)
    Qm = biped_derivation.coefficient_matrix(conserved_momenta(velocities_before()), [dq1, dq2]).applyfunc(_tidy)
    return Qp, Qm


def printed_momentum_matrices(variant: str = "text") -> tuple[sp.Matrix, sp.Matrix]:
    """Q+ and Q- as printed: ``text`` = (3.17); ``matlab`` = the Q- of Sec. 3.6's impact_map."""
    p = P_IMPACT
    c12 = sp.cos(q1 - q2)
    Qp = sp.Matrix([[p["p8"] - p["p7"] * c12, -p["p7"] * c12 + p["p6"]], [p["p8"], -p["p7"] * c12]])
    q11 = p["p10"] * c12 if variant == "text" else p["p10"] * c12 - p["p9"]
    Qm = sp.Matrix([[q11, -p["p11"]], [-p["p9"], 0]])
    return Qp, Qm


@cache
def impact_matrix_momentum() -> sp.Matrix:
    """P_q(q) of (3.33)-(3.34): dq+ = P Q+^-1 Q- dq-, relabelled."""
    Qp, Qm = momentum_matrices()
    return biped_derivation.impact_matrix(Qp, Qm, P)


z1, z2 = sp.symbols("z_1 z_2", real=True)
dz1, dz2 = sp.symbols(r"\dot{z}_1 \dot{z}_2", real=True)
X_EXCESS = (q1, q2, z1, z2)  # (3.19)
DX_EXCESS = (dq1, dq2, dz1, dz2)


def excess_mass_matrix() -> sp.Matrix:
    """M_x of (3.22): the Hessian of K in all four rates of x = [q1, q2, z1, z2]."""
    pts = points(q1, q2, origin=(z1, z2))
    K = biped_derivation.kinetic_energy({k: biped_derivation.velocity(pts[k], X_EXCESS, DX_EXCESS) for k in MASSES}, MASSES)
    return sp.simplify(biped_derivation.mass_matrix_from_hessian(K, DX_EXCESS))


def excess_contact_jacobian() -> sp.Matrix:
    """E = dUpsilon/dx of (3.25), Upsilon (3.23) the swing foot."""
    return sp.simplify(biped_derivation.contact_jacobian(points(q1, q2, origin=(z1, z2))["swing_foot"], X_EXCESS))


@cache
def excess_coordinates() -> tuple[sp.Matrix, sp.Matrix]:
    """M_x (3.22) and E = dUpsilon/dx (3.25) of the dynamics in x = [q1, q2, z1, z2] (3.19)."""
    return excess_mass_matrix(), excess_contact_jacobian()


def printed_excess_coordinates() -> tuple[sp.Matrix, sp.Matrix]:
    """M_x (3.22) and E (3.25) as printed (m1 = m2 = m)."""
    c1, s1, c2, s2 = sp.cos(q1), sp.sin(q1), sp.cos(q2), sp.sin(q2)
    k = mH * l + m1 * b + m2 * l
    Mx = sp.Matrix([
        [mH * l**2 + m1 * b**2 + m2 * l**2, -m2 * a * l * sp.cos(q1 - q2), -c1 * k, -s1 * k],
        [-m2 * a * l * sp.cos(q1 - q2), m2 * a**2, m2 * a * c2, m2 * a * s2],
        [-c1 * k, m2 * a * c2, m1 + m2 + mH, 0],
        [-s1 * k, m2 * a * s2, 0, m1 + m2 + mH]])
    E = sp.Matrix([[-l * c1, l * c2, 1, 0], [-l * s1, l * s2, 0, 1]])
    return Mx, E


def impact_system() -> tuple[sp.Matrix, sp.Matrix]:
    """The linear system (3.27) with dz- = 0: ``A [dx+; F] = rhs`` (symbolic)."""
    Mx, E = excess_coordinates()
    return biped_derivation.impact_system(Mx, E, sp.Matrix([dq1, dq2, 0, 0]))


@cache
def _impact_system_numeric():
    from .dynamics import g, m
    A, rhs = impact_system()
    args = (q1, q2, dq1, dq2, m, mH, a, b, g, psi)
    return sp.lambdify(args, A, "numpy", cse=True), sp.lambdify(args, rhs, "numpy", cse=True)


def impact_map_excess(x_minus, params) -> tuple[np.ndarray, np.ndarray]:
    """(3.28) solved numerically: relabelled post-impact state and the impulse F = [Fx, Fy] (N s).

    ``x_minus`` = [q1, q2, dq1, dq2] just before impact; ``params`` = (m, mH, a, b, g, psi).
    """
    fa, fr = _impact_system_numeric()
    args = (*x_minus, *params)
    sol = np.linalg.solve(np.asarray(fa(*args), float), np.asarray(fr(*args), float).reshape(-1))
    dq_old, F = sol[0:2], sol[4:6]
    q_minus = np.asarray(x_minus[:2], float)
    return np.concatenate([q_minus[::-1], dq_old[::-1]]), F


@cache
def _momentum_map_numeric():
    from .dynamics import g, m
    args = (q1, q2, dq1, dq2, m, mH, a, b, g, psi)
    return sp.lambdify(args, impact_matrix_momentum() * sp.Matrix([dq1, dq2]), "numpy", cse=True)


def impact_map_momentum(x_minus, params) -> np.ndarray:
    """(3.32)-(3.33) numerically: the relabelled post-impact state [q+, dq+]."""
    dqp = np.asarray(_momentum_map_numeric()(*x_minus, *params), float).reshape(-1)
    return np.concatenate([np.asarray(x_minus[:2], float)[::-1], dqp])


def slope_normal() -> sp.Matrix:
    """Outward unit normal of the slope surface (descending towards +x)."""
    return sp.Matrix([sp.sin(psi), sp.cos(psi)])
