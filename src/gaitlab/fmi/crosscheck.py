"""Cross-check the FMUs against the Python reference simulator.

The reference is :class:`gaitlab.core.simulate.Simulator` on the same
HybridModel and scenario (``fmu_scenario()`` of the model's module).  Every
importer run (fmpy ME with CVode, fmpy CS with our solver, libcosim CS,
fmi-sim ME/CS) records ``event_count``, ``last_event_time`` and ``<state>_after_last_event``
on a fine output grid; each increment of ``event_count`` is one event, whose
time and post-event state are compared, event by event, with the reference.

Tolerances (stated, per interface): an event time within ``time_tol`` seconds
and every post-event state within ``state_tol * max(1, |x|)``.
"""
from __future__ import annotations

import math

import argparse
import json
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from ..core.hybrid import HybridModel
from ..core.io import write_text
from ..core.simulate import Simulator
from .registry import load_model, scenario
from .variables import EVENT_COUNT, LAST_EVENT_TIME

#: stated tolerances per (importer, interface): (event time in s, post-event
#: state relative to max(1, |x|), events compared: None = all)
TOLERANCES = {
    ("fmpy", "cs"): (1e-8, 1e-7, None),
    ("fmpy", "me"): (1e-7, 1e-5, None),
    # libcosim steps our CS solver on a grid, as fmpy CS does: the same tolerances
    ("libcosim", "cs"): (1e-8, 1e-7, None),
    ("fmi-sim", "cs"): (1e-8, 1e-7, None),
    # fmi-sim's ME is explicit Euler at the output interval (EULER_STEP), first
    # order and without event location; on an unstable gait its error grows
    # ~2.5x per impact, so only the first EULER_EVENTS events are compared
    # (the rest must still occur: the count is checked against min_events).
    # Time tolerance: 20 Euler steps (detection at a step end, plus drift).
    ("fmi-sim", "me"): (20 * 1e-5, 5e-3, 3),
}
EULER_STEP = 1e-5
#: relative tolerance given to the importer: our CS solver (DOPRI5 + event root
#: finding) or CVode in ME.  CVode at 1e-10 drifts to ~1e-6 s by the 12th
#: collision of the (unstable) running rod, so ME runs at 1e-12.
FMU_TOLERANCE = {"cs": 1e-10, "me": 1e-12}


@dataclass
class EventSeries:
    t: np.ndarray  # event times
    x_plus: np.ndarray  # post-event states, shape (n, nx)
    missed: int = 0  # output intervals with more than one event


@dataclass
class Comparison:
    importer: str
    interface: str
    fmi_version: int
    n_reference: int
    n_fmu: int
    n_compared: int
    max_dt: float
    max_dx: float
    time_tol: float
    state_tol: float
    missed: int
    passed: bool
    message: str = ""
    first_times: list = field(default_factory=list)


def start_vectors(model: HybridModel, sc: dict) -> tuple[list[float], list[float], list[float]]:
    start = dict(sc["start"])
    unknown = set(start) - {s.name for s in model.states} - {d.name for d in model.discretes}
    if unknown:
        raise KeyError(f"scenario of {model.name}: unknown start variables {sorted(unknown)}")
    x0 = [float(start.get(s.name, s.start)) for s in model.states]
    d0 = [float(start.get(d.name, d.start)) for d in model.discretes]
    return x0, d0, model.parameter_vector(sc["parameters"])


def reference_events(model: HybridModel, sc: dict) -> EventSeries:
    x0, d0, p = start_vectors(model, sc)
    traj = Simulator(model).simulate(x0, p, d0=d0, t_end=float(sc["stop_time"]))
    return EventSeries(np.array([e.t for e in traj.events]), np.array([e.x_plus for e in traj.events]).reshape(-1, len(x0)))


def events_from_samples(model: HybridModel, rows: dict[str, np.ndarray]) -> EventSeries:
    """Events from sampled ``event_count``, ``last_event_time`` and post-event states."""
    count = np.asarray(rows[EVENT_COUNT], dtype=float)
    jumps = np.flatnonzero(np.diff(count) > 0) + 1
    inc = np.diff(count)[jumps - 1]
    names = [f"{s.name}_after_last_event" for s in model.states]
    t = np.asarray(rows[LAST_EVENT_TIME], dtype=float)[jumps]
    x = np.column_stack([np.asarray(rows[nm], dtype=float)[jumps] for nm in names]) if len(jumps) else np.zeros((0, len(names)))
    return EventSeries(t, x, int(np.sum(inc > 1)))


