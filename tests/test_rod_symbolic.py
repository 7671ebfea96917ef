"""Symbolic identities of the rod: each printed step against an independent derivation."""
import numpy as np
import pytest
import sympy as sp

from gaitlab.rod import fixed_point
from gaitlab.rod import model as rod_model
from gaitlab.rod import simplified
from gaitlab.rod.returnmap import symbolic_step

RNG = np.random.default_rng(7)


def random_params(n):
    for _ in range(n):
        yield dict(M=RNG.uniform(0.2, 2), I=RNG.uniform(0.005, 0.5), L=RNG.uniform(0.3, 2), e=RNG.uniform(0.001, 0.8),
                   gamma=RNG.uniform(0.1, 0.9), g=9.81)


def test_eq3_is_angular_momentum_about_the_contact():
    # hand-derived: H about the contact = I w + M l (v . across) for the end-A contact
    imp = rod_model.impact_map(-1)
    across = rod_model.across(rod_model.theta)
    H_before = rod_model.I * rod_model.dtheta + rod_model.M * rod_model.l * (across[0] * rod_model.dx + across[1] * rod_model.dy)
    H_after = rod_model.I * imp[rod_model.dtheta] + rod_model.M * rod_model.l * (across[0] * imp[rod_model.dx] + across[1] * imp[rod_model.dy])
    assert sp.simplify(H_after - H_before) == 0


def test_post_collision_velocity_has_axial_term():
    """Erratum rod.eq34_35: (34)-(35) miss the axial rebound -e Ldot- u."""
    err = simplified.printed_velocity_error()
    ldot_minus = rod_model.axial_velocity(rod_model.theta, rod_model.dx, rod_model.dy)
    assert sp.simplify(err + rod_model.e * ldot_minus * rod_model.axis(rod_model.theta)) == sp.zeros(2, 1)
    assert sp.simplify(err) != sp.zeros(2, 1)


@pytest.mark.parametrize("params", list(random_params(4)))
def test_closed_form_is_a_fixed_point_of_the_closed_form_map(params):
    """(19)-(21) and (9) plugged into the map written independently from the derivation."""
    cf = fixed_point.derive()
    xf = fixed_point.fixed_point(params)
    T = fixed_point.evaluate(cf.flight_time, params)
    x_next, height_B = symbolic_step(xf, T, params)
    assert abs(height_B) < 1e-12
    np.testing.assert_allclose(x_next, xf, rtol=1e-11, atol=1e-13)


def test_partials_of_38_give_27_and_28():
    parts = simplified.partials_at_fixed_point()
    assert parts["F_theta_k"] == 0
    assert parts["F_omega"] == 1


def test_jury_conditions_equal_30_32():
    """(30)-(32) select exactly the (A, B) where both eigenvalues of (29) are inside the unit circle."""
    from gaitlab.rod.analysis import stability_conditions

    for _ in range(4000):
        A, B, a = RNG.uniform(-3, 3), RNG.uniform(-3, 3), RNG.uniform(0.1, 10)
        J = np.array([[A, B], [a * A, a * B + 1]])
        stable = np.max(np.abs(np.linalg.eigvals(J))) < 1
        if abs(np.max(np.abs(np.linalg.eigvals(J))) - 1) < 1e-9:
            continue
        assert stable == all(stability_conditions(A, B, a).values()), (A, B, a)
