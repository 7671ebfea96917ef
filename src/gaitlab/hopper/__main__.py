"""Command line of the hopper's pipeline: one sub-command per artefact.

    python -m gaitlab.hopper <target> --config config/hopper.yaml --schema workflow/schemas/hopper.schema.yaml --out PREFIX

Targets: table2 (needs --claims for the inverse problem), matrices, gait (needs
--gait and --table2), basin (needs --results and --figure), claims (needs --results).
"""
from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import yaml

from ..core.cli import model_parser, parse
from ..core.io import markdown_table, read_json, write_json, write_text
from . import analysis as an
from . import basin as B
from . import gaits as G
from .figures import FIG_OF_GAIT

TARGETS = ("table2", "matrices", "gait", "basin", "claims")
XF = ["th1_lo", "dth1_lo", "th2_lo", "dx_lo", "dy_lo"]


def published_fixed_points(claims_path) -> dict:
    """Table 2's fixed points from the claims file: the targets of the inverse problem only."""
    values = {c["id"]: c["value"] for c in yaml.safe_load(Path(claims_path).read_text())["claims"]}
    return {g: [values[f"hopper.table2.{g}.{k}"] for k in XF] for g in G.GAITS}


def table2(cfg, claims_path) -> dict:
    pl = an.plant(cfg)
    dd0 = float(cfg["plant"]["dd0"]["value"])
    published_x = published_fixed_points(claims_path)
    out = {}
    for gait in G.GAITS:
        Ks, Kf, cf, cs = an.published_gait(cfg, gait)
        vert = G.Vertical(dd0=dd0)
        pub = an.linear_analysis(pl, Ks, Kf, cf, cs, vert)
        K_db, lin_db = an.gain_by_rule(pl, Ks, cf, cs, vert, "deadbeat")
        inv = an.inverse_problem(pl, Ks, Kf, cs, published_x[gait])
        vfit = G.Vertical(dy=inv["dy"])
        K_db_fit, lin_db_fit = an.gain_by_rule(pl, Ks, inv["u0"], cs, vfit, "deadbeat", fixed_offset=True)
        K_lqr_fit, _ = an.gain_by_rule(pl, Ks, inv["u0"], cs, vfit, "lqr", fixed_offset=True)
        lin_fit = inv["lin"]
        out[gait] = dict(
            K_s=Ks, K_f_published=Kf, c_f_published=cf,
            published_inputs=dict(x=pub["x"], dy=pub["dy"], eig_Abar=pub["eig_Abar"], eig_jac=pub["eig_jac"],
                                  rho_Abar=float(np.max(np.abs(pub["eig_Abar"]))),
                                  rho_jac=float(np.max(np.abs(pub["eig_jac"])))),
            deadbeat_published_inputs=dict(K_f=K_db, x=lin_db["x"], dy=lin_db["dy"]),
            inverse=dict(u0=inv["u0"], dy=inv["dy"], dd0=inv["dd0"], residual=inv["residual"], x=lin_fit["x"],
                         c_f=an.cf_for_offset(Kf, inv["u0"]), eig_Abar=lin_fit["eig_Abar"], eig_jac=lin_fit["eig_jac"],
                         rho_Abar=float(np.max(np.abs(lin_fit["eig_Abar"]))),
                         rho_jac=float(np.max(np.abs(lin_fit["eig_jac"]))),
                         K_f_deadbeat=K_db_fit, K_f_lqr=K_lqr_fit, x_deadbeat=lin_db_fit["x"]),
        )
    return out


def _fmt(v, n=3):
    return "[" + ", ".join(f"{float(x):.{n}f}" for x in v) + "]"


def table2_markdown(res) -> tuple[str, list[list]]:
    rows, csv = [], [["gait", "quantity", "th1_lo|Kf1", "dth1_lo|Kf2", "th2_lo|Kf3", "dx_lo|Kf4", "dy_lo"]]
    for g, r in res.items():
        pi, iv = r["published_inputs"], r["inverse"]
        rows.append([g, _fmt(r["K_f_published"], 2), _fmt(iv["K_f_deadbeat"]), _fmt(iv["K_f_lqr"]),
                     _fmt([*pi["x"], pi["dy"]]), f"{pi['rho_Abar']:.3f}",
                     f"{iv['u0']:.4f}", f"{iv['dd0']:.3f}", _fmt([*iv["x"], iv["dy"]]), f"{iv['rho_Abar']:.3f}"])
        csv.append([g, "K_f_published", *r["K_f_published"], ""])
        csv.append([g, "K_f_deadbeat_at_inverse_point", *iv["K_f_deadbeat"], ""])
        csv.append([g, "K_f_lqr_at_inverse_point", *iv["K_f_lqr"], ""])
        csv.append([g, "K_f_deadbeat_published_inputs", *r["deadbeat_published_inputs"]["K_f"], ""])
        csv.append([g, "x_fix_published_inputs", *pi["x"], pi["dy"]])
        csv.append([g, "x_fix_inverse_inputs", *iv["x"], iv["dy"]])
    text = ("## Table 2: flight gains K_f and fixed points x_f^- = [th1, th1d, th2, xd, yd] after lift-off\n\n"
            "Published inputs: K_s, K_f of Table 2 / Sec. 5.1, c_f = [0, 0, -0.1, 0], vertical speed from the "
            "energy E_ref with dd0 of Table 1.  Inverse problem: the offset u0 = K_f c_f and yd under which the "
            "published fixed point is a fixed point of the maps (dd0 is the energy-equivalent design speed).\n\n")
    text += markdown_table(["gait", "K_f published", "K_f dead-beat (ours)", "K_f LQR (ours)",
                            "x_fix, published inputs", "rho(A_fix)", "u0 fitted", "dd0 fitted",
                            "x_fix, fitted inputs", "rho(A_fix) fitted"], rows)
    return text, csv


