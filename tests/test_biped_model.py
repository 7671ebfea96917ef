"""Biped model: Euler-Lagrange (B.1), both impact maps (B.2), invariants, events, config."""
from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

from gaitlab.biped import dynamics as biped_dynamics
from gaitlab.biped import impact
from gaitlab.biped.fast import PARAM_NAMES, Biped
from gaitlab.biped.model import build_model, fmu_scenario, heel_strike_guard, heel_strike_indicator
from gaitlab.core.simulate import Simulator
from gaitlab.models import spec

P_NUM = spec("biped").parameter_values(PARAM_NAMES)  # Table 1 at psi = 3 deg, declared in biped/parameters.yaml
SUBS = {getattr(biped_dynamics, name): v for name, v in zip(PARAM_NAMES, P_NUM)}


def _random_states(n, seed=1):
    rng = np.random.default_rng(seed)
    return [np.array([rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4), rng.uniform(-2, 2), rng.uniform(-2, 2)])
            for _ in range(n)]


def test_euler_lagrange_matches_printed_3_8_to_3_10():
    M, C, G = biped_dynamics.euler_lagrange()
    Mp, Cp, Gp = biped_dynamics.printed_eom()
    assert sp.simplify(M - Mp) == sp.zeros(2, 2)
    assert sp.simplify(C - Cp) == sp.zeros(2, 2)
    assert sp.simplify(G - Gp) == sp.zeros(2, 1)
    # and the Christoffel form reproduces the raw Lagrange equations
    assert sp.simplify(biped_dynamics.lagrange_residual() - (M * biped_dynamics.ddq + C * biped_dynamics.dq + G)) == sp.zeros(2, 1)
    # passivity: dM/dt - 2C is skew-symmetric
    dM = sum((sp.diff(M, qi) * dqi for qi, dqi in zip(biped_dynamics.q, biped_dynamics.dq)), sp.zeros(2, 2))
    N = sp.simplify(dM - 2 * C)
    assert sp.simplify(N + N.T) == sp.zeros(2, 2)


def test_switching_surface_is_the_swing_foot_height():
    # (3.29)-(3.31): the foot's height above the slope is l * H(q)
    assert sp.simplify(biped_dynamics.swing_foot_clearance() - biped_dynamics.l * biped_dynamics.switching_function()) == 0


def test_momentum_matrices_Q_plus_printed_and_Q_minus_erratum():
    Qp, Qm = impact.momentum_matrices()
    Pp, Pm_text = impact.printed_momentum_matrices("text")
    _, Pm_matlab = impact.printed_momentum_matrices("matlab")
    assert sp.simplify(Qp - Pp) == sp.zeros(2, 2)
    # (3.17) as printed misses -p9 in Q-[1,1]; the MATLAB impact_map of Sec. 3.6 has it
    assert sp.simplify(Qm - Pm_matlab) == sp.zeros(2, 2)
    assert sp.simplify(Qm - Pm_text) == sp.Matrix([[-biped_dynamics.a * biped_dynamics.b * biped_dynamics.m, 0], [0, 0]])


def test_excess_coordinate_matrices_match_3_22_and_3_25():
    Mx, E = impact.excess_coordinates()
    l, q1, q2 = biped_dynamics.l, biped_dynamics.q1, biped_dynamics.q2
    k = biped_dynamics.mH * l + biped_dynamics.m * biped_dynamics.b + biped_dynamics.m * l
    Mx_printed = sp.Matrix([
        [biped_dynamics.mH * l**2 + biped_dynamics.m * biped_dynamics.b**2 + biped_dynamics.m * l**2, -biped_dynamics.m * biped_dynamics.a * l * sp.cos(q1 - q2), -sp.cos(q1) * k, -sp.sin(q1) * k],
        [-biped_dynamics.m * biped_dynamics.a * l * sp.cos(q1 - q2), biped_dynamics.m * biped_dynamics.a**2, biped_dynamics.m * biped_dynamics.a * sp.cos(q2), biped_dynamics.m * biped_dynamics.a * sp.sin(q2)],
        [-sp.cos(q1) * k, biped_dynamics.m * biped_dynamics.a * sp.cos(q2), 2 * biped_dynamics.m + biped_dynamics.mH, 0],
        [-sp.sin(q1) * k, biped_dynamics.m * biped_dynamics.a * sp.sin(q2), 0, 2 * biped_dynamics.m + biped_dynamics.mH]])
    E_printed = sp.Matrix([[-l * sp.cos(q1), l * sp.cos(q2), 1, 0], [-l * sp.sin(q1), l * sp.sin(q2), 0, 1]])
    assert sp.simplify(Mx - Mx_printed) == sp.zeros(4, 4)
    assert sp.simplify(E - E_printed) == sp.zeros(2, 4)