def recorded_outputs(model: HybridModel) -> list[str]:
    return [EVENT_COUNT, LAST_EVENT_TIME] + [f"{s.name}_after_last_event" for s in model.states]


def compare(model: HybridModel, ref: EventSeries, got: EventSeries, importer: str, interface: str,
            fmi_version: int, min_events: int) -> Comparison:
    time_tol, state_tol, n_max = TOLERANCES[(importer, interface)]
    n_all = min(len(ref.t), len(got.t))
    n = n_all if n_max is None else min(n_all, n_max)
    dt = np.abs(ref.t[:n] - got.t[:n])
    dx = np.abs(ref.x_plus[:n] - got.x_plus[:n]) / np.maximum(1.0, np.abs(ref.x_plus[:n]))
    max_dt = float(dt.max()) if n else float("nan")
    max_dx = float(dx.max()) if n else float("nan")
    msgs = []
    if n_max is None and len(ref.t) != len(got.t):
        msgs.append(f"event counts differ: reference {len(ref.t)}, FMU {len(got.t)}")
    if n_all < min_events:
        msgs.append(f"only {n_all} events, need {min_events}")
    if got.missed:
        msgs.append(f"{got.missed} output intervals held more than one event")
    if n and (max_dt > time_tol or max_dx > state_tol):
        msgs.append(f"differences exceed the tolerance (time {max_dt:.3g} > {time_tol:g} or state {max_dx:.3g} > {state_tol:g})")
    return Comparison(importer, interface, fmi_version, len(ref.t), len(got.t), n, max_dt, max_dx, time_tol,
                      state_tol, got.missed, not msgs, "; ".join(msgs), [float(v) for v in got.t[:3]])


def output_interval(ref: EventSeries, stop_time: float) -> float:
    """Sampling fine enough that every output interval holds at most one event."""
    gaps = np.diff(np.concatenate([[0.0], ref.t]))
    smallest = float(gaps[gaps > 0].min()) if np.any(gaps > 0) else stop_time
    # a whole number of intervals to the stop time: an importer never steps past it
    return stop_time / math.ceil(stop_time / min(stop_time / 500.0, smallest / 4.0))


def run_fmpy(model: HybridModel, sc: dict, fmu: Path, interface: str, interval: float) -> EventSeries:
    import fmpy

    start = {**sc["start"], **sc["parameters"]}
    kw = dict(fmi_type="CoSimulation" if interface == "cs" else "ModelExchange", start_time=0.0,
              stop_time=float(sc["stop_time"]), output_interval=interval, relative_tolerance=FMU_TOLERANCE[interface],
              start_values=start, output=recorded_outputs(model), record_events=True)
    if interface == "me":
        kw["solver"] = "CVode"
    res = fmpy.simulate_fmu(str(fmu), **kw)
    return events_from_samples(model, {nm: res[nm] for nm in res.dtype.names})


def crosscheck_fmpy(name: str, fmus: dict[int, Path]) -> list[Comparison]:
    model, sc = load_model(name), scenario(name)
    ref = reference_events(model, sc)
    interval = output_interval(ref, float(sc["stop_time"]))
    out = []
    for version, fmu in sorted(fmus.items()):
        for interface in ("me", "cs"):
            got = run_fmpy(model, sc, fmu, interface, interval)
            out.append(compare(model, ref, got, "fmpy", interface, version, int(sc["min_events"])))
    return out


#: the importers, each run by its own pipeline job: (module:function, what it covers, where it comes from)
IMPORTERS = {
    "fmpy": ("gaitlab.fmi.crosscheck:crosscheck_fmpy", "FMI 2.0 and 3.0, ME (CVode) and CS", "environment.lock"),
    "libcosim": ("gaitlab.fmi.libcosim:crosscheck_libcosim", "FMI 2.0 CS", "environment.lock (libcosimpy)"),
    "fmi-sim": ("gaitlab.fmi.fmisim:crosscheck_fmisim", "FMI 2.0 and 3.0, ME (explicit Euler) and CS",
                "optional: built with cargo by scripts/install_fmi_sim.sh"),
}


def run_importer(importer: str, name: str, fmus: dict[int, Path]) -> tuple[list[Comparison], list[str]]:
    """The importer's comparisons, and what it cannot check (its module's NOT_COVERED)."""
    from importlib import import_module
    mod, func = IMPORTERS[importer][0].split(":")
    module = import_module(mod)
    return getattr(module, func)(name, fmus), list(getattr(module, "NOT_COVERED", []))