def matrices_report(cfg) -> dict:
    """(9)-(13) at the vertical operating point against finite differences of the full model."""
    from .maps import gamma_fs, gamma_sf, matrices_at, stance_matrices
    from .poincare import FullHopper
    pl = an.plant(cfg)
    dd0 = float(cfg["plant"]["dd0"]["value"])
    sigma_s = float(cfg["controller"]["sigma_s"]["value"])
    fh = FullHopper(an.full_params(cfg, np.zeros(4), np.zeros(4), np.zeros(4), np.zeros(4), dd0))
    h = 1e-5
    xs0 = np.array([0.0, 0.0, 0.0, -dd0])
    J_s = np.column_stack([(fh.stance_map(xs0 + e, 0) - fh.stance_map(xs0 - e, 0)) / (2 * h) for e in np.eye(4) * h])
    B_s = (fh.stance_map(xs0, h) - fh.stance_map(xs0, -h)) / (2 * h)
    xf0 = np.array([0.0, 0.0, 0.0, 0.0, dd0])
    J_f = np.column_stack([(fh.flight_map(xf0 + e, 0) - fh.flight_map(xf0 - e, 0)) / (2 * h) for e in np.eye(5) * h])
    B_f = (fh.flight_map(xf0, h) - fh.flight_map(xf0, -h)) / (2 * h)
    As, Bs = stance_matrices(pl, -dd0, sigma_s)
    P = matrices_at(pl, 0.0, 0.0, dd0, -dd0, sigma_s)
    return dict(A_s=As, B_s=Bs[:, 0], A_s_full_fd=J_s, B_s_full_fd=B_s, A_f=P.Af, B_f=P.Bf[:, 0], A_f_full_fd=J_f,
                B_f_full_fd=B_f, Gamma_sf=gamma_sf(pl, 0.0), Gamma_fs=gamma_fs(pl, 0.0), Abar=P.A, B1=P.B1[:, 0],
                B2=P.B2[:, 0], eig_Abar=np.linalg.eigvals(P.A), I_s=pl.I_s, I_f=pl.I_f, r_c=pl.r_c, R=pl.R)


def gait_run(cfg, gait, table2_json):
    t2 = read_json(table2_json)[gait]
    Ks, Kf, _, cs = an.published_gait(cfg, gait)
    inv = t2["inverse"]
    cf = np.array(inv["c_f"])
    params = an.full_params(cfg, Ks, Kf, cf, cs, inv["dd0"])
    z_guess = an.section_z(inv["x"], inv["dy"])
    run = an.full_gait(cfg, params, z_guess)
    summ = an.gait_summary(run)
    # the same gait with our dead-beat K_f (same offset u0): its full-model contraction
    Kdb = np.array(inv["K_f_deadbeat"])
    from .poincare import FullHopper
    fh_db = FullHopper(an.full_params(cfg, Ks, Kdb, an.cf_for_offset(Kdb, inv["u0"]), cs, inv["dd0"]))
    z_db, J_db = fh_db.fixed_point(an.section_z(inv["x_deadbeat"], inv["dy"]), h=float(cfg["simulation"]["fd_step"]))
    # sensitivity of the contraction to the stance swing duration (choice swing_duration)
    sens = {}
    for ss in cfg["simulation"]["sensitivity_sigma_s"]:
        fh_s = FullHopper(dict(params, sigma_s=float(ss)))
        z_s, J_s = fh_s.fixed_point(run["z_star"], h=float(cfg["simulation"]["fd_step"]))
        sens[str(ss)] = dict(z_star=z_s, rho=float(np.max(np.abs(np.linalg.eigvals(J_s)))))
    lin_eig = np.array([complex(e["re"], e["im"]) if isinstance(e, dict) else e for e in inv["eig_jac"]])
    res = dict(gait=gait, params=params, z_linear=z_guess, z_star=run["z_star"], jacobian=run["jac"],
               eig=run["eig"], rho=run["rho"], rho_linear_jac=float(np.max(np.abs(lin_eig))),
               rho_linear_Abar=inv["rho_Abar"], status=run["status"], section=run["section"], err=run["err"],
               empirical_rate=an.empirical_rate(run["err"]), summary=summ,
               sensitivity_sigma_s=sens,
               deadbeat=dict(K_f=Kdb, z_star=z_db, eig=np.linalg.eigvals(J_db),
                             rho=float(np.max(np.abs(np.linalg.eigvals(J_db))))))
    return res, run