def _pre_impact_states(n):
    """States on the switching surface with the swing foot in front."""
    out = []
    for x in _random_states(n, seed=3):
        q1 = -abs(x[0]) - 0.1
        q2 = -q1 - 2 * P_NUM[-1]
        out.append(np.array([q1, q2, -abs(x[2]) - 0.5, x[3]]))
    return out


def test_two_impact_maps_agree():
    for x in _pre_impact_states(6):
        xa = impact.impact_map_momentum(x, P_NUM)
        xb, _ = impact.impact_map_excess(x, P_NUM)
        np.testing.assert_allclose(xa, xb, rtol=0, atol=1e-12)


def _angular_momentum_about(point, x, qa_is_stance=True):
    """Angular momentum of the three masses about ``point`` for state x (stance foot at the origin)."""
    pts = {k: sp.lambdify((biped_dynamics.q1, biped_dynamics.q2, biped_dynamics.a, biped_dynamics.b), v, "numpy") for k, v in biped_dynamics.points().items()}
    vel = {k: sp.lambdify((biped_dynamics.q1, biped_dynamics.q2, biped_dynamics.dq1, biped_dynamics.dq2, biped_dynamics.a, biped_dynamics.b),
                          v.jacobian(biped_dynamics.q) * biped_dynamics.dq, "numpy") for k, v in biped_dynamics.points().items()}
    masses = {"m1": 5.0, "hip": 10.0, "m2": 5.0}
    total = 0.0
    for k, mk in masses.items():
        r = np.ravel(pts[k](x[0], x[1], 0.5, 0.5)) - point
        v = np.ravel(vel[k](*x, 0.5, 0.5))
        total += mk * (r[0] * v[1] - r[1] * v[0])
    return total


def test_angular_momentum_about_impacting_foot_conserved():
    for x in _pre_impact_states(4):
        foot = np.ravel(sp.lambdify((biped_dynamics.q1, biped_dynamics.q2, biped_dynamics.a, biped_dynamics.b), biped_dynamics.points()["swing_foot"])(x[0], x[1], 0.5, 0.5))
        L_minus = _angular_momentum_about(foot, x)
        xp = impact.impact_map_momentum(x, P_NUM)
        # after relabelling the new stance foot (old swing foot) is the origin of the new frame
        L_plus = _angular_momentum_about(np.zeros(2), xp)
        assert L_plus == pytest.approx(L_minus, rel=1e-12, abs=1e-12)


def test_impulse_pushes_out_of_the_slope_and_new_foot_rests():
    normal = np.array([math.sin(P_NUM[-1]), math.cos(P_NUM[-1])])
    Mx, E = impact.excess_coordinates()
    E_num = sp.lambdify((biped_dynamics.q1, biped_dynamics.q2, biped_dynamics.a, biped_dynamics.b), E, "numpy")
    for x in _pre_impact_states(6):
        _, F = impact.impact_map_excess(x, P_NUM)
        assert F @ normal > 0
        # kinetic energy is lost at the (plastic) impact
        K = sp.lambdify((biped_dynamics.q1, biped_dynamics.q2, biped_dynamics.dq1, biped_dynamics.dq2, biped_dynamics.m, biped_dynamics.mH, biped_dynamics.a, biped_dynamics.b), biped_dynamics.kinetic_energy())
        xp = impact.impact_map_momentum(x, P_NUM)
        assert K(*xp, *P_NUM[:4]) < K(*x, *P_NUM[:4])
    assert E_num(0.1, -0.2, 0.5, 0.5).shape == (2, 4)


