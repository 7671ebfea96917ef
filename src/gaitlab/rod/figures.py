"""The rod's figures, each named after the paper's figure, drawn from saved results only.

Each ``figN(cfg, data, paths)`` takes the config (labels and the chosen inputs
in titles) and the JSON that :mod:`gaitlab.rod.analysis` computed for it, so
that a change of style reruns no simulation.
"""
from __future__ import annotations

import math

import numpy as np

from ..core.config import value
from ..core.plotting import legend, plt, save_as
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
    for ax, k, lab in zip(axes, (0, 1, 2), ("$x$ (m)", "$y$ (m)", r"$\theta$ (deg)")):
        val = np.degrees(x[:, k]) if k == 2 else x[:, k]
        ax.plot(t, val)
        for _, t_ev in tr["events"]:
            ax.axvline(t_ev, color="0.5", lw=0.8, ls=":")
        ax.set_ylabel(lab)
    axes[-1].set_xlabel("$t$ (s)")
    axes[0].set_title("Fig. 2 (simulated): one hinged movement; dotted: collisions\n"
                      f"1.93 m bar, e = {params['e']}, 4 m/s; $\\theta^-$ = {c['theta_minus_deg']} deg, "
                      f"vertical speed {c['vertical_speed']} m/s, no spin (chosen)", fontsize=8)
    return save_as(fig, paths)


def same_edge_limit_deg(vx: float, vy: float, gamma: float) -> float:
    """Posture (deg) above which the colliding end A cannot leave the ground: no same-edge S.

    The collision (2)-(3) reverses the centre's speed along the axis, Ldot+ = -e Ldot-, and
    keeps the contact end stuck across it, so end A leaves with velocity Ldot+ u, u the unit
    vector from A to the centre, whose normal component u.n = cos(theta) is positive.  With
    no spin before the collision Ldot- = v.u = vx sin(phi) + vy cos(phi), phi = theta + gamma
    from the vertical; for tan(phi) > -vy/vx the centre already moves away from the contact
    (Ldot- > 0), so Ldot+ < 0 points end A into the ground: the next impact of end A is at
    once, at the same point, and its jump length is exactly 0.  Spin does not enter Ldot-
    (it moves the centre across the axis only); a fast spin can still lift end A just above
    the limit, through the model's contact clearance (1e-10 m), which is why the figure
    hides only the points where the simulated S is also 0.
    """
    return math.degrees(math.atan2(-vy, vx) - gamma)


def fig4(cfg, data, paths, overlay=None):
    c = cfg["fig4"]
    params = bar_params(cfg, "experimental_bar", 0.0)
    d = data["fig4"]
    fig, ax = plt.subplots(figsize=(6, 4))
    deg = np.degrees(np.asarray(d["theta_minus"]))
    theta_c = same_edge_limit_deg(value(c["horizontal_speed"]), d.get("vertical_speed", c["vertical_speed"]),
                                  params["gamma"])
    s_same = np.asarray(d["S_same"], float)
    rests = (deg > theta_c) & (np.abs(s_same) < 1e-6)  # end A never leaves the ground: no jump to draw
    same = np.where(rests, np.nan, s_same)
    ax.plot(deg, d["S_opposite"], "-", label="$S$, opposite edge")
    ax.plot(deg, same, "--", label="$S$, same edge")
    ax.plot(deg, d["H_max"], "-.", label="$H_{max}$")
    ax.axvspan(theta_c, deg[-1], color="0.85", zorder=0)
    ax.text(0.5 * (theta_c + deg[-1]), 0.04, f"$\\theta^- > {theta_c:.1f}$ deg:\nthe rebound drives\nend A into the ground:\n"
            "no same-edge jump", ha="center", va="bottom", fontsize=7, transform=ax.get_xaxis_transform())
    ax.set_xlabel(r"$\theta^-$ (deg)")
    ax.set_ylabel("$S$, $H_{max}$ (m)")
    legend(ax, fontsize=8)
    ax.set_title(f"Fig. 4: 1.93 m bar, e = {params['e']}, 4 m/s;\nbefore the collision: vertical speed "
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
    ax.set_xlabel("$t$ (s)")
    ax.set_ylabel(r"bar angle from the vertical $\varphi$ (deg)")
    legend(ax, fontsize=8)
    ax.set_title(f"Simulated Fig. 6: passive running from the fixed point + {c['perturbation_theta']} rad;\n"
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
    ax.set_xlabel(r"slope angle $\gamma$ (deg)")
    ax.set_ylabel(r"mean speed $\bar v_f$ (km/h)")
    legend(ax, fontsize=8)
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
    ax.set_xlabel(r"slope angle $\gamma$ (deg)")
    ax.set_ylabel(r"$\max|\lambda|$ of $J_f$")
    legend(ax, fontsize=8)
    ax.set_title(f"Fig. 8: slope angle and $\\max|\\lambda|$ (running bar, e = {params['e']})", fontsize=9)
    return save_as(fig, paths)


def fig9(cfg, data, paths, overlay=None):
    """The region (30)-(32) and the fixed point, both inside the axes.

    The limits are chosen to hold the whole bounded region (the triangle -1 < A < 1,
    -(2 + 2A)/a_f < B < 0) and the fixed point with a margin; the boundary lines of
    (31) and (32) are drawn across the whole view, so the far-away point is seen
    against them.
    """
    res = data["fig9"]
    a_f = res["a_f"]
    A0, B0 = res["J_fd"][0][0], res["J_fd"][0][1]
    xs = [-1.0, 1.0, A0]
    ys = [0.0, -4.0 / a_f, B0]  # the triangle's corners (1, -4/a_f), (-1, 0), and the point
    pad_x, pad_y = 0.15 * (max(xs) - min(xs)), 0.15 * (max(ys) - min(ys))
    xlim, ylim = (min(xs) - pad_x, max(xs) + pad_x), (min(ys) - pad_y, max(ys) + pad_y)
    A = np.linspace(*xlim, 400)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    lower, upper = -(2 + 2 * A) / a_f, np.zeros_like(A)  # (32) and (31); (30): A < 1
    inside = (A < 1) & (lower < upper)
    ax.fill_between(A[inside], lower[inside], upper[inside], color="tab:blue", alpha=0.3, label="stable: (30)-(32)")
    ax.plot(A, lower, color="tab:blue", lw=0.8, ls="--", label=r"(32): $B = -(2 + 2A)/a_f$")
    ax.axhline(0.0, color="tab:blue", lw=0.8, ls=":", label="(31): $B = 0$")
    ax.axvline(1.0, color="tab:blue", lw=0.8, ls="-.", label="(30): $A = 1$")
    ax.plot([A0], [B0], "o", mfc="none", color="k", ms=8, label=f"fixed point ({A0:.2f}, {B0:.3f})")
    ax.set_xlim(*xlim); ax.set_ylim(*ylim)
    ax.set_xlabel(r"$A = \partial\theta_{k+1}^+/\partial\theta_k^+$")
    ax.set_ylabel(r"$B = \partial\theta_{k+1}^+/\partial\dot\theta_k^+$ (s)")
    legend(ax, fontsize=8)
    ax.set_title(f"Fig. 9: stability region at $\\gamma$ = {cfg['fig9']['slope_deg']} deg, $a_f$ = {a_f:.3f}",
                 fontsize=9)
    return save_as(fig, paths)


def draw(name: str, cfg: dict, data: dict, paths, overlay=None):
    """Figure ``name`` from ``data`` (saved result name -> its JSON)."""
    return globals()[name](cfg, data, paths, overlay)

