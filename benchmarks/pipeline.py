"""Pipeline benchmark: prints its figures, asserts nothing.

    .venv/bin/python benchmarks/pipeline.py [--target all] [--cores 2]

Measured side by side in one run, on a clean copy of the repository (the
environment already exists):
  * wall time of the whole pipeline (or --target) from clean, with an empty
    derived-model cache (what a fresh clone pays) -- target <= 120 s on the 2-core machine;
  * wall time of a no-op rerun -- target <= 3 s;
  * model load, cold against warm (benchmarks/model_load.py);
  * the rod's simulated collisions per second in the Python reference simulator.
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "tests"))
sys.path.insert(0, str(ROOT / "benchmarks"))

import model_load  # noqa: E402
from conftest import clean_copy, snakemake  # noqa: E402


def rod_collisions_per_second(n_events: int = 200) -> tuple[float, int]:
    from gaitlab.core.simulate import Simulator
    from gaitlab.rod import model as rod_model

    model = rod_model.build_model()
    sim = Simulator(model)
    # a stable bouncing motion is not needed: count collisions of the first n_events, restarting from the fixed point
    start = [s.start for s in model.states]
    t0, count = time.perf_counter(), 0
    while count < n_events:
        tr = sim.simulate(start, max_events=10, max_interval=5.0)
        count += len(tr.events)
    return count / (time.perf_counter() - t0), count


def timed_pipeline(target: str, cores: str) -> tuple[float, float, bool]:
    """(from clean, no-op rerun, whether the rerun had nothing to do), cold derived-model cache."""
    with tempfile.TemporaryDirectory() as tmp, tempfile.TemporaryDirectory() as cache:
        os.environ["GAITLAB_CACHE_DIR"] = cache
        try:
            copy = clean_copy(Path(tmp))
            t0 = time.perf_counter()
            snakemake(copy, "--cores", cores, target)
            t_clean = time.perf_counter() - t0
            t0 = time.perf_counter()
            proc = snakemake(copy, "--cores", cores, target)
            t_noop = time.perf_counter() - t0
        finally:
            del os.environ["GAITLAB_CACHE_DIR"]
    return t_clean, t_noop, "Nothing to be done" in proc.stdout + proc.stderr


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--target", default="all")
    ap.add_argument("--cores", default="2")
    args = ap.parse_args()
    t_clean, t_noop, noop = timed_pipeline(args.target, args.cores)
    print(f"pipeline '{args.target}' from clean : {t_clean:8.1f} s   (target <= 120 s; was ~240 s)")
    print(f"no-op rerun                   : {t_noop:8.1f} s   (target <= 3 s; nothing to do: {noop})")
    print(f"load: {os.getloadavg()[0]:.1f} (1-min average after the runs, {os.cpu_count()} cores)")
    print("\nmodel load, cold against warm derived-model cache:")
    model_load.main()
    rate, n = rod_collisions_per_second()
    print(f"\nrod reference simulator       : {rate:8.0f} collisions/s over {n} collisions")
    return 0


if __name__ == "__main__":
    sys.exit(main())
