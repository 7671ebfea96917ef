"""Method (a) of stability: the transverse linearization and Xi (Chapter 6, B.5-B.6).

Continuous part (6.3)-(6.21).  With theta = q1, y = q2 - phi(theta), the
equations of motion become theta'' = ghat, y'' = h (6.6)-(6.8), phi'' being the
orbit's f0 (5.19).  The weights mu1 = p3, mu2 = p2 cos(theta - phi) (6.9) give
alpha0 theta'' + beta0 theta'^2 + gamma0 = g(theta, theta', y, y') (6.12);
because these weights cancel y'' exactly, g vanishes identically on y = y' = 0,
so g_I = 0.  A(t) is (6.21) with the directional derivatives (6.18).

Discrete part (6.22)-(6.39): dF is the Jacobian of the update law (6.23),
L(t) (6.30), m(t) (6.31), n- (6.25), and the projections (6.35), (6.36).
Xi = P+ dF P- Phi(T) (6.42).

Everything is derived symbolically here, lambdified, and evaluated along the
orbit obtained by integrating phi'' = f0 and (6.10) together in time.
"""
from __future__ import annotations

from functools import cache

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

from . import derivation as biped_derivation
from . import dynamics as biped_dynamics
from . import reduced
from .gaitrel import Gait
from .impact import P as PERM
from .impact import impact_matrix_momentum

theta, dtheta, ddtheta = reduced.theta, reduced.dtheta, reduced.ddtheta
phi, dphi, ddphi, E0 = reduced.phi, reduced.dphi, reduced.ddphi, reduced.E0
y, dy = sp.symbols(r"y \dot{y}", real=True)
PARAMS = (biped_dynamics.m, biped_dynamics.mH, biped_dynamics.a, biped_dynamics.b, biped_dynamics.g, biped_dynamics.psi)
p1, p2, p3, p4, p5 = reduced.p1, reduced.p2, reduced.p3, reduced.p4, reduced.p5
dddphi = sp.Symbol(r"{\phi'''}", real=True)


@cache
def weighted_abg() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """alpha0, beta0, gamma0 of (6.11) from the weights (6.9)."""
    (a1, b1, g1), (a2, b2, g2) = reduced.alpha_beta_gamma()
    return tuple(sp.simplify(e) for e in biped_derivation.weighted_combination(((a1, b1, g1), (a2, b2, g2)), weights()))


def weights() -> tuple[sp.Expr, sp.Expr]:
    """mu1, mu2 of (6.9): they cancel ddy from the weighted sum of the two rows."""
    return p3, p2 * sp.cos(theta - phi)


def printed_weighted_abg() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """(6.11) as printed."""
    c, s = sp.cos(theta - phi), sp.sin(theta - phi)
    return (p1 * p3 - p2 * c**2, p2 * s * (p2 * c - p3 * dphi**2), p2 * p5 * c * sp.sin(phi) - p3 * p4 * sp.sin(theta))


#: (6.3)-(6.4): q1 = theta, q2 = y + phi(theta), dq2 = dy + phi' dtheta
ERROR_COORDINATES = {biped_dynamics.q1: theta, biped_dynamics.q2: y + phi,
                     biped_dynamics.dq1: dtheta, biped_dynamics.dq2: dy + dphi * dtheta}


def accelerations_in_error_coordinates() -> sp.Matrix:
    """ddq = M^-1 (-C dq - G) of (3.7), written in (theta, y) (6.3)-(6.4)."""
    M, C, G = biped_dynamics.euler_lagrange()
    return biped_derivation.solve_accelerations(M.subs(ERROR_COORDINATES), (-(C * biped_dynamics.dq + G)).subs(ERROR_COORDINATES))


def error_dynamics() -> tuple[sp.Expr, sp.Expr]:
    """ghat and h of (6.6)-(6.8) as functions of (theta, dtheta, y, dy, phi, dphi, ddphi)."""
    dd1, dd2 = accelerations_in_error_coordinates()
    return dd1, dd2 - ddphi * dtheta**2 - dphi * dd1  # (6.5): ddy = ddq2 - phi'' dtheta^2 - phi' ddtheta


#: phi, phi', phi'' depend on theta along the orbit: their theta-derivatives
ALONG_ORBIT = {phi: dphi, dphi: ddphi, ddphi: dddphi}


