"""Range of convergence of the four gaits (Sec. 6: "the linear Poincare map by
approximation of dynamics has narrow range of convergence").

A start is the fixed point of a return map plus a perturbation r s_i e_i along one
section coordinate i (either sign), in units of that coordinate's scale s_i
(:func:`section_scales`).  Along each such ray the largest converging r is found by
geometric bisection, for two maps:

* the paper's recursive hop map (14)-(18) on xbar_f = [th1, th1d, th2, xd] (every
  matrix of (13) evaluated at the state it acts on, :func:`gaits.hop_map`);
* the full nonlinear closed-loop model's lift-off return map on
  z = [th1, th1d, th2, dd] (:class:`poincare.FullHopper`), hop after hop of one
  continuous simulation (:class:`FullReturnMap`).

A start *converges* if, within a horizon of hops and without a failure (a fall,
an invalid reset, no lift-off, the stance map's d'_td >= 0), the Lyapunov level
V = e^T P e of the error, P from J^T P J - P = -I (J the map's Jacobian at the fixed
point, in scaled coordinates), falls to ``q`` times its start value.  In the linear
regime V decreases every hop; the horizon of
a ray is ``horizon_factor`` times the hops the linearization J needs to reach ``q``
from that direction (so every small start passes by construction), capped.  V rising
above ``growth`` V0 ends a run early as diverging.  A fixed point with rho(J) >= 1 has no basin (radius 0, no sweep).
Bisection along a ray assumes the converging set is an interval there.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.linalg import solve_discrete_lyapunov

from ..core import fd
from ..core.status import DESCRIPTION, Status
from . import gaits as hopper_gaits
from . import model as hopper_model
from .maps import Plant
from .model import FALL_ANGLE

#: coordinates of the two sections and their scales (choice basin_scale)
LINEAR_COORDS = ["th1", "dth1", "th2", "dx"]
FULL_COORDS = ["th1", "dth1", "th2", "dd"]


#: what each status of a non-converging start means (keys: :class:`~gaitlab.core.status.Status`)
STATUS_TEXT = {
    Status.TERMINAL: "falls (|th1| past 60 deg)",
    Status.FALL: "falls (|th1| past 60 deg)",
    Status.INVALID_START: "the start is not a valid lift-off state",
    Status.IRREGULAR_HOP: "a hop without the apex, touch-down, bottom, lift-off sequence",
    Status.INVALID_RESET: "impossible hop (an event indicator <= 0 right after a reset: lift-off without upward speed, "
                          "or the toe below the ground at the apex)",
    Status.NO_EVENT: "no touch-down or lift-off within 2 s",
    Status.SOLVER_FAILED: "integrator failure",
    Status.STANCE_INVALID: "the approximate stance (9) is undefined (d'_td >= 0)",
    Status.DIVERGING: "Lyapunov level above growth x V0, or the state no longer finite",
    Status.NO_CONTRACTION: "no contraction to q V0 within the horizon",
}


def describe(status: str | None) -> str:
    if status is None:
        return "none"
    return STATUS_TEXT.get(status, DESCRIPTION.get(status, status))


def section_scales(pl: Plant, dd0: float) -> np.ndarray:
    """Scale of [th1, th1d, th2, xd or dd]: the fall angle for both angles, dd0 / r_c
    for the leg rate (toe speed dd0 about the COM), the design touch-down speed dd0."""
    if not dd0 > 0:
        raise ValueError(f"dd0 = {dd0!r} must be > 0 (the design touch-down speed sets the velocity scale)")
    return np.array([FALL_ANGLE, dd0 / pl.r_c, FALL_ANGLE, dd0])


def directions(n: int = 4) -> list[tuple[int, float]]:
    """(coordinate index, sign) of the 2n rays, in a fixed order."""
    return [(i, s) for i in range(n) for s in (1.0, -1.0)]


@dataclass(frozen=True)
class Lyapunov:
    """V(e) = (e/s)^T P (e/s) with J_s^T P J_s - P = -I, J_s the scaled Jacobian."""

    P: np.ndarray
    scale: np.ndarray
    rho: float

    @classmethod
    def of(cls, J, scale) -> Lyapunov | None:
        J = np.asarray(J, float)
        scale = np.asarray(scale, float)
        rho = float(np.max(np.abs(np.linalg.eigvals(J))))
        if rho >= 1.0:
            return None
        Js = J * scale[None, :] / scale[:, None]
        P = solve_discrete_lyapunov(Js.T, np.eye(len(scale)))
        return cls(0.5 * (P + P.T), scale, rho)

    def __call__(self, e) -> float:
        u = np.asarray(e, float) / self.scale
        return float(u @ self.P @ u)

    def linear_hops(self, J, e, q: float, cap: int) -> int:
        """Hops the linearization J needs from the error e to reach V <= q V(e) (cap if never)."""
        if not 0 < q < 1:
            raise ValueError(f"contraction level q = {q!r} must be in (0, 1)")
        V0, x = self(e), np.asarray(e, float)
        for k in range(1, cap + 1):
            x = np.asarray(J, float) @ x
            if self(x) <= q * V0:
                return k
        return cap


def converges(m, x_star, dx, lyap: Lyapunov, q: float, hops: int, growth: float) -> dict:
    """Run the map ``m`` (start/step/section, see :class:`PointMap`) from x* + dx until the
    Lyapunov level is q V0 (converged), exceeds growth V0 (diverging), or ``hops`` run out."""
    x_star = np.asarray(x_star, float)
    V0 = lyap(dx)
    s = m.start(x_star + np.asarray(dx, float))
    ratio = 1.0
    for k in range(1, hops + 1):
        status, s = m.step(s)
        if status != Status.OK:
            return dict(converged=False, status=status, hops=k, ratio=None)
        ratio = lyap(m.section(s) - x_star) / V0
        if not np.isfinite(ratio) or ratio > growth:
            return dict(converged=False, status=Status.DIVERGING, hops=k, ratio=ratio if np.isfinite(ratio) else None)
        if ratio <= q:
            return dict(converged=True, status=Status.CONTRACTED, hops=k, ratio=ratio)
    return dict(converged=False, status=Status.NO_CONTRACTION, hops=hops, ratio=ratio)


def bisect_radius(test, r_min: float, r_max: float, steps: int) -> dict:
    """Geometric bisection of the largest converging amplitude on [r_min, r_max].

    ``test(r)`` -> dict with 'converged'.  ``steps`` trials halve the bracket in log r;
    if none failed, r_max itself is tried.  Returns r_in (largest tested amplitude that
    converged, 0 if none), r_out (smallest that did not, None if none) and the trials.
    """
    if not 0 < r_min < r_max:
        raise ValueError(f"need 0 < r_min < r_max, got r_min = {r_min!r}, r_max = {r_max!r}")
    if steps < 1:
        raise ValueError(f"bisection steps = {steps!r} must be >= 1")
    lo, hi, r_in, r_out, trials = r_min, r_max, 0.0, None, []
    for _ in range(steps):
        r = math.sqrt(lo * hi)
        t = dict(test(r), r=r)
        trials.append(t)
        if t["converged"]:
            r_in, lo = r, r
        else:
            r_out, hi = r, r
    if r_out is None:  # no failure found: try the end of the range itself
        t = dict(test(r_max), r=r_max)
        trials.append(t)
        r_in, r_out = (r_max, None) if t["converged"] else (r_in, r_max)
    return dict(r_in=r_in, r_out=r_out, trials=trials)


class PointMap:
    """A map whose state is its section point: ``f(x) -> (status, x_next)``, status OK or a failure."""

    def __init__(self, f):
        self.f = f

    def start(self, x):
        return np.asarray(x, float)

    def step(self, s):
        return self.f(s)

    def section(self, s):
        return s


def linear_map(pl, Ks, Kf, cf, cs, vertical, sigma_s=1.0) -> PointMap:
    """One hop of the paper's recursive map, with the same fall rule as the full model."""
    def step(x):
        try:
            nxt = hopper_gaits.hop_map(pl, x, Ks, Kf, cf, cs, vertical, sigma_s)
        except ValueError:
            return Status.STANCE_INVALID, x
        if not np.all(np.isfinite(nxt)):
            return Status.DIVERGING, x  # was "diverged", a status STATUS_TEXT did not know
        if abs(nxt[0]) > FALL_ANGLE:
            return Status.FALL, nxt
        return Status.OK, nxt
    return PointMap(step)


