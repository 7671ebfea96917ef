"""The hopper's four basins, one panel per gait (``python -m gaitlab.hopper.robustness_figures``).

    python -m gaitlab.hopper.robustness_figures --summary results/robustness/hopper_summary.json \
        --basin results/robustness/hopper_basin.json --out figures/robustness/hopper_basin

Each panel is the slice of the lift-off section through one gait's fixed point (the cross),
coloured by class as the biped's basin figure is (converges, other, falls, stalls), with the
boundary of the converging set drawn and its area and smallest radius (in fractions of the
section's scales) in the title.  Drawn from the saved sweep only.
"""
from __future__ import annotations

import argparse
import sys

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import ListedColormap
from matplotlib.patches import Patch

from ..core.basin import CLASSES, grid
from ..biped.robustness_figures import BASIN_COLORS
from ..core.io import read_json
from ..core.plotting import save
from .figures import TITLE
from .gaits import GAITS

#: mathtext axis labels of the section coordinates, with their units
LABEL = {"th1": r"$\Delta\theta_1$ (rad)", "dth1": r"$\Delta\dot\theta_1$ (rad/s)",
         "th2": r"$\Delta\theta_2$ (rad)", "dd": r"$\Delta\dot d$ (m/s)"}


def panel(ax, gait: str, summ: dict, rows: list[dict]) -> None:
    spec = {"plane": summ["plane"], "half_width": summ["half_width"][gait], "n": summ["n"]}
    u, v = grid(spec)
    code = np.zeros((len(u), len(v)))
    for r in rows:
        if r["gait"] == gait:
            code[r["i"], r["j"]] = CLASSES.index(r["cls"])
    ax.pcolormesh(u, v, code.T, shading="nearest", cmap=ListedColormap(BASIN_COLORS), vmin=-0.5, vmax=3.5)
    if (code == 0).any() and (code != 0).any():
        ax.contour(u, v, (code.T == 0).astype(float), levels=[0.5], colors="k", linewidths=0.8)
    ax.plot([0], [0], "k+", ms=8)
    g = summ["gaits"][gait]
    radius = (f"{g['scaled_smallest_radius']:.3f}" if g["boundary_in_slice"] else "beyond the slice")
    ax.set_title(f"{gait} ({TITLE[gait]}), $\\rho(J)$ = {g['rho']:.3f}\n"
                 f"area {'>= ' if g['converges_on_edge'] else ''}{g['scaled_area']:.4f}, smallest radius {radius} (scaled)",
                 fontsize=8)
    ax.set_xlabel(LABEL[summ["plane"][0]])
    ax.set_ylabel(LABEL[summ["plane"][1]])


def figure(summ: dict, rows: list[dict]):
    fig, axes = plt.subplots(2, 2, figsize=(9, 7.5))
    for ax, gait in zip(axes.flat, GAITS):
        panel(ax, gait, summ, rows)
    fig.legend([Patch(color=c) for c in BASIN_COLORS], list(CLASSES), loc="lower center", ncol=4, fontsize=8,
               title=f"after at most {summ['max_hops']} hops (black: the basin's boundary; +: the fixed point)",
               title_fontsize=8)
    fig.suptitle("Hopper: basins of the four gaits on a slice of the lift-off section (full closed-loop model)",
                 fontsize=10)
    fig.tight_layout(rect=(0, 0.07, 1, 1))
    return fig


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m gaitlab.hopper.robustness_figures", description=__doc__.splitlines()[0])
    ap.add_argument("--summary", required=True)
    ap.add_argument("--basin", required=True)
    ap.add_argument("--out", required=True, help="output stem: <out>.png and <out>.svg")
    a = ap.parse_args(argv)
    save(figure(read_json(a.summary), read_json(a.basin)), a.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