@cache
def linearization_coefficients() -> dict[str, sp.Expr]:
    """alpha0, beta0, gamma0, g, g_y, g_dy, h_I, h_y, h_dy as expressions of
    (theta, dtheta, ddtheta, phi, dphi, ddphi, dddphi)."""
    a0, b0, c0 = weighted_abg()
    ghat, h = error_dynamics()
    g_ = a0 * ghat + b0 * dtheta**2 + c0  # (6.13)
    at0 = {y: 0, dy: 0}
    h0 = h.subs(at0)
    return {
        "alpha0": a0, "beta0": b0, "gamma0": c0,
        "g0": g_.subs(at0),
        "g_y": biped_derivation.linear_part(g_, y, at0), "g_dy": biped_derivation.linear_part(g_, dy, at0),
        "h_I": biped_derivation.normal_coefficient(biped_derivation.total_derivative(h0, theta, ALONG_ORBIT),
                                                   sp.diff(h0, dtheta), dtheta, ddtheta),  # (6.18) for h
        "h_y": biped_derivation.linear_part(h, y, at0), "h_dy": biped_derivation.linear_part(h, dy, at0),
    }


STATE = (biped_dynamics.q1, biped_dynamics.q2, biped_dynamics.dq1, biped_dynamics.dq2)


def update_law(Pq: sp.Matrix) -> sp.Matrix:
    """(6.22): x+ = F(x-) = [P q-, P_q(q-) dq-], the relabelling and the impact map."""
    return sp.Matrix([*(PERM * biped_dynamics.q), *(Pq * biped_dynamics.dq)])


@cache
def _dF_printed():
    """dF (6.23) built from the printed (3.17)/(3.34) Q- (the erratum), for the comparison only."""
    from .impact import printed_momentum_matrices
    Qp, Qm = printed_momentum_matrices("text")
    dF = biped_derivation.update_jacobian(update_law(biped_derivation.impact_matrix(Qp, Qm, PERM)), STATE)
    return sp.lambdify((*STATE, *PARAMS), dF.tolist(), modules="math", cse=True)


@cache
def _compiled():
    co = linearization_coefficients()
    args = (theta, dtheta, ddtheta, phi, dphi, ddphi, dddphi, *PARAMS)
    names = ["alpha0", "beta0", "gamma0", "g_y", "g_dy", "h_I", "h_y", "h_dy"]
    coeffs = sp.lambdify(args, [co[k] for k in names], modules="math", cse=True)
    dF = biped_derivation.update_jacobian(update_law(impact_matrix_momentum()), STATE)
    dF = sp.lambdify((*STATE, *PARAMS), dF.tolist(), modules="math", cse=True)
    return names, coeffs, dF


def _A(vals) -> np.ndarray:
    al, be, _ga, gy, gdy, hI, hy, hdy, dth = vals
    mu = 2 * dth / al
    return np.array([[-mu * be, mu * gy, mu * gdy],  # g_I = 0 (g vanishes on y = dy = 0)
                     [0.0, 0.0, 1.0],
                     [hI, hy, hdy]])


def L_matrix(dth, ddth, dph, ddph) -> np.ndarray:
    """(6.30)."""
    return np.array([[-2 * ddth, 0, 2 * dth, 0], [-dph, 1, 0, 0], [-ddph * dth, 0, -dph, 1]])


def m_vector(dth, ddth, dph, ddph) -> np.ndarray:
    """(6.31): the flow along the orbit."""
    return np.array([dth, dph * dth, ddth, ddph * dth**2 + dph * ddth])


