"""Both engines, one answer: the Python reference and the generated C agree on every model.

The shared test set: for each model, section points near its fixed point (the rod's
closed-form one, the biped's Table 1 gait at 3 deg, the hopper's hand-checked hold
gait) and one multi-event run from the model's FMU scenario.  Tolerances (issue 9
item 5): event times <= 1e-9 s, post-event states <= 1e-8, at the common defaults
rtol = 1e-11, atol = 1e-12 (the C solver is a 5(4) pair, the reference DOP853: the
agreement is a measurement of two integrators, not of one against itself).
"""
from __future__ import annotations

import inspect
import math

import numpy as np
import pytest

from gaitlab.biped import returnmap as biped_returnmap
from gaitlab.biped.fast import Biped
from gaitlab.biped.search import grid_params
from gaitlab.core.engine import engine
from gaitlab.core.simulate import DEFAULTS, Simulator
from gaitlab.core.status import Status
from gaitlab.fmi.capi import CModel
from gaitlab.fmi.crosscheck import start_vectors
from gaitlab.fmi.registry import load_model, scenario
from gaitlab.hopper.poincare import FullHopper
from gaitlab.models import spec
from gaitlab.rod import fixed_point
from gaitlab.rod.returnmap import SimulatedMap

T_TOL, X_TOL = 1e-9, 1e-8
OFFSETS = [np.zeros(3), np.array([1e-3, -2e-3, 1e-3]), np.array([-5e-3, 4e-3, -3e-3])]


def _rod_maps():
    model = load_model("rod")
    params = {p.name: p.default for p in model.parameters}
    x = np.array(fixed_point.fixed_point(params))
    return [SimulatedMap(params, engine=e).map for e in ("python", "c")], [x * (1 + o) for o in OFFSETS]


def _biped_maps():
    gait = spec("biped").data()["stable_gait"]
    P3 = grid_params({})  # Table 1 at the stable gait's slope
    assert P3[-1] == gait["psi"]
    y = biped_returnmap.read(gait["x_plus"])
    return [biped_returnmap.core_map(Biped(*P3), e) for e in ("python", "c")], [y + o for o in OFFSETS]


def _hopper_maps():
    par = dict(Kf1=4.0, Kf2=1.0, Kf3=0.4, Kf4=1.3, cf3=-0.3, dd0=1.2)
    z = np.array([0.0, 0.0, 0.3, 1.2])
    starts = [z + np.append(o, 0.0) for o in OFFSETS] + [z + np.array([0.0, 0.02, 0.0, -0.01])]
    return [FullHopper(par, engine=e).map for e in ("python", "c")], starts


MAPS = {"rod": _rod_maps, "biped": _biped_maps, "hopper": _hopper_maps}


@pytest.mark.parametrize("name", list(MAPS))
def test_return_maps_of_both_engines_agree(name):
    (py, c), starts = MAPS[name]()
    assert (py.engine_name, c.engine_name) == ("python", "c")
    for y in starts:
        y_py, _, tr_py = py.step(y)
        y_c, _, tr_c = c.step(y)
        assert [e.name for e in tr_py.events] == [e.name for e in tr_c.events]
        for a, b in zip(tr_py.events, tr_c.events):
            assert abs(a.t - b.t) <= T_TOL, (name, y, a.name)
            assert np.max(np.abs(a.x_plus - b.x_plus)) <= X_TOL, (name, y, a.name)
            assert np.array_equal(a.d_minus, b.d_minus) or np.max(np.abs(a.d_minus - b.d_minus)) <= X_TOL
            assert (a.mode_before, a.mode_after) == (b.mode_before, b.mode_after)
        assert np.max(np.abs(y_py - y_c)) <= X_TOL


@pytest.mark.parametrize("name", list(MAPS))
def test_scenario_runs_of_both_engines_agree(name):
    model, sc = load_model(name), scenario(name)
    x0, d0, p = start_vectors(model, sc)
    runs = [engine(model, e).simulate(x0, p, d0=d0, t_end=float(sc["stop_time"])) for e in ("python", "c")]
    py, c = runs
    assert py.status == c.status == Status.OK
    assert len(py.events) == len(c.events) >= sc["min_events"]
    assert [e.name for e in py.events] == [e.name for e in c.events]
    assert np.max(np.abs(py.event_times() - c.event_times())) <= T_TOL
    assert np.max(np.abs(py.event_states("x_plus") - c.event_states("x_plus"))) <= X_TOL
    assert np.max(np.abs(py.x_final - c.x_final)) <= X_TOL and py.t_final == c.t_final


def test_fixed_points_of_both_engines_agree_on_the_biped():
    (py, c), starts = _biped_maps()
    y_py = py.fixed_point(starts[1], 1e-6, tol=1e-10).x
    y_c = c.fixed_point(starts[1], 1e-6, tol=1e-10).x
    # the gait found by the VHC search (config) is the fixed point of both
    assert np.max(np.abs(y_py - starts[0])) < 1e-8 and np.max(np.abs(y_c - starts[0])) < 1e-8


def test_same_signature_and_defaults():
    ref = inspect.signature(Simulator.simulate).parameters
    cap = inspect.signature(CModel.simulate).parameters
    for k, v in cap.items():
        assert k in ref, k
        assert v.default == ref[k].default, k
    assert DEFAULTS == {"t_end": math.inf, "rtol": 1e-11, "atol": 1e-12}


def test_max_interval_and_max_events_in_the_c_engine():
    model = load_model("biped")
    cm = engine(model, "c")
    x0 = [s.start for s in model.states]
    tr = cm.simulate(x0, max_events=3)
    assert tr.status == Status.MAX_EVENTS and len(tr.events) == 3
    # a time limit shorter than one step: no event within it
    short = cm.simulate(x0, max_interval=1e-3)
    ref = engine(model, "python").simulate(x0, max_interval=1e-3)
    assert short.status == ref.status == Status.NO_EVENT and not short.events
    assert abs(short.t_final - ref.t_final) <= T_TOL


def test_bad_engine_and_unbounded_runs_are_refused():
    model = load_model("rod")
    with pytest.raises(ValueError, match="engine = 'fortran' is not one of"):
        engine(model, "fortran")
    for name in ("python", "c"):
        with pytest.raises(ValueError, match="finite t_end, max_events or max_interval"):
            engine(model, name).simulate([s.start for s in model.states])
        with pytest.raises(ValueError, match="max_events = -1 must be an integer >= 0"):
            engine(model, name).simulate([s.start for s in model.states], max_events=-1)
