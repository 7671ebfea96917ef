"""Wall time of the two big robustness sweeps on this machine (printed, never asserted).

    PYTHONPATH=src python benchmarks/robustness.py [--workers 2] [--quick]

* the 1000-slope x 400-step attractor diagram (target <= 60 s wall);
* one 200 x 200 x 50-step basin slice (target <= 60 s wall);

each run as ``workers`` shards in parallel processes, exactly as the Snakemake rule
runs them (gaitlab.core.sweep.run_shard), with the load average before and after so
that a busy machine is visible, and the shards' CPU time (process time), which the
load does not inflate: CPU time / workers is the wall time on an idle machine.  ``--quick`` runs a tenth of each sweep.
"""
from __future__ import annotations

import argparse
import os
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _shard(args):
    task, overrides, i, n = args
    from gaitlab.biped import robustness
    cfg = robustness.load_config(ROOT / "config" / "robustness.yaml", ROOT / "workflow" / "schemas" / "robustness.schema.yaml")
    cfg[task].update(overrides)
    t = time.process_time()
    rows = robustness.shard(cfg, task, i, n)["rows"]
    return len(rows), time.process_time() - t


def run(task: str, overrides: dict, workers: int) -> tuple[int, float, float]:
    with ProcessPoolExecutor(workers) as ex:
        list(ex.map(_shard, [(task, {"n": 2}, 0, 1)] * workers))  # warm-up: load the model and the library
        t = time.perf_counter()
        res = list(ex.map(_shard, [(task, overrides, i, workers) for i in range(workers)]))
    return sum(r[0] for r in res), time.perf_counter() - t, sum(r[1] for r in res)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--quick", action="store_true")
    a = ap.parse_args()
    f = 10 if a.quick else 1
    print(f"cores: {os.cpu_count()}, workers: {a.workers}, load average before: {os.getloadavg()}")
    nb = 200 if f == 1 else 63  # 63^2 ~ 200^2 / 10
    cases = [("attractor", {"n": 1000 // f, "n_transient": 300, "n_keep": 100}, f"{1000 // f} slopes x 400 steps"),
             ("basin", {"n": nb, "max_steps": 50}, f"{nb} x {nb} starts x <= 50 steps")]
    for task, ov, what in cases:
        n, wall, cpu = run(task, ov, a.workers)
        print(f"{task:10s} {what:32s} points {n:6d}  wall {wall:7.1f} s  (target <= 60 s: "
              f"{'met' if wall <= 60 else 'NOT met'}; {wall / 60:.2f} x target)  shards' CPU time {cpu:7.1f} s "
              f"(wall on an idle machine ~ {cpu / a.workers:.1f} s)")
    print(f"load average after: {os.getloadavg()}")


if __name__ == "__main__":
    main()