class FullReturnMap:
    """Hop after hop of ONE continuous simulation of the full model, section z at each lift-off.

    The state carried between hops is the simulator's (x, discretes, mode, t), not z: far from
    the fixed point a lift-off can come before the upper-body swing of (7) has ended, and then
    z = [th1, th1d, th2, dd] does not determine the future (th2' and the reference do).
    """

    def __init__(self, fh, rtol: float, atol: float):
        self.fh, self.tol = fh, dict(rtol=rtol, atol=atol)

    def start(self, z):
        try:
            x0, d0 = self.fh.start_at_liftoff(z)
        except (ValueError, RuntimeError, FloatingPointError) as exc:
            return (Status.INVALID_START, str(exc))
        return (x0, d0, hopper_model.FLIGHT_UP, 0.0, np.asarray(z, float))

    def step(self, s):
        if isinstance(s[0], str):  # start() failed
            return Status.INVALID_START, s
        x, d, mode, t, _ = s
        fh = self.fh
        try:
            tr = fh.engine.simulate(x, fh.p, d0=d, mode0=mode, t0=t, max_events=4, max_interval=2.0, **self.tol)
        except RuntimeError as exc:
            # the C engine raises where the reference returns SOLVER_FAILED (a step size underflow)
            if not str(exc).startswith("gl_simulate failed"):
                raise
            return Status.SOLVER_FAILED, s
        if tr.status != Status.MAX_EVENTS:
            return tr.status, s
        if tr.events[-1].name != "liftoff":
            return Status.IRREGULAR_HOP, s
        xm = tr.events[-1].x_minus
        z = np.array([xm[fh.names.index(k)] for k in FULL_COORDS])
        return Status.OK, (tr.x_final, tr.d_final, tr.mode_final, tr.t_final, z)

    def section(self, s):
        return s[4]


