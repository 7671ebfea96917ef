"""Table 2 and the four gaits: linear maps of the paper and the full model.

Everything here takes the validated config section (config/hopper.yaml);
published Table 2 outputs enter only :func:`inverse_problem`, whose job is to
find the inputs under which the paper's outputs agree with its maps.
"""
from __future__ import annotations

import numpy as np
from scipy.optimize import least_squares

from ..core.config import value
from . import gaits as G
from .maps import Plant
from .poincare import FullHopper


def plant(cfg) -> Plant:
    return Plant.from_mapping({k: value(v) for k, v in cfg["plant"].items()})


def published_gait(cfg, gait):
    G.check_gait(gait)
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
            return G.fixed_point(pl, Ks, Kf, cf, cs, vert, guess=g0, sigma_s=sigma_s)
        except (RuntimeError, ValueError) as exc:
            last = exc
    raise RuntimeError(f"no fixed point of the linear hop map: {last}")


GUESSES = ([0, 0, 0, 0], [0.02, 0.2, -0.1, 0.15], [0.03, 0.3, 0.0, 0.2], [0, 0, 0.3, 0])


def linear_analysis(pl, Ks, Kf, cf, cs, vert, sigma_s=1.0, guess=None):
    """Fixed point (18), A-bar_fix eigenvalues and Jacobian eigenvalues of the hop map."""
    guesses = ([guess] if guess is not None else []) + list(GUESSES)
    x = _fixed_point_any(pl, Ks, Kf, cf, cs, vert, sigma_s, guesses)
    P, hop = G.operating_matrices(pl, x, Ks, Kf, cf, cs, vert, sigma_s)
    Acl, Bf_cl, Bs_cl = P.closed_loop(Ks, Kf)
    h = 1e-6
    J = np.column_stack([(G.hop_map(pl, x + e, Ks, Kf, cf, cs, vert, sigma_s)
                          - G.hop_map(pl, x - e, Ks, Kf, cf, cs, vert, sigma_s)) / (2 * h) for e in np.eye(4) * h])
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
        F, Gm = G.reduced_system(lin["P"], Ks)
        K_new = G.place_gain(F, Gm, [0, 0, 0, 0]) if rule == "deadbeat" else G.lqr_gain(F, Gm)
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
    vert = G.Vertical(dy=x_table[4])

    def res(u):
        return G.hop_map(pl, x_table[:4], Ks, Kf, cf_for_offset(Kf, u[0]), cs, vert, sigma_s) - x_table[:4]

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
