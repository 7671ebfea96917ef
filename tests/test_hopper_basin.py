"""Range of convergence (Sec. 6): bisection, convergence rule, and the full model's basin."""
import numpy as np
import pytest

from gaitlab.core.config import load
from gaitlab.hopper import basin as hopper_basin
from gaitlab.hopper.maps import Plant
from gaitlab.hopper.poincare import FullHopper

OPTS = dict(q=0.5, horizon_factor=3.0, max_hops=24, growth=4.0, r_min=0.01, r_max=1.0, steps=4)


def _affine(A):
    A = np.asarray(A, float)
    return hopper_basin.PointMap(lambda x: ("ok", A @ x))


def test_exact_linear_map_basin_is_unbounded_iff_stable():
    """x -> A x: with rho(A) < 1 every amplitude converges (the sweep reaches r_max on every ray,
    however large); with rho(A) > 1 there is no basin."""
    A = np.array([[0.9, 5.0], [0.0, 0.5]])  # non-normal, rho 0.9: transient growth of |x|
    res = hopper_basin.sweep(_affine(A), np.zeros(2), A, np.ones(2), ["a", "b"], dict(OPTS, r_max=1e6))
    assert res["stable"] and res["radius"] == 1e6
    assert all(r["r_in"] == 1e6 and r["r_out"] is None for r in res["rays"])
    # the converging hop count of a linear map is the one its linearization predicts
    lyap = hopper_basin.Lyapunov.of(A, np.ones(2))
    e = np.array([0.0, 1.0])
    assert hopper_basin.converges(_affine(A), np.zeros(2), e, lyap, 0.5, 24, 4.0)["hops"] == lyap.linear_hops(A, e, 0.5, 24)
    unstable = np.array([[1.05, 0.0], [0.0, 0.5]])
    bad = hopper_basin.sweep(_affine(unstable), np.zeros(2), unstable, np.ones(2), ["a", "b"], OPTS)
    assert not bad["stable"] and bad["radius"] == 0.0 and bad["rays"] == []


def test_bisection_brackets_a_hand_checked_basin():
    """x -> x/2 + x^3 has the basin |x| < 1/sqrt(2) (unstable fixed points at +-1/sqrt(2))."""
    step = hopper_basin.PointMap(lambda x: ("ok", 0.5 * x + x**3))
    J = np.array([[0.5]])
    opts = dict(OPTS, horizon_factor=60.0, max_hops=200, r_min=0.1, r_max=10.0, steps=12, growth=1e3)
    res = hopper_basin.sweep(step, np.zeros(1), J, np.ones(1), ["x"], opts)
    for ray in res["rays"]:
        assert ray["r_in"] < 1 / np.sqrt(2) < ray["r_out"]
        assert ray["r_out"] / ray["r_in"] < 1.01


def test_full_model_inside_the_measured_basin_converges_and_outside_fails():
    """Hold gait (K_s = 0, the configured K_f) with a hand-checked fixed point: c_f = [0, 0, -0.36, 0]
    makes the swing K_f (x + c_f) vanish at th2 = 0.36 with no rotation and lift-off speed dd0.
    Bisection along +th1, then long simulations from both sides of the bracket."""
    cfg = load("config/hopper.yaml", "workflow/schemas/hopper.schema.yaml", "hopper")
    Kf = cfg["published_inputs"]["gaits"]["hold"]["K_f"]
    fh = FullHopper({**{f"Kf{i + 1}": k for i, k in enumerate(Kf)}, "cf3": -0.36, "dd0": 1.0})
    z_star = np.array([0.0, 0.0, 0.36, 1.0])
    assert np.allclose(fh.return_map(z_star), z_star, atol=1e-8)
    scale = hopper_basin.section_scales(Plant(), 1.5)
    full = hopper_basin.FullReturnMap(fh, 1e-8, 1e-10)
    # the restarted return map, at the fixed point, against FullHopper's (both at the simulator's
    # default tolerances: at the sweep's rtol 1e-8 the differences h = 1e-6 carry ~1e-4 of noise)
    J = hopper_basin.jacobian(hopper_basin.FullReturnMap(fh, 1e-11, 1e-12), z_star)
    assert np.allclose(J, fh.jacobian(z_star), atol=1e-6)
    lyap = hopper_basin.Lyapunov.of(J, scale)
    assert lyap is not None
    e = np.array([scale[0], 0.0, 0.0, 0.0])
    hops = int(min(OPTS["max_hops"], np.ceil(OPTS["horizon_factor"] * lyap.linear_hops(J, e, 0.5, 24))))
    ray = hopper_basin.bisect_radius(lambda r: hopper_basin.converges(full, z_star, r * e, lyap, 0.5, hops, 4.0), 0.01, 1.0, 4)
    assert 0.01 < ray["r_in"] < ray["r_out"] < 1.0
    inside = fh.simulate_hops(z_star + ray["r_in"] * e, 25, rtol=1e-9, atol=1e-11)
    pts = fh.section_points(inside)
    assert inside.status == "max_events" and len(pts) == 25
    assert np.max(np.abs(pts[-1] - z_star)) < 1e-7  # back on the gait
    far = z_star + 1.5 * ray["r_out"] * e
    outside = fh.simulate_hops(far, 25, rtol=1e-9, atol=1e-11)
    assert outside.status != "max_events"  # a fall or an impossible hop, reported as a status
    assert hopper_basin.converges(full, z_star, far - z_star, lyap, 0.5, 25, 1e9)["status"] == outside.status


