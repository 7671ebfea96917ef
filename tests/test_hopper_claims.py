"""The hopper's convergence claims agree with each other (gaitlab.hopper.claims), on hand-made runs.

The report once had `hopper.mirror_slow` reproduced (the mirror gait had the largest spectral
radius) while `hopper.mirror_forward_symmetric` and `hopper.fig5_converges` said it does not
converge: "converges slowly" was judged on rho alone.  Every convergence claim now rests on the
one criterion `converges` (the perturbed run hops to the end and rho(J) < 1).
"""
from __future__ import annotations

import pytest

from gaitlab.hopper import claims as hopper_claims
from gaitlab.hopper.gaits import GAITS


def _run(rho, status="max_events", dx=0.15):
    return dict(rho=rho, status=status, empirical_rate=rho, rho_linear_Abar=0.5, sensitivity_sigma_s={"1.0": {"rho": rho}},
                summary=dict(mean_dx=dx, asym_th1=0.03, asym_th2=0.0, th2_lo=0.36))


def _t2():
    inv = dict(K_f_deadbeat=[1.0] * 4, K_f_lqr=[1.0] * 4, x=[0.0] * 4, dy=1.0, u0=0.0, dd0=1.0, rho_Abar=0.5)
    return {g: dict(inverse=inv, published_inputs=dict(x=[0.1] * 4, dy=1.0, rho_Abar=0.5)) for g in GAITS}


def _basin():
    per = dict(full_radius=0.1, full_narrowest="th1", full_r_out=0.2, full_bound_status="max_events", full_note="",
               linear_radius=0.1, rho_Abar=0.5)
    return dict(summary=dict(gaits={g: per for g in GAITS}, threshold=0.2, narrow_all=True))


def _values(runs):
    return hopper_claims.claims_values(_t2(), runs, _basin())


def test_converges_needs_a_complete_run_and_a_contracting_map():
    assert hopper_claims.converges(_run(0.95))
    assert not hopper_claims.converges(_run(1.02))
    assert not hopper_claims.converges(_run(0.5, status="fall"))


@pytest.mark.parametrize("mirror, expect_slowest", [(_run(0.95), "mirror"), (_run(1.05), "double"),
                                                    (_run(0.95, status="fall"), "double")])
def test_mirror_slow_only_if_it_converges(mirror, expect_slowest):
    runs = dict(hold=_run(0.2, dx=0.0), mirror=mirror, double=_run(0.93), upright=_run(0.4))
    assert hopper_claims.slowest_converging(runs) == expect_slowest
    v = _values(runs)
    converges = v["hopper.fig5_converges"]["value"]
    assert v["hopper.mirror_slow"]["value"] == (expect_slowest == "mirror") == converges
    # the three mirror claims cannot contradict: "slow" and "forward, symmetric, converging" need convergence
    assert not v["hopper.mirror_slow"]["value"] or v["hopper.mirror_forward_symmetric"]["value"]
    assert v["hopper.mirror_forward_symmetric"]["value"] == converges


def test_upright_fast_needs_upright_to_converge():
    runs = dict(hold=_run(0.2, dx=0.0), mirror=_run(0.95), double=_run(0.93), upright=_run(0.4))
    assert _values(runs)["hopper.upright_fast"]["value"]
    runs["upright"] = _run(0.4, status="fall")
    assert not _values(runs)["hopper.upright_fast"]["value"]
    assert hopper_claims.slowest_converging({g: _run(1.1) for g in GAITS}) is None
