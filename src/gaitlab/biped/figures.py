"""Figures of the thesis, recomputed: 2.1, 2.2, 4.1, 7.1-7.15 and the walker animation (content of 3.5).

Each figure reads only the analysis stages it draws (:data:`FIGURES`); the
walks it plots are re-integrated densely from the saved gaits.
"""
from __future__ import annotations

import math

from pathlib import Path

import numpy as np
import yaml
from scipy.integrate import solve_ivp

from ..core.io import atomic_path
from ..core.plotting import legend, plt, save_as
from .analysis import params
from .fast import Biped

STANCE, SWING = "tab:red", "tab:green"


def walk_dense(p, x0, n_steps, max_step=0.005):
    """Dense trajectory of ``n_steps`` steps: time, state, step index, and each physical leg's angle/rate."""
    B = Biped(*p)
    ts, xs, ks, t0, x = [], [], [], 0.0, np.asarray(x0, float)
    for k in range(n_steps):
        r = B.step(x, dense=True, max_step=max_step)
        if not r.ok:
            break
        keep = r.t <= r.T
        ts.append(r.t[keep] + t0); xs.append(r.x[keep]); ks.append(np.full(keep.sum(), k))
        t0 += r.T
        x = r.x_plus
    t, X, K = np.concatenate(ts), np.vstack(xs), np.concatenate(ks)
    even = (K % 2 == 0)
    legA = np.where(even[:, None], X[:, [0, 2]], X[:, [1, 3]])  # leg A is the stance leg on even steps
    legB = np.where(even[:, None], X[:, [1, 3]], X[:, [0, 2]])
    return t, X, K, legA, legB


def _segments(ax, t, v, stance_mask, lw=1.2, label=None):
    """Plot v(t), red where the leg is the stance leg and green where it swings (breaks at switches)."""
    idx = np.nonzero(np.diff(stance_mask.astype(int)) != 0)[0] + 1
    for i, (a, b) in enumerate(zip(np.r_[0, idx], np.r_[idx, len(t)])):
        ax.plot(t[a:b], v[a:b], color=STANCE if stance_mask[a] else SWING, lw=lw,
                label=label if i < 2 and label else None)


def fig_time(p, x0, n_steps, title, paths):
    t, X, K, A, Bl = walk_dense(p, x0, n_steps)
    fig, axs = plt.subplots(2, 1, figsize=(8, 5.5), sharex=True)
    stanceA = (K % 2 == 0)
    for ax, j, lab in ((axs[0], 0, "leg angle $q$ (rad)"), (axs[1], 1, r"leg rate $\dot q$ (rad/s)")):
        _segments(ax, t, A[:, j], stanceA)
        _segments(ax, t, Bl[:, j], ~stanceA)
        ax.set_ylabel(lab)
    axs[0].plot([], [], color=STANCE, label="stance leg"); axs[0].plot([], [], color=SWING, label="swing leg")
    legend(axs[0], fontsize=8)
    axs[1].set_xlabel("$t$ (s)")
    axs[0].set_title(title)
    save_as(fig, paths)


def fig_phase(p, x0, n_steps, title, paths, transient=0):
    t, X, K, A, Bl = walk_dense(p, x0, n_steps)
    fig, ax = plt.subplots(figsize=(6, 5))
    stanceA = (K % 2 == 0)
    m = K >= transient
    _segments(ax, A[m, 0], A[m, 1], stanceA[m], lw=0.9)
    ax.plot(A[0, 0], A[0, 1], "ko", ms=4, label="start")
    ax.plot([], [], color=STANCE, label="stance"); ax.plot([], [], color=SWING, label="swing")
    ax.set_xlabel("leg angle $q$ (rad)"); ax.set_ylabel(r"leg rate $\dot q$ (rad/s)")
    legend(ax, fontsize=8); ax.set_title(title)
    save_as(fig, paths)


