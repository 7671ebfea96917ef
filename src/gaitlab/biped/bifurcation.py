"""The biped's bifurcation diagram over the slope psi: continuation, flips, cascade, brute force.

* Continuation: the period-n orbit is followed in psi by Newton on P^n(y) - y of
  the compiled return map (:mod:`.engine`), a secant predictor from the last two
  solutions; its multipliers are the eigenvalues of D(P^n) by Richardson-extrapolated
  central differences of the compiled map (not variational equations: issue 12
  item 5 is elsewhere).
* A flip is where a real multiplier of the period-n orbit passes -1.  It is
  located by bisection on g(psi) = lambda_min(psi) + 1 (lambda_min the most negative
  real multiplier, the orbit re-solved at every trial slope), started from the
  continuation step where g changes sign, until the bracket is narrower than
  ``tol_deg``.  Verified: g has opposite signs at the bracket's ends and each |g|
  there exceeds the Jacobian's error estimate (Richardson minus the plain central
  difference), so the sign is not noise.
* From each flip the period-2n orbit is started on the flip's eigenvector,
  just beyond the flip, and continued to its own flip.
* The brute-force attractor diagram (:func:`attractor_point`): at each slope an
  independent run (so the sweep shards) from the period-1 orbit of that slope,
  slightly perturbed, and the step periods after the transient.
"""
from __future__ import annotations

import math

import numpy as np

from . import engine as biped_engine
from .model import stable_gait_start
from .returnmap import read

#: integrator tolerance of the continuation and the flips (the Jacobian's noise is about RTOL / H)
RTOL = 1e-12
#: finite-difference step of the period-n multipliers: H / n (Richardson at h and h/2; the error
#: estimate is the difference to the same extrapolation at 2h, which bounds the error at h)
H = 3e-4
#: a start this far from an unstable period-1 orbit leaves it (each section coordinate)
KICK = 1e-4


def _g(P: biped_engine.ReturnMap, y, n: int) -> tuple[float, float, np.ndarray]:
    """(lambda_min + 1, error estimate of lambda_min, multipliers) of the period-n orbit at y."""
    J = P.jacobian(y, n, h=H / n)
    J_plain = P.jacobian(y, n, h=2 * H / n)  # the same extrapolation at twice the step: its error bounds J's
    lam = biped_engine.multipliers(J)
    real = [v.real for v in lam if abs(v.imag) < 1e-12]
    if not real:
        return math.inf, 0.0, lam
    lam_plain = biped_engine.multipliers(J_plain)
    real_plain = [v.real for v in lam_plain if abs(v.imag) < 1e-12]
    err = abs(min(real) - min(real_plain)) if real_plain else math.inf
    return min(real) + 1.0, err, lam


def _solve(psi_deg: float, y, n: int, overrides: dict, rtol: float = RTOL):
    P = biped_engine.ReturnMap(biped_engine.parameters(math.radians(psi_deg), **overrides), rtol=rtol)
    y, res = P.orbit(y, n)
    if not np.isfinite(res) or res > 1e-9:
        raise RuntimeError(f"period-{n} orbit not found at psi = {psi_deg} deg (residual {res:.2e})")
    return P, y


def _row(psi_deg, y, n, g, lam, P):
    T = biped_engine.walk(P.p, biped_engine.embed(y, P.psi), n).T
    return {"psi_deg": float(psi_deg), "period": n, "y": [float(v) for v in y], "T": [float(v) for v in T],
                "multipliers": [[float(v.real), float(v.imag)] for v in lam],
                "max_modulus": float(np.max(np.abs(lam))), "stable": bool(np.max(np.abs(lam)) < 1.0), "g": float(g)}


def continue_orbit(n: int, y0, psi0: float, psi1: float, dpsi: float, overrides: dict | None = None) -> dict:
    """Follow the period-n orbit from psi0 towards psi1 (deg) in steps dpsi; stop at its flip or its end."""
    overrides = overrides or {}
    rows, hist = [], []
    y = np.asarray(y0, float)
    psi, sgn = psi0, math.copysign(1.0, psi1 - psi0)
    flip_bracket = None
    while sgn * (psi1 - psi) > -1e-12:
        if len(hist) >= 2:  # secant predictor
            (pa, ya), (pb, yb) = hist[-2], hist[-1]
            y = yb + (yb - ya) * (psi - pb) / (pb - pa)
        try:
            P, y = _solve(psi, y, n, overrides)
        except (RuntimeError, np.linalg.LinAlgError):
            break
        g, _, lam = _g(P, y, n)
        rows.append(_row(psi, y, n, g, lam, P))
        hist.append((psi, y.copy()))
        if len(rows) > 1 and np.isfinite(rows[-2]["g"]) and rows[-2]["g"] * g < 0:
            flip_bracket = (rows[-2]["psi_deg"], psi, hist[-2][1], y.copy())
            break
        psi = psi + sgn * dpsi
    return {"period": n, "rows": rows, "flip_bracket": flip_bracket}