def test_energy_conserved_along_the_swing():
    B = Biped.default()
    x0 = build_model().states
    start = [s.start for s in x0]
    res = B.step(start, dense=True)
    energies = np.array([B.energy(x) for x in res.x])
    assert np.ptp(energies) < 1e-9 * abs(energies[0])


def test_heel_strike_indicator_positive_after_reset_and_guard_rejects_passing():
    model = build_model()
    ind = sp.lambdify(model.x + [biped_dynamics.psi], heel_strike_indicator())
    guard = sp.lambdify(model.x + [biped_dynamics.psi], heel_strike_guard())
    psi = P_NUM[-1]
    for x in _pre_impact_states(5):
        assert abs(ind(*x, psi)) < 1e-12 and guard(*x, psi) > 0
        xp = impact.impact_map_momentum(x, P_NUM)
        assert ind(*xp, psi) > 0.1
    # legs passing with s < 0: the crossing is rejected
    assert guard(-0.2, -0.2, -1.0, 1.0, psi) < 0


def test_core_simulator_and_fast_stepper_agree():
    model = build_model()
    start = [s.start for s in model.states]
    tr = Simulator(model).simulate(start, max_events=3, max_interval=6.0)
    strikes = [e for e in tr.events if e.name == "heel_strike"]
    fast = Biped.default().walk(start, 3)
    assert len(strikes) == 3
    for e, r in zip(strikes, np.cumsum([s.T for s in fast])):
        assert e.t == pytest.approx(r, abs=1e-8)
    assert tr.d_final[0] == 3  # step count
    assert tr.d_final[2] == pytest.approx(fast[-1].T, abs=1e-8)  # last step period


def test_fall_is_a_status_not_an_exception():
    model = build_model()
    # far too slow: the walker falls back (the hip reaches the slope)
    tr = Simulator(model).simulate([0.2, -0.3, 0.1, 0.0], t_end=20.0, max_interval=6.0)
    assert tr.status == "terminal" and tr.d_final[3] in (1.0, 2.0)
    res = Biped.default().step([0.2, -0.3, 0.1, 0.0])
    assert not res.ok and res.status in ("fall", "no_strike")


def test_fmu_scenario_shape():
    sc = fmu_scenario()
    assert sc["min_events"] >= 20 and set(sc["start"]) == {"q1", "q2", "dq1", "dq2"}
    assert sc["parameters"]["psi"] == pytest.approx(math.radians(3.0))


def test_bad_parameter_is_a_clear_error():
    model = build_model()
    with pytest.raises(ValueError, match=r"psi = -0.1 is outside its valid range \(0.0, 1.5707963267948966\)"):
        model.parameter_vector({"psi": -0.1})
    with pytest.raises(ValueError, match=r"m = 0.0 is outside"):
        Biped.default(m=0.0)


def test_config_out_of_range_names_key_value_and_range(tmp_path):
    import yaml

    from gaitlab.core.config import ConfigError, load
    cfg = yaml.safe_load(open("config/biped.yaml"))
    cfg["biped"]["parameters"] = {"psi": {"value": 2.0, "unit": "rad"}}
    path = tmp_path / "biped.yaml"
    path.write_text(yaml.safe_dump(cfg))
    with pytest.raises(ConfigError, match=r"biped\.parameters\.psi\.value = 2\.0 is outside its valid range \(0, 1\.5707963267948966\) rad"):
        load(path, "workflow/schemas/biped.schema.yaml", "biped")