def jacobian(m, x, h: float = 1e-6) -> np.ndarray:
    """Central finite differences of one step of the map ``m`` at x."""
    x = np.asarray(x, float)

    def one_step(xx):
        st, s = m.step(m.start(xx))
        if st != Status.OK:
            raise RuntimeError(f"the map fails next to its fixed point {list(x)}: {st}")
        return m.section(s)
    return fd.central(one_step, x, h)


def sweep(m, x_star, J, scale, coords, opts: dict) -> dict:
    """Bisection along every coordinate ray; radius = the smallest r_in over the rays.

    Horizon of a ray: ``horizon_factor`` times the hops its linearization needs
    (so small starts pass by construction), capped at ``max_hops``."""
    J = np.asarray(J, float)
    lyap = Lyapunov.of(J, scale)
    rho = float(np.max(np.abs(np.linalg.eigvals(J))))
    if lyap is None:
        return dict(rho=rho, stable=False, rays=[], radius=0.0, narrowest=None,
                    note=f"fixed point unstable (rho(J) = {rho:.3f} >= 1): no neighbourhood converges")
    q, cap, growth = float(opts["q"]), int(opts["max_hops"]), float(opts["growth"])
    rays = []
    for i, sgn in directions(len(coords)):
        e = np.zeros(len(coords))
        e[i] = sgn * scale[i]
        n_lin = lyap.linear_hops(J, e, q, cap)
        hops = int(min(cap, math.ceil(float(opts["horizon_factor"]) * n_lin)))
        res = bisect_radius(lambda r, e=e, hops=hops: converges(m, x_star, r * e, lyap, q, hops, growth),
                            float(opts["r_min"]), float(opts["r_max"]), int(opts["steps"]))
        rays.append(dict(coord=coords[i], sign=int(sgn), linear_hops=n_lin, horizon=hops, **res))
    k = int(np.argmin([r["r_in"] for r in rays]))
    return dict(rho=rho, stable=True, rays=rays, radius=rays[k]["r_in"], narrowest=ray_name(rays[k]), note="")


def ray_name(ray: dict) -> str:
    """'+th1', '-dd', ...: the sign and coordinate of a ray."""
    return f"{'+' if ray['sign'] > 0 else '-'}{ray['coord']}"


def measure_gait(cfg, gait: str, t2_gait: dict, run: dict, engine: str = "python") -> dict:
    """Both sweeps for one gait: t2_gait is its entry of table2.json, run its gait json;
    ``engine`` ("python" or "c") runs the full model's hops."""
    from . import analysis as hopper_analysis
    from .poincare import FullHopper
    opts = cfg["basin"]
    pl = hopper_analysis.plant(cfg)
    scale = section_scales(pl, float(cfg["plant"]["dd0"]["value"]))
    Ks, Kf, _, cs = hopper_analysis.published_gait(cfg, gait)
    inv = t2_gait["inverse"]
    lin = linear_map(pl, Ks, Kf, np.array(inv["c_f"]), cs, hopper_gaits.Vertical(dy=inv["dy"]))
    x_star = np.array(inv["x"])
    lin_res = sweep(lin, x_star, jacobian(lin, x_star), scale, LINEAR_COORDS, opts)
    fh = FullHopper(run["params"], engine=engine)
    full = FullReturnMap(fh, float(opts["rtol"]), float(opts["atol"]))
    full_res = sweep(full, np.array(run["z_star"]), np.array(run["jacobian"]), scale, FULL_COORDS, opts)
    return dict(gait=gait, scale=scale, x_star_linear=x_star, z_star_full=run["z_star"],
                linear=lin_res, full=full_res)


def summarize(per_gait: dict, narrow: float, rho_abar: dict) -> dict:
    """Per gait: basin radii (fraction of the scale) of both maps, the narrowest ray and
    whether the failure bounding it is a definite one; the claim's verdict (choice basin_narrow)."""
    rows = {}
    for g, r in per_gait.items():
        full, lin = r["full"], r["linear"]
        ray = next((x for x in full["rays"] if ray_name(x) == full["narrowest"]), None)
        bound = None
        if ray is not None and ray["r_out"] is not None:
            bound = next(t["status"] for t in ray["trials"] if t["r"] == ray["r_out"])
        rows[g] = dict(full_radius=full["radius"], full_narrowest=full["narrowest"], full_rho=full["rho"],
                       full_r_out=None if ray is None else ray["r_out"], full_bound_status=bound,
                       full_note=full["note"], linear_radius=lin["radius"], linear_narrowest=lin["narrowest"],
                       linear_rho=lin["rho"], rho_Abar=float(rho_abar[g]),
                       Abar_basin_unbounded=bool(rho_abar[g] < 1.0),
                       narrow=bool(full["radius"] < narrow))
    return dict(threshold=narrow, gaits=rows, narrow_all=bool(all(v["narrow"] for v in rows.values())))