def fig_periods(T, T_star, title, paths, tolerance=None):
    """Step periods; with a fixed point also |T_k - T*| on a log axis.

    Near the fixed point the periods differ from T* by integration noise (1e-11 s
    for the stable gait): on a linear axis matplotlib would show it on an offset
    scale as if it were a transient, so the deviation is drawn on a log axis,
    beside ``tolerance`` (the integration's local tolerance, rtol T* + atol) for scale.
    """
    T = np.asarray(T, float)
    k = np.arange(1, len(T) + 1)
    if T_star is None:
        fig, ax = plt.subplots(figsize=(7, 3.8))
        axs = [ax]
    else:
        fig, axs = plt.subplots(2, 1, figsize=(7, 5.5), sharex=True)
    ax = axs[0]
    ax.plot(k, T, "o-", ms=4, label="$T_k$")
    ax.ticklabel_format(axis="y", useOffset=False)  # absolute seconds, never an offset scale
    ax.set_ylabel("step period $T_k$ (s)"); ax.set_title(title)
    if T_star is not None:
        ax.axhline(T_star, color="0.5", ls="--", lw=1, label=f"fixed point $T^*$ = {T_star:.4f} s")
        # at least +-0.1 % of T* in view: deviations below that are read on the log panel, not here
        span = max(1e-3 * T_star, np.max(np.abs(T - T_star)))
        ax.set_ylim(T_star - 1.1 * span, T_star + 1.1 * span)
        legend(ax, fontsize=8)
        dev = axs[1]
        dev.semilogy(k, np.maximum(np.abs(T - T_star), 1e-17), "o-", ms=4, label=r"$|T_k - T^*|$")
        if tolerance is not None:
            dev.axhline(tolerance, color="tab:red", ls=":", lw=1,
                        label=f"integration tolerance $r_{{tol}} T^* + a_{{tol}}$ = {tolerance:.1e} s")
        dev.set_ylabel(r"$|T_k - T^*|$ (s)")
        legend(dev, fontsize=8)
    axs[-1].set_xlabel("step $k$")
    save_as(fig, paths)


#: the thesis' printed eigenvalues of Xi drawn over each multiplier figure, as claim ids of
#: claims/biped.yaml: a real eigenvalue is one id, a complex pair (real part, |imaginary part|);
#: a literal, read by the Snakefile (it gives those figures claims/biped.yaml as an input)
PRINTED_EIGENVALUES = {
    "fig7_1": ["biped.eq7_6_lambda1", ["biped.eq7_6_lambda2_re", "biped.eq7_6_lambda2_im"]],
    "fig7_8": ["biped.eq7_11_lambda1", "biped.eq7_11_lambda2", "biped.eq7_11_lambda3"],
    "fig7_15": ["biped.eq7_16_lambda1", ["biped.eq7_16_lambda2_re", "biped.eq7_16_lambda2_im"]],
}


def printed_eigenvalues(claims: dict, name: str) -> list[list[float]]:
    """The eigenvalues the thesis prints for figure ``name``, as [re, im] (a pair gives both signs)."""
    from ..core.claims import claim
    out = []
    for ref in PRINTED_EIGENVALUES[name]:
        if isinstance(ref, str):
            out.append([float(claim(claims, ref)["value"]), 0.0])
        else:
            re, im = (float(claim(claims, r)["value"]) for r in ref)
            out += [[re, im], [re, -im]]
    return out


def fig_multipliers(entries, title, paths, printed=None):
    """Multipliers in the complex plane with the unit circle; ``printed``: the thesis' values, drawn for comparison only."""
    fig, ax = plt.subplots(figsize=(9, 5))  # wide: the equal-aspect axes leave room for a legend beside them
    th = np.linspace(0, 2 * np.pi, 400)
    ax.plot(np.cos(th), np.sin(th), "k-", lw=0.8, label="unit circle")
    markers = ["x", "+", "o", "s"]
    allz = []
    for (lab, zs), mk in zip(entries, markers):
        z = np.array([complex(*v) for v in zs])
        allz.append(z)
        ax.plot(z.real, z.imag, mk, ms=9, mfc="none", label=lab)
    if printed:
        z = np.array([complex(*v) for v in printed])
        allz.append(z)
        ax.plot(z.real, z.imag, "D", ms=7, mfc="none", color="tab:red", label="printed in the thesis")
    lim = max(1.2, max(np.max(np.abs(z)) for z in allz) * 1.1)
    ax.set_xlim(-lim, lim); ax.set_ylim(-lim, lim); ax.set_aspect("equal")
    ax.set_xlabel(r"$\mathrm{Re}\,\lambda$"); ax.set_ylabel(r"$\mathrm{Im}\,\lambda$")
    legend(ax, fontsize=7); ax.set_title(title, fontsize=9)
    save_as(fig, paths)


