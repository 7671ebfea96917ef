"""Hopper model: Lagrange equations, energy balance, touch-down and lift-off maps."""
import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from gaitlab.core.numeric import NumericModel
from gaitlab.core.simulate import Simulator
from gaitlab.hopper import dynamics as hopper_dynamics
from gaitlab.hopper import model as hopper_model
from gaitlab.models import spec

# Table 1, declared in hopper/parameters.yaml
PAR = {getattr(hopper_dynamics, k): v for k, v in spec("hopper").parameter_defaults().items() if k in ("m1", "m2", "J1", "J2", "l0", "l1", "K", "g")}
RC0 = float(hopper_dynamics.r_c0.subs(PAR))


def test_stance_energy_rate_is_input_power():
    """dE/dt along the Lagrange equations = tau2 th2dot + f ddot (symbolic)."""
    lag = hopper_dynamics.stance()
    qdd = lag.mass.LUsolve(lag.rhs)
    E = lag.energy
    dE = sum(sp.diff(E, q) * dq for q, dq in zip(lag.q, lag.dq)) + sum(sp.diff(E, dq) * a for dq, a in zip(lag.dq, qdd))
    assert sp.simplify(dE - (hopper_dynamics.tau2 * hopper_dynamics.dth2 + hopper_dynamics.f * hopper_dynamics.dd)) == 0


def test_stance_energy_balance_numeric():
    """Integrated: E(T) - E(0) equals the work of a time-varying torque and thrust."""
    lag = hopper_dynamics.stance()
    s = list(lag.q) + list(lag.dq)
    tt = sp.Symbol("tt")
    u = {hopper_dynamics.tau2: 3 * sp.sin(7 * tt), hopper_dynamics.f: 40 + 20 * sp.cos(11 * tt)}
    qdd = lag.mass.subs(PAR).LUsolve(lag.rhs.subs(PAR).subs(u))
    acc = sp.lambdify((tt, s), list(qdd))
    power = sp.lambdify((tt, s), (u[hopper_dynamics.tau2] * hopper_dynamics.dth2 + u[hopper_dynamics.f] * hopper_dynamics.dd))
    energy = sp.lambdify([s], lag.energy.subs(PAR))

    def rhs(t, z):
        return [*z[3:6], *acc(t, z[:6]), power(t, z[:6])]

    z0 = [0.1, 0.2, 0.27, 0.5, -0.3, -1.0, 0.0]
    sol = solve_ivp(rhs, (0, 0.15), z0, method="DOP853", rtol=1e-11, atol=1e-12)
    zT = sol.y[:, -1]
    assert energy(zT[:6]) - energy(z0[:6]) == pytest.approx(zT[6], abs=1e-8)
    assert abs(zT[6]) > 0.5  # the inputs did real work


def test_flight_angular_momentum_about_com_conserved():
    """Eq. (4): I_f th1dd + J2 th2dd = 0 for any joint torque."""
    lag = hopper_dynamics.flight()
    qdd = lag.mass.LUsolve(lag.rhs)
    assert sp.simplify(hopper_dynamics.I_f * qdd[0] + hopper_dynamics.J2 * qdd[1]) == 0
    assert sp.simplify(qdd[3] + hopper_dynamics.g) == 0 and sp.simplify(qdd[2]) == 0


def _num():
    model = hopper_model.build_model()
    return model, NumericModel(model), np.array(model.parameter_vector())


def test_touchdown_conserves_angular_momentum_about_toe():
    model, num, p = _num()
    i = model.event_index("touchdown")
    rng = np.random.default_rng(4)
    Lf = sp.lambdify((model.x, sp.Symbol("xt")), hopper_dynamics.angular_momentum_about_toe_flight(sp.Symbol("xt")).subs(PAR))
    Ls = sp.lambdify([model.x], hopper_dynamics.angular_momentum_about_toe_stance().subs(PAR))
    for _ in range(5):
        th1 = rng.uniform(-0.3, 0.3)
        x = np.array([0.3, RC0 * np.cos(th1), th1, rng.uniform(-0.4, 0.4), 0.291,
                      rng.uniform(-1, 1), -rng.uniform(0.5, 2), rng.uniform(-2, 2), rng.uniform(-1, 1), 0.0, 0.0])
        d = np.array([v.start for v in model.discretes])
        xp, dp = num.reset(i, 1.0, x, d, p)
        toe = dp[[v.name for v in model.discretes].index("toe_x")]
        assert Ls(xp) == pytest.approx(Lf(x, toe), rel=1e-12, abs=1e-12)
        # toe position: COM minus r_c0 along the leg
        assert toe == pytest.approx(x[0] - float(hopper_dynamics.r_c0.subs(PAR)) * np.sin(th1), abs=1e-12)
        # radial velocity kept, angles kept
        assert xp[9] == pytest.approx(np.sin(th1) * x[5] + np.cos(th1) * x[6], abs=1e-12)
        assert xp[2] == x[2] and xp[3] == x[3] and xp[8] == x[8]


