"""The one nonlinear solver of the library: F(x) = 0 and fixed points P(x) = x.

* :func:`newton` -- Newton's method with a finite-difference (or given) Jacobian,
  optionally Broyden-updated, with backtracking.  A Broyden step that fails is
  retried once from a fresh finite-difference Jacobian; a step along a *fresh*
  Jacobian is backtracked down to ``lam_min`` (it is never discarded and recomputed:
  that loop made the old biped search stall until ``max_iter``).
* :func:`levenberg_marquardt` -- damped Gauss-Newton for when Newton stalls (a
  singular or misleading Jacobian far from the root); infeasible points (a
  non-finite residual) are rejected like any other failed trial.
* :func:`nelder_mead` -- derivative-free minimisation of |F|^2, the last resort.
* :func:`solve` -- the chain of these, reporting which path found the root.

None of them returns silently: every result carries a :class:`~.status.Status`
and the max-norm residual, and ``raise_on_failure`` turns a failure into
:class:`NotConverged` (with the result attached).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from collections.abc import Callable, Sequence

import numpy as np
from scipy.optimize import minimize

from . import fd
from .status import Status

Residual = Callable[[np.ndarray], np.ndarray]


@dataclass
class SolveResult:
    x: np.ndarray
    residual: float  # max-norm of F at x (inf if F is not finite there)
    status: Status
    method: str  # the method (or chain path) that produced x
    iterations: int
    calls: int  # evaluations of F, finite-difference columns included
    history: list[float] = field(default_factory=list)  # residual after each accepted step
    fx: np.ndarray | None = None  # F(x)
    attempts: list[SolveResult] = field(default_factory=list)  # the failed methods before this one

    @property
    def success(self) -> bool:
        return self.status == Status.CONVERGED

    def describe(self) -> str:
        return f"{self.method}: {self.status} after {self.iterations} iterations, residual {self.residual:.3e}"


class NotConverged(RuntimeError):
    def __init__(self, result: SolveResult, what: str, tol: float):
        super().__init__(f"{what} did not converge: {result.describe()} (tolerance {tol:.1e})")
        self.result = result


def _norm(r) -> float:
    r = np.asarray(r, dtype=float)
    return float(np.max(np.abs(r))) if np.all(np.isfinite(r)) else math.inf


class _Counted:
    """F with a call counter."""

    def __init__(self, F: Residual):
        self.F, self.calls = F, 0

    def __call__(self, x) -> np.ndarray:
        self.calls += 1
        return np.asarray(self.F(x), dtype=float)


def _check(tol: float, max_iter: int) -> None:
    if not tol >= 0 or not math.isfinite(tol):
        raise ValueError(f"tolerance {tol!r} must be finite and >= 0")
    if int(max_iter) != max_iter or max_iter < 0:
        raise ValueError(f"max_iter = {max_iter!r} must be an integer >= 0")


def _start(F: Residual, x0, tol: float, max_iter: int):
    """Counted F, x0 as a float copy, F(x0), the residual history and the status so far."""
    _check(tol, max_iter)
    Fc = _Counted(F)
    x = np.asarray(x0, dtype=float).copy()
    r = Fc(x)
    hist = [_norm(r)]
    status = Status.NON_FINITE if not math.isfinite(hist[0]) else (Status.CONVERGED if hist[0] <= tol else None)
    return Fc, x, r, hist, status


def _forward(Fc, x, r, fd_step: float) -> np.ndarray:
    """Forward differences with the relative step fd_step * max(1, |x_j|)."""
    return fd.forward(Fc, x, fd_step * np.maximum(1.0, np.abs(x)), r)


def _finish(res: SolveResult, raise_on_failure: bool, what: str, tol: float) -> SolveResult:
    if raise_on_failure and not res.success:
        raise NotConverged(res, what, tol)
    return res


def newton(F: Residual, x0: Sequence[float], tol: float = 1e-10, max_iter: int = 30, *,
           jacobian: Callable[[np.ndarray], np.ndarray] | None = None, fd_step: float = 1e-7,
           broyden: bool = False, line_search: bool = True, step_tol: float | None = None,
           lam_min: float = 1e-4, raise_on_failure: bool = False, what: str = "Newton") -> SolveResult:
    """Newton on F(x) = 0 until max|F| <= tol (or, with ``step_tol``, a full step below it).

    The Jacobian is ``jacobian(x)`` if given, else forward differences with step
    ``fd_step * max(1, |x_j|)``.  With ``broyden`` it is updated by Broyden's
    rank-one formula after each accepted step (one F call per iteration) and
    recomputed by differences when a step fails.  With ``line_search`` a step is
    halved until max|F| decreases; a stale (Broyden) Jacobian is refreshed after
    the trials 1 and 1/2 fail; along a fresh one the halving goes on to ``lam_min``,
    and if that fails too the status is STALLED (x stays the best point found).
    Without ``line_search`` every full step is taken (the classical iteration).
    """
    Fc, x, r, hist, status = _start(F, x0, tol, max_iter)
    it, J, fresh = 0, None, False
    while status is None:
        if it >= max_iter:
            status = Status.NOT_CONVERGED
            break
        it += 1
        if J is None:
            J = np.asarray(jacobian(x), dtype=float) if jacobian is not None else _forward(Fc, x, r, fd_step)
            fresh = True
        if not np.all(np.isfinite(J)):
            status = Status.SINGULAR  # a difference column left the feasible set
            break
        try:
            step = np.linalg.solve(J, -r)
        except np.linalg.LinAlgError:
            status = Status.SINGULAR
            break
        if line_search:
            lam, accepted = 1.0, False
            while lam > lam_min:
                xn = x + lam * step
                rn = Fc(xn)
                if _norm(rn) < _norm(r):
                    accepted = True
                    break
                lam /= 2
                if not fresh and lam < 0.5:
                    break  # a poor secant model: refresh the Jacobian rather than backtrack further
            if not accepted:
                if not fresh:
                    J = None  # retry the iteration from a fresh finite-difference Jacobian
                    continue
                status = Status.STALLED
                break
        else:
            xn = x + step
            rn = Fc(xn)
        dx, dr = xn - x, rn - r
        x, r = xn, rn
        hist.append(_norm(r))
        if broyden and jacobian is None and math.isfinite(hist[-1]):
            J, fresh = J + np.outer(dr - J @ dx, dx) / (dx @ dx), False
        else:
            J = None
        if not math.isfinite(hist[-1]):
            status = Status.NON_FINITE
        elif hist[-1] <= tol or (step_tol is not None and np.max(np.abs(dx)) < step_tol):
            status = Status.CONVERGED
    method = "newton-broyden" if broyden else "newton"
    res = SolveResult(x, _norm(r), status, method, it, Fc.calls, hist, r)
    return _finish(res, raise_on_failure, what, tol)


def levenberg_marquardt(F: Residual, x0: Sequence[float], tol: float = 1e-10, max_iter: int = 100, *,
                        fd_step: float = 1e-7, mu0: float = 1e-3, raise_on_failure: bool = False,
                        what: str = "Levenberg-Marquardt") -> SolveResult:
    """Damped Gauss-Newton: (J^T J + mu diag(J^T J)) dx = -J^T F, mu adapted (Marquardt's scaling).

    A trial is accepted when |F|^2 decreases (mu / 3), else rejected (mu * 4);
    the Jacobian (forward differences) is recomputed after each accepted step.
    Stops at max|F| <= tol, after ``max_iter`` trials, or when mu exceeds 1e16
    (no descent at any damping: STALLED).
    """
    Fc, x, r, hist, status = _start(F, x0, tol, max_iter)
    it, mu, J = 0, mu0, None
    while status is None and it < max_iter:
        it += 1
        if J is None:
            J = _forward(Fc, x, r, fd_step)
            if not np.all(np.isfinite(J)):
                status = Status.SINGULAR  # a difference column left the feasible set
                break
            A, g = J.T @ J, J.T @ r
            D = np.diag(np.maximum(np.diag(A), 1e-12))
        try:
            dx = np.linalg.solve(A + mu * D, -g)
        except np.linalg.LinAlgError:
            mu *= 4
            continue
        rn = Fc(x + dx)
        if np.all(np.isfinite(rn)) and rn @ rn < r @ r:
            x, r, J, mu = x + dx, rn, None, max(mu / 3, 1e-12)
            hist.append(_norm(r))
            if hist[-1] <= tol:
                status = Status.CONVERGED
        else:
            mu *= 4
            if mu > 1e16:
                status = Status.STALLED
    status = Status.NOT_CONVERGED if status is None else status
    res = SolveResult(x, _norm(r), status, "levenberg-marquardt", it, Fc.calls, hist, r)
    return _finish(res, raise_on_failure, what, tol)


def nelder_mead(F: Residual, x0: Sequence[float], tol: float = 1e-10, max_iter: int = 2000, *,
                fatol: float = 1e-10, xatol: float = 1e-4, raise_on_failure: bool = False,
                what: str = "Nelder-Mead") -> SolveResult:
    """Nelder-Mead on |F|^2 (non-finite F counts as +inf), scipy's implementation.

    Converged means max|F| <= tol at the result: the simplex's own stopping rule
    (``fatol``, ``xatol``) is a minimiser's, not a root's, so it is checked here.
    """
    _check(tol, max_iter)
    Fc = _Counted(F)
    r0 = Fc(np.asarray(x0, dtype=float))
    if not np.all(np.isfinite(r0)):  # a simplex on a plateau of +inf cannot move: say so at once
        return _finish(SolveResult(np.asarray(x0, dtype=float), math.inf, Status.NON_FINITE, "nelder-mead", 0,
                                   Fc.calls, [math.inf], r0), raise_on_failure, what, tol)

    def objective(x):
        r = Fc(x)
        return float(r @ r) if np.all(np.isfinite(r)) else math.inf
    res = minimize(objective, np.asarray(x0, dtype=float), method="Nelder-Mead",
                   options=dict(fatol=fatol, xatol=xatol, maxiter=max_iter, maxfev=10 * max_iter))
    x = np.asarray(res.x, dtype=float)
    fx = Fc(x)
    rn = _norm(fx)
    status = Status.CONVERGED if rn <= tol else (Status.NON_FINITE if not math.isfinite(rn) else Status.NOT_CONVERGED)
    out = SolveResult(x, rn, status, "nelder-mead", int(res.nit), Fc.calls, [rn], fx)
    return _finish(out, raise_on_failure, what, tol)


#: the default chain of :func:`solve`
METHODS: dict[str, Callable[..., SolveResult]] = {
    "newton-broyden": lambda F, x0, tol: newton(F, x0, tol, broyden=True),
    "newton": lambda F, x0, tol: newton(F, x0, tol),
    "levenberg-marquardt": lambda F, x0, tol: levenberg_marquardt(F, x0, tol),
    "nelder-mead": lambda F, x0, tol: nelder_mead(F, x0, tol),
}
DEFAULT_CHAIN = ("newton-broyden", "levenberg-marquardt", "nelder-mead")


def solve(F: Residual, x0: Sequence[float], tol: float = 1e-10, chain: Sequence[str] = DEFAULT_CHAIN, *,
          polish: bool = True, raise_on_failure: bool = False, what: str = "the solve") -> SolveResult:
    """Each method of ``chain`` in turn from x0 until one converges; the result names the path.

    Nelder-Mead rarely meets a root's tolerance by itself; with ``polish`` its
    best point is handed to Newton (method "nelder-mead+newton").  If every
    method fails, the result has the last attempt's status, the best
    (smallest-residual) point of all attempts as ``x`` and every attempt listed.
    """
    unknown = [m for m in chain if m not in METHODS]
    if unknown or not chain:
        raise ValueError(f"solver chain {list(chain)!r}: methods must be a non-empty list from {list(METHODS)}")
    attempts: list[SolveResult] = []
    calls = 0
    for name in chain:
        res = METHODS[name](F, x0, tol)
        calls += res.calls
        if not res.success and polish and name == "nelder-mead" and math.isfinite(res.residual):
            pol = newton(F, res.x, tol)
            calls += pol.calls
            if pol.success:
                res = SolveResult(pol.x, pol.residual, pol.status, "nelder-mead+newton", res.iterations + pol.iterations,
                                  res.calls + pol.calls, res.history + pol.history, pol.fx)
        if res.success:
            res.calls, res.attempts = calls, attempts
            return res
        attempts.append(res)
    best = min(attempts, key=lambda a: a.residual)
    out = SolveResult(best.x, best.residual, attempts[-1].status, "+".join(chain), sum(a.iterations for a in attempts),
                      calls, best.history, best.fx, attempts)
    return _finish(out, raise_on_failure, what, tol)


def fixed_point(P: Callable[[np.ndarray], np.ndarray], x0: Sequence[float], tol: float = 1e-10, max_iter: int = 30,
                *, jacobian: Callable[[np.ndarray], np.ndarray] | None = None, **kw) -> SolveResult:
    """Newton on P(x) - x = 0; ``jacobian`` is DP (the identity is subtracted here).

    Fixed points of return maps are unstable as often as stable, so there is no
    iteration x <- P(x) here: Newton converges either way.  Raises on failure
    unless ``raise_on_failure=False`` is passed.
    """
    kw.setdefault("raise_on_failure", True)
    kw.setdefault("what", "the fixed-point Newton")

    def F(x):
        return np.asarray(P(x), dtype=float) - x
    jac = None if jacobian is None else (lambda x: np.asarray(jacobian(x), dtype=float) - np.eye(len(x)))
    return newton(F, x0, tol, max_iter, jacobian=jac, **kw)
