"""The biped's derivation, one step per function (thesis Ch. 3-6, worksheets B.1-B.6).

Each function does ONE operation of the Maple worksheets -- a velocity by the
chain rule, an energy, a Hessian, a Christoffel sum, a cross product, a
Jacobian, a substitution, a coefficient extraction -- so that the notebooks
call them one at a time and display each result, and so that the library
(:mod:`.dynamics`, :mod:`.impact`, :mod:`.reduced`, :mod:`.transverse`) builds
its model from exactly the same steps: one derivation, not two.

Nothing here knows the biped's geometry; the model's modules pass in their
points, masses and coordinates.
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence

import sympy as sp


# ------------------------------------------------------------ B.1: Euler-Lagrange
def velocity(position: sp.Matrix, coords: Sequence, rates: Sequence) -> sp.Matrix:
    """d/dt of ``position`` by the chain rule: (d position / d coords) * rates (B.1's ``Do1x``...)."""
    return position.jacobian(sp.Matrix(coords)) * sp.Matrix(rates)


def kinetic_energy(velocities: Mapping[str, sp.Matrix], masses: Mapping[str, sp.Expr]) -> sp.Expr:
    """(3.5): K = sum_i m_i |v_i|^2 / 2 over the point masses."""
    return sum(masses[k] * (v.T * v)[0] / 2 for k, v in velocities.items())


def potential_energy(heights: Mapping[str, sp.Expr], masses: Mapping[str, sp.Expr], g: sp.Expr) -> sp.Expr:
    """(3.4): P = g sum_i m_i y_i (up to a constant)."""
    return g * sum(masses[k] * y for k, y in heights.items())


def shift_to_zero(expr: sp.Expr, at: Mapping) -> sp.Expr:
    """``expr - expr(at)``: fixes the constant of P (B.1's ``P0``) so that P(at) = 0."""
    return sp.expand(expr - expr.subs(at))


def mass_matrix_from_hessian(K: sp.Expr, rates: Sequence) -> sp.Matrix:
    """M(q) = d^2 K / d qdot^2 (B.1's ``m11 := diff(K0, Dq1, Dq1)``...)."""
    return sp.hessian(K, sp.Matrix(rates))


def christoffel_symbol(M: sp.Matrix, coords: Sequence, i: int, j: int, k: int) -> sp.Expr:
    """c_ijk = (dM_kj/dq_i + dM_ki/dq_j - dM_ij/dq_k) / 2, the Christoffel symbol of the first kind."""
    return (sp.diff(M[k, j], coords[i]) + sp.diff(M[k, i], coords[j]) - sp.diff(M[i, j], coords[k])) / 2


def coriolis_from_christoffel(M: sp.Matrix, coords: Sequence, rates: Sequence) -> sp.Matrix:
    """C(q, qdot) with C_kj = sum_i c_ijk qdot_i: the choice that makes dM/dt - 2C skew-symmetric."""
    n = len(coords)
    return sp.Matrix(n, n, lambda k, j: sum(christoffel_symbol(M, coords, i, j, k) * rates[i] for i in range(n)))


def gravity_vector(P: sp.Expr, coords: Sequence) -> sp.Matrix:
    """G(q) = dP/dq."""
    return sp.Matrix([sp.diff(P, qi) for qi in coords])


def time_derivative(expr, coords: Sequence, rates: Sequence):
    """d/dt of an expression (or matrix) of (coords, their rates) along the motion: chain rule."""
    return sum((sp.diff(expr, c) * r for c, r in zip(coords, rates)), sp.zeros(*expr.shape) if hasattr(expr, "shape") else 0)


def lagrange_equations(L: sp.Expr, coords: Sequence, rates: Sequence, accels: Sequence) -> sp.Matrix:
    """(3.6): d/dt dL/dqdot_j - dL/dq_j, with the time derivative written out by the chain rule."""
    out = []
    for qi, ri in zip(coords, rates):
        p = sp.diff(L, ri)
        out.append(sp.expand(time_derivative(p, [*coords, *rates], [*rates, *accels]) - sp.diff(L, qi)))
    return sp.Matrix(out)


# ------------------------------------------------------------ B.2: impact maps
def cross_z(r: sp.Matrix, v: sp.Matrix) -> sp.Expr:
    """z-component of r x v for planar vectors (the angular momentum (3.12) when v is a momentum)."""
    return r[0] * v[1] - r[1] * v[0]


def rotation_velocity(omega: sp.Expr, r: sp.Matrix) -> sp.Matrix:
    """omega e_z x r: the velocity of a point at r from a pivot, rotating at omega ((3.15))."""
    return sp.Matrix([-omega * r[1], omega * r[0]])


def angular_momentum(positions: Mapping[str, sp.Matrix], velocities: Mapping[str, sp.Matrix],
                     masses: Mapping[str, sp.Expr], about: sp.Matrix) -> sp.Expr:
    """(3.13): sum_i (r_i - about) x m_i v_i over the masses named in ``masses``."""
    return sum(cross_z(positions[k] - about, masses[k] * velocities[k]) for k in masses)


def coefficient_matrix(exprs: sp.Matrix, rates: Sequence) -> sp.Matrix:
    """The matrix Q of a vector linear in ``rates``: exprs = Q rates (its Jacobian), as in (3.17)."""
    return exprs.jacobian(sp.Matrix(rates))


def inverse_2x2(A: sp.Matrix) -> sp.Matrix:
    """A^-1 by the adjugate (closed form, no pivoting on symbolic entries)."""
    det = A[0, 0] * A[1, 1] - A[0, 1] * A[1, 0]
    return sp.Matrix([[A[1, 1], -A[0, 1]], [-A[1, 0], A[0, 0]]]) / det


def impact_matrix(Q_plus: sp.Matrix, Q_minus: sp.Matrix, relabel: sp.Matrix) -> sp.Matrix:
    """(3.18) then (3.33): P_q = relabel Q+^-1 Q-."""
    return relabel * inverse_2x2(Q_plus) * Q_minus


def contact_jacobian(point: sp.Matrix, coords: Sequence) -> sp.Matrix:
    """E = d Upsilon / dx (3.25): the Jacobian of the impacting point."""
    return point.jacobian(sp.Matrix(coords))


def impact_system(Mx: sp.Matrix, E: sp.Matrix, dx_minus: sp.Matrix) -> tuple[sp.Matrix, sp.Matrix]:
    """(3.27): [[Mx, -E^T], [E, 0]] [dx+; F] = [Mx dx-; 0]."""
    k = E.shape[0]
    A = sp.Matrix(sp.BlockMatrix([[Mx, -E.T], [E, sp.zeros(k, k)]]))
    return A, sp.Matrix([*(Mx * dx_minus), *([0] * k)])


# ------------------------------------------------------------ B.3-B.4: VHC
def on_constraint(expr, accel_subs: Mapping, rate_subs: Mapping, coord_subs: Mapping):
    """(4.2)-(4.3): substitute the constraint, accelerations first, then rates, then angles."""
    return expr.subs(accel_subs).subs(rate_subs).subs(coord_subs)


def reduced_coefficients(row: sp.Expr, ddtheta: sp.Symbol, dtheta: sp.Symbol) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """(4.4): alpha, beta, gamma of ``row = alpha ddtheta + beta dtheta^2 + gamma``."""
    e = sp.expand(row)
    alpha = e.coeff(ddtheta)
    rest = sp.expand(e - alpha * ddtheta)
    beta = rest.coeff(dtheta, 2)
    return alpha, beta, sp.expand(rest - beta * dtheta**2)


def linear_root(equation: sp.Expr, unknown: sp.Symbol) -> sp.Expr:
    """The root of an equation linear in ``unknown`` (k1 x + k0 = 0 -> -k0/k1), as (5.19) for phi''."""
    e = sp.expand(equation)
    k1, k0 = e.coeff(unknown, 1), e.coeff(unknown, 0)
    if sp.expand(e - k1 * unknown - k0) != 0:
        raise ValueError(f"the equation is not linear in {unknown}")
    return -k0 / k1


def polynomial_coefficients(expr: sp.Expr, var: sp.Symbol, degree: int) -> tuple[sp.Expr, ...]:
    """Coefficients (highest first) of ``expr`` as a polynomial of ``degree`` in ``var`` ((5.13): A, B, C)."""
    e = sp.expand(expr)
    return tuple(e.coeff(var, k) for k in range(degree, -1, -1))


# ------------------------------------------------------------ B.5-B.6: transverse linearization
def weighted_combination(rows: Sequence[Sequence[sp.Expr]], weights: Sequence[sp.Expr]) -> tuple[sp.Expr, ...]:
    """(6.11): sum_k mu_k (alpha_k, beta_k, gamma_k) for the weights mu_k (6.9)."""
    return tuple(sum(w * r[i] for w, r in zip(weights, rows)) for i in range(len(rows[0])))


def solve_accelerations(M: sp.Matrix, rhs: sp.Matrix) -> sp.Matrix:
    """M ddq = rhs solved for ddq (2x2, closed form)."""
    return inverse_2x2(M) * rhs


def linear_part(expr: sp.Expr, var: sp.Symbol, at: Mapping) -> sp.Expr:
    """d expr / d var evaluated at ``at`` (the entries g_y, h_y, ... of A(t) (6.21))."""
    return sp.diff(expr, var).subs(at)


def total_derivative(expr: sp.Expr, var: sp.Symbol, chain: Mapping[sp.Symbol, sp.Expr]) -> sp.Expr:
    """d expr / d var when the symbols of ``chain`` depend on var (chain: symbol -> its derivative)."""
    return sp.diff(expr, var) + sum(sp.diff(expr, s) * ds for s, ds in chain.items())


def normal_coefficient(d_theta: sp.Expr, d_dtheta: sp.Expr, dtheta: sp.Expr, ddtheta: sp.Expr) -> sp.Expr:
    """(6.18): the coefficient of Delta I, (grad X . n) / (grad I . n), with grad I from (6.19)."""
    return (-d_theta * ddtheta + d_dtheta * dtheta) / (2 * (dtheta**2 + ddtheta**2))


def update_jacobian(update: sp.Matrix, state: Sequence) -> sp.Matrix:
    """dF of (6.23): the Jacobian of the update law x+ = F(x-) (6.22)."""
    return update.jacobian(sp.Matrix(state))
