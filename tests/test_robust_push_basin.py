"""Pushes, slope steps and the basin slice, against hand-checked cases and a second method."""
import math
from pathlib import Path

import numpy as np
import sympy as sp

from gaitlab.biped import basin as biped_basin
from gaitlab.core.basin import summary as slice_summary
from gaitlab.biped import dynamics as biped_dynamics
from gaitlab.biped import engine as biped_engine
from gaitlab.biped import push
from gaitlab.biped.model import stable_gait_start
from gaitlab.biped.returnmap import embed as rm_embed

X = np.array(stable_gait_start())


def test_push_changes_momentum_by_the_impulse():
    """Generalized momentum dK/d(dq) jumps by J_hip^T (P, 0), J_hip by finite differences of the hip position."""
    p = biped_engine.parameters(math.radians(3.0))
    pv = dict(zip(biped_engine.parameter_names(), p))
    subs = {getattr(biped_dynamics, k): pv[k] for k in ("m", "mH", "a", "b")}
    K = biped_dynamics.kinetic_energy().subs(subs)
    mom = sp.lambdify((biped_dynamics.q1, biped_dynamics.q2, biped_dynamics.dq1, biped_dynamics.dq2), [sp.diff(K, v) for v in (biped_dynamics.dq1, biped_dynamics.dq2)])
    hip = sp.lambdify((biped_dynamics.q1, biped_dynamics.q2), list(biped_dynamics.points()["hip"].subs(subs)))
    x2 = push.pushed(X, 2.0, p)
    dmom = np.array(mom(*x2)) - np.array(mom(*X))
    h = 1e-6
    Jx = [(hip(X[0] + h, X[1])[0] - hip(X[0] - h, X[1])[0]) / (2 * h), 0.0]
    np.testing.assert_allclose(dmom, 2.0 * np.array(Jx), atol=1e-6)
    assert np.all(x2[:2] == X[:2])


def test_bisection_brackets_survival():
    spec = {"max_steps": 30, "impulse_max": 10.0, "impulse_scan": 0.25, "bisections": 6, "step_max_deg": 5.0}
    r = push.push_point(3.0, 1, spec)
    p = biped_engine.parameters(math.radians(3.0))
    assert not r["at_max"] and 0 < r["largest"] < r["bound"]
    assert r["bound"] - r["largest"] <= 0.25 / 2**6 + 1e-12
    # every scan point below the reported value survives, the bound does not
    for m in np.arange(0.0, r["largest"], 0.25):
        assert push.survives(p, push.pushed(X, m, p), 30)
    assert push.survives(p, push.pushed(X, r["largest"], p), 30)
    assert not push.survives(p, push.pushed(X, r["bound"], p), 30)


def test_largest_interval_hand_case():
    ok = lambda m: m < 0.3 or 0.5 < m < 0.7
    r = push.largest_interval(ok, 1.0, 0.1, 10)
    assert abs(r["largest"] - 0.3) < 1e-3 and not r["at_max"]
    assert push.largest_interval(lambda m: False, 1.0, 0.1, 3)["largest"] is None
    assert push.largest_interval(lambda m: True, 1.0, 0.1, 3) == {"largest": 1.0, "bound": None, "at_max": True}


def test_zero_slope_step_survives():
    assert push.survives(biped_engine.parameters(math.radians(3.0)), X, 30)  # the gait itself: d = 0


def test_basin_classes_and_summary_hand_case():
    spec = {"psi_deg": 3.0, "plane": ["dq1", "dq2"], "half_width": [0.4, 1.2], "n": 3, "max_steps": 30, "tol": 1e-4}
    y = biped_basin.fixed_point(3.0)
    assert biped_basin.point(spec, 1, 1, y)["cls"] == "converges"  # the centre is the fixed point
    assert biped_basin.point(spec, 0, 0, y)["cls"] in ("falls", "stalls")  # 0.4, 1.2 rad/s slower: does not walk on
    rows = [{"i": i, "j": j, "cls": "converges" if (i, j) == (1, 1) else "falls"} for i in range(3) for j in range(3)]
    s = slice_summary(spec, rows)
    assert s["counts"] == {"converges": 1, "other": 0, "falls": 8, "stalls": 0}
    assert abs(s["area"] - 0.4 * 1.2) < 1e-12  # one cell of 0.4 x 1.2
    assert abs(s["smallest_radius"] - 0.4) < 1e-12  # the nearest non-converging start: (+-0.4, 0)


def test_rod_survival_against_reference_simulator():
    """Collisions survived on the compiled rod against the Python reference (gaitlab.rod.analysis.passive_run)."""
    from gaitlab.core.config import load
    from gaitlab.rod import analysis as rod_analysis
    from gaitlab.rod import survival
    from gaitlab.rod.analysis import bar_params
    path = Path(__file__).resolve().parents[1] / "config" / "rod.yaml"
    params = bar_params(load(path, None, "rod"), "running_bar")
    assert survival.running_bar(path) == params
    for d in (1e-4, 1e-2):
        tr, postures, _ = rod_analysis.passive_run(params, d, 20, 45.0)
        # the reference counts a final rest as a step; a rest ends the run here (the rod stops running)
        impacts = [ev.name.startswith("impact") for ev in tr.events if ev.name != "fall"]
        ref = 0
        for is_impact, phi in zip(impacts, postures):
            if not is_impact or abs(math.degrees(phi)) > 45.0:
                break
            ref += 1
        assert survival.survived(params, (d, 0.0), 20, 45.0) == ref
    rows = [{"i": i, "j": j, "survived": 20 if (i, j) == (1, 1) else 3} for i in range(3) for j in range(3)]
    s = survival.summary({"n": 3, "half_width": [0.01, 0.1], "n_collisions": 20}, rows)
    assert s["fraction_all"] == 1 / 9 and s["scaled_box_radius_all"] == 1.0 and s["max_survived"] == 20


def test_fixed_point_is_on_the_stable_family():
    """At 1 deg Newton straight from the 3 deg gait can find the unstable family; the continuation must not."""
    y = biped_basin.fixed_point(1.0)
    P = biped_engine.ReturnMap(biped_engine.parameters(math.radians(1.0)))
    assert np.max(np.abs(P(y) - y)) < 1e-9
    assert np.max(np.abs(biped_engine.multipliers(P.jacobian(y)))) < 1
    assert biped_engine.walk(P.p, rm_embed(y, P.psi), 60).outcome == "walking"
