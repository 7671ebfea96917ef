"""Wall time of the two big robustness sweeps on this machine (printed, never asserted).

    PYTHONPATH=src python benchmarks/robustness.py [--workers 2] [--quick]

* the 1000-slope x 400-step attractor diagram (target <= 60 s wall);
* one 200 x 200 x 50-step basin slice (target <= 60 s wall);
* the hopper's four basin slices, each one 200 x 200 x <= 50-hop basin (the same target, <= 60 s
  wall, per slice), from the hopper pipeline's gait runs (results/hopper/) if
  they exist, else from each gait's fixed point found here (inverse problem of Table 2, then
  Newton on the compiled return map), outside the timing;

each run as ``workers`` shards in parallel processes, exactly as the Snakemake rule
runs them (gaitlab.core.sweep.run_shard), with the load average before and after so
that a busy machine is visible, and the shards' CPU time (process time), which the
load does not inflate: CPU time / workers is the wall time on an idle machine.  ``--quick`` runs a tenth of
each biped sweep and a hundredth of the hopper's (20 x 20 starts per gait), and prints the full size's
extrapolated wall time.
"""
from __future__ import annotations

import argparse
import os
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _config():
    from gaitlab.biped import robustness as biped_robustness
    return biped_robustness.load_config(ROOT / "config" / "robustness.yaml", ROOT / "workflow" / "schemas" / "robustness.schema.yaml")


def _shard(args):
    task, overrides, i, n, gaits = args
    cfg = _config()
    cfg[task].update(overrides)
    t = time.process_time()
    if task == "hopper_basin":
        from gaitlab.hopper import robustness as hopper_robustness
        rows = hopper_robustness.shard(cfg, hopper_robustness.read_gaits(gaits), i, n)["rows"]
    else:
        from gaitlab.biped import robustness as biped_robustness
        rows = biped_robustness.shard(cfg, task, i, n)["rows"]
    return len(rows), time.process_time() - t


def run(task: str, overrides: dict, workers: int, gaits=()) -> tuple[int, float, float]:
    with ProcessPoolExecutor(workers) as ex:
        # warm-up: load the model and the library
        list(ex.map(_shard, [(task, {"n": 2}, 0, 1, gaits)] * workers))
        t = time.perf_counter()
        res = list(ex.map(_shard, [(task, overrides, i, workers, gaits) for i in range(workers)]))
    return sum(r[0] for r in res), time.perf_counter() - t, sum(r[1] for r in res)


def hopper_gaits(tmp: Path) -> list[str]:
    """The four gait runs: the pipeline's, else computed here as the pipeline defines the gaits."""
    from gaitlab.hopper.figures import FIG_OF_GAIT
    saved = [ROOT / "results" / "hopper" / f"{fig}_{g}.json" for g, fig in FIG_OF_GAIT.items()]
    if all(p.is_file() for p in saved):
        return [str(p) for p in saved]
    import numpy as np

    from gaitlab.core.config import load
    from gaitlab.core.io import write_json
    from gaitlab.hopper import analysis as hopper_analysis
    from gaitlab.hopper.poincare import FullHopper
    cfg = load(ROOT / "config" / "hopper.yaml", ROOT / "workflow" / "schemas" / "hopper.schema.yaml", "hopper")
    pl, published = hopper_analysis.plant(cfg), hopper_analysis.published_fixed_points(ROOT / "claims" / "hopper.yaml")
    out = []
    for g in FIG_OF_GAIT:
        Ks, Kf, _, cs = hopper_analysis.published_gait(cfg, g)
        inv = hopper_analysis.inverse_problem(pl, Ks, Kf, cs, published[g])
        params = hopper_analysis.full_params(cfg, Ks, Kf, hopper_analysis.cf_for_offset(Kf, inv["u0"]), cs, inv["dd0"])
        z, J = FullHopper(params, engine="c").fixed_point(hopper_analysis.section_z(inv["lin"]["x"], inv["dy"]))
        out.append(str(tmp / f"{g}.json"))
        write_json(out[-1], {"gait": g, "params": params, "z_star": np.asarray(z), "jacobian": np.asarray(J)})
    return out


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--quick", action="store_true")
    a = ap.parse_args()
    f = 10 if a.quick else 1
    print(f"cores: {os.cpu_count()}, workers: {a.workers}, load average before: {os.getloadavg()}")
    nb = 200 if f == 1 else 63  # 63^2 ~ 200^2 / 10
    nh = 200 if f == 1 else 20  # 20^2 = 200^2 / 100
    with tempfile.TemporaryDirectory() as tmp:
        gaits = hopper_gaits(Path(tmp))
        # (sweep, overrides, what, full size / this size): the targets are judged at the full size
        # (sweep, overrides, what, full size / this size, slices the target is for): targets at the full size
        cases = [("attractor", {"n": 1000 // f, "n_transient": 300, "n_keep": 100}, f"{1000 // f} slopes x 400 steps", f, 1),
                 ("basin", {"n": nb, "max_steps": 50}, f"{nb} x {nb} starts x <= 50 steps", (200 / nb) ** 2, 1),
                 ("hopper_basin", {"n": nh, "max_hops": 50}, f"4 gaits x {nh} x {nh} starts x <= 50 hops",
                  (200 / nh) ** 2, 4)]
        for task, ov, what, scale, slices in cases:
            n, wall, cpu = run(task, ov, a.workers, tuple(gaits))
            est, idle = wall * scale / slices, cpu / a.workers * scale / slices
            size = (f"full size ({scale:.1f} x these points)" if scale != 1 else "full size") + (
                f", per slice (1 of {slices})" if slices > 1 else "") + ": "
            print(f"{task:12s} {what:42s} points {n:6d}  wall {wall:7.1f} s, shards' CPU time {cpu:7.1f} s;  {size}"
                  f"~{est:.0f} s wall at this load, ~{idle:.0f} s on an idle machine (CPU time / workers): "
                  f"target <= 60 s {'met' if idle <= 60 else 'NOT met'} there ({idle / 60:.2f} x target)")
    print(f"load average after: {os.getloadavg()}")


if __name__ == "__main__":
    main()
