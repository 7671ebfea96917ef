"""Hopper: the mapping matrices (9)-(13) against the full maps, fixed points (14)-(18)."""
import numpy as np
import pytest

from gaitlab.core.numeric import NumericModel
from gaitlab.hopper import gaits as hopper_gaits
from gaitlab.hopper import model as hopper_model
from gaitlab.hopper.maps import Plant, flight_matrices, gamma_fs, gamma_sf, stance_matrices
from gaitlab.hopper.poincare import FullHopper

PL = Plant()


def _model():
    model = hopper_model.build_model()
    return model, NumericModel(model), np.array(model.parameter_vector())


def test_gamma_sf_factorizes_the_liftoff_map():
    """(10): x_f^- = Gamma_sf(th1) x_s^+ exactly, against the model's lift-off reset (3)."""
    model, num, p = _model()
    rng = np.random.default_rng(1)
    d0 = np.array([v.start for v in model.discretes])
    for _ in range(5):
        th1, dth1, th2, dd = rng.uniform([-0.3, -1, -0.5, 0.5], [0.3, 1, 0.5, 2])
        x = np.zeros(len(model.states))
        x[[2, 3, 4, 7, 9]] = th1, th2, PL.l0, dth1, dd
        xp, _ = num.reset(model.event_index("liftoff"), 0.0, x, d0, p)
        ours = xp[[2, 7, 3, 5, 6]]
        assert np.allclose(gamma_sf(PL, th1) @ [th1, dth1, th2, dd], ours, atol=1e-13)


def test_gamma_fs_against_touchdown_map():
    """(12): x_s^- = Gamma_fs(th1) x_f^+ exactly (th2d = 0), against the touch-down reset (5)."""
    model, num, p = _model()
    rng = np.random.default_rng(2)
    d0 = np.array([v.start for v in model.discretes])
    for _ in range(5):
        th1, dth1, th2, dx, dy = rng.uniform([-0.3, -1, -0.5, -1, -2], [0.3, 1, 0.5, 1, -0.5])
        x = np.zeros(len(model.states))
        x[[1, 2, 3, 4, 5, 6, 7]] = PL.r_c * np.cos(th1), th1, th2, PL.l0, dx, dy, dth1
        xp, _ = num.reset(model.event_index("touchdown"), 0.0, x, d0, p)
        assert np.allclose(gamma_fs(PL, th1) @ [th1, dth1, th2, dx, dy], xp[[2, 7, 3, 9]], atol=1e-13)


def test_flight_map_against_simulation():
    """(11): finite differences of the full flight (vertical hop) give A_f and B_f."""
    fh = FullHopper()
    dy = 1.5
    xf0 = np.array([0.0, 0.0, 0.0, 0.0, dy])
    h = 1e-5
    J = np.column_stack([(fh.flight_map(xf0 + e, 0) - fh.flight_map(xf0 - e, 0)) / (2 * h) for e in np.eye(5) * h])
    B = (fh.flight_map(xf0, h) - fh.flight_map(xf0, -h)) / (2 * h)
    Af, Bf = flight_matrices(PL, 2 * dy / PL.g)
    assert np.allclose(J, Af, atol=1e-5)
    assert np.allclose(B, Bf[:, 0], atol=1e-5)


def test_stance_map_against_full_linearization():
    """(9): the approximation's th1 block within 4 % of the full stance linearization; B_s within 30 %;
    the dd row differs by design: the energy regulation makes dd_lo independent of dd_td."""
    fh = FullHopper(dict(sigma_s=0.999))
    xs0 = np.array([0.0, 0.0, 0.0, -1.5])
    h = 1e-5
    J = np.column_stack([(fh.stance_map(xs0 + e, 0) - fh.stance_map(xs0 - e, 0)) / (2 * h) for e in np.eye(4) * h])
    B = (fh.stance_map(xs0, h) - fh.stance_map(xs0, -h)) / (2 * h)
    As, Bs = stance_matrices(PL, -1.5, 0.999)
    assert np.allclose(As[:2, :2], J[:2, :2], rtol=0.04)
    assert np.allclose(Bs[:2, 0], B[:2], rtol=0.3)
    assert J[2, 2] == pytest.approx(1.0, abs=1e-6) and B[2] == pytest.approx(1.0, abs=1e-6)
    assert abs(J[3, 3]) < 1e-3 and As[3, 3] == -1.0