def write_report(name: str, results: list[Comparison], json_path: Path, md_path: Path,
                 importer: str | None = None, not_run: str = "", not_covered: list[str] = ()) -> None:
    """One importer's cross-check of one model, as JSON and Markdown; ``not_run`` says why an
    importer did not run here (then ``passed`` is null), ``not_covered`` what it cannot check."""
    importer = importer or results[0].importer
    data = {"model": name, "importer": importer, "covers": IMPORTERS[importer][1], "source": IMPORTERS[importer][2],
            "ran": not not_run, "not_run_reason": not_run,
            "not_covered": list(not_covered), "passed": None if not_run else all(r.passed for r in results),
            "tolerances": {f"{i} {f}": {"event_time_s": a, "post_event_state_rel": b, "events_compared": c or "all"}
                           for (i, f), (a, b, c) in TOLERANCES.items()},
            "fmu_relative_tolerance": FMU_TOLERANCE, "fmi_sim_euler_step": EULER_STEP, "comparisons": [asdict(r) for r in results]}
    write_text(json_path, json.dumps(data, indent=2, sort_keys=True) + "\n")
    if not_run:
        write_text(md_path, f"# FMU cross-check: {name} in {importer}\n\nNot run: {not_run}.\n")
        return
    lines = [f"# FMU cross-check: {name} in {importer}", "",
             "Events of each FMU against the Python reference (scipy DOP853, rtol 1e-11, Brent event location), "
             f"event by event. Relative tolerance of the FMU's own solver in CS: {FMU_TOLERANCE['cs']:g} (given by fmpy "
             "and fmi-sim; libcosim gives none, and the FMU's default is the same); fmpy ME runs CVode at "
             f"{FMU_TOLERANCE['me']:g}; fmi-sim ME is explicit Euler with step {EULER_STEP:g} s "
             f"(first {TOLERANCES[('fmi-sim', 'me')][2]} events compared).", "",
             "| importer | FMI | interface | events ref/FMU | max abs event-time difference (s) | "
             "max rel post-event state difference | tolerance (s, rel) | verdict |",
             "|---|---|---|---|---|---|---|---|"]
    for r in results:
        verdict = "pass" if r.passed else f"FAIL: {r.message}"
        lines.append(f"| {r.importer} | {r.fmi_version}.0 | {r.interface.upper()} | {r.n_reference}/{r.n_fmu} | "
                     f"{r.max_dt:.3g} | {r.max_dx:.3g} | {r.time_tol:g}, {r.state_tol:g} | {verdict} |")
    if not_covered:
        lines += ["", f"Not covered by {importer}: " + "; ".join(not_covered) + "."]
    write_text(md_path, "\n".join(lines) + "\n")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description="cross-check a model's FMUs against the Python reference")
    ap.add_argument("--importer", choices=sorted(IMPORTERS), default="fmpy")
    ap.add_argument("model")
    ap.add_argument("--fmu2", type=Path)
    ap.add_argument("--fmu3", type=Path)
    ap.add_argument("--json", type=Path, required=True)
    ap.add_argument("--md", type=Path, required=True)
    ap.add_argument("--status", type=Path, help="fmi-sim's availability (python -m gaitlab.fmi fmisim-status): "
                                                "when it is not available, the report says why instead")
    args = ap.parse_args(argv)
    fmus = {v: p for v, p in ((2, args.fmu2), (3, args.fmu3)) if p is not None}
    if args.status is not None:
        from .fmisim import RERUN, read_status, required
        status = read_status(args.status)
        if not status.available:
            why = f"{status.reason}; then `{RERUN}`"
            write_report(args.model, [], args.json, args.md, args.importer, not_run=why)
            print(f"{args.model} {args.importer}: not run: {why}")
            return 1 if required() else 0
    results, not_covered = run_importer(args.importer, args.model, fmus)
    write_report(args.model, results, args.json, args.md, args.importer, not_covered=not_covered)
    for r in results:
        print(f"{args.model} {r.importer} FMI{r.fmi_version} {r.interface}: {r.n_compared} events, max dt {r.max_dt:.3g} s, "
              f"max dx {r.max_dx:.3g} -> {'pass' if r.passed else 'FAIL ' + r.message}")
    return 0 if all(r.passed for r in results) else 1
