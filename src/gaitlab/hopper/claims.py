"""Our value for every claim of claims/hopper.yaml, and the verdict per table and figure, from saved results."""
from __future__ import annotations

import numpy as np

from ..core.io import markdown_table
from . import basin as hopper_basin
from .analysis import XF


def _narrow_claim(basin) -> dict:
    s = basin["summary"]
    per = "; ".join(
        f"{g} {v['full_radius']:.3f}" + (f" along {v['full_narrowest']} (at {v['full_r_out']:.3f}: "
                                         f"{hopper_basin.describe(v['full_bound_status'])})" if v["full_narrowest"] else f" ({v['full_note']})")
        for g, v in s["gaits"].items())
    lin = ", ".join(f"{g} {v['linear_radius']:.3f}" for g, v in s["gaits"].items())
    return dict(value=s["narrow_all"],
                how=f"basin radius in fractions of the state's scale (60 deg, dd0/r_c, 60 deg, dd0), smallest over 8 "
                    f"coordinate rays, narrow if < {s['threshold']:g} for every gait (choice basin_narrow).  Full "
                    f"closed-loop model: {per}.  The paper's recursive map (14)-(18) itself converges from: {lin}; "
                    f"with constant matrices (13) its basin is unbounded (rho(A_fix) < 1 for all gaits: "
                    + ", ".join(f"{g} {v['rho_Abar']:.3f}" for g, v in s["gaits"].items()) + ")")


def converges(run: dict) -> bool:
    """A gait converges: its perturbed run hopped to the end without a failure and its full
    return map contracts (rho(J) < 1).  The one criterion of every convergence claim."""
    return bool(run["status"] == "max_events" and run["rho"] < 1)


def slowest_converging(runs: dict) -> str | None:
    """The gait that converges most slowly (largest rho(J) among those that converge): a gait
    that does not converge is not "slow", so it can never be the answer."""
    rho = {g: r["rho"] for g, r in runs.items() if converges(r)}
    return max(rho, key=rho.get) if rho else None