def fig_2_1(paths):
    fig, ax = plt.subplots(figsize=(5, 5))
    for r0 in (0.5, 1.0, 1.5):
        sol = solve_ivp(lambda _t, z: [z[1], -z[0]], (0, 2 * np.pi), [r0, 0.0], rtol=1e-10, atol=1e-12,
                        dense_output=True)
        tt = np.linspace(0, 2 * np.pi, 400)
        z = sol.sol(tt)
        ax.plot(z[0], z[1]); ax.plot(r0, 0.0, "ko", mfc="none")
    ax.set_aspect("equal"); ax.set_xlabel("$z_1$ (dimensionless)"); ax.set_ylabel("$z_2$ (dimensionless)")
    ax.set_title(r"Linear centre (2.17)-(2.18), $\beta$ = 1")
    save_as(fig, paths)


def fig_2_2(paths):
    fig, ax = plt.subplots(figsize=(5, 5))
    for z0 in ((0.1, 0.0), (3.0, 3.0), (-3.0, -2.0)):
        sol = solve_ivp(lambda _t, z: [z[1], -z[0] + (1 - z[0]**2) * z[1]], (0, 30), z0, rtol=1e-10, atol=1e-12,
                        max_step=0.02)
        ax.plot(sol.y[0], sol.y[1], lw=0.9); ax.plot(*z0, "ko", mfc="none")
    ax.set_xlabel("$x_1$ (dimensionless)"); ax.set_ylabel("$x_2$ (dimensionless)"); ax.set_title("Van der Pol (2.19): a stable limit cycle")
    save_as(fig, paths)


def _positions(p, X, K, stance_x):
    """Global positions (slope frame rotated so gravity is vertical) of the feet and the hip."""
    a, b = p[2], p[3]
    l = a + b
    foot = stance_x[K]
    hip = foot + l * np.c_[-np.sin(X[:, 0]), np.cos(X[:, 0])]
    swing = hip + l * np.c_[np.sin(X[:, 1]), -np.cos(X[:, 1])]
    return foot, hip, swing


def _stance_feet(p, x0, n_steps):
    """x, y of each step's stance foot on the slope."""
    B = Biped(*p)
    l = p[2] + p[3]
    feet = [np.zeros(2)]
    x = np.asarray(x0, float)
    for _ in range(n_steps):
        r = B.step(x)
        if not r.ok:
            break
        q1, q2 = r.x_minus[:2]
        feet.append(feet[-1] + l * np.array([np.sin(q2) - np.sin(q1), np.cos(q1) - np.cos(q2)]))
        x = r.x_plus
    return np.array(feet)


def fig_4_1(p, x0, paths, n_frames=9):
    B = Biped(*p)
    r = B.step(x0, dense=True, max_step=1e-3)
    fig, ax = plt.subplots(figsize=(9, 4))
    l = p[2] + p[3]
    psi = p[-1]
    idx = np.linspace(0, len(r.t) - 1, n_frames).astype(int)
    for j, i in enumerate(idx):
        q1, q2 = r.x[i, :2]
        dx = 0.35 * j  # stroboscopic: shift each frame along the slope
        base = np.array([dx * np.cos(psi), -dx * np.sin(psi)])
        hip = base + l * np.array([-np.sin(q1), np.cos(q1)])
        sw = hip + l * np.array([np.sin(q2), -np.cos(q2)])
        ax.plot([base[0], hip[0]], [base[1], hip[1]], color=STANCE, lw=2)
        ax.plot([hip[0], sw[0]], [hip[1], sw[1]], color=SWING, lw=2)
        ax.plot(*hip, "ko", ms=5)
        ax.text(hip[0], hip[1] + 0.06, f"{math.degrees(q1):.0f}/{math.degrees(q2):.0f}", ha="center", fontsize=7)
    xs = np.array([-1.0, 0.35 * n_frames + 0.8])
    ax.plot(xs, -xs * np.tan(psi), "k-", lw=1)
    ax.plot([], [], color=STANCE, lw=2, label="stance leg"); ax.plot([], [], color=SWING, lw=2, label="swing leg")
    ax.plot([], [], "ko", ms=5, label="hip"); ax.plot([], [], "k-", lw=1, label=rf"slope, $\psi$ = {math.degrees(psi):g} deg")
    ax.set_aspect("equal")
    ax.set_ylim(top=l + 0.25)  # room above the hips for their angle labels, inside the axes
    ax.set_title("One step of the stable gait at 3 deg, frames shifted 0.35 m along the slope\n"
                 "(labels: $q_1/q_2$ in deg)")
    ax.set_xlabel("$x$ (m)"); ax.set_ylabel("$y$ (m)")
    legend(ax, fontsize=8)
    save_as(fig, paths)


