"""Biped: VHC relations (B.3-B.4), gait searches, periodicity, two stability methods (B.5-B.6)."""
from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from gaitlab.biped import dynamics as biped_dynamics
from gaitlab.biped import reduced
from gaitlab.biped import returnmap as biped_returnmap
from gaitlab.biped import transverse
from gaitlab.biped.fast import PARAM_NAMES, Biped
from gaitlab.biped.gaitrel import Relations
from gaitlab.biped.search import Problem1, Problem2, newton
from gaitlab.models import spec

P3 = spec("biped").parameter_values(PARAM_NAMES)  # Table 1 at psi = 3 deg, declared in biped/parameters.yaml
NUM = {getattr(biped_dynamics, name): v for name, v in zip(PARAM_NAMES, P3)}


@pytest.fixture(scope="module")
def stable():
    res = newton(Problem1(P3, 2), [0.20, -1.0], tol=1e-10)
    assert res.success and res.residual <= 1e-10
    return Relations(P3).gait(res.x[0], res.x[1], res.gait["d"])


def test_reduced_dynamics_4_6_and_weight_4_24():
    got = reduced.alpha_beta_gamma()
    printed = reduced.printed_alpha_beta_gamma()
    for g_row, p_row in zip(got, printed):
        for u, v in zip(g_row, p_row):
            assert sp.simplify(u - v) == 0
    assert sp.simplify(reduced.mu_from_kinetic_energy() - reduced.dphi) == 0  # (4.24)
    assert reduced.weights_residual() == (0, 0)  # (4.16) holds with mu = phi'
    assert reduced.mu_family_residual() == 0  # (4.28) solves (4.19)


def test_f0_matches_printed_5_19_at_random_points():
    f0 = reduced.f0_expression().subs(NUM)
    pf, pt = reduced.printed_f0().subs(NUM), reduced.printed_f0_text().subs(NUM)
    rng = np.random.default_rng(7)
    for _ in range(5):
        pt_ = {reduced.theta: rng.uniform(-.3, .3), reduced.phi: rng.uniform(-.3, .3), reduced.dphi: rng.uniform(-1, 1),
               reduced.E0: rng.uniform(1, 8)}
        v = float(f0.subs(pt_))
        assert float(pf.subs(pt_)) == pytest.approx(v, rel=1e-10)
        assert float(pt.subs(pt_)) == pytest.approx(v, rel=1e-10)


def test_gait_relations_5_9_and_quadratic_5_14():
    rel, printed = reduced.gait_relations(), reduced.printed_gait_relations()
    pt = {reduced.ga: 0.21, reduced.gb: -1.1, reduced.gd: -1.4, **NUM}
    for k in (reduced.gf, reduced.gh):
        assert float(rel[k].subs(pt)) == pytest.approx(float(printed[k].subs(pt)), rel=1e-12)
    A, B, C = (float(x.subs(pt)) for x in reduced.printed_quadratic())
    An, Bn, Cn = Relations(P3).quadratic(0.21, -1.1)
    assert (An, Bn, Cn) == pytest.approx((A, B, C), rel=1e-10)


def test_velocity_map_5_8():
    got, printed = reduced.velocity_map_at_impact(), reduced.printed_velocity_map()
    pt = {reduced.ga: 0.21, reduced.gd: -1.4, reduced.gh: -1.7, **NUM}
    for u, v in zip(got, printed):
        assert float(u.subs(pt)) == pytest.approx(float(v.subs(pt)), rel=1e-12)


def test_config_gait_is_fixed_point():
    gait = spec("biped").data()["stable_gait"]
    x = np.array(gait["x_plus"])
    step = Biped.default().step(x)
    assert step.ok
    np.testing.assert_allclose(step.x_plus, x, atol=1e-10)
    assert step.T == pytest.approx(gait["step_period"], abs=1e-10)


def test_problem1_solution_is_periodic_in_full_simulation(stable):
    B = Biped(*P3)
    steps = B.walk(stable.x_plus, 3)
    for s in steps:
        np.testing.assert_allclose(s.x_plus, stable.x_plus, atol=1e-9)
        np.testing.assert_allclose(s.x_minus, stable.x_minus, atol=1e-9)


def test_problem2_finds_the_same_gait(stable):
    res = newton(Problem2(P3), [0.20, -1.0, -1.4, 0.73], tol=1e-10)
    assert res.success
    assert res.x[:3] == pytest.approx([stable.a, stable.b, stable.d], abs=1e-8)