def claims_values(t2: dict, runs: dict, basin: dict) -> dict:
    """``t2``: table2.json; ``runs``: gait -> its saved gait run; ``basin``: basin.json."""
    vals = {}
    for g, r in t2.items():
        for i, k in enumerate(r["inverse"]["K_f_deadbeat"]):
            vals[f"hopper.table2.{g}.Kf{i + 1}"] = dict(
                value=k, how=f"dead-beat pole placement on the reduced map (15) at the fixed point of the inverse "
                             f"problem (recursive); LQR gives {r['inverse']['K_f_lqr'][i]:.3f}")
        x = [*r["published_inputs"]["x"], r["published_inputs"]["dy"]]
        xi = [*r["inverse"]["x"], r["inverse"]["dy"]]
        for i, k in enumerate(XF):
            vals[f"hopper.table2.{g}.{k}"] = dict(
                value=x[i], how=f"fixed point of the recursive maps (14)-(18) with the published inputs; with the fitted "
                                f"offset u0 = {r['inverse']['u0']:.4f} (c_f3 = -0.1 printed) and yd = {r['inverse']['dy']} "
                                f"the maps give {xi[i]:.4f}")
    s = {g: runs[g]["summary"] for g in runs}
    rho = {g: runs[g]["rho"] for g in runs}
    conv = {g: converges(runs[g]) for g in runs}
    vals["hopper.hold_in_place"] = dict(value=bool(conv["hold"] and abs(s["hold"]["mean_dx"]) < 1e-3
                                                   and abs(s["hold"]["th2_lo"]) > 0.05),
                                        how=f"full model: rho = {rho['hold']:.3f}, mean xd = {s['hold']['mean_dx']:.2e} m/s, "
                                            f"th2 = {s['hold']['th2_lo']:.3f} rad")
    vals["hopper.mirror_forward_symmetric"] = dict(
        value=bool(conv["mirror"] and s["mirror"]["mean_dx"] > 0.01 and s["mirror"]["asym_th2"] < 0.02),
        how=f"full model: rho = {rho['mirror']:.3f}, xd = {s['mirror']['mean_dx']:.3f} m/s, |th2_lo + th2_td| = "
            f"{s['mirror']['asym_th2']:.3g}, |th1_lo + th1_td| = {s['mirror']['asym_th1']:.3g}")
    rates = "spectral radii of the full return map: " + ", ".join(f"{g} {v:.3f}" for g, v in rho.items())
    vals["hopper.mirror_slow"] = dict(value=slowest_converging(runs) == "mirror",
                                      how=rates + "; slowest of the gaits that converge: " + str(slowest_converging(runs)))
    for g, cid in (("double", "hopper.double_forward_nonsymmetric"), ("upright", "hopper.upright_forward_nonsymmetric")):
        vals[cid] = dict(value=bool(conv[g] and s[g]["mean_dx"] > 0.01 and s[g]["asym_th1"] + s[g]["asym_th2"] > 0.02),
                         how=f"full model: rho = {rho[g]:.3f}, xd = {s[g]['mean_dx']:.3f} m/s, |th1_lo + th1_td| = "
                             f"{s[g]['asym_th1']:.3g}, |th2_lo + th2_td| = {s[g]['asym_th2']:.3g}")
    # "converges fast" needs it to converge: a diverging gait is not fast (nor slow)
    vals["hopper.upright_fast"] = dict(value=bool(conv["upright"] and rho["upright"] < min(rho["mirror"], rho["double"])),
                                       how=rates)
    rA = {g: t2[g]["published_inputs"]["rho_Abar"] for g in t2}
    vals["hopper.all_stable"] = dict(value=bool(all(v < 1 for v in rA.values())),
                                     how="rho(A_fix) of our maps with the published inputs: " + ", ".join(f"{g} {v:.3f}" for g, v in rA.items())
                                     + "; at the fitted inputs: " + ", ".join(f"{g} {t2[g]['inverse']['rho_Abar']:.3f}" for g in t2))
    dy_t = {g: t2[g]["inverse"]["dy"] for g in t2}
    vals["hopper.table1_consistent"] = dict(
        value=False, how="with dd0 = 1.5 m/s the energy regulation gives a lift-off vertical speed of about 1.5 m/s for every "
                         "gait; Table 2's fixed points need " + ", ".join(f"{g} {v}" for g, v in dy_t.items())
                         + " m/s, i.e. design speeds dd0 = " + ", ".join(f"{g} {t2[g]['inverse']['dd0']:.3f}" for g in t2))
    err_pub = {g: float(np.max(np.abs(np.array([*t2[g]["published_inputs"]["x"]]) - np.array(t2[g]["inverse"]["x"]))))
               for g in t2}
    vals["hopper.table2_inputs_consistent"] = dict(
        value=False, how="with the printed c_f the fixed points differ from the published ones by up to "
                         + ", ".join(f"{g} {v:.3f}" for g, v in err_pub.items())
                         + "; one offset u0 = K_f c_f per gait (" + ", ".join(f"{g} {t2[g]['inverse']['u0']:.4f}" for g in t2)
                         + ") and Table 2's yd make every published fixed point a fixed point of the maps to the printed rounding")
    for g, fig in (("hold", 4), ("mirror", 5), ("double", 6), ("upright", 7)):
        vals[f"hopper.fig{fig}_converges"] = dict(
            value=bool(conv[g]), how=f"full model, published K_f: rho(J) = {rho[g]:.3f}, measured contraction per hop "
                                     f"{runs[g]['empirical_rate']:.3f}; rho at other stance swing fractions: "
                                     + ", ".join(f"sigma_s {k}: {v['rho']:.3f}" for k, v in runs[g]["sensitivity_sigma_s"].items())
                                     + f"; paper's linear map rho(A_fix) = {runs[g]['rho_linear_Abar']:.3f}")
    vals["hopper.linear_narrow_convergence"] = _narrow_claim(basin)
    return vals


def verdicts_markdown(vals) -> str:
    """The claims per table and figure, with what was done and why.  No verdict is written here: the
    report follows each claim id (or id pattern) with its verdict, judged by gaitlab.core.claims."""
    rows = [
        ["Table 1", "`hopper.table1_consistent`", "inputs used as printed",
         vals["hopper.table1_consistent"]["how"] + " (l0 read as 0.291 m from the OCR '0.29 lm')"],
        ["Table 2, fixed points", "`hopper.table2_inputs_consistent`, `hopper.table2.*_lo`",
         "from the printed inputs; the fitted inputs of the inverse problem reproduce them to the printed rounding",
         vals["hopper.table2_inputs_consistent"]["how"]],
        ["Table 2, K_f", "`hopper.table2.*.Kf*`", "the paper's design rule is not stated: ours is a guess",
         "dead-beat pole placement on our maps reproduces the mirror gait's K_f within 0.1, the others partly; "
         "the 4th entry is weakly determined (xd = r_c th1d at th1 = 0)"],
    ]
    for g, fig in (("hold", 4), ("mirror", 5), ("double", 6), ("upright", 7)):
        v = vals[f"hopper.fig{fig}_converges"]
        rows.append([f"Fig. {fig} ({g})", f"`hopper.fig{fig}_converges`", "simulated with the full model",
                     ("converges; " if v["value"] else "does NOT converge with the published gain; ") + v["how"]])
    v = vals["hopper.linear_narrow_convergence"]
    rows.append(["Sec. 6, range of convergence (figures/hopper/basin)", "`hopper.linear_narrow_convergence`",
                 "measured by bisection along the section coordinates",
                 ("narrow for every gait; " if v["value"] else "not narrow for every gait; ") + v["how"]])
    return "## Hopper: claims per table and figure\n\n" + markdown_table(["item", "claims", "what we did", "why"], rows)
