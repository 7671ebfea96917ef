"""FMUs and reference results in the layout of the Modelica fmi-cross-check repository.

    fmus/<fmi version>/{me,cs}/linux64/gaitlab/<gaitlab version>/<Model>/
        <Model>.fmu  <Model>_ref.csv  <Model>_ref.opt

``_ref.csv`` holds every output of the FMU, started from its default start
values and parameters, on a uniform grid up to the scenario's stop time,
computed by the Python reference simulator (not by the FMU); ``_ref.opt``
the experiment (start, stop, step, relative tolerance).  Importer authors
simulate the FMU with these options and compare with the CSV.  ``README.md``
says how sensitive the scenario is (measured: how much a tiny change of the
start grows per event; the rod's runs from an unstable fixed point) and the
tolerance a correct importer should meet (measured: the FMU's own
Co-Simulation against the CSV, and the stated tolerances of gaitlab's
cross-check).

    python -m gaitlab.fmi artefacts <model> --fmu2 F --fmu3 F --root results/fmu/fmi-cross-check
"""
from __future__ import annotations

import argparse
import csv
import shutil
from pathlib import Path

import fmpy
import numpy as np

from ..core.numeric import NumericModel
from ..core.simulate import TERMINAL, Simulator
from .crosscheck import FMU_TOLERANCE, TOLERANCES, start_vectors
from .modeldescription import gaitlab_version, model_identifier
from .registry import load_model, scenario
from .variables import fmu_variables

FMI_VERSION_DIR = {2: "2.0", 3: "3.0"}


def artefact_dir(root: Path, fmi_version: int, interface: str, ident: str) -> Path:
    return Path(root) / "fmus" / FMI_VERSION_DIR[fmi_version] / interface / "linux64" / "gaitlab" / gaitlab_version() / ident


def artefact_files(root: Path, name: str) -> list[Path]:
    ident = model_identifier(load_model(name))
    out = []
    for v in (2, 3):
        for iface in ("me", "cs"):
            d = artefact_dir(root, v, iface, ident)
            out += [d / f"{ident}.fmu", d / f"{ident}_ref.csv", d / f"{ident}_ref.opt", d / "README.md"]
    return out


def step_size(stop_time: float) -> float:
    return stop_time / 1000.0


def reference_table(name: str) -> tuple[list[str], np.ndarray]:
    """Every FMU output on the uniform grid, from the Python reference started,
    like an importer without start values, from the FMU's defaults."""
    model, sc = load_model(name), scenario(name)
    stop = float(sc["stop_time"])
    dt = step_size(stop)
    x0, d0, p = start_vectors(model, {"start": {}, "parameters": {}})
    traj = Simulator(model).simulate(x0, p, d0=d0, t_end=stop, dt_out=dt)
    num = NumericModel(model)
    grid = np.arange(0, int(round(stop / dt)) + 1) * dt
    k = np.rint(traj.t / dt).astype(int)
    on_grid = np.abs(traj.t - k * dt) < 1e-9 * max(1.0, stop)
    row_of = {}
    for i in np.flatnonzero(on_grid):
        row_of[int(k[i])] = i  # the last row at a grid time is the post-event one
    ev_t = np.array([e.t for e in traj.events])
    outputs = [v for v in fmu_variables(model) if v.causality == "output"]
    mode_keys = sorted(model.modes)
    table = np.zeros((len(grid), len(outputs) + 1))
    for j, g in enumerate(grid):
        if j not in row_of and g >= traj.t_final and traj.status == TERMINAL:
            i = len(traj.t) - 1  # after a terminal event the model is frozen
        else:
            i = row_of[j]
        x, d, mode = traj.x[i], traj.d[i], int(traj.mode[i])
        n_ev = int(np.sum(ev_t <= g + 1e-12))
        last = traj.events[n_ev - 1] if n_ev else None
        y = num.outputs(g, x, d, np.asarray(p))
        values = {"STATE": x, "DISCRETE": d, "OUTPUT": y}
        row = [g]
        for v in outputs:
            if v.kind in values:
                row.append(values[v.kind][v.index])
            elif v.kind == "MODE":
                row.append(mode_keys[mode_keys.index(mode)])
            elif v.kind == "EVENT_COUNT":
                row.append(n_ev)
            elif v.kind == "LAST_EVENT_TIME":
                row.append(last.t if last else 0.0)
            elif v.kind == "X_AFTER_EVENT":
                row.append(last.x_plus[v.index] if last else x0[v.index])
        table[j] = row
    return ["time"] + [v.name for v in outputs], table


#: size of the start perturbation whose growth per event measures the scenario's sensitivity
PERTURBATION = 1e-9


def sensitivity(name: str, perturbation: float = PERTURBATION) -> dict:
    """How a change of ``perturbation`` in every start state grows from event to event: two
    reference runs, their event times compared (growth: the geometric mean per event)."""
    model, sc = load_model(name), scenario(name)
    stop = float(sc["stop_time"])
    x0, d0, p = start_vectors(model, {"start": {}, "parameters": {}})
    sim = Simulator(model)
    a = sim.simulate(x0, p, d0=d0, t_end=stop)
    b = sim.simulate(np.asarray(x0) + perturbation, p, d0=d0, t_end=stop)
    n = min(len(a.events), len(b.events))
    dt = np.abs(np.array([e.t for e in a.events[:n]]) - np.array([e.t for e in b.events[:n]]))
    growth = float((dt[-1] / dt[0]) ** (1.0 / (n - 1))) if n > 1 and dt[0] > 0 else float("nan")
    return {"events": n, "first_dt": float(dt[0]) if n else float("nan"), "last_dt": float(dt[-1]) if n else float("nan"),
            "growth": growth}


