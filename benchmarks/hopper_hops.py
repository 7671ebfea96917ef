"""Benchmark: hops per second of the closed-loop hopper (Python reference simulator).

    python benchmarks/hopper_hops.py

Prints the wall time of the model build, of 50 hops of the upright gait, and
the return-map evaluations per second.  Not a timed test.
"""
from __future__ import annotations

import time

import numpy as np

from gaitlab.hopper import model as hopper_model
from gaitlab.hopper.poincare import FullHopper


def main() -> None:
    t0 = time.perf_counter()
    hopper_model.build_model.cache_clear()
    hopper_model.build_model()
    t_build = time.perf_counter() - t0
    fh = FullHopper(hopper_model.UPRIGHT_SCENARIO)
    z = np.array([0.031, 0.284, 0.0, 0.841])
    t0 = time.perf_counter()
    tr = fh.simulate_hops(z, 50)
    t_hops = time.perf_counter() - t0
    t0 = time.perf_counter()
    for _ in range(10):
        fh.return_map(z)
    t_map = (time.perf_counter() - t0) / 10
    print(f"model build: {t_build:.2f} s")
    print(f"50 hops: {t_hops:.2f} s ({50 / t_hops:.1f} hops/s, {len(tr.events)} events, status {tr.status})")
    print(f"return map: {t_map * 1e3:.1f} ms per evaluation")


if __name__ == "__main__":
    main()
