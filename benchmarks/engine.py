"""Steps per second of the biped's engines at equal event-time accuracy, and the batch call's overhead
(printed side by side in one run, never asserted).

    PYTHONPATH=src python benchmarks/engine.py [--steps 40] [--runs 20] [--target 1e-9]

* Accuracy: every engine walks ``--steps`` heel strikes from the stable gait (slightly perturbed
  starts); the reference is the Python simulator at rtol = 1e-13, atol = 1e-14.  For each engine the
  loosest tolerance of a ladder (1e-6 ... 1e-13) whose largest event-time error is <= ``--target`` s
  is taken, and its steps/s measured at that tolerance: the C batch (one ``gl_simulate_batch`` call
  for all runs), the Python reference (:class:`gaitlab.core.simulate.Simulator`) and the library's
  fastest NumPy path (:class:`gaitlab.biped.fast.Biped`).  Targets: C >= 100 x the reference, >= 20 x
  the NumPy path.
* Overhead: the same ``gl_simulate_batch`` call from Python (ctypes, array set-up and result
  wrapping included) against a small C driver, compiled here and linked to the same library, that
  makes the call with no Python in the process (target <= 10 %).  Both: best of ``--repeat``.
* The return map's Jacobian: the C variational equations against Richardson central differences
  of the same compiled map (the cross-check), wall time and largest difference.
* The load average before and after: the machine is shared, and a busy one slows every engine
  (the ratios less than the absolute rates).
"""
from __future__ import annotations

import argparse
import os
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

from gaitlab.biped import engine as biped_engine
from gaitlab.biped.fast import Biped
from gaitlab.biped.model import stable_gait_start
from gaitlab.biped.returnmap import read
from gaitlab.core.engine import engine
from gaitlab.fmi.build import C_DIR, CFLAGS
from gaitlab.fmi.capi import library_path
from gaitlab.models import get_model

LADDER = [10.0 ** -k for k in range(6, 14)]
REF_TOL = dict(rtol=1e-13, atol=1e-14)

DRIVER = r"""
#define _POSIX_C_SOURCE 199309L  /* clock_gettime */
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "gl_simulate.h"
/* argv: n_runs steps rtol repeat then nx x0 values and np p values; prints the best wall time (s) */
int main(int argc, char **argv)
{
    if (argc < 5) return 2;
    long n = atol(argv[1]), m = atol(argv[2]) + 1;
    double tol = atof(argv[3]);
    int repeat = atoi(argv[4]), nx = gl_size(0), nd = gl_size(1), np_ = gl_size(2), a = 5;
    double *x0 = malloc(n * nx * sizeof(double)), p[64], best = 1e300;
    for (long i = 0; i < n; i++)
        for (int j = 0; j < nx; j++) x0[i * nx + j] = atof(argv[a + i * nx + j]);
    a += n * nx;
    for (int j = 0; j < np_; j++) p[j] = atof(argv[a + j]);
    double *ev_t = malloc(n * m * sizeof(double)), *xm = malloc(n * m * nx * sizeof(double));
    double *xp = malloc(n * m * nx * sizeof(double)), *dp = malloc(n * m * (nd + 1) * sizeof(double));
    double *xf = malloc(n * nx * sizeof(double)), *df = malloc(n * (nd + 1) * sizeof(double)), *tf = malloc(n * sizeof(double));
    int *ev_i = malloc(n * m * sizeof(int)), *mf = malloc(n * sizeof(int)), *st = malloc(n * sizeof(int));
    long *ne = malloc(n * sizeof(long)), *stats = malloc(3 * n * sizeof(long));
    char msg[512];
    for (int r = 0; r < repeat; r++) {
        struct timespec t0, t1;
        clock_gettime(CLOCK_MONOTONIC, &t0);
        long rc = gl_simulate_batch(n, p, 0, x0, nx, NULL, 0, -1, 0.0, 1e3, m, tol, tol, ev_t, ev_i, xm, xp, dp, ne,
                                    xf, df, mf, tf, st, stats, msg, sizeof msg);
        clock_gettime(CLOCK_MONOTONIC, &t1);
        if (rc != 0) { fprintf(stderr, "%s\n", msg); return 1; }
        double w = (t1.tv_sec - t0.tv_sec) + 1e-9 * (t1.tv_nsec - t0.tv_nsec);
        if (w < best) best = w;
    }
    printf("%.9g\n", best);
    return 0;
}
"""


def _starts(n: int) -> np.ndarray:
    rng = np.random.default_rng(0)
    x = np.array(stable_gait_start())
    return np.array([x + np.r_[0.0, 0.0, rng.normal(0.0, 1e-3, 2)] for _ in range(n)])  # on the section


def _strikes(times_names, steps):
    return np.array([t for t, nm in times_names if nm == "heel_strike"][:steps])


def python_walk(sim, x0, p, steps, tol):
    tr = sim.simulate(x0, p, max_events=steps + 1, t_end=1e3, **tol)
    return _strikes([(e.t, e.name) for e in tr.events], steps)


def fast_walk(biped, x0, steps, tol):
    t, out = 0.0, []
    for r in biped.walk(x0, steps, **tol):
        t += r.T
        out.append(t)
    return np.array(out)


def c_walk(cm, xs, p, steps, tol):
    b = cm.simulate_batch(xs, p, t_end=1e3, max_events=steps + 1, **tol)
    return [b.t[i][b.index[i] == 0][:steps] for i in range(len(xs))]  # event 0: heel_strike


def _loosest(err_of):
    """The loosest tolerance of the ladder meeting the target, with its error."""
    for tol in LADDER:
        err = err_of(tol)
        if err <= ARGS.target:
            return tol, err
    return LADDER[-1], err_of(LADDER[-1])


