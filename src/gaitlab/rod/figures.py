"""The rod's figures, each named after the paper's figure."""
from __future__ import annotations

import math

import matplotlib.pyplot as plt
import numpy as np

from ..core.plotting import save
from . import analysis as an


def _grid(spec) -> np.ndarray:
    return np.linspace(spec["start"], spec["stop"], spec["num"])


def fig2(cfg, stem):
    c = cfg["fig2"]
    params = an.bar_params(cfg, "experimental_bar", 0.0)
    tr = an.hinged_movement(params, math.radians(c["theta_minus_deg"]), c["vertical_speed"], c["spin"],
                            an.value(cfg["fig4"]["horizontal_speed"]), c["collision_time"], c["duration"])
    fig, axes = plt.subplots(3, 1, figsize=(6, 7), sharex=True)
    for ax, k, lab in zip(axes, (0, 1, 2), ("x [m]", "y [m]", "theta [deg]")):
        val = np.degrees(tr.x[:, k]) if k == 2 else tr.x[:, k]
        ax.plot(tr.t, val)
        for ev in tr.events:
            ax.axvline(ev.t, color="0.5", lw=0.8, ls=":")
        ax.set_ylabel(lab)
    axes[-1].set_xlabel("t [s]")
    axes[0].set_title("Fig. 2 (simulated): one hinged movement; dotted: collisions\n"
                      f"1.93 m bar, e = {params['e']}, 4 m/s; theta- = {c['theta_minus_deg']} deg, "
                      f"vertical speed {c['vertical_speed']} m/s, no spin (chosen)", fontsize=8)
    return save(fig, stem)


def fig4(cfg, stem):
    c = cfg["fig4"]
    params = an.bar_params(cfg, "experimental_bar", 0.0)
    th = np.radians(_grid(c["theta_minus_deg"]))
    data = an.fig4_sweep(params, th, an.value(c["horizontal_speed"]), c["vertical_speed"], c["spin"])
    fig, ax = plt.subplots(figsize=(6, 4))
    deg = np.degrees(th)
    ax.plot(deg, data["S_opposite"], "-", label="S, opposite edge")
    ax.plot(deg, data["S_same"], "--", label="S, same edge")
    ax.plot(deg, data["H_max"], "-.", label="H_max")
    ax.set_xlabel("theta- [deg]")
    ax.set_ylabel("S, H_max [m]")
    ax.legend()
    ax.set_title(f"Fig. 4: 1.93 m bar, e = {params['e']}, 4 m/s; before the collision: vertical speed "
                 f"{c['vertical_speed']} m/s, spin {c['spin']} rad/s (chosen)", fontsize=8)
    return save(fig, stem), data


def fig4_sensitivity(cfg):
    """theta- of the H_max peak for each chosen (vertical speed, spin) pair."""
    c = cfg["fig4"]
    params = an.bar_params(cfg, "experimental_bar", 0.0)
    th = np.radians(np.arange(-80.0, 80.0 + 1e-9, 0.25))
    vx = an.value(c["horizontal_speed"])
    return [(vy, w, math.degrees(an.hmax_argmax(params, th, vx, vy, w)))
            for vy in c["sensitivity_vertical_speed"] for w in c["sensitivity_spin"]]


def fig6(cfg, stem):
    c = cfg["fig6"]
    params = an.bar_params(cfg, "running_bar")
    tr, postures, survived = an.passive_run(params, c["perturbation_theta"], c["max_steps"], c["upright_limit_deg"])
    fig, ax = plt.subplots(figsize=(7, 3.5))
    # the bar seen as a line: its angle from the vertical, in (-90, 90] deg
    line = np.degrees((tr.x[:, 2] + params["gamma"] + np.pi / 2) % np.pi - np.pi / 2)
    jumps = np.flatnonzero(np.abs(np.diff(line)) > 90) + 1
    ax.plot(np.insert(tr.t, jumps, np.nan), np.insert(line, jumps, np.nan), lw=1)
    t_col = [ev.t for ev in tr.events if ev.name.startswith("impact")][: len(postures)]
    ax.plot(t_col, np.degrees(postures[: len(t_col)]), "o", ms=3, color="k", label="posture at collision")
    ax.axhline(0, color="0.5", lw=0.6)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("bar angle from vertical [deg]")
    ax.legend(fontsize=8, loc="lower left")
    ax.set_title(f"Simulated Fig. 6: passive running from the fixed point + {c['perturbation_theta']} rad; "
                 f"{survived} steps within {c['upright_limit_deg']} deg of vertical; end: {tr.status}", fontsize=8)
    return save(fig, stem), survived, postures, tr


