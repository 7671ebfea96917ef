"""The C layer under misuse: every bad call returns an error status and logs a
message naming the problem; FMU states round-trip (get/set and serialized);
Reset restores the start."""
from pathlib import Path

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE, defaultCallbacks
from fmpy.fmi3 import FMU3Slave

from gaitlab.fmi.build import cached_fmu
from gaitlab.fmi.registry import load_model


class Opened:
    """One CS instance of an FMI 2 or 3 FMU with its log messages captured."""

    def __init__(self, fmu, version, tmp):
        self.version = version
        self.md = read_model_description(str(fmu))
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.messages = []
        # extracted once per directory: overwriting a loaded binary would crash the process
        d = str(tmp) if (Path(tmp) / "modelDescription.xml").exists() else extract(str(fmu), unzipdir=str(tmp))
        kw = dict(guid=self.md.guid, unzipDirectory=d, modelIdentifier=self.md.coSimulation.modelIdentifier,
                  instanceName="robust")
        if version == 2:
            self.fmu = FMU2Slave(**kw)
            self.fmu.instantiate(callbacks=self._callbacks2())
        else:
            self.fmu = FMU3Slave(**kw)
            self.fmu.instantiate(logMessage=lambda env, status, cat, msg: self.messages.append(msg.decode()))

    def _callbacks2(self):
        def log(env, name, status, cat, msg):
            self.messages.append(msg.decode())
        self._keep = fmi2CallbackLoggerTYPE(log)
        cb = fmi2CallbackFunctions()
        cb.logger = self._keep
        cb.allocateMemory = defaultCallbacks.allocateMemory
        cb.freeMemory = defaultCallbacks.freeMemory
        return cb

    def init(self, t0=0.0):
        if self.version == 2:
            self.fmu.setupExperiment(startTime=t0)
            self.fmu.enterInitializationMode()
        else:
            self.fmu.enterInitializationMode(startTime=t0)
        self.fmu.exitInitializationMode()

    def set(self, name, value):
        (self.fmu.setReal if self.version == 2 else self.fmu.setFloat64)([self.vr[name]], [value])

    def get(self, names):
        """Values of Real and Integer variables (counters are Integers), in the order of ``names``."""
        ints = {v.name for v in self.md.modelVariables if v.type in ("Integer", "Int32")}
        get_real = self.fmu.getReal if self.version == 2 else self.fmu.getFloat64
        get_int = self.fmu.getInteger if self.version == 2 else self.fmu.getInt32
        return np.array([float((get_int if n in ints else get_real)([self.vr[n]])[0]) for n in names])

    def step(self, t, h):
        self.fmu.doStep(t, h)

    def get_state(self):
        return self.fmu.getFMUstate() if self.version == 2 else self.fmu.getFMUState()

    def set_state(self, s):
        (self.fmu.setFMUstate if self.version == 2 else self.fmu.setFMUState)(s)

    def serialize(self, s):
        return self.fmu.serializeFMUstate(s) if self.version == 2 else self.fmu.serializeFMUState(s)

    def deserialize(self, data):
        return self.fmu.deSerializeFMUstate(data) if self.version == 2 else self.fmu.deserializeFMUState(data)

    def free_state(self, s):
        (self.fmu.freeFMUstate if self.version == 2 else self.fmu.freeFMUState)(s)

    def close(self):
        self.fmu.freeInstance()


@pytest.fixture(params=[2, 3], ids=["fmi2", "fmi3"])
def fmu(request, tmp_path):
    f = Opened(cached_fmu(load_model("ball"), request.param), request.param, tmp_path)
    yield f
    f.close()


def test_parameter_outside_its_range(fmu):
    with pytest.raises(FMICallException):
        fmu.set("e", 1.5)
    assert any("parameter e = 1.5 is outside its valid range" in m for m in fmu.messages)
    with pytest.raises(FMICallException):
        fmu.set("e", 0.0)  # the open bound of (0, 1)
    with pytest.raises(FMICallException):
        fmu.set("g", float("nan"))
    fmu.set("e", 0.5)  # inside: accepted
    assert fmu.get(["e"])[0] == 0.5


def test_unknown_value_reference(fmu):
    with pytest.raises(FMICallException):
        (fmu.fmu.getReal if fmu.version == 2 else fmu.fmu.getFloat64)([9999])
    assert any("unknown value reference 9999" in m for m in fmu.messages)


