"""Each step of gaitlab.rod.derivation against something independent: the printed form
(claims/rod.yaml, parsed by gaitlab.rod.printed), an invariant (energy, angular momentum, a fixed point of the flight), or
finite differences."""
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from gaitlab.core.claims import formulas_equal
from gaitlab.rod import derivation as rod_derivation
from gaitlab.rod import fixed_point
from gaitlab.rod import model as rod_model
from gaitlab.rod import printed
from gaitlab.rod.claims import SAMPLE_RANGES
from gaitlab.rod.derivation import dtheta_k, phi, theta_k, theta_k1, x_t, xdot_k, xdot_minus, ydot_k, ydot_minus
from gaitlab.rod.model import I, L, M, e, g, gamma, l

RNG = np.random.default_rng(11)
ROOT = Path(__file__).resolve().parents[1]
PRINTED = printed.forms(ROOT / "claims" / "rod.yaml")  # the paper's printed forms: comparison targets


def random_point(n=5):
    """Physical parameters and a pre-impact state (end A touching), drawn independently of the model."""
    for _ in range(n):
        yield {M: RNG.uniform(0.2, 2), I: RNG.uniform(0.005, 0.5), L: RNG.uniform(0.3, 2), e: RNG.uniform(0.01, 0.9),
               gamma: RNG.uniform(0.05, 1.2), g: 9.81, rod_model.theta: RNG.uniform(-1, 1),
               rod_model.dx: RNG.uniform(-3, 3), rod_model.dy: RNG.uniform(-4, -0.5), rod_model.dtheta: RNG.uniform(-5, 5)}


def is_zero(expr) -> bool:
    return sp.simplify(expr) == 0


@lru_cache(maxsize=1)
def flight():
    position = rod_derivation.flight_position(xdot_k, ydot_k)
    path = rod_derivation.trajectory(position)
    x_f = rod_derivation.landing_position(path)
    return position, path, x_f, rod_derivation.flight_time(position, x_f)


# --- Sec. II-B: the collision ------------------------------------------------------------------
@pytest.mark.parametrize("point", list(random_point()))
def test_impact_restitutes_sticks_conserves_momentum_and_dissipates(point):
    """Numerically, from the velocities alone: (2), the hinge, angular momentum about the contact, KE+ <= KE-."""
    imp = {k: float(v.subs(point)) for k, v in rod_model.impact_map(-1).items()}
    th, gam, half = float(point[rod_model.theta]), float(point[gamma]), float(point[L]) / 2
    mass, inertia = float(point[M]), float(point[I])
    u = np.array([np.sin(th + gam), np.cos(th + gam)])  # contact end -> centre
    u_perp = np.array([np.cos(th + gam), -np.sin(th + gam)])
    v_before = np.array([float(point[rod_model.dx]), float(point[rod_model.dy])])
    w_before = float(point[rod_model.dtheta])
    v_after, w_after = np.array([imp[rod_model.dx], imp[rod_model.dy]]), imp[rod_model.dtheta]
    assert v_after @ u == pytest.approx(-float(point[e]) * (v_before @ u), rel=1e-12, abs=1e-12)
    end_velocity = v_after - half * w_after * u_perp  # the contact end, across the axis
    assert end_velocity @ u_perp == pytest.approx(0.0, abs=1e-12)

    def momentum(v, w):  # clockwise, about the contact point at -half*u from the centre
        r = half * u
        return inertia * w - mass * (r[0] * v[1] - r[1] * v[0])

    assert momentum(v_after, w_after) == pytest.approx(momentum(v_before, w_before), rel=1e-12, abs=1e-12)

    def energy(v, w):
        return mass * (v @ v) / 2 + inertia * w**2 / 2

    assert energy(v_after, w_after) <= energy(v_before, w_before) * (1 + 1e-12)


def test_eq3_printed():
    assert is_zero(rod_model.impact_map(-1)[rod_model.dtheta] - PRINTED["eq3"])


