"""The paper's phase-mapping matrices (9)-(13) and the fixed point (14)-(18).

All matrices act on the boundary states of Sec. 3.2:

* x_s^- = [th1, th1d, th2, dd] after touch-down, x_s^+ the same before lift-off;
* x_f^- = [th1, th1d, th2, xd, yd] after lift-off, x_f^+ the same before touch-down.

The stance map (9) is rebuilt from the paper's approximation: the radial motion
is the gravity-shifted harmonic d = -A sin(w t - phi) + B, the leg rotation is
angular momentum about the toe with 1/I(d) expanded to first order in d - l0,
and gravity enters through one Picard step of th1dd = (g M r_c / I_s) th1.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.integrate import cumulative_simpson

#: index names of the Poincare-section state x_f^-
SECTION = ["th1", "dth1", "th2", "dx", "dy"]


@dataclass(frozen=True)
class Plant:
    """Numeric Table 1 parameters and the derived inertias of Sec. 3.2.4."""

    m1: float = 4.09
    m2: float = 12.3
    J1: float = 0.103
    J2: float = 0.101
    l0: float = 0.291
    l1: float = 0.424
    K: float = 8000.0
    g: float = 9.8

    @classmethod
    def from_mapping(cls, values) -> Plant:
        return cls(**{k: float(values[k]) for k in cls.__dataclass_fields__})

    @property
    def M(self) -> float:
        return self.m1 + self.m2

    @property
    def r_c(self) -> float:  # toe -> COM at d = l0 (l_com)
        return (self.m1 * (self.l0 + self.l1 / 2) + self.m2 * (self.l0 + self.l1)) / self.M

    @property
    def I_s(self) -> float:  # inertia about the toe at d = l0
        return self.J1 + self.J2 + self.m1 * (self.l0 + self.l1 / 2) ** 2 + self.m2 * (self.l0 + self.l1) ** 2

    @property
    def I_f(self) -> float:  # inertia about the COM, I_s - M r_c^2
        return self.J1 + self.J2 + self.m1 * self.m2 / self.M * (self.l1 / 2) ** 2

    @property
    def R(self) -> float:  # R_{l/u} of (11)
        return -self.J2 / self.I_f


def radial_motion(pl: Plant, dd_td: float):
    """(omega, phi, A, t_s) of the approximate radial motion of (9)."""
    if dd_td >= 0:
        raise ValueError(f"touch-down radial velocity dd_td = {dd_td!r} must be < 0 (the spring compresses)")
    w = np.sqrt(pl.K / pl.M)
    s = pl.M * pl.g / pl.K
    phi = np.arctan2(s, -dd_td / w)
    A = np.hypot(s, dd_td / w)
    return w, phi, A, (np.pi + 2 * phi) / w


def stance_matrices(pl: Plant, dd_td: float, sigma_s: float = 1.0, n: int = 4001):
    """A_s (4x4), B_s (4x1) of (9) on x_s = [th1, th1d, th2, dd].

    ``sigma_s``: the upper-body swing of (7) lasts sigma_s * t_s.
    """
    w, phi, A, ts = radial_motion(pl, dd_td)
    t = np.linspace(0.0, ts, n)
    dl = -A * np.sin(w * t - phi) - pl.M * pl.g / pl.K  # d - l0
    Idl = cumulative_simpson(dl, x=t, initial=0.0)
    T2 = sigma_s * ts
    tau = np.minimum(t, T2)
    u = 0.5 * (1 - np.cos(np.pi * tau / T2))  # th2s(t) - th2s(0) per unit Delta
    du = np.where(t < T2, 0.5 * np.pi / T2 * np.sin(np.pi * tau / T2), 0.0)
    Ia, c = pl.I_s, pl.g * pl.M * pl.r_c / pl.I_s
    k = 2 * pl.M * pl.r_c / Ia  # d(1/I)/dd * I_s at l0
    cols = []
    # basis: th10 = 1, th1d0 = 1 (H = I_s th1d0), Delta = 1
    for th10, dth10, delta in ((1, 0, 0), (0, 1, 0), (0, 0, 1)):
        H = Ia * dth10
        th1m = th10 + H / Ia * t - k * H / Ia * Idl - pl.J2 / Ia * delta * u
        dth1m = H / Ia - k * H / Ia * dl - pl.J2 / Ia * delta * du
        dgrav = c * cumulative_simpson(th1m, x=t, initial=0.0)
        grav = cumulative_simpson(dgrav, x=t, initial=0.0)
        cols.append((th1m[-1] + grav[-1], dth1m[-1] + dgrav[-1]))
    As = np.zeros((4, 4))
    Bs = np.zeros((4, 1))
    As[0, 0], As[1, 0] = cols[0]
    As[0, 1], As[1, 1] = cols[1]
    Bs[0, 0], Bs[1, 0] = cols[2]
    As[2, 2], Bs[2, 0] = 1.0, 1.0  # th2_lo = th2_td + Delta_s
    As[3, 3] = -1.0  # dd_lo = -dd_td (energy regulated)
    return As, Bs


def gamma_sf(pl: Plant, th1: float) -> np.ndarray:
    """Gamma_{s->f} (10), 5x4."""
    G = np.zeros((5, 4))
    G[0, 0] = G[1, 1] = G[2, 2] = 1.0
    G[3, 1], G[3, 3] = pl.r_c * np.cos(th1), np.sin(th1)  # Tr42
    G[4, 1], G[4, 3] = -pl.r_c * np.sin(th1), np.cos(th1)  # -Tr52
    return G


def flight_matrices(pl: Plant, t_f: float):
    """A_f, B_f of (11), 5x5 and 5x1."""
    Af = np.eye(5)
    Af[0, 1] = t_f
    Af[4, 4] = -1.0
    Bf = np.array([[pl.R], [0.0], [1.0], [0.0], [0.0]])
    return Af, Bf


def gamma_fs(pl: Plant, th1: float) -> np.ndarray:
    """Gamma_{f->s} (12), 4x5."""
    G = np.zeros((4, 5))
    G[0, 0] = G[2, 2] = 1.0
    G[1, 1] = pl.I_f / pl.I_s
    G[1, 3] = pl.M * pl.r_c * np.cos(th1) / pl.I_s  # T24
    G[1, 4] = -pl.M * pl.r_c * np.sin(th1) / pl.I_s  # -T25
    G[3, 3], G[3, 4] = np.sin(th1), np.cos(th1)
    return G


@dataclass(frozen=True)
class PoincareMatrices:
    """A-bar, B-bar_1, B-bar_2 of (13) and their factors, at one operating point."""

    As: np.ndarray
    Bs: np.ndarray
    Af: np.ndarray
    Bf: np.ndarray
    Gsf: np.ndarray
    Gfs: np.ndarray

    @property
    def A(self):
        return self.Gsf @ self.As @ self.Gfs @ self.Af

    @property
    def B1(self):
        return self.Gsf @ self.Bs

    @property
    def B2(self):
        return self.Gsf @ self.As @ self.Gfs @ self.Bf

    def closed_loop(self, Ks, Kf):
        """A-bar_fix, B-bar_f, B-bar_s of (15): gains K_s (1x4 on x_s), K_f (1x4 on xbar_f)."""
        Ks = np.asarray(Ks, float).reshape(1, 4)
        Kf5 = np.append(np.asarray(Kf, float), 0.0).reshape(1, 5)  # yd not fed back
        S = self.Gsf @ (self.As + self.Bs @ Ks) @ self.Gfs
        return S @ (self.Af + self.Bf @ Kf5), S @ self.Bf @ Kf5, self.Gsf @ self.Bs @ Ks


def matrices_at(pl: Plant, th1_lo: float, th1_td: float, dy_lo: float, dd_td: float, sigma_s: float = 1.0):
    """The factors of (13) at an operating point (the Gammas at their own th1)."""
    As, Bs = stance_matrices(pl, dd_td, sigma_s)
    Af, Bf = flight_matrices(pl, 2 * dy_lo / pl.g)
    return PoincareMatrices(As, Bs, Af, Bf, gamma_sf(pl, th1_lo), gamma_fs(pl, th1_td))