def test_two_stability_methods_agree_to_six_digits(stable):
    B = Biped(*P3)
    y = biped_returnmap.read(stable.x_plus)
    J_fd = biped_returnmap.jacobian_fd(B, y)
    J_var, info = biped_returnmap.jacobian_variational(B, y)
    np.testing.assert_allclose(J_var, J_fd, atol=1e-7)
    Xi, _ = transverse.xi_matrix(stable, P3)
    lam_xi, lam_var, lam_fd = (biped_returnmap.multipliers(M) for M in (Xi, J_var, J_fd))
    np.testing.assert_allclose(lam_xi, lam_var, atol=1e-7)
    np.testing.assert_allclose(lam_fd, lam_var, atol=1e-7)
    # the 4x4 monodromy with saltation has the extra multiplier 1 (the flow direction)
    ev4 = np.linalg.eigvals(info["monodromy"])
    assert np.min(np.abs(ev4 - 1.0)) < 1e-8


def test_weighted_abg_6_11_erratum():
    got = transverse.weighted_abg()
    printed = transverse.printed_weighted_abg()
    assert sp.simplify(got[1] - printed[1]) == 0 and sp.simplify(got[2] - printed[2]) == 0
    # alpha0 as printed has p2 where p2**2 belongs
    c = sp.cos(reduced.theta - reduced.phi)
    assert sp.simplify(got[0] - (reduced.p1 * reduced.p3 - reduced.p2**2 * c**2)) == 0
    assert sp.simplify(got[0] - printed[0]) != 0


def test_g_vanishes_on_the_constraint():
    co = transverse.linearization_coefficients()
    assert sp.simplify(co["g0"]) == 0  # hence g_I = 0 in A(t)


def test_printed_projections_6_37_give_the_same_xi(stable):
    Xi, info = transverse.xi_matrix(stable, P3)
    B = Biped(*P3)
    xm, xp = np.array(stable.x_minus), np.array(stable.x_plus)
    Pm, Pp = transverse.printed_projections(xm, B.f(xm)[2:], xp, B.f(xp)[2:], P3[-1])
    np.testing.assert_allclose(Pp, info["P_plus"], atol=1e-10)
    Xi_printed = Pp @ info["dF"] @ Pm @ info["Phi"]
    np.testing.assert_allclose(np.sort_complex(np.linalg.eigvals(Xi_printed)),
                               np.sort_complex(np.linalg.eigvals(Xi)), atol=1e-9)


def test_selector_out_of_range():
    with pytest.raises(ValueError, match="selector = 3 is outside its valid range"):
        Problem1(P3, 3)


def test_default_search_meets_the_cost_target():
    """Newton-Broyden on Problem 1 needs <= 1/5 of Nelder-Mead's RHS evaluations from (7.2)."""
    from gaitlab.biped.search import nelder_mead
    nm = nelder_mead(Problem1(P3, 2), [0.20, -1.0])
    nw = newton(Problem1(P3, 2), [0.20, -1.0], tol=1e-10)
    assert nw.residual <= 1e-10
    assert nw.n_rhs <= nm.n_rhs / 5
    # both land on the same gait (NM only to its TolFun-limited accuracy)
    assert nm.x == pytest.approx(nw.x, abs=1e-4)


def test_unstable_gait_and_its_multipliers():
    res = newton(Problem1(P3, 1), [0.205, -1.21], tol=1e-10)
    assert res.success
    gt = Relations(P3).gait(res.x[0], res.x[1], res.gait["d"])
    B = Biped(*P3)
    np.testing.assert_allclose(B.step(gt.x_plus).x_plus, gt.x_plus, atol=1e-9)  # periodic
    J, _ = biped_returnmap.jacobian_variational(B, biped_returnmap.read(gt.x_plus))
    Xi, _ = transverse.xi_matrix(gt, P3)
    lam_b, lam_a = biped_returnmap.multipliers(J), biped_returnmap.multipliers(Xi)
    np.testing.assert_allclose(lam_a, lam_b, atol=1e-6)
    assert np.max(np.abs(lam_b)) > 1


def test_A_matches_printed_a11_a13():
    rng = np.random.default_rng(5)
    for _ in range(5):
        th, dth, ph, dph = rng.uniform(-.3, .3), rng.uniform(-1.5, -0.5), rng.uniform(-.3, .3), rng.uniform(-1, 1)
        A = transverse.A_entries(th, dth, 0.3, ph, dph, 0.7, -0.2, P3)
        a11, a13 = transverse.printed_a11_a13(th, dth, ph, dph, P3)
        assert A[0, 0] == pytest.approx(a11, rel=1e-10, abs=1e-12)
        assert A[0, 2] == pytest.approx(a13, rel=1e-10, abs=1e-12)
        assert list(A[1]) == [0.0, 0.0, 1.0]


def test_convergence_and_period_detection_helpers():
    from gaitlab.biped.analysis import detect_period, steps_to_converge, steps_to_converge_periodic
    T = [0.8, 0.7, 0.74, 0.7345, 0.7343, 0.7343, 0.7343]
    assert steps_to_converge(T, 0.7343, tol=1e-3) == 4
    assert detect_period([0.1, 0.2, 0.3, 0.4] * 5) == 4
    assert detect_period([0.5] * 20) == 1
    assert steps_to_converge_periodic([0.9] + [0.1, 0.2] * 6, 2) == 4  # step 3 differs from step 1
