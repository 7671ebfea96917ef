"""Run the FMUs in fmi-sim, the independent Rust importer, and cross-check them.

fmi-sim (crates.io, installed by ``scripts/install_fmi_sim.sh`` into
``.tools/fmi-sim``; ``$FMI_SIM`` overrides) simulates each FMU in CS (our
solver inside the FMU) and in ME (fmi-sim's explicit Euler, step = output
interval).  Its CSV output is read back and compared event by event with the
Python reference, as in :mod:`gaitlab.fmi.crosscheck`.
"""
from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import numpy as np

from .crosscheck import (EULER_STEP, FMU_TOLERANCE, Comparison, EventSeries, compare, events_from_samples,
                         output_interval, recorded_outputs, reference_events)
from .registry import load_model, scenario

REPO = Path(__file__).resolve().parents[3]


def fmisim_exe() -> str:
    for cand in (os.environ.get("FMI_SIM"), REPO / ".tools/fmi-sim/bin/fmi-sim", shutil.which("fmi-sim")):
        if cand and Path(cand).exists():
            return str(cand)
    raise FileNotFoundError("fmi-sim not found: run scripts/install_fmi_sim.sh (or set $FMI_SIM)")


def read_csv(path: Path, columns: list[str] | None = None) -> dict[str, np.ndarray]:
    """Columns of fmi-sim's CSV (all if ``columns`` is None)."""
    with open(path) as fh:
        header = [h.strip().strip('"') for h in fh.readline().split(",")]
    names = header if columns is None else columns
    missing = set(names) - set(header)
    if missing:
        raise KeyError(f"fmi-sim output {path} lacks columns {sorted(missing)}")
    data = np.loadtxt(path, delimiter=",", skiprows=1, usecols=[header.index(n) for n in names], ndmin=2)
    return {n: data[:, k] for k, n in enumerate(names)}


def run_fmisim(fmu: Path, interface: str, start_values: dict, stop_time: float, interval: float,
               tolerance: float | None = None, columns: list[str] | None = None) -> dict[str, np.ndarray]:
    """Simulate ``fmu`` in fmi-sim; returns the output columns of its CSV."""
    with tempfile.TemporaryDirectory() as tmp:
        csv = Path(tmp) / "out.csv"
        cmd = [fmisim_exe(), "--model", str(fmu), "-o", str(csv), "-q", "-q",
               "model-exchange" if interface == "me" else "co-simulation",
               "--output-interval", repr(interval), "-s", "0", "-f", repr(float(stop_time))]
        if tolerance is not None:
            cmd += ["--tolerance", repr(tolerance)]
        for k, v in start_values.items():
            cmd += ["--init-values", f"{k}={float(v)!r}"]
        res = subprocess.run(cmd, capture_output=True, text=True)
        if res.returncode != 0 or not csv.exists():
            err = "\n".join(ln for ln in res.stderr.splitlines() if not ln.strip()[:1].isdigit() and "at ./" not in ln)
            raise RuntimeError(f"fmi-sim failed ({' '.join(cmd)}):\n{err[:2000]}")
        return read_csv(csv, columns)


def run_events(name: str, fmu: Path, interface: str, ref: EventSeries) -> EventSeries:
    model, sc = load_model(name), scenario(name)
    stop = float(sc["stop_time"])
    interval = EULER_STEP if interface == "me" else output_interval(ref, stop)
    rows = run_fmisim(fmu, interface, {**sc["start"], **sc["parameters"]}, stop, interval,
                      FMU_TOLERANCE["cs"] if interface == "cs" else None, recorded_outputs(model))
    return events_from_samples(model, rows)


def crosscheck_fmisim(name: str, fmus: dict[int, Path]) -> list[Comparison]:
    model, sc = load_model(name), scenario(name)
    ref = reference_events(model, sc)
    out = []
    for version, fmu in sorted(fmus.items()):
        for interface in ("me", "cs"):
            got = run_events(name, fmu, interface, ref)
            out.append(compare(model, ref, got, "fmi-sim", interface, version, int(sc["min_events"])))
    return out
