"""Energy regulation (8) (choice energy_regulation): every lift-off of the full closed-loop
simulation has the design energy E_ref, for every gait, although the torso does work in extension.

E_ref and the lift-off energy are computed here by hand from the plant's numbers (a rigid
two-body hopper in flight), not through the model's Lagrangian or controller code.
"""
import numpy as np
import pytest

from gaitlab.core.config import load, value
from gaitlab.core.simulate import Simulator
from gaitlab.hopper import model as hopper_model
from gaitlab.hopper.analysis import full_params, published_gait
from gaitlab.hopper.gaits import GAITS

#: J: the regulation's stated tolerance (choice energy_regulation) at the simulator's default
#: tolerances (rtol 1e-11, about 1e-10 J measured); a thrust set once at the bottom misses by up to 2 J here
TOL_ENERGY = 1e-8
DD0 = 0.9  # m/s: a design speed near those of the gaits' fixed points (Table 2 / inverse problem)
HOPS = 8
DT = 2e-5  # s: sampling of the trajectory for the work integrals


@pytest.fixture(scope="module")
def cfg():
    return load("config/hopper.yaml", "workflow/schemas/hopper.schema.yaml", "hopper")


def _plant(cfg):
    return {k: value(v) for k, v in cfg["plant"].items()}


def design_energy_by_hand(pl, dd0):
    """M g r_c + M dd0^2 / 2: COM at r_c above the toe, leg vertical, spring relaxed, moving at dd0."""
    M = pl["m1"] + pl["m2"]
    r_c = (pl["m1"] * (pl["l0"] + pl["l1"] / 2) + pl["m2"] * (pl["l0"] + pl["l1"])) / M
    return M * pl["g"] * r_c + M * dd0**2 / 2


def flight_energy_by_hand(pl, s):
    """COM translation + leg (J1 and the two masses about the COM, l1/2 apart) at th1' + torso J2 at th1' + th2'."""
    M = pl["m1"] + pl["m2"]
    I_leg = pl["J1"] + pl["m1"] * pl["m2"] / M * (pl["l1"] / 2) ** 2
    return (M * pl["g"] * s["y"] + M * (s["dx"] ** 2 + s["dy"] ** 2) / 2 + I_leg * s["dth1"] ** 2 / 2
            + pl["J2"] * (s["dth1"] + s["dth2"]) ** 2 / 2)


def _run(cfg, gait, dd0=DD0, hops=HOPS, dx=0.05, th1=0.0):
    """``hops`` hops of a gait (published K_s, K_f, c_f, c_s; None: no feedback, the torso held)
    from an apex at speed dx, leg at th1 (a forward push: the torso swings from the first hop on)."""
    Ks, Kf, cf, cs = published_gait(cfg, gait) if gait else [np.zeros(4)] * 4
    params = full_params(cfg, Ks, Kf, cf, cs, dd0)
    model = hopper_model.build_model()
    sim = Simulator(model)
    x0 = [s.start for s in model.states]
    names = [s.name for s in model.states]
    x0[names.index("y")] = hopper_model.default_apex_height(dd0)
    x0[names.index("dx")], x0[names.index("th1")] = dx, th1
    tr = sim.simulate(x0, params, max_events=4 * hops, dt_out=DT)
    assert tr.status == "max_events", f"{gait}: {tr.status} {tr.message}"
    return model, sim, np.array(model.parameter_vector(params)), tr


def _extensions(tr):
    """Sample ranges (i0, i1) of each extension: from the bottom (the last compression sample, at the
    event) to the lift-off (the last extension sample, the state just before it)."""
    ext = np.append(tr.mode == hopper_model.EXTENSION, False)
    runs, i = [], 0
    while i < len(ext) - 1:
        if ext[i]:
            j = i + int(np.argmin(ext[i:]))  # first sample after the run
            runs.append((i - 1, j - 1))
            i = j
        else:
            i += 1
    return runs


def _work(model, sim, p, tr, i0, i1):
    """Joint work and thrust work over samples i0..i1 (trapezoid), with the outputs tau2 and thrust
    evaluated with the extension's discretes (the bottom sample belongs to compression)."""
    on = [o.name for o in model.outputs]
    d = tr.d[i0 + 1]
    o = np.array([sim.num.outputs(tr.t[i], tr.x[i], d, p) for i in range(i0, i1 + 1)])
    xs = tr.x[i0:i1 + 1]
    names = [s.name for s in model.states]
    t = tr.t[i0:i1 + 1]
    joint = np.trapezoid(o[:, on.index("tau2")] * xs[:, names.index("dth2")], t)
    f = o[:, on.index("thrust")]
    thrust = np.trapezoid(f * xs[:, names.index("dd")], t)
    return joint, thrust, f, o[:, on.index("energy")]


@pytest.mark.parametrize("gait", GAITS)
def test_every_liftoff_has_the_design_energy(cfg, gait):
    """|E_lo - E_ref| < TOL_ENERGY at every lift-off; E_lo by hand from the flight state just after it."""
    model, _, _, tr = _run(cfg, gait)
    pl = _plant(cfg)
    E_ref = design_energy_by_hand(pl, DD0)
    names = [s.name for s in model.states]
    lo = [e for e in tr.events if e.name == "liftoff"]
    assert len(lo) == HOPS
    miss = [flight_energy_by_hand(pl, dict(zip(names, e.x_plus))) - E_ref for e in lo]
    assert max(abs(m) for m in miss) < TOL_ENERGY, miss


@pytest.mark.parametrize("gait", ["mirror", "double", "upright"])
def test_joint_work_in_extension_is_compensated(cfg, gait):
    """The torso does real work during extension (so a thrust set once at the bottom would miss
    E_ref by it), and the energy balance over each extension closes with the outputs:
    E_lo - E_bottom = int thrust d' dt + int tau2 th2' dt."""
    model, sim, p, tr = _run(cfg, gait)
    worst_joint = 0.0
    for i0, i1 in _extensions(tr):
        joint, thrust, _, E = _work(model, sim, p, tr, i0, i1)
        worst_joint = max(worst_joint, abs(joint))
        assert E[-1] - E[0] == pytest.approx(joint + thrust, abs=2e-3)
    assert worst_joint > 0.05  # J: far above the regulation's tolerance


def test_thrust_is_constant_while_the_joint_is_at_rest(cfg):
    """Hand-checked case: with the torso held (no feedback, K_s = K_f = 0) the continuously re-solved
    thrust stays at its value at the bottom, (E_ref - E_b)/(l0 - d_b): the regulation then reduces to
    a constant thrust, exactly the one set at the bottom.  The start is off the design energy and the
    hops are oblique (the touch-downs lose energy), so the thrust is substantial."""
    model, sim, p, tr = _run(cfg, None, hops=2, dx=0.4, th1=-0.05)
    pl = _plant(cfg)
    E_ref = design_energy_by_hand(pl, DD0)
    names = [s.name for s in model.states]
    f_bottoms = []
    for i0, i1 in _extensions(tr):
        joint, _, f, E = _work(model, sim, p, tr, i0, i1)
        assert abs(joint) < 1e-12
        f_bottom = (E_ref - E[0]) / (pl["l0"] - tr.x[i0, names.index("d")])
        assert np.max(np.abs(f - f_bottom)) < 1e-9 * max(abs(f_bottom), 1.0)
        f_bottoms.append(f_bottom)
    assert max(np.abs(f_bottoms)) > 10.0  # N: a real correction (the start's energy, the touch-down loss)
