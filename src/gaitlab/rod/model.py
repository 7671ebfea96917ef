"""The bouncing rod of Miyamoto et al., declared once.

Geometry (Fig. 3).  The slope descends in +x at angle gamma; its surface is the
line y = -x tan(gamma) and n = (sin gamma, cos gamma) is its outward normal.
The rod's centre of mass is (x, y); ``theta`` is the rod's angle from the slope
normal, clockwise positive, so that ``phi = theta + gamma`` is its angle from
the vertical.  u = (sin phi, cos phi) points along the rod from end A to end B:

    end A = (x, y) - l u,        end B = (x, y) + l u,       l = L / 2.

After an impact of end A, u points from the contact to the centre, as in the
paper, and ``theta`` is the paper's posture angle; after an impact of end B the
paper's angle is ``theta - pi`` (the output ``theta_contact`` wraps it).

Flight (1) is ballistic.  The collision (2)-(3) is instantaneous: the rod
bounces along its axis with restitution e, its contact end sticks across the
axis (the hinge of the "hinged movement"), and angular momentum about the
contact point is conserved.
"""
from __future__ import annotations

from functools import lru_cache

import sympy as sp

from ..core.cache import derived_once
from ..core.hybrid import Discrete, Event, Flow, HybridModel, Output, Parameter, State, t
from ..core.params import build as declared_parameters

# coordinates and velocities
# (LaTeX names: every notebook and printed expression shows them as the paper writes them; the
# FMU's variable names are the states' own names below, the C locals are derived from these)
x, y, theta = sp.symbols("x y theta", real=True)
dx, dy, dtheta = sp.symbols(r"\dot{x} \dot{y} \dot{\theta}", real=True)
q = sp.Matrix([x, y, theta])
dq = sp.Matrix([dx, dy, dtheta])

# physical parameters
M, I, L, e, gamma, g = sp.symbols("M I L e gamma g", positive=True)
l = L / 2  # distance from the centre of mass to either end (symmetric bar)

# discrete variables: collision count, time of last collision, last contact end (+1 = A, -1 = B), fall flag
n_collisions, t_last, contact_end, fallen = sp.symbols("n_collisions t_last_collision contact_end fallen", real=True)

#: clearance (m) at which a reset leaves the contact end, so that its event
#: indicator is strictly positive after the impact (FMI importers then see the
#: next crossing).  It is 1e-9 of the bar scale: far below every tolerance.
CONTACT_CLEARANCE = sp.Rational(1, 10**10)

#: an end that strikes slower than this (m/s, normal to the slope) comes to
#: rest on the slope: the rod then pivots on it, a contact phase the model does
#: not have, so it counts as a fall.  Without it an end of a rod with e << 1
#: chatters (Zeno) once the running has failed.
REST_SPEED = sp.Rational(1, 1000)

#: a "fall": the centre of mass comes within this fraction of l of the slope
FALL_HEIGHT_FRACTION = sp.Rational(1, 4)

normal = sp.Matrix([sp.sin(gamma), sp.cos(gamma)])


def axis(angle) -> sp.Matrix:
    """Unit vector along the rod, at posture ``angle`` from the slope normal."""
    return sp.Matrix([sp.sin(angle + gamma), sp.cos(angle + gamma)])


def across(angle) -> sp.Matrix:
    """Unit vector across the rod: d(axis)/d(angle), the direction of l*dtheta."""
    return sp.Matrix([sp.cos(angle + gamma), -sp.sin(angle + gamma)])


def height(point: sp.Matrix) -> sp.Expr:
    """Signed distance of ``point`` above the slope surface."""
    return (point.T * normal)[0]


def end_position(sign: int) -> sp.Matrix:
    """End A (sign=-1) or end B (sign=+1)."""
    return sp.Matrix([x, y]) + sign * l * axis(theta)


def contact_angle(sign: int) -> sp.Expr:
    """Posture of the axis from the contact end to the centre, for end A (-1) or B (+1)."""
    return theta if sign < 0 else theta + sp.pi


def axial_velocity(angle, vx, vy) -> sp.Expr:
    """L-dot: the centre's speed along the axis away from the contact, Eq. (2)."""
    return (sp.Matrix([vx, vy]).T * axis(angle))[0]


def angular_momentum_about(point: sp.Matrix, vx, vy, omega) -> sp.Expr:
    """Clockwise angular momentum of the rod about ``point`` (the sense of theta)."""
    rx, ry = x - point[0], y - point[1]
    return I * omega - M * (rx * vy - ry * vx)


@lru_cache(maxsize=2)
def impact_map(sign: int) -> dict[sp.Symbol, sp.Expr]:
    """Post-impact velocities when end A (sign=-1) or B (+1) strikes.

    The post-impact velocity is written in the rod's frame, v+ = a u + b n_perp
    (a: along the axis from the contact, b: across it), and solved symbolically
    from the three conditions of Sec. II-B (:mod:`.derivation`, step by step):
      * axial restitution, Eq. (2): Ldot+ = a = -e Ldot-;
      * the contact end sticks across the axis: b - l dtheta+ = 0;
      * angular momentum about the contact point is conserved, which gives Eq. (3).
    """
    from . import derivation as rod_derivation  # the derivation reads this module's geometry

    unknowns = rod_derivation.impact_unknowns()
    conditions = rod_derivation.impact_conditions(sign, unknowns)
    return rod_derivation.impact_velocities(rod_derivation.solve_impact(conditions, unknowns), unknowns, sign)


