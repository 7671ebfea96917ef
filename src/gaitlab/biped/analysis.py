"""The numerical results of Chapter 7, recomputed: searches, gaits, stability, runs, family.

``python -m gaitlab.biped.analysis --config config/biped.yaml --out results/biped``
writes ``analysis.json`` and the Markdown tables ``gaits.md``, ``stability.md``
and ``search_cost.md``.
"""
from __future__ import annotations

import argparse
import json
import math
from dataclasses import asdict
from pathlib import Path

import numpy as np

from ..core.config import load as load_validated
from . import returnmap as rm
from . import transverse as tv
from .fast import Biped
from .gaitrel import Gait, Relations
from .search import Problem1, Problem2, nelder_mead, newton

SCHEMA = "workflow/schemas/biped.schema.yaml"


def params(cfg: dict, psi_deg: float | None = None) -> tuple[float, ...]:
    pr = cfg["parameters"]
    psi = pr["psi"]["value"] if psi_deg is None else math.radians(psi_deg)
    return (pr["m"]["value"], pr["mH"]["value"], pr["a"]["value"], pr["b"]["value"], pr["g"]["value"], psi)


def gait_from(res, p) -> Gait:
    return Relations(p).gait(res.x[0], res.x[1], res.gait["d"] if "d" in res.gait else res.x[2])


def stability(gait: Gait, p) -> dict:
    """Multipliers by the two methods (a: Xi; b: finite differences and variational+saltation)."""
    B = Biped(*p)
    y = rm.read(gait.x_plus)
    J_fd = rm.jacobian_fd(B, y)
    J_var, info = rm.jacobian_variational(B, y)
    Xi, xinfo = tv.xi_matrix(gait, p, "text")
    Xi_maple, _ = tv.xi_matrix(gait, p, "maple")
    Xi_q317, _ = tv.xi_matrix(gait, p, "text", impact_matrix="printed")
    lam = {k: rm.multipliers(M) for k, M in (("xi", Xi), ("fd", J_fd), ("variational", J_var), ("xi_maple", Xi_maple),
                                             ("xi_printed_Qminus", Xi_q317))}
    enc = {k: [[float(z.real), float(z.imag)] for z in v] for k, v in lam.items()}
    return {
        "multipliers": enc,
        "max_modulus": {k: float(np.max(np.abs(v))) for k, v in lam.items()},
        "agreement_xi_variational": float(np.max(np.abs(lam["xi"] - lam["variational"]))),
        "agreement_fd_variational": float(np.max(np.abs(lam["fd"] - lam["variational"]))),
        "step_period_reduced": xinfo["T"],
        "step_period_full": info["T"],
        "stable": bool(np.max(np.abs(lam["variational"])) < 1.0),
    }


def clearance(gait: Gait, p) -> dict:
    """Swing-foot clearance along one step: its minimum, and its minimum once the legs have passed."""
    B = Biped(*p)
    r = B.step(gait.x_plus, dense=True, max_step=1e-3)
    c = np.array([B.clearance(x) for x in r.x])
    passed = r.x[:, 1] > r.x[:, 0]
    interior = passed & (r.t < r.T - 0.02 * r.T)
    return {"min": float(c.min()), "t_min": float(r.t[np.argmin(c)]),
            "min_after_legs_pass": float(c[interior].min()) if interior.any() else None,
            "below_slope_fraction": float(np.mean(c < 0))}


def _clearance_x(B: Biped, x, n):
    """Minimum swing-foot clearance of each of ``n`` steps from ``x``."""
    out = []
    for _ in range(n):
        r = B.step(x, dense=True, max_step=1e-3)
        out.append(float(min(B.clearance(z) for z in r.x)))
        x = r.x_plus
    return out


def run(p, x0, n_steps) -> dict:
    B = Biped(*p)
    steps = B.walk(x0, n_steps)
    return {"T": [s.T for s in steps if s.ok], "status": "ok" if all(s.ok for s in steps) else steps[-1].status,
            "x_plus": [list(map(float, s.x_plus)) for s in steps if s.ok]}