def basin_report(cfg, res_dir) -> dict:
    """Range of convergence of every gait: the paper's recursive map and the full model."""
    res_dir = Path(res_dir)
    t2 = read_json(res_dir / "table2.json")
    per = {g: B.measure_gait(cfg, g, t2[g], read_json(res_dir / f"{FIG_OF_GAIT[g]}_{g}.json")) for g in G.GAITS}
    summ = B.summarize(per, float(cfg["basin"]["narrow"]), {g: t2[g]["inverse"]["rho_Abar"] for g in G.GAITS})
    return dict(scale_coords=dict(linear=B.LINEAR_COORDS, full=B.FULL_COORDS), settings=cfg["basin"],
                gaits=per, summary=summ)


def _narrow_claim(basin) -> dict:
    s = basin["summary"]
    per = "; ".join(
        f"{g} {v['full_radius']:.3f}" + (f" along {v['full_narrowest']} (at {v['full_r_out']:.3f}: "
                                         f"{B.describe(v['full_bound_status'])})" if v["full_narrowest"] else f" ({v['full_note']})")
        for g, v in s["gaits"].items())
    lin = ", ".join(f"{g} {v['linear_radius']:.3f}" for g, v in s["gaits"].items())
    return dict(value=s["narrow_all"],
                how=f"basin radius in fractions of the state's scale (60 deg, dd0/r_c, 60 deg, dd0), smallest over 8 "
                    f"coordinate rays, narrow if < {s['threshold']:g} for every gait (choice basin_narrow).  Full "
                    f"closed-loop model: {per}.  The paper's recursive map (14)-(18) itself converges from: {lin}; "
                    f"with constant matrices (13) its basin is unbounded (rho(A_fix) < 1 for all gaits: "
                    + ", ".join(f"{g} {v['rho_Abar']:.3f}" for g, v in s["gaits"].items()) + ")")


def claims_values(res_dir) -> dict:
    res_dir = Path(res_dir)
    t2 = read_json(res_dir / "table2.json")
    runs = {g: read_json(res_dir / f"{FIG_OF_GAIT[g]}_{g}.json") for g in G.GAITS}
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
    conv = {g: runs[g]["status"] == "max_events" and runs[g]["rho"] < 1 for g in runs}
    vals["hopper.hold_in_place"] = dict(value=bool(conv["hold"] and abs(s["hold"]["mean_dx"]) < 1e-3
                                                   and abs(s["hold"]["th2_lo"]) > 0.05),
                                        how=f"full model: rho = {rho['hold']:.3f}, mean xd = {s['hold']['mean_dx']:.2e} m/s, "
                                            f"th2 = {s['hold']['th2_lo']:.3f} rad")
    vals["hopper.mirror_forward_symmetric"] = dict(
        value=bool(conv["mirror"] and s["mirror"]["mean_dx"] > 0.01 and s["mirror"]["asym_th2"] < 0.02),
        how=f"full model: rho = {rho['mirror']:.3f}, xd = {s['mirror']['mean_dx']:.3f} m/s, |th2_lo + th2_td| = "
            f"{s['mirror']['asym_th2']:.3g}, |th1_lo + th1_td| = {s['mirror']['asym_th1']:.3g}")
    vals["hopper.mirror_slow"] = dict(value=bool(rho["mirror"] == max(rho.values())),
                                      how="spectral radii of the full return map: " + ", ".join(f"{g} {v:.3f}" for g, v in rho.items()))
    for g, cid in (("double", "hopper.double_forward_nonsymmetric"), ("upright", "hopper.upright_forward_nonsymmetric")):
        vals[cid] = dict(value=bool(conv[g] and s[g]["mean_dx"] > 0.01 and s[g]["asym_th1"] + s[g]["asym_th2"] > 0.02),
                         how=f"full model: rho = {rho[g]:.3f}, xd = {s[g]['mean_dx']:.3f} m/s, |th1_lo + th1_td| = "
                             f"{s[g]['asym_th1']:.3g}, |th2_lo + th2_td| = {s[g]['asym_th2']:.3g}")
    vals["hopper.upright_fast"] = dict(value=bool(rho["upright"] < min(rho["mirror"], rho["double"])),
                                       how="spectral radii of the full return map: " + ", ".join(f"{g} {v:.3f}" for g, v in rho.items()))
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
    vals["hopper.linear_narrow_convergence"] = _narrow_claim(read_json(res_dir / "basin.json"))
    return vals


