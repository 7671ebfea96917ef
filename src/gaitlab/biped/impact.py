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

from .dynamics import a, b, dq1, dq2, kinetic_energy, l, m1, m2, mH, points, psi, q1, q2

P = sp.Matrix([[0, 1], [1, 0]])  # leg relabelling (3.32)
dq1p, dq2p = sp.symbols("dq1p dq2p", real=True)  # post-impact rates, old labels

# p6..p11 printed under (3.17)
P_IMPACT = {
    "p6": m1 * l**2 + mH * l**2 + m2 * b**2,
    "p7": m1 * a * l,
    "p8": m1 * a**2,
    "p9": m1 * a * b,
    "p10": m2 * l * b + mH * l**2 + m1 * l * b,
    "p11": m2 * a * b,
}


def _cross_z(r: sp.Matrix, v: sp.Matrix) -> sp.Expr:
    return r[0] * v[1] - r[1] * v[0]


def _omega_cross(w, r: sp.Matrix) -> sp.Matrix:
    return sp.Matrix([-w * r[1], w * r[0]])


@cache
def momentum_matrices() -> tuple[sp.Matrix, sp.Matrix]:
    """Q+ and Q- of (3.17): [L_biped about the new foot, L_old-stance-leg about the hip].

    Q+ acts on the post-impact rates [dq1+, dq2+] in the old labels (before
    relabelling), Q- on the pre-impact rates.
    """
    pts = points()
    foot = pts["swing_foot"]
    qv, rates = [q1, q2], [dq1, dq2]
    # before: stance foot pinned, velocities from the flow
    v_minus = {k: points()[k].jacobian(sp.Matrix(qv)) * sp.Matrix(rates) for k in ("m1", "hip", "m2")}
    # after: the old swing foot is the pivot; old swing leg rotates at dq2p about it,
    # old stance leg rotates at dq1p about the hip
    v_hip = _omega_cross(dq2p, pts["hip"] - foot)
    v_plus = {
        "hip": v_hip,
        "m2": _omega_cross(dq2p, pts["m2"] - foot),
        "m1": v_hip + _omega_cross(dq1p, pts["m1"] - pts["hip"]),
    }
    mass = {"m1": m1, "hip": mH, "m2": m2}

    def momenta(v):
        whole = sum(_cross_z(pts[k] - foot, mass[k] * v[k]) for k in mass)
        leg = _cross_z(pts["m1"] - pts["hip"], m1 * v["m1"])
        return sp.Matrix([whole, leg])

    Lp, Lm = momenta(v_plus), momenta(v_minus)
    Qp = Lp.jacobian(sp.Matrix([dq1p, dq2p])).applyfunc(lambda e: sp.factor(sp.trigsimp(sp.expand(e))))
    Qm = Lm.jacobian(sp.Matrix([dq1, dq2])).applyfunc(lambda e: sp.factor(sp.trigsimp(sp.expand(e))))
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
    det = Qp[0, 0] * Qp[1, 1] - Qp[0, 1] * Qp[1, 0]
    Qp_inv = sp.Matrix([[Qp[1, 1], -Qp[0, 1]], [-Qp[1, 0], Qp[0, 0]]]) / det
    return P * Qp_inv * Qm


z1, z2, dz1, dz2 = sp.symbols("z1 z2 dz1 dz2", real=True)


@cache
def excess_coordinates() -> tuple[sp.Matrix, sp.Matrix]:
    """M_x (3.22) and E = dUpsilon/dx (3.25) of the dynamics in x = [q1, q2, z1, z2] (3.19)."""
    K = kinetic_energy(coords=(q1, q2), rates=(dq1, dq2), origin=(z1, z2))
    # kinetic_energy differentiates along q only; redo it along all four coordinates
    x = sp.Matrix([q1, q2, z1, z2])
    dx = sp.Matrix([dq1, dq2, dz1, dz2])
    pts = points(q1, q2, origin=(z1, z2))
    mass = {"m1": m1, "hip": mH, "m2": m2}
    K = sum(mm * ((pts[k].jacobian(x) * dx).T * (pts[k].jacobian(x) * dx))[0] / 2 for k, mm in mass.items())
    Mx = sp.simplify(sp.hessian(K, dx))
    upsilon = pts["swing_foot"]  # (3.23)
    E = sp.simplify(upsilon.jacobian(x))
    return Mx, E


def impact_system() -> tuple[sp.Matrix, sp.Matrix]:
    """The linear system (3.27) with dz- = 0: ``A [dx+; F] = rhs`` (symbolic)."""
    Mx, E = excess_coordinates()
    dxm = sp.Matrix([dq1, dq2, 0, 0])
    A = sp.Matrix(sp.BlockMatrix([[Mx, -E.T], [E, sp.zeros(2, 2)]]))
    rhs = sp.Matrix([*(Mx * dxm), 0, 0])
    return A, rhs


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
