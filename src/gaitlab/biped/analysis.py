"""The numerical results of Chapter 7, recomputed, one saved artefact per stage.

searches -> gaits -> (stability, families); gaits + stability -> runs.  Each
stage takes the config and the JSON of the stages before it and returns a dict
with its own top-level keys, so the union of the five is the whole analysis
(``results/biped/analysis.json``) and a figure depends on only the stages it draws.
"""
from __future__ import annotations

import math
from dataclasses import asdict

import numpy as np

from . import returnmap as biped_returnmap
from . import transverse
from .fast import Biped
from .gaitrel import Gait, Relations
from .search import Problem1, Problem2, nelder_mead, newton

#: stage -> the stages whose results it reads; a literal, read by the Snakefile without
#: importing this module (see workflow/rules/common.smk)
STAGES = {"searches": [], "gaits": ["searches"], "stability": ["gaits"], "runs": ["gaits", "stability"],
          "families": ["gaits"]}


def params(cfg: dict, psi_deg: float | None = None) -> tuple[float, ...]:
    pr = cfg["parameters"]
    psi = pr["psi"]["value"] if psi_deg is None else math.radians(psi_deg)
    return (pr["m"]["value"], pr["mH"]["value"], pr["a"]["value"], pr["b"]["value"], pr["g"]["value"], psi)


def gait_from(res: dict, p) -> Gait:
    """The gait of a search result (a saved :class:`SearchResult` dict)."""
    x, gait = res["x"], res["gait"]
    return Relations(p).gait(x[0], x[1], gait["d"] if "d" in gait else x[2])


def _gait(saved: dict, key: str) -> Gait:
    return Gait(**saved["gaits"][key])


