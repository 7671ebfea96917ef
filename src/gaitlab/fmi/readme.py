"""fmu/README.md: how to use gaitlab's FMUs in other tools, and what every variable means.

    python -m gaitlab.fmi readme --out fmu/README.md [rod biped ...]

The variable tables are generated from :func:`fmu_variables`, the same list
the modelDescription.xml and the C value references come from.
"""
from __future__ import annotations

import argparse
from pathlib import Path

from .crosscheck import EULER_STEP, FMU_TOLERANCE, TOLERANCES
from .modeldescription import model_identifier
from .registry import available_models, load_model
from .variables import fmu_variables

USAGE = """# gaitlab FMUs

Every gaitlab model (the bouncing rod, the compass-gait biped, the SLIP hopper) is exported
from its one symbolic definition (`gaitlab.core.hybrid.HybridModel`) as

* `fmu/<Model>.fmu` — FMI 2.0, Model Exchange **and** Co-Simulation in one FMU;
* `fmu/fmi3/<Model>.fmu` — FMI 3.0, Model Exchange and Co-Simulation.

Each FMU holds a linux64 (`x86_64-linux` in FMI 3.0) binary and its C sources
(`sources/`, C99, no dependency but libm; FMI 3.0 lists them in `sources/buildDescription.xml`),
so tools on other platforms can compile it.  Build them with `snakemake -c all fmu_all`
or `python -m gaitlab.fmi build <model> --fmi-version 2|3 --out fmu/<Model>.fmu`.

## Using the FMUs in other tools

* **fmpy** (Python): `fmpy.simulate_fmu("fmu/Rod.fmu", fmi_type="CoSimulation", output_interval=1e-3,
  start_values={{"e": 0.3}})`.  For Model Exchange use `solver="CVode"` with a small
  `relative_tolerance` (the cross-check uses 1e-12): CVode locates the impacts; fmpy's Euler
  solver steps at the output interval and finds each impact only to within that interval.
* **fmi-sim** (Rust, `cargo install fmi-sim`): `fmi-sim --model fmu/Rod.fmu -o out.csv co-simulation
  --output-interval 1e-3 --tolerance 1e-10 --init-values e=0.3`.  Its `model-exchange` command is explicit
  Euler at the output interval: use a fine interval (the cross-check uses {euler}).
* **Any FMI 2.0/3.0 importer** (OpenModelica, Dymola, Simulink, FMI Toolbox, ...): import the FMU
  and connect its outputs; there are no inputs.

**Without an importer.** The same generated C and solver are callable directly, for fast parameter
sweeps (bifurcation diagrams, basins of attraction): `gl_simulate()` in `sources/gl_simulate.h` (compile `sources/gl_simulate.c` with the model and solver sources), or from
Python `gaitlab.fmi.capi.CModel(get_model("rod")).simulate(x0, p, t_end=3.0, max_events=20)`, which
returns every event's time, index and pre/post states (about 100-800 times faster than the Python
reference; `benchmarks/fmu_speed.py`).

**Co-Simulation** uses the FMU's own solver: Dormand–Prince 5(4) with dense output; each impact is
located by root finding on the dense output to 1e-12 s and the state at the impact is re-integrated
exactly to that time, independent of the communication step.  The FMU's relative and absolute
tolerance is the experiment tolerance (`fmi2SetupExperiment` / `fmi3EnterInitializationMode`;
default in `DefaultExperiment`), and no step exceeds the model's `max_step`.  **Model Exchange**
exposes one event indicator per event; an event fires when its indicator crosses zero downwards
while its guard holds; the reset is applied in `fmi2NewDiscreteStates` / `fmi3UpdateDiscreteStates`.

**Parameters** are `fixed`: set them before `ExitInitializationMode`.  A value outside the
parameter's range is refused with an error status and a log message naming the parameter, the value
and the range.  The exported `min`/`max` are exactly the accepted range: an open bound of the model
(e.g. the restitution e in (0, 1)) is exported as the nearest double inside it.  Calls in the wrong
state (one table per FMI version, `fmi2.c`/`fmi3.c`), null pointers and unknown value references are
refused with a message naming the function.  FMU states can be got, set and serialized; a
deserialized state is checked field by field (mode, last event, phase, finite values, parameters in
range) and a corrupt one is refused with a message.

**Steps.** `DoStep` refuses a non-finite or negative step size, a communication point that is not
the FMU's time and a step past the experiment's stop time (when one is defined).

**Impossible starts.** `ExitInitializationMode` refuses a start state in which an active event
indicator is <= 0 (a rod or a hopper below the ground, a walker already through the slope): that
crossing would never be seen, and the model would fall through the ground silently.  The message
names the indicator (`indicator_<event>`) and its value.

**Falls.** A terminal event (a fall, a walker that stopped, a ball at rest) freezes the model: all
derivatives become zero and no event fires afterwards.  The importer is told: in Model Exchange
`fmi2NewDiscreteStates`/`fmi3UpdateDiscreteStates` set `terminateSimulation`; in FMI 3.0
Co-Simulation `fmi3DoStep` sets `terminateSimulation`; in FMI 2.0 Co-Simulation
`fmi2GetBooleanStatus(fmi2Terminated)` becomes true (a choice: `fmi2DoStep` still returns `fmi2OK`
rather than `fmi2Discard`, and the frozen model may be stepped on to the stop time, so an importer
that never asks keeps the results it got before).  A `logEvents` message says so too.

**Logging.** `SetDebugLogging` switches the listed categories (`logEvents`, `logStatusError`,
`logStatusWarning`, `logStatusDiscard`; all of them for an empty list) on or off and refuses an
unknown name.  Errors and warnings are on from instantiation, `logEvents` with `loggingOn`.

**Linking.** A binary exports only the FMI API (hidden visibility), and every internal C name carries
the model identifier (`Rod_gl_advance`), so all FMUs can be loaded into one process (also with
`RTLD_GLOBAL`) and several source FMUs linked into one program (compile each with its
`FMI2_FUNCTION_PREFIX`/`FMI3_FUNCTION_PREFIX`, e.g. `-DFMI2_FUNCTION_PREFIX=Rod_`).

**Units** are defined from the models' unit strings with pint: valid unit names with their SI base
units, angles shown in degrees (`deg` display unit).  Counters and flags are Integer variables.

**Events.** `event_count` counts every event, `last_event_time` is the time of the last one and
`<state>_after_last_event` the state just after it: sampled at any interval, they give the exact
impact times and post-impact states (this is how the cross-check reads them).

**Cross-checked** against the Python reference simulator (scipy DOP853, rtol 1e-11) event by event,
in fmpy (FMI 2.0 and 3.0, ME and CS), libcosim (FMI 2.0 CS) and, where it is installed, fmi-sim
(FMI 2.0 and 3.0, ME and CS) (`results/fmu/<model>_fmpy.md`, `results/fmu/<model>_libcosim.md`,
`results/fmu/<model>_fmisim.md`).  Stated tolerances (event time s, post-event state relative
to max(1,|x|)): {tols}.  FMU relative tolerance: CS {cs}, fmpy ME (CVode) {me}.
Artefacts in the fmi-cross-check layout (`fmus/<fmi version>/{{me,cs}}/linux64/gaitlab/<version>/<Model>/`
with `<Model>.fmu`, `<Model>_ref.csv`, `<Model>_ref.opt`) are in `results/fmu/fmi-cross-check/`.
Both validators (`fmpy validate`, `fmutool -check`) report no problem, and an AddressSanitizer +
UndefinedBehaviorSanitizer build runs the cross-check and a leak check clean.

## Variables

"""