def fig7(cfg, stem, claims_overlay=None):
    params = an.bar_params(cfg, "running_bar")
    gam = _grid(cfg["fig7"]["gamma_deg"])
    v = an.speed_curve(params, gam) * 3.6
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(gam, v, label=f"mean speed (22), e = {params['e']}")
    v16 = an.speed_curve(params, [16.0])[0] * 3.6
    ax.axhline(v16, ls="--", color="0.4", label=f"speed at 16 deg: {v16:.2f} km/h (treadmill limit implied)")
    if claims_overlay:
        ax.plot([claims_overlay["gamma_deg"]], [claims_overlay["speed_kmh"]], "o", mfc="none", color="k",
                label="paper: experiment (comparison only)")
    ax.set_xlabel("slope angle gamma [deg]")
    ax.set_ylabel("mean speed [km/h]")
    ax.legend(fontsize=8)
    ax.set_title("Fig. 7: slope angle and mean speed of the fixed point (running bar)", fontsize=9)
    return save(fig, stem), dict(gamma_deg=gam, speed_kmh=v, speed_at_16_kmh=v16)


def fig8(cfg, stem):
    params = an.bar_params(cfg, "running_bar")
    gam = _grid(cfg["fig8"]["gamma_deg"])
    data = an.eigen_sweep(params, gam)
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(gam, data["max_abs_eig"], "o-", ms=3, label="finite differences of the simulated map")
    ax.plot(gam, data["max_abs_eig_sym"], "k--", lw=0.8, label="symbolic derivative")
    ax.axhline(1.0, color="r", lw=0.8)
    ax.set_yscale("log")
    ax.set_xlabel("slope angle gamma [deg]")
    ax.set_ylabel("max |lambda| of J_f")
    ax.legend(fontsize=8)
    ax.set_title(f"Fig. 8: slope angle and max|lambda| (running bar, e = {params['e']})", fontsize=9)
    return save(fig, stem), data


def fig9(cfg, stem):
    params = an.bar_params(cfg, "running_bar", cfg["fig9"]["slope_deg"])
    res = an.fixed_point_analysis(params)
    a_f = res["a_f"]
    A0, B0 = res["J_fd"][0, 0], res["J_fd"][0, 1]
    A = np.linspace(min(-1.5, A0 - 0.5), 1.5, 400)
    fig, ax = plt.subplots(figsize=(5.5, 4.5))
    lower, upper = -(2 + 2 * A) / a_f, np.zeros_like(A)  # (32) and (31); (30): A < 1
    inside = (A < 1) & (lower < upper)
    ax.fill_between(A[inside], lower[inside], upper[inside], color="tab:blue", alpha=0.3, label="stable: (30)-(32)")
    ax.plot([A0], [B0], "o", mfc="none", color="k", ms=8, label=f"fixed point ({A0:.2f}, {B0:.3f})")
    ax.set_xlabel("d theta_{k+1} / d theta_k")
    ax.set_ylabel("d theta_{k+1} / d dtheta_k [s]")
    ax.legend(fontsize=8)
    ax.set_title(f"Fig. 9: stability region at gamma = {cfg['fig9']['slope_deg']} deg, a_f = {a_f:.3f}", fontsize=9)
    return save(fig, stem), res
