"""Table 2 and the four gaits: linear maps of the paper and the full model.

Everything here takes the validated config section (config/hopper.yaml);
published Table 2 outputs enter only :func:`inverse_problem`, whose job is to
find the inputs under which the paper's outputs agree with its maps.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np
import yaml
from scipy.optimize import least_squares

from ..core.config import value
from ..core.io import markdown_table
from . import gaits as hopper_gaits
from .maps import Plant
from .poincare import FullHopper


def plant(cfg) -> Plant:
    return Plant.from_mapping({k: value(v) for k, v in cfg["plant"].items()})


def published_gait(cfg, gait):
    hopper_gaits.check_gait(gait)
    gi = cfg["published_inputs"]["gaits"][gait]
    return (np.array(gi["K_s"], float), np.array(gi["K_f"], float),
            np.array(cfg["published_inputs"]["c_f"]["value"], float), np.array(cfg["published_inputs"]["c_s"]["value"], float))


def cf_for_offset(Kf, u0):
    """The minimum-norm c_f with K_f c_f = u0 (only u0 enters the controller)."""
    Kf = np.asarray(Kf, float)
    return Kf * u0 / float(Kf @ Kf)


def _fixed_point_any(pl, Ks, Kf, cf, cs, vert, sigma_s, guesses):
    last = None
    for g0 in guesses:
        try:
            return hopper_gaits.fixed_point(pl, Ks, Kf, cf, cs, vert, guess=g0, sigma_s=sigma_s)
        except (RuntimeError, ValueError) as exc:
            last = exc
    raise RuntimeError(f"no fixed point of the linear hop map: {last}")


GUESSES = ([0, 0, 0, 0], [0.02, 0.2, -0.1, 0.15], [0.03, 0.3, 0.0, 0.2], [0, 0, 0.3, 0])


def linear_analysis(pl, Ks, Kf, cf, cs, vert, sigma_s=1.0, guess=None):
    """Fixed point (18), A-bar_fix eigenvalues and Jacobian eigenvalues of the hop map."""
    guesses = ([guess] if guess is not None else []) + list(GUESSES)
    x = _fixed_point_any(pl, Ks, Kf, cf, cs, vert, sigma_s, guesses)
    P, hop = hopper_gaits.operating_matrices(pl, x, Ks, Kf, cf, cs, vert, sigma_s)
    Acl, Bf_cl, Bs_cl = P.closed_loop(Ks, Kf)
    h = 1e-6
    J = np.column_stack([(hopper_gaits.hop_map(pl, x + e, Ks, Kf, cf, cs, vert, sigma_s)
                          - hopper_gaits.hop_map(pl, x - e, Ks, Kf, cf, cs, vert, sigma_s)) / (2 * h) for e in np.eye(4) * h])
    return dict(x=x, dy=hop["xf"][4], hop=hop, P=P, Abar_fix=Acl,
                eig_Abar=np.linalg.eigvals(Acl[:4, :4]), eig_jac=np.linalg.eigvals(J), jac=J)


def gain_by_rule(pl, Ks, cf_or_u0, cs, vert, rule: str, sigma_s=1.0, K0=None, iters=30, fixed_offset=False):
    """K_f by a rule at its own fixed point, recursively (Sec. 3.3.1).

    rule: 'deadbeat' (poles of the reduced map all at 0) or 'lqr' (Q = I, R = 1).
    With ``fixed_offset`` the scalar u0 = K_f c_f is held (c_f rescaled with K_f).
    """
    K = np.array([3.0, 0.8, 0.2, 1.5] if K0 is None else K0, float)
    x = None
    for _ in range(iters):
        cf = cf_for_offset(K, cf_or_u0) if fixed_offset else cf_or_u0
        lin = linear_analysis(pl, Ks, K, cf, cs, vert, sigma_s, guess=x)
        x = lin["x"]
        F, Gm = hopper_gaits.reduced_system(lin["P"], Ks)
        K_new = hopper_gaits.place_gain(F, Gm, [0, 0, 0, 0]) if rule == "deadbeat" else hopper_gaits.lqr_gain(F, Gm)
        if np.max(np.abs(K_new - K)) < 1e-10:
            K = K_new
            break
        K = K_new
    cf = cf_for_offset(K, cf_or_u0) if fixed_offset else cf_or_u0
    return K, linear_analysis(pl, Ks, K, cf, cs, vert, sigma_s, guess=x)


def energy_at_liftoff(pl, xbar, dy):
    th1, dth1, _, dx = xbar
    return pl.M * pl.g * pl.r_c * np.cos(th1) + pl.M * (dx**2 + dy**2) / 2 + pl.I_f * dth1**2 / 2


def dd0_for_energy(pl, E):
    """dd0 of the choice energy_regulation giving the energy E."""
    return float(np.sqrt(2 * (E - pl.M * pl.g * pl.r_c) / pl.M))


def inverse_problem(pl, Ks, Kf, cs, x_table, sigma_s=1.0):
    """The offset u0 = K_f c_f (and the vertical speed) under which the published fixed
    point is a fixed point of the maps with the published gains: least squares on the
    hop-map residual at the published state."""
    x_table = np.asarray(x_table, float)
    vert = hopper_gaits.Vertical(dy=x_table[4])

    def res(u):
        return hopper_gaits.hop_map(pl, x_table[:4], Ks, Kf, cf_for_offset(Kf, u[0]), cs, vert, sigma_s) - x_table[:4]

    fit = least_squares(res, [-0.1], xtol=1e-14, ftol=1e-14)
    u0 = float(fit.x[0])
    lin = linear_analysis(pl, Ks, Kf, cf_for_offset(Kf, u0), cs, vert, sigma_s, guess=x_table[:4])
    E = energy_at_liftoff(pl, lin["x"], lin["dy"])
    return dict(u0=u0, residual=fit.fun, dy=float(x_table[4]), lin=lin, dd0=dd0_for_energy(pl, E), energy=E)


def section_z(xbar, dy):
    """z = [th1, th1d, th2, dd] before lift-off from the flight state after it ((10) inverted)."""
    th1, dth1, th2, dx = xbar
    return np.array([th1, dth1, th2, np.sin(th1) * dx + np.cos(th1) * dy])


def full_params(cfg, Ks, Kf, cf, cs, dd0):
    """Parameter overrides of the HybridModel for one gait."""
    p = {f"Ks{i + 1}": float(Ks[i]) for i in range(4)}
    p.update({f"Kf{i + 1}": float(Kf[i]) for i in range(4)})
    p.update({f"cf{i + 1}": float(cf[i]) for i in range(4)})
    p.update({f"cs{i + 1}": float(cs[i]) for i in range(4)})
    for k in ("m1", "m2", "J1", "J2", "l0", "l1", "K", "g"):
        p[k] = value(cfg["plant"][k])
    for k in ("kp", "kd", "sigma_f", "sigma_s"):
        p[k] = value(cfg["controller"][k])
    p["dd0"] = float(dd0)
    return p


def full_gait(cfg, params, z_guess):
    """Full-model fixed point (Newton on the simulated return map), its Jacobian,
    and a perturbed run of ``hops`` hops."""
    sim_cfg = cfg["simulation"]
    fh = FullHopper(params)
    z_star, J = fh.fixed_point(z_guess, h=float(sim_cfg["fd_step"]))
    eig = np.linalg.eigvals(J)
    z0 = z_star + np.asarray(sim_cfg["perturbation"], float)
    tr = fh.simulate_hops(z0, int(sim_cfg["hops"]), dt_out=float(sim_cfg["dt_out"]))
    pts = np.vstack([z0, fh.section_points(tr)])
    err = np.linalg.norm(pts - z_star, axis=1)
    return dict(z_star=z_star, jac=J, eig=eig, rho=float(np.max(np.abs(eig))), traj=tr, section=pts,
                err=err, status=tr.status, hopper=fh)


def empirical_rate(err, floor=1e-9):
    """Geometric mean contraction of the distance to the fixed point per hop."""
    e = np.asarray(err)
    k = np.nonzero(e < floor)[0]
    n = int(k[0]) if len(k) else len(e)
    n = max(n, 2)
    return float((e[n - 1] / e[0]) ** (1.0 / (n - 1)))


def gait_summary(run):
    """Qualitative measures of a simulated gait over its last hops."""
    tr = run["traj"]
    fh = run["hopper"]
    ev = tr.events
    lo = [e for e in ev if e.name == "liftoff"]
    td = [e for e in ev if e.name == "touchdown"]
    n = fh.names
    # forward speed: mean COM x velocity over the last few flights
    dx = np.array([e.x_plus[n.index("dx")] for e in lo[-5:]])
    th1_lo = np.array([e.x_minus[n.index("th1")] for e in lo[-5:]])
    th1_td = np.array([e.x_minus[n.index("th1")] for e in td[-5:]])
    th2_lo = np.array([e.x_minus[n.index("th2")] for e in lo[-5:]])
    th2_td = np.array([e.x_minus[n.index("th2")] for e in td[-5:]])
    toe = np.array([e.d_plus[fh.dnames.index("toe_x")] for e in td])
    step = np.diff(toe)[-5:] if len(toe) > 1 else np.zeros(1)
    return dict(mean_dx=float(dx.mean()), th1_lo=float(th1_lo.mean()), th1_td=float(th1_td.mean()),
                th2_lo=float(th2_lo.mean()), th2_td=float(th2_td.mean()), step_length=float(step.mean()),
                asym_th1=float(abs(th1_lo.mean() + th1_td.mean())), asym_th2=float(abs(th2_lo.mean() + th2_td.mean())))


# --- one function per saved artefact

#: Table 2's fixed-point coordinates after lift-off
XF = ["th1_lo", "dth1_lo", "th2_lo", "dx_lo", "dy_lo"]


def published_fixed_points(claims_path) -> dict:
    """Table 2's fixed points from the claims file: the targets of the inverse problem only."""
    values = {c["id"]: c["value"] for c in yaml.safe_load(Path(claims_path).read_text())["claims"]}
    return {g: [values[f"hopper.table2.{g}.{k}"] for k in XF] for g in hopper_gaits.GAITS}


