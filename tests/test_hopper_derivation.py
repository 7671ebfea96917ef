"""Hopper: each step of gaitlab.hopper.derivation ((9)-(13)) against something independent --
the ODE it solves, a numerical Taylor expansion or quadrature, the model's own maps, or the
paper's printed closed form (misprints: errata in claims/hopper.yaml)."""
import numpy as np
import pytest
import sympy as sp
from scipy.integrate import cumulative_simpson

from gaitlab.hopper import derivation as hopper_derivation
from gaitlab.hopper import dynamics as hopper_dynamics
from gaitlab.hopper.maps import Plant, stance_matrices

m1, m2, J1, J2, l0, l1, K, g = hopper_derivation.PLANT
th1, d, dth1, dth2 = hopper_dynamics.th1, hopper_dynamics.d, hopper_dynamics.dth1, hopper_dynamics.dth2
PL = Plant()
NUM = dict(zip(hopper_derivation.PLANT, PL.values))
ST = hopper_dynamics.stance()


def _num(expr, extra):
    return float(sp.N(expr.subs(extra).subs(hopper_derivation.ABBREVIATIONS).subs(NUM)))


def test_radial_motion_solves_its_equation_and_matches_the_printed_form():
    eq = hopper_derivation.radial_equation(ST)
    sol = hopper_derivation.radial_solution(eq)
    dfun = sp.Function("d")(hopper_derivation.t)
    assert sp.checkodesol(eq, sp.Eq(dfun, sol))[0]
    assert sp.simplify(sol.subs(hopper_derivation.t, 0) - l0) == 0 and sp.simplify(sol.diff(hopper_derivation.t).subs(hopper_derivation.t, 0) - hopper_derivation.dd_td) == 0
    consts = hopper_derivation.harmonic_constants(sol)
    form = hopper_derivation.harmonic_form().subs(consts)
    for t_num, dd_num in ((0.01, -1.5), (0.07, -0.8), (0.15, -2.0)):
        assert _num(form - sol, {hopper_derivation.t: t_num, hopper_derivation.dd_td: dd_num}) == pytest.approx(0, abs=1e-13)
    # stance time: the printed pi/w + 2 phi/w, and the spring back at l0 there with d' = -d_td
    ts = hopper_derivation.stance_duration(hopper_derivation.harmonic_form())
    assert sp.simplify(ts - (sp.pi / hopper_derivation.omega + 2 * hopper_derivation.phi / hopper_derivation.omega)) == 0
    ts_num = _num(ts.subs(consts), {hopper_derivation.dd_td: -1.5})
    assert _num(sol - l0, {hopper_derivation.t: ts_num, hopper_derivation.dd_td: -1.5}) == pytest.approx(0, abs=1e-13)
    assert _num(hopper_derivation.liftoff_radial_speed(hopper_derivation.harmonic_form(), ts).subs(consts), {hopper_derivation.dd_td: -1.5}) == pytest.approx(1.5)


def test_leg_rotation_first_order_and_printed_forms():
    rate = hopper_derivation.leg_rate_from_momentum(hopper_derivation.momentum_about_toe())
    assert hopper_derivation.inertia_slope() - 2 * sp.expand(hopper_dynamics.M * hopper_dynamics.r_c0) == 0
    rate1 = hopper_derivation.first_order(rate)
    # against the exact rate of the model, numerically: the error is second order in (d - l0, th2d)
    exact = (hopper_derivation.H_c - J2 * dth2) / hopper_dynamics.inertia_about_toe(d)
    errs = []
    for eps in (1e-3, 1e-4):
        pt = {hopper_derivation.H_c: 2.0, d: PL.l0 + eps, dth2: 3 * eps}
        errs.append(abs(_num(exact, pt) - _num(rate1, pt)))
    assert errs[1] < errs[0] / 50  # quadratic: a tenth of the step, a hundredth of the error
    # the printed angle with I_com = r_c is ours; the printed rate needs I_com = r_c / I_s (erratum hopper.eq9_th1m_rate)
    angle = hopper_derivation.leg_angle(rate1)
    tau = hopper_derivation.tau
    printed_angle = (hopper_derivation.th1_0 + hopper_derivation.H_c / hopper_derivation.I_s * hopper_derivation.t - 2 * hopper_derivation.H_c * hopper_derivation.M_t * hopper_derivation.r_c / hopper_derivation.I_s**2
                     * sp.integrate(hopper_derivation.harmonic_form().subs(hopper_derivation.t, tau) - l0, (tau, 0, hopper_derivation.t))
                     - J2 / hopper_derivation.I_s * (hopper_derivation.th2_s(hopper_derivation.t) - hopper_derivation.th2_s(0)))
    assert sp.simplify(angle - printed_angle) == 0
    printed_rate = hopper_derivation.H_c / hopper_derivation.I_s - 2 * hopper_derivation.M_t * hopper_derivation.H_c / hopper_derivation.I_s * hopper_derivation.r_c * (d - l0) - J2 / hopper_derivation.I_s * dth2
    assert sp.simplify(printed_rate - rate1) != 0
    assert sp.simplify(printed_rate.subs(hopper_derivation.r_c, hopper_derivation.r_c / hopper_derivation.I_s) - rate1) == 0
    assert sp.simplify(angle.diff(hopper_derivation.t) - rate1.subs({d: hopper_derivation.harmonic_form(), dth2: hopper_derivation.th2_s(hopper_derivation.t).diff(hopper_derivation.t)})) == 0


