"""The sweep engine (compiled C through CModel) against the Python reference (fast.Biped, DOP853 at 1e-12)."""
import math

import numpy as np
import pytest

from gaitlab.biped import engine as biped_engine
from gaitlab.biped import returnmap as biped_returnmap
from gaitlab.biped.bifurcation import attractor_start
from gaitlab.biped.fast import Biped
from gaitlab.biped.model import stable_gait_start
from gaitlab.core.params import data as model_data

X_GAIT = np.array(stable_gait_start())
SHARED = {  # name: (slope deg, start, steps)
    "gait_3deg": (3.0, X_GAIT, 8),
    "perturbed_3deg": (3.0, X_GAIT + np.array(model_data("gaitlab.biped")["perturbation"]), 8),
    "near_unstable_orbit_5deg": (5.0, biped_returnmap.embed(attractor_start(5.0), math.radians(5.0)), 8),
    "shallow_1deg": (1.0, biped_returnmap.embed(attractor_start(1.0), math.radians(1.0)), 6),
}


@pytest.mark.parametrize("name", sorted(SHARED))
def test_walk_matches_python_reference(name):
    psi_deg, x0, n = SHARED[name]
    c = biped_engine.walk(biped_engine.parameters(math.radians(psi_deg)), x0, n)
    ref = Biped.default(psi=math.radians(psi_deg)).walk(x0, n)
    assert c.outcome == "walking" and all(s.ok for s in ref)
    # engine tolerance 1e-10 against the reference's 1e-12: event times and states within 1e-8
    np.testing.assert_allclose(c.T, [s.T for s in ref], rtol=0, atol=1e-8)
    np.testing.assert_allclose(c.x_plus, [s.x_plus for s in ref], rtol=0, atol=1e-8)


def test_fall_detected_like_the_reference():
    x0 = X_GAIT + np.array([0.0, 0.0, 1.5, 0.0])  # far too fast forward: the hip reaches the slope
    c = biped_engine.walk(biped_engine.parameters(math.radians(3.0)), x0, 5)
    ref = Biped.default().walk(x0, 5)
    assert c.outcome == "fall"
    assert not ref[-1].ok and ref[-1].status == "fall"
    assert len(c.T) == sum(s.ok for s in ref)


def test_bad_step_count_refused():
    with pytest.raises(ValueError, match="n_steps = 0"):
        biped_engine.walk(biped_engine.parameters(0.05), X_GAIT, 0)


def test_compiled_jacobian_matches_variational():
    """Richardson finite differences of the compiled map against the variational equations with saltation."""
    y = biped_returnmap.read(X_GAIT)
    J_c = biped_engine.ReturnMap(biped_engine.parameters(math.radians(3.0)), rtol=1e-12).jacobian(y, h=3e-4)
    J_v, _ = biped_returnmap.jacobian_variational(Biped.default(), y)
    np.testing.assert_allclose(J_c, J_v, rtol=0, atol=1e-6)


def test_orbit_is_the_config_gait():
    P = biped_engine.ReturnMap(biped_engine.parameters(math.radians(3.0)), rtol=1e-12)
    y, res = P.orbit(biped_returnmap.read(X_GAIT) + 1e-3)
    assert res < 1e-10
    np.testing.assert_allclose(y, biped_returnmap.read(X_GAIT), atol=1e-9)
