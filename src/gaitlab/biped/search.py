"""Gait searches: Problem 1 (virtual holonomic constraints) and Problem 2 (shooting).

Problem 1 (Sec. 5.3): find (a, b) such that the solution of phi'' = f0 (5.19)
from phi(a) = e, phi'(a) = f/b reaches theta = c with phi(c) = g and
phi'(c) = h/d, where c..h follow from (a, b) by (5.5), (5.6), (5.9), (5.13).
Residuals r1 = phi(c) - g, r2 = phi'(c) - h/d; the thesis minimises (5.20),
F = r1^2 + r2^2 + (theta(T) - c)^2, by Nelder-Mead (fminsearch); the last term
is zero whenever the integration reaches theta = c (here it is an event-free
integration over [a, c], so a failed integration gives F = inf).

Problem 2 (Sec. 7.5): find (a, b, d, T) such that the full dynamics (3.7) from
q(0) = (a, e), dq(0) = (b, f) reach q(T) = (c, g), dq(T) = (d, h).

Every search reports iterations, objective (residual) calls and right-hand-side
evaluations (of f0 for Problem 1, of (3.7) for Problem 2).
"""
from __future__ import annotations

import argparse
import json
import math
from dataclasses import asdict, dataclass, field

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import minimize

from ..core import solve
from ..core.status import Status
from .fast import PARAM_NAMES, Biped
from .gaitrel import Gait, Relations

RTOL, ATOL = 1e-12, 1e-12


@dataclass
class SearchResult:
    method: str
    selector: int | None
    success: bool
    x: list[float]
    residual: float  # max-norm of the residual vector at the solution
    objective: float  # F of (5.20) (Problem 1) or |r|^2 (Problem 2)
    iterations: int
    objective_calls: int
    n_rhs: int
    gait: dict | None = None
    message: str = ""  # the status (gaitlab.core.status.Status) first, then any detail
    history: list = field(default_factory=list)

    @property
    def status(self) -> Status:
        return Status(self.message.split(":")[0]) if self.message.split(":")[0] in set(Status) else Status.NOT_CONVERGED


class Problem1:
    """Residuals of Problem 1 at fixed physical parameters and root selector."""

    def __init__(self, p, selector: int = 2):
        if selector not in (1, 2):
            raise ValueError(f"selector = {selector!r} is outside its valid range {{1, 2}} (1: +sqrt, 2: -sqrt)")
        self.rel = Relations(p)
        self.selector = selector
        self.n_rhs = 0
        self.calls = 0

    def gait(self, a, b) -> Gait | None:
        roots = self.rel.d_roots(a, b)
        if roots is None:
            return None
        d = roots[self.selector - 1]
        return self.rel.gait(a, b, d)

    def integrate(self, gt: Gait, dense: bool = False):
        """phi'' = f0 over theta in [a, c] (5.19) from phi(a) = e, phi'(a) = f/b."""
        rel, E0 = self.rel, gt.E0

        def rhs(th, y):
            self.n_rhs += 1
            return (y[1], rel.f0(th, y[0], y[1], E0))
        return solve_ivp(rhs, (gt.a, gt.c), (gt.e, gt.f / gt.b), method="DOP853", rtol=RTOL, atol=ATOL,
                         dense_output=dense)

    def residual(self, z) -> np.ndarray:
        self.calls += 1
        a, b = float(z[0]), float(z[1])
        gt = self.gait(a, b)
        if gt is None or gt.d == 0.0 or gt.b == 0.0:
            return np.array([np.inf, np.inf])
        with np.errstate(all="ignore"):
            try:
                sol = self.integrate(gt)
            except (ValueError, ZeroDivisionError, OverflowError):
                return np.array([np.inf, np.inf])
        if sol.status != 0 or not np.all(np.isfinite(sol.y[:, -1])):
            return np.array([np.inf, np.inf])
        phi_c, dphi_c = sol.y[:, -1]
        return np.array([phi_c - gt.g, dphi_c - gt.h / gt.d])

    def objective(self, z) -> float:
        """F of (5.20) (its third term vanishes once the integration reaches theta = c)."""
        r = self.residual(z)
        return float(r @ r) if np.all(np.isfinite(r)) else math.inf