def animation(p, x0, n_steps, path, fps=12):
    """The walker as a GIF: 960 x 300 px, 11-14 pt text, 12 frames/s (readable, and a small file).

    Pillow writes no timestamps and the frames are drawn deterministically, so the
    same inputs give the same bytes.
    """
    from matplotlib.animation import PillowWriter
    t, X, K, _, _ = walk_dense(p, x0, n_steps, max_step=0.01)
    feet = _stance_feet(p, x0, n_steps)
    foot, hip, swing = _positions(p, X, K, feet)
    grid = np.arange(0, t[-1], 1.0 / fps)
    ii = np.searchsorted(t, grid)
    psi = p[-1]
    dpi = 120
    fig, ax = plt.subplots(figsize=(960 / dpi, 300 / dpi), dpi=dpi, layout="constrained")
    xs = np.array([-1.0, feet[-1][0] + 1.5])
    ax.plot(xs, -xs * np.tan(psi), "k-", lw=1.5)
    st, = ax.plot([], [], color=STANCE, lw=4, label="stance leg")
    sw, = ax.plot([], [], color=SWING, lw=4, label="swing leg")
    hp, = ax.plot([], [], "ko", ms=9)
    txt = ax.text(0.01, 0.04, "", transform=ax.transAxes, fontsize=13)
    ax.set_aspect("equal"); ax.set_xlim(xs[0], xs[1]); ax.set_ylim(-xs[1] * np.tan(psi) - 0.1, 1.2)
    ax.set_title(rf"Passive compass-gait walker, stable gait on a {math.degrees(psi):g} deg slope", fontsize=14)
    ax.set_xlabel("$x$ (m)", fontsize=12); ax.set_ylabel("$y$ (m)", fontsize=12)
    ax.tick_params(labelsize=11)
    ax.legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=11)  # beside the axes: the walker crosses them all
    writer = PillowWriter(fps=fps)
    with atomic_path(path) as tmp, writer.saving(fig, str(tmp), dpi=dpi):
        for i in ii:
            st.set_data([foot[i, 0], hip[i, 0]], [foot[i, 1], hip[i, 1]])
            sw.set_data([hip[i, 0], swing[i, 0]], [hip[i, 1], swing[i, 1]])
            hp.set_data([hip[i, 0]], [hip[i, 1]])
            txt.set_text(f"t = {t[i]:.2f} s, step {K[i] + 1}")
            writer.grab_frame()
    plt.close(fig)


#: figure -> the analysis stages it draws (results/biped/<stage>.json); a literal, read by the
#: Snakefile without importing this module (see workflow/rules/common.smk)
FIGURES = {"fig2_1": [], "fig2_2": [], "fig4_1": ["gaits"], "fig7_1": ["stability"], "fig7_2": ["gaits"],
           "fig7_3": ["gaits"], "fig7_4": ["runs"], "fig7_5": ["gaits"], "fig7_6": ["gaits"], "fig7_7": ["runs"],
           "fig7_8": ["stability"], "fig7_9": ["gaits"], "fig7_10": ["runs"], "fig7_11": ["gaits"],
           "fig7_12": ["runs"], "fig7_13": ["gaits"], "fig7_14": ["gaits"], "fig7_15": ["stability", "runs"]}
#: the walker animation (a GIF, not PNG and SVG)
ANIMATION = {"animation": ["gaits"]}