def fmu_deviation(fmu: Path, header: list[str], table: np.ndarray, stop: float) -> float:
    """Largest difference, relative to max(1, |value|), between the FMU's own Co-Simulation
    with the .opt settings and the reference CSV, over every output and grid point."""
    res = fmpy.simulate_fmu(str(fmu), fmi_type="CoSimulation", stop_time=stop, output_interval=step_size(stop),
                            relative_tolerance=FMU_TOLERANCE["cs"], output=header[1:])
    n = min(len(res), len(table))
    dev = [np.abs(res[c][:n] - table[:n, j]) / np.maximum(1.0, np.abs(table[:n, j]))
           for j, c in enumerate(header) if j]
    return float(np.max(dev))


def readme(ident: str, interface: str, fmi_version: int, stop: float, sens: dict, deviation: float) -> str:
    """README.md of one cross-check folder: the scenario, its sensitivity and the tolerance to meet."""
    time_tol, state_tol, _ = TOLERANCES[("fmpy", interface)]
    unstable = sens["growth"] > 1.5
    lines = [f"# {ident} (gaitlab {gaitlab_version()}), FMI {FMI_VERSION_DIR[fmi_version]}, "
             f"{'Model Exchange' if interface == 'me' else 'Co-Simulation'}", "",
             f"`{ident}_ref.csv` is every output of the FMU from its default start values and parameters, "
             f"from 0 to {stop:g} s on a grid of {step_size(stop):g} s, computed by gaitlab's Python reference "
             "simulator (scipy DOP853, rtol 1e-11), not by the FMU. `" + ident + "_ref.opt` holds the experiment.",
             "", "## How sensitive the scenario is (measured)", "",
             f"A change of {PERTURBATION:g} in every start state changes the time of the first event by "
             f"{sens['first_dt']:.2g} s and of event {sens['events']} by {sens['last_dt']:.2g} s: it grows by a factor "
             f"of about {sens['growth']:.2g} per event (two reference runs compared)."]
    if unstable:
        lines += ["", f"**The scenario starts at an unstable fixed point** (a periodic gait that is not "
                  f"asymptotically stable): every error an importer's integrator makes at an event grows about "
                  f"{sens['growth']:.2g}x per event, so even an accurate solver ends visibly off by the last event "
                  f"(a local error of 1e-10 s becomes about {1e-10 * sens['growth'] ** (sens['events'] - 1):.1g} s). "
                  "Compare the first events most strictly; later differences measure the amplification, "
                  "not a fault."]
    lines += ["", "## The tolerance a correct importer should meet", "",
              f"* gaitlab's own Co-Simulation of this FMU with the `.opt` settings reproduces every column of the "
              f"CSV to {deviation:.2g} relative to max(1, |value|) (measured when this folder was written).",
              f"* gaitlab's cross-check (fmpy, {'CVode at rtol ' + repr(FMU_TOLERANCE['me']) if interface == 'me' else 'the FMU solver at rtol ' + repr(FMU_TOLERANCE['cs'])}) "
              f"requires every event time within {time_tol:g} s and every post-event state within {state_tol:g} "
              "relative to max(1, |x|); the events are read from `event_count`, `last_event_time` and "
              "`<state>_after_last_event`, which hold the exact event times and post-event states at any sampling.",
              ""]
    if interface == "me":
        lines += ["In Model Exchange the importer's own integrator and event location set the accuracy: use a "
                  "tight relative tolerance (gaitlab uses 1e-12 with CVode); a fixed-step explicit solver at the "
                  "output interval finds each event only to within that interval.", ""]
    return "\n".join(lines)


def write_artefacts(name: str, fmus: dict[int, Path], root: Path) -> list[Path]:
    model, sc = load_model(name), scenario(name)
    ident = model_identifier(model)
    header, table = reference_table(name)
    stop = float(sc["stop_time"])
    sens = sensitivity(name)
    written = []
    for v, fmu in sorted(fmus.items()):
        deviation = fmu_deviation(fmu, header, table, stop)
        for iface in ("me", "cs"):
            d = artefact_dir(root, v, iface, ident)
            d.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(fmu, d / f"{ident}.fmu")
            with open(d / f"{ident}_ref.csv", "w", newline="") as fh:
                w = csv.writer(fh, quoting=csv.QUOTE_NONNUMERIC, lineterminator="\n")
                w.writerow(header)
                for row in table:
                    w.writerow([float(f"{val:.15g}") for val in row])
            (d / f"{ident}_ref.opt").write_text(
                f"StartTime, 0.0\nStopTime, {stop!r}\nStepSize, {step_size(stop)!r}\nRelTol, {FMU_TOLERANCE['cs']!r}\n")
            (d / "README.md").write_text(readme(ident, iface, v, stop, sens, deviation))
            written += [d / f"{ident}.fmu", d / f"{ident}_ref.csv", d / f"{ident}_ref.opt", d / "README.md"]
    return written


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="write fmi-cross-check artefacts of a model")
    ap.add_argument("model")
    ap.add_argument("--fmu2", type=Path, required=True)
    ap.add_argument("--fmu3", type=Path, required=True)
    ap.add_argument("--root", type=Path, required=True)
    args = ap.parse_args(argv)
    for p in write_artefacts(args.model, {2: args.fmu2, 3: args.fmu3}, args.root):
        print(p)
    return 0
