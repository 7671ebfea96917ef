"""The closed-loop SLIP hopper with an upper body, declared once as a HybridModel.

Modes (one common state vector; a state a mode does not use has zero derivative):

* 0 ``flight_up``   ballistic, before the apex (touch-down not yet armed)
* 1 ``flight_down`` ballistic, after the apex
* 2 ``compression`` stance, spring shortening, no thrust
* 3 ``extension``   stance, spring lengthening, thrust of the energy regulation (8)

Events: ``apex`` (ydot = 0), ``touchdown`` (toe height 0, plastic, angular
momentum about the toe conserved, Eq. (5)), ``bottom`` (d' = 0, thrust on),
``liftoff`` (d = l0, Eq. (3)) and a terminal ``fall`` (|th1| past 60 deg).
Splitting flight and stance at the apex and the bottom keeps every armed
indicator strictly positive right after every reset.
"""
from __future__ import annotations

from dataclasses import replace
from functools import lru_cache

import sympy as sp

from ..core.cache import derived_once
from ..core.hybrid import Discrete, Event, Flow, HybridModel, Output, Parameter, State, t
from ..core.params import build as declared_parameters
from ..core.params import defaults as declared_defaults
from . import controller
from . import dynamics as hopper_dynamics

FLIGHT_UP, FLIGHT_DOWN, COMPRESSION, EXTENSION = 0, 1, 2, 3
MODES = {FLIGHT_UP: "flight_up", FLIGHT_DOWN: "flight_down", COMPRESSION: "compression", EXTENSION: "extension"}
STANCE_MODES = (COMPRESSION, EXTENSION)
FLIGHT_MODES = (FLIGHT_UP, FLIGHT_DOWN)

#: state vector, in order
Q = [hopper_dynamics.x, hopper_dynamics.y, hopper_dynamics.th1, hopper_dynamics.th2, hopper_dynamics.d]
DQ = [hopper_dynamics.dx, hopper_dynamics.dy, hopper_dynamics.dth1, hopper_dynamics.dth2, hopper_dynamics.dd]
toe_x = sp.Symbol("toe_x", real=True)
in_stance = sp.Symbol("in_stance", real=True)
hops = sp.Symbol("hops", real=True)
fallen = sp.Symbol("fallen", real=True)

#: default parameter values, declared (with units, ranges and sources) in hopper/parameters.yaml
DEFAULTS = declared_defaults(__package__)
FALL_ANGLE = 1.0471975511965976  # 60 deg: |th1| beyond it is a fall


def _parameters() -> list[Parameter]:
    syms = {"m1": hopper_dynamics.m1, "m2": hopper_dynamics.m2, "J1": hopper_dynamics.J1, "J2": hopper_dynamics.J2, "l0": hopper_dynamics.l0, "l1": hopper_dynamics.l1, "K": hopper_dynamics.K, "g": hopper_dynamics.g, "dd0": controller.dd0,
            "kp": controller.kp, "kd": controller.kd, "sigma_f": controller.sigma_f, "sigma_s": controller.sigma_s}
    syms.update({controller.gain_name(s): s for s in (*controller.K_f, *controller.c_f, *controller.K_s, *controller.c_s)})
    return declared_parameters(__package__, syms)


def _implicit_rows(lag, joint_row, accel):
    """Mass rows and rhs of a phase, the joint row replaced by th2dd = accel."""
    mass = lag.mass.copy()
    rhs = lag.rhs.copy()
    mass[joint_row, :] = sp.zeros(1, mass.shape[1])
    mass[joint_row, lag.dq.index(hopper_dynamics.dth2)] = 1
    rhs[joint_row] = accel
    return mass, rhs


def _flow(lag, accel, correction_rate=0) -> Flow:
    """11x11 implicit flow: identity for positions, the phase's Lagrange rows
    for its own velocities, zero derivative for the states it does not use,
    and the rate of the thrust's correction (energy regulation, extension only)."""
    n = len(Q)
    joint_row = lag.q.index(hopper_dynamics.th2)
    mass_p, rhs_p = _implicit_rows(lag, joint_row, accel)
    mass = sp.eye(2 * n + 1)
    rhs = sp.zeros(2 * n + 1, 1)
    rhs[2 * n] = correction_rate
    used = [Q.index(q) for q in lag.q]
    for k in range(n):
        rhs[k] = DQ[k] if k in used else 0
    for a, ia in enumerate(used):
        rhs[n + ia] = rhs_p[a]
        for b, ib in enumerate(used):
            mass[n + ia, n + ib] = mass_p[a, b]
    return Flow(rhs=rhs, mass=mass)


def _joint_torque(lag, accel):
    """tau2 realizing th2dd = accel (computed torque); output only."""
    joint_row = lag.q.index(hopper_dynamics.th2)
    mass_p, rhs_p = _implicit_rows(lag, joint_row, accel)
    qdd = mass_p.LUsolve(rhs_p.subs({hopper_dynamics.tau2: 0}))
    return (lag.mass[joint_row, :] * qdd)[0] - (lag.rhs[joint_row] - hopper_dynamics.tau2)


