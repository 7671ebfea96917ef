"""Figures of the robustness sweeps (``python -m gaitlab.biped.robustness_figures --dir D --out F``).

bifurcation: step period against slope, the continued period-1, -2, -4, -8 orbits
(stable solid, unstable dashed) with the located flips, the brute-force attractor
diagram on top; chart: the period-1 gait's existence and stability over mH/m and
b/a; basin: the classified slice with the basin's boundary; push: the largest
surviving hip impulses and slope steps against slope.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np
from matplotlib.colors import ListedColormap

from ..core.io import read_json
from ..core.plotting import legend, plt, save
from ..core.basin import CLASSES, grid

#: colours of the basin classes converges, other, falls, stalls
BASIN_COLORS = ["tab:blue", "tab:orange", "lightgray", "tab:red"]


def bifurcation(d: Path, ax) -> None:
    att = read_json(d / "attractor.json")
    pts = [(r["psi_deg"], T) for r in att for T in r["T"]]
    if pts:
        x, y = np.array(pts).T
        ax.plot(x, y, ".", ms=1, color="0.3", alpha=0.6, label="brute force (steady step periods)")
    casc = read_json(d / "cascade.json")
    colors = {1: "C0", 2: "C1", 4: "C2", 8: "C3"}
    for br in casc["branches"]:
        rows = br["rows"]
        n = br["period"]
        for k in range(n):
            psi = np.array([r["psi_deg"] for r in rows])
            T = np.array([r["T"][k] for r in rows])
            st = np.array([r["stable"] for r in rows])
            for mask, ls in ((st, "-"), (~st, "--")):
                if mask.any():
                    ax.plot(np.where(mask, psi, np.nan), np.where(mask, T, np.nan), ls, color=colors[n], lw=1,
                            label=f"period {n}{'' if ls == '-' else ' (unstable)'}" if k == 0 and not br.get("beyond_flip") and not br.get("below_start") else None)
    for f in casc["flips"]:
        ax.plot([f["psi_deg"]] * len(f["T"]), f["T"], "o", mfc="none", color=colors[f["period"]], ms=5,
                label=f"flip of period {f['period']}: {f['psi_deg']:.6f} deg")
    ax.set_xlabel(r"slope $\psi$ (deg)")
    ax.set_ylabel("step period $T$ (s)")
    legend(ax, fontsize=7)


def chart(d: Path, ax) -> None:
    rows = read_json(d / "chart.json")
    mu = sorted({r["mass_ratio"] for r in rows})
    be = sorted({r["length_ratio"] for r in rows})
    code = np.zeros((len(be), len(mu)))
    for r in rows:
        v = 0 if not r["period1"] else (2 if r["max_modulus"] < 1 else 1)
        code[be.index(r["length_ratio"]), mu.index(r["mass_ratio"])] = v
    ax.pcolormesh(mu, be, code, shading="nearest", cmap=plt.get_cmap("viridis", 3), vmin=-0.5, vmax=2.5)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("mass ratio $m_H/m$ (1)")
    ax.set_ylabel("length ratio $b/a$ (1)")
    ax.set_title("period-1 gait: none (dark) / unstable / stable (light)", fontsize=8)


#: the biped's state coordinates (x = (q1, q2, dq1, dq2)) in mathtext, with units
_COORDINATES = {"q1": "$q_1$ (rad)", "q2": "$q_2$ (rad)", "dq1": r"$\dot q_1$ (rad/s)", "dq2": r"$\dot q_2$ (rad/s)"}


def _coordinate(name: str) -> str:
    return _COORDINATES.get(name, name)


def basin_fig(d: Path, spec: dict, ax) -> None:
    rows = read_json(d / "basin.json")
    u, v = grid(spec)
    code = np.zeros((len(u), len(v)))
    for r in rows:
        code[r["i"], r["j"]] = CLASSES.index(r["cls"])
    ax.pcolormesh(u, v, code.T, shading="nearest", cmap=ListedColormap(BASIN_COLORS), vmin=-0.5, vmax=3.5)
    ax.contour(u, v, (code.T == 0).astype(float), levels=[0.5], colors="k", linewidths=0.8)
    ax.set_xlabel(f"offset of {_coordinate(spec['plane'][0])} from the fixed point")
    ax.set_ylabel(f"offset of {_coordinate(spec['plane'][1])} from the fixed point")
    ax.set_title(", ".join(f"{c} ({col})" for c, col in zip(CLASSES, BASIN_COLORS)) + "; black: the basin's boundary",
                 fontsize=8)


def push_fig(d: Path, ax) -> None:
    for name, key, unit in (("push", "largest", "N s"), ("slope_step", "largest", "deg")):
        rows = read_json(d / f"{name}.json")
        for sgn, ls in ((1, "-"), (-1, "--")):
            rr = [r for r in rows if r["sign"] == sgn]
            lab = {("push", 1): "forward push", ("push", -1): "backward push",
                   ("slope_step", 1): "slope step steeper", ("slope_step", -1): "slope step shallower"}[(name, sgn)]
            ax.plot([r["psi_deg"] for r in rr], [np.nan if r[key] is None else r[key] for r in rr], ls, marker="o", ms=3,
                    label=f"{lab} ({unit})", color="C0" if name == "push" else "C1")
    ax.set_xlabel(r"slope $\psi$ (deg)")
    ax.set_ylabel("largest surviving magnitude (N s or deg)")
    legend(ax, fontsize=7)


def rod_fig(d: Path, spec: dict, ax) -> None:
    rows = read_json(d / "rod_survival.json")
    n = int(spec["n"])
    u = np.linspace(-spec["half_width"][0], spec["half_width"][0], n)
    v = np.linspace(-spec["half_width"][1], spec["half_width"][1], n)
    S = np.zeros((n, n))
    for r in rows:
        S[r["i"], r["j"]] = r["survived"]
    m = ax.pcolormesh(u, v, S.T, shading="nearest", cmap="magma", vmin=0, vmax=int(spec["n_collisions"]))
    plt.colorbar(m, ax=ax, label="collisions survived (count)")
    ax.set_xlabel(r"$\delta\theta^+$ from the fixed point (rad)")
    ax.set_ylabel(r"$\delta\dot\theta^+$ from the fixed point (rad/s)")


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m gaitlab.biped.robustness_figures")
    ap.add_argument("--dir", required=True)
    ap.add_argument("--out", required=True)
    a = ap.parse_args(argv)
    d, out = Path(a.dir), Path(a.out)
    summ = read_json(d / "summary.json")
    spec, rod_spec = summ["basin_spec"], summ["rod_survival_spec"]
    for name, draw in (("bifurcation", lambda ax: bifurcation(d, ax)), ("chart", lambda ax: chart(d, ax)),
                       ("basin", lambda ax: basin_fig(d, spec, ax)), ("push", lambda ax: push_fig(d, ax)),
                       ("rod_survival", lambda ax: rod_fig(d, rod_spec, ax))):
        fig, ax = plt.subplots(figsize=(7, 4.5))
        draw(ax)
        save(fig, out / name)
        plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