def verdicts_markdown(vals) -> str:
    """One verdict per table and figure (exact / to rounding / qualitative only / not reproducible)."""
    rows = [
        ["Table 1", "inputs used as printed", "qualitative only",
         vals["hopper.table1_consistent"]["how"] + " (l0 read as 0.291 m from the OCR '0.29 lm')"],
        ["Table 2, fixed points", "not reproducible from the printed inputs; to rounding with fitted inputs",
         "to rounding (inverse problem)", vals["hopper.table2_inputs_consistent"]["how"]],
        ["Table 2, K_f", "rule not stated", "qualitative only",
         "dead-beat pole placement on our maps reproduces the mirror gait's K_f within 0.1, the others partly; "
         "the 4th entry is weakly determined (xd = r_c th1d at th1 = 0)"],
    ]
    for g, fig in (("hold", 4), ("mirror", 5), ("double", 6), ("upright", 7)):
        v = vals[f"hopper.fig{fig}_converges"]
        rows.append([f"Fig. {fig} ({g})", "simulated with the full model", "qualitative only",
                     ("converges; " if v["value"] else "does NOT converge with the published gain; ") + v["how"]])
    v = vals["hopper.linear_narrow_convergence"]
    rows.append(["Sec. 6, range of convergence (figures/hopper/basin)", "measured by bisection along the section "
                 "coordinates", "qualitative only", ("narrow for every gait; " if v["value"] else "not narrow for "
                                                     "every gait; ") + v["how"]])
    return "## Hopper: verdicts per table and figure\n\n" + markdown_table(["item", "status", "verdict", "why"], rows)


def main(argv=None) -> int:
    ap = model_parser("hopper", __doc__, TARGETS)
    ap.add_argument("--claims", help="claims/hopper.yaml (table2: the inverse problem's targets)")
    ap.add_argument("--gait", help=f"gait: one of {', '.join(G.GAITS)}")
    ap.add_argument("--table2", help="results/hopper/table2.json (gait)")
    ap.add_argument("--figure", help="figure stem (gait, basin)")
    ap.add_argument("--results", help="results/hopper (basin, claims)")
    args, cfg = parse(ap, "hopper", TARGETS, argv)
    out = Path(args.out)
    if args.target == "table2":
        res = table2(cfg, args.claims)
        write_json(out.with_suffix(".json"), res)
        text, csv = table2_markdown(res)
        write_text(out.with_suffix(".md"), text)
        write_text(out.with_suffix(".csv"), "\n".join(",".join(str(v) for v in row) for row in csv) + "\n")
    elif args.target == "matrices":
        res = matrices_report(cfg)
        write_json(out.with_suffix(".json"), res)
        lines = ["## Mapping matrices at the vertical operating point (th1 = 0, yd = dd0)\n"]
        for k in ("A_s", "A_s_full_fd", "B_s", "B_s_full_fd", "A_f", "A_f_full_fd", "B_f", "B_f_full_fd",
                  "Gamma_sf", "Gamma_fs", "Abar", "B1", "B2"):
            m = np.atleast_2d(np.asarray(res[k]))
            lines.append(f"\n{k}:\n\n" + markdown_table([""] + [str(j + 1) for j in range(m.shape[1])],
                                                        [[i + 1, *map(float, row)] for i, row in enumerate(m)]))
        lines.append("\neig(A-bar) = " + ", ".join(f"{complex(v):.4g}" for v in res["eig_Abar"]) + "\n")
        write_text(out.with_suffix(".md"), "".join(lines))
    elif args.target == "gait":
        G.check_gait(args.gait)
        from .figures import gait_figure  # noqa: PLC0415 (matplotlib only when drawing)
        res, run = gait_run(cfg, args.gait, args.table2)
        write_json(out.with_suffix(".json"), res)
        gait_figure(args.gait, run, args.figure)
    elif args.target == "basin":
        from .figures import basin_figure  # noqa: PLC0415 (matplotlib only when drawing)
        res = basin_report(cfg, args.results)
        write_json(out.with_suffix(".json"), res)
        basin_figure(res, args.figure)
    elif args.target == "claims":
        vals = claims_values(args.results)
        write_json(out.with_suffix(".json"), vals)
        write_text(out.with_name("verdicts.md"), verdicts_markdown(vals))
    return 0


if __name__ == "__main__":
    sys.exit(main())