def flight_state_after_liftoff():
    """Flight state (x, y, xd, yd) just after lift-off, from the stance state, Eq. (3)."""
    pos, _ = hopper_dynamics.com_from_stance()
    vel = hopper_dynamics.liftoff_com_velocity()
    pos = pos.subs(hopper_dynamics.d, hopper_dynamics.l0)
    return toe_x + pos[0], pos[1], vel[0], vel[1]


def liftoff_reset() -> dict:
    """Eq. (3) plus the flight controller's per-hop update."""
    x_lo, y_lo, dx_lo, dy_lo = flight_state_after_liftoff()
    xbar = [hopper_dynamics.th1, hopper_dynamics.dth1, hopper_dynamics.th2, dx_lo]
    return {
        hopper_dynamics.x: x_lo, hopper_dynamics.y: y_lo, hopper_dynamics.dx: dx_lo, hopper_dynamics.dy: dy_lo, hopper_dynamics.d: hopper_dynamics.l0, hopper_dynamics.dd: 0,
        controller.t_ph: t, controller.th2_D: hopper_dynamics.th2, controller.th2_amp: controller.flight_feedback(xbar),
        controller.T_ph: controller.sigma_f * 2 * dy_lo / hopper_dynamics.g, controller.f_thr: 0, controller.f_corr: 0, in_stance: 0, hops: hops + 1,
    }


def touchdown_reset() -> dict:
    """Eq. (5): plastic touch-down, angular momentum about the toe conserved,
    joint rigid during the impact; plus the stance controller's update."""
    dth1_p = hopper_dynamics.touchdown_dth1()
    dd_p = hopper_dynamics.touchdown_dd()
    xs = [hopper_dynamics.th1, dth1_p, hopper_dynamics.th2, dd_p]
    return {
        hopper_dynamics.d: hopper_dynamics.l0, hopper_dynamics.dth1: dth1_p, hopper_dynamics.dd: dd_p, toe_x: hopper_dynamics.x - hopper_dynamics.r_c0 * sp.sin(hopper_dynamics.th1),
        controller.t_ph: t, controller.th2_D: hopper_dynamics.th2, controller.th2_amp: controller.stance_feedback(xs),
        controller.T_ph: controller.sigma_s * controller.stance_duration(dd_p), controller.f_thr: 0, controller.f_corr: 0, in_stance: 1,
    }


def toe_height_flight():
    """Height of the toe above the ground in flight (touch-down indicator)."""
    return hopper_dynamics.y - hopper_dynamics.r_c0 * sp.cos(hopper_dynamics.th1)


