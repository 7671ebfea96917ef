"""The biped's robustness sweeps: their points, one shard, the merge, the cascade, the summary.

    python -m gaitlab.biped.robustness shard attractor --config config/robustness.yaml \
        --schema workflow/schemas/robustness.schema.yaml --shard 0 --of 4 --out s0.json
    python -m gaitlab.biped.robustness merge --out attractor.json s0.json s1.json ...
    python -m gaitlab.biped.robustness cascade --config ... --schema ... --out cascade.json
    python -m gaitlab.biped.robustness summary --config ... --schema ... --dir results/robustness

Each sweep is a list of independent points (:data:`TASKS`): the attractor diagram
(slopes), the existence/stability chart (mH/m x b/a), the basin slice (i, j), the
largest push and slope step (slope x direction).
"""
from __future__ import annotations

import argparse
import math
import sys
from functools import cache
from pathlib import Path

import numpy as np

from ..core.basin import summary as slice_summary
from ..core.config import ConfigError, load
from ..core.io import read_json, write_json
from ..core.sweep import merge_files, run_shard
from . import basin as biped_basin, bifurcation, push


def _axis(spec: dict) -> np.ndarray:
    if spec.get("log", False):
        return np.geomspace(spec["min"], spec["max"], int(spec["n"]))
    return np.linspace(spec["min"], spec["max"], int(spec["n"]))


@cache
def _basin_fixed_point(psi_deg: float) -> tuple[float, ...]:
    return tuple(biped_basin.fixed_point(psi_deg))


def _attractor(c):
    a = c["attractor"]
    pts = [float(v) for v in np.linspace(a["psi_deg_min"], a["psi_deg_max"], int(a["n"]))]
    return pts, lambda psi: bifurcation.attractor_point(psi, int(a["n_transient"]), int(a["n_keep"]), float(a["tol"]))


def _chart(c):
    s = c["chart"]
    pts = [(float(mu), float(be)) for mu in _axis(s["mass_ratio"]) for be in _axis(s["length_ratio"])]
    return pts, lambda pt: bifurcation.chart_point(pt[0], pt[1], float(s["psi_deg"]), int(s["n_steps"]),
                                                   float(s["tol"]), float(s["m"]), float(s["leg"]))


def _basin(c):
    s = c["basin"]
    n = int(s["n"])
    pts = [(i, j) for i in range(n) for j in range(n)]
    return pts, lambda ij: biped_basin.point(s, ij[0], ij[1], _basin_fixed_point(float(s["psi_deg"])))


def _push(c):
    s = c["push"]
    pts = [(float(psi), sgn) for psi in s["psi_deg"] for sgn in (1, -1)]
    return pts, lambda pt: push.push_point(pt[0], pt[1], s)


def _slope_step(c):
    s = c["push"]
    pts = [(float(psi), sgn) for psi in s["psi_deg"] for sgn in (1, -1)]
    return pts, lambda pt: push.slope_step_point(pt[0], pt[1], s)


REPO = Path(__file__).resolve().parents[3]


@cache
def _rod_params(path: str) -> dict:
    from ..rod import survival
    p = Path(path)
    return survival.running_bar(p if p.is_absolute() else REPO / p)


def _rod_survival(c):
    from ..rod import survival
    s = c["rod_survival"]
    n = int(s["n"])
    u = np.linspace(-s["half_width"][0], s["half_width"][0], n)
    v = np.linspace(-s["half_width"][1], s["half_width"][1], n)
    pts = [(i, j) for i in range(n) for j in range(n)]
    return pts, lambda ij: {"i": ij[0], "j": ij[1], "survived": survival.survived(
        _rod_params(s["rod_config"]), (u[ij[0]], v[ij[1]]), int(s["n_collisions"]), float(s["upright_limit_deg"]))}


#: sweep name -> config -> (points, evaluate(point) -> row)
TASKS = {"attractor": _attractor, "chart": _chart, "basin": _basin, "push": _push, "slope_step": _slope_step,
         "rod_survival": _rod_survival}


def load_config(config: str, schema: str) -> dict:
    return load(config, schema, "robustness")


def shard(cfg: dict, task: str, i: int, n: int) -> dict:
    if task not in TASKS:
        raise ValueError(f"unknown sweep {task!r}; valid sweeps: {list(TASKS)}")
    points, evaluate = TASKS[task](cfg)
    return run_shard(points, evaluate, i, n)


def summary(cfg: dict, d: Path) -> dict:
    """Headline numbers of every sweep, each with its method; the inputs of the claims' verdicts."""
    casc = read_json(d / "cascade.json")
    att = read_json(d / "attractor.json")
    flips = [{"period": f["period"], "psi_deg": f["psi_deg"], "width_deg": f["width_deg"], "verified": f["verified"]}
             for f in casc["flips"]]
    b = slice_summary(cfg["basin"], read_json(d / "basin.json"))
    pushes = read_json(d / "push.json")
    steps = read_json(d / "slope_step.json")
    chart = read_json(d / "chart.json")
    stable_p1 = [r for r in chart if r["period1"] and r["max_modulus"] < 1]
    from ..rod import survival
    return {
        "rod_survival": survival.summary(cfg["rod_survival"], read_json(d / "rod_survival.json")),
        "flips": flips, "feigenbaum_ratios": casc["feigenbaum_ratios"],
        "flip_method": "bisection on lambda_min(psi) + 1 of the period-n orbit (Newton at each trial slope, "
                    "multipliers by Richardson-extrapolated central differences of the compiled return map)",
        "fall": bifurcation.fall_slope(att),
        "fall_method": "brute-force attractor diagram: the grid slope after the last slope at which the run "
                    f"(period-1 orbit + {bifurcation.KICK:g}, {cfg['attractor']['n_transient']} + "
                    f"{cfg['attractor']['n_keep']} steps) still walks",
        "attractor_periods": {str(k): sum(1 for r in att if r["period"] == k) for k in sorted({r["period"] for r in att})},
        "basin": b,
        "basin_spec": cfg["basin"],
        "rod_survival_spec": cfg["rod_survival"],
        "push_forward": {str(r["psi_deg"]): r["largest"] for r in pushes if r["sign"] > 0},
        "push_backward": {str(r["psi_deg"]): r["largest"] for r in pushes if r["sign"] < 0},
        "slope_step_down": {str(r["psi_deg"]): r["largest"] for r in steps if r["sign"] > 0},
        "slope_step_up": {str(r["psi_deg"]): r["largest"] for r in steps if r["sign"] < 0},
        "chart": {"points": len(chart), "stable_period1": len(stable_p1),
                   "period1_found": sum(1 for r in chart if r["period1"]),
                   "walking": sum(1 for r in chart if r["outcome"] == "walking")},
    }


