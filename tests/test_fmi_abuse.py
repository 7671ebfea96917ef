"""The real FMUs (rod, biped, hopper; FMI 2.0 and 3.0) attacked as a hostile importer would:
corrupt saved states word by word, non-finite, negative and past-stop-time steps, calls in
the wrong order, impossible starts, all six binaries in one process with RTLD_GLOBAL and two
source FMUs linked into one program.  Every refusal must come with a message; nothing may
crash or hang (the crash-prone runs happen in a child process)."""
import ctypes
import math
import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ElementTree
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException

from gaitlab.core.numeric import NumericModel
from gaitlab.fmi.build import cached_fmu
from gaitlab.fmi.codegen import LOG_CATEGORIES
from gaitlab.fmi.registry import available_models, load_model
from gaitlab.fmi.variables import closed_range

from test_fmi_robust import Opened

MODELS = available_models()
CASES = [(m, v) for m in MODELS for v in (2, 3)]
IDS = [f"{m}-fmi{v}" for m, v in CASES]


@pytest.fixture(params=CASES, ids=IDS)
def real(request, tmp_path):
    name, version = request.param
    f = Opened(cached_fmu(load_model(name), version), version, tmp_path)
    f.name = name
    yield f
    f.close()


FUZZ = textwrap.dedent('''
    import sys, numpy as np
    sys.path.insert(0, sys.argv[3])
    from test_fmi_robust import Opened
    from fmpy.fmi1 import FMICallException
    fmu, version, tmp = sys.argv[1], int(sys.argv[2]), sys.argv[4]
    ref = Opened(fmu, version, tmp)
    ref.init()
    t = 0.0
    for _ in range(20):                      # past the first events
        ref.step(t, 0.05); t += 0.05
    data = bytes(ref.serialize(ref.get_state()))
    names = [v.name for v in ref.md.modelVariables]
    modes = set(range(-1000, 1000))
    refused = accepted = 0
    for k in range(0, len(data) - 3, 4):
        bad = bytearray(data)
        bad[k:k + 4] = (0x7fffffff).to_bytes(4, "little")
        f = Opened(fmu, version, tmp)
        try:
            s = f.deserialize(bytes(bad))
        except FMICallException:
            assert any("corrupt state" in m or "not a state of model" in m for m in f.messages), f.messages[-1:]
            refused += 1
            f.close()
            continue
        accepted += 1
        f.set_state(s)
        values = f.get(names)                # the reported crash: getInteger(mode) after a corrupt mode
        assert np.all(np.isfinite(values))
        try:
            now = f.get(["time"])[0]
            f.step(now, 0.01)
        except FMICallException:
            pass                             # refusing to go on is fine; crashing or hanging is not
        f.free_state(s)
        f.close()
    print(refused, accepted, len(data) // 4)
''')


