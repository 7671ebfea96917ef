"""Hopper: the Lagrange derivation against the appendix equations (2)-(5), term by term."""
import numpy as np
import pytest
import sympy as sp

from gaitlab.core.config import ConfigError, load
from gaitlab.core.numeric import NumericModel
from gaitlab.hopper import dynamics as hopper_dynamics
from gaitlab.hopper import model as hopper_model
from gaitlab.models import get_model

m1, m2, J1, J2, l0, l1, K, g = hopper_dynamics.m1, hopper_dynamics.m2, hopper_dynamics.J1, hopper_dynamics.J2, hopper_dynamics.l0, hopper_dynamics.l1, hopper_dynamics.K, hopper_dynamics.g
th1, d, dth1, dd = hopper_dynamics.th1, hopper_dynamics.d, hopper_dynamics.dth1, hopper_dynamics.dd
a1, a2, a3 = sp.symbols("a1 a2 a3")  # accelerations th1dd, th2dd, ddd


def _residual(lag):
    acc = sp.Matrix([a1, a2, a3, sp.Symbol("a4")][: len(lag.q)])
    return lag.mass * acc - lag.rhs


def test_appendix_stance_equations():
    """(2) with the squares of the OCR removed and d0 -> l0 (errata hopper.eqA2_*)."""
    r = _residual(hopper_dynamics.stance())
    I_d = J1 + J2 + m1 * (d + l1 / 2) ** 2 + m2 * (d + l1) ** 2
    printed_1 = (I_d * a1 + J2 * a2 + 2 * (m1 + m2) * d * dd * dth1 + (m1 + 2 * m2) * dd * l1 * dth1
                 - m2 * g * sp.sin(th1) * (d + l1) - m1 * g * sp.sin(th1) * (d + l1 / 2))
    printed_2 = J2 * a1 + J2 * a2 - hopper_dynamics.tau2
    printed_3 = ((m1 + m2) * a3 + K * (d - l0) - (m1 + m2) * d * dth1**2 - (m1 / 2 + m2) * l1 * dth1**2
                 + (m1 + m2) * g * sp.cos(th1) - hopper_dynamics.f)
    for ours, printed in zip(r, (printed_1, printed_2, printed_3)):
        assert sp.simplify(ours - printed) == 0


def test_appendix_flight_equations():
    """(4) with its missing bracket restored (erratum hopper.eqA4_bracket)."""
    r = _residual(hopper_dynamics.flight())
    I_f = J1 + J2 + m1 * m2 / (m1 + m2) * (l1 / 2) ** 2
    a4 = sp.Symbol("a4")
    printed = (I_f * a1 + J2 * a2, J2 * a1 + J2 * a2 - hopper_dynamics.tau2, (m1 + m2) * a3, (m1 + m2) * a4 + (m1 + m2) * g)
    for ours, pr in zip(r, printed):
        assert sp.simplify(ours - pr) == 0


def test_liftoff_map():
    """(3): COM position and velocity after lift-off, th2 kept (erratum hopper.eqA3_th2)."""
    reset = hopper_model.liftoff_reset()
    frac1, frac2 = m1 / (m1 + m2), m2 / (m1 + m2)
    r_print = frac1 * (l0 + l1 / 2) + frac2 * (l0 + l1)  # (3) at d = l0
    assert sp.simplify(reset[hopper_dynamics.x] - (hopper_model.toe_x + r_print * sp.sin(th1))) == 0
    assert sp.simplify(reset[hopper_dynamics.y] - r_print * sp.cos(th1)) == 0
    assert sp.simplify(reset[hopper_dynamics.dx] - (r_print * sp.cos(th1) * dth1 + dd * sp.sin(th1))) == 0
    assert sp.simplify(reset[hopper_dynamics.dy] - (-r_print * sp.sin(th1) * dth1 + dd * sp.cos(th1))) == 0
    assert hopper_dynamics.th2 not in reset and hopper_dynamics.dth2 not in reset and hopper_dynamics.th1 not in reset and hopper_dynamics.dth1 not in reset


def test_touchdown_map_matches_eq12():
    """(5)/(12): th1d+ = (I_f/I_s) th1d + T24 xd - T25 yd with T24, T25 over I_s (errata eq12_*)."""
    Is = J1 + J2 + m1 * (l0 + l1 / 2) ** 2 + m2 * (l0 + l1) ** 2
    T24 = (m1 * (l0 + l1 / 2) + m2 * (l0 + l1)) * sp.cos(th1) / Is
    T25 = (m1 * (l0 + l1 / 2) + m2 * (l0 + l1)) * sp.sin(th1) / Is
    I_f = Is - (m1 + m2) * hopper_dynamics.r_c0**2
    expected = I_f / Is * dth1 + T24 * hopper_dynamics.dx - T25 * hopper_dynamics.dy
    assert sp.simplify(hopper_dynamics.touchdown_dth1().subs(hopper_dynamics.dth2, 0) - expected) == 0
    assert sp.simplify(I_f - hopper_dynamics.I_f) == 0


def test_registry_and_invalid_parameter():
    model = get_model("hopper")
    assert model.name == "hopper" and set(model.modes.values()) == {"flight_up", "flight_down", "compression", "extension"}
    with pytest.raises(ValueError, match=r"parameter m1 = -1.0 is outside its valid range \(0.0, inf\)"):
        model.parameter_vector({"m1": -1.0})


def test_unused_states_have_zero_derivative():
    model = hopper_model.build_model()
    num = NumericModel(model)
    x = np.array([0.1, 0.7, 0.1, 0.2, 0.28, 0.3, -1.0, 0.5, 0.1, -0.5, 0.0])
    d = np.array([v.start for v in model.discretes])
    p = np.array(model.parameter_vector())
    names = [s.name for s in model.states]
    for mode in hopper_model.STANCE_MODES:
        f = num.rhs(mode, 0.0, x, d, p)
        assert all(f[names.index(k)] == 0 for k in ("x", "y", "dx", "dy"))
    for mode in hopper_model.FLIGHT_MODES:
        f = num.rhs(mode, 0.0, x, d, p)
        assert f[names.index("d")] == 0 and f[names.index("dd")] == 0
    for mode in (*hopper_model.FLIGHT_MODES, hopper_model.COMPRESSION):  # the thrust's correction integrates in extension only
        assert num.rhs(mode, 0.0, x, d, p)[names.index("thrust_correction")] == 0


def test_config_error_names_key_and_range(tmp_path):
    text = open("config/hopper.yaml").read().replace("hopper:\n", "hopper:\n  plant: {K: {value: -5.0, unit: N/m}}\n", 1)
    bad = tmp_path / "hopper.yaml"
    bad.write_text(text)
    with pytest.raises(ConfigError, match=r"hopper.plant.K.value = -5.0 is outside its valid range \(0, inf\) N/m"):
        load(bad, "workflow/schemas/hopper.schema.yaml", "hopper")