def test_impact_of_end_B_mirrors_end_A():
    """The rod is symmetric: end B at posture theta + pi is end A at theta."""
    imp_a, imp_b = rod_model.impact_map(-1), rod_model.impact_map(+1)
    for s in (rod_model.dx, rod_model.dy, rod_model.dtheta):
        assert is_zero(imp_b[s].subs(rod_model.theta, rod_model.theta - sp.pi) - imp_a[s])


# --- (13) -> (14) ---------------------------------------------------------------------------
def test_13_forces_the_vertical_posture_14():
    imp = rod_model.impact_map(-1)
    speed_condition, spin_condition = rod_derivation.invariance_conditions(imp)
    vx = rod_derivation.speed_for_unchanged_spin(spin_condition)
    assert is_zero(spin_condition.lhs.subs(xdot_minus, vx) - spin_condition.rhs)
    condition = rod_derivation.posture_condition(speed_condition, vx)
    assert rod_derivation.vertical_postures(condition) == [0]
    # hand-checked: the residual is -(1+e) sin(phi) (l thetadot- sin(phi) + ydot-) / cos(phi)
    hand = -(1 + e) * sp.sin(phi) * (l * rod_derivation.dtheta_minus * sp.sin(phi) + ydot_minus) / sp.cos(phi)
    assert is_zero(condition - hand)
    # (14): l thetadot = xdot at the vertical posture
    assert is_zero(vx.subs(phi, 0) - l * rod_derivation.dtheta_minus)


@pytest.mark.parametrize("point", list(random_point(3)))
def test_14_leaves_xdot_and_thetadot_unchanged(point):
    """Independently of the solve: a vertical collision with xdot- = l thetadot- keeps both (13)."""
    imp = rod_model.impact_map(-1)
    state = dict(point)
    state[rod_model.theta] = -gamma
    state[rod_model.dx] = l * state[rod_model.dtheta]
    state = {k: sp.sympify(v).subs(point) for k, v in state.items()}
    for s in (rod_model.dx, rod_model.dtheta):
        assert float(imp[s].subs(state)) == pytest.approx(float(state[s]), rel=1e-12)


# --- the flight (5)-(12) -----------------------------------------------------------------------
def test_flight_steps_equal_the_printed_6_8_9_11():
    position, path, x_f, t_f = flight()
    assert is_zero(path - PRINTED["eq6"])
    assert is_zero(x_f - PRINTED["eq8"])
    assert is_zero(t_f - PRINTED["eq9"])
    _, ydot_next, _ = rod_derivation.velocities_before_next(xdot_k, ydot_k, dtheta_k, t_f)
    assert is_zero(ydot_next - PRINTED["eq11"])


def test_flight_lands_on_the_slope_line():
    """(7) at t_f, and the trajectory (6) through the flight (5) at any t."""
    position, path, x_f, t_f = flight()
    assert is_zero(position[1].subs(rod_derivation.t, t_f) + position[0].subs(rod_derivation.t, t_f) * sp.tan(gamma))
    assert is_zero(path.subs(x_t, position[0]) - position[1])


# --- (15)-(22) ---------------------------------------------------------------------------------
def test_15_16_17_equal_the_print():
    rest = rod_derivation.restitution_at_vertical(rod_model.impact_map(-1))
    (pre,) = sp.solve(rest, ydot_minus)
    assert is_zero(pre - PRINTED["eq15"])
    assert is_zero(rod_derivation.axial_speed_at_vertical() - PRINTED["eq16"])
    _, _, _, t_f = flight()
    _, ydot_next, _ = rod_derivation.velocities_before_next(xdot_k, ydot_k, dtheta_k, t_f)
    assert is_zero(rod_derivation.vertical_speed(rest, ydot_next) - PRINTED["eq17"])


