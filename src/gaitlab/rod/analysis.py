"""The rod's computations behind each figure and claim (no plotting here)."""
from __future__ import annotations

import dataclasses
import math
from functools import lru_cache

import numpy as np

from ..core.config import value
from ..core.io import markdown_table
from ..core.simulate import Simulator
from . import fixed_point
from . import model as rod_model
from .returnmap import SimulatedMap, symbolic_jacobian
from .simplified import partials_at_fixed_point


def bar_params(cfg: dict, bar: str, gamma_deg: float | None = None) -> dict[str, float]:
    """Model parameters of the ``experimental_bar`` or ``running_bar`` from the config."""
    b = cfg[bar]
    gamma = cfg["slope"]["value"] if gamma_deg is None else gamma_deg
    return dict(M=value(b["M"]), I=value(b["I"]), L=value(b["L"]), e=value(b["e"]),
                gamma=math.radians(gamma), g=value(cfg["g"]))


@lru_cache(maxsize=4)
def _simulator(only: str | None = None) -> Simulator:
    model = rod_model.build_model(start=[0.0] * 6)
    if only is not None:
        model = dataclasses.replace(model, events=[ev for ev in model.events if ev.name == only])
    return Simulator(model)


def _pre_collision_state(params, theta_minus, vx, vy, w):
    """State of a rod whose end A touches the slope at the origin with posture theta_minus."""
    half, phi = params["L"] / 2, theta_minus + params["gamma"]
    return np.array([half * math.sin(phi), half * math.cos(phi), theta_minus, vx, vy, w])


def hinged_movement(params, theta_minus, vy, w, vx, collision_time, duration, dt=0.002):
    """Fig. 2: one hinged movement on level ground, the collision at ``collision_time``."""
    xc = _pre_collision_state(params, theta_minus, vx, vy, w)
    g, tc = params["g"], collision_time
    start = xc.copy()  # run the ballistic flight backwards to t = 0
    start[0] -= vx * tc
    start[1] -= vy * tc + g * tc**2 / 2
    start[2] -= w * tc
    start[4] = vy + g * tc
    sim = _simulator()
    p = sim.model.parameter_vector(params)
    return sim.simulate(start, p, t_end=duration, dt_out=dt)


def _h_max(x_plus, g) -> float:
    """Greatest height of the centre of mass in the ballistic flight after a collision."""
    return x_plus[1] + max(x_plus[4], 0.0) ** 2 / (2 * g)


def jump(params, theta_minus, vx, vy, w):
    """Fig. 4: (S_opposite, S_same, H_max) after a collision of end A with posture theta_minus."""
    sim = _simulator()
    p = sim.model.parameter_vector(params)
    x_minus = _pre_collision_state(params, theta_minus, vx, vy, w)
    d0 = np.array([0.0, 0.0, 1.0, 0.0])
    x_plus, _ = sim.num.reset(0, 0.0, x_minus, d0, p)
    landing = {}  # end -> along-ground landing point of that end; NaN if it never lands
    for end, sign in (("impact_B", +1), ("impact_A", -1)):
        tr = _simulator(end).simulate(x_plus, p, d0=d0, max_events=1, max_interval=10.0)
        if not tr.events:
            landing[end] = float("nan")
            continue
        xe = tr.events[0].x_minus
        half, phi = params["L"] / 2, xe[2] + params["gamma"]
        landing[end] = xe[0] + sign * half * math.sin(phi)
    # end B lands on the opposite edge, end A (the one that hit) on the same edge
    return landing["impact_B"], landing["impact_A"], _h_max(x_plus, params["g"])


def fig4_sweep(params, thetas, vx, vy, w):
    rows = np.array([jump(params, th, vx, vy, w) for th in thetas])
    return {"theta_minus": np.asarray(thetas), "S_opposite": rows[:, 0], "S_same": rows[:, 1], "H_max": rows[:, 2]}


def hmax_argmax(params, thetas, vx, vy, w) -> float:
    """theta- (rad) maximising H_max: H_max needs no flight simulation."""
    sim = _simulator()
    p = sim.model.parameter_vector(params)
    d0 = np.array([0.0, 0.0, 1.0, 0.0])
    h = [_h_max(sim.num.reset(0, 0.0, _pre_collision_state(params, th, vx, vy, w), d0, p)[0], params["g"])
         for th in thetas]
    return float(thetas[int(np.argmax(h))])