def test_stance_approximation_without_gravity_is_angular_momentum():
    """A hand-checked case: g -> 0: d - l0 = -(1.5/w) sin(w t) over t_s = pi/w, so
    th1 advances by th1d (t_s + k 2 * 1.5 / w^2), k = 2 M r_c / I_s; th1d kept."""
    pl = Plant(g=1e-9, K=1e5)
    As, _ = stance_matrices(pl, -1.5)
    w = np.sqrt(pl.K / pl.M)
    k = 2 * pl.M * pl.r_c / pl.I_s
    assert As[0, 0] == pytest.approx(1.0, abs=1e-6) and As[1, 1] == pytest.approx(1.0, abs=1e-8)
    assert As[0, 1] == pytest.approx(np.pi / w + k * 3.0 / w**2, rel=1e-8)


def test_composed_poincare_matrices_and_fixed_point_formula():
    """(13) is the product of its factors; at the hop map's fixed point (18) holds."""
    Ks, Kf, cf, cs = (0, 0, -2.0, 0), (2.7, 0.55, -0.2, 1.5), (0.0, 0.0, 0.8, 0.0), (0.0,) * 4
    vert = hopper_gaits.Vertical(dy=0.9)
    x = hopper_gaits.fixed_point(PL, Ks, Kf, cf, cs, vert, guess=[0.02, 0.2, -0.1, 0.15])
    P, hop = hopper_gaits.operating_matrices(PL, x, Ks, Kf, cf, cs, vert)
    assert np.allclose(P.A, P.Gsf @ P.As @ P.Gfs @ P.Af)
    Acl, Bf_cl, Bs_cl = P.closed_loop(Ks, Kf)
    rhs = Bf_cl @ np.append(cf, 0.0) + Bs_cl @ np.array(cs) + Acl[:, 4] * vert.dy
    x18 = np.linalg.solve(np.eye(4) - Acl[:4, :4], rhs[:4])
    assert np.allclose(x18, x, atol=1e-10)
    # the stance gain of the mirror gait mirrors the torso: th2_lo = -th2_td
    assert hop["xs_plus"][2] == pytest.approx(-hop["xs_minus"][2], abs=1e-12)


def test_pole_placement_dead_beat():
    rng = np.random.default_rng(3)
    F, Gm = rng.normal(size=(4, 4)), rng.normal(size=(4, 1))
    K = hopper_gaits.place_gain(F, Gm, [0, 0, 0, 0])
    assert np.max(np.abs(np.linalg.eigvals(F + Gm @ K[None, :]))) < 1e-3
    assert np.allclose(np.linalg.matrix_power(F + Gm @ K[None, :], 4), 0, atol=1e-8)


def test_hold_fixed_point_hand_checked_in_full_model():
    """Hold gait, c_f = [0, 0, c, 0]: the torso holds th2 = -c, no rotation, lift-off speed dd0:
    a fixed point of the full simulated return map."""
    par = dict(Kf1=4.0, Kf2=1.0, Kf3=0.4, Kf4=1.3, cf3=-0.3, dd0=1.2)
    fh = FullHopper(par)
    z = np.array([0.0, 0.0, 0.3, 1.2])
    assert np.allclose(fh.return_map(z), z, atol=1e-8)
    J = fh.jacobian(z, 1e-6)
    assert np.max(np.abs(np.linalg.eigvals(J))) < 1.0  # this gain stabilizes the full model


def test_bad_gait_name():
    with pytest.raises(ValueError, match="unknown gait 'walk'; valid gaits"):
        hopper_gaits.check_gait("walk")