def test_gravity_term_is_the_printed_one():
    torque = hopper_derivation.gravity_torque(ST)
    # the rate of the model's angular momentum about the toe along the stance equations, gravity part
    qdd = ST.mass.LUsolve(ST.rhs)
    H = hopper_dynamics.angular_momentum_about_toe_stance()
    dH = sum(sp.diff(H, q) * v for q, v in zip(ST.q, ST.dq)) + sum(sp.diff(H, v) * a for v, a in zip(ST.dq, qdd))
    assert sp.simplify(dH - torque) == 0
    lin = hopper_derivation.linear_gravity(torque)
    assert sp.simplify((lin / th1).subs(hopper_derivation.ABBREVIATIONS) - g * (m1 * (l0 + l1 / 2) + m2 * (l0 + l1))) == 0


def _quadrature_stance(pl, dd_td, sigma_s, n=4001):
    """The same approximation of (9) by numerical quadrature (Simpson) of th1m and the Picard step."""
    M = pl.m1 + pl.m2
    w = np.sqrt(pl.K / M)
    s = M * pl.g / pl.K
    phi, A = np.arctan2(s, -dd_td / w), np.hypot(s, dd_td / w)
    ts = (np.pi + 2 * phi) / w
    t = np.linspace(0.0, ts, n)
    dl = -A * np.sin(w * t - phi) - s
    Idl = cumulative_simpson(dl, x=t, initial=0.0)
    T2 = sigma_s * ts
    u = 0.5 * (1 - np.cos(np.pi * np.minimum(t, T2) / T2))
    du = np.where(t < T2, 0.5 * np.pi / T2 * np.sin(np.pi * np.minimum(t, T2) / T2), 0.0)
    r_c = (pl.m1 * (pl.l0 + pl.l1 / 2) + pl.m2 * (pl.l0 + pl.l1)) / M
    I_s = pl.J1 + pl.J2 + pl.m1 * (pl.l0 + pl.l1 / 2) ** 2 + pl.m2 * (pl.l0 + pl.l1) ** 2
    k, c = 2 * M * r_c / I_s, pl.g * M * r_c / I_s
    cols = []
    for th10, dth10, delta in ((1, 0, 0), (0, 1, 0), (0, 0, 1)):
        th1m = th10 + dth10 * t - k * dth10 * Idl - pl.J2 / I_s * delta * u
        dth1m = dth10 - k * dth10 * dl - pl.J2 / I_s * delta * du
        dgrav = c * cumulative_simpson(th1m, x=t, initial=0.0)
        grav = cumulative_simpson(dgrav, x=t, initial=0.0)
        cols.append((th1m[-1] + grav[-1], dth1m[-1] + dgrav[-1]))
    return np.array(cols).T


