"""Numeric gait relations (5.5), (5.6), (5.9), energy (5.12), quadratic (5.13) and f0 (5.19).

All lambdified from :mod:`gaitlab.biped.reduced` / :mod:`gaitlab.biped.impact`.
The quadratic's coefficients are recovered exactly from three evaluations of
E(c, d) - E(a, b), which is a quadratic polynomial in d (5.13).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cache

import sympy as sp

from . import dynamics as biped_dynamics
from . import reduced
from .impact import impact_matrix_momentum

PARAMS = (biped_dynamics.m, biped_dynamics.mH, biped_dynamics.a, biped_dynamics.b, biped_dynamics.g, biped_dynamics.psi)


@cache
def _compiled():
    Pq = impact_matrix_momentum()
    f0 = reduced.f0_expression()
    lam = lambda args, e: sp.lambdify((*args, *PARAMS), e, modules="math", cse=True)
    return {
        "Pq": lam((biped_dynamics.q1, biped_dynamics.q2), Pq.tolist()),
        "energy": lam((biped_dynamics.q1, biped_dynamics.q2, biped_dynamics.dq1, biped_dynamics.dq2), biped_dynamics.energy()),
        "f0": lam((reduced.theta, reduced.phi, reduced.dphi, reduced.E0), f0),
        "df0": lam((reduced.theta, reduced.phi, reduced.dphi, reduced.E0),
                   [sp.diff(f0, v) for v in (reduced.theta, reduced.phi, reduced.dphi, reduced.E0)]),
    }


@dataclass(frozen=True)
class Gait:
    """The parameters (5.1)-(5.2) of a symmetric gait: q(0+) = (a, e), dq(0+) = (b, f), q(T-) = (c, g), dq(T-) = (d, h)."""

    a: float
    b: float
    c: float
    d: float
    e: float
    f: float
    g: float
    h: float
    E0: float

    @property
    def x_plus(self) -> list[float]:
        return [self.a, self.e, self.b, self.f]

    @property
    def x_minus(self) -> list[float]:
        return [self.c, self.g, self.d, self.h]


class Relations:
    """The algebraic gait relations at fixed physical parameters ``p = (m, mH, a, b, g, psi)``."""

    def __init__(self, p):
        self.p = tuple(float(v) for v in p)
        self.psi = self.p[-1]
        self._c = _compiled()

    def Pq(self, q1, q2):
        return self._c["Pq"](q1, q2, *self.p)

    def energy(self, x):
        return self._c["energy"](*x, *self.p)

    def f_h(self, a, b, d) -> tuple[float, float]:
        """(5.9): f and h from the first row of (5.7) solved for h."""
        c = -a - 2 * self.psi
        (p11, p12), (p21, p22) = self.Pq(c, a)
        h = (b - p11 * d) / p12
        return p21 * d + p22 * h, h

    def gait(self, a, b, d) -> Gait:
        c = -a - 2 * self.psi  # (5.5) with g = a (5.6)
        f, h = self.f_h(a, b, d)
        E0 = self.energy([a, c, b, f])
        return Gait(a, b, c, d, c, f, a, h, E0)

    def energy_gap(self, a, b, d) -> float:
        """E(c, d) - E(a, b) of (5.12)."""
        gt = self.gait(a, b, d)
        return self.energy(gt.x_minus) - self.energy(gt.x_plus)

    def quadratic(self, a, b) -> tuple[float, float, float]:
        """A, B, C of (5.13), exact from three evaluations of the quadratic energy gap."""
        e0, e1, em = self.energy_gap(a, b, 0.0), self.energy_gap(a, b, 1.0), self.energy_gap(a, b, -1.0)
        return (e1 + em) / 2 - e0, (e1 - em) / 2, e0

    def d_roots(self, a, b) -> tuple[float, float] | None:
        """The two real roots (selector 1: +sqrt, (7.8); 2: -sqrt, (7.3)), or None if complex."""
        A, B, C = self.quadratic(a, b)
        disc = B * B - 4 * A * C
        if disc < 0:
            return None
        r = math.sqrt(disc)
        return (-B + r) / (2 * A), (-B - r) / (2 * A)

    def f0(self, theta, phi, dphi, E0):
        return self._c["f0"](theta, phi, dphi, E0, *self.p)

    def df0(self, theta, phi, dphi, E0):
        return self._c["df0"](theta, phi, dphi, E0, *self.p)