def steps_to_converge(T, T_star, tol=1e-3):
    """First step index k (1-based) after which |T_j - T*| <= tol for every j >= k."""
    T = np.asarray(T)
    bad = np.nonzero(np.abs(T - T_star) > tol)[0]
    return int(bad[-1] + 2) if len(bad) else 1


def detect_period(T, tail=16, tol=1e-4, max_period=16) -> int | None:
    T = np.asarray(T)[-tail:]
    for k in range(1, max_period + 1):
        if len(T) > k and np.max(np.abs(T[k:] - T[:-k])) < tol:
            return k
    return None


def family(cfg, selector, start, psis, psi0_deg) -> list[dict]:
    """Continuation in psi of the symmetric gait of one root of (5.13), outwards from psi0."""
    below = [v for v in psis if v < psi0_deg][::-1]
    above = [v for v in psis if v >= psi0_deg]
    rows = _continue(cfg, selector, start, below) + _continue(cfg, selector, start, above)
    return sorted(rows, key=lambda r: r["psi_deg"])


def _continue(cfg, selector, start, psis, min_step=0.005) -> list[dict]:
    """Follow the branch through ``psis`` with a secant predictor; a failed step is halved down to ``min_step`` deg."""
    out = []
    psi0 = cfg["slopes_deg"]["stable"]
    hist = [(psi0, np.array(start, float))]  # (psi, (a, b)) of the last solutions
    alive = True
    for psi_deg in psis:
        row = {"psi_deg": float(psi_deg), "found": False}
        while alive and abs(hist[-1][0] - psi_deg) > 1e-12:
            target = psi_deg
            while True:
                z = hist[-1][1]
                if len(hist) > 1 and hist[-1][0] != hist[-2][0]:
                    z = z + (hist[-1][1] - hist[-2][1]) * (target - hist[-1][0]) / (hist[-1][0] - hist[-2][0])
                res = newton(Problem1(params(cfg, target), selector), z, tol=1e-11)
                if res.success:
                    hist.append((target, np.array(res.x)))
                    break
                step = (target - hist[-1][0]) / 2
                if abs(step) < min_step:
                    alive = False
                    break
                target = hist[-1][0] + step
        if alive or abs(hist[-1][0] - psi_deg) <= 1e-12:
            p = params(cfg, psi_deg)
            gt = Relations(p).gait(*hist[-1][1], Problem1(p, selector).gait(*hist[-1][1]).d)
            B = Biped(*p)
            J, info = rm.jacobian_variational(B, rm.read(gt.x_plus))
            lam = rm.multipliers(J)
            row.update(found=True, a=gt.a, b=gt.b, T=info["T"], max_modulus=float(np.max(np.abs(lam))),
                       multipliers=[[float(v.real), float(v.imag)] for v in lam],
                       clearance=clearance(gt, p))
        else:
            row["last_found_deg"] = float(hist[-1][0])
        out.append(row)
    return out


