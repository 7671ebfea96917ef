"""The biped's one-step derivation (gaitlab.biped.derivation): each step against a
hand-checked case or an invariant it must satisfy, independent of the step itself."""
from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import solve_ivp

from gaitlab.biped import impact, reduced, transverse
from gaitlab.biped import derivation as biped_derivation
from gaitlab.biped import dynamics as biped_dynamics
from gaitlab.biped.fast import PARAM_NAMES
from gaitlab.models import spec

P_NUM = spec("biped").parameter_values(PARAM_NAMES)  # Table 1 at psi = 3 deg (biped/parameters.yaml)
SUBS = {getattr(biped_dynamics, name): v for name, v in zip(PARAM_NAMES, P_NUM)}
q1, q2, dq1, dq2 = biped_dynamics.q1, biped_dynamics.q2, biped_dynamics.dq1, biped_dynamics.dq2


def _states(n, seed):
    rng = np.random.default_rng(seed)
    return [rng.uniform([-0.4, -0.4, -2, -2], [0.4, 0.4, 2, 2]) for _ in range(n)]


# ------------------------------------------------------------ hand-checked single steps
def test_velocity_and_kinetic_energy_of_a_pendulum_by_hand():
    th, w, ell, mass = sp.symbols("theta omega ell mass", positive=True)
    bob = sp.Matrix([ell * sp.sin(th), -ell * sp.cos(th)])
    v = biped_derivation.velocity(bob, [th], [w])
    assert sp.simplify(v - ell * w * sp.Matrix([sp.cos(th), sp.sin(th)])) == sp.zeros(2, 1)
    K = biped_derivation.kinetic_energy({"bob": v}, {"bob": mass})
    assert sp.simplify(K - mass * ell**2 * w**2 / 2) == 0
    assert sp.simplify(biped_derivation.mass_matrix_from_hessian(K, [w]) - sp.Matrix([[mass * ell**2]])) == sp.zeros(1, 1)
    P = biped_derivation.shift_to_zero(biped_derivation.potential_energy({"bob": bob[1]}, {"bob": mass}, sp.Symbol("g")), {th: 0})
    assert sp.simplify(P - mass * sp.Symbol("g") * ell * (1 - sp.cos(th))) == 0


def test_planar_cross_product_and_rotation_by_hand():
    r, v = sp.Matrix([2, 3]), sp.Matrix([5, 7])
    assert biped_derivation.cross_z(r, v) == 2 * 7 - 3 * 5
    w = sp.Symbol("w")
    u = biped_derivation.rotation_velocity(w, r)
    assert (u.T * r)[0] == 0  # perpendicular to the arm
    assert sp.expand((u.T * u)[0] - w**2 * (r.T * r)[0]) == 0  # |v| = |w| |r|
    assert biped_derivation.cross_z(r, u) == w * (r.T * r)[0]  # counter-clockwise for w > 0


def test_inverse_coefficient_matrix_and_polynomial_steps_by_hand():
    A = sp.Matrix([[sp.Symbol("p"), 2], [3, sp.Symbol("s")]])
    assert sp.simplify(biped_derivation.inverse_2x2(A) * A) == sp.eye(2)
    x1, x2, u = sp.symbols("x1 x2 u")
    Q = biped_derivation.coefficient_matrix(sp.Matrix([2 * x1 + u * x2, 7 * x2]), [x1, x2])
    assert Q == sp.Matrix([[2, u], [0, 7]])
    assert biped_derivation.polynomial_coefficients(3 * u**2 - u + 4, u, 2) == (3, -1, 4)
    assert biped_derivation.linear_root(2 * u - 6, u) == 3
    with pytest.raises(ValueError, match="not linear"):
        biped_derivation.linear_root(u**2 - 1, u)


def test_reduced_coefficients_and_linear_part_by_hand():
    th, dth, ddth, y = sp.symbols("th dth ddth y")
    row = 3 * ddth + 5 * sp.sin(th) * dth**2 + sp.cos(th)
    assert biped_derivation.reduced_coefficients(row, ddth, dth) == (3, 5 * sp.sin(th), sp.cos(th))
    assert biped_derivation.linear_part(y**2 * th + 4 * y * th, y, {y: 0}) == 4 * th
    assert biped_derivation.weighted_combination(((1, 2, 3), (10, 20, 30)), (2, -1)) == (-8, -16, -24)


def test_total_derivative_and_normal_coefficient_by_hand():
    th, ph, dph, dth, ddth = sp.symbols("th ph dph dth ddth")
    # d/dth of th * ph^2 with ph(th) and ph' = dph: ph^2 + 2 th ph dph
    assert sp.expand(biped_derivation.total_derivative(th * ph**2, th, {ph: dph}) - (ph**2 + 2 * th * ph * dph)) == 0
    # (6.18) for X = I itself gives 1: grad I = (-2 ddth, 2 dth) by (6.19)
    assert sp.simplify(biped_derivation.normal_coefficient(-2 * ddth, 2 * dth, dth, ddth) - 1) == 0