def test_summary_applies_the_narrow_threshold():
    def gait(radius, stable=True):
        ray = dict(coord="th1", sign=1, r_in=radius, r_out=2 * radius, trials=[dict(r=2 * radius, status="terminal")])
        full = dict(rho=0.5 if stable else 1.2, radius=radius if stable else 0.0, rays=[ray] if stable else [],
                    narrowest="+th1" if stable else None, note="" if stable else "unstable")
        return dict(full=full, linear=dict(rho=0.5, radius=1.0, narrowest="+th1"))

    s = hopper_basin.summarize({"a": gait(0.05), "b": gait(0.0, stable=False)}, 0.1, {"a": 0.5, "b": 0.5})
    assert s["narrow_all"] and s["gaits"]["a"]["full_bound_status"] == "terminal"
    s = hopper_basin.summarize({"a": gait(0.05), "c": gait(0.3)}, 0.1, {"a": 0.5, "c": 1.2})
    assert not s["narrow_all"] and not s["gaits"]["c"]["Abar_basin_unbounded"]


def test_bad_inputs_name_the_value_and_range():
    with pytest.raises(ValueError, match=r"dd0 = 0.0 must be > 0"):
        hopper_basin.section_scales(Plant(), 0.0)
    with pytest.raises(ValueError, match=r"need 0 < r_min < r_max, got r_min = 1.0, r_max = 0.5"):
        hopper_basin.bisect_radius(lambda r: dict(converged=True), 1.0, 0.5, 3)
    lyap = hopper_basin.Lyapunov.of(np.eye(2) * 0.5, np.ones(2))
    with pytest.raises(ValueError, match=r"contraction level q = 1.5 must be in \(0, 1\)"):
        lyap.linear_hops(np.eye(2) * 0.5, np.ones(2), 1.5, 10)


def test_basin_runs_of_both_engines_agree():
    """The same starts on the full model's restarted return map, by the Python reference and by
    the C engine: the same fate after the same hops, the Lyapunov ratios to 1e-6."""
    cfg = load("config/hopper.yaml", "workflow/schemas/hopper.schema.yaml", "hopper")
    Kf = cfg["published_inputs"]["gaits"]["hold"]["K_f"]
    par = {**{f"Kf{i + 1}": k for i, k in enumerate(Kf)}, "cf3": -0.36, "dd0": 1.0}
    z_star = np.array([0.0, 0.0, 0.36, 1.0])
    scale = hopper_basin.section_scales(Plant(), 1.5)
    maps = [hopper_basin.FullReturnMap(FullHopper(par, engine=e), 1e-10, 1e-12) for e in ("python", "c")]
    J = hopper_basin.jacobian(maps[0], z_star)
    assert np.allclose(hopper_basin.jacobian(maps[1], z_star), J, atol=1e-5)
    lyap = hopper_basin.Lyapunov.of(J, scale)
    for r in (0.05, 0.3, 2.0):
        e = r * np.array([scale[0], 0.0, 0.0, 0.0])
        py, c = (hopper_basin.converges(m, z_star, e, lyap, 0.5, 12, 4.0) for m in maps)
        assert (py["status"], py["hops"], py["converged"]) == (c["status"], c["hops"], c["converged"]), r
        if py["ratio"] is not None:
            assert abs(py["ratio"] - c["ratio"]) < 1e-6