def claims_values(cfg: dict, s: dict, d: Path) -> dict:
    """Our values for claims/robustness.yaml, each with how it was obtained."""
    att = read_json(d / "attractor.json")
    flips = s["flips"]
    out: dict = {}
    if flips:
        f1 = flips[0]
        out["robustness.flip_onset_deg"] = {
            "value": f1["psi_deg"], "how": f"first flip of the period-1 orbit, {s['flip_method']}; bracket "
                                     f"{f1['width_deg']:.1e} deg, verified: {f1['verified']}"}
    else:
        out["robustness.flip_onset_deg"] = {"not_reproducible": "no flip found on the continued range"}
    near5 = min(att, key=lambda r: abs(r["psi_deg"] - 5.0))
    out["robustness.period4_at_5deg"] = {
        "value": near5["period"], "how": f"brute-force attractor diagram at the grid slope {near5['psi_deg']:.4f} deg "
                                   f"(steady period of {cfg['attractor']['n_keep']} steps after "
                                   f"{cfg['attractor']['n_transient']}); the flips bracket it: "
                                   + ", ".join(f"period {f['period']} at {f['psi_deg']:.6f}" for f in flips)}
    last_flip = flips[-1]["psi_deg"] if flips else math.inf
    chaotic = [r["psi_deg"] for r in att if r["outcome"] == "walking" and r["period"] == 0 and r["psi_deg"] > last_flip]
    out["robustness.cascade_then_chaos"] = {
        "value": bool(len(flips) >= 3 and chaotic),
        "how": f"flips of periods {[f['period'] for f in flips]} at increasing slopes (Feigenbaum ratios "
            f"{', '.join(f'{r:.3f}' for r in s['feigenbaum_ratios'])}, delta = 4.669); {len(chaotic)} grid slopes "
            f"beyond the last flip walk without a period <= 64 "
            + (f"(from {min(chaotic):.3f} deg); the walker falls from {s['fall']['psi_deg']} deg" if chaotic else "")}
    up, down = s["slope_step_up"], s["slope_step_down"]
    k = str(float(cfg["basin"]["psi_deg"]))
    ok_slope = bool(up.get(k) and down.get(k) and up[k] > 0 and down[k] > 0)
    out["robustness.survives_small_slope_changes"] = {
        "value": ok_slope, "how": f"at {k} deg the gait survives every single step change of the slope up to "
                            f"{down.get(k)} deg steeper and {up.get(k)} deg shallower (50 further steps)"}
    fw, bw = s["push_forward"], s["push_backward"]
    out["robustness.survives_small_impulses"] = {
        "value": bool(fw.get(k) and bw.get(k)),
        "how": f"at {k} deg: every horizontal hip impulse just after a heel strike up to {fw.get(k)} N s forward and "
            f"{bw.get(k)} N s backward survives 50 steps"}
    b = s["basin"]
    out["robustness.region_of_attraction"] = {
        "value": b["counts"]["converges"] > 1,
        "how": f"slice {cfg['basin']['plane']} through the fixed point, {cfg['basin']['n']}^2 starts, <= "
            f"{cfg['basin']['max_steps']} steps: {b['counts']['converges']} converge, area {b['area']:.4f} "
            f"(rad/s)^2, smallest distance to a non-converging start {b['smallest_radius']:.4f} rad/s"}
    return out


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m gaitlab.biped.robustness", description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    for name in ("shard", "cascade", "summary"):
        s = sub.add_parser(name)
        s.add_argument("--config", required=True)
        s.add_argument("--schema", required=True)
        if name == "shard":
            s.add_argument("task")
            s.add_argument("--shard", type=int, required=True)
            s.add_argument("--of", type=int, required=True)
        s.add_argument("--out" if name != "summary" else "--dir", required=True)
    m = sub.add_parser("merge")
    m.add_argument("--out", required=True)
    m.add_argument("inputs", nargs="+")
    a = ap.parse_args(argv)
    try:
        if a.cmd == "merge":
            merge_files(a.inputs, a.out)
            return 0
        cfg = load_config(a.config, a.schema)
        if a.cmd == "shard":
            if a.task not in TASKS:
                raise ValueError(f"unknown sweep {a.task!r}; valid sweeps: {list(TASKS)}")
            if not 0 <= a.shard < a.of:
                raise ValueError(f"--shard {a.shard}: must be in [0, {a.of - 1}] for --of {a.of}")
            write_json(a.out, shard(cfg, a.task, a.shard, a.of))
        elif a.cmd == "cascade":
            write_json(a.out, bifurcation.cascade(cfg))
        else:
            d = Path(a.dir)
            s = summary(cfg, d)
            write_json(d / "claims_values.json", claims_values(cfg, s, d))
            write_json(d / "summary.json", s)
    except (ConfigError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
