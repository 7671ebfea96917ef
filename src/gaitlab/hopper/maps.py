"""The paper's phase-mapping matrices (9)-(13) and the fixed point (14)-(18), in numbers.

All matrices act on the boundary states of Sec. 3.2:

* x_s^- = [th1, th1d, th2, dd] after touch-down, x_s^+ the same before lift-off;
* x_f^- = [th1, th1d, th2, xd, yd] after lift-off, x_f^+ the same before touch-down.

Every entry is the closed form :mod:`gaitlab.hopper.derivation` derives step by
step from the model (the stance map (9) from the paper's approximation: the
radial motion the gravity-shifted harmonic d = -A sin(w t - phi) + B, the leg
rotation from the angular momentum about the toe with 1/I(d) to first order in
d - l0, gravity by one Picard step of th1dd = (g M r_c / I_s) th1), lambdified;
this module only evaluates them at a plant and an operating point.
"""
from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from . import derivation as hopper_derivation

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
    def values(self) -> tuple[float, ...]:
        """The parameters in the order of :data:`hopper_derivation.PLANT`."""
        return tuple(getattr(self, f.name) for f in fields(self))

    def _abbreviation(self, name: str) -> float:
        return float(hopper_derivation.numeric_maps()["abbreviations"][name](*self.values))

    @property
    def M(self) -> float:
        return self._abbreviation("M")

    @property
    def r_c(self) -> float:  # toe -> COM at d = l0 (l_com)
        return self._abbreviation("r_c")

    @property
    def I_s(self) -> float:  # inertia about the toe at d = l0
        return self._abbreviation("I_s")

    @property
    def I_f(self) -> float:  # inertia about the COM, I_s - M r_c^2
        return self._abbreviation("I_f")

    @property
    def R(self) -> float:  # R_{l/u} of (11)
        return float(hopper_derivation.numeric_maps()["Bf"](*self.values)[0, 0])


def radial_motion(pl: Plant, dd_td: float):
    """(omega, phi, A, t_s) of the approximate radial motion of (9)."""
    _check_compressing(dd_td)
    return tuple(float(v) for v in hopper_derivation.numeric_maps()["radial"](*pl.values, dd_td))


def _check_compressing(dd_td: float) -> None:
    if not dd_td < 0:
        raise ValueError(f"touch-down radial velocity dd_td = {dd_td!r} must be < 0 (the spring compresses)")


def stance_matrices(pl: Plant, dd_td: float, sigma_s: float = 1.0):
    """A_s (4x4), B_s (4x1) of (9) on x_s = [th1, th1d, th2, dd].

    ``sigma_s``: the upper-body swing of (7) lasts sigma_s * t_s (0 < sigma_s <= 1).
    """
    _check_compressing(dd_td)
    if not 0 < sigma_s <= 1:
        raise ValueError(f"sigma_s = {sigma_s!r} must be in (0, 1]: the stance swing ends by lift-off")
    num = hopper_derivation.numeric_maps()
    return num["As"](*pl.values, dd_td, sigma_s), num["Bs"](*pl.values, dd_td, sigma_s)


def gamma_sf(pl: Plant, th1: float) -> np.ndarray:
    """Gamma_{s->f} (10), 5x4."""
    return hopper_derivation.numeric_maps()["Gsf"](*pl.values, th1)


def flight_matrices(pl: Plant, t_f: float):
    """A_f, B_f of (11), 5x5 and 5x1."""
    num = hopper_derivation.numeric_maps()
    return num["Af"](t_f), num["Bf"](*pl.values)


def gamma_fs(pl: Plant, th1: float) -> np.ndarray:
    """Gamma_{f->s} (12), 4x5."""
    return hopper_derivation.numeric_maps()["Gfs"](*pl.values, th1)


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