def test_calls_in_the_wrong_state(fmu):
    with pytest.raises(FMICallException):
        fmu.step(0.0, 0.1)  # before initialization
    assert any("not allowed in state Instantiated" in m for m in fmu.messages)
    with pytest.raises(FMICallException):
        fmu.set("energy", 1.0)  # an output is not settable
    assert any("energy (value reference" in m and "is not settable" in m for m in fmu.messages)
    fmu.init()
    with pytest.raises(FMICallException):
        fmu.set("g", 5.0)  # a fixed parameter after initialization
    name = "fmi2SetReal" if fmu.version == 2 else "fmi3SetFloat64"
    assert any(f"{name}: not allowed in state StepMode" in m for m in fmu.messages)
    with pytest.raises(FMICallException):
        fmu.step(0.5, 0.1)  # communication point is not the FMU's time
    assert any("does not match" in m for m in fmu.messages)


def test_null_pointers(fmu):
    f = fmu.fmu
    raw = f.fmi2GetReal if fmu.version == 2 else f.fmi3GetFloat64
    args = (f.component, None, 1, None) if fmu.version == 2 else (f.component, None, 1, None, 1)
    with pytest.raises(FMICallException):
        raw(*args)
    assert any("null pointer" in m for m in fmu.messages)
    fmu.init()
    raw_step = f.fmi2DoStep if fmu.version == 2 else None
    if raw_step is None:
        with pytest.raises(FMICallException):
            f.fmi3DoStep(f.component, 0.0, 0.1, 1, None, None, None, None)
        assert any("fmi3DoStep: null pointer" in m for m in fmu.messages)


def test_state_round_trip_and_serialization(fmu):
    names = ["s", "n", "ds", "dn", "bounces", "last_event_time"]
    fmu.init()
    h, t = 0.05, 0.0
    for _ in range(20):
        fmu.step(t, h); t += h
    state = fmu.get_state()
    data = fmu.serialize(state)
    t_snap = t
    for _ in range(20):
        fmu.step(t, h); t += h
    first = fmu.get(names)
    # restore the snapshot and redo the same steps: identical values
    fmu.set_state(state)
    t = t_snap
    for _ in range(20):
        fmu.step(t, h); t += h
    assert np.array_equal(fmu.get(names), first)
    # a deserialized copy gives the same again
    copy = fmu.deserialize(bytes(data))
    fmu.set_state(copy)
    t = t_snap
    for _ in range(20):
        fmu.step(t, h); t += h
    assert np.array_equal(fmu.get(names), first)
    assert first[4] >= 2  # the window holds bounces
    fmu.free_state(state)
    fmu.free_state(copy)


def test_corrupt_serialized_state_is_rejected(fmu):
    fmu.init()
    state = fmu.get_state()
    data = bytearray(fmu.serialize(state))
    data[0] ^= 0xFF
    with pytest.raises(FMICallException):
        fmu.deserialize(bytes(data))
    assert any("not a state of model ball" in m for m in fmu.messages)
    with pytest.raises(FMICallException):
        fmu.deserialize(bytes(data[:-3]))
    fmu.free_state(state)


def test_reset_restores_start(fmu):
    fmu.init()
    start = fmu.get(["n", "dn"])
    for k in range(10):
        fmu.step(k * 0.1, 0.1)
    fmu.fmu.reset()
    fmu.init()
    assert np.array_equal(fmu.get(["n", "dn"]), start)


def test_reset_leaving_indicator_at_zero_misses_no_bounce(tmp_path):
    """A faulty reset (the ball left exactly on the slope, indicator 0) is warned
    about, and the wrapper still finds every later bounce (closed form)."""
    import dataclasses

    from gaitlab.fmi.examples import ball_impact_times, build_model, n

    model = build_model()
    bounce = model.events[model.event_index("bounce")]
    faulty = dataclasses.replace(bounce, reset={**bounce.reset, n: 0})
    bad_model = dataclasses.replace(model, events=[faulty if ev is bounce else ev for ev in model.events])
    f = Opened(cached_fmu(bad_model, 2), 2, tmp_path)
    f.init()
    t, h, times = 0.0, 0.01, []
    while t < 3.0:
        f.step(t, h)
        t += h
        tb, nb = f.get(["t_bounce", "bounces"])
        if nb > len(times):
            times.append(tb)
    f.close()
    exact = ball_impact_times(1.0, 0.0, 9.81, 0.2, 0.8, len(times))
    assert len(times) >= 5 and max(abs(a - b) for a, b in zip(times, exact)) < 1e-9
    assert any("is disarmed until it becomes positive" in m for m in f.messages)
