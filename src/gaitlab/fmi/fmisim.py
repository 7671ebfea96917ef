"""Run the FMUs in fmi-sim, the optional independent Rust importer, and cross-check them.

fmi-sim (crates.io) is built by ``scripts/install_fmi_sim.sh`` into
``$FMI_SIM_ROOT`` (default ``~/.cache/gaitlab/fmi-sim``; ``$FMI_SIM`` names a
binary directly).  It is optional because it needs cargo and libclang, which
a reader of the papers may not have: :func:`install` says whether it is there
and, if not, why and how to enable it.  It simulates each FMU in CS (our
solver inside the FMU) and in ME (fmi-sim's explicit Euler, step = output
interval); its CSV output is compared event by event with the Python
reference, as in :mod:`gaitlab.fmi.crosscheck`.
"""
from __future__ import annotations

import json
import os
import shutil
import subprocess
import tempfile
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from .crosscheck import (
    EULER_STEP,
    FMU_TOLERANCE,
    Comparison,
    EventSeries,
    compare,
    events_from_samples,
    output_interval,
    recorded_outputs,
    reference_events,
)
from .registry import load_model, scenario

REPO = Path(__file__).resolve().parents[3]
INSTALLER = REPO / "scripts" / "install_fmi_sim.sh"
#: set to 1 (as .ci/run does) to make a missing optional importer a failure, not a skip
REQUIRE_ALL = "GAITLAB_REQUIRE_ALL_IMPORTERS"
#: the installer's exit status when a prerequisite (cargo, libclang) is missing
UNAVAILABLE = 3
#: the pipeline's command to run fmi-sim once its prerequisites are installed
RERUN = "./run pipeline --forcerun fmu_install_fmisim"


def required() -> bool:
    return os.environ.get(REQUIRE_ALL, "0") == "1"


def default_root() -> Path:
    cache = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(os.environ.get("FMI_SIM_ROOT") or Path(cache) / "gaitlab" / "fmi-sim")


def fmisim_exe() -> str:
    for cand in (os.environ.get("FMI_SIM"), default_root() / "bin" / "fmi-sim", shutil.which("fmi-sim")):
        if cand and Path(cand).exists():
            return str(cand)
    raise FileNotFoundError("fmi-sim not found: run scripts/install_fmi_sim.sh (or set $FMI_SIM)")


@dataclass(frozen=True)
class Availability:
    """Whether fmi-sim can run here; if not, why and how to enable it (no machine-specific paths)."""
    available: bool
    version: str = ""
    reason: str = ""


def install(log: Path | None = None) -> Availability:
    """Make sure fmi-sim is installed (the installer is idempotent and takes a lock; the
    first call builds it with cargo, minutes).  A missing prerequisite is not an error
    here: the caller decides (skip, or fail under ``$GAITLAB_REQUIRE_ALL_IMPORTERS``)."""
    given = os.environ.get("FMI_SIM")
    ours = default_root() / "bin" / "fmi-sim"
    if given and Path(given).exists() and Path(given) != ours:  # a binary of the user's own: use it as it is
        return Availability(True, version=_version(given))
    if not INSTALLER.exists():
        return Availability(False, reason=f"its installer {INSTALLER.name} is not here (it ships with the "
                                          "repository, not the package); set FMI_SIM to an fmi-sim binary")
    res = subprocess.run(["bash", str(INSTALLER)], check=False, capture_output=True, text=True,
                         env={**os.environ, "FMI_SIM_ROOT": str(default_root())})
    if log is not None:
        log.parent.mkdir(parents=True, exist_ok=True)
        log.write_text(res.stdout + res.stderr)
    last = ([ln for ln in res.stdout.splitlines() if ln.strip()] or [""])[-1].strip()
    if res.returncode == 0:
        return Availability(True, version=last)
    if res.returncode == UNAVAILABLE:
        return Availability(False, reason=last.removeprefix("unavailable: "))
    tail = " | ".join(res.stderr.strip().splitlines()[-3:])
    return Availability(False, reason=f"building fmi-sim with cargo failed (exit {res.returncode}: {tail}); "
                                      "run scripts/install_fmi_sim.sh to see the whole log")


def _version(exe: str) -> str:
    res = subprocess.run([exe, "--version"], check=False, capture_output=True, text=True)
    return ((res.stdout + res.stderr).strip().splitlines() or ["fmi-sim"])[0].removeprefix("Error: ")


def read_status(path: Path) -> Availability:
    return Availability(**json.loads(Path(path).read_text()))


def status_main(argv: list[str] | None = None) -> int:
    """``python -m gaitlab.fmi fmisim-status --json results/fmu/fmi-sim.json [--log ...]``:
    install fmi-sim if it can be, and record whether it is available (the pipeline's
    fmi-sim job; it succeeds either way unless ``$GAITLAB_REQUIRE_ALL_IMPORTERS=1``)."""
    import argparse

    from ..core.io import write_json
    ap = argparse.ArgumentParser(prog="python -m gaitlab.fmi fmisim-status", description=status_main.__doc__)
    ap.add_argument("--json", type=Path, required=True)
    ap.add_argument("--log", type=Path)
    args = ap.parse_args(argv)
    status = install(args.log)
    write_json(args.json, asdict(status))
    print(f"fmi-sim: {status.version}" if status.available else f"fmi-sim not available: {status.reason}")
    if not status.available and required():
        print(f"{REQUIRE_ALL}=1: every importer is required", flush=True)
        return 1
    return 0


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