def variable_table(name: str) -> str:
    model = load_model(name)
    lines = [f"### {model_identifier(model)} (`{name}`): {model.description}", "",
             "| vr | name | causality | variability | type | unit | start | range | description |",
             "|---|---|---|---|---|---|---|---|---|"]
    for v in fmu_variables(model):
        if v.kind == "PARAM":
            par = model.parameter(v.name)
            rng = par.range_text()
        elif v.min is not None:
            rng = f"[{v.min:g}, {v.max:g}]"
        else:
            rng = ""
        start = "" if v.start is None else f"{v.start:g}"
        desc = v.description.replace("|", "\\|")
        lines.append(f"| {v.vr} | `{v.name}` | {v.causality} | {v.variability} | {v.type} | {v.unit} | {start} | "
                     f"{rng} | {desc} |")
    events = [f"* `{ev.name}`{' (terminal)' if ev.terminal else ''}: {ev.description}" for ev in model.events]
    return "\n".join(lines + ["", "Events:", "", *events, ""])


def render(models: list[str]) -> str:
    tols = "; ".join(f"{imp} {iface.upper()} {a:g} s, {b:g}" + ("" if n is None else f" (first {n} events)")
                     for (imp, iface), (a, b, n) in TOLERANCES.items())
    text = USAGE.format(euler=f"{EULER_STEP:g} s", tols=tols, cs=f"{FMU_TOLERANCE['cs']:g}",
                        me=f"{FMU_TOLERANCE['me']:g}")
    return text + "\n".join(variable_table(m) for m in models)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("models", nargs="*")
    ap.add_argument("--out", type=Path, required=True)
    args = ap.parse_args(argv)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(render(args.models or available_models()))
    print(args.out)
    return 0
