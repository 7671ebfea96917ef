"""The rod's hybrid dynamics against invariants and a second method."""
import math

import numpy as np
import pytest

from gaitlab.core.simulate import MAX_EVENTS, TERMINAL, Simulator
from gaitlab.rod import fixed_point
from gaitlab.rod import model as rod_model
from gaitlab.rod.returnmap import SimulatedMap, symbolic_jacobian

MODEL = rod_model.build_model()
SIM = Simulator(MODEL)
P = {p.name: p.default for p in MODEL.parameters}
PV = np.array(MODEL.parameter_vector())
D0 = np.array([0.0, 0.0, 1.0, 0.0])
RNG = np.random.default_rng(11)


def random_pre_impact_A():
    """A state with end A on the slope, moving towards it."""
    while True:
        th = RNG.uniform(-1.0, 1.0)
        v = RNG.uniform(-3, 3, size=2)
        w = RNG.uniform(-10, 10)
        half, phi = P["L"] / 2, th + P["gamma"]
        x = np.array([half * math.sin(phi), half * math.cos(phi), th, v[0], v[1], w])
        end_velocity = v - half * w * np.array([math.cos(phi), -math.sin(phi)])
        if -(end_velocity @ [math.sin(P["gamma"]), math.cos(P["gamma"])]) > 0.05:  # approaching
            return x


def angular_momentum_about(state, point):
    x, y, _, vx, vy, w = state
    return P["I"] * w - P["M"] * ((x - point[0]) * vy - (y - point[1]) * vx)


def kinetic(state):
    return 0.5 * P["M"] * (state[3] ** 2 + state[4] ** 2) + 0.5 * P["I"] * state[5] ** 2


@pytest.mark.parametrize("k", range(5))
def test_collision_conserves_angular_momentum_about_contact_and_loses_energy(k):
    x = random_pre_impact_A()
    contact = x[:2] - P["L"] / 2 * np.array([math.sin(x[2] + P["gamma"]), math.cos(x[2] + P["gamma"])])
    xp, dp = SIM.num.reset(0, 0.0, x, D0, PV)
    assert abs(angular_momentum_about(xp, contact) - angular_momentum_about(x, contact)) < 1e-9
    assert kinetic(xp) <= kinetic(x) + 1e-12
    u = np.array([math.sin(x[2] + P["gamma"]), math.cos(x[2] + P["gamma"])])
    assert xp[3:5] @ u == pytest.approx(-P["e"] * (x[3:5] @ u), abs=1e-12)  # (2)
    assert dp[0] == 1 and dp[2] == 1  # count, contact end


def test_energy_is_conserved_in_flight():
    tr = SIM.simulate([s.start for s in MODEL.states], PV, t_end=0.2, dt_out=0.01)
    assert not tr.events
    energy = [SIM.num.outputs(t, x, D0, PV)[3] for t, x in zip(tr.t, tr.x)]
    assert np.ptp(energy) < 1e-9


def test_closed_form_fixed_point_is_periodic_in_the_full_simulation():
    tr = SIM.simulate([s.start for s in MODEL.states], PV, max_events=4)
    assert tr.status == MAX_EVENTS
    cf = fixed_point.derive()
    T = fixed_point.evaluate(cf.flight_time, P)
    np.testing.assert_allclose(np.diff(tr.event_times()), T, rtol=1e-7)
    smap = SimulatedMap(P)
    xf = np.array(fixed_point.fixed_point(P))
    np.testing.assert_allclose(smap(xf), xf, rtol=1e-7, atol=1e-8)


@pytest.mark.parametrize("gamma_deg", [12.0, 30.0])
def test_finite_difference_jacobian_matches_symbolic(gamma_deg):
    par = dict(P, gamma=math.radians(gamma_deg))
    xf = np.array(fixed_point.fixed_point(par))
    smap = SimulatedMap(par)
    J_fd = smap.jacobian_fd(xf)
    J_sym = symbolic_jacobian(xf, smap.step(xf).flight_time, par)
    np.testing.assert_allclose(J_fd, J_sym, rtol=1e-5, atol=1e-6)


def test_newton_on_simulated_map_finds_closed_form_from_a_distance():
    xf = np.array(fixed_point.fixed_point(P))
    x, _ = SimulatedMap(P).newton(xf * np.array([1.02, 0.98, 1.0]))
    np.testing.assert_allclose(x, xf, rtol=1e-7, atol=1e-8)


def test_failed_running_terminates_instead_of_chattering():
    xf = np.array(fixed_point.fixed_point(P))
    xf[0] += 0.05
    tr = SIM.simulate(fixed_point.full_state(*xf, P), PV, max_events=200, max_interval=5.0)
    assert tr.status == TERMINAL
    assert len(tr.events) < 50


def test_parameter_out_of_range_names_value_and_range():
    with pytest.raises(ValueError, match=r"e = 1.5 is outside its valid range \(0.0, 1.0\)"):
        MODEL.parameter_vector({"e": 1.5})
    with pytest.raises(KeyError, match="unknown parameters"):
        MODEL.parameter_vector({"mass": 1.0})