@pytest.mark.parametrize("dd_td, sigma_s", [(-1.5, 1.0), (-1.2, 0.95), (-0.9, 0.85)])
def test_stance_matrices_against_quadrature(dd_td, sigma_s):
    As, Bs = stance_matrices(PL, dd_td, sigma_s)
    quad = _quadrature_stance(PL, dd_td, sigma_s)
    assert np.allclose(As[:2, :2], quad[:, :2], rtol=1e-9, atol=1e-11)
    assert np.allclose(Bs[:2, 0], quad[:, 2], rtol=1e-9, atol=1e-11)
    assert np.array_equal(As[2:], [[0, 0, 1, 0], [0, 0, 0, -1]]) and np.array_equal(Bs[2:, 0], [1, 0])


def test_stance_map_refuses_a_bad_operating_point():
    with pytest.raises(ValueError, match="dd_td"):
        stance_matrices(PL, 0.2)
    with pytest.raises(ValueError, match="sigma_s"):
        stance_matrices(PL, -1.5, 1.2)


def test_transitions_and_flight_as_printed():
    G_sf = hopper_derivation.liftoff_transition()
    vel = hopper_dynamics.liftoff_com_velocity()
    assert (G_sf * hopper_derivation.x_s - sp.Matrix([th1, dth1, hopper_dynamics.th2, *vel])).applyfunc(sp.simplify) == sp.zeros(5, 1)
    Msum = m1 + m2
    Tr42 = (m1 / Msum * (l0 + l1 / 2) + m2 / Msum * (l0 + l1)) * sp.cos(th1)
    assert sp.simplify(G_sf[3, 1] - Tr42) == 0 and sp.simplify(G_sf[4, 1] + Tr42 * sp.tan(th1)) == 0
    G_fs = hopper_derivation.touchdown_transition()
    rows = sp.Matrix([th1, hopper_dynamics.touchdown_dth1().subs(dth2, 0), hopper_dynamics.th2, hopper_dynamics.touchdown_dd()])
    assert (G_fs * hopper_derivation.x_f - rows).applyfunc(sp.simplify) == sp.zeros(4, 1)
    I_s = hopper_dynamics.I_s
    T24 = (m1 * (l0 + l1 / 2) + m2 * (l0 + l1)) * sp.cos(th1) / I_s
    T25 = (m1 * (l0 + l1 / 2) + m2 * (l0 + l1)) * sp.sin(th1) / I_s
    assert sp.simplify(G_fs[1, 1] - hopper_dynamics.I_f / I_s) == 0  # I_f / I_g printed: erratum hopper.eq12_Ig
    assert sp.simplify(G_fs[1, 3] - T24) == 0 and sp.simplify(G_fs[1, 4] + T25) == 0
    height = hopper_derivation.ballistic_height()
    t_f = hopper_derivation.flight_duration(height)
    assert sp.simplify(t_f - 2 * hopper_derivation.dy_lo / g) == 0
    A_f, B_f = hopper_derivation.flight_matrices(hopper_derivation.flight_leg_angle(hopper_derivation.flight_momentum(hopper_dynamics.flight())))
    printed_Af = sp.eye(5)
    printed_Af[0, 1], printed_Af[4, 4] = hopper_derivation.t_f, -1
    R = -J2 / (J1 + J2 + m1 * m2 / (m1 + m2) * (l1 / 2) ** 2)
    assert A_f == printed_Af and (B_f - sp.Matrix([R, 0, 1, 0, 0])).applyfunc(sp.simplify) == sp.zeros(5, 1)


def test_poincare_map_row_degeneracy_at_the_vertical():
    """(13): at th1 = 0 the 4th row of A-bar is r_c times the 2nd (xd = r_c th1d at lift-off)."""
    a = sp.Matrix(2, 2, sp.symbols("a11 a12 a21 a22"))
    As = sp.Matrix(sp.BlockDiagMatrix(a, sp.diag(1, -1)))
    Bs = sp.Matrix([*sp.symbols("b1 b2"), 1, 0])
    A_f, B_f = hopper_derivation.flight_matrices(hopper_derivation.flight_leg_angle(hopper_derivation.flight_momentum(hopper_dynamics.flight())))
    Abar, _, _ = hopper_derivation.poincare_matrices(As, Bs, A_f, B_f, hopper_derivation.liftoff_transition(), hopper_derivation.touchdown_transition())
    assert (Abar[3, :4] - hopper_dynamics.r_c0 * Abar[1, :4]).subs(th1, 0).applyfunc(sp.simplify) == sp.zeros(1, 4)