def test_18_half_turn_and_the_fixed_point_19_to_22():
    _, _, _, t_f = flight()
    cond = rod_derivation.half_turn_condition(dtheta_k, t_f)
    assert cond.lhs == sp.pi and is_zero(cond.rhs - PRINTED["eq18"])
    cf = fixed_point.derive()
    assert cf.theta == PRINTED["rod.eq19_theta_f"]
    for ours, theirs in ((cf.dtheta, PRINTED["rod.eq20_dtheta_f"]), (cf.Ldot, PRINTED["rod.eq21_Ldot_f"]), (cf.mean_speed, PRINTED["rod.eq22_mean_speed"])):
        assert formulas_equal(ours, theirs, SAMPLE_RANGES)
    # the invariant behind (18): the rod turns by exactly pi in the flight
    assert formulas_equal(cf.dtheta * cf.flight_time, sp.pi, SAMPLE_RANGES)


def test_every_printed_form_parses_with_declared_names_only():
    """A misspelt name in claims/rod.yaml would parse as a new free symbol and compare as 'different'."""
    declared = set(printed.NAMES.values()) | {printed.A, printed.B, printed.A_F_SYMBOL}
    assert {"eq3", "eq38", "eq30", "rod.eq20_dtheta_f", "rod.a_f"} <= set(PRINTED)
    for key, form in PRINTED.items():
        assert form.free_symbols <= declared, (key, form.free_symbols - declared)


# --- the appendix (33)-(38) and (27)-(28) ------------------------------------------------------
def test_33_and_38_equal_the_print():
    from gaitlab.rod import simplified

    assert is_zero(rod_derivation.next_collision_time() - PRINTED["eq33"])
    assert is_zero(simplified.approximate_next_dtheta() - PRINTED["eq38"])


def test_partials_of_38_against_finite_differences():
    from gaitlab.rod import simplified

    F = simplified.approximate_next_dtheta()
    w_f = fixed_point.derive().dtheta
    parts = rod_derivation.partials(F, rod_derivation.fixed_point_of_map(w_f))
    pars = {M: 0.46, I: 0.0125, L: 0.57, e: 0.001, gamma: 0.32, g: 9.81}
    F_num = sp.lambdify((theta_k, theta_k1, dtheta_k), F.subs(pars))
    x0 = np.array([-0.32, -0.32, float(w_f.subs(pars))])
    for i, var in enumerate((theta_k, theta_k1, dtheta_k)):
        h = 1e-6 * max(1.0, abs(x0[i]))
        up, down = x0.copy(), x0.copy()
        up[i] += h
        down[i] -= h
        fd = (F_num(*up) - F_num(*down)) / (2 * h)
        assert float(parts[var].subs(pars)) == pytest.approx(fd, rel=1e-7, abs=1e-7), var
    assert parts[theta_k] == 0 and parts[dtheta_k] == 1  # (27), (28)
    assert formulas_equal(parts[theta_k1], PRINTED["rod.a_f"], SAMPLE_RANGES)  # a_f


# --- (29)-(32) ---------------------------------------------------------------------------------
def test_jury_conditions_of_29_are_30_to_32():
    A, B, a = sp.symbols("A B a_f", real=True)
    J = rod_derivation.reduced_jacobian(A, B, a)
    assert is_zero(J.det() - A)  # so |det| < 1 is |A| < 1, of which (30) prints A < 1 (erratum rod.eq30)
    det_cond, low, high = rod_derivation.jury_conditions(J)
    assert det_cond == (sp.Abs(A) < 1)
    p30, p31, p32 = printed.stability_conditions(PRINTED, A, B, a)
    for ours, theirs in ((low, p31), (high, p32)):  # the same half-plane: ours.lhs - ours.rhs > 0 <=> theirs
        assert is_zero((ours.lhs - ours.rhs) - (theirs.rhs - theirs.lhs))
    rng = np.random.default_rng(3)
    for _ in range(500):  # and the eigenvalues: inside the unit circle iff the three conditions hold
        vals = {A: rng.uniform(-3, 3), B: rng.uniform(-3, 3), a: rng.uniform(0.1, 10)}
        radius = np.max(np.abs(np.linalg.eigvals(np.array(J.subs(vals), dtype=float))))
        if abs(radius - 1) > 1e-9:
            assert (radius < 1) == all(bool(c.subs(vals)) for c in (det_cond, low, high))
