"""FMUs and reference results in the layout of the Modelica fmi-cross-check repository.

    fmus/<fmi version>/{me,cs}/linux64/gaitlab/<gaitlab version>/<Model>/
        <Model>.fmu  <Model>_ref.csv  <Model>_ref.opt

``_ref.csv`` holds every output of the FMU, started from its default start
values and parameters, on a uniform grid up to the scenario's stop time,
computed by the Python reference simulator (not by the FMU); ``_ref.opt``
the experiment (start, stop, step, relative tolerance).  Importer authors
simulate the FMU with these options and compare with the CSV.

    python -m gaitlab.fmi artefacts <model> --fmu2 F --fmu3 F --root results/fmu/fmi-cross-check
"""
from __future__ import annotations

import argparse
import csv
import shutil
from pathlib import Path

import numpy as np

from ..core.numeric import NumericModel
from ..core.simulate import TERMINAL, Simulator
from .crosscheck import FMU_TOLERANCE, start_vectors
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
            out += [d / f"{ident}.fmu", d / f"{ident}_ref.csv", d / f"{ident}_ref.opt"]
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


def write_artefacts(name: str, fmus: dict[int, Path], root: Path) -> list[Path]:
    model, sc = load_model(name), scenario(name)
    ident = model_identifier(model)
    header, table = reference_table(name)
    stop = float(sc["stop_time"])
    written = []
    for v, fmu in sorted(fmus.items()):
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
            written += [d / f"{ident}.fmu", d / f"{ident}_ref.csv", d / f"{ident}_ref.opt"]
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
