"""A bouncing ball on a slope: the hand-checkable model of the FMU machinery.

The ball moves in the slope's frame (s downhill along the surface, n normal to
it).  Its normal motion is independent of s, so the impact times have a closed
form (:func:`ball_impact_times`).  It exercises every feature of a
HybridModel the FMUs must carry: a mass-matrix flow, two modes (a drag zone
past ``s_line``), a guarded event (a bounce only if the ball approaches faster
than ``v_rest``), a terminal event (it comes to rest: the model freezes), a
reset that uses t, discretes and outputs.
"""
from __future__ import annotations

import math

import sympy as sp

from ..core.hybrid import Discrete, Event, Flow, HybridModel, Output, Parameter, State, t

s, n, ds, dn = sp.symbols("s n ds dn", real=True)
m, g, alpha, e, c, s_line, v_rest = sp.symbols("m g alpha e c s_line v_rest", positive=True)
bounces, t_bounce, resting = sp.symbols("bounces t_bounce resting", real=True)

#: a bounce lifts the ball to this height so that its indicator is strictly positive afterwards
CLEARANCE = sp.Rational(1, 10**12)


def build_model() -> HybridModel:
    mass = sp.diag(1, 1, m, m)  # m * d(ds)/dt = force: a real (if easy) mass matrix

    def flow(drag):
        return Flow(rhs=sp.Matrix([ds, dn, m * g * sp.sin(alpha) - drag * ds, -m * g * sp.cos(alpha)]), mass=mass)

    bounce = Event("bounce", indicator=n, guard=-dn - v_rest,
                   reset={n: CLEARANCE, dn: -e * dn, bounces: bounces + 1, t_bounce: t},
                   description="the ball hits the slope faster than v_rest and bounces with restitution e")
    rest = Event("rest", indicator=n, guard=v_rest + dn, reset={dn: 0, resting: 1}, terminal=True,
                 description="the ball reaches the slope slower than v_rest: it rests; the model freezes")
    enter = Event("enter_drag_zone", indicator=s_line - s, modes=(0,), next_mode=1,
                  description="the ball passes s_line and enters the drag zone")
    return HybridModel(
        name="ball",
        description="bouncing ball on a slope (test model of the gaitlab FMU machinery)",
        states=[State("s", s, "m", "position along the slope, downhill", 0.0),
                State("n", n, "m", "height above the slope, along its normal", 1.0),
                State("ds", ds, "m/s", "velocity along the slope", 0.5),
                State("dn", dn, "m/s", "velocity normal to the slope", 0.0)],
        parameters=[Parameter("m", m, "kg", "mass", 1.0, min=0.0, min_open=True, max=1e3),
                    Parameter("g", g, "m/s2", "gravitational acceleration", 9.81, min=0.0, min_open=True, max=100.0),
                    Parameter("alpha", alpha, "rad", "slope angle", 0.2, min=0.0, max=1.5, max_open=True),
                    Parameter("e", e, "1", "coefficient of restitution", 0.8, min=0.0, min_open=True, max=1.0,
                              max_open=True),
                    Parameter("c", c, "kg/s", "linear drag in the drag zone", 0.3, min=0.0, max=100.0),
                    Parameter("s_line", s_line, "m", "start of the drag zone", 2.0, min=0.0, max=1e3),
                    Parameter("v_rest", v_rest, "m/s", "slowest bounce", 0.05, min=0.0, min_open=True, max=10.0)],
        discretes=[Discrete("bounces", bounces, "1", "number of bounces", 0.0, integer=True),
                   Discrete("t_bounce", t_bounce, "s", "time of the last bounce", 0.0),
                   Discrete("resting", resting, "1", "1 once the ball rests", 0.0, integer=True)],
        outputs=[Output("energy", sp.Symbol("energy"), "J", "kinetic plus potential energy (zero at n = s = 0)",
                        expr=m * (ds**2 + dn**2) / 2 + m * g * (n * sp.cos(alpha) - s * sp.sin(alpha)))],
        flows={0: flow(0), 1: flow(c)},
        events=[bounce, rest, enter],
        modes={0: "free", 1: "drag zone"},
        default_stop_time=6.0,
    )


def fmu_scenario() -> dict:
    """The cross-check scenario: 16 events (bounces and the drag zone) up to 3.95 s, before the
    ball comes to rest (about 4.1 s).  Two choices: it stops short of the terminal event (the FMU
    reports a fall with ``terminateSimulation``, and fmpy's Model Exchange loop then stops without
    sampling the post-event state, so the event-by-event comparison would miss it; the terminal
    event is tested on its own in ``tests/test_fmi_abuse.py`` and ``tests/test_fmi_codegen.py``);
    and ds = 0.7 keeps every event at least 0.04 s from the next, so that the cross-check's output
    interval is stop_time / 500, which fmi-sim's fixed steps meet exactly (it would otherwise
    step past the stop time, which the FMU refuses)."""
    return dict(start={"n": 1.0, "dn": 0.0, "ds": 0.7}, parameters={}, stop_time=3.95, min_events=12)


def ball_impact_times(n0: float, v0: float, g_: float, alpha_: float, e_: float, count: int) -> list[float]:
    """Closed-form times of the first ``count`` impacts (clearance neglected)."""
    a = g_ * math.cos(alpha_)
    u = math.sqrt(v0 * v0 + 2 * a * n0)
    times = [(v0 + u) / a]
    for _ in range(count - 1):
        u *= e_
        times.append(times[-1] + 2 * u / a)
    return times
