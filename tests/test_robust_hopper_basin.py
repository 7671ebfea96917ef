"""The hopper's basin slices (issue 12 item 2): classification against independent simulations,
both engines alike, the summary against a hand count, the claim's verdict, the figure, bad input.

The gait is the hand-checked hold gait of tests/test_hopper_basin.py: K_s = 0, the configured K_f,
c_f = [0, 0, -0.36, 0], dd0 = 1 m/s, whose fixed point is z* = [0, 0, 0.36, 1] exactly (no rotation,
the swing K_f (z + c_f) vanishes at th2 = 0.36, lift-off at the design speed)."""
import json
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from gaitlab.core.config import load
from gaitlab.core.io import write_json
from gaitlab.hopper import basin as hopper_basin
from gaitlab.hopper import robustness as hopper_robustness
from gaitlab.hopper.gaits import GAITS
from gaitlab.hopper.poincare import FullHopper

ROOT = Path(__file__).resolve().parents[1]
SMALL = ROOT / "config" / "robustness_small.yaml"
SCHEMA = ROOT / "workflow" / "schemas" / "robustness.schema.yaml"
Z_STAR = [0.0, 0.0, 0.36, 1.0]


def hand_checked_run(gait: str = "hold") -> dict:
    """A gait run as the hopper pipeline saves it (params, z_star, jacobian), for the hand-checked gait."""
    cfg = load(ROOT / "config" / "hopper.yaml", ROOT / "workflow" / "schemas" / "hopper.schema.yaml", "hopper")
    Kf = cfg["published_inputs"]["gaits"]["hold"]["K_f"]
    params = {**{f"Kf{i + 1}": float(k) for i, k in enumerate(Kf)}, "cf3": -0.36, "dd0": 1.0}
    fh = FullHopper(params, engine="c")
    p = dict(zip([q.name for q in fh.model.parameters], map(float, fh.p)))  # every parameter, as the run saves them
    J = hopper_basin.jacobian(hopper_basin.FullReturnMap(fh, 1e-11, 1e-12), np.array(Z_STAR))
    return {"gait": gait, "params": p, "z_star": Z_STAR, "jacobian": J.tolist()}


@pytest.fixture(scope="module")
def runs():
    run = hand_checked_run()
    return {g: dict(run, gait=g) for g in GAITS}


@pytest.fixture(scope="module")
def small():
    return hopper_robustness.load_config(SMALL, SCHEMA)


def test_hand_checked_gait_is_a_fixed_point(runs):
    fh = FullHopper(runs["hold"]["params"], engine="c")
    assert np.allclose(fh.return_map(np.array(Z_STAR)), Z_STAR, atol=1e-8)
    assert max(abs(np.linalg.eigvals(np.array(runs["hold"]["jacobian"])))) < 1


def test_classes_agree_with_independent_long_simulations(runs, small):
    """converges: a 40-hop run (no Lyapunov level, tighter tolerances) ends on the gait; falls: the
    Python reference reports the fall; stalls: the start is no valid lift-off (downward leg speed)."""
    s = small["hopper_basin"]
    g = hopper_robustness.Gait(runs["hold"], s)
    fh = FullHopper(runs["hold"]["params"])
    near = np.array(Z_STAR) + [0.05, 0.2, 0.0, 0.0]
    got = hopper_robustness.classify(g, near, s)
    assert got["cls"] == "converges" and 0 < got["hops"] <= s["max_hops"]
    pts = fh.section_points(fh.simulate_hops(near, 40, rtol=1e-10, atol=1e-12))
    assert len(pts) == 40 and np.max(np.abs(pts[-1] - Z_STAR)) < 1e-7
    far = np.array(Z_STAR) + [0.0, 3.0, 0.0, 0.0]  # +3 rad/s of leg rate: it tips over
    assert hopper_robustness.classify(g, far, s)["cls"] == "falls"
    assert fh.simulate_hops(far, 5, rtol=1e-10, atol=1e-12).status == "terminal"
    # leg 52 deg from vertical at lift-off: the reference finds the toe below the ground at the apex
    tilted = np.array(Z_STAR) + [0.9, 0.0, 0.0, 0.0]
    assert hopper_robustness.classify(g, tilted, s)["cls"] == "stalls"
    assert fh.simulate_hops(tilted, 5, rtol=1e-10, atol=1e-12).status == "invalid_reset"
    down = np.array(Z_STAR) + [0.0, 0.0, 0.0, -1.5]  # dd = -0.5 m/s at "lift-off": no lift-off follows
    assert hopper_robustness.classify(g, down, s)["cls"] == "stalls"
    assert fh.simulate_hops(down, 5, rtol=1e-10, atol=1e-12).status == "no_event"
    assert hopper_robustness.classify(g, np.array(Z_STAR), s) == {"cls": "converges", "status": "contracted", "hops": 0}


def test_both_engines_classify_alike(runs, small):
    s = small["hopper_basin"]
    py, c = (hopper_robustness.Gait(runs["hold"], s, engine=e) for e in ("python", "c"))
    for dz in ([0.05, 0.2, 0.0, 0.0], [-0.3, -2.0, 0.0, 0.0], [0.0, 3.0, 0.0, 0.0]):
        z0 = np.array(Z_STAR) + dz
        assert hopper_robustness.classify(py, z0, s) == hopper_robustness.classify(c, z0, s), dz
    # the same class, by a different status: the C engine does not check the reset (toe below the
    # ground at the apex) and sees no touch-down instead of the reference's invalid reset
    tilted = np.array(Z_STAR) + [0.9, 0.0, 0.0, 0.0]
    assert hopper_robustness.classify(py, tilted, s)["cls"] == hopper_robustness.classify(c, tilted, s)["cls"] == "stalls"