def table2(cfg, claims_path) -> dict:
    pl = plant(cfg)
    dd0 = float(cfg["plant"]["dd0"]["value"])
    published_x = published_fixed_points(claims_path)
    out = {}
    for gait in hopper_gaits.GAITS:
        Ks, Kf, cf, cs = published_gait(cfg, gait)
        vert = hopper_gaits.Vertical(dd0=dd0)
        pub = linear_analysis(pl, Ks, Kf, cf, cs, vert)
        K_db, lin_db = gain_by_rule(pl, Ks, cf, cs, vert, "deadbeat")
        inv = inverse_problem(pl, Ks, Kf, cs, published_x[gait])
        vfit = hopper_gaits.Vertical(dy=inv["dy"])
        K_db_fit, lin_db_fit = gain_by_rule(pl, Ks, inv["u0"], cs, vfit, "deadbeat", fixed_offset=True)
        K_lqr_fit, _ = gain_by_rule(pl, Ks, inv["u0"], cs, vfit, "lqr", fixed_offset=True)
        lin_fit = inv["lin"]
        out[gait] = dict(
            K_s=Ks, K_f_published=Kf, c_f_published=cf,
            published_inputs=dict(x=pub["x"], dy=pub["dy"], eig_Abar=pub["eig_Abar"], eig_jac=pub["eig_jac"],
                                  rho_Abar=float(np.max(np.abs(pub["eig_Abar"]))),
                                  rho_jac=float(np.max(np.abs(pub["eig_jac"])))),
            deadbeat_published_inputs=dict(K_f=K_db, x=lin_db["x"], dy=lin_db["dy"]),
            inverse=dict(u0=inv["u0"], dy=inv["dy"], dd0=inv["dd0"], residual=inv["residual"], x=lin_fit["x"],
                         c_f=cf_for_offset(Kf, inv["u0"]), eig_Abar=lin_fit["eig_Abar"], eig_jac=lin_fit["eig_jac"],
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
    pl = plant(cfg)
    dd0 = float(cfg["plant"]["dd0"]["value"])
    sigma_s = float(cfg["controller"]["sigma_s"]["value"])
    fh = FullHopper(full_params(cfg, np.zeros(4), np.zeros(4), np.zeros(4), np.zeros(4), dd0))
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


def matrices_markdown(res) -> str:
    lines = ["## Mapping matrices at the vertical operating point (th1 = 0, yd = dd0)\n"]
    for k in ("A_s", "A_s_full_fd", "B_s", "B_s_full_fd", "A_f", "A_f_full_fd", "B_f", "B_f_full_fd",
              "Gamma_sf", "Gamma_fs", "Abar", "B1", "B2"):
        m = np.atleast_2d(np.asarray(res[k]))
        lines.append(f"\n{k}:\n\n" + markdown_table([""] + [str(j + 1) for j in range(m.shape[1])],
                                                    [[i + 1, *map(float, row)] for i, row in enumerate(m)]))
    lines.append("\neig(A-bar) = " + ", ".join(f"{complex(v):.4g}" for v in res["eig_Abar"]) + "\n")
    return "".join(lines)


def gait_run(cfg, gait, table2: dict):
    """One gait of the full model at the inverse problem's inputs (``table2``: table2.json)."""
    t2 = table2[gait]
    Ks, Kf, _, cs = published_gait(cfg, gait)
    inv = t2["inverse"]
    cf = np.array(inv["c_f"])
    params = full_params(cfg, Ks, Kf, cf, cs, inv["dd0"])
    z_guess = section_z(inv["x"], inv["dy"])
    run = full_gait(cfg, params, z_guess)
    summ = gait_summary(run)
    # the same gait with our dead-beat K_f (same offset u0): its full-model contraction
    Kdb = np.array(inv["K_f_deadbeat"])
    fh_db = FullHopper(full_params(cfg, Ks, Kdb, cf_for_offset(Kdb, inv["u0"]), cs, inv["dd0"]))
    z_db, J_db = fh_db.fixed_point(section_z(inv["x_deadbeat"], inv["dy"]), h=float(cfg["simulation"]["fd_step"]))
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
               empirical_rate=empirical_rate(run["err"]), summary=summ,
               sensitivity_sigma_s=sens,
               deadbeat=dict(K_f=Kdb, z_star=z_db, eig=np.linalg.eigvals(J_db),
                             rho=float(np.max(np.abs(np.linalg.eigvals(J_db))))))
    return res, run


def basin_report(cfg, t2: dict, runs: dict) -> dict:
    """Range of convergence of every gait: the paper's recursive map and the full model.

    ``t2``: table2.json; ``runs``: gait -> its saved gait run (fig<N>_<gait>.json).
    """
    from . import basin as hopper_basin
    per = {g: hopper_basin.measure_gait(cfg, g, t2[g], runs[g]) for g in hopper_gaits.GAITS}
    summ = hopper_basin.summarize(per, float(cfg["basin"]["narrow"]), {g: t2[g]["inverse"]["rho_Abar"] for g in hopper_gaits.GAITS})
    return dict(scale_coords=dict(linear=hopper_basin.LINEAR_COORDS, full=hopper_basin.FULL_COORDS), settings=cfg["basin"],
                gaits=per, summary=summ)