def locate_flip(n: int, lo: float, hi: float, y_lo, y_hi, tol_deg: float, overrides: dict | None = None) -> dict:
    """Bisection on g(psi) = lambda_min + 1 in [lo, hi] (deg) to a bracket narrower than tol_deg."""
    overrides = overrides or {}
    P, y_lo = _solve(lo, y_lo, n, overrides)
    g_lo, e_lo, _ = _g(P, y_lo, n)
    P, y_hi = _solve(hi, y_hi, n, overrides)
    g_hi, e_hi, _ = _g(P, y_hi, n)
    if g_lo * g_hi >= 0:
        raise ValueError(f"no sign change of lambda_min + 1 between {lo} and {hi} deg ({g_lo}, {g_hi})")
    it = 0
    while hi - lo > tol_deg:
        mid = (lo + hi) / 2
        y_mid = (y_lo + y_hi) / 2
        P, y_mid = _solve(mid, y_mid, n, overrides)
        g_mid, e_mid, _ = _g(P, y_mid, n)
        if g_mid * g_lo > 0:
            lo, y_lo, g_lo, e_lo = mid, y_mid, g_mid, e_mid
        else:
            hi, y_hi, g_hi, e_hi = mid, y_mid, g_mid, e_mid
        it += 1
    P, y_mid = _solve((lo + hi) / 2, (y_lo + y_hi) / 2, n, overrides)
    J = P.jacobian(y_mid, n, h=H / n)
    lam, vec = np.linalg.eig(J)
    k = int(np.argmin(np.abs(lam + 1)))
    T = biped_engine.walk(P.p, biped_engine.embed(y_mid, P.psi), n, rtol=RTOL, atol=RTOL).T
    return {"period": n, "psi_deg": (lo + hi) / 2, "bracket_deg": [lo, hi], "T": [float(v) for v in T], "width_deg": hi - lo, "bisections": it,
                "g_ends": [g_lo, g_hi], "jacobian_error_ends": [e_lo, e_hi],
                "verified": bool(g_lo * g_hi < 0 and abs(g_lo) > e_lo and abs(g_hi) > e_hi and hi - lo <= tol_deg),
                "y": [float(v) for v in y_mid], "eigenvector": [float(v) for v in np.real(vec[:, k])],
                "multiplier": float(lam[k].real)}


def _double(flip: dict, dpsi: float, overrides: dict) -> np.ndarray:
    """A start for the period-2n orbit just beyond the flip: the flip orbit plus the eigenvector."""
    n = flip["period"]
    psi = flip["bracket_deg"][1] + dpsi
    v = np.array(flip["eigenvector"])
    y_flip = np.array(flip["y"])
    for amp in (1e-3, 3e-3, 1e-2, 3e-2):  # the new orbit's amplitude grows like sqrt(psi - psi_flip)
        for s in (1, -1):
            try:
                P, y = _solve(psi, y_flip + s * amp * v, 2 * n, overrides)
            except (RuntimeError, np.linalg.LinAlgError):
                continue
            if np.max(np.abs(P(y, n) - y)) > 1e-7:  # not the period-n orbit again
                return y
    raise RuntimeError(f"no period-{2 * n} orbit found next to the flip at {flip['psi_deg']} deg")


def cascade(cfg: dict) -> dict:
    """Period-1 from the config's slope to its flip, then period 2, 4, 8 from each flip to its own."""
    c = cfg["bifurcation"]
    tol = float(c["flip_tol_deg"])
    y = read(stable_gait_start())
    psi0 = float(c["psi_start_deg"])
    branches, flips = [], []
    dpsi = float(c["dpsi_deg"])
    for n in (1, 2, 4, 8)[: int(c["levels"])]:
        br = continue_orbit(n, y, psi0, float(c["psi_max_deg"]), dpsi)
        branches.append({"period": n, "rows": br["rows"]})
        if br["flip_bracket"] is None:
            break
        lo, hi, y_lo, y_hi = br["flip_bracket"]
        fl = locate_flip(n, lo, hi, y_lo, y_hi, tol)
        flips.append(fl)
        interval = fl["psi_deg"] - (flips[-2]["psi_deg"] if len(flips) > 1 else psi0)
        dpsi = max(interval / float(c["steps_per_interval"]), 10 * tol)
        psi0 = fl["bracket_deg"][1] + dpsi
        y = _double(fl, dpsi, {})
    # the period-1 orbit below the start slope (stable there), down to the bottom of the range
    down = continue_orbit(1, read(stable_gait_start()), float(c["psi_start_deg"]), float(c["psi_min_deg"]),
                          float(c["dpsi_deg"]))
    branches.insert(0, dict(period=1, rows=down["rows"][::-1], below_start=True))
    # the period-1 orbit beyond its flip: unstable, continued to the end of the range
    if flips:
        f1 = flips[0]
        br = continue_orbit(1, np.array(f1["y"]), f1["bracket_deg"][1], float(c["psi_max_deg"]),
                            float(c["dpsi_deg"]))
        branches.append({"period": 1, "rows": br["rows"], "beyond_flip": True})
    psis = [f["psi_deg"] for f in flips]
    ratios = [(psis[k + 1] - psis[k]) / (psis[k + 2] - psis[k + 1]) for k in range(len(psis) - 2)]
    return {"branches": branches, "flips": flips, "feigenbaum_ratios": ratios, "feigenbaum_delta": 4.669201609102990}