def test_summary_against_a_hand_count(runs, small):
    """3 x 3 slice: converging cross, non-converging corners.  Cell area (2 h_u / 2)(2 h_v / 2); the
    nearest non-converging start is a corner at hypot(h_u, h_v), scaled: hypot(h_u / s_u, h_v / s_v)."""
    cfg = json.loads(json.dumps(small))
    cfg["hopper_basin"]["n"] = 3
    hw = cfg["hopper_basin"]["half_width"]
    rows = []
    for g in GAITS:
        for i in range(3):
            for j in range(3):
                corner = i != 1 and j != 1
                rows.append({"gait": g, "i": i, "j": j, "cls": "falls" if corner else "converges",
                             "status": "terminal" if corner else "contracted", "hops": 1})
    summ = hopper_robustness.summary(cfg, rows, runs)
    sc = hopper_robustness.scales(runs["hold"])[:2]  # plane [th1, dth1]
    for g in GAITS:
        hu, hv = hw[g]
        v = summ["gaits"][g]
        assert v["counts"] == {"converges": 5, "other": 0, "falls": 4, "stalls": 0}
        assert v["area"] == pytest.approx(5 * hu * hv, rel=1e-12)
        assert v["smallest_radius"] == pytest.approx(np.hypot(hu, hv), rel=1e-12)
        assert v["scaled_area"] == pytest.approx(5 * hu * hv / (sc[0] * sc[1]), rel=1e-12)
        assert v["scaled_smallest_radius"] == pytest.approx(np.hypot(hu / sc[0], hv / sc[1]), rel=1e-12)
        assert v["statuses"] == {"contracted": 5, "terminal": 4}
        assert v["converges_on_edge"]  # the cross's arms reach the slice's edge: the area is a lower bound
    centre_only = [dict(r, cls="converges" if (r["i"], r["j"]) == (1, 1) else "falls") for r in rows]
    assert not any(v["converges_on_edge"] for v in hopper_robustness.summary(cfg, centre_only, runs)["gaits"].values())
    # the verdict: narrow iff every gait's scaled radius is below the threshold
    radii = [np.hypot(hw[g][0] / sc[0], hw[g][1] / sc[1]) for g in GAITS]
    for narrow, expect in ((max(radii) * 1.01, True), ((min(radii) + max(radii)) / 2, False)):
        cfg["hopper_basin"]["narrow"] = float(narrow)
        summ = hopper_robustness.summary(cfg, rows, runs)
        assert summ["narrow_all"] is expect
        cv = hopper_robustness.claims_values(summ)["robustness.hopper_narrow_convergence"]
        assert cv["value"] is expect and "5 of 9 converge" in cv["how"]


def _cli(*args, module="gaitlab.hopper.robustness"):
    return subprocess.run([sys.executable, "-m", module, *map(str, args)], check=False, capture_output=True,
                          text=True, cwd=ROOT)


def test_cli_refuses_bad_input_before_work(tmp_path, runs):
    files = []
    for g, r in runs.items():
        files.append(tmp_path / f"{g}.json")
        write_json(files[-1], r)
    out = tmp_path / "x.json"
    base = ("shard", "--config", SMALL, "--schema", SCHEMA, "--out", out)
    r = _cli(*base, "--gaits", *files[:3], "--shard", 0, "--of", 1)
    assert r.returncode == 2 and "gait runs missing for ['upright']" in r.stderr
    r = _cli(*base, "--gaits", *files, "--shard", 3, "--of", 3)
    assert r.returncode == 2 and "--shard 3: must be in [0, 2]" in r.stderr
    bad = tmp_path / "bad.yaml"
    bad.write_text(SMALL.read_text().replace("q: 0.1 ", "q: 1.5 "))
    r = _cli("shard", "--config", bad, "--schema", SCHEMA, "--out", out, "--gaits", *files, "--shard", 0, "--of", 1)
    assert r.returncode == 2 and "robustness.hopper_basin.q = 1.5" in r.stderr
    assert not out.exists()


def test_figure_draws_every_gait(tmp_path, runs, small):
    cfg = json.loads(json.dumps(small))
    cfg["hopper_basin"]["n"] = 3
    shard = hopper_robustness.shard(cfg, runs, 0, 1)
    summ = hopper_robustness.summary(cfg, shard["rows"], runs)
    write_json(tmp_path / "s.json", summ)
    write_json(tmp_path / "b.json", shard["rows"])
    r = _cli("--summary", tmp_path / "s.json", "--basin", tmp_path / "b.json", "--out", tmp_path / "fig",
             module="gaitlab.hopper.robustness_figures")
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "fig.png").stat().st_size > 0 and (tmp_path / "fig.svg").stat().st_size > 0


def test_an_integrator_failure_of_the_c_engine_is_a_status():
    """The C engine raises where the reference returns solver_failed: the hop reports the status
    (a start that stalls); any other error still propagates."""
    class Engine:
        def __init__(self, exc):
            self.exc = exc

        def simulate(self, *a, **k):
            raise self.exc

    def step(exc):
        fh = SimpleNamespace(engine=Engine(exc), p=np.zeros(1), names=[])
        return hopper_basin.FullReturnMap(fh, 1e-8, 1e-10).step((np.zeros(1), np.zeros(1), 0, 0.0, np.zeros(4)))
    assert step(RuntimeError("gl_simulate failed: step size underflow at t=0.5"))[0] == "solver_failed"
    assert hopper_robustness.OUTCOME.get("solver_failed", "stalls") == "stalls"
    with pytest.raises(RuntimeError, match="something else"):
        step(RuntimeError("something else"))
