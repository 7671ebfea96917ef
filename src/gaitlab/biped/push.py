"""Pushes and slope changes the stable gait survives.

Push: a horizontal impulse P (N s, positive in the walking direction, +x of
:mod:`.dynamics`) on the hip, applied just after a heel strike of the gait (the
stated phase: the start of a step, both feet on the slope).  The hip is at
l (-sin q1, cos q1), so the velocity jump is M(q) d(dq) = J_hip(q)^T (P, 0).
Slope change: the gait of slope psi0 meets, from one heel strike on, the slope
psi0 + d (the angles are measured from the vertical, so the state carries over).

Survives: ``max_steps`` further heel strikes without a fall or a stall.  The set of
surviving magnitudes is not an interval (a larger push can land the walker back in
the thin basin), so the reported value is the largest M such that every magnitude in
[0, M] survives: magnitudes are scanned upwards in steps of ``scan`` up to the first
failure, then ``bisections`` bisections between the last survivor and that failure
(so a gap narrower than the scan step can be missed: the value is resolved to it).
"""
from __future__ import annotations

import math
from functools import cache

import numpy as np
import sympy as sp

from . import dynamics as biped_dynamics
from . import engine as biped_engine
from .basin import fixed_point
from .returnmap import embed


@cache
def _jump():
    """dq jump per unit horizontal hip impulse: M(q)^-1 J_hip^T e_x, lambdified in (q, params)."""
    M, _, _ = biped_dynamics.euler_lagrange()
    hip = biped_dynamics.points()["hip"]
    Jh = hip.jacobian(biped_dynamics.q)
    expr = M.LUsolve(Jh.T * sp.Matrix([1, 0]))
    return sp.lambdify((biped_dynamics.q1, biped_dynamics.q2, biped_dynamics.m, biped_dynamics.mH, biped_dynamics.a, biped_dynamics.b), list(expr), modules="math")


def pushed(x, impulse: float, p) -> np.ndarray:
    """The state right after the hip impulse (positions unchanged)."""
    pv = dict(zip(biped_engine.parameter_names(), p))
    d = _jump()(x[0], x[1], pv["m"], pv["mH"], pv["a"], pv["b"])
    return np.array([x[0], x[1], x[2] + impulse * d[0], x[3] + impulse * d[1]])


def survives(p, x0, max_steps: int) -> bool:
    return biped_engine.walk(p, x0, max_steps).outcome == "walking"


def largest_interval(test, top: float, scan: float, bisections: int) -> dict:
    """Largest m <= top such that test holds on the scan grid of [0, m], refined by bisection.

    ``largest`` is None when test(0) fails (the unpushed gait itself does not survive)."""
    if not test(0.0):
        return {"largest": None, "bound": 0.0, "at_max": False}
    n = math.ceil(top / scan)
    lo = 0.0
    for k in range(1, n + 1):
        m = min(k * scan, top)
        if not test(m):
            hi = m
            break
        lo = m
    else:
        return {"largest": top, "bound": None, "at_max": True}
    for _ in range(bisections):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if test(mid) else (lo, mid)
    return {"largest": lo, "bound": hi, "at_max": False}


def push_point(psi_deg: float, sign: int, spec: dict) -> dict:
    """Largest hip impulse in direction ``sign`` (+1 forward, -1 backward) the gait at psi survives."""
    p = biped_engine.parameters(math.radians(psi_deg))
    x = embed(fixed_point(psi_deg), math.radians(psi_deg))
    n = int(spec["max_steps"])
    res = largest_interval(lambda P: survives(p, pushed(x, sign * P, p), n), float(spec["impulse_max"]),
                           float(spec["impulse_scan"]), int(spec["bisections"]))
    return dict(psi_deg=float(psi_deg), sign=int(sign), **res)


def slope_step_point(psi_deg: float, sign: int, spec: dict) -> dict:
    """Largest single step change of slope (deg, up if sign < 0) that the gait at psi survives."""
    x = embed(fixed_point(psi_deg), math.radians(psi_deg))
    n = int(spec["max_steps"])

    def ok(d):
        new = psi_deg + sign * d
        if new <= 0:
            return False
        return survives(biped_engine.parameters(math.radians(new)), x, n)
    res = largest_interval(ok, float(spec["step_max_deg"]), float(spec["step_scan_deg"]), int(spec["bisections"]))
    return dict(psi_deg=float(psi_deg), sign=int(sign), **res)