def test_time_derivative_is_the_chain_rule():
    q, r, acc = sp.symbols("q r acc")
    assert sp.expand(biped_derivation.time_derivative(sp.sin(q) * r, [q, r], [r, acc]) - (sp.cos(q) * r**2 + sp.sin(q) * acc)) == 0


# ------------------------------------------------------------ B.1: invariants of the biped's M, C, G
def test_points_agree_with_the_homogeneous_transformations_of_B1():
    pts = biped_dynamics.points()
    for name, r in biped_dynamics.printed_frame_origins().items():
        assert sp.simplify(r - pts[name]) == sp.zeros(2, 1), name


def test_mass_matrix_is_symmetric_positive_definite_and_gives_back_K():
    M = biped_dynamics.mass_matrix()
    assert M == M.T
    # K is a quadratic form in dq: K = dq^T M dq / 2 exactly (Euler's theorem)
    assert sp.simplify(biped_dynamics.kinetic_energy() - (biped_dynamics.dq.T * M * biped_dynamics.dq)[0] / 2) == 0
    # det M = p1 p3 - p2^2 cos^2(q1 - q2) >= p1 p3 - p2^2 > 0 for every configuration
    p = biped_dynamics.P_EOM
    assert sp.simplify(M.det() - (p["p1"] * p["p3"] - p["p2"]**2 * sp.cos(q1 - q2)**2)) == 0
    assert sp.simplify(p["p1"] * p["p3"] - p["p2"]**2).subs(SUBS) > 0
    Mn = sp.lambdify((q1, q2), M.subs(SUBS))
    for x in _states(20, seed=3):
        assert np.min(np.linalg.eigvalsh(np.array(Mn(x[0], x[1]), float))) > 0


def test_christoffel_symbols_are_symmetric_and_dM_minus_2C_is_skew():
    M = biped_dynamics.mass_matrix()
    for i in range(2):
        for j in range(2):
            for k in range(2):
                assert sp.simplify(biped_derivation.christoffel_symbol(M, biped_dynamics.q, i, j, k)
                                   - biped_derivation.christoffel_symbol(M, biped_dynamics.q, j, i, k)) == 0
    C = biped_dynamics.coriolis_matrix(M)
    N = sp.simplify(biped_derivation.time_derivative(M, biped_dynamics.q, biped_dynamics.dq) - 2 * C)
    assert sp.simplify(N + N.T) == sp.zeros(2, 2)


def test_lagrange_equations_equal_the_M_C_G_form_and_G_is_the_printed_3_10():
    M, C, G = biped_dynamics.euler_lagrange()
    assert sp.simplify(biped_dynamics.lagrange_residual() - (M * biped_dynamics.ddq + C * biped_dynamics.dq + G)) == sp.zeros(2, 1)
    assert sp.simplify(G - biped_dynamics.printed_eom()[2]) == sp.zeros(2, 1)
    assert biped_dynamics.potential_energy().subs({q1: 0, q2: 0}) == 0


def test_energy_is_conserved_in_swing():
    M, C, G = biped_dynamics.euler_lagrange()
    acc = sp.lambdify((q1, q2, dq1, dq2), list(biped_derivation.solve_accelerations(M, -C * biped_dynamics.dq - G).subs(SUBS)))
    energy = sp.lambdify((q1, q2, dq1, dq2), biped_dynamics.energy().subs(SUBS))
    for x0 in _states(3, seed=4):
        sol = solve_ivp(lambda _t, x: [x[2], x[3], *acc(*x)], (0, 1.0), x0, rtol=1e-12, atol=1e-12, method="DOP853")
        e = np.array([energy(*x) for x in sol.y.T])
        assert np.max(np.abs(e - e[0])) < 1e-9 * max(1.0, abs(e[0]))


# ------------------------------------------------------------ B.2: the impact map
def _impact_states(n, seed):
    rng = np.random.default_rng(seed)
    psi = P_NUM[-1]
    out = []
    for _ in range(n):
        a = rng.uniform(0.1, 0.4)
        out.append(np.array([-a, a - 2 * psi, -rng.uniform(0.5, 2), rng.uniform(-2, 2)]))
    return out


def test_impact_map_conserves_angular_momentum_about_the_contact_point():
    """Independent of (3.13)-(3.17): after relabelling, the velocities come from the
    chain rule about the new stance foot, and L about that foot must be unchanged."""
    pts = biped_dynamics.points()
    vel = biped_dynamics.mass_velocities()
    L_before = biped_derivation.angular_momentum(pts, vel, biped_dynamics.MASSES, about=pts["swing_foot"])
    # after: the same expressions in the new labels, about the new stance foot (the origin);
    # m1 = m2, so which leg's mass is called m1 does not change the sum
    L_after = biped_derivation.angular_momentum(pts, vel, biped_dynamics.MASSES, about=pts["stance_foot"])
    Lb = sp.lambdify((q1, q2, dq1, dq2), L_before.subs(SUBS))
    La = sp.lambdify((q1, q2, dq1, dq2), L_after.subs(SUBS))
    energy = sp.lambdify((q1, q2, dq1, dq2), biped_dynamics.kinetic_energy().subs(SUBS))
    for x in _impact_states(6, seed=5):
        xp = impact.impact_map_momentum(x, P_NUM)
        assert abs(La(*xp) - Lb(*x)) < 1e-12 * max(1.0, abs(Lb(*x)))
        assert energy(*xp) < energy(*x)  # a plastic impact dissipates
        xe, _F = impact.impact_map_excess(x, P_NUM)  # the second method (3.19)-(3.28)
        assert np.max(np.abs(xe - xp)) < 1e-12


