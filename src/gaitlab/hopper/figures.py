"""Figures 4-7 equivalents: one gait of the full closed-loop model per figure."""
from __future__ import annotations

import numpy as np

from ..core.plotting import legend, plt, save_as

FIG_OF_GAIT = {"hold": "fig4", "mirror": "fig5", "double": "fig6", "upright": "fig7"}
TITLE = {"hold": "hold position", "mirror": "mirror image motion", "double": "double angle motion",
         "upright": "upright motion"}


def _com(run):
    """COM (x, y) along the trajectory from the model's own outputs."""
    fh, tr = run["hopper"], run["traj"]
    num, p = fh.sim.num, fh.p
    names = [o.name for o in fh.model.outputs]
    out = np.array([num.outputs(t, x, d, p) for t, x, d in zip(tr.t, tr.x, tr.d)])
    return out[:, names.index("com_x")], out[:, names.index("com_y")]


def _stick(ax, run, t_from, t_to, n=9):
    fh, tr = run["hopper"], run["traj"]
    N = fh.names
    p = dict(zip([q.name for q in fh.model.parameters], fh.p))
    rc = (p["m1"] * (p["l0"] + p["l1"] / 2) + p["m2"] * (p["l0"] + p["l1"])) / (p["m1"] + p["m2"])
    sel = np.nonzero((tr.t >= t_from) & (tr.t <= t_to))[0]
    if len(sel) == 0:
        return
    idx = sel[np.linspace(0, len(sel) - 1, n).astype(int)]
    cx, cy = _com(run)
    x_first = cx[idx[0]]
    for k, i in enumerate(idx):
        x = tr.x[i]
        th1, th2, d = x[N.index("th1")], x[N.index("th2")], x[N.index("d")]
        e = np.array([np.sin(th1), np.cos(th1)])
        if tr.d[i][fh.dnames.index("in_stance")] > 0.5:
            toe = np.array([tr.d[i][fh.dnames.index("toe_x")], 0.0])
        else:  # flight: the leg is locked at l0, the toe is r_c below the COM along the leg
            toe = np.array([cx[i], cy[i]]) - rc * e
        hip = toe + (d + p["l1"]) * e
        knee = toe + d * e
        et = np.array([np.sin(th1 + th2), np.cos(th1 + th2)])
        head = hip + 0.35 * et
        c = plt.cm.viridis(k / max(n - 1, 1))
        shift = np.array([0.3 * k - x_first, 0.0])  # snapshots spread out in x for legibility
        toe, knee, hip, head = toe + shift, knee + shift, hip + shift, head + shift
        ax.plot(*np.array([toe, knee]).T, color=c, lw=1, ls=":")
        ax.plot(*np.array([knee, hip]).T, color=c, lw=2)
        ax.plot(*np.array([hip, head]).T, color=c, lw=3)
    ax.axhline(0, color="k", lw=0.8)
    ax.set_aspect("equal")
    ax.set_xlabel("$x$ (m)"); ax.set_ylabel("$y$ (m)")
    ax.set_title("stick figures, last cycle\n(each shifted 0.3 m)")


