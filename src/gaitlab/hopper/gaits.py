"""The four gaits of Sec. 5 on the paper's linear maps: hop map, fixed point
(14)-(18), and flight gains K_f by pole placement on A-bar_fix (Sec. 4.1.1.1).

The hop map applies (11), (12), (9), (10) in turn with every matrix evaluated
at the state it acts on (the recursive calculation of Sec. 3.3.1).  The
Poincare-section state is xbar_f = [th1, th1d, th2, xd]; yd is not a state of the
discrete control problem but fixed by the vertical constraint (Sec. 5.1: "the
vertical velocity is constrained by total energy control"): either the
energy (8) equals E_ref, or yd is given.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import fsolve

from .maps import Plant, flight_matrices, gamma_fs, gamma_sf, matrices_at, stance_matrices

#: stance gains K_s of Sec. 5.1 (a structural choice of the paper: th2_lo = (1 + k) th2_td)
GAIT_KS = {
    "hold": (0.0, 0.0, 0.0, 0.0),
    "mirror": (0.0, 0.0, -2.0, 0.0),
    "double": (0.0, 0.0, -3.0, 0.0),
    "upright": (0.0, 0.0, -1.0, 0.0),
}
GAITS = tuple(GAIT_KS)


def check_gait(name: str) -> str:
    if name not in GAIT_KS:
        raise ValueError(f"unknown gait {name!r}; valid gaits: {list(GAIT_KS)}")
    return name


@dataclass(frozen=True)
class Vertical:
    """The vertical constraint: ``dy`` given, or energy E_ref = M g r_c + M dd0^2 / 2."""

    dy: float | None = None
    dd0: float | None = None

    def dy_lo(self, pl: Plant, xbar) -> float:
        if self.dy is not None:
            return float(self.dy)
        th1, dth1, _, dx = xbar
        E_ref = pl.M * pl.g * pl.r_c + pl.M * self.dd0**2 / 2
        v2 = 2 * (E_ref - pl.M * pl.g * pl.r_c * np.cos(th1) - pl.I_f * dth1**2 / 2) / pl.M - dx**2
        if v2 <= 0:
            raise ValueError(f"no lift-off vertical speed has the energy E_ref at xbar = {list(xbar)}")
        return float(np.sqrt(v2))


def hop_map(pl: Plant, xbar, Ks, Kf, cf, cs, vertical: Vertical, sigma_s: float = 1.0, full=False):
    """One hop of the paper's matrices: xbar_f(k) -> xbar_f(k+1)."""
    xbar = np.asarray(xbar, float)
    xf = np.append(xbar, vertical.dy_lo(pl, xbar))
    d_f = float(np.dot(Kf, xbar + np.asarray(cf, float)))
    Af, Bf = flight_matrices(pl, 2 * xf[4] / pl.g)
    xf_plus = Af @ xf + Bf[:, 0] * d_f
    xs_minus = gamma_fs(pl, xf_plus[0]) @ xf_plus
    d_s = float(np.dot(Ks, xs_minus + np.asarray(cs, float)))
    As, Bs = stance_matrices(pl, xs_minus[3], sigma_s)
    xs_plus = As @ xs_minus + Bs[:, 0] * d_s
    xf_next = gamma_sf(pl, xs_plus[0]) @ xs_plus
    if full:
        return dict(xf=xf, delta_f=d_f, xf_plus=xf_plus, xs_minus=xs_minus, delta_s=d_s, xs_plus=xs_plus, xf_next=xf_next)
    return xf_next[:4]


def fixed_point(pl, Ks, Kf, cf, cs, vertical, guess=None, sigma_s=1.0):
    """Fixed point of the hop map (the recursive form of (14)-(18))."""
    g0 = np.zeros(4) if guess is None else np.asarray(guess, float)
    def res(z):
        return hop_map(pl, z, Ks, Kf, cf, cs, vertical, sigma_s) - z

    sol, info, ier, msg = fsolve(res, g0, full_output=True, xtol=1e-12)
    if np.max(np.abs(res(sol))) > 1e-9:
        raise RuntimeError(f"fixed point of the hop map not found from {list(g0)}: {msg}")
    return sol


def operating_matrices(pl, xbar, Ks, Kf, cf, cs, vertical, sigma_s=1.0):
    """The factors of (13) evaluated along the hop from ``xbar``."""
    h = hop_map(pl, xbar, Ks, Kf, cf, cs, vertical, sigma_s, full=True)
    return matrices_at(pl, h["xs_plus"][0], h["xf_plus"][0], h["xf"][4], h["xs_minus"][3], sigma_s), h


def reduced_system(P, Ks):
    """x' = F x + G Delta_f on xbar (4 states), from A-bar_fix with K_f open: (15)."""
    Ks = np.asarray(Ks, float).reshape(1, 4)
    S = P.Gsf @ (P.As + P.Bs @ Ks) @ P.Gfs
    return (S @ P.Af)[:4, :4], (S @ P.Bf)[:4, :]


def place_gain(F, G, poles):
    """K with eig(F + G K) = poles for a single input (Ackermann); least-norm if
    the pair is not controllable (the uncontrollable part is left where it is)."""
    n = F.shape[0]
    coeffs = np.real(np.poly(poles))
    phi = sum(c * np.linalg.matrix_power(F, n - i) for i, c in enumerate(coeffs))
    Ctrb = np.hstack([np.linalg.matrix_power(F, i) @ G for i in range(n)])
    e_n = np.zeros((1, n)); e_n[0, -1] = 1.0
    return -(e_n @ np.linalg.pinv(Ctrb) @ phi)[0]


def lqr_gain(F, G, Q=None, R=1.0):
    """Discrete LQR (Sec. 4.1.1.2) gain as Delta = K x."""
    from scipy.linalg import solve_discrete_are
    n = F.shape[0]
    Q = np.eye(n) if Q is None else Q
    Rm = np.atleast_2d(R)
    P = solve_discrete_are(F, G, Q, Rm)
    return -np.linalg.solve(Rm + G.T @ P @ G, G.T @ P @ F)[0]