class Problem2:
    """Residuals of Problem 2: z = (a, b, d, T) by shooting on the full dynamics."""

    def __init__(self, p):
        self.rel = Relations(p)
        self.biped = Biped(*p)
        self.calls = 0

    @property
    def n_rhs(self):
        return self.biped.n_rhs

    def residual(self, z) -> np.ndarray:
        self.calls += 1
        a, b, d, T = (float(v) for v in z)
        if not T > 0:
            return np.full(4, np.inf)
        gt = self.rel.gait(a, b, d)
        fn = self.biped.f
        sol = solve_ivp(lambda _t, x: fn(x), (0.0, T), gt.x_plus, method="DOP853", rtol=RTOL, atol=ATOL)
        if sol.status != 0:
            return np.full(4, np.inf)
        return sol.y[:, -1] - np.array(gt.x_minus)

    def objective(self, z) -> float:
        r = self.residual(z)
        return float(r @ r) if np.all(np.isfinite(r)) else math.inf


def nelder_mead(problem, z0, fatol: float = 1e-10, xatol: float = 1e-4, maxiter: int = 2000) -> SearchResult:
    """fminsearch as in the thesis (Sec. 5.4): TolFun = 1e-10, TolX = 1e-4 (MATLAB's default)."""
    n0, c0 = problem.n_rhs, problem.calls
    res = minimize(problem.objective, np.asarray(z0, float), method="Nelder-Mead",
                   options=dict(fatol=fatol, xatol=xatol, maxiter=maxiter, maxfev=10 * maxiter))
    r = problem.residual(res.x)
    problem.calls -= 1
    return _result("nelder-mead", problem, res.x, r, int(res.nit), problem.calls - c0, problem.n_rhs - n0,
                   bool(res.success), str(res.message))


def newton(problem, z0, tol: float = 1e-10, max_iter: int = 30, rel_step: float = 1e-7,
           broyden: bool = True) -> SearchResult:
    """Newton's method on the residuals with a forward-difference Jacobian (the shared
    :func:`gaitlab.core.solve.newton`).

    With ``broyden`` the Jacobian is computed once by differences and then
    updated by Broyden's rank-one formula (one residual call per iteration);
    it is recomputed by differences whenever a step fails to reduce |r|.
    Steps are halved (backtracking) until |r| decreases; along a fresh Jacobian
    down to 1e-4, after which the search ends STALLED (``message``).
    """
    n0, c0 = problem.n_rhs, problem.calls
    res = solve.newton(problem.residual, z0, tol, max_iter, fd_step=rel_step, broyden=broyden)
    out = _result(res.method, problem, res.x, res.fx, res.iterations, problem.calls - c0,
                  problem.n_rhs - n0, res.success, str(res.status))
    out.history = res.history
    return out


def _result(method, problem, z, r, it, calls, nrhs, ok, msg) -> SearchResult:
    z = [float(v) for v in z]
    gait = None
    if isinstance(problem, Problem1):
        gt = problem.gait(*z)
        gait = None if gt is None else asdict(gt)
    else:
        gt = problem.rel.gait(z[0], z[1], z[2])
        gait = {**asdict(gt), "T": z[3]}
    fin = np.all(np.isfinite(r))
    return SearchResult(method=method, selector=getattr(problem, "selector", None), success=ok and bool(fin), x=z,
                        residual=float(np.max(np.abs(r))) if fin else math.inf,
                        objective=float(r @ r) if fin else math.inf, iterations=it, objective_calls=calls,
                        n_rhs=nrhs, gait=gait, message=msg)