def gait_figure(gait: str, run: dict, paths):
    tr, fh = run["traj"], run["hopper"]
    N = fh.names
    fig, axs = plt.subplots(2, 3, figsize=(14, 7.5))
    t = tr.t
    ax = axs[0, 0]
    ax.plot(t, tr.x[:, N.index("th1")], label=r"$\theta_1$ leg")
    ax.plot(t, tr.x[:, N.index("th2")], label=r"$\theta_2$ joint")
    ax.set_xlabel("$t$ (s)"); ax.set_ylabel(r"$\theta_1$, $\theta_2$ (rad)"); legend(ax, fontsize=8); ax.set_title("angles")
    ax = axs[0, 1]
    ax.plot(t, tr.x[:, N.index("th1")] + tr.x[:, N.index("th2")], color="C2")
    ax.set_xlabel("$t$ (s)"); ax.set_ylabel(r"$\theta_1+\theta_2$ (rad)"); ax.set_title(r"torso angle $\theta_1+\theta_2$")
    cx, cy = _com(run)
    ax = axs[0, 2]
    ax.plot(cx, cy, color="C3")
    ax.set_xlabel("$x_c$ (m)"); ax.set_ylabel("$y_c$ (m)"); ax.set_title("COM trajectory")
    lo = tr.event_times("liftoff")
    ax = axs[1, 0]
    if len(lo) >= 2:
        _stick(ax, run, lo[-2], lo[-1])
    ax = axs[1, 1]
    sec = run["section"]
    labels = [r"$\theta_1$ (rad)", r"$\dot\theta_1$ (rad/s)", r"$\theta_2$ (rad)", r"$\dot d$ (m/s)"]
    for j in range(4):
        ax.plot(np.arange(len(sec)), sec[:, j], "o-", ms=3, label=labels[j])
    ax.set_xlabel("hop $k$"); ax.set_ylabel("section coordinate (rad, rad/s, m/s)")
    ax.set_title("Poincare section at lift-off, hop by hop"); legend(ax, fontsize=8)
    ax = axs[1, 2]
    ax.semilogy(np.arange(len(run["err"])), np.maximum(run["err"], 1e-16), "o-", ms=3)
    ax.set_xlabel("hop $k$"); ax.set_ylabel(r"$|z_k - z^*|$ (mixed units)")
    ax.set_title(rf"distance to $z^*$; $\rho(J)$ = {run['rho']:.3f}")
    fig.suptitle(f"{FIG_OF_GAIT[gait].replace('fig', 'Fig. ')} equivalent: {TITLE[gait]} "
                 f"(full nonlinear closed-loop model, published $K_f$, inputs of the inverse problem)")
    return save_as(fig, paths)


#: the lift-off section coordinates of the basin's rays, in mathtext (the 4th is x-dot in the
#: paper's map and d-dot in the full model)
RAY_SYMBOL = {"th1": r"\theta_1", "dth1": r"\dot\theta_1", "th2": r"\theta_2", "dx": r"\dot x|\dot d"}


def basin_figure(res: dict, paths):
    """Basin radius along each ray, paper's recursive map against the full model."""
    gaits = [g for g in FIG_OF_GAIT if g in res["gaits"]]
    fig, axs = plt.subplots(2, (len(gaits) + 1) // 2, figsize=(11, 7.5), sharey=True)
    axs = np.atleast_1d(axs).ravel()
    thr = res["summary"]["threshold"]
    for ax, g in zip(axs, gaits):
        r = res["gaits"][g]
        labels = [f"${'+' if x['sign'] > 0 else '-'}{RAY_SYMBOL[x['coord']]}$" for x in r["linear"]["rays"]]
        pos = np.arange(len(labels))
        for k, (key, off, col) in enumerate((("linear", -0.2, "C0"), ("full", 0.2, "C3"))):
            rays = r[key]["rays"]
            if rays:
                r_in = np.array([x["r_in"] for x in rays])
                r_out = np.array([np.nan if x["r_out"] is None else x["r_out"] for x in rays])
                ax.bar(pos + off, np.maximum(r_in, 1e-3), width=0.38, color=col,
                       label="paper's recursive map (14)-(18)" if key == "linear" else "full closed-loop model")
                ax.plot(pos + off, r_out, "v", color="k", ms=4, label="first failing amplitude" if k else None)
            else:
                ax.text(0.5, 0.25, r[key]["note"].replace(": ", ":\n"), transform=ax.transAxes, ha="center",
                        va="center", fontsize=8, color=col, bbox=dict(facecolor="white", edgecolor=col))
        ax.axhline(thr, color="k", ls="--", lw=1, label=f"narrow: {thr:g} of the scale")
        ax.set_yscale("log")
        ax.set_ylim(5e-3, 2.0)
        ax.set_xticks(pos, labels, rotation=45, fontsize=8)
        ax.set_title(f"{TITLE[g]}: full {r['full']['radius']:.3f}, map {r['linear']['radius']:.3f}", fontsize=9)
    for ax in axs[::2]:
        ax.set_ylabel("largest converging perturbation / scale (1)")
    handles, labels = axs[0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="outside lower center", ncols=2, fontsize=8)
    fig.suptitle("Range of convergence along the lift-off section coordinates\n"
                 r"(scales: 60 deg, $\dot d_0/r_c$, 60 deg, $\dot d_0$; 4th coordinate $\dot x$ in the paper's map, "
                 r"$\dot d$ in the full model)")
    return save_as(fig, paths)