def _start_states(cfg, res):
    """The walks' initial states: each gait, and the stable gaits plus the perturbation (7.7)."""
    g = res["gaits"]
    eps = np.array(cfg["perturbation"])
    xs = [g["stable"][k] for k in "aebf"]
    return dict(xs=xs, xu=[g["unstable"][k] for k in "aebf"], xp=np.array(xs) + eps,
                x5=np.array([g["psi5_symmetric"][k] for k in "aebf"]) + eps)


def _mult(st, k):
    return [(r"$\Xi$, transverse linearization (a)", st[k]["multipliers"]["xi"]),
            ("return-map Jacobian, variational (b)", st[k]["multipliers"]["variational"]),
            ("return-map Jacobian, finite differences (b)", st[k]["multipliers"]["fd"])]


#: the walk and step-period figures, as data (figures.yaml beside this file)
RECIPES = yaml.safe_load((Path(__file__).with_name("figures.yaml")).read_text())


def _walk_figure(name: str, cfg: dict, x: dict, paths) -> None:
    r = RECIPES["walks"][name]
    steps = cfg["simulation"]["steps"] if r["steps"] == "steps" else int(r["steps"])
    draw = {"time": fig_time, "phase": fig_phase}[r["drawing"]]
    draw(params(cfg, cfg["slopes_deg"][r["slope"]]), x[r["start"]], steps, r["title"], paths)


def _period_figure(name: str, cfg: dict, res: dict, paths) -> None:
    r = RECIPES["periods"][name]
    fixed = res.get("convergence", {}).get("T_star") if r["fixed_point"] else None
    sim = cfg["simulation"]
    tol = sim["rtol"] * fixed + sim["atol"] if fixed is not None else None
    fig_periods(res["runs"][r["run"]]["T"], fixed, r["title"], paths, tolerance=tol)


def make(name: str, cfg: dict, res: dict, paths, claims: dict | None = None) -> None:
    """Figure ``name`` from ``res``, the merged results of the stages :data:`FIGURES` names for it.

    ``claims`` (claims/biped.yaml, loaded) is read only by the figures of
    :data:`PRINTED_EIGENVALUES`, which draw the thesis' values as a labelled comparison.
    """
    printed = printed_eigenvalues(claims, name) if claims is not None and name in PRINTED_EIGENVALUES else None
    x = _start_states(cfg, res) if "gaits" in res else {}
    st = res.get("stability")
    if name in RECIPES["walks"]:
        _walk_figure(name, cfg, x, paths)
    elif name in RECIPES["periods"]:
        _period_figure(name, cfg, res, paths)
    elif name == "fig2_1":
        fig_2_1(paths)
    elif name == "fig2_2":
        fig_2_2(paths)
    elif name == "fig4_1":
        fig_4_1(params(cfg, cfg["slopes_deg"]["stable"]), x["xs"], paths)
    elif name in ("fig7_1", "fig7_8"):
        which = "stable" if name == "fig7_1" else "unstable"
        fig_multipliers(_mult(st, which), f"Multipliers, {which} gait at 3 deg", paths, printed)
    elif name == "fig7_13":
        steps = cfg["simulation"]["steps_bifurcation"]
        fig_phase(params(cfg, cfg["slopes_deg"]["bifurcation"]), x["x5"], steps,
                  "Phase portrait at 5 deg (last 8 steps)", paths, transient=steps - 8)
    elif name == "fig7_15":
        entries = [(r"symmetric gait, $\Xi$ (a)", st["psi5_symmetric"]["multipliers"]["xi"]),
                   ("symmetric gait, variational (b)", st["psi5_symmetric"]["multipliers"]["variational"])]
        if res.get("psi5_asymmetric"):
            entries.append((f"asymmetric period-{res['psi5_asymmetric']['period']} gait, $P^{res['psi5_asymmetric']['period']}$",
                            res["psi5_asymmetric"]["multipliers"]))
        fig_multipliers(entries, "Multipliers at 5 deg", paths, printed)
    elif name == "animation":
        animation(params(cfg, cfg["slopes_deg"]["stable"]), x["xs"], 8, paths[0])
    else:
        raise ValueError(f"figure {name!r} is not one of {[*FIGURES, *ANIMATION]}")
