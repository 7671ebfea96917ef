"""The rod's figures, each named after the paper's figure, drawn from saved results only.

Each ``figN(cfg, data, paths)`` takes the config (labels and the chosen inputs
in titles) and the JSON that :mod:`gaitlab.rod.analysis` computed for it, so
that a change of style reruns no simulation.
"""
from __future__ import annotations

import numpy as np

from ..core.plotting import plt, save_as
from .analysis import bar_params

#: figure -> the saved results it is drawn from (results/rod/<name>.json)
FIGURES = {"fig2": ["fig2"], "fig4": ["fig4"], "fig6": ["fig6", "fig6_run"], "fig7": ["fig7"], "fig8": ["fig8"],
           "fig9": ["fig9"]}


def fig2(cfg, data, paths, overlay=None):
    c = cfg["fig2"]
    params = bar_params(cfg, "experimental_bar", 0.0)
    tr = data["fig2"]
    t, x = np.asarray(tr["t"]), np.asarray(tr["x"])
    fig, axes = plt.subplots(3, 1, figsize=(6, 7), sharex=True)
    for ax, k, lab in zip(axes, (0, 1, 2), ("x [m]", "y [m]", "theta [deg]")):
        val = np.degrees(x[:, k]) if k == 2 else x[:, k]
        ax.plot(t, val)
        for _, t_ev in tr["events"]:
            ax.axvline(t_ev, color="0.5", lw=0.8, ls=":")
        ax.set_ylabel(lab)
    axes[-1].set_xlabel("t [s]")
    axes[0].set_title("Fig. 2 (simulated): one hinged movement; dotted: collisions\n"
                      f"1.93 m bar, e = {params['e']}, 4 m/s; theta- = {c['theta_minus_deg']} deg, "
                      f"vertical speed {c['vertical_speed']} m/s, no spin (chosen)", fontsize=8)
    return save_as(fig, paths)


def fig4(cfg, data, paths, overlay=None):
    c = cfg["fig4"]
    params = bar_params(cfg, "experimental_bar", 0.0)
    d = data["fig4"]
    fig, ax = plt.subplots(figsize=(6, 4))
    deg = np.degrees(np.asarray(d["theta_minus"]))
    ax.plot(deg, d["S_opposite"], "-", label="S, opposite edge")
    ax.plot(deg, d["S_same"], "--", label="S, same edge")
    ax.plot(deg, d["H_max"], "-.", label="H_max")
    ax.set_xlabel("theta- [deg]")
    ax.set_ylabel("S, H_max [m]")
    ax.legend()
    ax.set_title(f"Fig. 4: 1.93 m bar, e = {params['e']}, 4 m/s; before the collision: vertical speed "
                 f"{c['vertical_speed']} m/s, spin {c['spin']} rad/s (chosen)", fontsize=8)
    return save_as(fig, paths)


def fig6(cfg, data, paths, overlay=None):
    c = cfg["fig6"]
    params = bar_params(cfg, "running_bar")
    run, summary = data["fig6_run"], data["fig6"]
    t, x = np.asarray(run["t"]), np.asarray(run["x"])
    postures = np.asarray(summary["postures"])
    fig, ax = plt.subplots(figsize=(7, 3.5))
    # the bar seen as a line: its angle from the vertical, in (-90, 90] deg
    line = np.degrees((x[:, 2] + params["gamma"] + np.pi / 2) % np.pi - np.pi / 2)
    jumps = np.flatnonzero(np.abs(np.diff(line)) > 90) + 1
    ax.plot(np.insert(t, jumps, np.nan), np.insert(line, jumps, np.nan), lw=1)
    t_col = [t_ev for name, t_ev in run["events"] if name.startswith("impact")][: len(postures)]
    ax.plot(t_col, np.degrees(postures[: len(t_col)]), "o", ms=3, color="k", label="posture at collision")
    ax.axhline(0, color="0.5", lw=0.6)
    ax.set_xlabel("t [s]")
    ax.set_ylabel("bar angle from vertical [deg]")
    ax.legend(fontsize=8, loc="lower left")
    ax.set_title(f"Simulated Fig. 6: passive running from the fixed point + {c['perturbation_theta']} rad; "
                 f"{summary['survived']} steps within {c['upright_limit_deg']} deg of vertical; end: {run['status']}",
                 fontsize=8)
    return save_as(fig, paths)


def fig7(cfg, data, paths, overlay=None):
    """``overlay``: the paper's experiment point from claims/, drawn for comparison only."""
    params = bar_params(cfg, "running_bar")
    d = data["fig7"]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(d["gamma_deg"], d["speed_kmh"], label=f"mean speed (22), e = {params['e']}")
    v16 = d["speed_at_16_kmh"]
    ax.axhline(v16, ls="--", color="0.4", label=f"speed at 16 deg: {v16:.2f} km/h (treadmill limit implied)")
    if overlay:
        ax.plot([overlay["gamma_deg"]], [overlay["speed_kmh"]], "o", mfc="none", color="k",
                label="paper: experiment (comparison only)")
    ax.set_xlabel("slope angle gamma [deg]")
    ax.set_ylabel("mean speed [km/h]")
    ax.legend(fontsize=8)
    ax.set_title("Fig. 7: slope angle and mean speed of the fixed point (running bar)", fontsize=9)
    return save_as(fig, paths)


def fig8(cfg, data, paths, overlay=None):
    params = bar_params(cfg, "running_bar")
    d = data["fig8"]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(d["gamma_deg"], d["max_abs_eig"], "o-", ms=3, label="finite differences of the simulated map")
    ax.plot(d["gamma_deg"], d["max_abs_eig_sym"], "k--", lw=0.8, label="symbolic derivative")
    ax.axhline(1.0, color="r", lw=0.8)
    ax.set_yscale("log")
    ax.set_xlabel("slope angle gamma [deg]")
    ax.set_ylabel("max |lambda| of J_f")
    ax.legend(fontsize=8)
    ax.set_title(f"Fig. 8: slope angle and max|lambda| (running bar, e = {params['e']})", fontsize=9)
    return save_as(fig, paths)


def fig9(cfg, data, paths, overlay=None):
    res = data["fig9"]
    a_f = res["a_f"]
    A0, B0 = res["J_fd"][0][0], res["J_fd"][0][1]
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
    return save_as(fig, paths)


def draw(name: str, cfg: dict, data: dict, paths, overlay=None):
    """Figure ``name`` from ``data`` (saved result name -> its JSON)."""
    return globals()[name](cfg, data, paths, overlay)