@derived_once
@lru_cache(maxsize=1)
def build_model() -> HybridModel:
    accel = controller.joint_acceleration(t)
    st, fl = hopper_dynamics.stance(), hopper_dynamics.flight()
    # energy regulation (8): the thrust f_b - c, f_b set at the bottom, the state c integrating
    # P/(l0 - d) with P the power of the computed joint torque; both zero outside extension
    thrust = controller.thrust()
    tau_s = _joint_torque(st, accel).subs(hopper_dynamics.f, thrust)
    flows = {FLIGHT_UP: _flow(fl, accel), FLIGHT_DOWN: _flow(fl, accel),
             COMPRESSION: _flow(replace(st, rhs=st.rhs.subs(hopper_dynamics.f, 0)), accel),
             EXTENSION: _flow(replace(st, rhs=st.rhs.subs(hopper_dynamics.f, thrust)), accel, controller.correction_rate(tau_s * hopper_dynamics.dth2))}
    fall_ind = sp.cos(hopper_dynamics.th1) - sp.cos(FALL_ANGLE)
    events = [
        Event("apex", hopper_dynamics.dy, modes=(FLIGHT_UP,), next_mode=FLIGHT_DOWN, description="top of flight: arms touch-down"),
        Event("touchdown", toe_height_flight(), touchdown_reset(), modes=(FLIGHT_DOWN,), next_mode=COMPRESSION,
              description="toe reaches the ground, Eq. (5)"),
        Event("bottom", -hopper_dynamics.dd, {controller.f_thr: controller.bottom_thrust(), controller.f_corr: 0}, modes=(COMPRESSION,), next_mode=EXTENSION,
              description="maximum compression: the thrust of the energy regulation (8) starts"),
        Event("liftoff", hopper_dynamics.l0 - hopper_dynamics.d, liftoff_reset(), modes=(EXTENSION,), next_mode=FLIGHT_UP,
              description="spring back at its limit l0, Eq. (3)"),
        Event("fall", fall_ind, {fallen: 1}, terminal=True, description="|th1| past 60 deg"),
    ]
    # outputs: COM, energy, joint torque, thrust, reference
    pos_s, _ = hopper_dynamics.com_from_stance()
    s = in_stance
    tau_f = _joint_torque(fl, accel)
    outputs = [
        Output("com_x", sp.Symbol("com_x"), "m", "COM x", s * (toe_x + pos_s[0]) + (1 - s) * hopper_dynamics.x),
        Output("com_y", sp.Symbol("com_y"), "m", "COM height", s * pos_s[1] + (1 - s) * hopper_dynamics.y),
        Output("energy", sp.Symbol("energy"), "J", "mechanical energy (kinetic + gravity + spring)",
               s * controller.stance_energy() + (1 - s) * controller.flight_energy()),
        Output("tau2", sp.Symbol("tau2_out"), "N m", "joint torque of the computed-torque law",
               s * tau_s + (1 - s) * tau_f),
        Output("thrust", sp.Symbol("thrust_out"), "N", "leg thrust of the energy regulation (8), f_thrust - "
               "thrust_correction; zero outside extension", thrust),
        Output("th2_ref", sp.Symbol("th2_ref"), "rad", "upper-body reference (7)", controller.th2_reference(t)[0]),
    ]
    states = [
        State("x", hopper_dynamics.x, "m", "COM x in flight (frozen in stance)", 0.0),
        State("y", hopper_dynamics.y, "m", "COM height in flight (frozen in stance)", float(default_apex_height())),
        State("th1", hopper_dynamics.th1, "rad", "leg angle from the vertical, clockwise", 0.0),
        State("th2", hopper_dynamics.th2, "rad", "joint angle torso-leg, clockwise", 0.0),
        State("d", hopper_dynamics.d, "m", "spring length (locked at l0 in flight)", DEFAULTS["l0"]),
        State("dx", hopper_dynamics.dx, "m/s", "COM x velocity in flight", 0.0),
        State("dy", hopper_dynamics.dy, "m/s", "COM vertical velocity in flight", 0.0),
        State("dth1", hopper_dynamics.dth1, "rad/s", "leg angular velocity", 0.0),
        State("dth2", hopper_dynamics.dth2, "rad/s", "joint angular velocity", 0.0),
        State("dd", hopper_dynamics.dd, "m/s", "spring length rate", 0.0),
        State("thrust_correction", controller.f_corr, "N", "the thrust's correction for the joint's work since the bottom, "
              "int P/(l0 - d) dt (energy regulation (8)); zero outside extension", 0.0),
    ]
    discretes = [
        Discrete("toe_x", toe_x, "m", "toe position of the current stance", 0.0),
        Discrete("in_stance", in_stance, "", "1 in stance, 0 in flight", 0.0, integer=True),
        Discrete("t_phase", controller.t_ph, "s", "start time of the current phase", 0.0),
        Discrete("th2_start", controller.th2_D, "rad", "D of (7): th2 at the start of the phase", 0.0),
        Discrete("th2_delta", controller.th2_amp, "rad", "Delta theta_2 of the current phase (Sec. 4 feedback)", 0.0),
        Discrete("T_phase", controller.T_ph, "s", "duration of the swing of (7)", 0.1),
        Discrete("f_thrust", controller.f_thr, "N", "thrust set at the bottom, (E_ref - E)/(l0 - d) there (8); zero outside extension", 0.0),
        Discrete("hops", hops, "", "number of lift-offs", 0.0, integer=True),
        Discrete("fallen", fallen, "", "1 after a fall", 0.0, integer=True),
    ]
    return HybridModel(
        name="hopper",
        description="SLIP hopper with an upper body (Lee & Oh 2015), closed loop: upper-body trajectories (7), "
                    "energy regulation (8), per-hop feedback of Sec. 4; gait set by the gains K_s, K_f, c_s, c_f.",
        states=states, parameters=_parameters(), flows=flows, events=events, discretes=discretes,
        outputs=outputs, modes=MODES, start_mode=FLIGHT_DOWN, default_stop_time=3.0, default_tolerance=1e-10,
    )


def default_apex_height(dd0: float = DEFAULTS["dd0"]) -> float:
    """COM height at the apex of a vertical hop with touch-down speed dd0 (Table 1)."""
    g = DEFAULTS["g"]
    rc = float(hopper_dynamics.r_c0.subs({hopper_dynamics.m1: DEFAULTS["m1"], hopper_dynamics.m2: DEFAULTS["m2"], hopper_dynamics.l0: DEFAULTS["l0"],
                            hopper_dynamics.l1: DEFAULTS["l1"]}))
    return rc + dd0**2 / (2 * g)


#: the upright gait of Sec. 5.1.4 (Fig. 7): published K_s, K_f; the offset c_f and the design speed dd0
#: are those of the inverse problem (results/hopper/table2.json, rounded), under which the
#: published fixed point is a fixed point of the paper's maps.  Any stabilizing set would do here.
UPRIGHT_SCENARIO = {
    "Ks3": -1.0, "Kf1": 2.85, "Kf2": 0.60, "Kf3": 0.0, "Kf4": 1.02,
    "cf1": -0.030813, "cf2": -0.006487, "cf4": -0.011028, "dd0": 0.896481,
}


def fmu_scenario() -> dict:
    """Closed-loop FMU cross-check: upright gait from the default apex of a vertical hop;
    it settles to forward hopping within a few hops (about 4 events per hop)."""
    model = build_model()
    return dict(start={s.name: s.start for s in model.states}, parameters=dict(UPRIGHT_SCENARIO),
                stop_time=4.0, min_events=40)