def analyse(cfg: dict) -> dict:
    s = cfg["search"]
    start = [s["start"]["a0"], s["start"]["b0"]]
    nm_opts = dict(fatol=s["fminsearch"]["TolFun"], xatol=s["fminsearch"]["TolX"])
    p3 = params(cfg, cfg["slopes_deg"]["stable"])
    out: dict = {"params_psi3": p3}
    # --- Problem 1 at 3 deg
    searches = {
        "nm_stable": nelder_mead(Problem1(p3, s["stable_selector"]), start, **nm_opts),
        "newton_stable": newton(Problem1(p3, s["stable_selector"]), start, tol=s["tolerance"]),
        "newton_stable_plain": newton(Problem1(p3, s["stable_selector"]), start, tol=s["tolerance"], broyden=False),
        "nm_unstable": nelder_mead(Problem1(p3, s["unstable_selector"]), start, **nm_opts),
        "newton_unstable_from_start": newton(Problem1(p3, s["unstable_selector"]), start, tol=s["tolerance"]),
        "nm_infeasible": nelder_mead(Problem1(p3, s["stable_selector"]),
                                     [s["start_infeasible"]["a0"], s["start_infeasible"]["b0"]], **nm_opts),
    }
    searches["newton_unstable"] = newton(Problem1(p3, s["unstable_selector"]), searches["nm_unstable"].x, tol=1e-11)
    searches["newton_infeasible"] = newton(Problem1(p3, s["stable_selector"]), searches["nm_infeasible"].x, tol=1e-11)
    # --- Problem 2 (shooting) from the same start, d0 and T0 documented in config choices
    z2 = [*start, -1.4, 0.73]
    searches["p2_newton"] = newton(Problem2(p3), z2, tol=s["tolerance"])
    searches["p2_nm"] = nelder_mead(Problem2(p3), z2, **nm_opts)
    ug = gait_from(searches["newton_unstable"], p3)
    # Problem 2 started close to the unstable gait (1% off in a, b, d and T): where does it go?
    T_u = Biped(*p3).step(ug.x_plus).T
    z2u = [ug.a * 1.01, ug.b * 1.01, ug.d * 1.01, T_u * 1.01]
    searches["p2_newton_near_unstable"] = newton(Problem2(p3), z2u, tol=s["tolerance"])
    searches["p2_nm_near_unstable"] = nelder_mead(Problem2(p3), z2u, **nm_opts)
    out["searches"] = {k: asdict(v) for k, v in searches.items()}
    sg = gait_from(searches["newton_stable"], p3)
    ig = gait_from(searches["newton_infeasible"], p3)
    out["gaits"] = {"stable": asdict(sg), "unstable": asdict(ug), "infeasible": asdict(ig)}
    out["stability"] = {"stable": stability(sg, p3), "unstable": stability(ug, p3)}
    out["checks"] = checks(p3, sg, ug, ig, searches)
    out["clearance"] = {"stable": clearance(sg, p3), "unstable": clearance(ug, p3)}
    # --- Freidovich et al.'s gait at 2.87 deg (7.1)
    p287 = params(cfg, 2.87)
    g287 = gait_from(newton(Problem1(p287, s["stable_selector"]), start, tol=1e-11), p287)
    out["gaits"]["psi_2_87"] = asdict(g287)
    # --- runs at 3 deg
    n = cfg["simulation"]["steps"]
    T_star = out["stability"]["stable"]["step_period_full"]
    eps = np.array(cfg["perturbation"])
    runs = {"stable": run(p3, sg.x_plus, n), "perturbed": run(p3, np.array(sg.x_plus) + eps, n),
            "unstable": run(p3, ug.x_plus, n)}
    out["runs"] = runs
    out["convergence"] = {
        "T_star": T_star,
        "perturbed_steps": steps_to_converge(runs["perturbed"]["T"], T_star),
        "unstable_departs_step": int(np.argmax(np.abs(np.array(runs["unstable"]["T"]) - runs["unstable"]["T"][0]) > 1e-3) + 1),
        "unstable_converges_step": steps_to_converge(runs["unstable"]["T"], T_star),
        "unstable_ends_on_stable": bool(abs(runs["unstable"]["T"][-1] - T_star) < 1e-6),
    }
    # --- 5 deg: the symmetric gait from (7.2) and the asymmetric one it bifurcates into
    p5 = params(cfg, cfg["slopes_deg"]["bifurcation"])
    nm5 = nelder_mead(Problem1(p5, s["stable_selector"]), start, **nm_opts)
    g5 = gait_from(newton(Problem1(p5, s["stable_selector"]), nm5.x, tol=1e-11), p5)
    out["searches"]["nm_psi5"] = asdict(nm5)
    out["gaits"]["psi5_symmetric"] = asdict(g5)
    out["stability"]["psi5_symmetric"] = stability(g5, p5)
    out["clearance"]["psi5_symmetric"] = clearance(g5, p5)
    n5 = cfg["simulation"]["steps_bifurcation"]
    r5 = run(p5, np.array(g5.x_plus) + eps, n5)  # the symmetric gait plus the perturbation (7.7)
    out["runs"]["psi5"] = r5
    period = detect_period(r5["T"])
    out["psi5_period"] = period
    B5 = Biped(*p5)
    if period:
        y4, res4 = rm.periodic_orbit(B5, rm.read(r5["x_plus"][-1]), n=period)
        J4 = rm.jacobian_n_step(B5, y4, period)
        lam4 = rm.multipliers(J4)
        out["psi5_asymmetric"] = {"period": period, "y": list(map(float, y4)), "residual": res4,
                                  "T": run(p5, rm.embed(y4, p5[-1]), period)["T"],
                                  "multipliers": [[float(v.real), float(v.imag)] for v in lam4],
                                  "max_modulus": float(np.max(np.abs(lam4))),
                                  "converged_after_steps": steps_to_converge_periodic(r5["T"], period),
                                  "clearance_min": min(_clearance_x(B5, rm.embed(y4, p5[-1]), period))}
    # --- families
    f = cfg["family"]
    psis = np.linspace(f["psi_deg_min"], f["psi_deg_max"], f["n"])
    out["family"] = {
        "unstable": family(cfg, s["unstable_selector"], [ug.a, ug.b], psis, cfg["slopes_deg"]["stable"]),
        "stable": family(cfg, s["stable_selector"], [sg.a, sg.b], psis, cfg["slopes_deg"]["stable"]),
    }
    out["family"]["stable_loses_stability_deg"] = _crossing(out["family"]["stable"])
    return out