#: parameter sets of the search's robustness test and benchmark (our choice; the thesis
#: searched at Table 1 only): the changes to Table 1 (the model's declared defaults) --
#: heavy and light hip, heavy and light legs, long and short legs, the leg's mass towards
#: the hip or the foot, shallow and steep slopes (``psi_deg`` in degrees).  All start from
#: (7.2); (7.2) is outside Problem 1's domain (no real root of (5.13), residual inf) for
#: m_H <= 3 kg and for psi <= 1.5 deg, so the grid's lightest hip is 5 kg and its shallowest
#: slope 2 deg (tests/test_biped_search.py checks the clear failure there).
GRID = [
    {}, {"mH": 5.0}, {"mH": 7.0}, {"mH": 15.0}, {"mH": 20.0}, {"mH": 30.0}, {"m": 2.0}, {"m": 3.0}, {"m": 7.0},
    {"a": 0.4, "b": 0.4}, {"a": 0.45, "b": 0.45}, {"a": 0.6, "b": 0.6}, {"a": 0.65, "b": 0.65}, {"a": 0.75, "b": 0.75},
    {"a": 0.3, "b": 0.7}, {"a": 0.7, "b": 0.3}, {"a": 0.6, "b": 0.4},
    {"psi_deg": 2.0}, {"psi_deg": 2.5}, {"psi_deg": 4.0}, {"psi_deg": 5.0},
    {"a": 0.6, "b": 0.6, "psi_deg": 4.5},
]


def grid_params(change: dict) -> tuple:
    """(m, mH, a, b, g, psi): the model's defaults (Table 1, 3 deg) with ``change`` applied (range-checked)."""
    from ..models import spec
    over = {k: v for k, v in change.items() if k != "psi_deg"}
    if "psi_deg" in change:
        over["psi"] = math.radians(change["psi_deg"])
    return spec("biped").parameter_values(PARAM_NAMES, **over)


def grid_label(change: dict) -> str:
    return ",".join(f"{k}={v}" for k, v in change.items()) or "table1"


#: the default search's methods, in order: Newton-Broyden with proper backtracking, then
#: Levenberg-Marquardt (a damped step where the Newton direction misleads), then the
#: thesis' Nelder-Mead (derivative-free, polished by Newton to the tolerance)
DEFAULT_CHAIN = solve.DEFAULT_CHAIN


def default_search(p, a0=0.20, b0=-1.0, selector=2, tol=1e-10, chain=DEFAULT_CHAIN) -> SearchResult:
    """Our default: the solver chain on Problem 1's residuals; ``method`` names the path that found
    the gait ("newton-broyden", "levenberg-marquardt", "nelder-mead+newton", ...).  If none does,
    ``success`` is False and ``message`` starts with "no_gait_found", with the best residual."""
    problem = Problem1(p, selector)
    n0, c0 = problem.n_rhs, problem.calls
    res = solve.solve(problem.residual, [a0, b0], tol, chain)
    if res.success:
        msg = str(res.status)
    else:
        tried = ", ".join(f"{a.method}: {a.status} ({a.residual:.1e})" for a in res.attempts)
        msg = f"{Status.NO_GAIT}: best residual {res.residual:.3e} (tolerance {tol:.0e}); {tried}"
    out = _result(res.method, problem, res.x, res.fx, res.iterations, problem.calls - c0,
                  problem.n_rhs - n0, res.success, msg)
    out.history = res.history
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description="Gait searches of the compass-gait biped")
    ap.add_argument("--psi-deg", type=float, default=3.0)
    ap.add_argument("--a0", type=float, default=0.20)
    ap.add_argument("--b0", type=float, default=-1.0)
    ap.add_argument("--selector", type=int, default=2)
    args = ap.parse_args(argv)
    p = grid_params({"psi_deg": args.psi_deg})
    for meth in (nelder_mead, newton):
        r = meth(Problem1(p, args.selector), [args.a0, args.b0])
        print(json.dumps(asdict(r), indent=1))
    r = default_search(p, args.a0, args.b0, args.selector)
    print(json.dumps(asdict(r), indent=1))


if __name__ == "__main__":
    main()