def test_touchdown_loses_energy_and_liftoff_keeps_it():
    """Plastic touch-down dissipates; lift-off at d = l0 is continuous in energy and COM motion."""
    model, num, p = _num()
    names = [o.name for o in model.outputs]
    iE = names.index("energy")
    d0 = np.array([v.start for v in model.discretes])
    x = np.array([0.0, RC0 * np.cos(0.1), 0.1, 0.2, 0.291, 0.6, -1.4, -0.5, 0.0, 0.0, 0.0])
    xp, dp = num.reset(model.event_index("touchdown"), 0.0, x, d0, p)
    E_before = num.outputs(0.0, x, d0, p)[iE]
    E_after = num.outputs(0.0, xp, dp, p)[iE]
    assert E_after < E_before
    # lift-off from a stance state at d = l0
    xs = xp.copy()
    xs[9] = 1.3
    xs[7] = 0.7
    xl, dl = num.reset(model.event_index("liftoff"), 0.0, xs, dp, p)
    assert num.outputs(0.0, xl, dl, p)[iE] == pytest.approx(num.outputs(0.0, xs, dp, p)[iE], rel=1e-12)
    i_x, i_y = names.index("com_x"), names.index("com_y")
    assert num.outputs(0.0, xl, dl, p)[i_x] == pytest.approx(num.outputs(0.0, xs, dp, p)[i_x], abs=1e-12)
    assert num.outputs(0.0, xl, dl, p)[i_y] == pytest.approx(num.outputs(0.0, xs, dp, p)[i_y], abs=1e-12)


def test_closed_loop_vertical_hopping_is_periodic_and_resets_are_valid():
    """Hold gait from a vertical apex: every reset valid, lift-off speed = dd0 (energy regulation)."""
    model = hopper_model.build_model()
    sim = Simulator(model)
    tr = sim.simulate([v.start for v in model.states], max_events=12)
    assert tr.status == "max_events", tr.message
    lo = [e for e in tr.events if e.name == "liftoff"]
    assert len(lo) == 3
    for e in lo:
        assert e.x_plus[6] == pytest.approx(model.parameter("dd0").default, rel=1e-7)
    assert [e.name for e in tr.events[:4]] == ["touchdown", "bottom", "liftoff", "apex"]


def test_flight_energy_changes_only_by_joint_work():
    """In flight with a moving torso: dE = integral of tau2 th2dot (tau2 from the output)."""
    model = hopper_model.build_model()
    sim = Simulator(model)
    p = dict(Kf3=0.0, cf3=0.0)
    x0 = [v.start for v in model.states]
    x0[6] = 1.5
    d0 = [v.start for v in model.discretes]
    names = [v.name for v in model.discretes]
    d0[names.index("th2_delta")] = 0.4
    d0[names.index("T_phase")] = 0.2
    tr = sim.simulate(x0, p, d0=d0, mode0=hopper_model.FLIGHT_UP, t_end=0.25, dt_out=1e-4)
    num = sim.num
    pv = np.array(model.parameter_vector(p))
    outs = np.array([num.outputs(tt, xx, dd, pv) for tt, xx, dd in zip(tr.t, tr.x, tr.d)])
    onames = [o.name for o in model.outputs]
    E, tau = outs[:, onames.index("energy")], outs[:, onames.index("tau2")]
    work = np.trapezoid(tau * tr.x[:, 8], tr.t)
    assert E[-1] - E[0] == pytest.approx(work, abs=2e-4 * max(1.0, abs(work)))
    assert tr.x[-1, 3] == pytest.approx(0.4, abs=1e-6)  # the swing of (7) completed


def test_fmu_scenario_runs_and_hops_forward():
    """The FMU cross-check scenario: valid resets, enough events, steady forward hopping."""
    model = hopper_model.build_model()
    sc = hopper_model.fmu_scenario()
    assert set(sc["start"]) == {s.name for s in model.states}
    sim = Simulator(model)
    x0 = [sc["start"][s.name] for s in model.states]
    tr = sim.simulate(x0, sc["parameters"], t_end=sc["stop_time"])
    assert tr.status == "ok", tr.message
    assert len(tr.events) >= sc["min_events"]
    lo = [e for e in tr.events if e.name == "liftoff"]
    # periodic: the last two lift-off states agree, and the hopper moves forward
    assert np.allclose(lo[-1].x_minus[[2, 3, 7, 9]], lo[-2].x_minus[[2, 3, 7, 9]], atol=1e-3)
    assert lo[-1].x_plus[5] > 0.1


def test_choice_c_f_enters_only_through_u0():
    """choice c_f_length: two c_f with the same K_f c_f give the same hop."""
    from gaitlab.hopper.poincare import FullHopper
    base = dict(Ks3=-1.0, Kf1=2.85, Kf2=0.6, Kf4=1.02, dd0=0.9)
    z = np.array([0.03, 0.28, 0.0, 0.84])
    a = FullHopper(dict(base, cf1=-0.1 / 2.85)).return_map(z)
    b = FullHopper(dict(base, cf4=-0.1 / 1.02)).return_map(z)
    assert np.allclose(a, b, atol=1e-10)


def test_choice_swing_ends_before_the_transition():
    """choice swing_duration: th2' = 0 at every touch-down and lift-off of the scenario (Sec. 2.1.2)."""
    model = hopper_model.build_model()
    sc = hopper_model.fmu_scenario()
    tr = Simulator(model).simulate([sc["start"][s.name] for s in model.states], sc["parameters"], t_end=2.0)
    trans = [e for e in tr.events if e.name in ("touchdown", "liftoff")]
    assert len(trans) > 8
    assert max(abs(e.x_minus[8]) for e in trans[2:]) < 1e-9


def test_choice_fall_is_terminal():
    """choice fall: a hop that tips over ends with the terminal event and fallen = 1."""
    model = hopper_model.build_model()
    x0 = [v.start for v in model.states]
    x0[7] = 3.0  # a violent spin of the leg
    tr = Simulator(model).simulate(x0, max_events=20)
    assert tr.status == "terminal" and tr.events[-1].name == "fall"
    assert tr.d_final[[v.name for v in model.discretes].index("fallen")] == 1.0
