"""Flip location, period doubling and the brute-force diagram, each against an independent method."""
import math

import numpy as np
import pytest

from gaitlab.biped import bifurcation
from gaitlab.biped import engine as biped_engine
from gaitlab.biped import returnmap as biped_returnmap
from gaitlab.biped.fast import Biped
from gaitlab.biped.model import stable_gait_start
from gaitlab.core.params import data as model_data

Y3 = biped_returnmap.read(stable_gait_start())


@pytest.fixture(scope="module")
def flip1():
    br = bifurcation.continue_orbit(1, Y3, 4.2, 4.6, 0.1)
    assert br["flip_bracket"] is not None
    lo, hi, ylo, yhi = br["flip_bracket"]
    return bifurcation.locate_flip(1, lo, hi, ylo, yhi, 1e-6)


def test_flip_bracket_verified(flip1):
    assert flip1["verified"] and flip1["width_deg"] <= 1e-6
    assert flip1["g_ends"][0] * flip1["g_ends"][1] < 0


def test_flip_against_variational_multipliers(flip1):
    """Python variational equations + saltation (a second method) at both ends of a 2e-6 deg bracket."""
    def lam_min(psi_deg):
        Bp = Biped.default(psi=math.radians(psi_deg))
        y, res = biped_returnmap.periodic_orbit(Bp, np.array(flip1["y"]))
        assert res < 1e-10
        J, _ = biped_returnmap.jacobian_variational(Bp, y)
        return min(v.real for v in biped_returnmap.multipliers(J) if abs(v.imag) < 1e-12)
    psi = flip1["psi_deg"]
    below, above = lam_min(psi - 1e-6), lam_min(psi + 1e-6)
    assert below > -1.0 > above, (below, above)  # so the flip is within 1e-6 deg of ours


def test_period_two_born_at_the_flip(flip1):
    y2 = bifurcation._double(flip1, 0.01, {})
    P = biped_engine.ReturnMap(biped_engine.parameters(math.radians(flip1["bracket_deg"][1] + 0.01)), rtol=bifurcation.RTOL)
    assert np.max(np.abs(P(y2, 2) - y2)) < 1e-9
    assert np.max(np.abs(P(y2, 1) - y2)) > 1e-4  # a genuine 2-cycle, not the period-1 orbit
    _g, _, lam = bifurcation._g(P, y2, 2)
    assert np.max(np.abs(lam)) < 1  # stable just after a supercritical flip


def test_attractor_at_3deg_is_the_config_gait():
    r = bifurcation.attractor_point(3.0, 40, 20, 1e-6)
    assert r["outcome"] == "walking" and r["period"] == 1
    assert abs(r["T"][0] - model_data("gaitlab.biped")["stable_gait"]["step_period"]) < 1e-8


def test_attractor_at_5deg_has_period_four():
    """5 deg lies between the period-2 and period-4 flips of the cascade (about 4.914 and 5.012 deg):
    the brute force must then show period 4 (also what Sec. 7.4 of the thesis reports)."""
    r = bifurcation.attractor_point(5.0, 200, 64, 1e-6)
    assert r["period"] == 4 and len(r["T"]) == 4


def test_detect_period_hand_cases():
    assert bifurcation.detect_period(np.tile([1.0, 2.0], 10), 1e-9) == 2
    assert bifurcation.detect_period(np.ones(8), 1e-9) == 1
    assert bifurcation.detect_period(np.arange(20.0), 1e-9) == 0
    assert bifurcation.steady_values(np.array([1.0, 1.0 + 1e-9, 2.0]), 1e-6) == [1.0, 2.0]


def test_fall_slope_hand_case():
    rows = [{"psi_deg": p, "outcome": o} for p, o in [(1.0, "walking"), (2.0, "fall"), (3.0, "walking"), (4.0, "fall")]]
    f = bifurcation.fall_slope(rows)
    assert f["last_walking_deg"] == 3.0 and f["psi_deg"] == 4.0 and f["grid_step_deg"] == 1.0