def fixed_point_analysis(params) -> dict:
    """Closed form vs Newton on the simulated map; J_f by finite differences and symbolically."""
    cf = fixed_point.derive()
    xf = np.array(fixed_point.fixed_point(params))
    smap = SimulatedMap(params)
    step = smap.step(xf)
    x_newton, iters = smap.newton(xf)
    J_fd = smap.jacobian_fd(x_newton)
    J_sym = symbolic_jacobian(x_newton, smap.step(x_newton).flight_time, params)
    lam = np.linalg.eigvals(J_fd)
    a_f = fixed_point.evaluate(partials_at_fixed_point()["a_f"], params)  # d(38)/d(theta_{k+1}) at the fixed point
    A, B = J_fd[0, 0], J_fd[0, 1]
    J2 = np.array([[A, B], [a_f * A, a_f * B + 1]])  # (29)
    return {
        "closed_form": xf, "newton": x_newton, "newton_iterations": iters,
        "closed_form_residual": step.x_next - xf, "flight_time": step.flight_time,
        "flight_time_closed_form": fixed_point.evaluate(cf.flight_time, params),
        "mean_speed": fixed_point.evaluate(cf.mean_speed, params),
        "mean_speed_simulated": simulated_mean_speed(params, xf),
        "J_fd": J_fd, "J_sym": J_sym, "eigenvalues": lam, "max_abs_eig": float(np.max(np.abs(lam))),
        "a_f": a_f, "J2": J2, "eigenvalues_2x2": np.linalg.eigvals(J2),
        "stability_conditions": stability_conditions(A, B, a_f),
    }


def simulated_mean_speed(params, xf) -> float:
    """Along-slope distance between successive contact points over the flight time."""
    sim = _simulator()
    p = sim.model.parameter_vector(params)
    ev = sim.simulate(fixed_point.full_state(*xf, params), p, max_events=1, max_interval=10.0).events[0]
    half, phi = params["L"] / 2, ev.x_minus[2] + params["gamma"]
    end_x = ev.x_minus[0] + (half if ev.name == "impact_B" else -half) * math.sin(phi)
    return end_x / math.cos(params["gamma"]) / ev.t


def stability_conditions(A: float, B: float, a_f: float) -> dict[str, bool]:
    """Conditions (30)-(32) on A = d theta_{k+1}/d theta_k, B = d theta_{k+1}/d dtheta_k."""
    return {"(30)": A < 1, "(31)": a_f * B < 0, "(32)": -a_f * B - 2 * A < 2}


def eigen_sweep(params, gammas_deg) -> dict:
    """Fig. 8: max|lambda| of the finite-difference J_f along the slope angle."""
    out = {"gamma_deg": np.asarray(gammas_deg), "max_abs_eig": [], "min_abs_eig": [], "max_abs_eig_sym": []}
    for gd in gammas_deg:
        par = dict(params, gamma=math.radians(gd))
        xf = np.array(fixed_point.fixed_point(par))
        smap = SimulatedMap(par)
        J = smap.jacobian_fd(xf)
        lam = np.abs(np.linalg.eigvals(J))
        Js = symbolic_jacobian(xf, smap.step(xf).flight_time, par)
        out["max_abs_eig"].append(lam.max())
        out["min_abs_eig"].append(lam.min())
        out["max_abs_eig_sym"].append(np.abs(np.linalg.eigvals(Js)).max())
    return {k: np.asarray(v) for k, v in out.items()}


def speed_curve(params, gammas_deg) -> np.ndarray:
    """Fig. 7: mean speed (22) of the fixed point, m/s, along the slope angle."""
    cf = fixed_point.derive()
    return np.array([fixed_point.evaluate(cf.mean_speed, dict(params, gamma=math.radians(gd))) for gd in gammas_deg])


def passive_run(params, perturbation, max_steps, upright_limit_deg, dt=0.002):
    """Simulated Fig. 6: passive running from the perturbed fixed point.

    Returns the trajectory and the number of steps whose posture at collision
    stays within ``upright_limit_deg`` of vertical.
    """
    xf = np.array(fixed_point.fixed_point(params))
    xf[0] += perturbation
    sim = _simulator()
    p = sim.model.parameter_vector(params)
    tr = sim.simulate(fixed_point.full_state(*xf, params), p, max_events=max_steps, max_interval=5.0, dt_out=dt)
    postures = []
    for ev in tr.events:
        if ev.name == "fall":
            break
        out = dict(zip([o.name for o in sim.model.outputs], sim.num.outputs(ev.t, ev.x_plus, ev.d_plus, p)))
        postures.append(out["theta_contact"] + params["gamma"])  # 0 = vertical
    survived = 0
    for phi in postures:
        if abs(math.degrees(phi)) > upright_limit_deg:
            break
        survived += 1
    return tr, np.array(postures), survived


# --- one function per saved artefact: the config in, a JSON-able dict (and its table) out


def _grid(spec) -> np.ndarray:
    return np.linspace(spec["start"], spec["stop"], spec["num"])


def _trajectory(tr) -> dict:
    """What a figure needs of a simulated trajectory."""
    return dict(t=tr.t, x=tr.x, events=[(e.name, e.t) for e in tr.events], status=tr.status)