def xi_matrix(gait: Gait, p, variant: str = "text", impact_matrix: str = "derived") -> tuple[np.ndarray, dict]:
    """Xi of (6.42) for the symmetric gait ``gait`` at parameters p = (m, mH, a, b, g, psi).

    ``variant = "text"`` uses P- of (6.35); ``"maple"`` uses the worksheet B.6's
    (I - m m^T / (m^T n-)) in its place.  ``impact_matrix = "printed"`` builds dF
    from the printed (3.17) instead of the derived Q- (comparison only).
    """
    if impact_matrix not in ("derived", "printed"):
        raise ValueError(f"impact_matrix = {impact_matrix!r} is outside its valid range {{'derived', 'printed'}}")
    from .gaitrel import Relations
    rel = Relations(p)
    names, coeffs, dF = _compiled()
    psi = p[-1]
    n_rhs = [0]

    def orbit_terms(th, dth, ph, dph):
        ddph = rel.f0(th, ph, dph, gait.E0)
        dfth, dfph, dfdph, _ = rel.df0(th, ph, dph, gait.E0)
        dddph = dfth + dfph * dph + dfdph * ddph
        al, be, ga = coeffs(th, dth, 0.0, ph, dph, ddph, dddph, *p)[:3]
        ddth = -(be * dth**2 + ga) / al  # (6.10)
        vals = coeffs(th, dth, ddth, ph, dph, ddph, dddph, *p)
        return ddth, ddph, vals

    def rhs(_t, z):
        n_rhs[0] += 1
        th, dth, ph, dph = z[:4]
        ddth, ddph, vals = orbit_terms(th, dth, ph, dph)
        Phi = z[4:].reshape(3, 3)
        A = _A([*vals, dth])
        return np.concatenate([[dth, ddth, dph * dth, ddph * dth], (A @ Phi).ravel()])

    def reach_c(_t, z):
        return z[0] - gait.c
    reach_c.terminal, reach_c.direction = True, -1.0
    z0 = np.concatenate([[gait.a, gait.b, gait.e, gait.f / gait.b], np.eye(3).ravel()])
    sol = solve_ivp(rhs, (0.0, 5.0), z0, method="DOP853", rtol=1e-12, atol=1e-12, events=[reach_c])
    if sol.status != 1:
        raise RuntimeError("the reduced dynamics (6.10) did not reach theta = c")
    T = sol.t_events[0][0]
    zT = sol.y_events[0][0]
    PhiT = zT[4:].reshape(3, 3)
    th, dth, ph, dph = zT[:4]
    ddth, ddph, _ = orbit_terms(th, dth, ph, dph)
    Lm, mm = L_matrix(dth, ddth, dph, ddph), m_vector(dth, ddth, dph, ddph)
    n_minus = np.array([-np.sin(th + psi), np.sin(ph + psi), 0, 0])  # (6.25)
    inv = np.linalg.inv(np.vstack([Lm, mm]))
    sel = np.vstack([np.eye(3), np.zeros((1, 3))])
    if variant == "text":
        proj = np.eye(4) - np.outer(mm, n_minus) / (mm @ n_minus)  # (6.35)
    elif variant == "maple":
        proj = np.eye(4) - np.outer(mm, mm) / (mm @ n_minus)  # worksheet B.6
    else:
        raise ValueError(f"variant = {variant!r} is outside its valid range {{'text', 'maple'}}")
    P_minus = proj @ inv @ sel
    x_minus = np.array([th, ph, dth, dph * dth])
    dF_num = np.array((dF if impact_matrix == "derived" else _dF_printed())(*x_minus, *p))
    # after the impact: the orbit's start
    th0, dth0, ph0, dph0 = gait.a, gait.b, gait.e, gait.f / gait.b
    ddth0, ddph0, _ = orbit_terms(th0, dth0, ph0, dph0)
    Lp, mp = L_matrix(dth0, ddth0, dph0, ddph0), m_vector(dth0, ddth0, dph0, ddph0)
    n_plus = np.array([np.sin(th + psi), -np.sin(ph + psi), 0, 0])  # (6.27)
    P_plus = Lp @ (np.eye(4) - np.outer(mp, n_plus) / (mp @ n_plus))  # (6.36)
    Xi = P_plus @ dF_num @ P_minus @ PhiT
    return Xi, {"T": T, "Phi": PhiT, "P_minus": P_minus, "P_plus": P_plus, "dF": dF_num,
                "x_minus": x_minus, "n_rhs": n_rhs[0],
                "orbit_end_error": float(np.max(np.abs(x_minus - np.array(gait.x_minus))))}


def printed_projections(xm, xm_dd, xp, xp_dd, psi) -> tuple[np.ndarray, np.ndarray]:
    """(6.37) as printed: P- and P+ from the pre/post-impact states and accelerations."""
    q1, q2, d1, d2 = xm
    dd1, dd2 = xm_dd
    den = d1 * np.sin(q1 + psi) - d2 * np.sin(q2 + psi)
    Pm = np.array([
        [0, d1 * np.sin(q2 + psi) / den, 0],
        [0, d1 * np.sin(q1 + psi) / den, 0],
        [1 / (2 * d1), dd1 * np.sin(q2 + psi) / den, 0],
        [d2 / (2 * d1**2), dd2 * np.sin(q2 + psi) / den, 1]])
    _, _, e1, e2 = xp
    f1, f2 = xp_dd
    Pp = np.array([
        [-2 * f1, 0, 2 * e1, 0],
        [-e2 / e1, 1, 0, 0],
        [(e2 * f1 - e1 * f2) / e1**2, 0, -e2 / e1, 1]])
    return Pm, Pp


def A_entries(th, dth, ddth, ph, dph, ddph, dddph, p) -> np.ndarray:
    """A(t) of (6.21) at one point of an orbit (for comparisons with the printed code)."""
    _, coeffs, _ = _compiled()
    vals = coeffs(th, dth, ddth, ph, dph, ddph, dddph, *p)
    return _A([*vals, dth])


def printed_a11_a13(th, dth, ph, dph, p) -> tuple[float, float]:
    """a11 and a13 of transverse_linearization_continuous.m (Appendix C.4), as printed."""
    m, mH, a, b, g, _ = p
    l = a + b
    p1, p2, p3 = mH * l**2 + m * b**2 + m * l**2, m * l * a, m * a**2
    c, s = np.cos(-th + ph), np.sin(-th + ph)
    a11 = -2 * dth / (p1 * p3 - c**2 * p2**2) * s * p2 * (dph**2 * p3 - p2 * c)
    a13 = 4 * dth**2 / (-p1 * p3 + c**2 * p2**2) * s * p2 * dph * p3
    return a11, a13