def _best(fn, repeat):
    best = np.inf
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t)
    return best


def overhead(cm, model, xs, p, steps, tol, repeat):
    """(Python-called batch, C-driver batch) best wall times for the same call."""
    lib = library_path(model).resolve()
    with tempfile.TemporaryDirectory() as tmp:
        src, exe = Path(tmp) / "driver.c", Path(tmp) / "driver"
        src.write_text(DRIVER)
        subprocess.run([os.environ.get("CC", "cc"), *[f for f in CFLAGS if f != "-fvisibility=hidden"], f"-I{C_DIR}",
                        str(src), str(lib), f"-Wl,-rpath,{lib.parent}", "-o", str(exe), "-lm"], check=True)
        args = [str(exe), str(len(xs)), str(steps), repr(tol), str(repeat), *(repr(float(v)) for v in (*xs.ravel(), *p))]
        t_c = float(subprocess.run(args, check=True, capture_output=True, text=True).stdout)
    t_py = _best(lambda: cm.simulate_batch(xs, p, t_end=1e3, max_events=steps + 1, rtol=tol, atol=tol), repeat)
    return t_py, t_c


def main() -> None:
    model = get_model("biped")
    p = np.array(model.parameter_vector())
    names = [q.name for q in model.parameters]
    biped = Biped(*[p[names.index(k)] for k in ("m", "mH", "a", "b", "g", "psi")])
    sim, cm = engine(model, "python"), engine(model, "c")
    xs = _starts(ARGS.runs)
    n_py = max(2, ARGS.runs // 10)  # the slow engines walk fewer runs (their rate does not depend on it)
    print(f"cores: {os.cpu_count()}, load average before: {os.getloadavg()}")
    ref = [python_walk(sim, x, p, ARGS.steps, REF_TOL) for x in xs]
    assert all(len(r) == ARGS.steps for r in ref), "the reference walk fell"

    def err(walks, idx):
        return max(float(np.max(np.abs(w - ref[i]))) if len(w) == ARGS.steps else np.inf for i, w in zip(idx, walks))

    rows = []
    tol_c, e_c = _loosest(lambda tol: err(c_walk(cm, xs, p, ARGS.steps, dict(rtol=tol, atol=tol)), range(len(xs))))
    t_c = _best(lambda: c_walk(cm, xs, p, ARGS.steps, dict(rtol=tol_c, atol=tol_c)), ARGS.repeat)
    rows.append(("C batch (gl_simulate_batch)", tol_c, e_c, len(xs) * ARGS.steps / t_c))
    idx = range(n_py)
    tol_p, e_p = _loosest(lambda tol: err([python_walk(sim, xs[i], p, ARGS.steps, dict(rtol=tol, atol=tol / 10))
                                           for i in idx], idx))
    t_p = _best(lambda: [python_walk(sim, xs[i], p, ARGS.steps, dict(rtol=tol_p, atol=tol_p / 10)) for i in idx], 1)
    rows.append(("Python reference (Simulator)", tol_p, e_p, n_py * ARGS.steps / t_p))
    tol_f, e_f = _loosest(lambda tol: err([fast_walk(biped, xs[i], ARGS.steps, dict(rtol=tol, atol=tol)) for i in idx],
                                          idx))
    t_f = _best(lambda: [fast_walk(biped, xs[i], ARGS.steps, dict(rtol=tol_f, atol=tol_f)) for i in idx], 1)
    rows.append(("NumPy fast path (biped/fast.py)", tol_f, e_f, n_py * ARGS.steps / t_f))
    print(f"event-time accuracy target: {ARGS.target:g} s over {ARGS.steps} steps (reference: DOP853 at rtol 1e-13)")
    print(f"{'engine':34s} {'rtol':>8s} {'max |dt| (s)':>13s} {'steps/s':>11s}")
    for name, tol, e, rate in rows:
        print(f"{name:34s} {tol:8.0e} {e:13.2e} {rate:11.1f}")
    print(f"ratio C / Python reference: {rows[0][3] / rows[1][3]:8.1f} x  (target >= 100 x)")
    print(f"ratio C / NumPy fast path:  {rows[0][3] / rows[2][3]:8.1f} x  (target >= 20 x)")
    t_py, t_drv = overhead(cm, model, xs, p, ARGS.steps, tol_c, ARGS.repeat)
    print(f"batch call of {len(xs)} x {ARGS.steps} steps: from Python {t_py * 1e3:.3f} ms, from a C driver "
          f"{t_drv * 1e3:.3f} ms: overhead {100 * (t_py - t_drv) / t_drv:+.1f} %  (target <= 10 %)")
    P = biped_engine.ReturnMap(p, rtol=1e-12)
    y = read(xs[0])
    t_v, t_fd = _best(lambda: P.jacobian(y), ARGS.repeat), _best(lambda: P.jacobian(y, h=3e-4), ARGS.repeat)
    gap = np.max(np.abs(P.jacobian(y) - P.jacobian(y, h=3e-4)))
    print(f"return-map Jacobian at rtol 1e-12: variational {t_v * 1e3:.2f} ms, Richardson differences "
          f"{t_fd * 1e3:.2f} ms ({t_fd / t_v:.1f} x), largest difference {gap:.1e}")
    print(f"load average after: {os.getloadavg()}")


if __name__ == "__main__":
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=40)
    ap.add_argument("--runs", type=int, default=20)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--target", type=float, default=1e-9)
    ARGS = ap.parse_args()
    if ARGS.steps < 1 or ARGS.runs < 1 or ARGS.repeat < 1 or not ARGS.target > 0:
        ap.error(f"--steps {ARGS.steps}, --runs {ARGS.runs}, --repeat {ARGS.repeat} must be >= 1 and --target "
                 f"{ARGS.target} > 0")
    main()