def fixed_point_report(cfg) -> tuple[dict, str]:
    """The running bar's fixed point, closed form against Newton, and its Markdown table."""
    params = bar_params(cfg, "running_bar")
    res = fixed_point_analysis(params)
    rows = [[name, cf, nw, nw - cf] for name, cf, nw in zip(("theta+ [rad]", "dtheta+ [rad/s]", "Ldot+ [m/s]"),
                                                           res["closed_form"], res["newton"])]
    text = "## Rod fixed point, running bar at {:.1f} deg, e = {}\n\n".format(math.degrees(params["gamma"]), params["e"])
    text += markdown_table(["state", "closed form (19)-(21)", "Newton, simulated map", "difference"], rows)
    text += "\nJ_f (finite differences of the simulated map):\n\n" + markdown_table(["", "theta", "dtheta", "Ldot"], [
        [lab, *row] for lab, row in zip(("theta", "dtheta", "Ldot"), res["J_fd"])])
    text += "\n|lambda| = " + ", ".join(f"{abs(v):.6g}" for v in res["eigenvalues"])
    text += f"; max |J_fd - J_symbolic| = {np.max(np.abs(res['J_fd'] - res['J_sym'])):.2e}\n"
    text += "\nSimplified 2x2 Jacobian (29): |lambda| = " + ", ".join(f"{abs(v):.6g}" for v in res["eigenvalues_2x2"]) + "\n"
    return dict(res, params=params), text


def fig2_data(cfg) -> dict:
    """Fig. 2: the trajectory of one hinged movement of the experimental bar."""
    c = cfg["fig2"]
    params = bar_params(cfg, "experimental_bar", 0.0)
    tr = hinged_movement(params, math.radians(c["theta_minus_deg"]), c["vertical_speed"], c["spin"],
                         value(cfg["fig4"]["horizontal_speed"]), c["collision_time"], c["duration"])
    return _trajectory(tr)


def hmax_peak_deg(data: dict) -> float:
    """theta- (deg) of the sweep's highest H_max."""
    return math.degrees(data["theta_minus"][int(np.argmax(data["H_max"]))])


def fig4_sensitivity(cfg):
    """theta- of the H_max peak for each chosen (vertical speed, spin) pair."""
    c = cfg["fig4"]
    params = bar_params(cfg, "experimental_bar", 0.0)
    th = np.radians(np.arange(-80.0, 80.0 + 1e-9, 0.25))
    vx = value(c["horizontal_speed"])
    return [(vy, w, math.degrees(hmax_argmax(params, th, vx, vy, w)))
            for vy in c["sensitivity_vertical_speed"] for w in c["sensitivity_spin"]]


def fig4_data(cfg) -> tuple[dict, str]:
    """Fig. 4: S and H_max along theta-, the H_max peak's sensitivity, and its table."""
    c = cfg["fig4"]
    params = bar_params(cfg, "experimental_bar", 0.0)
    data = fig4_sweep(params, np.radians(_grid(c["theta_minus_deg"])), value(c["horizontal_speed"]),
                      c["vertical_speed"], c["spin"])
    sens = fig4_sensitivity(cfg)
    data = dict(data, hmax_peak_deg=hmax_peak_deg(data),
                s_opposite_peak_deg=math.degrees(data["theta_minus"][int(np.nanargmax(data["S_opposite"]))]),
                sensitivity=sens, vertical_speed=c["vertical_speed"], spin=c["spin"])
    text = ("## Fig. 4: theta- of the H_max peak against the two unpublished inputs\n\n"
            + markdown_table(["vertical speed before [m/s]", "spin before [rad/s]", "H_max peak at theta- [deg]"],
                             [list(row) for row in sens]))
    return data, text


def fig6_data(cfg) -> tuple[dict, dict]:
    """Simulated Fig. 6: the run's summary, and its trajectory for the figure."""
    c = cfg["fig6"]
    params = bar_params(cfg, "running_bar")
    tr, postures, survived = passive_run(params, c["perturbation_theta"], c["max_steps"], c["upright_limit_deg"])
    summary = dict(survived=survived, postures=postures, status=tr.status, perturbation=c["perturbation_theta"],
                   events=[(e.name, e.t) for e in tr.events])
    return summary, _trajectory(tr)


def fig7_data(cfg) -> dict:
    """Fig. 7: mean speed of the fixed point in km/h along the slope angle."""
    params = bar_params(cfg, "running_bar")
    gam = _grid(cfg["fig7"]["gamma_deg"])
    return dict(gamma_deg=gam, speed_kmh=speed_curve(params, gam) * 3.6,
                speed_at_16_kmh=speed_curve(params, [16.0])[0] * 3.6)


def fig8_data(cfg) -> dict:
    """Fig. 8: max|lambda| along the slope angle."""
    return eigen_sweep(bar_params(cfg, "running_bar"), _grid(cfg["fig8"]["gamma_deg"]))


def fig9_data(cfg) -> dict:
    """Fig. 9: the fixed point's Jacobian and a_f at the figure's slope."""
    return fixed_point_analysis(bar_params(cfg, "running_bar", cfg["fig9"]["slope_deg"]))
