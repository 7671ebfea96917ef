"""Command line of the rod's pipeline: one sub-command per artefact.

    python -m gaitlab.rod <target> --config config/rod.yaml --schema workflow/schemas/rod.schema.yaml --out PREFIX

Targets: fixed_point, fig2, fig4, fig6, fig7, fig8, fig9, claims (needs --results DIR).
"""
from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np

from ..core import claims as core_claims
from ..core.cli import model_parser, parse
from ..core.io import markdown_table, read_json, write_json, write_text
from . import analysis as an
from . import claims as rod_claims
from . import figures

TARGETS = ("fixed_point", "fig2", "fig4", "fig6", "fig7", "fig8", "fig9", "claims")


def _fixed_point(cfg, out):
    params = an.bar_params(cfg, "running_bar")
    res = an.fixed_point_analysis(params)
    write_json(out.with_suffix(".json"), dict(res, params=params))
    rows = [[name, cf, nw, nw - cf] for name, cf, nw in zip(("theta+ [rad]", "dtheta+ [rad/s]", "Ldot+ [m/s]"),
                                                           res["closed_form"], res["newton"])]
    text = "## Rod fixed point, running bar at {:.1f} deg, e = {}\n\n".format(math.degrees(params["gamma"]), params["e"])
    text += markdown_table(["state", "closed form (19)-(21)", "Newton, simulated map", "difference"], rows)
    text += "\nJ_f (finite differences of the simulated map):\n\n" + markdown_table(["", "theta", "dtheta", "Ldot"], [
        [lab, *row] for lab, row in zip(("theta", "dtheta", "Ldot"), res["J_fd"])])
    text += "\n|lambda| = " + ", ".join(f"{abs(v):.6g}" for v in res["eigenvalues"])
    text += f"; max |J_fd - J_symbolic| = {np.max(np.abs(res['J_fd'] - res['J_sym'])):.2e}\n"
    text += "\nSimplified 2x2 Jacobian (29): |lambda| = " + ", ".join(f"{abs(v):.6g}" for v in res["eigenvalues_2x2"]) + "\n"
    write_text(out.with_suffix(".md"), text)


def main(argv=None) -> int:
    ap = model_parser("rod", __doc__, TARGETS)
    ap.add_argument("--data", help="JSON file for a figure's data (figN targets)")
    ap.add_argument("--claims", help="claims/rod.yaml (claims, fig7)")
    ap.add_argument("--results", help="results/rod (claims)")
    args, cfg = parse(ap, "rod", TARGETS, argv)
    out = Path(args.out)
    t = args.target
    if t.startswith("fig") and t != "fig2" and not args.data:
        ap.error(f"target {t} needs --data")
    if t == "fixed_point":
        _fixed_point(cfg, out)
    elif t == "fig2":
        figures.fig2(cfg, out)
    elif t == "fig4":
        _, data = figures.fig4(cfg, out)
        c = cfg["fig4"]
        sens = figures.fig4_sensitivity(cfg)
        write_json(args.data, dict(
            data, hmax_peak_deg=rod_claims.hmax_peak_deg(data),
            s_opposite_peak_deg=math.degrees(data["theta_minus"][int(np.nanargmax(data["S_opposite"]))]),
            sensitivity=sens, vertical_speed=c["vertical_speed"], spin=c["spin"]))
        write_text(Path(args.data).with_suffix(".md"),
                   "## Fig. 4: theta- of the H_max peak against the two unpublished inputs\n\n"
                   + markdown_table(["vertical speed before [m/s]", "spin before [rad/s]", "H_max peak at theta- [deg]"],
                                    [list(row) for row in sens]))
    elif t == "fig6":
        _, survived, postures, tr = figures.fig6(cfg, out)
        write_json(args.data, dict(survived=survived, postures=postures, status=tr.status,
                                                  perturbation=cfg["fig6"]["perturbation_theta"],
                                                  events=[(e.name, e.t) for e in tr.events]))
    elif t == "fig7":
        overlay = core_claims.claim(core_claims.load(args.claims), "rod.experiment_point") if args.claims else None
        _, data = figures.fig7(cfg, out, overlay)
        write_json(args.data, data)
    elif t == "fig8":
        _, data = figures.fig8(cfg, out)
        write_json(args.data, data)
    elif t == "fig9":
        _, res = figures.fig9(cfg, out)
        write_json(args.data, res)
    elif t == "claims":
        res = Path(args.results)
        figs = {k: read_json(res / f"{k}.json") for k in ("fixed_point", "fig4", "fig6", "fig7", "fig8", "fig9")}
        values = rod_claims.claims_values(core_claims.load(args.claims), an.bar_params(cfg, "running_bar"),
                                          figs["fixed_point"], figs["fig4"], figs["fig6"], figs["fig7"], figs["fig8"],
                                          figs["fig9"])
        write_json(out, values)
    return 0


if __name__ == "__main__":
    sys.exit(main())