def approach_speed(sign: int) -> sp.Expr:
    """Speed of end A (-1) or B (+1) towards the slope."""
    end_velocity = sp.Matrix([dx, dy]) + sign * l * dtheta * across(theta)
    return -(end_velocity.T * normal)[0]


def _rest_event(sign: int) -> Event:
    end = "A" if sign < 0 else "B"
    return Event(
        name=f"rest_{end}", indicator=height(end_position(sign)), guard=REST_SPEED - approach_speed(sign),
        reset={fallen: 1}, terminal=True,
        description=f"end {end} reaches the slope slower than {float(REST_SPEED)} m/s: it rests there; the model freezes",
    )


def _impact_event(sign: int) -> Event:
    name = "impact_A" if sign < 0 else "impact_B"
    h = height(end_position(sign))
    reset = dict(impact_map(sign))
    # lift the rod along the normal so that the contact end sits at CONTACT_CLEARANCE
    lift = CONTACT_CLEARANCE - h
    reset[x] = x + lift * normal[0]
    reset[y] = y + lift * normal[1]
    reset.update({n_collisions: n_collisions + 1, t_last: t, contact_end: 1 if sign < 0 else -1})
    return Event(name=name, indicator=h, reset=reset, guard=approach_speed(sign) - REST_SPEED,
                 description=f"end {'A' if sign < 0 else 'B'} strikes the slope: restitution along the axis, Eqs. (2)-(3)")


def kinetic_energy(vx=dx, vy=dy, omega=dtheta) -> sp.Expr:
    return M * (vx**2 + vy**2) / 2 + I * omega**2 / 2


def potential_energy() -> sp.Expr:
    # height measured vertically; y is vertical
    return M * g * y


def parameters() -> list[Parameter]:
    """Declared in rod/parameters.yaml; defaults: the treadmill bar of Sec. III-A, e = 0.001 (Sec. IV-C), 18.5 deg."""
    return declared_parameters(__package__, {"M": M, "I": I, "L": L, "e": e, "gamma": gamma, "g": g})


_STATES = [
    ("x", x, "m", "centre of mass, horizontal (downhill positive)"),
    ("y", y, "m", "centre of mass, vertical"),
    ("theta", theta, "rad", "rod angle from the slope normal, clockwise; end A -> end B"),
    ("dx", dx, "m/s", "horizontal velocity of the centre of mass"),
    ("dy", dy, "m/s", "vertical velocity of the centre of mass"),
    ("dtheta", dtheta, "rad/s", "angular velocity, clockwise"),
]


@derived_once
def build_model(start: list[float] | None = None) -> HybridModel:
    """The rod.  The default start is the closed-form fixed point (19)-(21) at the
    default parameters, just after a collision of end A at the origin."""
    pars = parameters()
    if start is None:
        from .fixed_point import fixed_point, full_state

        defaults = {par.name: par.default for par in pars}
        start = full_state(*fixed_point(defaults), defaults)
    rhs = sp.Matrix([dx, dy, dtheta, 0, -g, 0])  # Eq. (1)
    com_height = height(sp.Matrix([x, y]))
    fall = Event(
        name="fall", indicator=com_height - FALL_HEIGHT_FRACTION * l, reset={fallen: 1}, terminal=True,
        description="the centre of mass comes within l/4 of the slope: the rod lies down; the model freezes",
    )
    contact_axis = axis(theta) * contact_end  # from the last contact end to the centre
    flip = sp.pi * (1 - contact_end) / 2
    theta_contact = sp.atan2(sp.sin(theta + flip), sp.cos(theta + flip))
    return HybridModel(
        name="Rod",
        description="Bouncing rod on a slope (Miyamoto et al., passive running based on the hinged movement)",
        states=[State(name, sym, unit, text, float(x0)) for (name, sym, unit, text), x0 in zip(_STATES, start)],
        parameters=pars,
        discretes=[
            Discrete("n_collisions", n_collisions, "1", "number of collisions so far", 0.0, integer=True),
            Discrete("t_last_collision", t_last, "s", "time of the last collision", 0.0),
            Discrete("contact_end", contact_end, "1", "end of the last collision: +1 end A, -1 end B", 1.0, integer=True),
            Discrete("fallen", fallen, "1", "1 once the rod has fallen (the model is then frozen)", 0.0,
                     integer=True),
        ],
        flows={0: Flow(rhs=rhs)},
        events=[_impact_event(-1), _impact_event(+1), _rest_event(-1), _rest_event(+1), fall],
        outputs=[
            Output("theta_contact", sp.Symbol("theta_contact"), "rad",
                   "posture of the axis from the last contact end to the centre, from the slope normal (the paper's theta)",
                   expr=theta_contact),
            Output("Ldot", sp.Symbol("Ldot"), "m/s", "axial velocity away from the last contact end (the paper's L-dot)",
                   expr=(sp.Matrix([dx, dy]).T * contact_axis)[0]),
            Output("com_height", sp.Symbol("com_height"), "m", "height of the centre of mass above the slope", expr=com_height),
            Output("energy", sp.Symbol("energy"), "J", "kinetic plus potential energy", expr=kinetic_energy() + potential_energy()),
        ],
        default_stop_time=2.0,
        max_step=0.01,
    )


def fmu_scenario() -> dict:
    """The FMU cross-check: passive running from the fixed point (plus the
    clearance nudge), which is unstable, over 12 collisions (~3 s)."""
    m = build_model()
    return dict(start={s.name: s.start for s in m.states}, parameters={p.name: p.default for p in m.parameters},
                stop_time=3.0, min_events=10)
