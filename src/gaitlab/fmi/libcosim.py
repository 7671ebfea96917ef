"""Run the FMUs in libcosim, the second importer that installs from the lock, and cross-check them.

libcosim (Open Simulation Platform; C++ on the Modelica Association's FMI
Library, reached through the ``libcosimpy`` wheel) is a co-simulation master
independent of fmpy: it parses the modelDescription with its own XML reader,
loads the binary, sets the start values before initialization and steps the
FMU on a fixed communication grid.  It runs FMI 2.0 Co-Simulation only (it
knows neither FMI 3.0 nor Model Exchange; given an FMI 3.0 FMU it crashes, so
such an FMU is refused before it is loaded).  It passes no tolerance to
``fmi2SetupExperiment``, so our CS solver runs at the FMU's default
tolerance, which is the one fmpy is given (``FMU_TOLERANCE['cs']``).

After every communication step the observer's last values of ``event_count``,
``last_event_time`` and ``<state>_after_last_event`` are read; the events are
then compared with the Python reference as in :mod:`gaitlab.fmi.crosscheck`.
"""
from __future__ import annotations

import math
import zipfile
from pathlib import Path
from xml.etree import ElementTree

import numpy as np

from .crosscheck import (
    Comparison,
    compare,
    events_from_samples,
    output_interval,
    recorded_outputs,
    reference_events,
)
from .registry import load_model, scenario
from .variables import EVENT_COUNT

IMPORTER = "libcosim"
#: what libcosim cannot check, said in the report beside what it did
NOT_COVERED = ["FMI 3.0 (libcosim implements FMI 1.0 and 2.0)", "Model Exchange (libcosim is a co-simulation master)"]
NS = 1_000_000_000  # libcosim's clock counts integer nanoseconds


def fmi_version(fmu: Path) -> str:
    with zipfile.ZipFile(fmu) as z:
        return ElementTree.fromstring(z.read("modelDescription.xml")).get("fmiVersion", "")


def step_grid(stop_time: float, interval: float) -> tuple[int, int]:
    """(step in ns, number of steps): at most ``interval``, and landing exactly on ``stop_time``."""
    stop_ns = round(stop_time * NS)
    if stop_ns <= 0 or not interval > 0:
        raise ValueError(f"libcosim: stop time {stop_time!r} and output interval {interval!r} must be > 0")
    n = max(1, math.ceil(stop_ns / (interval * NS)))
    for k in range(n, 2 * n + 1):  # the first step count that divides the stop time in whole nanoseconds
        if stop_ns % k == 0:
            return stop_ns // k, k
    return stop_ns // n, n  # unreachable for round stop times; ends < n ns short of stop_time


def run_libcosim(fmu: Path, start_values: dict, stop_time: float, interval: float,
                 columns: list[str]) -> dict[str, np.ndarray]:
    """Simulate ``fmu`` (FMI 2.0 CS) from 0 to ``stop_time``; the ``columns`` after every step."""
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    version = fmi_version(fmu)
    if version != "2.0":
        raise ValueError(f"libcosim runs FMI 2.0 FMUs only; {fmu} is FMI {version or '(no fmiVersion)'}")
    log_output_level(CosimLogLevel.WARNING)  # its default (debug) writes a line per call
    step_ns, n_steps = step_grid(stop_time, interval)
    ex = CosimExecution.from_step_size(step_ns)
    slave = ex.add_local_slave(CosimLocalSlave(str(fmu), "fmu"))
    if slave < 0:
        raise RuntimeError(f"libcosim could not load {fmu}")
    variables = {v.name.decode(): v for v in ex.slave_variables(slave)}
    real, integer = CosimVariableType.REAL.value, CosimVariableType.INTEGER.value
    for name in [*start_values, *columns]:
        if name not in variables:
            raise KeyError(f"{fmu} has no variable {name!r}")
        if variables[name].type not in (real, integer):
            raise TypeError(f"{fmu}: variable {name!r} is neither Real nor Integer")
    for name, value in start_values.items():
        v = variables[name]
        ok = (ex.real_initial_value(slave, v.reference, float(value)) if v.type == real
              else ex.integer_initial_value(slave, v.reference, int(value)))
        if not ok:
            raise RuntimeError(f"libcosim refused the start value {name} = {value!r} for {fmu}")
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    reals = [n for n in columns if variables[n].type == real]
    ints = [n for n in columns if variables[n].type == integer]
    # row 0 is t = 0, before the first step, where no event has happened yet (an event in the
    # first step must show as an increment); its other values are never read
    rows = np.full((n_steps + 1, len(columns)), np.nan)
    rows[0, columns.index(EVENT_COUNT)] = 0.0
    order = [columns.index(n) for n in reals + ints]
    for k in range(n_steps):
        if not ex.step():
            raise RuntimeError(f"libcosim: step {k + 1} of {n_steps} (to t = {(k + 1) * step_ns / NS:g} s) "
                               f"failed for {fmu}; see the FMU's log above")
        values = (observer.last_real_values(slave, [variables[n].reference for n in reals]) if reals else []) + \
                 (observer.last_integer_values(slave, [variables[n].reference for n in ints]) if ints else [])
        rows[k + 1, order] = values
    return {n: rows[:, j] for j, n in enumerate(columns)}


def crosscheck_libcosim(name: str, fmus: dict[int, Path]) -> list[Comparison]:
    """The FMI 2.0 FMU in CS against the Python reference (an FMI 3.0 FMU is not run: NOT_COVERED)."""
    model, sc = load_model(name), scenario(name)
    ref = reference_events(model, sc)
    stop = float(sc["stop_time"])
    out = []
    for version, fmu in sorted(fmus.items()):
        if version != 2:
            continue
        rows = run_libcosim(fmu, {**sc["start"], **sc["parameters"]}, stop, output_interval(ref, stop),
                            recorded_outputs(model))
        out.append(compare(model, ref, events_from_samples(model, rows), IMPORTER, "cs", version,
                           int(sc["min_events"])))
    return out
