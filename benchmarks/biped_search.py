"""Benchmark of the biped's gait searches and simulation (prints its figures; not a timed test).

    python benchmarks/biped_search.py

    python benchmarks/biped_search.py --grid-only   # only the parameter grid
    python benchmarks/biped_search.py --quick       # only the first 6 sets of the grid (a shared machine)

Target (issue 3): our default search (Newton-Broyden on Problem 1's residuals)
reaches the stable gait at psi = 3 deg to residual <= 1e-10 with at most a fifth
of the right-hand-side evaluations of the thesis' method (Nelder-Mead on
Problem 1) from the same start (7.2).

Grid (issue 12 items 4 and 8): over the 22 parameter sets of
``gaitlab.biped.search.GRID``, the default search (Newton-Broyden, then
Levenberg-Marquardt, then Nelder-Mead polished by Newton) against the thesis'
Nelder-Mead, both from (7.2): which path found each gait, RHS evaluations of f0
and wall time, side by side in one run.
"""
from __future__ import annotations

import sys
import time

import numpy as np

from gaitlab.biped.fast import PARAM_NAMES, Biped
from gaitlab.biped.model import build_model
from gaitlab.biped.search import GRID, Problem1, Problem2, default_search, grid_label, grid_params, nelder_mead, newton
from gaitlab.core.simulate import Simulator
from gaitlab.models import spec


#: parameter sets of the grid that --quick runs
QUICK = 6


def grid(rows=GRID) -> None:
    """The default search against Nelder-Mead over the grid (``rows``: a part of it)."""
    start = [0.20, -1.0]
    Problem1(grid_params({}), 2).residual(start)  # compile once, outside the timings
    print(f"{'parameter set':24s} {'default path':20s} {'residual':>9s} {'RHS':>7s} {'wall s':>7s}   "
          f"{'NM residual':>11s} {'NM RHS':>7s} {'NM wall':>7s}")
    tot = dict(rhs=0, wall=0.0, nm_rhs=0, nm_wall=0.0, found=0, nm_found=0)
    for row in rows:
        p = grid_params(row)
        t0 = time.perf_counter()
        d = default_search(p, *start)
        wall = time.perf_counter() - t0
        t0 = time.perf_counter()
        nm = nelder_mead(Problem1(p, 2), start)
        nm_wall = time.perf_counter() - t0
        label = grid_label(row)
        path = d.method if d.success else "NO GAIT"
        print(f"{label:24s} {path:20s} {d.residual:9.1e} {d.n_rhs:7d} {wall:7.2f}   "
              f"{nm.residual:11.1e} {nm.n_rhs:7d} {nm_wall:7.2f}")
        tot["rhs"] += d.n_rhs; tot["wall"] += wall; tot["nm_rhs"] += nm.n_rhs; tot["nm_wall"] += nm_wall
        tot["found"] += d.success and d.residual <= 1e-10
        tot["nm_found"] += nm.residual <= 1e-10
    print(f"\ngrid of {len(rows)}{'' if len(rows) == len(GRID) else f' (of {len(GRID)})'}: default search found {tot['found']} gaits to residual <= 1e-10, "
          f"Nelder-Mead (TolFun 1e-10, TolX 1e-4) {tot['nm_found']}")
    print(f"RHS evaluations default / Nelder-Mead = {tot['rhs']} / {tot['nm_rhs']} = {tot['rhs'] / tot['nm_rhs']:.3f}; "
          f"wall {tot['wall']:.1f} s / {tot['nm_wall']:.1f} s = {tot['wall'] / tot['nm_wall']:.3f}")


def main(argv: list[str] | None = None) -> None:
    args = sys.argv[1:] if argv is None else argv
    if args not in ([], ["--grid-only"], ["--quick"]):
        raise SystemExit(f"usage: python benchmarks/biped_search.py [--grid-only | --quick]; got {args}")
    if args:
        grid(GRID if args == ["--grid-only"] else GRID[:QUICK])
        return
    p3 = spec("biped").parameter_values(PARAM_NAMES)  # Table 1, psi = 3 deg (biped/parameters.yaml)
    start = [0.20, -1.0]
    Problem1(p3, 2).residual(start)  # compile once, outside the timings
    rows = []
    for name, fn in (("Nelder-Mead, Problem 1 (thesis)", lambda: nelder_mead(Problem1(p3, 2), start)),
                     ("Newton-Broyden, Problem 1 (default)", lambda: newton(Problem1(p3, 2), start, tol=1e-10)),
                     ("Newton (FD Jacobian each step), Problem 1", lambda: newton(Problem1(p3, 2), start, tol=1e-10, broyden=False)),
                     ("Nelder-Mead, Problem 2", lambda: nelder_mead(Problem2(p3), [*start, -1.4, 0.73])),
                     ("Newton-Broyden, Problem 2", lambda: newton(Problem2(p3), [*start, -1.4, 0.73], tol=1e-10))):
        t0 = time.perf_counter()
        r = fn()
        rows.append((name, r, time.perf_counter() - t0))
    print(f"{'search':45s} {'residual':>9s} {'iter':>5s} {'calls':>6s} {'RHS':>8s} {'wall s':>7s}")
    for name, r, wall in rows:
        print(f"{name:45s} {r.residual:9.1e} {r.iterations:5d} {r.objective_calls:6d} {r.n_rhs:8d} {wall:7.2f}")
    nm, nw = rows[0][1], rows[1][1]
    ratio = nw.n_rhs / nm.n_rhs
    print(f"\ndefault / thesis RHS evaluations = {ratio:.3f} (target <= 0.2): {'MET' if ratio <= 0.2 and nw.residual <= 1e-10 else 'NOT MET'}")
    # simulation speed
    model = build_model()
    x0 = [s.start for s in model.states]
    B = Biped.default()
    B.walk(x0, 2)
    t0 = time.perf_counter()
    n = 200
    B.walk(x0, n)
    fast = n / (time.perf_counter() - t0)
    sim = Simulator(model)
    sim.simulate(x0, max_events=1, max_interval=6.0)
    t0 = time.perf_counter()
    tr = sim.simulate(x0, max_events=20, max_interval=6.0)
    core = len(tr.events) / (time.perf_counter() - t0)
    print(f"heel strikes per second: fast stepper {fast:.0f}, core reference simulator {core:.1f}")
    assert np.isfinite(fast)
    print()
    grid()


if __name__ == "__main__":
    main()
