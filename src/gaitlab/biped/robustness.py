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
import sys
from functools import lru_cache
from pathlib import Path

import numpy as np

from ..core.config import ConfigError, load
from ..core.io import read_json, write_json
from ..core.sweep import merge_files, run_shard
from . import basin, bifurcation, push


def _axis(spec: dict) -> np.ndarray:
    if spec.get("log", False):
        return np.geomspace(spec["min"], spec["max"], int(spec["n"]))
    return np.linspace(spec["min"], spec["max"], int(spec["n"]))


@lru_cache(maxsize=None)
def _basin_fixed_point(psi_deg: float) -> tuple[float, ...]:
    return tuple(basin.fixed_point(psi_deg))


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
    return pts, lambda ij: basin.point(s, ij[0], ij[1], _basin_fixed_point(float(s["psi_deg"])))


def _push(c):
    s = c["push"]
    pts = [(float(psi), sgn) for psi in s["psi_deg"] for sgn in (1, -1)]
    return pts, lambda pt: push.push_point(pt[0], pt[1], s)


def _slope_step(c):
    s = c["push"]
    pts = [(float(psi), sgn) for psi in s["psi_deg"] for sgn in (1, -1)]
    return pts, lambda pt: push.slope_step_point(pt[0], pt[1], s)


#: sweep name -> config -> (points, evaluate(point) -> row)
TASKS = {"attractor": _attractor, "chart": _chart, "basin": _basin, "push": _push, "slope_step": _slope_step}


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
    flips = [dict(period=f["period"], psi_deg=f["psi_deg"], width_deg=f["width_deg"], verified=f["verified"])
             for f in casc["flips"]]
    b = basin.summary(cfg["basin"], read_json(d / "basin.json"))
    pushes = read_json(d / "push.json")
    steps = read_json(d / "slope_step.json")
    chart = read_json(d / "chart.json")
    stable_p1 = [r for r in chart if r["period1"] and r["max_modulus"] < 1]
    return dict(
        flips=flips, feigenbaum_ratios=casc["feigenbaum_ratios"],
        flip_method="bisection on lambda_min(psi) + 1 of the period-n orbit (Newton at each trial slope, "
                    "multipliers by Richardson-extrapolated central differences of the compiled return map)",
        fall=bifurcation.fall_slope(att),
        fall_method="brute-force attractor diagram: the grid slope after the last slope at which the run "
                    f"(period-1 orbit + {bifurcation.KICK:g}, {cfg['attractor']['n_transient']} + "
                    f"{cfg['attractor']['n_keep']} steps) still walks",
        attractor_periods={str(k): sum(1 for r in att if r["period"] == k) for k in sorted({r["period"] for r in att})},
        basin=b,
        basin_spec=cfg["basin"],
        push_forward={str(r["psi_deg"]): r["largest"] for r in pushes if r["sign"] > 0},
        push_backward={str(r["psi_deg"]): r["largest"] for r in pushes if r["sign"] < 0},
        slope_step_down={str(r["psi_deg"]): r["largest"] for r in steps if r["sign"] > 0},
        slope_step_up={str(r["psi_deg"]): r["largest"] for r in steps if r["sign"] < 0},
        chart=dict(points=len(chart), stable_period1=len(stable_p1),
                   period1_found=sum(1 for r in chart if r["period1"]),
                   walking=sum(1 for r in chart if r["outcome"] == "walking")),
    )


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
            write_json(d / "summary.json", summary(cfg, d))
    except (ConfigError, ValueError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
