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

from .fast import Biped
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
    message: str = ""
    history: list = field(default_factory=list)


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
    """Newton's method on the residuals with a forward-difference Jacobian.

    With ``broyden`` the Jacobian is computed once by differences and then
    updated by Broyden's rank-one formula (one residual call per iteration);
    it is recomputed by differences whenever a step fails to reduce |r|.
    Steps are halved (backtracking) until |r| decreases.
    """
    n0, c0 = problem.n_rhs, problem.calls
    z = np.asarray(z0, float)
    r = problem.residual(z)
    hist = [float(np.max(np.abs(r)))]
    it = 0
    J = None
    ok = bool(np.all(np.isfinite(r)) and np.max(np.abs(r)) <= tol)
    while not ok and it < max_iter and np.all(np.isfinite(r)):
        it += 1
        if J is None:
            J = np.empty((len(r), len(z)))
            for j in range(len(z)):
                h = rel_step * max(1.0, abs(z[j]))
                zj = z.copy(); zj[j] += h
                J[:, j] = (problem.residual(zj) - r) / h
        step = np.linalg.solve(J, -r)
        lam, accepted = 1.0, False
        while lam > 1e-4:
            zn = z + lam * step
            rn = problem.residual(zn)
            if np.all(np.isfinite(rn)) and np.max(np.abs(rn)) < np.max(np.abs(r)):
                accepted = True
                break
            lam /= 2
            if broyden and lam < 0.5:
                break  # a poor secant model: refresh the Jacobian instead of backtracking further
        if not accepted:
            if broyden and J is not None and lam >= 0.25:
                J = None  # retry with a fresh finite-difference Jacobian
                continue
            z, r = zn, rn
            hist.append(float(np.max(np.abs(r))))
            break
        dz, dr = zn - z, rn - r
        z, r = zn, rn
        if broyden:
            J = J + np.outer(dr - J @ dz, dz) / (dz @ dz)
        else:
            J = None
        hist.append(float(np.max(np.abs(r))))
        ok = bool(np.all(np.isfinite(r)) and np.max(np.abs(r)) <= tol)
    res = _result("newton-broyden" if broyden else "newton", problem, z, r, it, problem.calls - c0,
                  problem.n_rhs - n0, ok, "converged" if ok else "not converged")
    res.history = hist
    return res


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


def default_search(p, a0=0.20, b0=-1.0, selector=2, tol=1e-10) -> SearchResult:
    """Our default: Newton on Problem 1's residuals."""
    return newton(Problem1(p, selector), [a0, b0], tol=tol)


def main(argv=None):
    ap = argparse.ArgumentParser(description="Gait searches of the compass-gait biped")
    ap.add_argument("--psi-deg", type=float, default=3.0)
    ap.add_argument("--a0", type=float, default=0.20)
    ap.add_argument("--b0", type=float, default=-1.0)
    ap.add_argument("--selector", type=int, default=2)
    args = ap.parse_args(argv)
    p = (5.0, 10.0, 0.5, 0.5, 9.81, math.radians(args.psi_deg))
    for meth in (nelder_mead, newton):
        r = meth(Problem1(p, args.selector), [args.a0, args.b0])
        print(json.dumps(asdict(r), indent=1))


if __name__ == "__main__":
    main()