@pytest.mark.parametrize("name, version", CASES, ids=IDS)
def test_corrupt_state_fuzzing_word_by_word(name, version, tmp_path):
    """Every 32-bit word of a saved state in turn set to 0x7fffffff: each result is refused with a
    message or, if it still describes a valid state (a changed mantissa, padding), runs."""
    import os

    script = tmp_path / "fuzz.py"
    script.write_text(FUZZ)
    fmu = cached_fmu(load_model(name), version)
    res = subprocess.run([sys.executable, str(script), str(fmu), str(version), os.path.dirname(__file__),
                          str(tmp_path)], capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, res.stderr[-3000:]
    refused, accepted, words = map(int, res.stdout.split())
    assert refused + accepted == words
    assert refused > words // 4  # magic, GUID, flags, mode, high words of doubles, ...


def test_a_corrupt_mode_is_refused(real):
    """The issue's reproduction: the int `mode` of a saved state overwritten with 0x7fffffff."""
    real.init()
    data = bytearray(real.serialize(real.get_state()))
    mode_value = int(real.get(["mode"])[0])
    # locate the mode word: the only int32 equal to the mode index whose change alters the read-back mode
    for k in range(0, len(data) - 3, 4):
        bad = bytearray(data)
        bad[k:k + 4] = (0x7fffffff).to_bytes(4, "little")
        try:
            s = real.deserialize(bytes(bad))
        except FMICallException:
            continue
        real.set_state(s)
        assert real.get(["mode"])[0] == mode_value  # whatever was accepted left the mode valid
        real.free_state(s)
    assert any("invalid mode" in m for m in real.messages)


@pytest.mark.parametrize("h", [math.inf, -math.inf, math.nan, -0.1])
def test_non_finite_and_negative_steps_are_refused(real, h):
    real.init()
    with pytest.raises(FMICallException):
        real.step(0.0, h)
    assert any("invalid communication step" in m for m in real.messages)
    real.step(0.0, 0.01)  # the FMU is still usable
    assert real.get(["time"])[0] == pytest.approx(0.01, abs=1e-15)


def test_steps_past_the_stop_time_are_refused(real):
    fmu = real.fmu
    if real.version == 2:
        fmu.setupExperiment(startTime=0.0, stopTime=0.1)
        fmu.enterInitializationMode()
    else:
        fmu.enterInitializationMode(startTime=0.0, stopTime=0.1)
    fmu.exitInitializationMode()
    t = 0.0
    for _ in range(10):  # exactly to the stop time in rounded steps: accepted
        real.step(t, 0.01)
        t += 0.01
    with pytest.raises(FMICallException):
        real.step(t, 0.01)
    assert any("goes past the stop time 0.10000000000000001" in m for m in real.messages)


def test_calls_in_the_wrong_order(real):
    """Entry points called outside their phases: an error naming the function and the phase."""
    f, v = real.fmu, real.version
    with pytest.raises(FMICallException):
        f.exitInitializationMode()  # before EnterInitializationMode
    assert any(f"fmi{v}ExitInitializationMode: not allowed in state Instantiated" in m for m in real.messages)
    real.init()
    with pytest.raises(FMICallException):
        f.enterInitializationMode() if v == 2 else f.enterInitializationMode(startTime=0.0)  # twice
    assert any("EnterInitializationMode: not allowed in state StepMode" in m for m in real.messages)
    enter_event_mode = getattr(f.dll, f"fmi{v}EnterEventMode")  # a ME call on a CS instance
    assert enter_event_mode(ctypes.c_void_p(f.component)) == 3  # fmi2Error / fmi3Error
    assert any(f"fmi{v}EnterEventMode: not allowed in state StepMode" in m for m in real.messages)
    f.terminate()
    with pytest.raises(FMICallException):
        real.step(0.0, 0.01)  # after Terminate
    assert any("DoStep: not allowed in state Terminated" in m for m in real.messages)
    f.reset()  # Reset goes back to Instantiated, from where all is allowed again
    real.init()
    real.step(0.0, 0.01)


def test_set_debug_logging_honours_its_categories(real):
    fn = real.fmu.setDebugLogging
    with pytest.raises(FMICallException):
        fn(True, ["logEvents", "logNoSuchThing"])
    assert any('unknown log category "logNoSuchThing"; the categories are ' + ", ".join(LOG_CATEGORIES) in m
               for m in real.messages)
    fn(True, ["logEvents"])
    real.init()
    t = 0.0
    for _ in range(40):
        real.step(t, 0.05)
        t += 0.05
    events = [m for m in real.messages if m.startswith("event ")]
    assert len(events) == int(real.get(["event_count"])[0]) > 0
    fn(False, ["logEvents"])
    for _ in range(20):
        real.step(t, 0.05)
        t += 0.05
    assert len([m for m in real.messages if m.startswith("event ")]) == len(events)


def test_exported_ranges_are_exactly_the_accepted_ones(real):
    """For every parameter bound: the exported min/max is accepted, the next double outside refused."""
    model = load_model(real.name)
    exported = {v.name: v for v in real.md.modelVariables if v.causality == "parameter"}
    checked = 0
    for par in model.parameters:
        lo, hi = closed_range(par)
        var = exported[par.name]
        for bound, attr, outward in ((lo, "min", -math.inf), (hi, "max", math.inf)):
            if bound is None:
                assert getattr(var, attr) is None
                continue
            assert float(getattr(var, attr)) == bound
            real.set(par.name, bound)
            assert real.get([par.name])[0] == bound
            with pytest.raises(FMICallException):
                real.set(par.name, math.nextafter(bound, outward))
            assert any(f"parameter {par.name} = " in m and m.endswith(f"valid range {par.range_text()}")
                       for m in real.messages)
            checked += 1
    assert checked > 0
    assert not any("no upper bound" in m for m in real.messages)


def test_model_description_header_units_and_counters(real):
    with zipfile.ZipFile(cached_fmu(load_model(real.name), real.version)) as zf:
        text = zf.read("modelDescription.xml").decode()
    root = ElementTree.fromstring(text)
    for attr in ("version", "author", "license", "copyright", "generationDateAndTime"):
        assert root.get(attr), attr
    assert "Unit_" not in text
    units = {u.get("name"): u for u in root.find("UnitDefinitions")}
    for u in units.values():
        assert u.find("BaseUnit") is not None
    assert units["rad"].find("DisplayUnit").get("name") == "deg"
    assert float(units["rad"].find("DisplayUnit").get("factor")) == pytest.approx(180 / math.pi, rel=1e-15)
    model = load_model(real.name)
    counters = {d.name for d in model.discretes if d.integer}
    assert counters
    types = {v.name: v.type for v in real.md.modelVariables}
    assert all(types[c] in ("Integer", "Int32") for c in counters)


#: a start state the model cannot be in, per model, and the event whose indicator it violates
IMPOSSIBLE = {"rod": ({"y": -1.0}, None), "biped": ({"q1": 2.5}, "fall"), "hopper": ({"y": 0.1}, "touchdown")}


def test_impossible_starts_are_refused_naming_the_indicator(real):
    model = load_model(real.name)
    start, event = IMPOSSIBLE[real.name]
    # the independent check: the Python model says this start has an active indicator <= 0
    num = NumericModel(model)
    x0 = np.array([start.get(s.name, s.start) for s in model.states])
    d0 = np.array([d.start for d in model.discretes])
    p = np.asarray(model.parameter_vector())
    z = [num.indicator(i, 0.0, x0, d0, p) for i in range(len(model.events))]
    bad = [ev.name for i, ev in enumerate(model.events) if ev.active_in(model.start_mode) and z[i] <= 0]
    assert bad and (event is None or event in bad)
    for k, val in start.items():
        real.set(k, val)
    with pytest.raises(FMICallException):
        real.init()
    assert any(f"impossible start: the event indicator indicator_{bad[0]} = " in m for m in real.messages)


def test_the_default_start_is_possible(real):
    real.init()  # every model's own start passes the check
    real.step(0.0, 0.1)


def test_the_stall_timer_counts_from_the_start_time(tmp_path):
    """With startTime = 10 the biped's time of the last strike starts at 10, so the stall
    indicator (t_last_strike + MAX_STEP_TIME - t) starts at MAX_STEP_TIME, not at -5."""
    from gaitlab.biped.model import MAX_STEP_TIME
    from gaitlab.core.simulate import Simulator

    model = load_model("biped")
    for version in (2, 3):
        f = Opened(cached_fmu(model, version), version, tmp_path / f"fmi{version}")
        f.init(t0=10.0)
        t_strike, stall = f.get(["t_last_strike", "indicator_stall"])
        assert t_strike == 10.0 and stall == MAX_STEP_TIME
        f.close()
    # the Python reference agrees (d0 None: the timer's start value is t0)
    tr = Simulator(model).simulate([s.start for s in model.states], model.parameter_vector(), t0=10.0, t_end=10.01)
    assert tr.d[0][[d.name for d in model.discretes].index("t_last_strike")] == 10.0


def test_a_fall_is_signalled_to_the_importer(tmp_path):
    """The ball's terminal event (it comes to rest) reaches the importer: FMI 2 CS through
    fmi2Terminated, FMI 3 CS through doStep's terminateSimulation, ME through the event info."""
    from fmpy.fmi2 import fmi2Terminated

    model = load_model("ball")
    start = {"n": 1e-4, "dn": -0.01}  # slower than v_rest: it rests at the first contact
    for version in (2, 3):
        f = Opened(cached_fmu(model, version), version, tmp_path / f"cs{version}")
        for k, v in start.items():
            f.set(k, v)
        f.init()
        flags = []
        for k in range(10):
            if version == 2:
                f.fmu.doStep(k * 0.01, 0.01)
                flags.append(f.fmu.getBooleanStatus(fmi2Terminated))
            else:
                flags.append(f.fmu.doStep(k * 0.01, 0.01)[1])
        assert flags[0] is not True and all(flags[1:]) or all(flags)  # true from the step of the fall on
        assert f.get(["resting"])[0] == 1
        f.close()
    # ME: the event update of the fall says terminateSimulation
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Model
    from fmpy.fmi3 import FMU3Model

    for version in (2, 3):
        fmu = cached_fmu(model, version)
        md = read_model_description(str(fmu))
        vr = {v.name: v.valueReference for v in md.modelVariables}
        kw = dict(guid=md.guid, unzipDirectory=extract(str(fmu), unzipdir=str(tmp_path / f"me{version}")),
                  modelIdentifier=md.modelExchange.modelIdentifier, instanceName="me")
        m = (FMU2Model if version == 2 else FMU3Model)(**kw)
        m.instantiate()
        (m.setReal if version == 2 else m.setFloat64)([vr["n"], vr["dn"]], [start["n"], start["dn"]])
        if version == 2:
            m.setupExperiment(startTime=0.0)
            m.enterInitializationMode()
        else:
            m.enterInitializationMode(startTime=0.0)
        m.exitInitializationMode()
        terminate = False
        m.enterContinuousTimeMode()
        x, dx = np.zeros(4), np.zeros(4)
        xp, dxp = (ctypes.c_double * 4)(), (ctypes.c_double * 4)()
        for k in range(1, 200):
            m.getContinuousStates(xp, 4)
            m.getDerivatives(dxp, 4) if version == 2 else m.getContinuousStateDerivatives(dxp, 4)
            x[:], dx[:] = xp, dxp
            x += 1e-4 * dx
            m.setTime(k * 1e-4)
            m.setContinuousStates((ctypes.c_double * 4)(*x), 4)
            enter = m.completedIntegratorStep()[0]
            if enter:
                m.enterEventMode()
                if version == 2:
                    terminate = bool(m.newDiscreteStates()[1])  # (newDiscreteStatesNeeded, terminateSimulation, ...)
                else:
                    terminate = bool(m.updateDiscreteStates()[1])
                break
        assert terminate
        m.terminate()
        m.freeInstance()


ALL_SIX = textwrap.dedent('''
    import ctypes, sys, json
    sys.path.insert(0, sys.argv[1])
    from test_fmi_robust import Opened
    from fmpy import extract
    fmus = sys.argv[3:]
    import tempfile
    if sys.argv[2] == "global":   # every binary loaded RTLD_GLOBAL before any is used
        import glob
        for i, f in enumerate(fmus):
            d = extract(f, unzipdir=tempfile.mkdtemp())
            for so in glob.glob(f"{d}/binaries/*/*.so"):
                ctypes.CDLL(so, mode=ctypes.RTLD_GLOBAL)
    out = {}
    for f in fmus:
        version = 3 if "fmi3" in f else 2
        o = Opened(f, version, tempfile.mkdtemp())
        o.init()
        t = 0.0
        for _ in range(30):
            o.step(t, 0.05); t += 0.05
        names = [v.name for v in o.md.modelVariables if v.causality == "output"]
        out[f] = o.get(names).tolist()
        o.close()
    print(json.dumps(out))
''')


def test_all_six_fmus_in_one_process_with_rtld_global(tmp_path):
    """Loaded together with RTLD_GLOBAL, every FMU gives exactly what it gives alone; each
    binary exports only the FMI API."""
    import json
    import os

    fmus = [str(cached_fmu(load_model(m), v)) for m, v in CASES]
    assert len(fmus) == 6
    for f in fmus:
        with zipfile.ZipFile(f) as zf:
            (so,) = [n for n in zf.namelist() if n.endswith(".so")]
            (tmp_path / "so").write_bytes(zf.read(so))
        syms = subprocess.run(["nm", "-D", "--defined-only", str(tmp_path / "so")], capture_output=True, text=True,
                              check=True).stdout.split("\n")
        names = [ln.split()[-1] for ln in syms if ln.strip()]
        assert names and all(n.startswith(("fmi2", "fmi3")) for n in names), [n for n in names if n[:3] != "fmi"]
    script = tmp_path / "six.py"
    script.write_text(ALL_SIX)
    here = os.path.dirname(__file__)
    runs = {}
    for how in ("global", "local"):
        res = subprocess.run([sys.executable, str(script), here, how, *fmus], capture_output=True, text=True,
                             timeout=600)
        assert res.returncode == 0, res.stderr[-3000:]
        runs[how] = json.loads(res.stdout)
    alone = {}
    for f in fmus:  # each in a process of its own
        res = subprocess.run([sys.executable, str(script), here, "local", f], capture_output=True, text=True,
                             timeout=600)
        assert res.returncode == 0, res.stderr[-3000:]
        alone.update(json.loads(res.stdout))
    assert runs["global"] == runs["local"] == alone


LINK_MAIN = textwrap.dedent('''
    #include <stdio.h>
    #include "fmi2Functions.h"
    #define DECL(P) \\
        fmi2Component P##_fmi2Instantiate(fmi2String, fmi2Type, fmi2String, fmi2String, const fmi2CallbackFunctions *, \\
                                          fmi2Boolean, fmi2Boolean); \\
        fmi2Status P##_fmi2SetupExperiment(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real); \\
        fmi2Status P##_fmi2EnterInitializationMode(fmi2Component); \\
        fmi2Status P##_fmi2ExitInitializationMode(fmi2Component); \\
        fmi2Status P##_fmi2DoStep(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean); \\
        fmi2Status P##_fmi2GetInteger(fmi2Component, const fmi2ValueReference[], size_t, fmi2Integer[]); \\
        void P##_fmi2FreeInstance(fmi2Component);
    DECL(A) DECL(B)
    static void logger(fmi2ComponentEnvironment e, fmi2String n, fmi2Status s, fmi2String c, fmi2String m, ...)
    { (void)e; (void)n; (void)s; (void)c; fprintf(stderr, "%s\\n", m); }
    #define RUN(P, GUID, VR) do { \\
        fmi2CallbackFunctions cb = {logger, 0, 0, 0, 0}; \\
        fmi2Component c = P##_fmi2Instantiate("x", fmi2CoSimulation, GUID, "", &cb, 0, 0); \\
        if (!c) return 1; \\
        P##_fmi2SetupExperiment(c, 0, 0, 0, 0, 0); P##_fmi2EnterInitializationMode(c); \\
        if (P##_fmi2ExitInitializationMode(c)) return 2; \\
        for (int k = 0; k < 40; k++) if (P##_fmi2DoStep(c, k * 0.05, 0.05, 1)) return 3; \\
        fmi2ValueReference vr = VR; fmi2Integer n = -1; P##_fmi2GetInteger(c, &vr, 1, &n); \\
        printf("%d\\n", n); P##_fmi2FreeInstance(c); } while (0)
    int main(void) { RUN(A, A_GUID, A_VR); RUN(B, B_GUID, B_VR); return 0; }
''')


def test_two_source_fmus_link_into_one_program(tmp_path):
    """Rod's and Biped's sources, compiled with their FMI2_FUNCTION_PREFIX (as FMI 2.0 asks of
    a source FMU) against the standard FMI 2.0 headers (fmpy's copy drops the prefix; the
    fmu-manipulation-toolbox ships the standard ones), link into one program with no duplicate
    symbol; each counts the events it counts when run alone in its own binary."""
    import fmu_manipulation_toolbox

    headers = f"-I{Path(fmu_manipulation_toolbox.__file__).parent / 'resources' / 'fmi'}"

    objs, defs, alone = [], [], []
    for tag, name in (("A", "rod"), ("B", "biped")):
        fmu = cached_fmu(load_model(name), 2)
        src = tmp_path / name
        with zipfile.ZipFile(fmu) as zf:
            zf.extractall(src)
            root = ElementTree.fromstring(zf.read("modelDescription.xml"))
        files = [f.get("name") for f in root.find("CoSimulation").find("SourceFiles")]
        for f in files:
            obj = tmp_path / f"{name}_{f}.o"
            subprocess.run(["cc", "-std=c99", "-c", f"-DFMI2_FUNCTION_PREFIX={tag}_", headers,
                            f"-I{src / 'sources'}", str(src / "sources" / f), "-o", str(obj)], check=True)
            objs.append(str(obj))
        vr = next(v for v in root.find("ModelVariables") if v.get("name") == "event_count").get("valueReference")
        defs += [f'-D{tag}_GUID="{root.get("guid")}"', f"-D{tag}_VR={vr}"]
        o = Opened(fmu, 2, tmp_path / f"alone_{name}")
        o.init()
        for k in range(40):
            o.step(k * 0.05, 0.05)
        alone.append(int(o.get(["event_count"])[0]))
        o.close()
    main = tmp_path / "main.c"
    main.write_text(LINK_MAIN)
    exe = tmp_path / "both"
    res = subprocess.run(["cc", "-std=c99", headers, *defs, str(main), *objs, "-o", str(exe), "-lm"],
                         capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    run = subprocess.run([str(exe)], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert [int(v) for v in run.stdout.split()] == alone and min(alone) > 0