# --- brute force: one independent run per slope -------------------------------------------------

def attractor_start(psi_deg: float, overrides: dict | None = None) -> np.ndarray:
    """The period-1 orbit at this slope (Newton from the config's 3 deg gait) plus KICK; the 3 deg gait if none."""
    y = read(stable_gait_start())
    try:
        _, y = _solve(psi_deg, y, 1, overrides or {}, rtol=biped_engine.RTOL)  # a start only: the sweep's tolerance
    except (RuntimeError, np.linalg.LinAlgError):
        pass
    return y + KICK


def steady_values(T: np.ndarray, tol: float) -> list[float]:
    """Distinct step periods of a steady tail (sorted, merged within tol)."""
    out: list[float] = []
    for v in np.sort(T):
        if not out or v - out[-1] > tol:
            out.append(float(v))
    return out


def detect_period(T: np.ndarray, tol: float, max_period: int = 64) -> int:
    """Smallest k with T[j + k] = T[j] (within tol) over the tail; 0 if none up to max_period."""
    for k in range(1, max_period + 1):
        if len(T) > 2 * k and np.max(np.abs(T[k:] - T[:-k])) < tol:
            return k
    return 0


def attractor_point(psi_deg: float, n_transient: int, n_keep: int, tol: float, overrides: dict | None = None) -> dict:
    p = biped_engine.parameters(math.radians(psi_deg), **(overrides or {}))
    y = attractor_start(psi_deg, overrides)
    w = biped_engine.walk(p, biped_engine.embed(y, math.radians(psi_deg)), n_transient + n_keep)
    row = {"psi_deg": float(psi_deg), "outcome": w.outcome, "steps": len(w.T)}
    if w.outcome != "walking":
        return {**row, "period": -1, "T": []}
    tail = w.T[n_transient:]
    return {**row, "period": detect_period(tail, tol), "T": steady_values(tail, tol)}


def fall_slope(rows: list[dict]) -> dict:
    """The smallest grid slope from which every larger grid slope falls (brute-force diagram)."""
    rows = sorted(rows, key=lambda r: r["psi_deg"])
    walking = [r["psi_deg"] for r in rows if r["outcome"] == "walking"]
    if not walking:
        return {"psi_deg": None, "last_walking_deg": None}
    last = max(walking)
    after = [r["psi_deg"] for r in rows if r["psi_deg"] > last]
    return {"last_walking_deg": last, "psi_deg": after[0] if after else None,
                "grid_step_deg": float(np.min(np.diff([r["psi_deg"] for r in rows]))) if len(rows) > 1 else None}


def chart_point(mass_ratio: float, length_ratio: float, psi_deg: float, n_steps: int, tol: float,
                m: float, leg: float) -> dict:
    """Existence and stability of the period-1 gait at mH/m and b/a (a + b = leg) and slope psi.

    The walker starts from the 3 deg gait of the config; the period-1 orbit is sought by
    Newton from the run's last state (or from the start if the run falls)."""
    a = leg / (1.0 + length_ratio)
    ov = {"m": m, "mH": mass_ratio * m, "a": a, "b": leg - a}
    p = biped_engine.parameters(math.radians(psi_deg), **ov)
    P = biped_engine.ReturnMap(p)
    y0 = read(stable_gait_start())
    w = biped_engine.walk(p, biped_engine.embed(y0, P.psi), n_steps)
    period = detect_period(w.T[-32:], tol) if w.outcome == "walking" else -1
    row = {"mass_ratio": float(mass_ratio), "length_ratio": float(length_ratio), "outcome": w.outcome,
               "attractor_period": int(period), "period1": False, "max_modulus": None}
    for guess in ([read(w.x_plus[-1])] if len(w.T) else []) + [y0]:
        try:
            y, res = P.orbit(guess, 1)
            if res < 1e-9:
                lam = biped_engine.multipliers(P.jacobian(y, 1))
                return {**row, "period1": True, "max_modulus": float(np.max(np.abs(lam)))}
        except (RuntimeError, np.linalg.LinAlgError):
            continue
    return row