def checks(p, sg: Gait, ug: Gait, ig: Gait, searches) -> dict:
    """Checks of the qualitative claims of Sec. 7.5 and Ch. 8."""
    from .impact import impact_map_excess, impact_map_momentum
    B = Biped(*p)
    # the two impact maps on the stable and unstable gaits' pre-impact states
    maps = max(float(np.max(np.abs(impact_map_momentum(g.x_minus, B.p) - impact_map_excess(g.x_minus, B.p)[0])))
               for g in (sg, ug))
    # the non-feasible gait in forward time
    r = B.step(ig.x_plus)
    infeasible = {"strike": r.ok, "status": r.status,
                  "periodic_error": float(np.max(np.abs(r.x_plus - np.array(ig.x_plus)))) if r.ok else None}
    # Proposition 1: Problem 2's solution solves Problem 1 (with the root that gives its d)
    z = searches["p2_newton"].x
    pr = Problem1(p, 1)
    roots = pr.rel.d_roots(z[0], z[1])
    sel = 1 + int(np.argmin([abs(d - z[2]) for d in roots]))
    prop1 = float(np.max(np.abs(Problem1(p, sel).residual(z[:2]))))
    near = searches["p2_newton_near_unstable"].x
    return {"impact_maps_max_diff": maps, "infeasible_forward": infeasible,
            "proposition1_residual": prop1, "proposition1_selector": sel,
            "p2_near_unstable_distance_to_unstable": float(np.max(np.abs(np.array(near[:3]) - [ug.a, ug.b, ug.d]))),
            "p2_near_unstable_distance_to_stable": float(np.max(np.abs(np.array(near[:3]) - [sg.a, sg.b, sg.d])))}


def steps_to_converge_periodic(T, k, tol=1e-4):
    T = np.asarray(T)
    d = np.abs(T[k:] - T[:-k])
    bad = np.nonzero(d > tol)[0]
    return int(bad[-1] + k + 2) if len(bad) else 1


def _crossing(rows):
    prev = None
    for r in rows:
        if not r["found"]:
            continue
        if prev is not None and prev["max_modulus"] < 1 <= r["max_modulus"]:
            f = (1 - prev["max_modulus"]) / (r["max_modulus"] - prev["max_modulus"])
            return prev["psi_deg"] + f * (r["psi_deg"] - prev["psi_deg"])
        prev = r
    return None


