"""Events (impacts: collisions, heel strikes, hops) simulated per second by each
FMU in fmpy ME (CVode), fmpy CS and fmi-sim CS, against the Python reference
(gaitlab.core.simulate.Simulator) at equal tolerance, side by side in one run.

    python benchmarks/fmu_speed.py [model ...] [--tol 1e-10] [--min-time 1.0] [--horizon 1]

Each measurement repeats the model's cross-check scenario until at least
--min-time seconds have passed and reports the best run.  Every importer runs
the same scenario with relative tolerance --tol (fmpy ME: CVode's; CS: the
FMU's DOPRI5); the reference uses rtol = --tol, atol = --tol.  fmpy runs from an
extracted FMU (no unzip per run); fmi-sim's time includes its process start and
CSV output (also shown net of its start-up, measured by a zero-length run);
fmpy and fmi-sim sample the outputs on 500 intervals.  The gl_simulate C API
(ctypes) is listed too.
"""
from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from gaitlab.core.simulate import Simulator
from gaitlab.fmi.build import cached_fmu
from gaitlab.fmi.capi import CModel
from gaitlab.fmi.crosscheck import start_vectors
from gaitlab.fmi.fmisim import fmisim_exe, read_csv
from gaitlab.fmi.registry import available_models, load_model, scenario


def best_time(run, min_time: float) -> tuple[float, int]:
    """(best wall time of one run, events of that run)."""
    best, events, spent = np.inf, 0, 0.0
    while spent < min_time or best == np.inf:
        t0 = time.perf_counter()
        events = run()
        dt = time.perf_counter() - t0
        best, spent = min(best, dt), spent + dt
    return best, events


def bench(name: str, tol: float, min_time: float, horizon: float = 1.0) -> dict[str, tuple[float, int]]:
    import fmpy
    from fmpy import extract, read_model_description

    model, sc = load_model(name), scenario(name)
    x0, d0, p = start_vectors(model, sc)
    stop = float(sc["stop_time"]) * horizon
    sim = Simulator(model)
    out = {"Python reference": best_time(
        lambda: len(sim.simulate(x0, p, d0=d0, t_end=stop, rtol=tol, atol=tol).events), min_time)}
    cm = CModel(model)
    out["C API (gl_simulate)"] = best_time(
        lambda: len(cm.simulate(x0, p, d0=d0, t_end=stop, max_events=100000, rtol=tol, atol=tol).events), min_time)
    start = {**sc["start"], **sc["parameters"]}
    with tempfile.TemporaryDirectory() as tmp:
        fmu = cached_fmu(model, 2)
        unz = extract(str(fmu), unzipdir=str(Path(tmp) / "x"))
        md = read_model_description(str(fmu))
        for iface, label in (("ModelExchange", "fmpy ME (CVode)"), ("CoSimulation", "fmpy CS")):
            def run(iface=iface):
                res = fmpy.simulate_fmu(unz, model_description=md, fmi_type=iface, stop_time=stop,
                                        output_interval=stop / 500, relative_tolerance=tol, start_values=start,
                                        output=["event_count"], validate=False)
                return int(res["event_count"][-1])
            out[label] = best_time(run, min_time)
        exe = fmisim_exe()
        csv = Path(tmp) / "o.csv"
        cmd = [exe, "--model", str(fmu), "-o", str(csv), "-q", "-q", "co-simulation", "--output-interval",
               repr(stop / 500), "-s", "0", "-f", repr(stop), "--tolerance", repr(tol)]
        for k, v in start.items():
            cmd += ["--init-values", f"{k}={float(v)!r}"]

        def run_fs():
            subprocess.run(cmd, check=True, capture_output=True)
            return int(read_csv(csv, ["event_count"])["event_count"][-1])
        out["fmi-sim CS"] = best_time(run_fs, min_time)
        # its process start-up and FMU loading: the same run with a zero-length experiment
        cmd0 = [c if c != repr(stop) else repr(stop * 1e-9) for c in cmd]
        out["fmi-sim start-up"] = (best_time(lambda: subprocess.run(cmd0, check=True, capture_output=True) and 0,
                                             min_time)[0], 0)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("models", nargs="*")
    ap.add_argument("--tol", type=float, default=1e-10)
    ap.add_argument("--min-time", type=float, default=1.0)
    ap.add_argument("--horizon", type=float, default=1.0,
                    help="simulate this many times the scenario's stop time (amortizes importer start-up)")
    args = ap.parse_args(argv)
    for name in args.models or available_models():
        res = bench(name, args.tol, args.min_time, args.horizon)
        t_ref, n_ref = res["Python reference"]
        rate_ref = n_ref / t_ref
        print(f"\n{name}: {args.horizon:g} x its cross-check scenario, {n_ref} events, tolerance {args.tol:g}")
        print(f"  {'runner':28s} {'events':>7s} {'wall s':>10s} {'events/s':>12s} {'x reference':>12s}")
        t_start = res.pop("fmi-sim start-up")[0]
        for label, (t, n) in res.items():
            print(f"  {label:28s} {n:7d} {t:10.4f} {n / t:12.1f} {n / t / rate_ref:12.1f}")
        t_fs, n_fs = res["fmi-sim CS"]
        net = t_fs - t_start
        if net > 0.2 * t_fs:
            print(f"  {'fmi-sim CS net of start-up':28s} {n_fs:7d} {net:10.4f} {n_fs / net:12.1f} "
                  f"{n_fs / net / rate_ref:12.1f}")
        print(f"  (fmi-sim process start-up and FMU loading alone: {t_start:.4f} s"
              + ("" if net > 0.2 * t_fs else ", i.e. most of its run: no net rate") + ")")
    return 0


if __name__ == "__main__":
    sys.exit(main())