def test_impact_velocities_are_the_printed_3_15():
    minus, plus = impact.velocities_before(), impact.velocities_after()
    minus_printed, plus_printed = impact.printed_impact_velocities()
    for k in biped_dynamics.MASSES:
        assert sp.simplify(minus[k] - minus_printed[k]) == sp.zeros(2, 1), k
        assert sp.simplify(plus[k] - plus_printed[k]) == sp.zeros(2, 1), k


def test_impact_system_has_the_foot_at_rest_after_the_impact():
    A, rhs = impact.impact_system()
    fa = sp.lambdify((q1, q2, dq1, dq2), A.subs(SUBS))
    fr = sp.lambdify((q1, q2, dq1, dq2), rhs.subs(SUBS))
    E = sp.lambdify((q1, q2), impact.excess_contact_jacobian().subs(SUBS))
    for x in _impact_states(4, seed=6):
        sol = np.linalg.solve(np.array(fa(*x), float), np.array(fr(*x), float).ravel())
        assert np.max(np.abs(np.array(E(x[0], x[1]), float) @ sol[:4])) < 1e-12  # (3.26)


def test_update_jacobian_matches_finite_differences():
    dF = sp.lambdify((q1, q2, dq1, dq2),
                     biped_derivation.update_jacobian(transverse.update_law(impact.impact_matrix_momentum()), transverse.STATE).subs(SUBS))
    for x in _impact_states(3, seed=7):
        h = 1e-6
        fd = np.column_stack([(impact.impact_map_momentum(x + h * e, P_NUM) - impact.impact_map_momentum(x - h * e, P_NUM)) / (2 * h)
                              for e in np.eye(4)])
        assert np.max(np.abs(np.array(dF(*x), float) - fd)) < 1e-7


# ------------------------------------------------------------ B.3-B.6
def test_on_constraint_turns_the_eom_rows_into_alpha_beta_gamma():
    (a1, b1, g1), (a2, b2, g2) = reduced.alpha_beta_gamma()
    printed = reduced.printed_alpha_beta_gamma()
    for got, want in zip((a1, b1, g1, a2, b2, g2), (*printed[0], *printed[1])):
        assert sp.simplify(got - want) == 0


def test_kinetic_and_total_energy_on_the_constraint_are_the_printed_4_22_and_5_10():
    assert sp.simplify(reduced.kinetic_on_constraint() - reduced.printed_kinetic_on_constraint()) == 0
    assert sp.simplify(reduced.energy_on_constraint() - reduced.printed_energy_on_constraint()) == 0


def test_weights_6_9_cancel_the_swing_acceleration():
    """mu1 (row 1) + mu2 (row 2) has no ddq2: its coefficient mu1 M12 + mu2 M22 vanishes."""
    M = biped_dynamics.mass_matrix().subs(reduced.CONSTRAINT_ANGLES)
    combined = biped_derivation.weighted_combination(((M[0, 0], M[0, 1]), (M[1, 0], M[1, 1])), transverse.weights())
    assert sp.simplify(combined[1]) == 0
    assert sp.simplify(combined[0] - transverse.weighted_abg()[0]) == 0


def test_f0_5_19_matches_the_printed_form_at_random_points():
    f0 = sp.lambdify((reduced.theta, reduced.phi, reduced.dphi, reduced.E0), reduced.f0_expression().subs(SUBS))
    printed = sp.lambdify((reduced.theta, reduced.phi, reduced.dphi, reduced.E0), reduced.printed_f0_text().subs(SUBS))
    rng = np.random.default_rng(8)
    for _ in range(6):
        pt = (rng.uniform(-.3, .3), rng.uniform(-.3, .3), rng.uniform(-1, 1), rng.uniform(1, 8))
        assert abs(f0(*pt) - printed(*pt)) < 1e-10 * max(1.0, abs(f0(*pt)))


def test_symbols_carry_latex_names_and_the_c_names_stay_identifiers():
    from gaitlab.biped.model import build_model
    from gaitlab.fmi.variables import c_name
    assert sp.latex(dq1) == r"\dot{q}_1" and sp.latex(biped_dynamics.mH) == "m_{H}" and sp.latex(reduced.dtheta) == r"\dot{\theta}"
    model = build_model()
    names = [c_name(s.name) for s in (*model.x, *model.d, *model.p)]
    assert all(n.isidentifier() for n in names) and len(set(names)) == len(names)
    assert [s.name for s in model.states] == ["q1", "q2", "dq1", "dq2"]  # the FMU variables keep their names