def _fmt(z):
    re, im = z
    return f"{re:.6f}" if abs(im) < 1e-12 else f"{re:.6f} {'+' if im > 0 else '-'} {abs(im):.6f}i"


def tables(res: dict, out: Path) -> None:
    g = res["gaits"]
    lines = ["# Biped gaits (our values)", "", "| gait | a = q1(0+) | b = dq1(0+) | c | d | e | f | g | h | E0 |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    for k, v in g.items():
        lines.append(f"| {k} | " + " | ".join(f"{v[x]:.6f}" for x in "abcdefgh") + f" | {v['E0']:.6f} |")
    lines += ["", "Minimum swing-foot clearance (m) along one step (negative: below the slope near the legs passing):", ""]
    for k, v in res["clearance"].items():
        lines.append(f"- {k}: min {v['min']:.4f} at t = {v['t_min']:.3f} s; after the legs pass: "
                     f"{v['min_after_legs_pass']:.4f}; fraction of the step below the slope {v['below_slope_fraction']:.2f}")
    for k, rows in res["family"].items():
        if not isinstance(rows, list):
            continue
        c = [r["clearance"]["min"] for r in rows if r.get("found")]
        ca = [r["clearance"]["min_after_legs_pass"] for r in rows if r.get("found") and r["clearance"]["min_after_legs_pass"] is not None]
        if c:
            lines.append(f"- {k} family ({len(c)} slopes): min clearance from {min(c):.4f} to {max(c):.4f} m; "
                         f"after the legs pass from {min(ca):.4f} to {max(ca):.4f} m")
    if res.get("psi5_asymmetric"):
        lines.append(f"- asymmetric gait at 5 deg: min clearance {res['psi5_asymmetric']['clearance_min']:.4f} m")
    (out / "gaits.md").write_text("\n".join(lines) + "\n")
    lines = ["# Stability: multipliers by the two methods", "",
             "| gait | Xi (transverse, 6.42) | Jacobian, variational + saltation | Jacobian, finite differences | max diff | Xi with worksheet B.6's P- |",
             "|---|---|---|---|---|---|"]
    for k, v in res["stability"].items():
        m = v["multipliers"]
        lines.append(f"| {k} | " + " | ".join("; ".join(_fmt(z) for z in m[x]) for x in ("xi", "variational", "fd"))
                     + f" | {max(v['agreement_xi_variational'], v['agreement_fd_variational']):.1e} | "
                     + "; ".join(_fmt(z) for z in m["xi_maple"]) + " |")
    if "psi5_asymmetric" in res:
        a = res["psi5_asymmetric"]
        lines += ["", f"Asymmetric gait at 5 deg: period {a['period']}, step times {', '.join(f'{t:.4f}' for t in a['T'])} s, "
                  f"multipliers of P^{a['period']}: " + "; ".join(_fmt(z) for z in a["multipliers"])]
    (out / "stability.md").write_text("\n".join(lines) + "\n")
    lines = ["# Cost of the gait searches at psi = 3 deg", "",
             "| search | success | residual | iterations | objective calls | RHS evaluations |", "|---|---|---|---|---|---|"]
    for k, v in res["searches"].items():
        lines.append(f"| {k} | {v['success']} | {v['residual']:.2e} | {v['iterations']} | {v['objective_calls']} | {v['n_rhs']} |")
    (out / "search_cost.md").write_text("\n".join(lines) + "\n")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--config", default="config/biped.yaml")
    ap.add_argument("--schema", default=SCHEMA)
    ap.add_argument("--out", default="results/biped")
    a = ap.parse_args(argv)
    cfg = load_validated(a.config, a.schema, "biped")
    res = analyse(cfg)
    out = Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "analysis.json").write_text(json.dumps(res, indent=1, sort_keys=True, default=float) + "\n")
    tables(res, out)


if __name__ == "__main__":
    main()
