"""Method (b) of stability: the Jacobian of the full impact-to-impact return map.

Section: just after a heel strike, s = q1 + q2 + 2 psi = 0 (the image of the
switching surface under the relabelling), with coordinates y = (q1, dq1, dq2).
The return map P(y) integrates (3.7) to the next heel strike and applies the
impact map with relabelling.  Its Jacobian is computed

* by central finite differences with Richardson extrapolation, and
* by the variational equations dPhi/dt = Df Phi along the step and the
  saltation matrix at the strike: DP = R DDelta (I - f- grad(s)^T / (grad(s) . f-)) Phi(T) E,
  with E = dx/dy the section's embedding and R the read-out of y.
"""
from __future__ import annotations

from functools import lru_cache

import numpy as np
from scipy.integrate import solve_ivp

from ..core import fd, solve
from ..core.section import ReturnMap, Section
from .fast import Biped, _compiled
from .model import build_model

RTOL, ATOL = 1e-12, 1e-12


def embed(y, psi) -> np.ndarray:
    """Post-impact state on the section from y = (q1, dq1, dq2)."""
    return np.array([y[0], -y[0] - 2 * psi, y[1], y[2]])


def read(x) -> np.ndarray:
    return np.array([x[0], x[2], x[3]])


E_EMBED = np.array([[1.0, 0, 0], [-1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0]])
R_READ = np.array([[1.0, 0, 0, 0], [0, 0, 1.0, 0], [0, 0, 0, 1.0]])


def return_map(biped: Biped, y) -> np.ndarray:
    r = biped.step(embed(y, biped.psi), rtol=RTOL, atol=ATOL)
    if not r.ok:
        raise RuntimeError(f"no heel strike from y = {list(y)}: {r.status}")
    return read(r.x_plus)


def jacobian_fd(biped: Biped, y, h: float = 2e-4) -> np.ndarray:
    """Central differences at h and h/2, Richardson-extrapolated (error O(h^4))."""
    return fd.richardson(lambda yy: return_map(biped, yy), y, h)


def jacobian_variational(biped: Biped, y) -> tuple[np.ndarray, dict]:
    """Variational equations along the step plus the saltation matrix at the strike."""
    c, p = _compiled(), biped.p
    x0 = embed(y, biped.psi)

    def rhs(_t, z):
        biped.n_rhs += 1
        x = z[:4]
        Phi = z[4:].reshape(4, 4)
        J = np.array(c["J"](*x, *p))
        return np.concatenate([c["f"](*x, *p), (J @ Phi).ravel()])

    def strike(_t, z):
        return c["indicator"](*z[:4], *p)
    strike.terminal, strike.direction = True, -1.0
    z0 = np.concatenate([x0, np.eye(4).ravel()])
    t0 = 0.0
    while True:
        sol = solve_ivp(rhs, (t0, 10.0), z0, method="DOP853", rtol=RTOL, atol=ATOL, events=[strike])
        if sol.status != 1:
            raise RuntimeError("variational integration found no heel strike")
        te, ze = sol.t_events[0][0], sol.y_events[0][0]
        if c["guard"](*ze[:4], *p) > 0:
            break
        t0, z0 = te, ze  # legs passing
        z0 = solve_ivp(rhs, (t0, t0 + 1e-6), z0, method="DOP853", rtol=RTOL, atol=ATOL).y[:, -1]
        t0 += 1e-6
    xm = ze[:4]
    Phi = ze[4:].reshape(4, 4)
    fm = np.array(c["f"](*xm, *p))
    grad = np.array(c["grad_s"](*xm, *p))
    saltation_free = np.eye(4) - np.outer(fm, grad) / (grad @ fm)  # time-to-impact correction
    DDelta = np.array(c["dreset"](*xm, *p))
    J = R_READ @ DDelta @ saltation_free @ Phi @ E_EMBED
    xp = np.array(c["reset"](*xm, *p))
    fp = np.array(c["f"](*xp, *p))
    saltation = DDelta + np.outer(fp - DDelta @ fm, grad) / (grad @ fm)
    monodromy = saltation @ Phi
    return J, {"T": te, "x_minus": xm, "x_plus": xp, "Phi": Phi, "saltation": saltation,
               "monodromy": monodromy}


def multipliers(J) -> np.ndarray:
    """Eigenvalues sorted by modulus then real part."""
    ev = np.linalg.eigvals(J)
    return ev[np.lexsort((ev.imag, ev.real, np.abs(ev)))]


def n_step_map(biped: Biped, y, n: int) -> np.ndarray:
    for _ in range(n):
        y = return_map(biped, y)
    return y


def periodic_orbit(biped: Biped, y0, n: int = 1, tol: float = 1e-11, max_iter: int = 20) -> tuple[np.ndarray, float]:
    """Newton (full steps, forward-difference Jacobian) on P^n(y) - y; raises
    :class:`~gaitlab.core.solve.NotConverged` if max|P^n(y) - y| stays above ``tol``."""
    res = solve.fixed_point(lambda y: n_step_map(biped, y, n), y0, tol, max_iter, line_search=False,
                            what=f"Newton on P^{n} of the biped")
    return res.x, res.residual


def jacobian_n_step(biped: Biped, y, n: int) -> np.ndarray:
    """Jacobian of P^n as the product of one-step variational Jacobians."""
    J = np.eye(3)
    for _ in range(n):
        Jk, info = jacobian_variational(biped, y)
        J = Jk @ J
        y = read(info["x_plus"])
    return J


#: the biped's HybridModel, built once (the engines are cached per model instance)
core_model = lru_cache(maxsize=1)(build_model)


def section(psi: float) -> Section:
    """The heel-strike section of the HybridModel: y = (q1, dq1, dq2) just after a strike."""
    def start(y, _p):
        return embed(y, psi), None, None

    def read_out(ev, _p):
        return read(ev.x_plus)
    return Section(events=("heel_strike",), coords=("q1", "dq1", "dq2"), embed=start, read=read_out)


def core_map(biped: Biped, engine: str = "python", rtol: float = RTOL, atol: float = ATOL) -> ReturnMap:
    """The return map P of :func:`return_map`, run on the HybridModel by ``engine`` ("python" or "c")."""
    model = core_model()
    p = model.parameter_vector(dict(zip(("m", "mH", "a", "b", "g", "psi"), biped.p)))
    return ReturnMap(model, section(biped.psi), p, engine, rtol=rtol, atol=atol)