def stability(gait: Gait, p) -> dict:
    """Multipliers by the two methods (a: Xi; b: finite differences and variational+saltation)."""
    B = Biped(*p)
    y = biped_returnmap.read(gait.x_plus)
    J_fd = biped_returnmap.jacobian_fd(B, y)
    J_var, info = biped_returnmap.jacobian_variational(B, y)
    Xi, xinfo = transverse.xi_matrix(gait, p, "text")
    Xi_maple, _ = transverse.xi_matrix(gait, p, "maple")
    Xi_q317, _ = transverse.xi_matrix(gait, p, "text", impact_matrix="printed")
    lam = {k: biped_returnmap.multipliers(M) for k, M in (("xi", Xi), ("fd", J_fd), ("variational", J_var), ("xi_maple", Xi_maple),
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
            J, info = biped_returnmap.jacobian_variational(B, biped_returnmap.read(gt.x_plus))
            lam = biped_returnmap.multipliers(J)
            row.update(found=True, a=gt.a, b=gt.b, T=info["T"], max_modulus=float(np.max(np.abs(lam))),
                       multipliers=[[float(v.real), float(v.imag)] for v in lam],
                       clearance=clearance(gt, p))
        else:
            row["last_found_deg"] = float(hist[-1][0])
        out.append(row)
    return out


def _nm_options(s):
    return dict(fatol=s["fminsearch"]["TolFun"], xatol=s["fminsearch"]["TolX"])


def _start(s):
    return [s["start"]["a0"], s["start"]["b0"]]


def searches(cfg: dict) -> dict:
    """Every gait search: Problems 1 and 2 at the stable slope, Nelder-Mead at the bifurcation slope."""
    s = cfg["search"]
    start, nm_opts = _start(s), _nm_options(s)
    p3 = params(cfg, cfg["slopes_deg"]["stable"])
    found = {
        "nm_stable": nelder_mead(Problem1(p3, s["stable_selector"]), start, **nm_opts),
        "newton_stable": newton(Problem1(p3, s["stable_selector"]), start, tol=s["tolerance"]),
        "newton_stable_plain": newton(Problem1(p3, s["stable_selector"]), start, tol=s["tolerance"], broyden=False),
        "nm_unstable": nelder_mead(Problem1(p3, s["unstable_selector"]), start, **nm_opts),
        "newton_unstable_from_start": newton(Problem1(p3, s["unstable_selector"]), start, tol=s["tolerance"]),
        "nm_infeasible": nelder_mead(Problem1(p3, s["stable_selector"]),
                                     [s["start_infeasible"]["a0"], s["start_infeasible"]["b0"]], **nm_opts),
    }
    found["newton_unstable"] = newton(Problem1(p3, s["unstable_selector"]), found["nm_unstable"].x, tol=1e-11)
    found["newton_infeasible"] = newton(Problem1(p3, s["stable_selector"]), found["nm_infeasible"].x, tol=1e-11)
    # --- Problem 2 (shooting) from the same start, d0 and T0 documented in config choices
    z2 = [*start, -1.4, 0.73]
    found["p2_newton"] = newton(Problem2(p3), z2, tol=s["tolerance"])
    found["p2_nm"] = nelder_mead(Problem2(p3), z2, **nm_opts)
    ug = gait_from(asdict(found["newton_unstable"]), p3)
    # Problem 2 started close to the unstable gait (1% off in a, b, d and T): where does it go?
    T_u = Biped(*p3).step(ug.x_plus).T
    z2u = [ug.a * 1.01, ug.b * 1.01, ug.d * 1.01, T_u * 1.01]
    found["p2_newton_near_unstable"] = newton(Problem2(p3), z2u, tol=s["tolerance"])
    found["p2_nm_near_unstable"] = nelder_mead(Problem2(p3), z2u, **nm_opts)
    # --- 5 deg: the symmetric gait from (7.2)
    p5 = params(cfg, cfg["slopes_deg"]["bifurcation"])
    found["nm_psi5"] = nelder_mead(Problem1(p5, s["stable_selector"]), start, **nm_opts)
    return {"params_psi3": p3, "searches": {k: asdict(v) for k, v in found.items()}}


def gaits(cfg: dict, saved: dict) -> dict:
    """The gaits the searches found (polished by Newton where needed), their clearance, the checks of Sec. 7.5."""
    s = cfg["search"]
    se = saved["searches"]
    p3 = params(cfg, cfg["slopes_deg"]["stable"])
    sg, ug, ig = (gait_from(se[k], p3) for k in ("newton_stable", "newton_unstable", "newton_infeasible"))
    out = {"gaits": {"stable": asdict(sg), "unstable": asdict(ug), "infeasible": asdict(ig)}}
    out["checks"] = checks(p3, sg, ug, ig, se)
    out["clearance"] = {"stable": clearance(sg, p3), "unstable": clearance(ug, p3)}
    # --- Freidovich et al.'s gait at 2.87 deg (7.1)
    p287 = params(cfg, 2.87)
    g287 = gait_from(asdict(newton(Problem1(p287, s["stable_selector"]), _start(s), tol=1e-11)), p287)
    out["gaits"]["psi_2_87"] = asdict(g287)
    # --- 5 deg: the symmetric gait from (7.2), Nelder-Mead polished by Newton
    p5 = params(cfg, cfg["slopes_deg"]["bifurcation"])
    g5 = gait_from(asdict(newton(Problem1(p5, s["stable_selector"]), se["nm_psi5"]["x"], tol=1e-11)), p5)
    out["gaits"]["psi5_symmetric"] = asdict(g5)
    out["clearance"]["psi5_symmetric"] = clearance(g5, p5)
    return out


def stability_of_gaits(cfg: dict, saved: dict) -> dict:
    """Multipliers of the stable and unstable gaits at 3 deg and of the symmetric gait at 5 deg."""
    p3 = params(cfg, cfg["slopes_deg"]["stable"])
    p5 = params(cfg, cfg["slopes_deg"]["bifurcation"])
    return {"stability": {"stable": stability(_gait(saved, "stable"), p3),
                          "unstable": stability(_gait(saved, "unstable"), p3),
                          "psi5_symmetric": stability(_gait(saved, "psi5_symmetric"), p5)}}


def runs(cfg: dict, saved: dict) -> dict:
    """Walks from the gaits: convergence at 3 deg, the period doubling at 5 deg and its asymmetric gait."""
    p3 = params(cfg, cfg["slopes_deg"]["stable"])
    sg, ug = _gait(saved, "stable"), _gait(saved, "unstable")
    n = cfg["simulation"]["steps"]
    T_star = saved["stability"]["stable"]["step_period_full"]
    eps = np.array(cfg["perturbation"])
    walks = {"stable": run(p3, sg.x_plus, n), "perturbed": run(p3, np.array(sg.x_plus) + eps, n),
             "unstable": run(p3, ug.x_plus, n)}
    out: dict = {"runs": walks}
    out["convergence"] = {
        "T_star": T_star,
        "perturbed_steps": steps_to_converge(walks["perturbed"]["T"], T_star),
        "unstable_departs_step": int(np.argmax(np.abs(np.array(walks["unstable"]["T"]) - walks["unstable"]["T"][0]) > 1e-3) + 1),
        "unstable_converges_step": steps_to_converge(walks["unstable"]["T"], T_star),
        "unstable_ends_on_stable": bool(abs(walks["unstable"]["T"][-1] - T_star) < 1e-6),
    }
    # --- 5 deg: the symmetric gait plus the perturbation (7.7) and the asymmetric gait it bifurcates into
    p5 = params(cfg, cfg["slopes_deg"]["bifurcation"])
    r5 = run(p5, np.array(_gait(saved, "psi5_symmetric").x_plus) + eps, cfg["simulation"]["steps_bifurcation"])
    walks["psi5"] = r5
    period = detect_period(r5["T"])
    out["psi5_period"] = period
    B5 = Biped(*p5)
    if period:
        y4, res4 = biped_returnmap.periodic_orbit(B5, biped_returnmap.read(r5["x_plus"][-1]), n=period)
        J4 = biped_returnmap.jacobian_n_step(B5, y4, period)
        lam4 = biped_returnmap.multipliers(J4)
        out["psi5_asymmetric"] = {"period": period, "y": list(map(float, y4)), "residual": res4,
                                  "T": run(p5, biped_returnmap.embed(y4, p5[-1]), period)["T"],
                                  "multipliers": [[float(v.real), float(v.imag)] for v in lam4],
                                  "max_modulus": float(np.max(np.abs(lam4))),
                                  "converged_after_steps": steps_to_converge_periodic(r5["T"], period),
                                  "clearance_min": min(_clearance_x(B5, biped_returnmap.embed(y4, p5[-1]), period))}
    return out


def families(cfg: dict, saved: dict) -> dict:
    """Continuation in psi of the stable and unstable symmetric gaits."""
    s, f = cfg["search"], cfg["family"]
    sg, ug = _gait(saved, "stable"), _gait(saved, "unstable")
    psis = np.linspace(f["psi_deg_min"], f["psi_deg_max"], f["n"])
    out = {
        "unstable": family(cfg, s["unstable_selector"], [ug.a, ug.b], psis, cfg["slopes_deg"]["stable"]),
        "stable": family(cfg, s["stable_selector"], [sg.a, sg.b], psis, cfg["slopes_deg"]["stable"]),
    }
    out["stable_loses_stability_deg"] = _crossing(out["stable"])
    return {"family": out}


#: stage -> the function that computes it from (cfg, the saved results it reads)
COMPUTE = {"searches": lambda cfg, saved: searches(cfg), "gaits": gaits, "stability": stability_of_gaits,
           "runs": runs, "families": families}


def merge(parts) -> dict:
    """The whole analysis: the union of the stages' results (their top-level keys are disjoint)."""
    out: dict = {}
    for part in parts:
        clash = set(out) & set(part)
        if clash:
            raise ValueError(f"analysis stages overlap in {sorted(clash)}")
        out.update(part)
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
    z = searches["p2_newton"]["x"]
    pr = Problem1(p, 1)
    roots = pr.rel.d_roots(z[0], z[1])
    sel = 1 + int(np.argmin([abs(d - z[2]) for d in roots]))
    prop1 = float(np.max(np.abs(Problem1(p, sel).residual(z[:2]))))
    near = searches["p2_newton_near_unstable"]["x"]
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


def gaits_table(res: dict) -> str:
    """gaits.md: every gait's parameters and clearances (reads gaits, families, runs)."""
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
    return "\n".join(lines) + "\n"


def stability_table(res: dict) -> str:
    """stability.md: the multipliers by the two methods (reads stability, runs)."""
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
    return "\n".join(lines) + "\n"


def search_cost_table(res: dict) -> str:
    """search_cost.md: what each search cost (reads searches)."""
    lines = ["# Cost of the gait searches at psi = 3 deg", "",
             "| search | success | residual | iterations | objective calls | RHS evaluations |", "|---|---|---|---|---|---|"]
    for k, v in res["searches"].items():
        lines.append(f"| {k} | {v['success']} | {v['residual']:.2e} | {v['iterations']} | {v['objective_calls']} | {v['n_rhs']} |")
    return "\n".join(lines) + "\n"


#: table -> the stages it reads (a literal, like STAGES)
TABLES = {"gaits": ["gaits", "families", "runs"], "stability": ["stability", "runs"], "search_cost": ["searches"]}
TABLE_TEXT = {"gaits": gaits_table, "stability": stability_table, "search_cost": search_cost_table}
